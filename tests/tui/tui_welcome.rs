//! The first-start overlay: shown on the very first start (no flag beside the kept
//! scenario; `--fresh`, about the scenario, leaves the flag alone), it says what the screen shows and the five keys to
//! start; any key closes it without acting, and closing it is remembered (one atomic
//! write) so that it is not shown again.

use crate::tui_support::*;
use cempack::tui::io::welcome;
use cempack::tui::update::{Effect, update};
use cempack::tui::view::welcome::{KEYS, TITLE};
use ratatui::crossterm::event::KeyCode;

#[test]
fn the_first_start_shows_the_overlay_and_a_remembered_one_does_not() {
    let d = tempfile::tempdir().unwrap();
    let last = d.path().join("state/cempack/last.ron");
    let flag = welcome::beside(&last);
    assert_eq!(flag, d.path().join("state/cempack/welcomed"));
    assert_eq!(welcome::shown_at_start(&flag), Some(flag.clone()));
    welcome::remember(&flag).unwrap();
    assert!(flag.is_file());
    assert_eq!(welcome::shown_at_start(&flag), None);
    // Remembering again replaces the file whole (no temporary left beside it).
    welcome::remember(&flag).unwrap();
    let names: Vec<_> = std::fs::read_dir(flag.parent().unwrap())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names, vec![std::ffi::OsString::from("welcomed")]);
}

#[test]
fn any_key_closes_the_overlay_without_acting_and_it_is_remembered() {
    let d = tempfile::tempdir().unwrap();
    let flag = d.path().join("welcomed");
    let mut app = with_all_levels(app_in(d.path()));
    app.view.welcome = Some(flag.clone());
    let s = screen(&app, 80, 24);
    assert!(s.contains(TITLE.trim()), "{s}");
    for (k, v) in KEYS {
        assert!(s.contains(&format!("{k} {v}")), "{k} {v}:\n{s}");
    }
    // `q` would quit: here it only closes the overlay, and asks for the flag's write.
    let effects = press(&mut app, KeyCode::Char('q'));
    assert!(!app.view.quit);
    assert!(app.view.welcome.is_none());
    assert!(
        matches!(&effects[..], [Effect::RememberWelcome(p)] if *p == flag),
        "{effects:?}"
    );
    assert!(!screen(&app, 80, 24).contains(TITLE.trim()));
    let answer = cempack::tui::run_file_effect(d.path(), effects.into_iter().next().unwrap());
    assert!(
        !matches!(answer, cempack::tui::state::action::Action::FileError(_)),
        "{answer:?}"
    );
    update(&mut app, answer);
    assert!(flag.is_file());
    // The next key acts as usual.
    press(&mut app, KeyCode::Down);
    assert_eq!(app.view.selected, 1);
    // The worker's replies do not close it: only the user does.
    app.view.welcome = Some(flag.clone());
    deliver(&mut app, cempack::tui::worker::Reply::Done);
    assert!(app.view.welcome.is_some());
}

#[test]
fn the_overlay_fits_80x24() {
    let d = tempfile::tempdir().unwrap();
    let mut app = with_all_levels(app_in(d.path()));
    app.view.welcome = Some(d.path().join("welcomed"));
    insta::assert_snapshot!(screen(&app, 80, 24));
}

#[test]
fn a_terminal_too_small_to_draw_the_overlay_keeps_it_unseen_and_q_quits() {
    let d = tempfile::tempdir().unwrap();
    let flag = d.path().join("welcomed");
    let mut app = with_all_levels(app_in(d.path()));
    app.view.welcome = Some(flag.clone());
    update(
        &mut app,
        cempack::tui::state::action::Action::Resize(60, 20),
    );
    assert!(app.too_small());
    assert!(!screen(&app, 60, 20).contains(TITLE.trim()));
    // A key while the overlay cannot be seen neither closes nor remembers it.
    let effects = press(&mut app, KeyCode::Down);
    assert!(effects.is_empty(), "{effects:?}");
    assert_eq!(app.view.welcome, Some(flag.clone()));
    // Enlarged, the overlay is drawn and takes the next key.
    update(
        &mut app,
        cempack::tui::state::action::Action::Resize(80, 24),
    );
    assert!(screen(&app, 80, 24).contains(TITLE.trim()));
    update(
        &mut app,
        cempack::tui::state::action::Action::Resize(60, 20),
    );
    // `q` quits, as the too-small screen says, and the overlay stays unseen.
    let effects = press(&mut app, KeyCode::Char('q'));
    assert!(app.view.quit);
    assert!(effects.is_empty(), "{effects:?}");
    assert_eq!(app.view.welcome, Some(flag));
}
