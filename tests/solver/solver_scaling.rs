//! Size scaling and speed of the PCG solver (ignored: run with
//! `cargo test --release --test solver solver_scaling -- --ignored --nocapture`).

use crate::solver_support;

use cempack::solver::{Method, SolveOptions, solve};
use solver_support::*;
use std::time::Instant;

fn report(label: &str, net: &cempack::network::BondNetwork, tol: f64) -> cempack::solver::Solution {
    let o = SolveOptions {
        method: Method::Pcg,
        tol,
        ..SolveOptions::default()
    };
    let s = solve(net, &o, None, None).unwrap();
    println!(
        "{label}: N {} kept {} bonds {} z* {:.3}: solve {:.0} ms, {} it, res {:.1e}, K {:.4e} G {:.4e}",
        net.n_grains,
        s.report.n_grains,
        s.report.n_bonds,
        net.z_star(),
        s.report.time_ms,
        s.report.iterations,
        s.report.rel_residual,
        s.iso.bulk,
        s.iso.shear
    );
    s
}

/// The LAMMPS pack bridged with α = 0.2, h0 = 0.01 d (= 0.02 R), c0 = 1 and c0 = 0.
#[test]
#[ignore]
fn pcg_on_the_lammps_pack() {
    for c0 in [1.0, 0.0] {
        let t = Instant::now();
        let net = lammps_bridging(0.2, 0.02, c0);
        println!("network built in {:.0} ms", t.elapsed().as_secs_f64() * 1e3);
        for tol in [1e-6, 1e-8] {
            let s = report(&format!("lammps c0={c0} tol={tol:.0e}"), &net, tol);
            assert!(s.report.converged);
        }
    }
}

/// Disordered FCC-based networks of 4000 and 32 000 grains: the solve reaches 1e-8.
#[test]
#[ignore]
fn pcg_scales_to_32000_grains() {
    for m in [10usize, 20] {
        let net = random_network_fast(m, 0.5, 0.7, 1.0, 1);
        let s = report(&format!("fcc m={m}"), &net, 1e-8);
        assert!(s.report.converged && s.report.rel_residual <= 1e-8);
    }
}
