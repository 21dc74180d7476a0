//! Invariants on seeded disordered networks: bounds, solver agreement, floppy-mode handling,
//! axis permutation, warm start, cancellation (issue 4).

#![allow(clippy::needless_range_loop)] // tensor indices read better as C[i][j]

mod solver_support;

use cempack::Error;
use cempack::solver::tensor::{isotropic, permute};
use cempack::solver::{Method, SolveOptions, Translations, solve};
use solver_support::*;
use std::sync::atomic::AtomicBool;

fn opts(method: Method, tol: f64) -> SolveOptions {
    SolveOptions {
        method,
        tol,
        ..SolveOptions::default()
    }
}

/// K ≤ K^V and G ≤ G^V on every network: C^V − C is positive semi-definite (the affine field
/// is a trial field of the minimum potential energy principle), so its isotropic projection
/// is too. Checked on several seeds, with and without angular stiffness.
#[test]
fn moduli_never_exceed_the_voigt_bound() {
    for seed in 0..4 {
        for c0 in [0.0, 1.0] {
            let net = random_network(2, 0.5, 0.75, c0, seed);
            let sol = solve(&net, &opts(Method::Pcg, 1e-10), None, None).unwrap();
            let v = isotropic(&affine_tensor(&net));
            assert!(
                sol.iso.bulk <= v.bulk * (1.0 + 1e-9),
                "seed {seed}: K {} > K^V {}",
                sol.iso.bulk,
                v.bulk
            );
            assert!(
                sol.iso.shear <= v.shear * (1.0 + 1e-9),
                "seed {seed}: G {} > G^V {}",
                sol.iso.shear,
                v.shear
            );
            assert!(
                sol.iso.bulk > 0.0 && sol.iso.shear > 0.0,
                "seed {seed}: rigid network has K, G > 0"
            );
            // Non-affine relaxation lowers G much more than K on disordered networks.
            assert!(sol.iso.shear < v.shear * 0.999, "seed {seed}: G relaxes");
        }
    }
}

/// Direct Cholesky and PCG agree on K, G and every tensor entry to the requested tolerance
/// (a residual 1e-10 bounds the energy error by about its square times the condition
/// number; 1e-7 relative to C11 is a safe margin).
#[test]
fn direct_and_iterative_solvers_agree() {
    let net = random_network(3, 0.5, 0.7, 1.0, 42);
    let p = solve(&net, &opts(Method::Pcg, 1e-10), None, None).unwrap();
    let d = solve(&net, &opts(Method::Direct, 1e-10), None, None).unwrap();
    assert!(p.report.converged && p.report.rel_residual <= 1e-10);
    assert!(
        d.report.rel_residual < 1e-9,
        "direct residual {}",
        d.report.rel_residual
    );
    let scale = p.tensor[0][0];
    for i in 0..6 {
        for j in 0..6 {
            assert!(
                (p.tensor[i][j] - d.tensor[i][j]).abs() < 1e-7 * scale,
                "C{i}{j}"
            );
        }
    }
}

/// With c0 = 0 the 2-bond grains spin freely. K and G must not depend on the handling:
/// projection vs pinning of the translations, pseudo-inverse (no shift) vs shifts of 1e-12
/// and 1e-9, and the direct solver with two shifts.
#[test]
fn moduli_do_not_depend_on_the_floppy_mode_handling() {
    let net = random_network(3, 0.6, 0.55, 0.0, 5);
    let reference = solve(&net, &opts(Method::Pcg, 1e-10), None, None).unwrap();
    assert!(
        reference.report.floppy_modes > 0,
        "this network has spinning 2-bond grains"
    );
    let variants = [
        SolveOptions {
            translations: Translations::Pin,
            ..opts(Method::Pcg, 1e-10)
        },
        SolveOptions {
            shift: 1e-12,
            ..opts(Method::Pcg, 1e-10)
        },
        SolveOptions {
            shift: 1e-9,
            ..opts(Method::Pcg, 1e-10)
        },
        SolveOptions {
            shift: 1e-12,
            ..opts(Method::Direct, 1e-10)
        },
        SolveOptions {
            shift: 1e-9,
            ..opts(Method::Direct, 1e-10)
        },
    ];
    for v in variants {
        let s = solve(&net, &v, None, None).unwrap();
        // A shift s perturbs the moduli by O(s × stiffness ratio); 1e-6 relative covers 1e-9.
        let (k, g) = (reference.iso.bulk, reference.iso.shear);
        assert!(
            (s.iso.bulk - k).abs() < 1e-6 * k,
            "{v:?}: K {} vs {k}",
            s.iso.bulk
        );
        assert!(
            (s.iso.shear - g).abs() < 1e-6 * g,
            "{v:?}: G {} vs {g}",
            s.iso.shear
        );
    }
}

/// Relabelling the axes (x' = y, y' = z, z' = x) of the network permutes the tensor.
#[test]
fn permuting_the_axes_permutes_the_tensor() {
    let net = random_network(2, 0.5, 0.8, 1.0, 9);
    let perm = [1, 2, 0];
    let mut pnet = net.clone();
    for b in &mut pnet.bonds {
        let r = b.branch;
        b.branch = [r[perm[0]], r[perm[1]], r[perm[2]]];
    }
    let a = solve(&net, &opts(Method::Pcg, 1e-10), None, None).unwrap();
    let b = solve(&pnet, &opts(Method::Pcg, 1e-10), None, None).unwrap();
    let expect = permute(&a.tensor, perm);
    for i in 0..6 {
        for j in 0..6 {
            assert!(
                (b.tensor[i][j] - expect[i][j]).abs() < 1e-8 * a.tensor[0][0],
                "C{i}{j}"
            );
        }
    }
    assert!((a.iso.bulk - b.iso.bulk).abs() < 1e-8 * a.iso.bulk);
}

/// A warm start from the solution of a slightly different network reaches the same tolerance
/// in fewer iterations and gives the same moduli.
#[test]
fn warm_start_saves_iterations() {
    let net = random_network(3, 0.5, 0.7, 1.0, 1);
    let cold = solve(&net, &opts(Method::Pcg, 1e-8), None, None).unwrap();
    let mut moved = net.clone();
    for b in &mut moved.bonds {
        b.kn *= 1.02;
        b.kt *= 1.01;
    }
    let cold2 = solve(&moved, &opts(Method::Pcg, 1e-8), None, None).unwrap();
    let warm = solve(&moved, &opts(Method::Pcg, 1e-8), Some(&cold), None).unwrap();
    assert!(
        warm.report.iterations < cold2.report.iterations,
        "warm {} vs cold {}",
        warm.report.iterations,
        cold2.report.iterations
    );
    assert!((warm.iso.shear - cold2.iso.shear).abs() < 1e-6 * cold2.iso.shear);
}

#[test]
fn a_raised_cancel_flag_stops_the_solve() {
    let net = random_network(2, 0.5, 0.8, 1.0, 2);
    let flag = AtomicBool::new(true);
    let r = solve(&net, &opts(Method::Pcg, 1e-10), None, Some(&flag));
    assert!(matches!(r, Err(Error::Cancelled)), "{r:?}");
}
