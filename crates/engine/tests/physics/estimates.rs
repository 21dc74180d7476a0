//! Voigt (eq. 19), Reuss (eqs. 20–21, corrected), velocities and density: values by hand,
//! the eq. (21) form equal to the energy form when every contact is at r = 2R, and the
//! guards against contacts without force.

use cempack_engine::bond::BondGeometry;
use cempack_engine::estimates::{
    ReussContact, dry_density, reuss_bulk, reuss_bulk_eq21, reuss_contacts, reuss_network,
    velocities_m_s, voigt_bulk, voigt_bulk_4r2, voigt_network, voigt_shear, voigt_shear_4r2,
    z_tilde,
};
use cempack_engine::network::{Bond, BondNetwork};
use std::f64::consts::PI;

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

#[test]
fn voigt_formulas_of_eq_19() {
    // K^V = z Φ ⟨k_n r²⟩/(24π), G^V = z Φ/(8π) [⟨k_n r²⟩/5 + 3⟨k_t r²⟩/10].
    assert!(close(
        voigt_bulk(6.0, 0.6, 4.0),
        6.0 * 0.6 * 4.0 / (24.0 * PI),
        1e-15
    ));
    assert!(close(
        voigt_shear(6.0, 0.6, 4.0, 2.0),
        6.0 * 0.6 / (8.0 * PI) * (4.0 / 5.0 + 0.6),
        1e-15
    ));
    // The 4R² forms: K^V ≈ z Φ ⟨k_n⟩/(6π), G^V ≈ z Φ/(2π) [⟨k_n⟩/5 + 3⟨k_t⟩/10].
    assert!(close(
        voigt_bulk_4r2(5.0, 0.62, 0.3),
        5.0 * 0.62 * 0.3 / (6.0 * PI),
        1e-15
    ));
    assert!(close(
        voigt_shear_4r2(5.0, 0.62, 0.3, 0.2),
        5.0 * 0.62 / (2.0 * PI) * (0.3 / 5.0 + 0.3 * 0.2),
        1e-15
    ));
}

fn bond(i: u32, j: u32, branch: [f64; 3], kn: f64, kt: f64, f_n: f64, f_t: [f64; 3]) -> Bond {
    Bond {
        i,
        j,
        branch,
        geometry: BondGeometry::Gap { h_m: 0.0 },
        a: 0.1,
        kn,
        kt,
        kr: 0.0,
        kp: 0.0,
        f_n,
        f_t,
        extrapolated: false,
    }
}

/// Four grains, three bonds of different lengths and stiffnesses, in a cell of side 5.
fn net() -> BondNetwork {
    BondNetwork {
        n_grains: 4,
        cell: 5.0,
        kept: vec![true; 4],
        bonds: vec![
            bond(0, 1, [2.0, 0.0, 0.0], 0.2, 0.1, 0.01, [0.0, 0.002, 0.0]),
            bond(1, 2, [0.0, 2.1, 0.0], 0.4, 0.3, 0.0, [0.0; 3]),
            bond(2, 3, [0.0, 1.2, 1.6], 0.3, 0.25, 0.02, [0.003, 0.0, -0.004]),
        ],
    }
}

#[test]
fn voigt_of_a_network_averages_over_its_bonds() {
    let n = net();
    let r2 = [4.0, 2.1 * 2.1, 1.2 * 1.2 + 1.6 * 1.6];
    let kn = [0.2, 0.4, 0.3];
    let kt = [0.1, 0.3, 0.25];
    let knr2 = (0..3).map(|b| kn[b] * r2[b]).sum::<f64>() / 3.0;
    let ktr2 = (0..3).map(|b| kt[b] * r2[b]).sum::<f64>() / 3.0;
    let z = 2.0 * 3.0 / 4.0;
    let v = voigt_network(&n, 0.6);
    assert!(close(v.bulk, voigt_bulk(z, 0.6, knr2), 1e-14), "{v:?}");
    assert!(close(v.shear, voigt_shear(z, 0.6, knr2, ktr2), 1e-14));
    assert!(close(v.bulk_4r2, voigt_bulk_4r2(z, 0.6, 0.3), 1e-14));
    assert!(close(
        v.shear_4r2,
        voigt_shear_4r2(z, 0.6, 0.3, 0.65 / 3.0),
        1e-14
    ));
    let empty = BondNetwork {
        bonds: vec![],
        ..net()
    };
    let v = voigt_network(&empty, 0.6);
    assert_eq!(
        (v.bulk, v.shear, v.bulk_4r2, v.shear_4r2),
        (0.0, 0.0, 0.0, 0.0)
    );
}

fn contact(f_n: f64, f_t2: f64, r: f64, kn: f64, kt: f64) -> ReussContact {
    ReussContact {
        f_n,
        f_t2,
        r,
        kn,
        kt,
    }
}

#[test]
fn reuss_bound_is_the_complementary_energy_bound() {
    // K^R = V P²/Σ(F_N²/k_n + |F_T|²/k_t), P = Σ F_N r/(3V).
    let c = [
        contact(0.01, 4e-6, 2.0, 0.2, 0.1),
        contact(0.02, 0.0, 1.99, 0.3, 0.2),
        contact(0.005, 1e-6, 2.0, 0.1, 0.05),
    ];
    let v = 30.0;
    let p = (0.01 * 2.0 + 0.02 * 1.99 + 0.005 * 2.0) / (3.0 * v);
    let e = 1e-4 / 0.2 + 4e-6 / 0.1 + 4e-4 / 0.3 + 2.5e-5 / 0.1 + 1e-6 / 0.05;
    assert!(close(reuss_bulk(v, &c), v * p * p / e, 1e-14));
    // A contact without normal force carries nothing, even with zero stiffness.
    let mut more = c.to_vec();
    more.push(contact(0.0, 0.0, 2.0, 0.0, 0.0));
    more.push(contact(-0.01, 1.0, 2.0, 0.1, 0.1));
    assert!(close(reuss_bulk(v, &more), reuss_bulk(v, &c), 1e-15));
    // No tangential force: no tangential compliance, whatever k_t (zero included).
    let no_t = [contact(0.01, 0.0, 2.0, 0.2, 0.0)];
    let want = v * (0.02 / (3.0 * v)).powi(2) / (1e-4 / 0.2);
    assert!(close(reuss_bulk(v, &no_t), want, 1e-14));
    assert_eq!(reuss_bulk(v, &[]), 0.0);
    assert_eq!(reuss_bulk(0.0, &c), 0.0);
    assert_eq!(reuss_bulk(-1.0, &c), 0.0);
}

#[test]
fn eq_21_equals_the_energy_form_at_r_equal_2r() {
    // With r = 2R for every contact, K^R = z_c Φ ⟨k_n⟩_c/(6π Z̃), z_c = 2N_c/N, Φ = N(4π/3)/V.
    let c = [
        contact(0.01, 4e-6, 2.0, 0.2, 0.1),
        contact(0.02, 0.0, 2.0, 0.3, 0.2),
        contact(0.005, 1e-6, 2.0, 0.1, 0.05),
        contact(0.0, 0.0, 2.0, 0.5, 0.5),
    ];
    let (n, v) = (7.0, 60.0);
    let z_c = 2.0 * 3.0 / n;
    let phi = n * 4.0 * PI / 3.0 / v;
    let zt = z_tilde(&c);
    let eq21 = reuss_bulk_eq21(z_c, phi, 0.2, zt);
    assert!(
        close(eq21, reuss_bulk(v, &c), 1e-13),
        "{eq21} vs {}",
        reuss_bulk(v, &c)
    );
    // Z̃ = (⟨k_n⟩/⟨F_N⟩²) ⟨(F_N²/k_n)[1 + (k_n/k_t) F_T²/F_N²]⟩ over contacts with force.
    let e = (1e-4 / 0.2 + 4e-6 / 0.1 + 4e-4 / 0.3 + 2.5e-5 / 0.1 + 1e-6 / 0.05) / 3.0;
    let f = 0.035 / 3.0;
    assert!(close(zt, 0.2 * e / (f * f), 1e-13));
    assert_eq!(z_tilde(&[contact(0.0, 0.0, 2.0, 1.0, 1.0)]), 0.0);
    assert_eq!(z_tilde(&[]), 0.0);
}

#[test]
fn reuss_contacts_are_the_bonds_with_force() {
    let n = net();
    let c = reuss_contacts(&n);
    assert_eq!(c.len(), 2);
    assert_eq!(c[0], contact(0.01, 4e-6, 2.0, 0.2, 0.1));
    assert!(close(c[1].f_t2, 9e-6 + 16e-6, 1e-15));
    assert!(close(c[1].r, 2.0, 1e-15));
    assert_eq!((c[1].f_n, c[1].kn, c[1].kt), (0.02, 0.3, 0.25));
    assert!(close(reuss_network(&n), reuss_bulk(125.0, &c), 1e-15));
    assert!(reuss_network(&n) > 0.0);
}

#[test]
fn velocities_and_density() {
    let (vp, vs) = velocities_m_s(3.0e9, 1.5e9, 2000.0);
    assert!(close(vp, (5.0e9f64 / 2000.0).sqrt(), 1e-15));
    assert!(close(vs, (1.5e9f64 / 2000.0).sqrt(), 1e-15));
    // ρ = (1 − φ₀) ρ_g + S φ₀ ρ_c.
    assert!(close(
        dry_density(0.4, 0.25, 2500.0, 900.0),
        0.6 * 2500.0 + 0.1 * 900.0,
        1e-15
    ));
    assert!(close(
        dry_density(0.3, 0.0, 2650.0, 900.0),
        0.7 * 2650.0,
        1e-15
    ));
}
