//! The reported residual is honest: a solve is `converged` only if the true relative
//! residual ‖b − Kx‖/‖b‖ recomputed at the end meets the tolerance (PCG restarts from its
//! iterate when round-off drift leaves the true residual above it), and tolerances below
//! the round-off floor of the residual ([`cempack::solver::MIN_TOL`]) are refused instead
//! of reported as met.

use cempack::network::NetworkBuilder;
use cempack::pack::{NeighborList, neighbors::DEFAULT_CAP};
use cempack::solver::{MIN_TOL, Preconditioner, SolveOptions, check_tol, solve};

/// The default scenario's network on the embedded pack (N = 4000).
fn default_network() -> cempack::network::BondNetwork {
    let s = cempack::scenario::Scenario::default();
    let pack = cempack::assets::default_pack();
    let nl = NeighborList::build(&pack, DEFAULT_CAP).unwrap();
    let mut b = NetworkBuilder::new(&pack, &nl).unwrap();
    let model = s.model.build();
    b.build(s.morphology, &s.materials, model.as_ref(), s.c0)
        .unwrap()
        .0
}

#[test]
fn converged_means_the_true_residual_meets_the_tolerance() {
    let net = default_network();
    for p in [
        Preconditioner::BlockJacobi,
        Preconditioner::TwoLevel,
        Preconditioner::Sgs,
        Preconditioner::DeflatedSgs,
    ] {
        for tol in [1e-4, 1e-8, MIN_TOL] {
            let o = SolveOptions {
                preconditioner: p,
                tol,
                ..SolveOptions::default()
            };
            let r = solve(&net, &o, None, None).unwrap().report;
            assert!(
                r.converged && r.rel_residual <= tol && r.iterations < o.max_iter,
                "{p:?} tol {tol}: converged {} residual {:e} after {} it.",
                r.converged,
                r.rel_residual,
                r.iterations
            );
        }
    }
    // A cap too small to converge is reported as such, with its true residual.
    let o = SolveOptions {
        max_iter: 3,
        ..SolveOptions::default()
    };
    let r = solve(&net, &o, None, None).unwrap().report;
    assert!(!r.converged && r.rel_residual > o.tol && r.iterations == 3);
}

#[test]
fn tolerances_below_the_round_off_floor_are_refused() {
    assert!(check_tol(MIN_TOL).is_ok() && check_tol(0.5).is_ok());
    for bad in [MIN_TOL / 2.0, 1e-16, 0.0, 1.0, f64::NAN, -1e-8] {
        let e = check_tol(bad).unwrap_err().to_string();
        assert!(e.contains("tol"), "{bad}: {e}");
    }
    let net = default_network();
    let o = SolveOptions {
        tol: 1e-12,
        ..SolveOptions::default()
    };
    assert!(solve(&net, &o, None, None).is_err());
}
