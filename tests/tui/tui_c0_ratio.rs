//! The c0 ratio K₁/K₀, G₁/G₀ (moduli with c0 = 1 over c0 = 0, section 3.4.1, Fig. 9) as a
//! results row: shown and asked of the engine only while the c0 control is selected,
//! at the level of the other rows, equal to `cempack solve --c0-sensitivity`, and in
//! what `c` copies and the handout's table.

use crate::tui_support::*;
use cempack::tui::state::controls::Control;
use cempack::tui::update::export::job;
use cempack::tui::worker::compute::{Compute, Level};
use cempack::tui::worker::engine::EngineCompute;
use cempack::tui::worker::{Job, Reply};
use ratatui::crossterm::event::KeyCode;
use std::sync::atomic::AtomicBool;

const BIN: &str = env!("CARGO_BIN_EXE_cempack");

/// The screen row that holds `label`, trimmed.
fn row_of<'a>(screen: &'a str, label: &str) -> Option<&'a str> {
    screen
        .lines()
        .find(|l| l.contains(label))
        .map(str::trim_end)
}

/// The word after `label ` in `row`.
fn value_after<'a>(row: &'a str, label: &str) -> &'a str {
    let i = row.find(&format!("{label} ")).unwrap() + label.len() + 1;
    row[i..].split_whitespace().next().unwrap()
}

fn the_only_job(effects: &[cempack::tui::update::Effect]) -> Job {
    let jobs = solve_jobs(effects);
    assert_eq!(jobs.len(), 1, "{effects:?}");
    jobs[0].clone()
}

/// Synthetic outcomes of `job` with a c0 ratio where the job asked for it (the solved
/// levels only, as the engine gives it).
fn deliver_job(app: &mut cempack::tui::state::app::App, job: &Job) {
    for l in Level::ALL {
        let mut o = outcome_for(&job.scenario, l);
        if job.scenario.references.c0_sensitivity && l >= Level::OneSample {
            set(&mut o, 1.06, None, |s, x| s.k1_over_k0c = Some(x));
            set(&mut o, 1.31, None, |s, x| s.g1_over_g0c = Some(x));
        }
        deliver(app, Reply::Level(l, Box::new(o)));
    }
    deliver(app, Reply::Done);
}

#[test]
fn the_c0_ratio_is_shown_and_asked_for_only_while_c0_is_selected() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    let first = cempack::tui::update::resubmit(&mut app);
    let first = the_only_job(&[first]);
    assert!(!first.scenario.references.c0_sensitivity);
    deliver_job(&mut app, &first);
    assert!(row_of(&screen(&app, 120, 40), "K₁/K₀").is_none());
    // Walking down to c0: the control that selects it asks for the ratio (a new
    // generation, so that every level carries it) and the row appears.
    let mut asked = None;
    while app.selected_control() != Control::C0 {
        let effects = press(&mut app, KeyCode::Down);
        if app.selected_control() == Control::C0 {
            asked = Some(the_only_job(&effects));
        } else {
            assert!(solve_jobs(&effects).is_empty(), "{effects:?}");
        }
    }
    let asked = asked.unwrap();
    assert!(asked.scenario.references.c0_sensitivity);
    // Only the job asks: the scenario the user edits (and saves) is unchanged.
    assert!(!app.edit.scenario.references.c0_sensitivity);
    assert!(!app.modified());
    // Until the solved levels arrive the row says it has no value yet.
    let s = screen(&app, 120, 40);
    let row = row_of(&s, "K₁/K₀").unwrap_or_else(|| panic!("{s}"));
    assert_eq!(value_after(row, "K₁/K₀"), "–", "{row}");
    deliver_job(&mut app, &asked);
    let s = screen(&app, 120, 40);
    let row = row_of(&s, "K₁/K₀").unwrap();
    assert_eq!(value_after(row, "K₁/K₀"), "1.06", "{row}");
    assert_eq!(value_after(row, "G₁/G₀"), "1.31", "{row}");
    // Its level tag is the one of the other solved rows.
    let k_row = row_of(&s, "K_u ").unwrap();
    let tag = |r: &str| r.rsplit("  ").next().unwrap().trim().to_string();
    assert_eq!(tag(row), tag(k_row), "{row} / {k_row}");
    // A change of c0 asks again; the copy and the handout hold the ratio.
    let again = the_only_job(&press(&mut app, KeyCode::Right));
    assert!(again.scenario.references.c0_sensitivity);
    deliver_job(&mut app, &again);
    let copied = cempack::tui::view::copy::results_text(&app);
    assert!(copied.contains("K₁/K₀ 1.06  G₁/G₀ 1.31"), "{copied}");
    let table = job(&app, d.path()).values;
    let k1 = table.iter().find(|r| r[0] == "K₁/K₀").expect("K₁/K₀ row");
    assert!(k1[1].starts_with("1.06 ("), "{k1:?}");
    assert!(k1[3].contains("c0 = 1"), "{k1:?}");
    // Leaving c0 hides the row and asks nothing more.
    let effects = press(&mut app, KeyCode::Up);
    assert!(solve_jobs(&effects).is_empty(), "{effects:?}");
    assert!(row_of(&screen(&app, 120, 40), "K₁/K₀").is_none());
    let effects = press(&mut app, KeyCode::Right);
    let j = the_only_job(&effects);
    assert!(!j.scenario.references.c0_sensitivity);
}

#[test]
fn the_c0_ratio_row_fits_80x24() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    select(&mut app, Control::C0);
    let job = the_only_job(&[cempack::tui::update::resubmit(&mut app)]);
    deliver_job(&mut app, &job);
    insta::assert_snapshot!(screen(&app, 80, 24));
}

#[test]
fn the_c0_ratio_on_screen_is_the_clis_c0_sensitivity() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    select(&mut app, Control::C0);
    let job = the_only_job(&[cempack::tui::update::resubmit(&mut app)]);
    let mut engine = EngineCompute::new();
    for l in Level::ALL {
        let o = engine
            .evaluate(&job.scenario, l, &AtomicBool::new(false))
            .unwrap_or_else(|e| panic!("{l:?}: {e}"));
        deliver(&mut app, Reply::Level(l, Box::new(o)));
    }
    deliver(&mut app, Reply::Done);
    let out = std::process::Command::new(BIN)
        .args(["solve", "--c0-sensitivity", "--json"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let cli = |k: &str| {
        v["values"][k]
            .as_f64()
            .or_else(|| v[k].as_f64())
            .unwrap_or_else(|| panic!("no {k} in {v}"))
    };
    let s = screen(&app, 120, 40);
    let row = row_of(&s, "K₁/K₀").unwrap_or_else(|| panic!("{s}"));
    let sig = cempack::tui::format::sig;
    assert_eq!(value_after(row, "K₁/K₀"), sig(cli("k1_over_k0c")), "{row}");
    assert_eq!(value_after(row, "G₁/G₀"), sig(cli("g1_over_g0c")), "{row}");
    // Within the solver's tolerance, not only to the digits shown.
    let (_, o, fresh) = app.best().unwrap();
    assert!(fresh);
    let shown = o.report.values.k1_over_k0c.unwrap();
    assert!(
        (shown - cli("k1_over_k0c")).abs() < 1e-6 * shown,
        "{shown} vs {}",
        cli("k1_over_k0c")
    );
}
