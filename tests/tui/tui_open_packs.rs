//! Opening a new pack or sample set inside the application (`O`): a pack file, a folder or a
//! pattern typed into a prompt; accepted packs become the scenario's source and the results
//! recompute, a bad path or pack leaves everything as it was and says why on the status
//! line. Update-level tests, the file effect run by the runtime's `run_file_effect`.

use crate::tui_support::*;
use cempack::scenario::{PackSource, Samples};
use cempack::tui::run_file_effect;
use cempack::tui::state::app::{App, Mode};
use cempack::tui::update::{Effect, update};
use ratatui::crossterm::event::KeyCode;
use std::path::{Path, PathBuf};

fn state_pack(k: usize) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("assets/states/s1_{k}.cpk"))
}

/// `O`, then `text` typed over the offered path, then Enter; the effect run as the runtime
/// runs it, its answer applied. The effects of that answer.
fn open(app: &mut App, text: &str) -> Vec<Effect> {
    assert!(press(app, KeyCode::Char('O')).is_empty());
    assert!(
        matches!(app.view.mode, Mode::OpenPack { .. }),
        "{:?}",
        app.view.mode
    );
    typed(app, text);
    let mut e = press(app, KeyCode::Enter);
    assert_eq!(e.len(), 1, "{e:?}");
    let answer = run_file_effect(&app.edit.presets_dir.clone(), e.remove(0));
    update(app, answer)
}

fn status(app: &App) -> (String, bool) {
    let s = app.view.status.as_ref().expect("a status line");
    (s.text.clone(), s.error)
}

#[test]
fn a_typed_pattern_opens_a_sample_set_and_recomputes() {
    let d = tempfile::tempdir().unwrap();
    for k in 0..3 {
        std::fs::copy(state_pack(k), d.path().join(format!("p{k}.cpk"))).unwrap();
    }
    let mut app = app_in(d.path());
    let pattern = d.path().join("p*.cpk").display().to_string();
    let e = open(&mut app, &pattern);
    let want: Vec<PathBuf> = (0..3).map(|k| d.path().join(format!("p{k}.cpk"))).collect();
    assert_eq!(app.edit.scenario.source, PackSource::Files(want));
    assert_eq!(app.edit.scenario.samples, Samples::All);
    assert_eq!(app.view.mode, Mode::Normal);
    assert!(!solve_jobs(&e).is_empty(), "results recompute: {e:?}");
    let (text, error) = status(&app);
    assert!(!error && text.contains("3 packs"), "{text}");
    // The screen says the source changed.
    assert!(app.edit.sources.contains(&app.edit.scenario.source));
}

#[test]
fn a_typed_pack_file_or_folder_opens_it() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    let one = state_pack(1);
    let e = open(&mut app, &one.display().to_string());
    assert_eq!(app.edit.scenario.source, PackSource::File(one));
    assert_eq!(app.edit.scenario.samples, Samples::One(0));
    assert!(!solve_jobs(&e).is_empty());
    std::fs::copy(state_pack(0), d.path().join("a.cpk")).unwrap();
    std::fs::copy(state_pack(2), d.path().join("b.cpk")).unwrap();
    open(&mut app, &d.path().display().to_string());
    assert_eq!(app.edit.scenario.source.files().len(), 2);
    assert_eq!(app.edit.scenario.samples, Samples::All);
}

#[test]
fn a_bad_path_or_pack_changes_nothing_and_says_why() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("broken.cpk"), b"not a pack").unwrap();
    let mut app = app_in(d.path());
    let before = app.edit.scenario.clone();
    for (typed, why) in [
        (d.path().join("none-*.cpk"), "matches no file"),
        (d.path().join("missing.cpk"), "missing.cpk"),
        (d.path().join("broken.cpk"), "broken.cpk"),
    ] {
        let e = open(&mut app, &typed.display().to_string());
        assert!(e.is_empty(), "{e:?}");
        assert_eq!(app.edit.scenario, before, "{typed:?}");
        let (text, error) = status(&app);
        assert!(error && text.contains(why), "{typed:?}: {text}");
        assert_eq!(text.lines().count(), 1, "{text}");
    }
    // Nothing typed: the prompt stays, with the reason.
    press(&mut app, KeyCode::Char('O'));
    press(&mut app, KeyCode::Backspace);
    assert!(press(&mut app, KeyCode::Enter).is_empty());
    assert!(matches!(app.view.mode, Mode::OpenPack { .. }));
    assert!(status(&app).0.contains("type a pack file"));
    press(&mut app, KeyCode::Esc);
    assert_eq!(app.view.mode, Mode::Normal);
}
