//! Hard cases of the moduli solver on hand-built networks, each with its documented expected
//! behaviour.

use crate::solver_support;

use cempack::solver::parts::isotropic;
use cempack::solver::{Method, SolveOptions, solve};
use solver_support::*;

fn opts(method: Method) -> SolveOptions {
    SolveOptions {
        method,
        tol: 1e-9,
        ..SolveOptions::default()
    }
}

/// An island (an FCC cluster of 2×2×2 cells inside a cell 4 times wider) carries no stress:
/// K = G = 0 exactly, with the reason in the report, and nothing is NaN.
#[test]
fn non_percolating_network_reports_zero_moduli_with_a_reason() {
    let a_lat = 2.0 * 2f64.sqrt();
    let pos = fcc_positions(2, a_lat);
    let cell = 8.0 * a_lat;
    let net = pairs_within(&pos, cell, 2.1, |_, _, _| Some((0.2, 0.15, 0.002, 0.0015)));
    assert!(!net.bonds.is_empty());
    for method in [Method::Pcg, Method::Direct] {
        let s = solve(&net, &opts(method), None, None).unwrap();
        assert_eq!(s.percolation_dims, 0);
        assert_eq!((s.iso.bulk, s.iso.shear), (0.0, 0.0));
        assert!(!s.iso.poisson.is_nan() && !s.iso.g_over_k.is_nan() && !s.iso.anisotropy.is_nan());
        let note = s.report.note.clone().unwrap_or_default();
        assert!(note.contains("does not percolate"), "{note}");
    }
}

/// No bonds at all: K = G = 0 and a note, not an error or NaN.
#[test]
fn empty_network_reports_zero_moduli() {
    let net = network(10, 20.0, Vec::new());
    let s = solve(&net, &opts(Method::Pcg), None, None).unwrap();
    assert_eq!((s.iso.bulk, s.iso.shear), (0.0, 0.0));
    assert!(s.report.note.unwrap().contains("no bonds"));
}

/// A single chain along x wraps the cell in one direction only: C11 = k_n/s for the chain's
/// share of the volume, every other stiffness ~0, and the report says it is degenerate.
#[test]
fn network_percolating_in_one_direction_is_flagged() {
    let s = 2.0;
    let m = 5;
    let bonds = (0..m)
        .map(|i| bond(i, (i + 1) % m, [s, 0.0, 0.0], (0.3, 0.2, 0.0, 0.0)))
        .collect();
    let net = network(m, m as f64 * s, bonds);
    let sol = solve(&net, &opts(Method::Pcg), None, None).unwrap();
    assert_eq!(sol.percolation_dims, 1);
    assert!(sol.report.note.unwrap().contains("1 direction"));
    let v = net.cell.powi(3);
    // One chain of m bonds: C11 = m k_n s² / V.
    let c11 = m as f64 * 0.3 * s * s / v;
    assert!(
        (sol.tensor[0][0] - c11).abs() < 1e-8 * c11,
        "{} vs {c11}",
        sol.tensor[0][0]
    );
    assert!(sol.tensor[1][1].abs() < 1e-8 * c11);
}

/// Near isostaticity (z* close to 4) with c0 = 0: G becomes a small fraction of G^V but stays
/// finite and the solve converges; angular stiffness (c0 = 1) raises G markedly (section 3.4.1:
/// G1/G0 grows as z* → 4), while K moves much less.
#[test]
fn near_isostatic_network_without_angular_stiffness_has_small_finite_shear_modulus() {
    // keep = 0.4 of the 12 FCC neighbours: z ≈ 4.8 before pruning.
    let net0 = random_network(4, 0.6, 0.4, 0.0, 21);
    let net1 = random_network(4, 0.6, 0.4, 1.0, 21);
    let zs = net0.z_star();
    assert!(zs > 4.0 && zs < 5.0, "z* = {zs}");
    let s0 = solve(&net0, &opts(Method::Pcg), None, None).unwrap();
    let s1 = solve(&net1, &opts(Method::Pcg), None, None).unwrap();
    assert!(
        s0.report.converged && s0.report.rel_residual <= 1e-9,
        "{:?}",
        s0.report
    );
    let gv = isotropic(&affine_tensor(&net0)).shear;
    let g0 = s0.iso.shear;
    assert!(g0 > 1e-4 * gv && g0 < 0.5 * gv, "G0/G^V = {}", g0 / gv);
    assert!(s1.iso.shear > 1.2 * g0, "G1/G0 = {}", s1.iso.shear / g0);
    assert!(
        s1.iso.bulk / s0.iso.bulk < s1.iso.shear / g0,
        "K less sensitive to c0 than G"
    );
    // The direct solver agrees (G is small: compare relative to G itself).
    let d = solve(&net0, &opts(Method::Direct), None, None).unwrap();
    assert!(
        (d.iso.shear - g0).abs() < 1e-5 * g0,
        "direct G {} vs PCG {g0}",
        d.iso.shear
    );
}

/// Very soft and very stiff bonds side by side (stiffness ratio 1e6, as between tiny gap bonds
/// and wide contacts): PCG still converges to the tolerance and agrees with Cholesky.
#[test]
fn widely_spread_bond_stiffnesses_converge() {
    let mut net = random_network(3, 0.5, 0.7, 1.0, 8);
    for (k, b) in net.bonds.iter_mut().enumerate() {
        if k % 3 == 0 {
            b.kn *= 1e-6;
            b.kt *= 1e-6;
            b.kr *= 1e-6;
            b.kp *= 1e-6;
        }
    }
    let p = solve(&net, &opts(Method::Pcg), None, None).unwrap();
    let d = solve(&net, &opts(Method::Direct), None, None).unwrap();
    assert!(p.report.converged, "{:?}", p.report);
    assert!((p.iso.bulk - d.iso.bulk).abs() < 1e-6 * d.iso.bulk);
    assert!((p.iso.shear - d.iso.shear).abs() < 1e-6 * d.iso.shear);
}
