//! Presets as files in the application: the shipped ones are listed read-only from any
//! directory and never overwritten, a user preset gets the mode the umask allows, replacing
//! one asks first and keeps its comment header, the save prompt says what a name may hold,
//! and the title marks a changed preset. Update-level tests (key → Action → update), the
//! file effects run by the runtime's `run_file_effect`.

use crate::tui_support::*;
use cempack::scenario::Scenario;
use cempack::tui::io::presets::{self, Item, Origin};
use cempack::tui::run_file_effect;
use cempack::tui::state::action::Action;
use cempack::tui::state::app::Mode;
use cempack::tui::state::controls::Control;
use cempack::tui::update::{Effect, update};
use ratatui::crossterm::event::KeyCode;

#[test]
fn shipped_presets_are_listed_read_only_from_any_directory() {
    let d = tempfile::tempdir().unwrap();
    let items = presets::list(&d.path().join("none-yet")).unwrap();
    assert!(items.len() >= 13, "{items:?}");
    assert!(items.iter().all(|i| i.shipped));
    assert!(items.iter().any(|i| i.name == "default.ron"));
    let s = presets::open(&Origin::Shipped("default.ron".into())).unwrap();
    assert_eq!(s, Scenario::default());
    // The open list marks them.
    let mut app = app_in(d.path());
    press(&mut app, KeyCode::Char('o'));
    update(&mut app, Action::PresetsListed(items));
    let scr = screen(&app, 80, 24);
    assert!(scr.contains("default.ron  shipped, read-only"), "{scr}");
    let e = press(&mut app, KeyCode::Enter);
    assert!(
        matches!(&e[..], [Effect::LoadPreset(Origin::Shipped(n))] if n == "c0-zero-state4.ron" || n == "default.ron"),
        "{e:?}"
    );
}

#[test]
fn saving_under_a_shipped_name_is_refused() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    update(
        &mut app,
        Action::PresetLoaded("default.ron (shipped)".into(), Box::default()),
    );
    press(&mut app, KeyCode::Char('s'));
    let Mode::SaveAs { buffer, fresh } = &app.view.mode else {
        panic!("{:?}", app.view.mode)
    };
    assert_eq!(buffer, "my-default", "a shipped name is offered as a copy");
    assert!(*fresh);
    typed(&mut app, "default");
    let e = press(&mut app, KeyCode::Enter);
    assert!(e.is_empty(), "{e:?}");
    let st = app.view.status.clone().unwrap();
    assert!(st.error && st.text.contains("shipped"), "{st:?}");
}

#[test]
fn user_presets_get_the_umask_mode_and_replacing_asks() {
    use std::os::unix::fs::PermissionsExt;
    let d = tempfile::tempdir().unwrap();
    let dir = d.path().join("user/presets");
    let mut app = app_in(&dir);
    press(&mut app, KeyCode::Char('s'));
    typed(&mut app, "mine");
    let mut e = press(&mut app, KeyCode::Enter);
    let first = run_file_effect(&dir, e.pop().unwrap());
    assert!(matches!(first, Action::PresetSaved(_)), "{first:?}");
    update(&mut app, first);
    let path = dir.join("mine.ron");
    let mode_of = |p: &std::path::Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
    // The mode of a file made by open(2) here: 0666 minus the umask.
    let probe = d.path().join("probe");
    std::fs::File::create(&probe).unwrap();
    assert_eq!(mode_of(&path), mode_of(&probe), "mode {:o}", mode_of(&path));
    // A comment header written by hand survives a save over the file.
    let text = std::fs::read_to_string(&path).unwrap();
    std::fs::write(&path, format!("// my notes\n// second line\n{text}")).unwrap();
    press(&mut app, KeyCode::Right);
    press(&mut app, KeyCode::Char('s'));
    assert!(matches!(&app.view.mode, Mode::SaveAs { buffer, .. } if buffer == "mine"));
    let mut e = press(&mut app, KeyCode::Enter);
    let ask = run_file_effect(&dir, e.pop().unwrap());
    assert!(
        matches!(&ask, Action::AskOverwrite(n) if n == "mine"),
        "{ask:?}"
    );
    update(&mut app, ask);
    assert!(screen(&app, 80, 24).contains("mine.ron exists: replace it?"));
    // n goes back to the name; y replaces.
    press(&mut app, KeyCode::Char('n'));
    assert!(matches!(app.view.mode, Mode::SaveAs { .. }));
    let mut e = press(&mut app, KeyCode::Enter);
    update(&mut app, run_file_effect(&dir, e.pop().unwrap()));
    let mut e = press(&mut app, KeyCode::Char('y'));
    let done = run_file_effect(&dir, e.pop().unwrap());
    assert!(matches!(done, Action::PresetSaved(_)), "{done:?}");
    let after = std::fs::read_to_string(&path).unwrap();
    assert!(
        after.starts_with("// my notes\n// second line\n"),
        "{after}"
    );
    assert_eq!(presets::load(&path).unwrap(), app.edit.scenario);
}

#[test]
fn the_user_preset_directory_follows_xdg() {
    assert_eq!(
        presets::dir_from(Some("/x/data".into()), Some("/home/u".into())),
        std::path::PathBuf::from("/x/data/cempack/presets")
    );
    assert_eq!(
        presets::dir_from(Some("".into()), Some("/home/u".into())),
        std::path::PathBuf::from("/home/u/.local/share/cempack/presets")
    );
}

#[test]
fn the_shipped_default_keeps_its_comment_header() {
    let text = presets::shipped_text("default").unwrap();
    assert!(presets::comment_header(text).contains("cempack preset"));
}

#[test]
fn a_changed_preset_is_marked_modified() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    update(
        &mut app,
        Action::PresetLoaded("default.ron (shipped)".into(), Box::default()),
    );
    assert!(!screen(&app, 80, 24).contains("(modified)"));
    select(&mut app, Control::C0);
    press(&mut app, KeyCode::Right);
    assert!(screen(&app, 80, 24).contains("preset default (modified)"));
}

#[test]
fn the_save_prompt_says_what_it_accepts_and_refuses_the_rest() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    press(&mut app, KeyCode::Char('s'));
    assert!(screen(&app, 80, 24).contains("letters, digits, - _ ."));
    typed(&mut app, "my run");
    let e = press(&mut app, KeyCode::Enter);
    assert!(e.is_empty());
    assert!(
        app.view
            .status
            .clone()
            .unwrap()
            .text
            .contains("' ' not allowed")
    );
    let _ = Item {
        name: String::new(),
        shipped: false,
    };
}
