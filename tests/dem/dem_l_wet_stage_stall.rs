//! Regression: protocol L's wet stage never finished. Its compression-rate cap was
//! that of the final pressure (50× the wet one) also once the cohesive network had formed; the
//! viscous normal forces then carried a pressure η ε̇ larger than the wet target, so the
//! saturated controller flipped the sign of the rate every step (P alternating between
//! +1.65 and −1.66 P_t at Φ 0.34, no net strain, for millions of steps). And the wet stage's
//! "no kinetic condition" was infinity, which a JSON checkpoint writes as `null` and cannot
//! read back, so an interrupted L run could not resume.

use cempack::dem::DemParams;
use cempack::dem::checkpoint;
use cempack::dem::measure::stats;
use cempack::dem::protocol::{Protocol, Stage};
use cempack::dem::run::Run;

/// Long (several seconds of solves or DEM steps), not in the default run:
/// `cargo test --test dem dem_l_wet_stage_stall::wet_stage_reaches_its_criterion_and_the_dry_pack_is_saved -- --ignored`.
#[test]
#[ignore]
fn wet_stage_reaches_its_criterion_and_the_dry_pack_is_saved() {
    // The default cap I ≤ 1e-3: the wet stage's controller loop gain is ≈ 0.4 there (see
    // `Run::advance`); at I = 3e-3 it exceeds 1 and the period-2 cycle returns.
    // The stalling version was still in the wet stage after 9e5 steps at 300 grains.
    let p = DemParams {
        max_stage_steps: 400_000,
        ..DemParams::default()
    };
    let mut r = Run::new(p, Protocol::L, 200, &[8e4], 11).unwrap();
    // Steps done when the wet stage (stage 0) ended.
    let mut wet_steps = None;
    while !r.done() {
        r.advance(1000, 0, &mut |_| {});
        if r.stage >= 1 && wet_steps.is_none() {
            wet_steps = Some(r.sim.steps);
        }
    }
    let wet_steps = wet_steps.unwrap();
    assert!(
        wet_steps < p.max_stage_steps,
        "wet stage ended at the step limit ({wet_steps} steps): its criterion was never met"
    );
    assert_eq!(r.levels.len(), 1);
    let lv = &r.levels[0];
    assert!(lv.converged, "dry stage unconverged: {:?}", lv.measures);
    let st = stats(&lv.pack);
    // Cohesive assembly: looser than direct compression of a dry gas (paper state 1:
    // Φ 0.577 vs state 2's 0.594); small samples scatter by ~0.01.
    assert!(st.phi > 0.54 && st.phi < 0.61, "Φ = {}", st.phi);
}

#[test]
fn a_run_in_the_wet_stage_survives_a_checkpoint() {
    let mut r = Run::new(DemParams::default(), Protocol::L, 60, &[8e4], 5).unwrap();
    r.advance(200, 0, &mut |_| {});
    assert!(matches!(
        r.stages[r.stage],
        Stage::Equilibrate {
            cohesion: Some(_),
            ..
        }
    ));
    let f = std::env::temp_dir().join(format!("cempack-l-wet-{}.ckpt", std::process::id()));
    checkpoint::save(&r, &f).unwrap();
    let back = checkpoint::load(&f);
    let _ = std::fs::remove_file(&f);
    assert_eq!(back.unwrap(), r);
}
