//! Voigt (eq. 19) and Reuss (eqs. 20–21, corrected) estimates on hand-built networks.

use cempack::bond::BondGeometry;
use cempack::estimates::{
    ReussContact, dry_density, reuss_bulk, reuss_bulk_eq21, reuss_network, velocities_m_s,
    voigt_network, z_tilde,
};
use cempack::network::{Bond, BondNetwork};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;

/// Simple cubic lattice of touching spheres (spacing 2R), 2×2×2 grains in a periodic cell
/// of side 4: 3 bonds per grain, all bonds with (kn, kt) and normal force f_n.
fn cubic(kn: f64, kt: f64, f_n: f64) -> BondNetwork {
    let idx = |x: usize, y: usize, z: usize| (x % 2) * 4 + (y % 2) * 2 + (z % 2);
    let mut bonds = Vec::new();
    for x in 0..2 {
        for y in 0..2 {
            for z in 0..2 {
                for (d, (dx, dy, dz)) in [(1, 0, 0), (0, 1, 0), (0, 0, 1)].into_iter().enumerate() {
                    let mut branch = [0.0; 3];
                    branch[d] = 2.0;
                    let (i, j) = (idx(x, y, z) as u32, idx(x + dx, y + dy, z + dz) as u32);
                    bonds.push(Bond {
                        i: i.min(j),
                        j: i.max(j),
                        branch,
                        geometry: BondGeometry::Gap { h_m: 0.0 },
                        a: 0.1,
                        kn,
                        kt,
                        kr: 0.0,
                        kp: 0.0,
                        f_n,
                        f_t: [0.0; 3],
                        extrapolated: false,
                    });
                }
            }
        }
    }
    BondNetwork {
        n_grains: 8,
        cell: 4.0,
        kept: vec![true; 8],
        bonds,
    }
}

#[test]
fn voigt_on_the_cubic_lattice() {
    // Affine compression is exact on the cubic lattice: K = Σ k_n r²/(9V) = k_n/6 (R = 1).
    let net = cubic(0.3, 0.2, 1e-4);
    let phi = 8.0 * 4.0 / 3.0 * PI / 64.0;
    let v = voigt_network(&net, phi);
    assert!((v.bulk - 0.3 / 6.0).abs() < 1e-14, "{}", v.bulk);
    // r = 2R exactly: the 4R² form is the same number.
    assert!((v.bulk_4r2 - v.bulk).abs() < 1e-15 && (v.shear_4r2 - v.shear).abs() < 1e-15);
    // G^V = (1/V) Σ (k_n/15 + k_t/10) r².
    let g = 24.0 * (0.3 / 15.0 + 0.2 / 10.0) * 4.0 / 64.0;
    assert!((v.shear - g).abs() < 1e-14, "{} {g}", v.shear);
}

#[test]
fn reuss_equals_voigt_on_the_uniform_cubic_lattice() {
    // Equal normal forces and no tangential force: the trial field is exact, K^R = K^V.
    let net = cubic(0.3, 0.2, 1e-4);
    let phi = 8.0 * 4.0 / 3.0 * PI / 64.0;
    let kr = reuss_network(&net);
    assert!(
        (kr / voigt_network(&net, phi).bulk - 1.0).abs() < 1e-12,
        "{kr}"
    );
}

#[test]
fn reuss_below_voigt_with_random_forces_and_eq21_agrees() {
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    let mut net = cubic(1.0, 1.0, 1.0);
    for b in &mut net.bonds {
        b.kn = rng.random_range(0.05..0.3);
        b.kt = rng.random_range(0.5..0.9) * b.kn;
        b.f_n = rng.random_range(0.1..3.0) * 1e-4;
        b.f_t = [0.0, 0.2 * b.f_n * rng.random::<f64>(), 0.0];
    }
    let phi = 8.0 * 4.0 / 3.0 * PI / 64.0;
    let kr = reuss_network(&net);
    let kv = voigt_network(&net, phi).bulk;
    assert!(kr > 0.0 && kr < kv, "K^R = {kr}, K^V = {kv}");
    // Eq. (21) with the corrected Z̃ equals the derived form when r = 2R.
    let c = cempack::estimates::reuss_contacts(&net);
    let mean_kn = c.iter().map(|c| c.kn).sum::<f64>() / c.len() as f64;
    let k21 = reuss_bulk_eq21(net.z(), phi, mean_kn, z_tilde(&c));
    assert!((k21 / kr - 1.0).abs() < 1e-12, "{k21} {kr}");
}

#[test]
fn tangential_forces_enter_through_kn_over_kt() {
    // One contact: Σ = F_N²/k_n + F_T²/k_t. Doubling k_t must halve only the F_T term.
    let c = |kt: f64| ReussContact {
        f_n: 1.0,
        f_t2: 0.09,
        r: 2.0,
        kn: 1.0,
        kt,
    };
    let e1 = 1.0 / reuss_bulk(1.0, &[c(0.5)]);
    let e2 = 1.0 / reuss_bulk(1.0, &[c(1.0)]);
    let p2 = (2.0f64 / 3.0).powi(2);
    assert!((e1 * p2 - (1.0 + 0.18)).abs() < 1e-12 && (e2 * p2 - 1.09).abs() < 1e-12);
    assert!((z_tilde(&[c(0.5)]) - 1.18).abs() < 1e-12);
}

#[test]
fn velocities_and_density() {
    let (vp, vs) = velocities_m_s(4e9, 3e9, 2000.0);
    assert!((vs - (1.5e6f64).sqrt()).abs() < 1e-9 && (vp - (4e6f64).sqrt()).abs() < 1e-9);
    assert!((dry_density(0.4, 0.5, 2500.0, 900.0) - 1680.0).abs() < 1e-9);
}
