//! What the title and status lines say: a status message expires and the solver line comes
//! back, the title names the stage being computed and for how long, and keys do nothing
//! while the screen only says the terminal is too small.

use crate::tui_support::*;
use cempack::scenario::Scenario;
use cempack::tui::state::action::Action;
use cempack::tui::state::app::{Mode, STATUS_TTL, Stage};
use cempack::tui::state::controls::Control;
use cempack::tui::update::{expire_status, resubmit, update};
use cempack::tui::worker::Reply;
use cempack::tui::worker::compute::Level;
use ratatui::crossterm::event::KeyCode;

#[test]
fn status_messages_expire_and_the_solver_line_returns() {
    let d = tempfile::tempdir().unwrap();
    let mut app = with_all_levels(app_in(d.path()));
    select(&mut app, Control::Alpha);
    press(&mut app, KeyCode::Enter);
    typed(&mut app, "7");
    press(&mut app, KeyCode::Enter);
    assert!(app.view.status.is_some());
    assert!(!screen(&app, 80, 24).contains("synthetic full"));
    let said = app.view.status.as_ref().unwrap().at;
    expire_status(&mut app, said + STATUS_TTL / 2);
    assert!(app.view.status.is_some(), "kept for a while");
    expire_status(&mut app, said + STATUS_TTL);
    assert!(app.view.status.is_none());
    assert!(screen(&app, 80, 24).contains("synthetic full"));
}

#[test]
fn the_title_says_which_stage_is_running() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    app.edit.scenario.model = cempack::bond::BondModelKind::Slab;
    resubmit(&mut app);
    // Below the full level (and on the curve) a slab scenario runs the slab's table.
    deliver(&mut app, Reply::Started(Stage::Level(Level::OneSample)));
    let scr = screen(&app, 80, 24);
    assert!(scr.contains("level 2/3 1smp (table bonds)"), "{scr}");
    deliver(&mut app, Reply::Started(Stage::Level(Level::Full)));
    let scr = screen(&app, 80, 24);
    assert!(scr.contains("level 3/3 full (slab bonds)"), "{scr}");
    deliver(&mut app, Reply::Started(Stage::Curve(3, 9)));
    assert!(screen(&app, 80, 24).contains("curve point 4/9 (table bonds)"));
    deliver(&mut app, Reply::Done);
    assert!(app.results.running.is_none());
}

#[test]
fn keys_do_nothing_while_the_terminal_is_too_small() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    select(&mut app, Control::C0);
    update(&mut app, Action::Resize(60, 20));
    for k in [KeyCode::Right, KeyCode::Char('m'), KeyCode::Char('s')] {
        let e = press(&mut app, k);
        assert!(e.is_empty(), "{k:?}");
    }
    assert_eq!(app.edit.scenario, Scenario::default());
    assert_eq!(app.view.mode, Mode::Normal);
    update(&mut app, Action::Resize(80, 24));
    assert_eq!(solve_jobs(&press(&mut app, KeyCode::Right)).len(), 1);
    // q still quits.
    update(&mut app, Action::Resize(60, 20));
    press(&mut app, KeyCode::Char('q'));
    assert!(app.view.quit);
}
