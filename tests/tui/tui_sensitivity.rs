//! The sensitivity column and picture: the slopes the application computes equal
//! `cempack sweep --sensitivity` at the same point; points of a superseded scenario are
//! dropped; while new points are solved the previous slopes stay, dimmed; a slider at
//! zero says why it has no slope.

use crate::tui_support::*;
use cempack::tui::state::app::Picture;
use cempack::tui::state::controls::Control;
use cempack::tui::state::sensitivity::{STEP_PCT, State};
use cempack::tui::update::{Effect, resubmit};
use cempack::tui::worker::compute::{Compute, Level};
use cempack::tui::worker::engine::EngineCompute;
use cempack::tui::worker::{Job, Reply};
use std::sync::atomic::AtomicBool;

const BIN: &str = env!("CARGO_BIN_EXE_cempack");

/// The first line (step h) of `cempack sweep --param <name> --sensitivity 5 --jsonl` on
/// the default scenario: (d ln K/d ln x, d ln G/d ln x).
fn cli_slope(param: &str) -> (f64, f64) {
    let out = std::process::Command::new(BIN)
        .args(["sweep", "--param", param, "--sensitivity"])
        .arg(STEP_PCT.to_string())
        .arg("--jsonl")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let v: serde_json::Value = serde_json::from_str(text.lines().next().unwrap()).unwrap();
    assert_eq!(v["step_pct"].as_f64(), Some(STEP_PCT));
    (
        v["dlnk_dlnx"].as_f64().unwrap(),
        v["dlng_dlnx"].as_f64().unwrap(),
    )
}

/// The controls panel's part of the screen row of `label` (the panel is a third of the
/// width, 33–48 columns), trailing blanks trimmed.
fn controls_row(screen: &str, label: &str) -> String {
    let width = screen.lines().next().map_or(0, |l| l.chars().count());
    let panel = (width / 3).clamp(33, 48);
    let row = screen
        .lines()
        .find(|l| l.starts_with(&format!("  {label}")) || l.starts_with(&format!("▶ {label}")))
        .unwrap_or_else(|| panic!("no row {label} in\n{screen}"));
    row.chars()
        .take(panel)
        .collect::<String>()
        .trim_end()
        .to_string()
}

fn job_of(e: Effect) -> Job {
    match e {
        Effect::Solve(j) => *j,
        other => panic!("expected a solve, got {other:?}"),
    }
}

#[test]
fn the_applications_slopes_equal_sweep_sensitivity() {
    let mut app = app_in(std::path::Path::new("presets"));
    let job = job_of(resubmit(&mut app));
    let sens = app.results.sensitivity.clone().unwrap();
    let mut engine = EngineCompute::new();
    let cancel = AtomicBool::new(false);
    for (control, param) in [(Control::Alpha, "a"), (Control::CementShear, "gc")] {
        let i = sens
            .entries
            .iter()
            .position(|e| e.control == control)
            .unwrap();
        for (index, sc) in job.sensitivity.iter().filter(|(k, _)| k / 2 == i) {
            let o = engine.evaluate(sc, Level::Full, &cancel).unwrap();
            let kg = (
                o.report.values.bulk_pa.unwrap(),
                o.report.values.shear_pa.unwrap(),
            );
            deliver(&mut app, Reply::SensitivityPoint(*index, Ok(kg)));
        }
        let State::Done(s) = app
            .results
            .sensitivity
            .as_ref()
            .unwrap()
            .entry(control)
            .unwrap()
            .state()
        else {
            panic!("{control:?} not solved");
        };
        let (k, g) = cli_slope(param);
        assert!(
            (s.dlnk_dlnx - k).abs() < 1e-6 && (s.dlng_dlnx - g).abs() < 1e-6,
            "{control:?}: application ({}, {}) vs sweep ({k}, {g})",
            s.dlnk_dlnx,
            s.dlng_dlnx
        );
        // A real response: the moduli rise with the bond radius and the cement modulus.
        assert!(k > 0.1 && g > 0.1, "{param}: {k} {g}");
    }
}

#[test]
fn superseded_points_are_dropped_and_the_previous_slopes_stay_dimmed() {
    let mut app = app_in(std::path::Path::new("presets"));
    resubmit(&mut app);
    fill_sensitivity(&mut app);
    let before = app.results.sensitivity.clone().unwrap();
    let State::Done(a) = before.entry(Control::Alpha).unwrap().state() else {
        panic!("alpha solved");
    };
    // A move: new generation, every slope pending with the previous one carried.
    let old = app.results.generation;
    resubmit(&mut app);
    let now = app.results.sensitivity.as_ref().unwrap();
    assert_eq!(now.progress().0, 0);
    assert_eq!(
        now.entry(Control::Alpha).unwrap().state(),
        State::Pending(Some(a.clone()))
    );
    // A point of the old job arriving late changes nothing.
    let generation = old;
    cempack::tui::update(
        &mut app,
        cempack::tui::state::action::Action::Worker(cempack::tui::worker::Msg {
            generation,
            reply: Reply::SensitivityPoint(0, Ok((1.0, 1.0))),
        }),
    );
    assert_eq!(app.results.sensitivity.as_ref().unwrap().progress().0, 0);
    // The column shows the carried slope (dim: the same text) until the new one comes.
    let s = render(&app, 80, 24);
    let row = controls_row(&s, "a/R");
    assert!(
        row.ends_with(&cempack::tui::format::slope(a.dlnk_dlnx)),
        "{row}"
    );
}

#[test]
fn the_column_and_the_picture_show_the_slopes_ranked() {
    let mut app = app_in(std::path::Path::new("presets"));
    resubmit(&mut app);
    fill_sensitivity(&mut app);
    let s = render(&app, 80, 24);
    assert!(s.contains("dlnK/dlnx"), "{s}");
    let row = controls_row(&s, "G_c GPa");
    assert!(row.ends_with("+0.35"), "{row}");
    app.view.picture = Picture::Sensitivity;
    let s = render(&app, 80, 24);
    // Ranked by the larger of |d ln K| and |d ln G|: a/R (1.1) before c0 (0.8) before G_c.
    let pos = |label: &str| {
        s.lines()
            .skip(13)
            .position(|l| l.starts_with(label))
            .unwrap_or_else(|| panic!("{label} in\n{s}"))
    };
    assert!(pos("a/R") < pos("c0") && pos("c0") < pos("G_c"), "{s}");
    assert!(s.contains("K +0.90 G +1.10"), "{s}");
    // A wider panel shows d ln G beside d ln K too.
    let s = render(&app, 160, 48);
    assert!(s.contains("per dlnx:  dlnK  dlnG"), "{s}");
    let row = controls_row(&s, "a/R");
    assert!(row.ends_with("+0.90 +1.10"), "{row}");
}
