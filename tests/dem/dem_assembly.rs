//! Small assemblies to static equilibrium: direct compression gives a sane solid fraction,
//! protocol A is denser and better coordinated than D, a run resumed from a checkpoint equals
//! the uninterrupted run, and thread count does not change the result.

use cempack::dem::DemParams;
use cempack::dem::checkpoint;
use cempack::dem::measure::stats;
use cempack::dem::protocol::Protocol;
use cempack::dem::run::Run;

/// Test parameters: 1 MPa (κ = 1809) and I ≤ 3e-3 keep the runs short.
fn params() -> DemParams {
    let mut p = DemParams::default();
    p.controller.inertial_max = 3e-3;
    p
}

fn assemble(protocol: Protocol, n: usize, seed: u64) -> Run {
    let mut r = Run::new(params(), protocol, n, &[1e6], seed).unwrap();
    r.advance(u64::MAX, 0, &mut |_| {});
    r
}

#[test]
fn direct_compression_reaches_equilibrium_with_sane_phi() {
    let r = assemble(Protocol::D, 300, 1);
    let lv = &r.levels[0];
    assert!(lv.converged, "no equilibrium: {:?}", lv.measures);
    let m = lv.measures;
    assert!(
        m.unbalanced < 1e-4 && (m.pressure_ratio - 1.0).abs() < 1e-3,
        "{m:?}"
    );
    let st = stats(&lv.pack);
    // Frictional random packings (μ = 0.3) lie between random loose (~0.55) and random close
    // (~0.64) packing; small samples scatter by ~0.01.
    assert!(st.phi > 0.55 && st.phi < 0.625, "Φ = {}", st.phi);
    // Isostatic bounds: z* ≥ 4 (frictional, rigid limit) and well below 6 for μ = 0.3.
    assert!(st.z_star > 4.0 && st.z_star < 5.6, "z* = {}", st.z_star);
}

/// Long (several seconds of solves or DEM steps), not in the default run:
/// `cargo test --test dem dem_assembly::protocol_a_is_denser_and_better_coordinated_than_d -- --ignored`.
#[test]
#[ignore]
fn protocol_a_is_denser_and_better_coordinated_than_d() {
    let a = stats(&assemble(Protocol::A, 300, 2).levels[0].pack);
    let d = stats(&assemble(Protocol::D, 300, 2).levels[0].pack);
    // Paper Table 1: A (state 5) Φ 0.638, z* 6.17; D (state 2) Φ 0.594, z* 4.79.
    assert!(a.phi > d.phi + 0.02, "Φ A {} vs D {}", a.phi, d.phi);
    assert!(
        a.z_star > d.z_star + 0.5,
        "z* A {} vs D {}",
        a.z_star,
        d.z_star
    );
}

#[test]
fn resume_after_interruption_equals_uninterrupted_run() {
    let mut p = params();
    p.max_stage_steps = 6000; // both runs stop at the same step even if unconverged
    let mut full = Run::new(p, Protocol::D, 120, &[1e6], 3).unwrap();
    full.advance(u64::MAX, 0, &mut |_| {});
    let mut part = Run::new(p, Protocol::D, 120, &[1e6], 3).unwrap();
    part.advance(2345, 0, &mut |_| {});
    let dir = tempfile::tempdir().unwrap();
    let ck = dir.path().join("run.ckpt");
    checkpoint::save(&part, &ck).unwrap();
    drop(part);
    let mut resumed = checkpoint::load(&ck).unwrap();
    resumed.advance(u64::MAX, 0, &mut |_| {});
    assert_eq!(resumed.sim.steps, full.sim.steps);
    assert_eq!(resumed.levels, full.levels, "resumed pack differs");
    assert_eq!(resumed.sim.pos, full.sim.pos);
}

#[test]
fn result_does_not_depend_on_thread_count() {
    let mut p = params();
    p.max_stage_steps = 3000;
    let go = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            let mut r = Run::new(p, Protocol::D, 1500, &[1e6], 4).unwrap();
            r.advance(u64::MAX, 0, &mut |_| {});
            r.sim.pos
        })
    };
    assert_eq!(go(1), go(2));
}
