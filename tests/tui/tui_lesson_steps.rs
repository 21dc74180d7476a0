//! Every step of every shipped lesson at 80×24 (insta snapshots), and the keys inside a
//! lesson: `?`, `i`, `x` come back to the step, `p` and `y` act there, leaving offers to
//! restore the scenario the lesson started from, the header names the lesson.

use crate::tui_support::*;
use cempack::scenario::Scenario;
use cempack::tui::App;
use cempack::tui::lessons::{self, SHIPPED};
use cempack::tui::state::app::Mode;
use cempack::tui::update::Effect;
use cempack::tui::worker::Reply;
use cempack::tui::worker::compute::Level;
use ratatui::crossterm::event::KeyCode;

/// Deliver every level of the current job, with the moduli, z* and S scaled by
/// `1 + 0.1 f` (synthetic data: the steps of a lesson show different numbers).
fn deliver_scaled(app: &mut App, f: f64) {
    for l in Level::ALL {
        let mut o = outcome_for(&app.edit.scenario, l);
        let scale = 1.0 + 0.1 * f;
        let v = &mut o.report.values;
        v.network.z_star *= scale;
        v.network.saturation *= scale;
        v.network.kn_mean_egr /= scale;
        v.bulk_pa = v.bulk_pa.map(|x| x * scale);
        v.shear_pa = v.shear_pa.map(|x| x * scale * scale);
        deliver(app, Reply::Level(l, Box::new(o)));
    }
    deliver(app, Reply::Done);
}

/// Press `code` and deliver the solve it asks for, scaled by `f`.
fn step(app: &mut App, code: KeyCode, f: f64) {
    let e = press(app, code);
    if e.iter().any(|x| matches!(x, Effect::Solve(_))) {
        deliver_scaled(app, f);
    }
}

/// An app with lesson `i` started (its first step solved).
fn started(dir: &std::path::Path, i: usize) -> App {
    let mut app = with_all_levels(app_in(dir));
    press(&mut app, KeyCode::Char('L'));
    for _ in 0..i {
        press(&mut app, KeyCode::Down);
    }
    step(&mut app, KeyCode::Enter, 0.0);
    app
}

/// The last word of each part of step `k`'s pane is on `screen`: nothing is cut.
fn assert_whole(app: &App, screen: &str, k: usize, answered: bool) {
    let Mode::Lesson(st) = &app.view.mode else {
        panic!("{:?}", app.view.mode)
    };
    let l = st.lesson();
    let step = &l.steps[k];
    let (sets, with) = cempack::tui::view::lesson::strip(st, k);
    let then_now = cempack::tui::view::lesson::then_now(app, st, k);
    let mut parts = vec![&step.text, &step.question, &sets, &with, &then_now];
    if answered {
        parts.push(&step.answer);
    } else if k > 0 {
        parts.push(&l.steps[k - 1].answer);
    }
    // The pane is the left 33 columns of the rows below the header.
    let pane: String = screen
        .lines()
        .skip(2)
        .take(12)
        .map(|row| row.chars().take(33).collect::<String>() + "\n")
        .collect();
    for p in parts {
        if let Some(last) = p.split_whitespace().last() {
            assert!(
                pane.contains(last),
                "{} step {}: {last:?} cut:\n{pane}",
                l.title,
                k + 1
            );
        }
    }
    assert!(
        !then_now.starts_with("step") || k > 0,
        "{}: then → now on the first step",
        l.title
    );
}

#[test]
fn every_lesson_step_at_80x24() {
    let d = tempfile::tempdir().unwrap();
    for (i, (name, _)) in SHIPPED.iter().enumerate() {
        let l = &lessons::shipped()[i];
        let mut app = started(d.path(), i);
        let stem = name.trim_end_matches(".ron");
        for k in 0..l.steps.len() {
            if k > 0 {
                step(&mut app, KeyCode::Right, k as f64);
            }
            let s = screen(&app, 80, 24);
            assert_whole(&app, &s, k, false);
            insta::assert_snapshot!(format!("{stem}_step_{}", k + 1), s);
        }
        // Next on the last step shows its answer.
        press(&mut app, KeyCode::Right);
        let s = screen(&app, 80, 24);
        assert_whole(&app, &s, l.steps.len() - 1, true);
        insta::assert_snapshot!(format!("{stem}_answered"), s);
    }
}

fn in_step(app: &App) -> Option<usize> {
    match &app.view.mode {
        Mode::Lesson(st) => st.step,
        _ => None,
    }
}

#[test]
fn help_explain_and_export_open_over_a_lesson_and_come_back_to_it() {
    let d = tempfile::tempdir().unwrap();
    let mut app = started(d.path(), 0);
    step(&mut app, KeyCode::Right, 1.0);
    assert_eq!(in_step(&app), Some(1));
    // `?` opens the help; Esc comes back to the same step.
    press(&mut app, KeyCode::Char('?'));
    assert_eq!(app.view.mode, Mode::Help);
    assert!(render(&app, 80, 24).contains("help —"));
    press(&mut app, KeyCode::Esc);
    assert_eq!(in_step(&app), Some(1));
    // `i` explains the step's first row (z*), then Esc comes back.
    press(&mut app, KeyCode::Char('i'));
    assert_eq!(app.view.mode, Mode::Explain);
    let s = render(&app, 80, 24);
    assert!(s.contains("z* — i or Esc to close"), "{s}");
    press(&mut app, KeyCode::Char('i'));
    assert_eq!(in_step(&app), Some(1));
    assert_eq!(app.view.result_cursor, None);
    // `x` asks for the folder; Enter exports and comes back to the step.
    app.edit.export_dir = d.path().to_path_buf();
    press(&mut app, KeyCode::Char('x'));
    assert!(matches!(app.view.mode, Mode::ExportTo { .. }));
    let e = press(&mut app, KeyCode::Enter);
    assert!(matches!(e.as_slice(), [Effect::Export(_)]), "{e:?}");
    assert_eq!(in_step(&app), Some(1));
    // Esc at the folder prompt also comes back.
    press(&mut app, KeyCode::Char('x'));
    press(&mut app, KeyCode::Esc);
    assert_eq!(in_step(&app), Some(1));
    // The lesson goes on where it was.
    step(&mut app, KeyCode::Right, 2.0);
    assert_eq!(in_step(&app), Some(2));
}

#[test]
fn pin_and_the_curve_quantity_act_inside_a_lesson() {
    let d = tempfile::tempdir().unwrap();
    let mut app = started(d.path(), 0);
    assert!(app.results.baseline().is_none());
    press(&mut app, KeyCode::Char('p'));
    assert!(app.results.baseline().is_some());
    let y = app.view.curve_y;
    press(&mut app, KeyCode::Char('y'));
    assert_ne!(app.view.curve_y, y);
    assert_eq!(in_step(&app), Some(0));
}

#[test]
fn leaving_a_lesson_offers_to_restore_the_scenario_it_started_from() {
    let d = tempfile::tempdir().unwrap();
    // The user's own scenario: c0 0.5, saved so that `L` does not ask.
    let mine = Scenario {
        c0: 0.5,
        ..Scenario::default()
    };
    let mut app = with_all_levels(App::new(mine.clone(), vec![], d.path().to_path_buf()));
    app.view.colour = false;
    press(&mut app, KeyCode::Char('L'));
    step(&mut app, KeyCode::Enter, 0.0);
    assert_ne!(app.edit.scenario, mine);
    // Esc asks whether to restore it.
    press(&mut app, KeyCode::Esc);
    assert!(render(&app, 80, 24).contains("restore the scenario you had?"));
    // y restores it and solves it.
    let e = press(&mut app, KeyCode::Char('y'));
    assert!(matches!(e.as_slice(), [Effect::Solve(_)]), "{e:?}");
    assert_eq!(app.view.mode, Mode::Normal);
    assert_eq!(app.edit.scenario, mine);
    // n (or Esc) keeps the step's scenario.
    press(&mut app, KeyCode::Char('L'));
    if matches!(app.view.mode, Mode::ConfirmDiscard { .. }) {
        press(&mut app, KeyCode::Char('y'));
    }
    step(&mut app, KeyCode::Enter, 0.0);
    let step1 = app.edit.scenario.clone();
    press(&mut app, KeyCode::Esc);
    assert!(press(&mut app, KeyCode::Char('n')).is_empty());
    assert_eq!(app.edit.scenario, step1);
}

#[test]
fn a_lesson_on_a_changed_scenario_asks_first_and_the_header_names_the_lesson() {
    let d = tempfile::tempdir().unwrap();
    let mut app = with_all_levels(app_in(d.path()));
    app.edit.scenario.c0 = 0.5;
    press(&mut app, KeyCode::Char('L'));
    assert!(matches!(app.view.mode, Mode::ConfirmDiscard { .. }));
    assert!(render(&app, 80, 24).contains("start a lesson?"));
    press(&mut app, KeyCode::Char('y'));
    step(&mut app, KeyCode::Enter, 0.0);
    let s = render(&app, 80, 24);
    let header = s.lines().next().unwrap();
    assert!(
        header.contains("lesson: Bonds raise the coordination · state 4"),
        "{header}"
    );
    assert!(!header.contains("(modified)"), "{header}");
}

#[test]
fn a_step_says_what_it_sets_answers_the_last_question_and_shows_then_and_now() {
    let d = tempfile::tempdir().unwrap();
    let mut app = started(d.path(), 0);
    // An earlier status does not stay on the step's screen.
    app.say("a/R = 1,5: out of range".into(), true);
    step(&mut app, KeyCode::Right, 1.0);
    assert!(app.view.status.is_none());
    let s = render(&app, 80, 24);
    let l = &lessons::shipped()[0];
    assert!(s.contains("sets h0/d 0.020"), "{s}");
    assert!(s.contains("with state 4"), "{s}");
    // Step 1's answer, and z* then (step 1: 5.40) → now (scaled by 1.1: 5.94).
    let answer: String = l.steps[0].answer.chars().take(20).collect();
    assert!(s.contains(&format!("✓ {answer}")), "{s}");
    assert!(s.contains("step 1→2: z* 5.40→5.94"), "{s}");
}

#[test]
fn g_opens_the_glossary_in_the_help_from_the_main_screen_and_from_a_lesson() {
    let d = tempfile::tempdir().unwrap();
    let mut app = with_all_levels(app_in(d.path()));
    app.view.size = Some((80, 24));
    press(&mut app, KeyCode::Char('g'));
    assert_eq!(app.view.mode, Mode::Help);
    let s = render(&app, 80, 24);
    for term in ["glossary", "rattler", "pruning"] {
        assert!(s.contains(term), "{term}:\n{s}");
    }
    insta::assert_snapshot!("glossary_80x24", screen(&app, 80, 24));
    press(&mut app, KeyCode::Esc);
    assert_eq!(app.view.mode, Mode::Normal);
    // Every term the glossary lists is in the help, reachable by scrolling.
    let all: String = cempack::tui::view::help::lines(cempack::tui::theme::Theme { colour: false })
        .iter()
        .map(|l| l.to_string() + "\n")
        .collect();
    for (term, _) in cempack::tui::view::help::GLOSSARY {
        assert!(all.contains(term), "{term}");
    }
    // From a lesson step: the glossary, then Esc back to the same step.
    let mut app = started(d.path(), 0);
    app.view.size = Some((80, 24));
    press(&mut app, KeyCode::Char('g'));
    assert_eq!(app.view.mode, Mode::Help);
    assert!(render(&app, 80, 24).contains("rattler"));
    press(&mut app, KeyCode::Esc);
    assert_eq!(in_step(&app), Some(0));
}
