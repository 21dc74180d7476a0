//! The forces picture: the bond forces are asked of the worker only while the picture is
//! shown, once per scenario, through the worker's engine boundary; the numbers on screen
//! are the engine's (`Engine::bond_forces`, what `cempack solve --bond-forces` prints); the
//! glyphs tell compression from tension without colour; snapshots at 80×24 and 160×48.

use crate::tui_support::*;
use cempack::mechanics::Load;
use cempack::scenario::{Engine, Scenario};
use cempack::tui::pictures::forces::{COMPRESSION, TENSION, class, glyph, grid, summary};
use cempack::tui::state::app::{App, Picture};
use cempack::tui::worker::compute::{
    Compute, ForceBond, ForcePictures, ForceSlice, Level, Outcome,
};
use cempack::tui::worker::engine::EngineCompute;
use cempack::tui::worker::{Job, Msg, Reply, Worker};
use ratatui::crossterm::event::KeyCode;
use std::sync::atomic::AtomicBool;
use std::sync::mpsc;
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// The forces of the default scenario's first sample under `load`, from the application's
/// engine adapter (the worker's boundary).
fn engine_forces(load: Load) -> ForcePictures {
    EngineCompute::new()
        .forces(&Scenario::default(), load, &AtomicBool::new(false))
        .expect("the default scenario's bond forces")
}

/// A finished app on the default scenario showing the forces picture with `fp`.
fn app_with(fp: ForcePictures) -> App {
    let mut app = with_all_levels(app_in(std::path::Path::new("presets")));
    app.view.picture = Picture::Forces;
    let effects: Vec<_> = cempack::tui::update::worker::forces_job(&mut app)
        .into_iter()
        .collect();
    assert_eq!(
        solve_jobs(&effects).len(),
        1,
        "showing the picture asks for its forces"
    );
    deliver(&mut app, Reply::Forces(Ok(Box::new(fp))));
    app
}

#[test]
fn forces_are_asked_only_while_their_picture_is_shown_and_once_per_scenario() {
    let d = tempfile::tempdir().unwrap();
    let mut app = with_all_levels(app_in(d.path()));
    // Another picture: no job asks for forces.
    let e = press(&mut app, KeyCode::Right);
    assert!(solve_jobs(&e).iter().all(|j| j.forces.is_none()));
    let g = app.results.generation;
    // Tab to the forces picture: one job of the same generation, forces only.
    let mut jobs = Vec::new();
    while app.view.picture != Picture::Forces {
        let e = press(&mut app, KeyCode::Tab);
        jobs.extend(solve_jobs(&e).into_iter().cloned());
    }
    assert_eq!(jobs.len(), 1, "{jobs:?}");
    let j = &jobs[0];
    assert_eq!(j.forces, Some(Load::Shear));
    assert_eq!(j.generation, app.results.generation);
    assert_eq!(
        g, app.results.generation,
        "no new generation: nothing recomputed"
    );
    assert!(j.levels.is_empty() && j.curve.is_empty() && j.sensitivity.is_empty());
    // Asked once: another key on the same scenario asks nothing more.
    let e = press(&mut app, KeyCode::Down);
    assert!(solve_jobs(&e).is_empty(), "{e:?}");
    // An edit while the picture is shown: the new job carries the force request itself.
    select(&mut app, cempack::tui::state::controls::Control::Alpha);
    let e = press(&mut app, KeyCode::Right);
    let jobs = solve_jobs(&e);
    assert_eq!(jobs.len(), 1, "{e:?}");
    assert_eq!(jobs[0].forces, Some(Load::Shear));
    assert_eq!(jobs[0].levels, Level::ALL.to_vec());
    // A reply of an older generation is dropped.
    let old = cempack::tui::update(
        &mut app,
        cempack::tui::state::action::Action::Worker(Msg {
            generation: g,
            reply: Reply::Forces(Err("stale".into())),
        }),
    );
    assert!(old.is_empty());
    assert_eq!(app.results.forces.as_ref().unwrap().outcome, None);
    // Leaving the picture: an edit asks for no forces.
    while app.view.picture != Picture::Curve {
        press(&mut app, KeyCode::Tab);
    }
    let e = press(&mut app, KeyCode::Right);
    assert!(solve_jobs(&e).iter().all(|j| j.forces.is_none()));
}

#[test]
fn the_numbers_shown_are_the_engines() {
    let sc = Scenario::default();
    let fp = engine_forces(Load::Shear);
    // The statistics are the engine's own, as `cempack solve --bond-forces` reads them.
    let mut engine = Engine::new();
    let view = engine
        .bond_forces(&sc, sc.first_sample(), Load::Shear, None)
        .unwrap();
    assert_eq!(fp.report, view.report());
    let u = fp
        .report
        .uncemented
        .as_ref()
        .expect("the uncemented contacts");
    assert!(fp.report.cemented.n_bonds > 1000 && u.n_bonds > 1000);
    // The slab's bonds carry the engine's forces over the engine's mean.
    let mean = view
        .cemented
        .forces
        .iter()
        .map(|f| f.f_n.abs())
        .sum::<f64>()
        / view.cemented.forces.len() as f64;
    let mut want: Vec<f64> = Vec::new();
    let z0 = 0.5 * view.pack.cell;
    let near = |g: u32| {
        let mut d = view.pack.positions[g as usize][2] - z0;
        d -= view.pack.cell * (d / view.pack.cell).round();
        d.abs() < 1.0
    };
    for (b, f) in view
        .cemented
        .network
        .bonds
        .iter()
        .zip(&view.cemented.forces)
    {
        if near(b.i) && near(b.j) {
            want.push(f.f_n / mean);
        }
    }
    let got: Vec<f64> = fp.slice.bonds.iter().map(|b| b.f).collect();
    assert!(!got.is_empty());
    assert_eq!(got, want);
    // Shear puts about half the bonds in tension: both kinds are in the slice.
    assert!(got.iter().any(|f| *f < 0.0) && got.iter().any(|f| *f > 0.0));
    // On screen: the header holds the engine's share and tension fraction.
    let app = app_with(fp.clone());
    let s = screen(&app, 200, 40);
    let line = summary(&fp);
    assert!(line.contains(&format!(
        "top 10 % carry {} %",
        cempack::tui::format::sig(100.0 * fp.report.cemented.top10_share)
    )));
    assert!(s.contains(&line), "{s}");
}

#[test]
fn glyphs_tell_the_force_and_its_sign_without_colour() {
    assert_eq!(class(0.2), 0);
    assert_eq!(class(-0.7), 1);
    assert_eq!(class(1.5), 2);
    assert_eq!(class(-3.0), 3);
    assert_eq!(glyph(3.0), COMPRESSION[3]);
    assert_eq!(glyph(-3.0), TENSION[3]);
    // Every glyph is distinct: a monochrome screen still tells all eight apart.
    let mut all: Vec<&str> = COMPRESSION.iter().chain(&TENSION).copied().collect();
    all.sort();
    all.dedup();
    assert_eq!(all.len(), 8);
    // The strongest bond through a cell wins it; the cell's full width in x.
    let s = ForceSlice {
        cell: 10.0,
        z: 5.0,
        grains: 2,
        bonds: vec![
            ForceBond {
                segment: [0.5, 5.0, 9.5, 5.0],
                f: 0.3,
            },
            ForceBond {
                segment: [4.0, 5.0, 6.0, 5.0],
                f: -2.5,
            },
        ],
    };
    let g = grid(&s, 10, 2);
    let row: Vec<Option<f64>> = g
        .iter()
        .find(|r| r.iter().any(|c| c.is_some()))
        .cloned()
        .unwrap();
    assert_eq!(row[0], Some(0.3));
    assert_eq!(row[5], Some(-2.5));
    assert_eq!(row[9], Some(0.3));
}

#[test]
fn the_forces_picture_at_80x24_and_160x48() {
    let app = app_with(engine_forces(Load::Shear));
    insta::assert_snapshot!("forces_80x24", screen(&app, 80, 24));
    insta::assert_snapshot!("forces_160x48", screen(&app, 160, 48));
    let mut full = app.clone();
    full.view.full_picture = true;
    insta::assert_snapshot!("forces_full_160x48", screen(&full, 160, 48));
}

#[test]
fn i_on_the_full_screen_forces_picture_explains_it() {
    let mut app = app_with(engine_forces(Load::Shear));
    app.view.full_picture = true;
    press(&mut app, KeyCode::Char('i'));
    let s = screen(&app, 80, 24);
    assert!(s.contains("forces — i or Esc to close"), "{s}");
    assert!(s.contains("P(f/⟨f⟩)"), "{s}");
    assert!(s.contains("tension"), "{s}");
}

#[test]
fn an_engine_error_is_said_on_the_picture() {
    let mut app = with_all_levels(app_in(std::path::Path::new("presets")));
    app.view.picture = Picture::Forces;
    let s = screen(&app, 80, 24);
    assert!(
        s.contains("computing the bond forces of the shear load"),
        "{s}"
    );
    assert!(cempack::tui::update::worker::forces_job(&mut app).is_some());
    deliver(
        &mut app,
        Reply::Forces(Err("bond forces need the moduli solve".into())),
    );
    let s = screen(&app, 80, 24);
    assert!(s.contains("bond forces need the moduli solve"), "{s}");
}

/// An engine that records what it is asked, in order.
struct Recorder(Arc<Mutex<Vec<String>>>);

impl Compute for Recorder {
    fn evaluate(&mut self, _: &Scenario, level: Level, _: &AtomicBool) -> cempack::Result<Outcome> {
        self.0.lock().unwrap().push(format!("{level:?}"));
        Ok(outcome(level))
    }
    fn forces(
        &mut self,
        _: &Scenario,
        load: Load,
        _: &AtomicBool,
    ) -> cempack::Result<ForcePictures> {
        self.0
            .lock()
            .unwrap()
            .push(format!("forces {}", load.name()));
        Ok(engine_forces_stub(load))
    }
}

fn engine_forces_stub(load: Load) -> ForcePictures {
    ForcePictures {
        load,
        report: cempack::mechanics::ForceReport::new(load, 0, Default::default(), None),
        slice: ForceSlice::default(),
    }
}

#[test]
fn the_worker_reads_the_forces_after_the_levels_and_merges_a_same_generation_request() {
    let seen = Arc::new(Mutex::new(Vec::new()));
    let (tx, rx) = mpsc::channel::<Msg>();
    let w = Worker::start(Box::new(Recorder(seen.clone())), tx, |m| m);
    let job = |forces| Job {
        generation: 1,
        scenario: Scenario::default(),
        levels: Level::ALL.to_vec(),
        curve: vec![(0, Scenario::default())],
        sensitivity: vec![],
        forces,
    };
    w.submit(job(None));
    // The same generation again, forces only: it adds to the job, never replaces it.
    w.submit(Job {
        levels: vec![],
        curve: vec![],
        ..job(Some(Load::Isotropic))
    });
    let mut forces = 0;
    let deadline = crate::busy::bound(Duration::from_secs(20));
    let t0 = std::time::Instant::now();
    let mut done = 0;
    while done < 1 || w.is_pending() {
        let m = rx
            .recv_timeout(deadline.saturating_sub(t0.elapsed()))
            .expect("the worker answers");
        match m.reply {
            Reply::Forces(Ok(fp)) => {
                assert_eq!(fp.load, Load::Isotropic);
                forces += 1;
            }
            Reply::Done => done += 1,
            _ => {}
        }
    }
    assert!(forces >= 1);
    let seen = seen.lock().unwrap().clone();
    let at = seen.iter().position(|s| s == "forces isotropic").unwrap();
    // Every level before the forces (the full level's solve is the one they read), and
    // the curve point too: the request was merged into the job, or ran after it.
    assert!(
        ["Instant", "OneSample", "Full"]
            .iter()
            .all(|l| seen.iter().position(|s| s == l).unwrap() < at),
        "{seen:?}"
    );
    assert!(
        seen.iter().any(|s| s == "OneSample") && seen.len() >= 5,
        "{seen:?}"
    );
}

#[test]
fn the_export_of_the_forces_picture_holds_the_engines_distribution() {
    let fp = engine_forces(Load::Shear);
    let app = app_with(fp.clone());
    let job = cempack::tui::update::export::job(&app, std::path::Path::new("out"));
    let file = |name: &str| {
        job.data
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, t)| t.clone())
            .unwrap_or_else(|| panic!("{name} in {:?}", job.data))
    };
    let dist = file("force_distribution.csv");
    let mut lines = dist.lines();
    assert_eq!(
        lines.next(),
        Some("f_over_mean [1],p_cemented_shear [1],p_uncemented_shear [1]")
    );
    // Every cemented bin of the engine is a row with its density.
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    for (x, p) in fp.report.cemented.density() {
        let row = rows.iter().find(|r| r[0] == x).expect("a row per bin");
        assert_eq!(row[1], p);
    }
    let slice = file("force_slice.csv");
    assert_eq!(slice.lines().count(), 1 + fp.slice.bonds.len());
    let fig = job.figure.expect("a figure");
    let labels: Vec<&str> = fig.panels[0]
        .series
        .iter()
        .map(|s| s.label.as_str())
        .collect();
    assert_eq!(labels, ["cemented bonds", "uncemented contacts"]);
}

#[test]
fn a_on_the_forces_picture_picks_the_load_and_the_header_names_it() {
    let shear = engine_forces(Load::Shear);
    let mut app = app_with(shear.clone());
    let e = press(&mut app, KeyCode::Char('a'));
    assert_eq!(app.view.force_load, Load::Voigt(0));
    let jobs = solve_jobs(&e);
    assert_eq!(jobs.len(), 1, "{e:?}");
    assert_eq!(jobs[0].forces, Some(Load::Voigt(0)));
    assert!(jobs[0].levels.is_empty(), "the same scenario: forces only");
    // The curve's x is not the forces picture's to change.
    assert_eq!(app.view.curve_x, cempack::tui::state::curve::CurveX::S);
    // While computing, and once they arrive, the header names the load.
    assert!(screen(&app, 80, 24).contains("bond forces, xx load"));
    let mut xx = shear;
    xx.load = Load::Voigt(0);
    deliver(&mut app, Reply::Forces(Ok(Box::new(xx))));
    let s = screen(&app, 80, 24);
    assert!(s.contains("ε_xx: top 10 %"), "{s}");
    // Round the eight loads, back to shear.
    for _ in 1..Load::ALL.len() {
        press(&mut app, KeyCode::Char('a'));
    }
    assert_eq!(app.view.force_load, Load::Shear);
}

#[test]
fn the_pinned_forces_of_the_same_load_are_overlaid_on_the_distribution() {
    let shear = engine_forces(Load::Shear);
    let mut app = app_with(shear.clone());
    press(&mut app, KeyCode::Char('p'));
    let pinned = app.results.pins[0].forces.as_ref().expect("pinned forces");
    assert_eq!(pinned.load, Load::Shear);
    // Another scenario: its forces arrive, the pin's are drawn beside them.
    select(&mut app, cempack::tui::state::controls::Control::Alpha);
    press(&mut app, KeyCode::Right);
    deliver(&mut app, Reply::Forces(Ok(Box::new(shear.clone()))));
    let s = screen(&app, 160, 48);
    assert!(s.contains("• uncemented · pinned ∘"), "{s}");
    let legend_and_key = 2;
    let picture = crate::tui_compare::picture_part(&s);
    assert!(picture.matches('∘').count() > legend_and_key + 2, "{s}");
    // Another load: the pin has no forces of it, none are drawn.
    press(&mut app, KeyCode::Char('a'));
    let mut xx = shear;
    xx.load = Load::Voigt(0);
    deliver(&mut app, Reply::Forces(Ok(Box::new(xx))));
    let s = screen(&app, 160, 48);
    assert!(!s.contains("· pinned ∘"), "{s}");
    // In the picture (the controls mark the slider the pin differs in).
    let picture = crate::tui_compare::picture_part(&s);
    assert_eq!(picture.matches('∘').count(), 1, "the legend's only:\n{s}");
}
