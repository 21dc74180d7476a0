//! A log slider's step lands on a value of three significant digits, which the control
//! shows in full: G_c 3.55 → 3.98 GPa, not 3.98107.

use crate::tui_support::*;
use cempack::network::Morphology;
use cempack::tui::state::controls::Control;
use ratatui::crossterm::event::KeyCode;

#[test]
fn a_log_step_lands_on_three_significant_digits() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    select(&mut app, Control::CementShear);
    press(&mut app, KeyCode::Right);
    let c = Control::CementShear;
    assert_eq!(c.display(&app.edit.scenario), "3.98");
    assert_eq!(c.value(&app.edit.scenario), Some(3.98));
    // Back down lands on the grid point below, and a coarse step on its own grid.
    press(&mut app, KeyCode::Left);
    assert_eq!(c.display(&app.edit.scenario), "3.55");
    press(&mut app, KeyCode::Char('+'));
    assert_eq!(c.display(&app.edit.scenario), "5.62");
    // The coating thickness, a log slider too, from one end to the other.
    app.edit.scenario.morphology = Morphology::Coating { delta: 0.01 };
    select(&mut app, Control::Delta);
    press(&mut app, KeyCode::Home);
    let mut last = 0.0;
    for _ in 0..40 {
        press(&mut app, KeyCode::Right);
        let v = Control::Delta.value(&app.edit.scenario).unwrap();
        let shown = Control::Delta.display(&app.edit.scenario);
        // What is shown is the value used, digit for digit.
        assert_eq!(shown.parse::<f64>().unwrap(), v, "{shown}");
        assert!(v > last || v == 0.055, "{v} after {last}");
        last = v;
    }
    assert_eq!(last, 0.055);
}
