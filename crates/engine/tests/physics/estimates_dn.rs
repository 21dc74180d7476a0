//! The Dvorkin–Nur scheme as docs/saturation.md writes it: coefficients restated here,
//! the check values of that page, α from the saturation for both schemes, and every
//! parameter check.

use cempack_engine::estimates::dvorkin_nur::{
    DnScheme, dn_alpha, dn_coating_alpha, dn_coating_delta, dn_normal_stiffness, dn_sn,
    dvorkin_nur, dvorkin_nur_at_alpha, report, sn_coefficients, stau_coefficients,
};
use cempack_engine::material::Materials;
use std::f64::consts::PI;

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

#[test]
fn sn_coefficients_are_the_published_power_laws() {
    for l in [0.03, 0.10283, 0.5, 1.0, 2.7] {
        let (a, b, c) = sn_coefficients(l);
        assert!(close(a, -0.024153 * l.powf(-1.3646), 1e-15), "Λ {l}");
        assert!(close(b, 0.20405 * l.powf(-0.89008), 1e-15));
        assert!(close(c, 0.00024649 * l.powf(-1.9864), 1e-15));
    }
    // docs/saturation.md, hydrate: −0.53831, 1.54536, 0.022601.
    let (a, b, c) = sn_coefficients(Materials::HYDRATE.lambda_n());
    assert!(close(a, -0.53831, 5e-5) && close(b, 1.54536, 5e-5) && close(c, 0.022601, 5e-5));
}

#[test]
fn stau_coefficients_are_the_published_power_laws() {
    for &(l, nu) in &[
        (0.041971, 0.3),
        (0.2, 0.0),
        (0.5, 0.25),
        (1.3, 0.45),
        (0.08, -0.2),
    ] {
        let n2 = nu * nu;
        let (a, b, c) = stau_coefficients(l, nu);
        let wa = -1e-2 * (2.26 * n2 + 2.07 * nu + 2.3) * l.powf(0.079 * n2 + 0.1754 * nu - 1.342);
        let wb = (0.0573 * n2 + 0.0937 * nu + 0.202) * l.powf(0.0274 * n2 + 0.0529 * nu - 0.8765);
        let wc =
            1e-4 * (9.654 * n2 + 4.945 * nu + 3.1) * l.powf(0.01867 * n2 + 0.4011 * nu - 1.8186);
        assert!(
            close(a, wa, 1e-14) && close(b, wb, 1e-14) && close(c, wc, 1e-14),
            "Λ {l} ν {nu}"
        );
    }
}

#[test]
fn alpha_from_saturation_for_both_schemes() {
    // Scheme 1: α = 2 [S φ₀/(3C(1 − φ₀))]^{1/4}; scheme 2: α = [2 S φ₀/(3(1 − φ₀))]^{1/2}.
    let (phi0, c, s) = (0.37f64, 7.5f64, 0.12f64);
    let x = s * phi0 / (1.0 - phi0);
    let a1 = dn_alpha(DnScheme::Contact, phi0, c, s);
    assert!(close(a1, 2.0 * (x / (3.0 * c)).powf(0.25), 1e-15));
    let a2 = dn_alpha(DnScheme::Coating, phi0, c, s);
    assert!(close(a2, (2.0 * x / 3.0).sqrt(), 1e-15));
    assert_eq!(dn_alpha(DnScheme::Contact, phi0, c, 0.0), 0.0);
    assert_eq!(DnScheme::from_number(1).unwrap(), DnScheme::Contact);
    assert_eq!(DnScheme::from_number(2).unwrap(), DnScheme::Coating);
    let e = DnScheme::from_number(3).unwrap_err().to_string();
    assert!(e.contains("scheme") && e.contains('3'), "{e}");
    assert!(DnScheme::from_number(0).is_err());
}

#[test]
fn moduli_at_alpha_follow_the_scheme() {
    // S_n = A α² + B α + C; K = (1/6) C (1 − φ₀) M_c S_n; G = (3/5)K + (3/20) C (1 − φ₀) G_c S_τ.
    let m = Materials::HYDRATE;
    let (phi0, coord, alpha) = (0.36, 8.2, 0.25);
    let r = dvorkin_nur_at_alpha(&m, phi0, coord, alpha).unwrap();
    let (a, b, c) = sn_coefficients(m.lambda_n());
    let s_n = a * alpha * alpha + b * alpha + c;
    let (a, b, c) = stau_coefficients(m.lambda_t(), m.grain.poisson);
    let s_tau = a * alpha * alpha + b * alpha + c;
    assert!(close(r.s_n, s_n, 1e-14) && close(r.s_tau, s_tau, 1e-14));
    assert!(close(dn_sn(&m, alpha), s_n, 1e-14));
    let dens = coord * (1.0 - phi0);
    let k = dens * m.cement.oedometric_pa() * s_n / 6.0;
    let g = 0.6 * k + 0.15 * dens * m.cement.shear_pa * s_tau;
    assert!(
        close(r.bulk_pa, k, 1e-14) && close(r.shear_pa, g, 1e-14),
        "{r:?}"
    );
    assert_eq!(
        (r.alpha, r.lambda_n, r.lambda_tau),
        (alpha, m.lambda_n(), m.lambda_t())
    );
    // Hydrate check values of docs/saturation.md: Λ_n = 0.10283, Λ_τ = 0.041971.
    assert!(close(r.lambda_n, 0.10283, 5e-5) && close(r.lambda_tau, 0.041971, 5e-5));
    // k_n^DN = π R M_c S_n in Ẽ_g R.
    let kn = dn_normal_stiffness(&m, alpha);
    assert!(close(
        kn,
        PI * m.cement.oedometric_pa() / m.grain.e_tilde_pa() * s_n,
        1e-14
    ));
}

#[test]
fn saturation_route_equals_the_alpha_route() {
    let m = Materials::HYDRATE;
    for scheme in [DnScheme::Contact, DnScheme::Coating] {
        let r = dvorkin_nur(&m, scheme, 0.38, 6.8, 0.3).unwrap();
        assert_eq!(r.alpha, dn_alpha(scheme, 0.38, 6.8, 0.3));
        assert_eq!(r, dvorkin_nur_at_alpha(&m, 0.38, 6.8, r.alpha).unwrap());
        assert!(r.bulk_pa > 0.0 && r.shear_pa > 0.0);
    }
    // Bounds of S are inclusive.
    assert!(dvorkin_nur(&m, DnScheme::Coating, 0.38, 6.8, 0.0).is_ok());
    assert!(dvorkin_nur(&m, DnScheme::Coating, 0.38, 6.8, 1.0).is_ok());
}

#[test]
fn every_parameter_is_checked_by_name() {
    let m = Materials::HYDRATE;
    let err = |r: cempack_engine::Result<_>| r.map(|_: _| ()).unwrap_err().to_string();
    let dn = |phi0: f64, c: f64, s: f64| dvorkin_nur(&m, DnScheme::Contact, phi0, c, s);
    assert!(err(dn(0.4, 6.0, 1.2)).contains("saturation"));
    assert!(err(dn(0.4, 6.0, -0.1)).contains("saturation"));
    assert!(err(dn(0.0, 6.0, 0.1)).contains("porosity"));
    assert!(err(dn(1.0, 6.0, 0.1)).contains("porosity"));
    assert!(err(dn(-0.2, 6.0, 0.1)).contains("porosity"));
    assert!(err(dn(1.3, 6.0, 0.1)).contains("porosity"));
    assert!(dn(1e-3, 6.0, 0.1).is_ok() && dn(0.999, 6.0, 0.1).is_ok());
    let at = |c: f64, a: f64| dvorkin_nur_at_alpha(&m, 0.4, c, a);
    assert!(err(at(0.0, 0.2)).contains("coordination"));
    assert!(err(at(-2.0, 0.2)).contains("coordination"));
    assert!(err(at(f64::INFINITY, 0.2)).contains("coordination"));
    assert!(err(at(f64::NAN, 0.2)).contains("coordination"));
    assert!(err(at(6.0, -0.1)).contains("alpha"));
    assert!(err(at(6.0, f64::INFINITY)).contains("alpha"));
    assert!(at(6.0, 0.0).is_ok() && at(1e-6, 0.3).is_ok());
    assert!(err(dvorkin_nur_at_alpha(&m, 0.0, 6.0, 0.2)).contains("porosity"));
    let mut bad = m;
    bad.cement.poisson = 0.6;
    assert!(err(dvorkin_nur_at_alpha(&bad, 0.4, 6.0, 0.2)).contains("cement-nu"));
}

#[test]
fn coating_inputs_are_b6_and_eq_15() {
    let phi = 0.63f64;
    let d = 0.02f64;
    let (s0, a0) = dn_coating_alpha(phi, d);
    assert!(close(
        s0,
        phi / (1.0 - phi) * (3.0 * d + 3.0 * d * d + d.powi(3)),
        1e-14
    ));
    assert!(close(a0, (2.0 * d + d * d).sqrt(), 1e-15));
    // (1 + Δ)³ = 1 + S₀(1 − Φ)/Φ inverts it.
    assert!(close(dn_coating_delta(phi, s0).unwrap(), d, 1e-12));
    assert!(close(
        dn_coating_delta(0.5, 1.0).unwrap(),
        2f64.cbrt() - 1.0,
        1e-15
    ));
    assert_eq!(dn_coating_delta(0.6, 0.0).unwrap(), 0.0);
    assert!(dn_coating_delta(0.6, -0.1).is_err() && dn_coating_delta(0.6, 1.1).is_err());
    assert!(dn_coating_delta(1.0, 0.5).is_err() && dn_coating_delta(0.0, 0.5).is_err());
}

/// `cempack dn --eq15` (the paper's reading, Appendix B's end): S is S₀ of eq. (B.6) on the
/// pack's solid fraction 1 − φ₀, so the layer Δ it reports puts back S through (B.6), its
/// α is a₀ = √(2Δ + Δ²) of eq. (15), and K, G are the coating scheme's at that α. Only the
/// coating scheme has such a reading.
#[test]
fn the_eq15_report_reads_s_as_s0_of_b6_on_the_solid_fraction() {
    let m = Materials::default();
    let (porosity, c, s) = (0.36, 8.5, 0.3);
    let r = report(&m, 2, porosity, c, s, true).unwrap();
    assert_eq!(r.dn_saturation, "S0");
    let d = r.delta.expect("eq15 reports Δ");
    let solid = 1.0 - porosity;
    let s_back = solid / porosity * (3.0 * d + 3.0 * d * d + d.powi(3));
    assert!(close(s_back, s, 1e-12), "S₀(Δ = {d}) = {s_back}, not {s}");
    assert!(close(r.alpha, (2.0 * d + d * d).sqrt(), 1e-14));
    let want = dvorkin_nur_at_alpha(&m, porosity, c, r.alpha).unwrap();
    assert!(close(r.bulk_pa, want.bulk_pa, 1e-14) && close(r.shear_pa, want.shear_pa, 1e-14));
    // Without eq15, S is the scheme's own and no Δ is reported.
    let plain = report(&m, 2, porosity, c, s, false).unwrap();
    assert_eq!((plain.dn_saturation.as_str(), plain.delta), ("S", None));
    assert!(close(
        plain.alpha,
        dn_alpha(DnScheme::Coating, porosity, c, s),
        1e-15
    ));
    // The contact scheme has no S₀ reading.
    let e = report(&m, 1, porosity, c, s, true).unwrap_err().to_string();
    assert!(e.contains("eq15") && e.contains("scheme 2"), "{e}");
}
