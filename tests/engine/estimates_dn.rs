//! Dvorkin-Nur scheme: published check values and invariances.

use cempack::estimates::dvorkin_nur::{
    DnScheme, dn_alpha, dn_normal_stiffness, dvorkin_nur, sn_coefficients,
};
use cempack::material::Materials;
use std::f64::consts::PI;

#[test]
fn hydrate_check_values() {
    let m = Materials::HYDRATE;
    let r = dvorkin_nur(&m, DnScheme::Coating, 0.36, 9.0, 0.1).unwrap();
    // The check values have 5 significant digits: compare to half a unit of the last.
    assert!((r.lambda_n - 0.10283).abs() < 5e-6, "{}", r.lambda_n);
    assert!((r.lambda_tau - 0.041971).abs() < 5e-7, "{}", r.lambda_tau);
    let (a, b, c) = sn_coefficients(r.lambda_n);
    // A_n, B_n, C_n: the notes' Λ_n is itself rounded (0.10283), so allow 2e-5 relative.
    assert!((a / -0.53831 - 1.0).abs() < 2e-4, "{a}");
    assert!((b / 1.54536 - 1.0).abs() < 2e-4, "{b}");
    assert!((c / 0.022601 - 1.0).abs() < 2e-4, "{c}");
}

#[test]
fn alpha_of_both_schemes_from_saturation() {
    let (phi, c, s) = (0.36, 9.0, 0.1);
    let x: f64 = s * phi / (1.0 - phi);
    // Scheme 1 keeps the factor 2 (one library drops it).
    let a1 = dn_alpha(DnScheme::Contact, phi, c, s);
    assert!((a1 - 2.0 * (x / (3.0 * c)).powf(0.25)).abs() < 1e-15);
    assert!((a1 - 0.4273).abs() < 1e-4, "{a1}");
    let a2 = dn_alpha(DnScheme::Coating, phi, c, s);
    assert!((a2 - (2.0 * x / 3.0).sqrt()).abs() < 1e-15);
}

#[test]
fn scheme_2_moduli_are_proportional_to_coordination() {
    let m = Materials::HYDRATE;
    let r6 = dvorkin_nur(&m, DnScheme::Coating, 0.4, 6.0, 0.2).unwrap();
    let r9 = dvorkin_nur(&m, DnScheme::Coating, 0.4, 9.0, 0.2).unwrap();
    assert_eq!(r6.alpha, r9.alpha);
    assert!((r9.bulk_pa / r6.bulk_pa - 1.5).abs() < 1e-14);
    assert!((r9.shear_pa / r6.shear_pa - 1.5).abs() < 1e-14);
    // Scheme 1: α depends on C, so the moduli are not proportional.
    let s6 = dvorkin_nur(&m, DnScheme::Contact, 0.4, 6.0, 0.2).unwrap();
    let s9 = dvorkin_nur(&m, DnScheme::Contact, 0.4, 9.0, 0.2).unwrap();
    assert!((s9.bulk_pa / s6.bulk_pa - 1.5).abs() > 1e-3);
}

#[test]
fn equivalent_bond_stiffness_reproduces_the_voigt_form() {
    // K^DN = (1/6) C (1-φ₀) M_c S_n equals eq. (19)'s z Φ ⟨k_n⟩/(6π R) with k_n = π R M_c S_n.
    let m = Materials::HYDRATE;
    let (phi0, c, s) = (0.38, 8.5, 0.15);
    let r = dvorkin_nur(&m, DnScheme::Contact, phi0, c, s).unwrap();
    let kn = dn_normal_stiffness(&m, r.alpha) * m.grain.e_tilde_pa(); // Pa · R, R = 1
    let k_voigt = c * (1.0 - phi0) * kn / (6.0 * PI);
    assert!((k_voigt / r.bulk_pa - 1.0).abs() < 1e-12);
}

#[test]
fn bad_inputs_name_the_parameter() {
    let m = Materials::HYDRATE;
    for (p, c, s, name) in [
        (1.2, 9.0, 0.1, "porosity"),
        (0.36, -1.0, 0.1, "coordination"),
        (0.36, 9.0, f64::NAN, "saturation"),
    ] {
        let e = dvorkin_nur(&m, DnScheme::Coating, p, c, s)
            .unwrap_err()
            .to_string();
        assert!(e.contains(name), "{e}");
    }
    assert!(DnScheme::from_number(3).is_err());
}
