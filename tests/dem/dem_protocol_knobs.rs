//! The experiment knobs of `generate`: protocol C's dilation and mixing (`--c-dilation`,
//! `--c-mix-speed`, `--c-mix-duration`) and the A/B assembly-stage criterion
//! (`--pre-tolerance`) reach the stages; with defaults the stages are the shipped ones.

use cempack::dem::DemParams;
use cempack::dem::control::{Equilibrium, RHO};
use cempack::dem::protocol::{C_DILATION, C_MIX_DURATION, C_MIX_SPEED, Protocol, Stage, stages};
use cempack::dem::run::Run;

#[test]
fn default_knobs_give_the_documented_c_stages() {
    let p = DemParams::default();
    let s = stages(Protocol::C, &[1e-6], &p, 7);
    assert_eq!(s.len(), 4);
    assert_eq!(s[1], Stage::Dilate { factor: C_DILATION });
    match s[2] {
        Stage::Mix { v0, duration, .. } => {
            assert!((v0 - C_MIX_SPEED * (1e-6 / RHO).sqrt()).abs() < 1e-15);
            assert_eq!(duration, C_MIX_DURATION);
        }
        ref o => panic!("stage 3 is {o:?}"),
    }
    // A and B: the assembly stage uses the run's criterion unless told otherwise.
    for pr in [Protocol::A, Protocol::B] {
        match &stages(pr, &[1e-6], &p, 7)[0] {
            Stage::Equilibrate { tolerance, .. } => assert_eq!(*tolerance, None),
            o => panic!("{o:?}"),
        }
    }
}

#[test]
fn knobs_reach_the_stages() {
    let mut p = DemParams::default();
    p.c_mix.dilation = 1.03;
    p.c_mix.speed = 0.3;
    p.c_mix.duration = 5e4;
    let loose = Equilibrium {
        force_tol: 2e-2,
        pressure_tol: 1e-2,
        kinetic_tol: 5e-2,
    };
    p.pre_tolerance = Some(loose);
    let s = stages(Protocol::C, &[1e-6], &p, 7);
    assert_eq!(s[1], Stage::Dilate { factor: 1.03 });
    match s[2] {
        Stage::Mix { v0, duration, .. } => {
            assert!((v0 - 0.3 * (1e-6 / RHO).sqrt()).abs() < 1e-15);
            assert_eq!(duration, 5e4);
        }
        ref o => panic!("{o:?}"),
    }
    let a = stages(Protocol::A, &[1e-6], &p, 7);
    match &a[0] {
        Stage::Equilibrate {
            tolerance,
            friction,
            save,
            ..
        } => {
            assert_eq!(*tolerance, Some(loose));
            assert_eq!(*friction, 0.0);
            assert!(!save);
        }
        o => panic!("{o:?}"),
    }
    // The final (saved) stage keeps the run's criterion.
    match &a[1] {
        Stage::Equilibrate { tolerance, .. } => assert_eq!(*tolerance, None),
        o => panic!("{o:?}"),
    }
}

#[test]
fn a_loose_pre_tolerance_ends_the_frictionless_stage_sooner() {
    // 150 beads at 1 MPa: the strict frictionless stage runs until 1e-4; the loose one stops
    // at 2e-2, then μ = 0.3 is switched on and both end at the run's criterion.
    let run = |pre: Option<Equilibrium>| {
        let mut p = DemParams::default();
        p.controller.inertial_max = 3e-3;
        p.pre_tolerance = pre;
        let mut r = Run::new(p, Protocol::A, 150, &[1e6], 5).unwrap();
        let mut first_stage_steps = 0;
        while !r.done() {
            r.advance(50, 0, &mut |_| {});
            if r.stage == 0 {
                first_stage_steps = r.sim.steps;
            }
        }
        (first_stage_steps, r)
    };
    let (strict_steps, strict) = run(None);
    let (loose_steps, loose) = run(Some(Equilibrium {
        force_tol: 2e-2,
        pressure_tol: 1e-2,
        kinetic_tol: 5e-2,
    }));
    assert!(strict.levels[0].converged && loose.levels[0].converged);
    assert!(
        loose_steps < strict_steps,
        "loose {loose_steps} vs strict {strict_steps} steps in the frictionless stage"
    );
}

#[test]
fn bad_knob_values_are_refused_with_exit_2_and_nothing_written() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("p.cpk");
    for (args, name) in [
        (&["--c-dilation", "0.99"][..], "c-dilation"),
        (&["--c-mix-speed", "-1"][..], "c-mix-speed"),
        (&["--c-mix-duration", "nan"][..], "c-mix-duration"),
        (&["--pre-tolerance", "1e-2,1e-2"][..], "pre-tolerance"),
        (&["--pre-tolerance", "1e-2,0,1e-2"][..], "pre-tolerance"),
    ] {
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_cempack"))
            .args(["generate", "--protocol", "C", "--n", "20", "--out"])
            .arg(&out)
            .args(args)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains(name) && err.trim().lines().count() == 1,
            "{args:?}: {err}"
        );
        assert!(!out.exists(), "{args:?} wrote a pack");
    }
}
