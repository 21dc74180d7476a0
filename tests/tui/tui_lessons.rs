//! Lessons (`L`) and export (`x`): the lesson files parse and check, bad ones are refused
//! with the step and field named, every shipped trend claim holds on the engine, a lesson
//! is walked at the update level, and an export writes files that parse back.

use crate::tui_support::*;
use cempack::scenario::{Engine, Fidelity, Report, SampleValues, Samples, Scenario};
use cempack::tui::lessons::{self, Claim, SHIPPED};
use cempack::tui::state::action::Action;
use cempack::tui::state::app::{Mode, Picture};
use cempack::tui::update::{Effect, update};
use cempack::tui::worker::Reply;
use cempack::tui::worker::compute::Level;
use ratatui::crossterm::event::KeyCode;

const SMALL: &str = r#"(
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

/// A synthetic report (test data) behind the synthetic outcome.
fn report() -> Report {
    let values = SampleValues {
        bulk_pa: Some(1.2e9),
        shear_pa: Some(0.75e9),
        ..SampleValues::default()
    };
    Report {
        values,
        fidelity: "one-sample".into(),
        n_samples: 1,
        samples: vec![0],
        notes: vec!["a note, with a comma".into()],
        ..Report::default()
    }
}

fn app_with_results(dir: &std::path::Path) -> cempack::tui::App {
    let mut app = app_in(dir);
    app.edit.export_dir = dir.join("out");
    std::fs::create_dir(&app.edit.export_dir).unwrap();
    cempack::tui::update::resubmit(&mut app);
    let mut o = outcome(Level::OneSample);
    o.report = report();
    deliver(&mut app, Reply::Level(Level::OneSample, Box::new(o)));
    app
}

/// `x`, then Enter at the folder prompt (its default): the export effect.
fn x_enter(app: &mut cempack::tui::App) -> Vec<Effect> {
    assert!(press(app, KeyCode::Char('x')).is_empty());
    press(app, KeyCode::Enter)
}

fn export(app: &mut cempack::tui::App) -> std::path::PathBuf {
    let mut e = x_enter(app);
    assert_eq!(e.len(), 1);
    let answer = cempack::tui::run_file_effect(&app.edit.presets_dir.clone(), e.pop().unwrap());
    let Action::Exported(path, _) = &answer else {
        panic!("{answer:?}")
    };
    let path = path.clone();
    update(app, answer);
    assert!(
        app.view
            .status
            .as_ref()
            .unwrap()
            .text
            .contains(&format!("exported to {}", path.display()))
    );
    path
}

#[test]
fn export_writes_files_that_parse_into_a_new_folder() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_with_results(d.path());
    app.view.picture = Picture::ZofH;
    let dir = export(&mut app);
    assert_eq!(dir, d.path().join("out/cempack-export-1"));
    let read =
        |n: &str| std::fs::read_to_string(dir.join(n)).unwrap_or_else(|e| panic!("{n}: {e}"));
    let json: serde_json::Value = serde_json::from_str(&read("report.json")).unwrap();
    assert_eq!(json["bulk_pa"].as_f64(), Some(1.2e9));
    assert_eq!(json, serde_json::to_value(report()).unwrap());
    let csv = read("report.csv");
    let csv = cempack::provenance::strip_comments(&csv);
    let (head, row) = csv.split_once('\n').unwrap();
    assert!(
        head.contains("bulk_pa [Pa]") && head.contains("z_star [1]"),
        "{head}"
    );
    let header = cempack::sweep::rows::split_csv_line(head);
    let cells = cempack::sweep::rows::split_csv_line(row.trim_end());
    assert_eq!(header.len(), cells.len(), "{csv}");
    let k = header.iter().position(|h| h == "bulk_pa [Pa]").unwrap();
    assert_eq!(cells[k].parse::<f64>().unwrap(), 1.2e9);
    let z = read("z_of_h.csv");
    let mut lines = cempack::provenance::strip_comments(&z).lines();
    assert_eq!(lines.next(), Some("h [d],z [1]"));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 21);
    assert_eq!(rows[2], vec![2.0 * 0.005, 4.6 + 30.0 * (2.0 * 0.005)]);
    assert!(read("picture.svg").contains("<svg"));
    let preset = cempack::preset::load(&dir.join("preset.ron")).unwrap();
    assert_eq!(preset.scenario, app.edit.scenario);
    // Never overwrite: the next export makes a new folder.
    assert_eq!(export(&mut app), d.path().join("out/cempack-export-2"));
}

#[test]
fn export_of_the_slice_has_its_svg() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_with_results(d.path());
    app.view.picture = Picture::Slice;
    let mut e = x_enter(&mut app);
    let answer = cempack::tui::run_file_effect(d.path(), e.pop().unwrap());
    let Action::Exported(dir, missing) = &answer else {
        panic!("{answer:?}")
    };
    assert_eq!(missing, "");
    assert!(dir.join("picture.svg").exists() && dir.join("slice.svg").exists());
    let grains = std::fs::read_to_string(dir.join("slice_grains.csv")).unwrap();
    let grains = cempack::provenance::strip_comments(&grains);
    assert!(grains.starts_with("x [R],y [R],radius [R]\n"), "{grains}");
    assert_eq!(grains.lines().count(), 5);
}

#[test]
fn export_never_takes_a_report_of_another_scenario() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_with_results(d.path());
    // A new scenario: the old report is stale and is not exported as this one's.
    press(&mut app, KeyCode::Char('r'));
    let mut e = x_enter(&mut app);
    let answer = cempack::tui::run_file_effect(d.path(), e.pop().unwrap());
    let Action::Exported(dir, missing) = &answer else {
        panic!("{answer:?}")
    };
    assert!(missing.contains("no report yet"), "{missing}");
    assert!(!dir.join("report.json").exists());
    assert!(dir.join("preset.ron").exists());
}

/// The one-line error the runtime answers to the export effects of `e`, shown by `update`.
fn export_error(app: &mut cempack::tui::App, mut e: Vec<Effect>) -> String {
    assert_eq!(e.len(), 1, "{e:?}");
    let answer = cempack::tui::run_file_effect(&app.edit.presets_dir.clone(), e.pop().unwrap());
    assert!(matches!(answer, Action::FileError(_)), "{answer:?}");
    update(app, answer);
    let st = app.view.status.clone().unwrap();
    assert!(st.error && !st.text.contains('\n'), "{st:?}");
    st.text
}

#[test]
fn x_asks_for_the_folder_prefilled_and_selected() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_with_results(d.path());
    let out = app.edit.export_dir.clone();
    press(&mut app, KeyCode::Char('x'));
    assert_eq!(
        app.view.mode,
        Mode::ExportTo {
            buffer: out.display().to_string(),
            fresh: true
        }
    );
    assert!(render(&app, 80, 24).contains("export into "));
    // Esc cancels: nothing is written.
    assert!(press(&mut app, KeyCode::Esc).is_empty());
    assert_eq!(app.view.mode, Mode::Normal);
    assert_eq!(std::fs::read_dir(&out).unwrap().count(), 0);
    // Typing replaces the selected default; a folder that does not exist is refused
    // with the path, and nothing is created.
    press(&mut app, KeyCode::Char('x'));
    let missing = d.path().join("nowhere");
    for c in missing.display().to_string().chars() {
        press(&mut app, KeyCode::Char(c));
    }
    let e = press(&mut app, KeyCode::Enter);
    let m = export_error(&mut app, e);
    assert!(
        m.contains(&missing.display().to_string()) && m.contains("no such folder"),
        "{m}"
    );
    assert!(!missing.exists());
    // The refused folder is the next default; a file is not a folder either.
    let file = d.path().join("a-file");
    std::fs::write(&file, "x").unwrap();
    press(&mut app, KeyCode::Char('x'));
    let Mode::ExportTo { buffer, .. } = &app.view.mode else {
        panic!("{:?}", app.view.mode)
    };
    assert_eq!(buffer, &missing.display().to_string());
    for c in file.display().to_string().chars() {
        press(&mut app, KeyCode::Char(c));
    }
    let e = press(&mut app, KeyCode::Enter);
    let m = export_error(&mut app, e);
    assert!(m.contains("a-file") && m.contains("not a folder"), "{m}");
    // A folder typed over the default receives the export; the status names the path.
    let other = d.path().join("other");
    std::fs::create_dir(&other).unwrap();
    press(&mut app, KeyCode::Char('x'));
    for c in other.display().to_string().chars() {
        press(&mut app, KeyCode::Char(c));
    }
    let mut e = press(&mut app, KeyCode::Enter);
    let answer = cempack::tui::run_file_effect(&app.edit.presets_dir.clone(), e.pop().unwrap());
    update(&mut app, answer);
    let want = other.join("cempack-export-1");
    assert!(want.join("preset.ron").exists());
    let st = app.view.status.clone().unwrap();
    assert!(
        !st.error && st.text.contains(&want.display().to_string()),
        "{st:?}"
    );
    // An emptied prompt says what it needs and stays open.
    press(&mut app, KeyCode::Char('x'));
    press(&mut app, KeyCode::Backspace);
    assert!(press(&mut app, KeyCode::Enter).is_empty());
    assert!(matches!(app.view.mode, Mode::ExportTo { .. }));
    assert!(app.view.status.as_ref().unwrap().error);
}

/// The lesson list with the runtime's answers applied (the user's lesson folder listed).
fn open_lessons(app: &mut cempack::tui::App) {
    let mut e = press(app, KeyCode::Char('L'));
    // A changed scenario: `L` asks first.
    if matches!(app.view.mode, Mode::ConfirmDiscard { .. }) {
        e = press(app, KeyCode::Char('y'));
    }
    for eff in e {
        let a = cempack::tui::run_file_effect(&app.edit.presets_dir.clone(), eff);
        update(app, a);
    }
}

fn lesson_state(app: &cempack::tui::App) -> &cempack::tui::state::lesson::LessonState {
    let Mode::Lesson(st) = &app.view.mode else {
        panic!("{:?}", app.view.mode)
    };
    st
}

/// Type `path` into the lesson file prompt (from the list) and answer its effect.
fn open_lesson_file(app: &mut cempack::tui::App, path: &std::path::Path) -> Action {
    let n = lesson_state(app).lessons.len();
    while lesson_state(app).cursor < n {
        press(app, KeyCode::Down);
    }
    assert!(press(app, KeyCode::Enter).is_empty());
    let (buf, fresh) = lesson_state(app).prompt.clone().expect("path prompt");
    assert!(fresh, "the pre-filled path is selected");
    assert!(buf.ends_with(std::path::MAIN_SEPARATOR), "{buf}");
    assert_eq!(
        app.view.mode.context(),
        cempack::tui::state::keymap::Context::Prompt
    );
    for c in path.display().to_string().chars() {
        press(app, KeyCode::Char(c));
    }
    let mut e = press(app, KeyCode::Enter);
    assert!(
        matches!(e.as_slice(), [Effect::LoadLesson(p)] if p == path),
        "{e:?}"
    );
    let answer = cempack::tui::run_file_effect(&app.edit.presets_dir.clone(), e.pop().unwrap());
    update(app, answer);
    let st = app.view.status.clone().unwrap();
    if st.error {
        Action::FileError(st.text)
    } else {
        Action::Tick
    }
}

#[test]
fn a_lesson_file_opens_from_the_list_and_a_bad_one_says_where() {
    let d = tempfile::tempdir().unwrap();
    let presets = d.path().join("presets");
    let mut app = app_in(&presets);
    open_lessons(&mut app);
    let n = SHIPPED.len();
    assert_eq!(lesson_state(&app).lessons.len(), n);
    // The list scrolls at 80×24: at its end, the file entry shows.
    for _ in 0..n {
        press(&mut app, KeyCode::Down);
    }
    let s = render(&app, 80, 24);
    assert!(s.contains("open a lesson file…"), "{s}");
    // A good file: checked, added to the list, selected; Enter starts it.
    let good = d.path().join("mine.ron");
    std::fs::write(&good, SMALL).unwrap();
    assert!(matches!(open_lesson_file(&mut app, &good), Action::Tick));
    let st = lesson_state(&app);
    assert_eq!((st.lessons.len(), st.cursor), (n + 1, n));
    assert_eq!(st.origins[n], "file");
    let e = press(&mut app, KeyCode::Enter);
    assert!(matches!(e.as_slice(), [Effect::Solve(_)]), "{e:?}");
    assert_eq!(app.edit.scenario.c0, 0.5);
    press(&mut app, KeyCode::Esc);
    press(&mut app, KeyCode::Char('n'));
    // A bad file: the checker's one-line error with the place; the app goes on, in the list.
    open_lessons(&mut app);
    let bad = d.path().join("bad.ron");
    std::fs::write(&bad, SMALL.replace("c0: 0.5", "c0: -1.0")).unwrap();
    let Action::FileError(m) = open_lesson_file(&mut app, &bad) else {
        panic!("bad lesson accepted")
    };
    let want = lessons::load(&bad).unwrap_err().to_string();
    assert_eq!(m, want);
    assert!(
        m.contains("bad.ron") && m.contains("step 1") && m.contains("c0"),
        "{m}"
    );
    assert_eq!(lesson_state(&app).lessons.len(), n);
    assert!(render(&app, 80, 24).contains("open a lesson file…"));
    // A file that does not exist: the same, with its path.
    let Action::FileError(m) = open_lesson_file(&mut app, &d.path().join("none.ron")) else {
        panic!()
    };
    assert!(m.contains("none.ron"), "{m}");
    // Esc in the prompt goes back to the list.
    press(&mut app, KeyCode::Enter);
    press(&mut app, KeyCode::Esc);
    assert!(lesson_state(&app).prompt.is_none());
}

#[test]
fn lessons_beside_the_user_presets_are_listed_as_user() {
    let d = tempfile::tempdir().unwrap();
    let presets = d.path().join("presets");
    let dir = d.path().join("lessons");
    std::fs::create_dir(&dir).unwrap();
    assert_eq!(lessons::user_dir(&presets), dir);
    std::fs::write(dir.join("a.ron"), SMALL).unwrap();
    std::fs::write(dir.join("b.ron"), "(title: ").unwrap();
    std::fs::write(dir.join("notes.txt"), "not a lesson").unwrap();
    // A copy of a shipped lesson is not listed twice.
    std::fs::write(dir.join("c.ron"), SHIPPED[0].1).unwrap();
    let mut app = app_in(&presets);
    open_lessons(&mut app);
    let st = lesson_state(&app);
    assert_eq!(st.lessons.len(), SHIPPED.len() + 1);
    assert_eq!(st.lessons.last().unwrap().title, "t");
    assert_eq!(st.origins.last(), Some(&"user"));
    for _ in 0..SHIPPED.len() {
        press(&mut app, KeyCode::Down);
    }
    let s = render(&app, 80, 24);
    assert!(s.contains("t  user"), "{s}");
    // The broken one is named in the status line, with its place.
    let status = app.view.status.clone().unwrap();
    assert!(status.error && status.text.contains("b.ron:"), "{status:?}");
}

#[test]
fn a_long_lesson_list_scrolls_to_keep_the_cursor_in_view() {
    let d = tempfile::tempdir().unwrap();
    let presets = d.path().join("presets");
    let dir = d.path().join("lessons");
    std::fs::create_dir(&dir).unwrap();
    for i in 0..8 {
        let text = SMALL.replace("title: \"t\"", &format!("title: \"mine {i}\""));
        std::fs::write(dir.join(format!("m{i}.ron")), text).unwrap();
    }
    let mut app = app_in(&presets);
    open_lessons(&mut app);
    let n = lesson_state(&app).lessons.len();
    assert_eq!(n, SHIPPED.len() + 8);
    // At the top: the first lesson shows, the last user lesson does not fit.
    let s = render(&app, 80, 24);
    assert!(
        s.contains(&format!("▶ {}", lesson_state(&app).lessons[0].title)),
        "{s}"
    );
    assert!(!s.contains("mine 7"), "{s}");
    // Down to "open a lesson file…": it and its hint are in view, the first lesson is not.
    for _ in 0..n {
        press(&mut app, KeyCode::Down);
    }
    let s = render(&app, 80, 24);
    assert!(
        s.contains("▶ open a lesson file…") && s.contains("mine 7"),
        "{s}"
    );
    assert!(s.contains("Enter asks for the path"), "{s}");
    assert!(!s.contains(&lesson_state(&app).lessons[0].title), "{s}");
}
