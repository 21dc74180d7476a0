//! Invariants on seeded disordered networks: bounds, solver agreement, floppy-mode handling,
//! axis permutation, warm start, cancellation.

#![allow(clippy::needless_range_loop)] // tensor indices read better as C[i][j]

use crate::solver_support;

use cempack::Error;
use cempack::solver::parts::{isotropic, permute};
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

/// The energy functional ½xᵀKx − xᵀb of each strain column (its minimiser is the solution;
/// E(x) − E(x*) = ½‖x − x*‖²_K is the energy error that PCG reduces).
fn energies(
    op: &cempack::solver::parts::Operator,
    b: &[cempack::solver::parts::Block],
    x: &[cempack::solver::parts::Block],
) -> [f64; 6] {
    let mut kx = vec![[0.0; 36]; x.len()];
    op.apply(x, &mut kx);
    let mut e = [0.0; 6];
    for g in 0..x.len() {
        for k in 0..36 {
            e[k % 6] += 0.5 * x[g][k] * kx[g][k] - x[g][k] * b[g][k];
        }
    }
    e
}

/// A network whose normal and tangential stiffnesses change in different proportions (as
/// when G_c moves with c0 fixed) along a slider path: `t` = 0, 1, 2, …
fn moved_network(net: &cempack::network::BondNetwork, t: f64) -> cempack::network::BondNetwork {
    let mut m = net.clone();
    for (k, b) in m.bonds.iter_mut().enumerate() {
        let w = 1.0 + 0.03 * t * (1.0 + (k % 5) as f64 / 4.0);
        b.kn *= w;
        b.kt *= 1.0 + 0.01 * t;
        b.kr *= w;
    }
    m
}

/// The Galerkin warm start never starts with more energy error than the plain warm start
/// (the plain start is one of its candidates), on every strain column; with three previous
/// solutions along a path it starts markedly closer than with one (it extrapolates).
#[test]
fn galerkin_warm_start_lowers_the_starting_energy() {
    use cempack::solver::parts::Operator;
    use cempack::solver::parts::System;
    use cempack::solver::parts::galerkin_start;
    let net = random_network(3, 0.5, 0.7, 1.0, 4);
    let path: Vec<_> = (0..4).map(|t| moved_network(&net, t as f64)).collect();
    let o = SolveOptions {
        warm_history: 3,
        ..opts(Method::Pcg, 1e-10)
    };
    let mut prev = solve(&path[0], &o, None, None).unwrap();
    for p in &path[1..3] {
        prev = solve(p, &o, Some(&prev), None).unwrap();
    }
    assert_eq!(prev.history.len(), 2, "two earlier solutions kept");
    let target = &path[3];
    let exact = solve(target, &opts(Method::Pcg, 1e-10), None, None).unwrap();
    let sys = System::loads(target);
    let op = Operator::new(sys.n(), &sys.elements, 0.0);
    let starts = prev.warm_starts_for(&sys, target.n_grains, 3);
    let e_star = energies(&op, &sys.rhs, &exact.x);
    let e_plain = energies(&op, &sys.rhs, &starts[0]);
    let mut x1 = starts[0].clone();
    galerkin_start(&op, &sys.rhs, &starts[..1], &mut x1);
    let mut x3 = starts[0].clone();
    galerkin_start(&op, &sys.rhs, &starts, &mut x3);
    let (e1, e3) = (energies(&op, &sys.rhs, &x1), energies(&op, &sys.rhs, &x3));
    for q in 0..6 {
        let (dp, d1, d3) = (e_plain[q] - e_star[q], e1[q] - e_star[q], e3[q] - e_star[q]);
        // Round-off of the energies: 1e-12 of |E*|.
        let slack = 1e-12 * e_star[q].abs();
        assert!(
            d1 <= dp + slack,
            "column {q}: Galerkin 1 {d1:e} > plain {dp:e}"
        );
        assert!(
            d3 <= d1 + slack,
            "column {q}: Galerkin 3 {d3:e} > Galerkin 1 {d1:e}"
        );
        assert!(
            d3 < 0.1 * dp,
            "column {q}: Galerkin 3 {d3:e} vs plain {dp:e}"
        );
    }
}

/// Along a slider path the Galerkin warm start needs fewer iterations than the plain one,
/// and both reach the moduli of a cold solve; returning to a parameter already solved
/// (a slider moved back) needs almost none.
#[test]
fn galerkin_warm_start_saves_iterations_along_a_path() {
    let net = random_network(3, 0.5, 0.7, 1.0, 6);
    let path: Vec<_> = (0..4).map(|t| moved_network(&net, t as f64)).collect();
    let run = |hist: usize, nets: &[&cempack::network::BondNetwork]| {
        let o = SolveOptions {
            warm_history: hist,
            ..opts(Method::Pcg, 1e-8)
        };
        let mut s = solve(nets[0], &o, None, None).unwrap();
        for n in &nets[1..] {
            s = solve(n, &o, Some(&s), None).unwrap();
        }
        s
    };
    let forward: Vec<_> = path.iter().collect();
    let (plain, gal) = (run(0, &forward), run(3, &forward));
    let cold = solve(&path[3], &opts(Method::Pcg, 1e-8), None, None).unwrap();
    assert!(
        gal.report.iterations < plain.report.iterations,
        "Galerkin {} vs plain {}",
        gal.report.iterations,
        plain.report.iterations
    );
    for s in [&plain, &gal] {
        assert!(s.report.converged && s.report.rel_residual <= 1e-8);
        assert!((s.iso.shear - cold.iso.shear).abs() < 1e-6 * cold.iso.shear);
        assert!((s.iso.bulk - cold.iso.bulk).abs() < 1e-6 * cold.iso.bulk);
    }
    let back = run(3, &[&path[0], &path[1], &path[0]]);
    assert!(
        back.report.iterations <= 3,
        "{} iterations back at a solved point",
        back.report.iterations
    );
    assert!(back.report.rel_residual <= 1e-8);
}

#[test]
fn a_warm_history_above_the_maximum_is_rejected() {
    let net = random_network(2, 0.5, 0.8, 1.0, 2);
    let o = SolveOptions {
        warm_history: cempack::solver::MAX_WARM_HISTORY + 1,
        ..opts(Method::Pcg, 1e-8)
    };
    let e = solve(&net, &o, None, None).unwrap_err().to_string();
    assert!(e.contains("warm-history"), "{e}");
}
