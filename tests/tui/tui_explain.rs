//! The explain pane (`i`): every control has a catalogue entry, the pane shows it with the
//! current value, and `i` or Esc closes it.

use crate::tui_support::*;
use cempack::network::Morphology;
use cempack::tui::app::Mode;
use cempack::tui::controls::Control;
use cempack::tui::update::update;
use cempack::tui::view::explain_lines;
use crossterm::event::KeyCode;

#[test]
fn i_opens_the_pane_and_i_or_esc_closes_it() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    let a = act(&app, KeyCode::Char('i'));
    update(&mut app, a);
    assert!(matches!(app.mode, Mode::Explain), "{:?}", app.mode);
    let a = act(&app, KeyCode::Char('i'));
    update(&mut app, a);
    assert!(matches!(app.mode, Mode::Normal), "{:?}", app.mode);
    let a = act(&app, KeyCode::Char('i'));
    update(&mut app, a);
    let a = act(&app, KeyCode::Esc);
    update(&mut app, a);
    assert!(matches!(app.mode, Mode::Normal), "{:?}", app.mode);
}

#[test]
fn every_control_of_both_morphologies_has_a_catalogue_entry() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    let mut seen = Vec::new();
    for m in [
        Morphology::Bridging {
            alpha: 0.2,
            h0_d: 0.01,
        },
        Morphology::Coating { delta: 0.01 },
    ] {
        app.scenario.morphology = m;
        for c in app.controls() {
            let e = cempack::catalogue::entry(c.catalogue_id())
                .unwrap_or_else(|| panic!("{c:?}: no catalogue entry {}", c.catalogue_id()));
            assert!(!e.definition.is_empty(), "{c:?}: empty definition");
            let rows = explain_lines(&app, c);
            assert!(
                rows.iter()
                    .any(|(k, v)| k == "value" && *v == c.display(&app.scenario)),
                "{c:?}: the pane shows the current value"
            );
            assert!(rows.iter().any(|(k, _)| k == "what"), "{c:?}: {rows:?}");
            seen.push(c);
        }
    }
    assert!(seen.contains(&Control::Delta) && seen.contains(&Control::H0));
}

#[test]
fn the_pane_for_h0_shows_its_meaning_range_and_reference_at_80x24() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    app.size = Some((80, 24));
    app.selected = app
        .controls()
        .iter()
        .position(|c| *c == Control::H0)
        .expect("h0 is a bridging control");
    let a = act(&app, KeyCode::Char('i'));
    update(&mut app, a);
    let s = render(&app, 80, 24);
    assert!(s.contains("h₀ (h0)"), "{s}");
    assert!(s.contains("bonding range"), "{s}");
    assert!(
        s.contains("[0, 0.2]"),
        "the allowed range from the validator: {s}"
    );
    assert!(s.contains("section 2.1"), "{s}");
    assert!(s.contains("i or Esc to close"), "{s}");
}
