//! Snapshots of the screen on ratatui's TestBackend (committed under tests/tui/snapshots/;
//! review changes with `INSTA_UPDATE=always cargo test --test tui tui_views` and git diff).
//! The numbers are synthetic test data (tui_support::outcome), not engine results.

use crate::tui_support;

use cempack::tui::state::app::{App, Mode, Picture};
use cempack::tui::update::{resubmit, update};
use cempack::tui::view;
use cempack::tui::worker::Reply;
use cempack::tui::worker::compute::Level;
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::style::Modifier;
use tui_support::*;

/// An app that has received every level and the whole curve.
fn full_app() -> App {
    let mut app = app_in(std::path::Path::new("presets"));
    resubmit(&mut app);
    for l in Level::ALL {
        deliver(&mut app, Reply::Level(l, Box::new(outcome(l))));
    }
    let n = app.results.curve.as_ref().unwrap().points.len();
    for i in 0..n {
        let mut o = outcome(Level::OneSample);
        let f = i as f64 / (n - 1) as f64;
        let v = &mut o.report.values;
        v.network.saturation = 0.005 + 0.1 * f * f;
        v.bulk_pa = Some((0.3 + 2.0 * f) * 1e9);
        v.shear_pa = Some((0.2 + 1.5 * f) * 1e9);
        deliver(&mut app, Reply::CurvePoint(i, Box::new(o)));
    }
    fill_sensitivity(&mut app);
    deliver(&mut app, Reply::Done);
    app
}

#[test]
fn main_screen_80x24_refining_at_the_instant_level() {
    let mut app = app_in(std::path::Path::new("presets"));
    resubmit(&mut app);
    deliver(
        &mut app,
        Reply::Level(Level::Instant, Box::new(outcome(Level::Instant))),
    );
    insta::assert_snapshot!(screen(&app, 80, 24));
}

#[test]
fn main_screen_80x24_final() {
    insta::assert_snapshot!(screen(&full_app(), 80, 24));
}

#[test]
fn every_picture_at_80x24_and_160x48() {
    let mut app = full_app();
    for p in Picture::ALL {
        app.view.picture = p;
        insta::assert_snapshot!(
            format!("picture_{}", p.title().replace([' ', ',', '(', ')'], "_")),
            screen(&app, 80, 24)
        );
        insta::assert_snapshot!(
            format!(
                "picture_160x48_{}",
                p.title().replace([' ', ',', '(', ')'], "_")
            ),
            screen(&app, 160, 48)
        );
    }
}

#[test]
fn larger_terminal_uses_the_space() {
    insta::assert_snapshot!(screen(&full_app(), 120, 40));
}

#[test]
fn too_small_terminal_says_so() {
    let s = screen(&full_app(), 60, 20);
    assert!(
        s.contains("Terminal too small") && s.contains("60×20") && s.contains("80×24"),
        "{s}"
    );
    insta::assert_snapshot!(s);
}

#[test]
fn help_overlay_fits_80x24() {
    let mut app = full_app();
    app.view.mode = Mode::Help;
    insta::assert_snapshot!(screen(&app, 80, 24));
}

/// At 80×24 the overlay holds fewer lines than the keymap has: it says "more ↓" and
/// scrolls (PgDn a column, ↓ a line) until every binding has been on screen.
#[test]
fn every_binding_is_reachable_in_the_help_at_80x24() {
    use cempack::tui::state::keymap::BINDINGS;
    let mut app = full_app();
    app.view.size = Some((80, 24));
    update(&mut app, cempack::tui::Action::ToggleHelp);
    assert_eq!(app.view.mode, Mode::Help);
    let first = render(&app, 80, 24);
    assert!(
        first.contains("more ↓") && !first.contains("more ↑"),
        "{first}"
    );
    let press = |app: &mut App, code| {
        let a = act(app, code);
        update(app, a);
    };
    let mut seen = first.clone();
    let mut last = first;
    for _ in 0..10 {
        press(&mut app, ratatui::crossterm::event::KeyCode::PageDown);
        last = render(&app, 80, 24);
        seen.push_str(&last);
    }
    assert!(
        last.contains("more ↑") && !last.contains("more ↓"),
        "{last}"
    );
    for b in BINDINGS {
        assert!(seen.contains(b.help), "never shown: {:?}", b.help);
        assert!(
            seen.contains(&b.keys_label()),
            "never shown: {}",
            b.keys_label()
        );
    }
    assert!(seen.contains("result tags") && seen.contains("previous scenario"));
    // ↑ goes back a line, PgUp a column, and the top has no "more ↑".
    let end = app.view.help_scroll;
    press(&mut app, ratatui::crossterm::event::KeyCode::Up);
    assert_eq!(app.view.help_scroll, end - 1);
    for _ in 0..10 {
        press(&mut app, ratatui::crossterm::event::KeyCode::PageUp);
    }
    assert_eq!(app.view.help_scroll, 0);
    assert!(!render(&app, 80, 24).contains("more ↑"));
    // The scroll starts at the top each time the overlay opens.
    press(&mut app, ratatui::crossterm::event::KeyCode::PageDown);
    press(&mut app, ratatui::crossterm::event::KeyCode::Esc);
    assert_eq!(app.view.mode, Mode::Normal);
    press(&mut app, ratatui::crossterm::event::KeyCode::Char('?'));
    assert_eq!(app.view.help_scroll, 0);
    // Where everything fits (four columns of 60 lines), nothing scrolls.
    app.view.size = Some((160, 64));
    press(&mut app, ratatui::crossterm::event::KeyCode::PageDown);
    assert_eq!(app.view.help_scroll, 0);
    assert!(!render(&app, 160, 64).contains("more ↓"));
}

#[test]
fn coating_and_a_prompt() {
    let mut app = full_app();
    update(&mut app, cempack::tui::Action::ToggleMorphology);
    app.view.mode = Mode::Edit {
        control: cempack::tui::state::controls::Control::Delta,
        buffer: "0.02".into(),
        fresh: true,
    };
    insta::assert_snapshot!(screen(&app, 80, 24));
}

#[test]
fn selection_is_visible_without_colour() {
    // NO_COLOR: the selected control must be marked by reverse video + bold, no colour.
    let app = full_app();
    assert!(!app.view.colour);
    let mut t = Terminal::new(TestBackend::new(80, 24)).unwrap();
    t.draw(|f| view(&app, f)).unwrap();
    let buf = t.backend().buffer();
    let mut reversed = 0;
    for y in 0..24 {
        for x in 0..80 {
            let c = &buf[(x, y)];
            assert_eq!(
                c.fg,
                ratatui::style::Color::Reset,
                "colour at {x},{y} under NO_COLOR"
            );
            if c.modifier.contains(Modifier::REVERSED | Modifier::BOLD) && y == 2 {
                reversed += 1;
            }
        }
    }
    assert!(
        reversed >= 8,
        "selected row 'state' must be reverse+bold ({reversed} cells)"
    );
}

#[test]
fn worker_error_is_shown_in_the_results_panel() {
    let mut app = full_app();
    update(&mut app, cempack::tui::Action::Recompute);
    deliver(
        &mut app,
        Reply::Failed(Level::Instant, "engine panicked: injected".into()),
    );
    let s = screen(&app, 80, 24);
    assert!(
        s.contains("inst: engine panicked") && s.contains("inst ✗"),
        "{s}"
    );
    insta::assert_snapshot!(s);
}

#[test]
fn selecting_a_slider_that_keeps_s_leaves_the_curve_against_s() {
    let mut app = app_in(std::path::Path::new("presets"));
    app.view.selected = app
        .controls()
        .iter()
        .position(|c| *c == cempack::tui::state::controls::Control::CementShear)
        .unwrap();
    resubmit(&mut app);
    for i in 0..app.results.curve.as_ref().unwrap().points.len() {
        let mut o = outcome(Level::OneSample);
        o.report.values.bulk_pa = Some((0.5 + i as f64) * 1e8);
        deliver(&mut app, Reply::CurvePoint(i, Box::new(o)));
    }
    let s = screen(&app, 80, 24);
    assert!(s.contains("MPa vs S · a/R 0.06–0.6 · 9/9"), "{s}");
}
