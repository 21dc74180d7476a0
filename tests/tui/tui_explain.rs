//! The explain pane (`i`): every control has a catalogue entry, the pane shows it with the
//! current value, and `i` or Esc closes it.

use crate::tui_support::*;
use cempack::network::Morphology;
use cempack::tui::state::app::Mode;
use cempack::tui::state::controls::Control;
use cempack::tui::update::{resubmit, update};
use cempack::tui::view::explain_lines;
use ratatui::crossterm::event::KeyCode;

/// A fresh application in `dir` with the explain pane opened by `i`.
fn with_the_pane_open(dir: &std::path::Path) -> cempack::tui::state::app::App {
    let mut app = app_in(dir);
    let a = act(&app, KeyCode::Char('i'));
    update(&mut app, a);
    assert!(
        matches!(app.view.mode, Mode::Explain),
        "{:?}",
        app.view.mode
    );
    app
}

#[test]
fn i_opens_the_pane_and_i_or_esc_closes_it() {
    let d = tempfile::tempdir().unwrap();
    let mut app = with_the_pane_open(d.path());
    let a = act(&app, KeyCode::Char('i'));
    update(&mut app, a);
    assert!(matches!(app.view.mode, Mode::Normal), "{:?}", app.view.mode);
    let a = act(&app, KeyCode::Char('i'));
    update(&mut app, a);
    let a = act(&app, KeyCode::Esc);
    update(&mut app, a);
    assert!(matches!(app.view.mode, Mode::Normal), "{:?}", app.view.mode);
}

/// A quick `Esc` then `v` can reach the application in one terminal read, which the
/// terminal layer reports as Alt-v: it still closes the pane and then moves to the results.
#[test]
fn esc_and_a_key_read_together_close_the_pane_and_then_act() {
    use cempack::tui::state::keymap::{action_for, typed};
    use ratatui::crossterm::event::{Event, KeyEvent, KeyModifiers};
    let d = tempfile::tempdir().unwrap();
    let mut app = with_the_pane_open(d.path());
    assert_eq!(app.view.result_cursor, None);
    let alt_v = Event::Key(KeyEvent::new(KeyCode::Char('v'), KeyModifiers::ALT));
    let events = typed(alt_v);
    assert_eq!(events.len(), 2, "{events:?}");
    for ev in events {
        let Event::Key(k) = ev else {
            panic!("{ev:?} is not a key")
        };
        assert!(!k.modifiers.contains(KeyModifiers::ALT), "{k:?}");
        if let Some(a) = action_for(app.view.mode.context(), &k) {
            update(&mut app, a);
        }
    }
    assert!(matches!(app.view.mode, Mode::Normal), "{:?}", app.view.mode);
    assert!(app.view.result_cursor.is_some(), "v moved to the results");
    // Ctrl keeps its meaning: Esc then Ctrl-C read together is Esc, then Ctrl-C.
    let both = KeyModifiers::ALT | KeyModifiers::CONTROL;
    let events = typed(Event::Key(KeyEvent::new(KeyCode::Char('c'), both)));
    assert_eq!(
        events,
        vec![
            Event::Key(KeyEvent::new(KeyCode::Esc, KeyModifiers::NONE)),
            Event::Key(KeyEvent::new(KeyCode::Char('c'), KeyModifiers::CONTROL)),
        ]
    );
    let plain = Event::Key(KeyEvent::new(KeyCode::Char('v'), KeyModifiers::NONE));
    assert_eq!(typed(plain.clone()), vec![plain]);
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
        app.edit.scenario.morphology = m;
        for c in app.controls() {
            let e = cempack::catalogue::entry(c.catalogue_id())
                .unwrap_or_else(|| panic!("{c:?}: no catalogue entry {}", c.catalogue_id()));
            assert!(!e.definition.is_empty(), "{c:?}: empty definition");
            let rows = explain_lines(&app, c);
            assert!(
                rows.iter()
                    .any(|(k, v)| k == "value" && *v == c.display(&app.edit.scenario)),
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
    app.view.size = Some((80, 24));
    app.view.selected = app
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

// Result rows: `v` puts the cursor on the results table, `i` explains the cell under it.

fn full(app: &mut cempack::tui::state::app::App) {
    cempack::tui::update::resubmit(app);
    for l in cempack::tui::worker::compute::Level::ALL {
        deliver(app, Reply::Level(l, Box::new(outcome(l))));
    }
    deliver(app, Reply::Done);
}

use cempack::tui::state::quantities::{ROWS, Shown, cell};
use cempack::tui::worker::Reply;

#[test]
fn every_result_cell_has_a_catalogue_entry_and_a_value_in_the_pane() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    full(&mut app);
    let mut n = 0;
    for (r, row) in ROWS.iter().enumerate() {
        for (c, q) in row.iter().enumerate() {
            let e = cempack::catalogue::entry(q.id)
                .unwrap_or_else(|| panic!("{}: no catalogue entry {}", q.label, q.id));
            assert!(!e.definition.is_empty(), "{}", q.id);
            app.view.result_cursor = Some((r, c));
            let rows = cempack::tui::view::explain::quantity_lines(&app, cell(r, c).2);
            assert!(rows.iter().any(|(k, v)| k == "what" && v == e.definition));
            let value = &rows.iter().find(|(k, _)| k == "value").unwrap().1;
            // An optional cell (the union saturation, the c0 ratio) has a value only where
            // it applies or while it is shown.
            if q.shown != Shown::Always {
                assert!(value.contains("not computed"), "{}: {value}", q.id);
                n += 1;
                continue;
            }
            assert!(
                value.contains("mean of 5 samples solved to relative residual 1e-8"),
                "{}: level in {value:?}",
                q.id
            );
            n += 1;
        }
    }
    assert_eq!(n, ROWS.iter().map(|r| r.len()).sum::<usize>());
    assert!(n >= 20, "{n} cells");
}

#[test]
fn v_moves_the_cursor_through_the_results_and_back() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    full(&mut app);
    let before = app.edit.scenario.clone();
    // ↓ walks the cells in reading order (z*, x1, S, ⟨kn⟩, ⟨kt⟩, K), → to G.
    for k in [
        KeyCode::Char('v'),
        KeyCode::Down,
        KeyCode::Down,
        KeyCode::Down,
        KeyCode::Down,
        KeyCode::Down,
        KeyCode::Down,
        KeyCode::Right,
    ] {
        let a = act(&app, k);
        update(&mut app, a);
    }
    assert_eq!(app.view.result_cursor, Some((3, 1)), "row K G, cell G");
    assert_eq!(
        app.edit.scenario, before,
        "←/→ move the cursor, not a slider"
    );
    let s = render(&app, 80, 24);
    assert!(
        !s.contains('▶'),
        "no control is marked while the results have the cursor"
    );
    let a = act(&app, KeyCode::Char('i'));
    update(&mut app, a);
    let s = render(&app, 80, 24);
    assert!(s.contains("G (shear_pa)"), "{s}");
    assert!(s.contains("750±15 MPa"), "value with its spread: {s}");
    assert!(s.contains("5 samples"), "{s}");
    let a = act(&app, KeyCode::Esc);
    update(&mut app, a);
    let a = act(&app, KeyCode::Char('v'));
    update(&mut app, a);
    assert_eq!(app.view.result_cursor, None);
    assert!(matches!(app.view.mode, Mode::Normal));
}

#[test]
fn the_pane_says_where_a_value_stands_against_its_validity() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    full(&mut app);
    let at = |id: &str| {
        ROWS.iter()
            .enumerate()
            .find_map(|(r, row)| row.iter().position(|q| q.id == id).map(|c| (r, c)))
            .unwrap()
    };
    let validity = |app: &cempack::tui::state::app::App, id: &str| {
        let (r, c) = at(id);
        cempack::tui::view::explain::quantity_lines(app, cell(r, c).2)
            .into_iter()
            .find(|(k, _)| k == "validity")
            .map(|(_, v)| v)
            .unwrap_or_default()
    };
    // The default bridging has h0 > 0: Dvorkin-Nur is outside its calibration.
    assert!(
        validity(&app, "bulk_dn_pa").contains("OUTSIDE"),
        "{}",
        validity(&app, "bulk_dn_pa")
    );
    assert!(
        validity(&app, "x1").contains("4.10 % of the grains"),
        "{}",
        validity(&app, "x1")
    );
    assert!(!validity(&app, "bulk_pa").contains("extrapolated"));
    // Extrapolated bonds are counted on the quantities computed from the bonds.
    let mut o = outcome(cempack::tui::worker::compute::Level::Full);
    // One bond in each of the 5 samples.
    set(&mut o, 1.0, None, |s, x| {
        s.network.n_extrapolated = cempack::scenario::Count::Mean(x)
    });
    warn(&mut o, &app.edit.scenario);
    deliver(
        &mut app,
        Reply::Level(cempack::tui::worker::compute::Level::Full, Box::new(o)),
    );
    let v = validity(&app, "bulk_pa");
    assert!(
        v.contains("1 bond per sample lies outside the bond model's validity range"),
        "{v}"
    );
    assert!(!validity(&app, "z").contains("extrapolated"));
    app.edit.scenario.morphology = Morphology::Bridging {
        alpha: 0.2,
        h0_d: 0.0,
    };
    // The pane follows the report of the value shown: outside until this scenario's comes.
    assert!(validity(&app, "shear_dn_pa").contains("OUTSIDE"));
    resubmit(&mut app);
    let o = outcome_for(
        &app.edit.scenario,
        cempack::tui::worker::compute::Level::Full,
    );
    deliver(
        &mut app,
        Reply::Level(cempack::tui::worker::compute::Level::Full, Box::new(o)),
    );
    assert!(validity(&app, "shear_dn_pa").contains("inside its calibration"));
}
