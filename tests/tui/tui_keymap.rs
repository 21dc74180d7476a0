//! The keymap table is the one source of the key handler, the footer and the help
//! overlay: every binding must be reachable, shown in help, and unambiguous.

use crate::tui_support::render;
use cempack::tui::state::app::{App, Mode};
use cempack::tui::state::keymap::{BINDINGS, Context, Key, action_for, footer};
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

fn event(k: Key) -> KeyEvent {
    match k {
        Key::Code(c) => KeyEvent::new(c, KeyModifiers::NONE),
        Key::Ctrl(c) => KeyEvent::new(KeyCode::Char(c), KeyModifiers::CONTROL),
        Key::AnyChar => KeyEvent::new(KeyCode::Char('x'), KeyModifiers::NONE),
    }
}

#[test]
fn help_overlay_lists_every_binding() {
    let mut app = App::new(Default::default(), vec![], "presets".into());
    app.view.mode = Mode::Help;
    let screen = render(&app, 100, 50);
    for b in BINDINGS {
        assert!(
            screen.contains(b.help),
            "help lacks {:?}:\n{screen}",
            b.help
        );
        assert!(
            screen.contains(&b.keys_label()),
            "help lacks keys {}:\n{screen}",
            b.keys_label()
        );
    }
}

#[test]
fn every_key_in_the_table_triggers_its_own_binding() {
    for b in BINDINGS {
        let ctx = if b.context == Context::Global {
            Context::Main
        } else {
            b.context
        };
        for &k in b.keys {
            let got = action_for(ctx, &event(k)).unwrap_or_else(|| panic!("{k:?} unbound"));
            let want = b.action.to_action('x');
            assert_eq!(
                format!("{got:?}"),
                format!("{want:?}"),
                "key {k:?} in {ctx:?}"
            );
        }
    }
}

#[test]
fn no_key_is_bound_twice_in_one_context() {
    for (i, a) in BINDINGS.iter().enumerate() {
        for b in &BINDINGS[i + 1..] {
            let overlap = a.context == b.context
                || a.context == Context::Global
                || b.context == Context::Global;
            if !overlap {
                continue;
            }
            for k in a.keys {
                assert!(
                    !b.keys.contains(k),
                    "{k:?} bound to {:?} and {:?}",
                    a.action,
                    b.action
                );
            }
        }
    }
}

#[test]
fn footer_shows_the_table_hints() {
    let app = App::new(Default::default(), vec![], "presets".into());
    let screen = render(&app, 80, 24);
    let last = screen.lines().last().unwrap();
    let hints = footer(Context::Main);
    assert!(hints.len() >= 6);
    for (_, hint) in hints {
        assert!(last.contains(hint), "footer lacks {hint}: {last}");
    }
}

#[test]
fn releases_are_ignored() {
    let mut ev = KeyEvent::new(KeyCode::Char('q'), KeyModifiers::NONE);
    ev.kind = ratatui::crossterm::event::KeyEventKind::Release;
    assert!(action_for(Context::Main, &ev).is_none());
}

/// The README's keys table comes from the keymap: every binding's help and keys appear.
#[test]
fn markdown_table_lists_every_binding() {
    let t = cempack::tui::state::keymap::markdown_table();
    assert!(
        t.starts_with("| where | keys | does | keys | does |"),
        "{t}"
    );
    for b in BINDINGS {
        assert!(t.contains(b.help), "table lacks {:?}:\n{t}", b.help);
        for k in b.keys {
            assert!(t.contains(&format!("`{}`", k.label())), "table lacks {k:?}");
        }
    }
    // Two bindings to a row, never two contexts in one row.
    assert_eq!(
        t.lines().count(),
        cempack::tui::state::keymap::markdown_rows() + 2
    );
    assert!(
        t.lines().count() < BINDINGS.len(),
        "the table is compact enough for the README"
    );
}
