//! Typing and choosing: a typed value replaces the selected text and reads a comma as the
//! decimal mark, a non-number or an out-of-range value is refused with the engine's one-line
//! message (within 80 columns), Enter on a choice does not change it, the selection does not
//! wrap, `m` keeps the selected control, and the samples control offers each shipped sample
//! (or each pack of a sample set of one's own) then all.

use crate::tui_support::*;
use cempack::network::Morphology;
use cempack::scenario::{PackSource, Samples, Scenario};
use cempack::tui::state::app::{App, Mode};
use cempack::tui::state::controls::Control;
use ratatui::crossterm::event::KeyCode;

#[test]
fn typing_replaces_the_selected_text_and_a_comma_is_a_decimal_mark() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    select(&mut app, Control::CementShear);
    press(&mut app, KeyCode::Char('e'));
    typed(&mut app, "1,5");
    let e = press(&mut app, KeyCode::Enter);
    assert_eq!(solve_jobs(&e).len(), 1);
    assert_eq!(app.edit.scenario.materials.cement.shear_pa, 1.5e9);
    // Backspace on the selected text clears it.
    press(&mut app, KeyCode::Char('e'));
    press(&mut app, KeyCode::Backspace);
    assert!(matches!(&app.view.mode, Mode::Edit { buffer, .. } if buffer.is_empty()));
}

#[test]
fn non_numbers_are_refused_showing_what_was_typed() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    select(&mut app, Control::C0);
    for bad in ["NaN", "abc", "1,000.5", "inf"] {
        press(&mut app, KeyCode::Char('e'));
        typed(&mut app, bad);
        let e = press(&mut app, KeyCode::Enter);
        assert_eq!(solve_jobs(&e).len(), 0, "{bad}");
        let st = app.view.status.clone().unwrap();
        assert!(st.error && st.text.contains(bad), "{bad}: {st:?}");
        assert_eq!(app.edit.scenario.c0, 1.0);
    }
}

#[test]
fn huge_values_get_the_engines_range_message_within_80_columns() {
    let d = tempfile::tempdir().unwrap();
    let mut app = with_all_levels(app_in(d.path()));
    select(&mut app, Control::H0);
    press(&mut app, KeyCode::Enter);
    typed(&mut app, "1e308");
    let e = press(&mut app, KeyCode::Enter);
    assert_eq!(solve_jobs(&e).len(), 0);
    let st = app.view.status.clone().unwrap();
    assert!(
        st.text.contains("out of range") && st.text.contains("1e308"),
        "{st:?}"
    );
    assert!(st.text.chars().count() <= 80, "{}", st.text);
    let scr = screen(&app, 80, 24);
    assert!(scr.contains("h0/d = 1e308: out of range"), "{scr}");
    // The engine's validator decides: h0 = 0.3 d is refused by it as well.
    let s = Scenario {
        morphology: Morphology::Bridging {
            alpha: 0.2,
            h0_d: 0.3,
        },
        ..Scenario::default()
    };
    assert_eq!(
        cempack::tui::update::typed_value(Control::H0, "0.3", &Scenario::default()).is_ok(),
        s.validate().is_ok()
    );
}

#[test]
fn enter_on_a_choice_does_not_cycle_it_and_selection_does_not_wrap() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    for c in [
        Control::State,
        Control::Model,
        Control::Samples,
        Control::Grain,
    ] {
        select(&mut app, c);
        let before = app.edit.scenario.clone();
        for k in [KeyCode::Enter, KeyCode::Char('e')] {
            let e = press(&mut app, k);
            assert!(e.is_empty(), "{c:?}");
            assert_eq!(app.edit.scenario, before, "{c:?}");
            assert_eq!(app.view.mode, Mode::Normal);
        }
        assert!(app.view.status.as_ref().unwrap().text.contains("choice"));
    }
    app.view.selected = 0;
    press(&mut app, KeyCode::Up);
    assert_eq!(app.view.selected, 0);
    let last = app.controls().len() - 1;
    app.view.selected = last;
    press(&mut app, KeyCode::Down);
    assert_eq!(app.view.selected, last);
}

#[test]
fn morphology_switch_keeps_the_selected_control() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    select(&mut app, Control::C0);
    press(&mut app, KeyCode::Char('m'));
    assert_eq!(app.selected_control(), Control::C0);
    let grain = app.edit.scenario.materials.grain;
    press(&mut app, KeyCode::Right);
    assert_eq!(
        app.edit.scenario.materials.grain, grain,
        "→ must not change the grain"
    );
    press(&mut app, KeyCode::Char('m'));
    select(&mut app, Control::H0);
    press(&mut app, KeyCode::Char('m'));
    assert_eq!(app.selected_control(), Control::Delta);
}

#[test]
fn samples_offer_each_shipped_sample_then_all() {
    let d = tempfile::tempdir().unwrap();
    let mut app = App::new(Scenario::default(), vec![4], d.path().to_path_buf());
    app.edit.sample_sets = vec![(4, vec![0, 1, 2])];
    app.edit.scenario.source = PackSource::State(4);
    select(&mut app, Control::Samples);
    let mut seen = vec![app.edit.scenario.samples];
    for _ in 0..4 {
        press(&mut app, KeyCode::Right);
        seen.push(app.edit.scenario.samples);
    }
    assert_eq!(
        seen,
        vec![
            Samples::One(0),
            Samples::One(1),
            Samples::One(2),
            Samples::All,
            Samples::All
        ]
    );
    press(&mut app, KeyCode::Left);
    assert_eq!(app.edit.scenario.samples, Samples::One(2));
}

#[test]
fn samples_of_a_pack_set_offer_each_pack_then_all() {
    let d = tempfile::tempdir().unwrap();
    let set = PackSource::Files(vec!["a.cpk".into(), "b.cpk".into()]);
    let s = Scenario {
        source: set.clone(),
        ..Scenario::default()
    };
    let mut app = App::new(s, vec![], d.path().to_path_buf());
    assert_eq!(app.edit.sources.first(), Some(&set));
    assert_eq!(Control::State.display(&app.edit.scenario), "2 packs");
    select(&mut app, Control::Samples);
    let mut seen = vec![app.edit.scenario.samples];
    for _ in 0..3 {
        press(&mut app, KeyCode::Right);
        seen.push(app.edit.scenario.samples);
    }
    assert_eq!(
        seen,
        vec![Samples::One(0), Samples::One(1), Samples::All, Samples::All]
    );
}
