//! Warm-start shortcuts of the moduli solve give the cold result to the tolerance.
//!
//! * Back at an already solved point, the Galerkin start over the last solutions meets the
//!   tolerance by itself: PCG is skipped (0 iterations) after one product confirms the
//!   true residual, and K, G and the tensor equal a cold solve's to the tolerance.
//! * The skip is refused when the residual from the Galerkin products is not the true one
//!   (a wrong K x is caught by the confirming product), and when the start does not meet
//!   the tolerance (a new point runs PCG).

use crate::solver_support;

use cempack::scenario::{Engine, Fidelity, References, Scenario};
use cempack::solver::parts::Operator;
use cempack::solver::parts::System;
use cempack::solver::parts::{converged_start, galerkin_start};
use cempack::solver::{SolveOptions, solve};
use solver_support::random_network;

/// Largest entry difference of two tensors relative to the largest entry of `b`.
fn tensor_gap(a: &[[f64; 6]; 6], b: &[[f64; 6]; 6]) -> f64 {
    let scale = b.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    let d = a
        .iter()
        .flatten()
        .zip(b.iter().flatten())
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    d / scale
}

/// Engine: c0 1 → 0.9 → 1 → 0.9. The third and fourth updates return to solved points:
/// 0 PCG iterations, a true residual within the tolerance, and the moduli of a fresh
/// engine's cold solve (tensor entries within 1e-6 of the largest: the residual is 1e-8,
/// the tensor error is of the order of the energy error, far below).
#[test]
fn back_at_a_solved_point_skips_pcg_with_the_cold_moduli() {
    let level = Fidelity::OneSample { tol: 1e-8 };
    let at = |c0: f64| Scenario {
        c0,
        references: References {
            uncemented: false,
            ..References::default()
        },
        ..Scenario::default()
    };
    let mut e = Engine::new();
    let first = e.evaluate(&at(1.0), level, None).unwrap();
    let moved = e.evaluate(&at(0.9), level, None).unwrap();
    assert!(
        moved.solver.as_ref().unwrap().iterations > 0,
        "a new point runs PCG"
    );
    for (c0, before) in [(1.0, &first), (0.9, &moved)] {
        let back = e.evaluate(&at(c0), level, None).unwrap();
        let rep = back.solver.as_ref().unwrap();
        assert_eq!(rep.iterations, 0, "c0 {c0}: back at a solved point");
        assert!(rep.converged && rep.rel_residual <= 1e-8, "{rep:?}");
        let cold = Engine::new().evaluate(&at(c0), level, None).unwrap();
        for (name, w, c) in [
            ("K", back.values.bulk_pa, cold.values.bulk_pa),
            ("G", back.values.shear_pa, cold.values.shear_pa),
            ("K (earlier)", before.values.bulk_pa, cold.values.bulk_pa),
        ] {
            let (w, c) = (w.unwrap(), c.unwrap());
            assert!((w - c).abs() <= 1e-7 * c, "c0 {c0}: {name} {w} vs cold {c}");
        }
        let gap = tensor_gap(
            &back.values.elastic_tensor_pa.unwrap(),
            &cold.values.elastic_tensor_pa.unwrap(),
        );
        assert!(gap <= 1e-6, "c0 {c0}: tensor differs from cold by {gap:e}");
    }
}

/// `converged_start` on a random network: the exact solution with its true K x is
/// accepted (0 iterations); the same start with a K x that is not its own (K of the
/// solution of another network) is rejected by the confirming product; a start that is
/// off (the other network's solution, with its true K x) is rejected by the first check.
#[test]
fn converged_start_confirms_the_true_residual() {
    let net = random_network(4, 0.05, 0.9, 1.0, 11);
    let mut other = net.clone();
    for b in &mut other.bonds {
        b.kn *= 1.3;
        b.kr *= 0.7;
    }
    let o = SolveOptions::default();
    let sol = solve(&net, &o, None, None).unwrap();
    let sol_other = solve(&other, &o, None, None).unwrap();
    let sys = System::loads(&net);
    assert_eq!(sys.grain_of, sol.grain_of, "same rows");
    let op = Operator::new(sys.n(), &sys.elements, 0.0);
    let kx_of = |x: &[[f64; 36]]| {
        let mut y = vec![[0.0; 36]; sys.n()];
        op.apply(x, &mut y);
        y
    };
    let (b, s) = (&sys.rhs, &sys.load_scale);
    let exact = converged_start(&op, b, s, &sol.x, &kx_of(&sol.x), &o, 0);
    let exact = exact.expect("the converged solution is accepted");
    assert_eq!(exact.iterations, 0);
    assert!(exact.rel_residual <= o.tol, "{exact:?}");
    let off = &sol_other.x;
    let lie = converged_start(&op, b, s, off, &kx_of(&sol.x), &o, 0);
    assert!(
        lie.is_none(),
        "a wrong K x must be caught by the true residual"
    );
    let honest = converged_start(&op, b, s, off, &kx_of(off), &o, 0);
    assert!(
        honest.is_none(),
        "another network's solution is not converged here"
    );
    // The Galerkin start over [solution] returns its own K x: accepted as converged.
    let mut x = vec![[0.0; 36]; sys.n()];
    let kx = galerkin_start(&op, b, std::slice::from_ref(&sol.x), &mut x).expect("a start");
    assert!(converged_start(&op, b, s, &x, &kx, &o, 0).is_some());
}

/// `BondNetwork::set_c0` makes, bit for bit, the network the builder makes at that c0
/// (the engine's c0 moves skip the rebuild), for every bond model kind.
#[test]
fn set_c0_is_the_builders_network_at_that_c0() {
    use cempack::bond::BondModelKind;
    use cempack::network::NetworkBuilder;
    use cempack::pack::{NeighborList, neighbors::DEFAULT_CAP};
    let s = Scenario::default();
    let pack = cempack::assets::default_pack();
    let nl = NeighborList::build(&pack, DEFAULT_CAP).unwrap();
    let mut b = NetworkBuilder::new(&pack, &nl).unwrap();
    for kind in [BondModelKind::Fit, BondModelKind::Table] {
        let model = kind.build();
        let mut net = b
            .build(s.morphology, &s.materials, model.as_ref(), 1.0)
            .unwrap()
            .0;
        for c0 in [0.9, 0.0, 0.37] {
            let built = b
                .build(s.morphology, &s.materials, model.as_ref(), c0)
                .unwrap()
                .0;
            assert_ne!(net, built, "{kind:?} c0 {c0}: the move changes the network");
            net.set_c0(c0);
            assert_eq!(net, built, "{kind:?} c0 {c0}");
        }
    }
}

/// Engine moves that reuse the last network (c0 alone) or must rebuild it (α, G_c, the
/// bond model): each result equals a fresh engine's to the tolerance, so the cached
/// network and topology are replaced when the move changes them.
#[test]
fn engine_network_cache_follows_the_moves() {
    use cempack::bond::BondModelKind;
    use cempack::network::Morphology;
    let level = Fidelity::OneSample { tol: 1e-8 };
    let base = Scenario {
        references: References {
            uncemented: false,
            ..References::default()
        },
        ..Scenario::default()
    };
    let mut gc = Scenario {
        c0: 0.8,
        ..base.clone()
    };
    gc.materials.cement.shear_pa *= 1.2;
    let path = [
        base.clone(),
        Scenario {
            c0: 0.8,
            ..base.clone()
        },
        gc.clone(),
        Scenario {
            model: BondModelKind::Table,
            ..gc.clone()
        },
        Scenario {
            morphology: Morphology::Bridging {
                alpha: 0.3,
                h0_d: 0.02,
            },
            ..gc
        },
    ];
    let mut e = Engine::new();
    let mut last_k = 0.0;
    for (k, sc) in path.iter().enumerate() {
        let got = e.evaluate(sc, level, None).unwrap();
        let fresh = Engine::new().evaluate(sc, level, None).unwrap();
        let (kg, kf) = (got.values.bulk_pa.unwrap(), fresh.values.bulk_pa.unwrap());
        let (gg, gf) = (got.values.shear_pa.unwrap(), fresh.values.shear_pa.unwrap());
        assert!(
            (kg - kf).abs() <= 1e-7 * kf,
            "step {k}: K {kg} vs fresh {kf}"
        );
        assert!(
            (gg - gf).abs() <= 1e-7 * gf,
            "step {k}: G {gg} vs fresh {gf}"
        );
        let gap = tensor_gap(
            &got.values.elastic_tensor_pa.unwrap(),
            &fresh.values.elastic_tensor_pa.unwrap(),
        );
        assert!(
            gap <= 1e-6,
            "step {k}: tensor differs from fresh by {gap:e}"
        );
        let mut a = got.values.network.clone();
        let mut b = fresh.values.network.clone();
        (a.time_ms, b.time_ms) = (0.0, 0.0);
        assert_eq!(a, b, "step {k}: network statistics");
        assert!(
            (kg - last_k).abs() > 1e-3 * kf,
            "step {k}: the move changes K"
        );
        last_k = kg;
    }
}
