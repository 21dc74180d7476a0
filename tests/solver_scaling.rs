//! Size scaling of the PCG solver (ignored: run with
//! `cargo test --release --test solver_scaling -- --ignored --nocapture`).

mod solver_support;

use cempack::solver::{Method, SolveOptions, solve};
use solver_support::*;
use std::time::Instant;

/// Disordered FCC-based networks of 4000 and 32 000 grains: the solve reaches 1e-8, the
/// iteration count grows slowly with N and the time about linearly with the bonds × iterations.
#[test]
#[ignore]
fn pcg_scales_to_32000_grains() {
    for m in [10usize, 20] {
        let t = Instant::now();
        let net = random_network_fast(m, 0.5, 0.7, 1.0, 1);
        let build = t.elapsed().as_secs_f64() * 1e3;
        let o = SolveOptions {
            method: Method::Pcg,
            tol: 1e-8,
            ..SolveOptions::default()
        };
        let s = solve(&net, &o, None, None).unwrap();
        println!(
            "N = {} kept {} bonds {}: build {build:.0} ms, solve {:.0} ms, {} it, res {:.1e}, K {:.4e} G {:.4e}",
            net.n_grains,
            s.report.n_grains,
            s.report.n_bonds,
            s.report.time_ms,
            s.report.iterations,
            s.report.rel_residual,
            s.iso.bulk,
            s.iso.shear
        );
        assert!(s.report.converged && s.report.rel_residual <= 1e-8);
    }
}
