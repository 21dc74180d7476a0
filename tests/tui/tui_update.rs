//! `update` is pure: these tests feed it synthetic key events (through the keymap) and
//! worker messages, and check the state and the effects it returns.

use crate::tui_support;

use cempack::network::Morphology;
use cempack::tui::state::action::Action;
use cempack::tui::state::app::{Mode, Picture};
use cempack::tui::state::controls::Control;
use cempack::tui::update::{CURVE_POINTS, Effect, resubmit, update};
use cempack::tui::worker::compute::Level;
use cempack::tui::worker::{Msg, Reply};
use ratatui::crossterm::event::KeyCode;
use tui_support::*;

#[test]
fn slider_keys_move_alpha_and_submit_a_new_generation() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    select(&mut app, Control::Alpha);
    let e = press(&mut app, KeyCode::Right);
    let jobs = solve_jobs(&e);
    assert_eq!(jobs.len(), 1);
    assert_eq!(jobs[0].generation, app.results.generation);
    assert_eq!(jobs[0].levels, Level::ALL.to_vec());
    let Morphology::Bridging { alpha, .. } = app.edit.scenario.morphology else {
        panic!()
    };
    // Fine step of a/R is 0.01: 0.2 → 0.21 (float rounding only).
    assert!((alpha - 0.21).abs() < 1e-12, "{alpha}");
    // Coarse step 0.05 with vim-free keys: + then PgDn.
    press(&mut app, KeyCode::Char('+'));
    press(&mut app, KeyCode::PageDown);
    press(&mut app, KeyCode::PageDown);
    let Morphology::Bridging { alpha, .. } = app.edit.scenario.morphology else {
        panic!()
    };
    assert!((alpha - 0.15).abs() < 1e-12, "{alpha}");
    // Vim keys do the same as arrows.
    press(&mut app, KeyCode::Char('h'));
    let Morphology::Bridging { alpha, .. } = app.edit.scenario.morphology else {
        panic!()
    };
    assert!((alpha - 0.14).abs() < 1e-12, "{alpha}");
}

#[test]
fn sliders_clamp_at_their_range_and_do_not_resubmit_there() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    select(&mut app, Control::Alpha);
    press(&mut app, KeyCode::Home);
    let g = app.results.generation;
    let e = press(&mut app, KeyCode::Left);
    assert!(solve_jobs(&e).is_empty(), "no change at the lower end");
    assert_eq!(app.results.generation, g);
    press(&mut app, KeyCode::End);
    let Morphology::Bridging { alpha, .. } = app.edit.scenario.morphology else {
        panic!()
    };
    assert_eq!(alpha, 0.6);
}

#[test]
fn cement_shear_is_a_log_slider() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    select(&mut app, Control::CementShear);
    let before = app.edit.scenario.materials.cement.shear_pa;
    press(&mut app, KeyCode::Char('+'));
    let after = app.edit.scenario.materials.cement.shear_pa;
    // Coarse = 4 steps per decade from the grid point nearest 3.55 GPa (10^(2/4) = 3.16):
    // 10^(3/4) to the three significant digits shown, 5.62 GPa.
    assert!((after / 1e9 - 5.62).abs() < 1e-12, "{before} → {after}");
    press(&mut app, KeyCode::Down); // next control
    assert_eq!(app.selected_control(), Control::CementPoisson);
}

#[test]
fn typed_value_is_applied_and_bad_ones_are_refused_with_a_message() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    select(&mut app, Control::H0);
    press(&mut app, KeyCode::Enter);
    assert!(matches!(
        app.view.mode,
        Mode::Edit {
            control: Control::H0,
            ..
        }
    ));
    for _ in 0..10 {
        press(&mut app, KeyCode::Backspace);
    }
    for c in "0.05".chars() {
        press(&mut app, KeyCode::Char(c));
    }
    let e = press(&mut app, KeyCode::Enter);
    assert_eq!(solve_jobs(&e).len(), 1);
    assert_eq!(app.view.mode, Mode::Normal);
    let Morphology::Bridging { h0_d, .. } = app.edit.scenario.morphology else {
        panic!()
    };
    assert_eq!(h0_d, 0.05);
    // Out of range: refused, scenario unchanged, error status.
    press(&mut app, KeyCode::Char('e'));
    for _ in 0..10 {
        press(&mut app, KeyCode::Backspace);
    }
    for c in "7".chars() {
        press(&mut app, KeyCode::Char(c));
    }
    let e = press(&mut app, KeyCode::Enter);
    assert!(solve_jobs(&e).is_empty());
    let st = app.view.status.clone().expect("status");
    assert!(st.error && st.text.contains("out of range"), "{st:?}");
    let Morphology::Bridging { h0_d, .. } = app.edit.scenario.morphology else {
        panic!()
    };
    assert_eq!(h0_d, 0.05, "refused value leaves the scenario unchanged");
    // Letters are refused at Enter (showing what was typed); Esc cancels.
    press(&mut app, KeyCode::Char('e'));
    press(&mut app, KeyCode::Char('x'));
    assert!(matches!(&app.view.mode, Mode::Edit { buffer, .. } if buffer == "x"));
    press(&mut app, KeyCode::Esc);
    assert_eq!(app.view.mode, Mode::Normal);
}

#[test]
fn morphology_switch_shows_the_right_sliders_and_remembers_the_other() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    select(&mut app, Control::Alpha);
    press(&mut app, KeyCode::Right);
    let bridging = app.edit.scenario.morphology;
    let e = press(&mut app, KeyCode::Char('m'));
    assert_eq!(solve_jobs(&e).len(), 1);
    assert!(matches!(
        app.edit.scenario.morphology,
        Morphology::Coating { .. }
    ));
    assert!(app.controls().contains(&Control::Delta));
    assert!(!app.controls().contains(&Control::Alpha));
    press(&mut app, KeyCode::Char('m'));
    assert_eq!(
        app.edit.scenario.morphology, bridging,
        "bridging parameters restored"
    );
}

#[test]
fn stale_results_are_dropped_and_levels_fill_in() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    let Effect::Solve(_) = resubmit(&mut app) else {
        panic!()
    };
    let old = app.results.generation;
    select(&mut app, Control::C0);
    press(&mut app, KeyCode::Left);
    assert!(app.results.generation > old);
    // A result of the superseded job arrives late: dropped.
    update(
        &mut app,
        Action::Worker(Msg {
            generation: old,
            reply: Reply::Level(Level::Full, Box::new(outcome(Level::Full))),
        }),
    );
    assert!(
        app.results.levels[2].is_none(),
        "stale result must be dropped"
    );
    deliver(
        &mut app,
        Reply::Level(Level::Instant, Box::new(outcome(Level::Instant))),
    );
    let (v, l, fresh) = app.number(|v| Some(v.network.z)).expect("z");
    assert_eq!((v.v, l, fresh), (5.1, Level::Instant, true));
    assert!(
        app.number(|v| v.bulk_pa).is_none(),
        "instant level has no K"
    );
    deliver(
        &mut app,
        Reply::Level(Level::OneSample, Box::new(outcome(Level::OneSample))),
    );
    assert_eq!(app.number(|v| v.bulk_pa).unwrap().1, Level::OneSample);
    assert!(!app.is_final());
    deliver(
        &mut app,
        Reply::Level(Level::Full, Box::new(outcome(Level::Full))),
    );
    assert!(app.is_final());
    assert!(app.results.refining);
    deliver(&mut app, Reply::Done);
    assert!(!app.results.refining);
    // A new move keeps the old numbers visible as stale until new ones come.
    press(&mut app, KeyCode::Left);
    let (_, l, fresh) = app.number(|v| v.bulk_pa).unwrap();
    assert_eq!((l, fresh), (Level::Full, false));
}

#[test]
fn worker_failure_is_shown_and_the_app_keeps_going() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    resubmit(&mut app);
    deliver(
        &mut app,
        Reply::Failed(Level::OneSample, "engine panicked: boom".into()),
    );
    assert_eq!(app.results.failures.len(), 1);
    assert!(app.results.failures[0].1.contains("boom"));
    // Still responsive: a key press submits a new job and clears the failure list.
    select(&mut app, Control::C0);
    let e = press(&mut app, KeyCode::Left);
    assert_eq!(solve_jobs(&e).len(), 1);
    assert!(app.results.failures.is_empty());
}

#[test]
fn curve_is_kept_when_only_its_own_slider_moves() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    select(&mut app, Control::Alpha);
    let e = press(&mut app, KeyCode::Right);
    let job = solve_jobs(&e)[0];
    assert_eq!(
        job.curve.len(),
        CURVE_POINTS,
        "a new curve needs every point"
    );
    // The curve points vary α over its whole range, nothing else.
    let g = app.results.generation;
    for (i, _) in &job.curve {
        let mut o = outcome(Level::OneSample);
        o.report.values.network.saturation = 0.01 * *i as f64;
        update(
            &mut app,
            Action::Worker(Msg {
                generation: g,
                reply: Reply::CurvePoint(*i, Box::new(o)),
            }),
        );
    }
    assert!(
        app.results
            .curve
            .as_ref()
            .unwrap()
            .points
            .iter()
            .all(Option::is_some)
    );
    let e = press(&mut app, KeyCode::Right);
    assert!(
        solve_jobs(&e)[0].curve.is_empty(),
        "same curve: nothing to recompute"
    );
    // Another slider changes the curve's other parameters: recomputed, still along the
    // x the user picked (selecting or moving a slider does not change it).
    select(&mut app, Control::CementPoisson);
    let e = press(&mut app, KeyCode::Right);
    let job = solve_jobs(&e)[0];
    assert_eq!(job.curve.len(), CURVE_POINTS);
    let c = app.results.curve.as_ref().unwrap();
    assert_eq!(
        (c.control, c.x),
        (Control::Alpha, cempack::tui::state::curve::CurveX::S)
    );
}

#[test]
fn help_overlay_swallows_keys_until_closed() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    press(&mut app, KeyCode::Char('?'));
    assert_eq!(app.view.mode, Mode::Help);
    let sc = app.edit.scenario.clone();
    let e = press(&mut app, KeyCode::Right);
    assert!(e.is_empty() && app.edit.scenario == sc);
    press(&mut app, KeyCode::Esc);
    assert_eq!(app.view.mode, Mode::Normal);
    press(&mut app, KeyCode::Tab);
    assert_eq!(app.view.picture, Picture::ZofH);
    press(&mut app, KeyCode::BackTab);
    press(&mut app, KeyCode::BackTab);
    assert_eq!(app.view.picture, Picture::Collapse);
    press(&mut app, KeyCode::Char('q'));
    assert!(app.view.quit);
}

#[test]
fn save_and_open_prompts_produce_file_effects() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    press(&mut app, KeyCode::Char('s'));
    assert!(matches!(app.view.mode, Mode::SaveAs { .. }));
    for _ in 0..20 {
        press(&mut app, KeyCode::Backspace);
    }
    for c in "mine".chars() {
        press(&mut app, KeyCode::Char(c));
    }
    let e = press(&mut app, KeyCode::Enter);
    match &e[..] {
        [Effect::SavePreset { path, scenario, .. }] => {
            assert_eq!(path, &d.path().join("mine.ron"));
            assert_eq!(**scenario, app.edit.scenario);
        }
        other => panic!("{other:?}"),
    }
    let e = press(&mut app, KeyCode::Char('o'));
    assert!(matches!(&e[..], [Effect::ListPresets]));
    update(
        &mut app,
        Action::PresetsListed(
            ["a.ron", "mine.ron"]
                .iter()
                .map(|n| cempack::tui::io::presets::Item {
                    name: n.to_string(),
                    shipped: false,
                })
                .collect(),
        ),
    );
    press(&mut app, KeyCode::Down);
    let e = press(&mut app, KeyCode::Enter);
    match &e[..] {
        [Effect::LoadPreset(cempack::tui::io::presets::Origin::File(p))] => {
            assert_eq!(p, &d.path().join("mine.ron"))
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn choosing_a_state_that_is_not_shipped_says_so() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    select(&mut app, Control::State);
    let e = press(&mut app, KeyCode::Right);
    assert_eq!(solve_jobs(&e).len(), 1);
    assert_eq!(
        app.edit.scenario.source,
        cempack::scenario::PackSource::State(1)
    );
    let st = app.view.status.clone().unwrap();
    assert!(st.error && st.text.contains("not shipped"), "{st:?}");
}
