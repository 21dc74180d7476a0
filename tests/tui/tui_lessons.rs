//! Lessons (`L`): the lesson files parse and check, bad ones are refused with the step and
//! field named, every shipped trend claim holds on the engine, a lesson is walked at the
//! update level, and every step fits at 80×24.

use crate::tui_support::*;
use cempack::scenario::{Engine, Fidelity, Samples, Scenario};
use cempack::tui::lessons::{self, Claim, SHIPPED};
use cempack::tui::state::action::Action;
use cempack::tui::state::app::{Mode, Picture};
use cempack::tui::update::{Effect, update};
use ratatui::crossterm::event::KeyCode;

/// A small lesson of two steps (test data).
pub(crate) const SMALL: &str = r#"(
    title: "t",
    cites: "Fig. 5",
    steps: [
        (
            change: (source: State(4), c0: 0.5),
            text: "first",
            question: "why?",
            look: (picture: ZofH, rows: ["z_star"]),
        ),
        (
            change: (morphology: Bridging(alpha: 0.3, h0_d: 0.02)),
            text: "second",
            question: "and now?",
            claims: [Rises("z_star"), Below("g_over_gv", "k_over_kv")],
        ),
    ],
)"#;

#[test]
fn a_lesson_parses_with_partial_changes_that_accumulate() {
    let l = lessons::parse(SMALL, "small.ron").expect("parses");
    assert_eq!(l.steps.len(), 2);
    assert_eq!(l.steps[0].change.c0, Some(0.5));
    assert_eq!(l.steps[1].claims[0], Claim::Rises("z_star".into()));
    let base = Scenario::default();
    let s1 = l.scenario_at(&base, 1);
    // Step 2 keeps step 1's c0 and state and adds its morphology.
    assert_eq!(s1.c0, 0.5);
    assert_eq!(s1.source, cempack::scenario::PackSource::State(4));
    assert_eq!(
        s1.morphology,
        cempack::network::Morphology::Bridging {
            alpha: 0.3,
            h0_d: 0.02
        }
    );
    assert_eq!(l.scenario_at(&base, 0).morphology, base.morphology);
}

#[test]
fn every_shipped_lesson_passes_check_and_cites_the_paper() {
    assert!(SHIPPED.len() >= 5);
    for (name, text) in SHIPPED {
        let l = lessons::parse(text, name).unwrap_or_else(|e| panic!("{e}"));
        assert!(
            l.cites.contains("Fig.") || l.cites.contains("section"),
            "{name} cites {}",
            l.cites
        );
        assert!(l.steps.len() >= 3, "{name}");
        // Every question is answered (on the next step, or when the last one is done).
        for (k, st) in l.steps.iter().enumerate() {
            assert!(!st.answer.trim().is_empty(), "{name} step {}", k + 1);
        }
        // The file on disk is the one embedded.
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("lessons")
            .join(name);
        assert_eq!(lessons::load(&path).unwrap(), l);
    }
    let all: String = lessons::shipped().iter().map(|l| l.cites.clone()).collect();
    for fig in [
        "Fig. 5",
        "Fig. 9",
        "Figs. 15-16",
        "Fig. 3",
        "Fig. 11",
        "Fig. 14",
        "Fig. 18",
    ] {
        assert!(all.contains(fig), "no lesson cites {fig}: {all}");
    }
}

#[test]
fn bad_lessons_are_refused_with_the_place() {
    let e = lessons::parse("(\n  title: \"t\",\n  cites: 5,\n)", "bad.ron")
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("bad.ron:3:"), "{e}");
    assert!(!e.contains('\n'), "{e}");

    let out_of_range = SMALL.replace("c0: 0.5", "c0: -1.0");
    let e = lessons::parse(&out_of_range, "r.ron")
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("r.ron: step 1 (of 2), field change.c0: invalid parameter c0 = -1"),
        "{e}"
    );
    let h0 = SMALL.replace("h0_d: 0.02", "h0_d: 0.3");
    let e = lessons::parse(&h0, "h.ron").unwrap_err().to_string();
    assert!(
        e.contains("step 2 (of 2), field change.morphology.h0_d") && e.contains("h0 = 0.3"),
        "{e}"
    );
    let unknown = SMALL.replace("\"z_star\"]", "\"z_starr\"]");
    let e = lessons::parse(&unknown, "u.ron").unwrap_err().to_string();
    assert!(
        e.contains("step 1") && e.contains("\"z_starr\" is not a quantity"),
        "{e}"
    );
    let long = SMALL.replace("\"first\"", &format!("{:?}", "x".repeat(300)));
    let e = lessons::parse(&long, "l.ron").unwrap_err().to_string();
    assert!(
        e.contains("step 1 (of 2), field text: 300 characters"),
        "{e}"
    );
    let long_answer = SMALL.replace(
        "question: \"why?\",",
        &format!("question: \"why?\", answer: {:?},", "y".repeat(90)),
    );
    let e = lessons::parse(&long_answer, "a.ron")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("step 1 (of 2), field answer: 90 characters"),
        "{e}"
    );
    let first_trend = SMALL.replace(
        "look: (picture: ZofH",
        "claims: [Falls(\"bulk_pa\")],\n            look: (picture: ZofH",
    );
    let e = lessons::parse(&first_trend, "f.ron")
        .unwrap_err()
        .to_string();
    assert!(e.contains("no previous step"), "{e}");
}

#[test]
fn a_claim_bound_that_is_not_a_number_or_reversed_is_refused() {
    // RON reads `-NaN` and `inf` as numbers; a claim with such a bound, or with the bounds
    // reversed, can never hold whatever the engine computes.
    for (bounds, file) in [
        ("0.85, -NaN", "nan.ron"),
        ("inf, 2.0", "inf.ron"),
        ("2.0, 1.0", "reversed.ron"),
    ] {
        let text = SMALL.replace("Rises(\"z_star\")", &format!("Ratio(\"z_star\", {bounds})"));
        assert_ne!(text, SMALL);
        let e = lessons::parse(&text, file).unwrap_err().to_string();
        assert!(
            e.starts_with(&format!("{file}: step 2 (of 2), field claims: Ratio(")),
            "{e}"
        );
        assert!(e.contains("must be finite numbers"), "{e}");
    }
    let ok = SMALL.replace("Rises(\"z_star\")", "Between(\"z_star\", 1.0, 1.0)");
    assert!(lessons::parse(&ok, "ok.ron").is_ok());
}

/// The report keys of one engine evaluation at the lesson's step, one sample, with the
/// ratios the results panel shows (K/K_u, G/G_u) and, when `forces` asks for them, the
/// statistics of the bond forces under shear (the forces picture's load): the cemented
/// bonds' under their own keys, the uncemented contacts' as `uncemented.<key>`.
fn values(engine: &mut Engine, s: &Scenario, forces: bool) -> serde_json::Value {
    let mut s = s.clone();
    s.samples = Samples::One(s.first_sample());
    engine.set_bond_forces(forces.then_some(cempack::mechanics::Load::Shear));
    let r = engine
        .evaluate(&s, Fidelity::OneSample { tol: 1e-6 }, None)
        .unwrap_or_else(|e| panic!("{e}"));
    let mut v = serde_json::to_value(&r).unwrap();
    let ratio = |a: Option<f64>, b: Option<f64>| a.zip(b).map(|(a, b)| a / b);
    let m = v.as_object_mut().unwrap();
    for (key, x) in [
        (
            "k_over_k0",
            ratio(r.values.bulk_pa, r.values.bulk_uncemented_pa),
        ),
        (
            "g_over_g0",
            ratio(r.values.shear_pa, r.values.shear_uncemented_pa),
        ),
    ] {
        m.insert(key.into(), serde_json::json!(x));
    }
    if let Some(f) = &r.bond_forces {
        let stats = |x: &cempack::mechanics::ForceStats| serde_json::to_value(x).unwrap();
        for (k, x) in stats(&f.cemented).as_object().unwrap() {
            m.insert(k.clone(), x.clone());
        }
        if let Some(u) = &f.uncemented {
            for (k, x) in stats(u).as_object().unwrap() {
                m.insert(format!("uncemented.{k}"), x.clone());
            }
        }
    }
    v
}

/// What a lesson says happens is what the engine computes: every claim of every shipped
/// lesson, on the lesson's scenarios at one sample (bond models as the lesson sets them;
/// the shipped lessons use the fit and the table, both quick).
#[test]
fn every_shipped_trend_claim_holds_on_the_engine() {
    let mut engine = Engine::new();
    let base = Scenario::default();
    let mut checked = 0;
    for (name, text) in SHIPPED {
        let l = lessons::parse(text, name).unwrap();
        let mut prev: Option<serde_json::Value> = None;
        for (k, st) in l.steps.iter().enumerate() {
            let needs_this = !st.claims.is_empty();
            let needs_next = l.steps.get(k + 1).is_some_and(|n| !n.claims.is_empty());
            if !needs_this && !needs_next {
                prev = None;
                continue;
            }
            let s = l.scenario_at(&base, k);
            assert_ne!(s.model, cempack::bond::BondModelKind::Slab, "{name}: slow");
            let v = values(&mut engine, &s, st.look.picture == Some(Picture::Forces));
            for c in &st.claims {
                let get = |key: &str| v.get(key).and_then(|x| x.as_f64());
                let before = |key: &str| {
                    prev.as_ref()
                        .and_then(|p| p.get(key))
                        .and_then(|x| x.as_f64())
                };
                if let Some(why) = c.fails(get, before) {
                    panic!("{name} step {}: {why}", k + 1);
                }
                checked += 1;
            }
            prev = Some(v);
        }
    }
    assert!(checked >= 20, "only {checked} claims");
}

#[test]
fn a_false_claim_is_caught() {
    let v = |x: f64| move |_: &str| Some(x);
    assert!(
        Claim::Rises("bulk_pa".into())
            .fails(v(1.0), v(2.0))
            .is_some()
    );
    assert!(
        Claim::Rises("bulk_pa".into())
            .fails(v(2.0), v(1.0))
            .is_none()
    );
    assert!(
        Claim::Ratio("g".into(), 0.9, 1.0)
            .fails(v(0.8), v(1.0))
            .is_some()
    );
    assert!(Claim::Falls("g".into()).fails(|_| None, v(1.0)).is_some());
}

#[test]
fn walking_a_lesson_sets_each_steps_scenario_and_picture() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    let before = app.edit.scenario.clone();
    let e = press(&mut app, KeyCode::Char('L'));
    assert!(matches!(e.as_slice(), [Effect::ListLessons(_)]), "{e:?}");
    let Mode::Lesson(st) = &app.view.mode else {
        panic!("{:?}", app.view.mode)
    };
    assert_eq!(st.step, None);
    let lesson = st.lesson().clone();
    // Enter starts the first lesson: step 1's scenario, solved, its picture shown.
    let e = press(&mut app, KeyCode::Enter);
    assert!(matches!(e.as_slice(), [Effect::Solve(_)]), "{e:?}");
    assert_eq!(app.edit.scenario, lesson.scenario_at(&before, 0));
    assert_eq!(app.view.picture, Picture::ZofH);
    let e = press(&mut app, KeyCode::Right);
    assert!(matches!(e.as_slice(), [Effect::Solve(_)]));
    assert_eq!(app.edit.scenario, lesson.scenario_at(&before, 1));
    let Mode::Lesson(st) = &app.view.mode else {
        panic!()
    };
    assert_eq!(st.step, Some(1));
    // Back: exactly step 1's scenario again.
    press(&mut app, KeyCode::Char('b'));
    assert_eq!(app.edit.scenario, lesson.scenario_at(&before, 0));
    // Past the last step nothing changes and the status says how to leave.
    for _ in 0..lesson.steps.len() + 2 {
        press(&mut app, KeyCode::Char('n'));
    }
    assert_eq!(
        app.edit.scenario,
        lesson.scenario_at(&before, lesson.steps.len() - 1)
    );
    assert!(app.view.status.as_ref().unwrap().text.contains("last step"));
    // Slider keys do not act inside a lesson; Esc leaves with the scenario kept.
    let kept = app.edit.scenario.clone();
    assert!(
        cempack::tui::state::keymap::action_for(app.view.mode.context(), &key(KeyCode::Char('l')))
            .is_none()
    );
    update(
        &mut app,
        Action::Adjust(cempack::tui::state::action::Step::Fine(1)),
    );
    assert_eq!(app.edit.scenario, kept);
    // Esc asks whether to restore the scenario the lesson started from; n keeps the step's.
    press(&mut app, KeyCode::Esc);
    press(&mut app, KeyCode::Char('n'));
    assert_eq!(app.view.mode, Mode::Normal);
    assert_eq!(app.edit.scenario, kept);
}

#[test]
fn the_lesson_list_moves_and_closes() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    press(&mut app, KeyCode::Char('L'));
    press(&mut app, KeyCode::Down);
    press(&mut app, KeyCode::Down);
    let Mode::Lesson(st) = &app.view.mode else {
        panic!()
    };
    assert_eq!(st.cursor, 2);
    let screen = render(&app, 80, 24);
    assert!(screen.contains("▶ Voigt overestimates G"), "{screen}");
    press(&mut app, KeyCode::Esc);
    assert_eq!(app.view.mode, Mode::Normal);
    assert_eq!(app.edit.scenario, Scenario::default());
}

/// Every step of every shipped lesson fits the pane at 80×24: the question's last word
/// and the "look" line are on screen.
#[test]
fn every_lesson_step_fits_at_80x24() {
    let d = tempfile::tempdir().unwrap();
    for (i, l) in lessons::shipped().iter().enumerate() {
        for k in 0..l.steps.len() {
            let mut app = app_in(d.path());
            press(&mut app, KeyCode::Char('L'));
            for _ in 0..i {
                press(&mut app, KeyCode::Down);
            }
            press(&mut app, KeyCode::Enter);
            for _ in 0..k {
                press(&mut app, KeyCode::Right);
            }
            let screen = render(&app, 80, 24);
            let q = &l.steps[k].question;
            let last = q.split_whitespace().last().unwrap();
            let look = cempack::tui::view::lesson::look_text(l, k);
            let look_start: String = look.chars().take(10).collect();
            assert!(
                screen.contains(last) && screen.contains(&format!("look: {look_start}")),
                "{} step {}:\n{screen}",
                l.title,
                k + 1
            );
            assert!(screen.contains(&format!("step {}/{}", k + 1, l.steps.len())));
        }
    }
}
