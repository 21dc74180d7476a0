//! Export (`x`): the folder prompt, files that parse back, the slice's SVG, and never a
//! report of another scenario.

use crate::tui_support::*;
use cempack::scenario::{Report, SampleValues};
use cempack::tui::state::action::Action;
use cempack::tui::state::app::{Mode, Picture};
use cempack::tui::update::{Effect, update};
use cempack::tui::worker::Reply;
use cempack::tui::worker::compute::Level;
use ratatui::crossterm::event::KeyCode;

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
