//! The comparison with the pins beyond the results panel's cells and the pictures'
//! one-line legend: the width the results need while pins are compared; at 80 columns a
//! cell holds its value and the change against the first pin only, so the results
//! cursor's cell is spelled out on the status line against every pin (value, each pin's
//! value, each change); the controls panel marks each control a pin differs in, and the
//! selected one's value in every pin takes the status line.

use crate::tui::format::{pm, sig};
use crate::tui::state::app::{App, Mode};
use crate::tui::state::compare::{PIN_MARKS, delta, differs_in};
use crate::tui::state::controls::Control;
use crate::tui::state::quantities;

/// Columns the results panel needs while pins are compared: a row of three ratios at
/// [`super::panels::Detail::Compact`] with six-character values and changes
/// (`K/Kᵛ 0.0821 +5.3%` three times, one space between cells).
pub const PINNED_RESULTS_W: u16 = 53;

/// Width of the controls panel in a terminal `width` columns wide: a third of it (33–48
/// columns). While pins are compared, the results need [`PINNED_RESULTS_W`] columns to
/// keep every value beside its change: the sliders' bars give up their columns for it,
/// down to none (label, value and sensitivity stay). The lesson pane, drawn in the
/// controls' place, keeps the third.
pub fn controls_width(app: &App, width: u16) -> u16 {
    let third = (width / 3).clamp(33, 48);
    if app.results.pins.is_empty() || matches!(app.view.mode, Mode::Lesson(_)) {
        return third;
    }
    let least = (super::panels::BAR_X + super::panels::sensitivity_width(0)) as u16;
    third
        .min(width.saturating_sub(1 + PINNED_RESULTS_W))
        .max(least)
}

/// The results cursor's cell against every pin: `K 1560 MPa · ∘ 1200 +30.0% · × 1300
/// +20.0%`; `None` without a cursor or a pin. Each pin's value is at the level of the
/// current one when the pin has it ([`crate::tui::state::compare::Baseline::value`]); a
/// stale current value waits for its change (`Δ …`), as in the cells.
pub fn cursor_against_pins(app: &App) -> Option<String> {
    let (r, c) = app.view.result_cursor?;
    if app.results.pins.is_empty() {
        return None;
    }
    let (_, _, q) = quantities::cell(r, c);
    let unit = if q.unit.is_empty() {
        String::new()
    } else {
        format!(" {}", q.unit)
    };
    let now = app.value_of(q);
    let mut parts = vec![match now {
        Some((v, _, _)) => format!("{} {}{unit}", q.label, pm(v.v, v.std)),
        None => format!("{} –", q.label),
    }];
    for (i, p) in app.results.pins.iter().enumerate() {
        let level = now.map_or(crate::tui::worker::compute::Level::Full, |(_, l, _)| l);
        let text = match (p.value(q, level), now) {
            (Some(b), Some((v, _, true))) => format!("{} {}", sig(b.v), delta(v.v, b.v)),
            (Some(b), Some((_, _, false))) => format!("{} Δ …", sig(b.v)),
            (Some(b), None) => sig(b.v),
            (None, _) => "–".into(),
        };
        parts.push(format!("{} {text}", PIN_MARKS[i]));
    }
    Some(parts.join(" · "))
}

/// The marks of the pins whose value of control `c` differs from the current one
/// (`∘×`), in pinning order, as the pins' names count a difference
/// ([`differs_in`]); empty when none differs.
pub fn differing_marks(app: &App, c: Control) -> String {
    app.results
        .pins
        .iter()
        .zip(PIN_MARKS)
        .filter(|(p, _)| differs_in(&app.edit.scenario, &p.scenario, c))
        .map(|(_, m)| m)
        .collect()
}

/// The selected control's value now and in every pin, for the status line when a pin
/// differs there: `a/R 0.21 · ∘ 0.20 · × 0.20 · + 0.21`; `None` otherwise (and while the
/// results cursor has the focus).
pub fn control_against_pins(app: &App) -> Option<String> {
    if app.view.result_cursor.is_some() {
        return None;
    }
    let c = app.selected_control();
    if differing_marks(app, c).is_empty() {
        return None;
    }
    let mut parts = vec![format!(
        "{} {}",
        c.short_label(),
        c.display(&app.edit.scenario)
    )];
    for (p, m) in app.results.pins.iter().zip(PIN_MARKS) {
        // A slider of the other morphology has no value in that pin.
        let v = c.display(&p.scenario);
        parts.push(format!(
            "{m} {}",
            if v.is_empty() { "–" } else { v.as_str() }
        ));
    }
    Some(parts.join(" · "))
}
