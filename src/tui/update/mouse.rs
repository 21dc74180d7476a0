//! Mouse input: a click selects a control, a click or drag on a slider's bar sets its
//! value, the wheel adjusts the selected control (or scrolls the help overlay), a click on
//! a picture tab shows it, a click on a result puts the results cursor there (as `v` and
//! the arrows do).
//!
//! The geometry is the layout of [`crate::tui::view::view`] (title line, panels of
//! [`crate::tui::view::top_rows`] rows, slider bar after the label and value columns, tabs on
//! the picture panel's top line), computed here from the terminal size alone so that the
//! mapping is a pure function, tested with synthesized crossterm events.

use crate::tui::state::action::{Action, Step};
use crate::tui::state::app::{App, Mode, Picture};
use crate::tui::state::controls::Control;
use crate::tui::state::curve::tab_titles;
use ratatui::crossterm::event::{MouseButton, MouseEvent, MouseEventKind};

/// Columns before a slider's bar ([`crate::tui::view::panels::BAR_X`]).
pub const BAR_X: u16 = crate::tui::view::panels::BAR_X as u16;

/// Width of the controls panel for a terminal `width` columns wide (as the view lays it).
pub fn controls_width(app: &App, width: u16) -> u16 {
    crate::tui::view::controls_width(app, width)
}

/// The row (screen y) of each visible control, in panel order.
pub fn control_rows(app: &App) -> Vec<(Control, u16)> {
    let mut y = 2; // title line, then the panel's title rule
    let mut out = Vec::new();
    for c in app.controls() {
        if c == Control::Grain {
            y += 1; // the "advanced" rule
        }
        out.push((c, y));
        y += 1;
    }
    out
}

/// The tabs' column ranges `[x0, x1)` on the picture panel's top line.
pub fn tab_spans(app: &App) -> Vec<(Picture, u16, u16)> {
    let mut x = 1;
    let mut out = Vec::new();
    let width = app.view.size.map_or(u16::MAX, |(w, _)| w);
    for (p, title) in tab_titles(app, usize::from(width)) {
        let w = title.chars().count() as u16 + 2;
        out.push((p, x, x + w));
        x += w + 1;
    }
    out
}

/// The action for mouse event `ev`, or `None`. The main screen takes the mouse; the help
/// overlay takes the wheel (it scrolls the overlay, as ↑ ↓ do).
pub fn action_for(app: &App, ev: &MouseEvent) -> Option<Action> {
    if app.view.mode == Mode::Help {
        return match ev.kind {
            MouseEventKind::ScrollUp => Some(Action::Scroll(Step::Fine(-1))),
            MouseEventKind::ScrollDown => Some(Action::Scroll(Step::Fine(1))),
            _ => None,
        };
    }
    if app.view.mode != Mode::Normal || app.too_small() {
        return None;
    }
    let (w, _) = app.view.size?;
    let (x, y) = (ev.column, ev.row);
    match ev.kind {
        MouseEventKind::ScrollUp => Some(Action::Adjust(Step::Fine(1))),
        MouseEventKind::ScrollDown => Some(Action::Adjust(Step::Fine(-1))),
        MouseEventKind::Down(MouseButton::Left) => {
            let top = crate::tui::view::top_rows(app);
            if y == 1 + top {
                return tab_spans(app)
                    .into_iter()
                    .find(|(_, a, b)| (*a..*b).contains(&x))
                    .map(|(p, _, _)| Action::ShowPicture(p));
            }
            let left = controls_width(app, w);
            if app.view.full_picture {
                return None;
            }
            if x >= left {
                return result_at(app, x, y).map(|(r, c)| Action::SelectResult(r, c));
            }
            let rows = control_rows(app);
            let i = rows.iter().position(|(_, r)| *r == y)?;
            match bar_fraction(rows[i].0, x, left) {
                Some(f) => Some(Action::SelectAndSet(i, f)),
                None => Some(Action::SelectControl(i)),
            }
        }
        MouseEventKind::Drag(MouseButton::Left) => {
            let left = controls_width(app, w);
            let rows = control_rows(app);
            let sel = app.selected_control();
            let on_row = rows.iter().any(|(c, r)| *c == sel && *r == y);
            // A drag keeps setting the selected slider while it stays on its row.
            if on_row {
                // Past either end of the bar the knob stays at that end.
                let bar_w = crate::tui::view::panels::bar_width(left as usize) as u16;
                let x = x.clamp(BAR_X, BAR_X + bar_w.saturating_sub(1));
                bar_fraction(sel, x, left).map(Action::SetFraction)
            } else {
                None
            }
        }
        _ => None,
    }
}

/// Screen row of the first results row (title line, panel rule, pack line).
pub const RESULTS_Y: u16 = 3;

/// The results cell (row, column of the table) under screen position (`x`, `y`).
pub fn result_at(app: &App, x: u16, y: u16) -> Option<(usize, usize)> {
    let (w, _) = app.view.size?;
    // The results panel starts after the controls and a one-column gap.
    let left = controls_width(app, w) + 1;
    let r = usize::from(y.checked_sub(RESULTS_Y)?);
    if x < left || r >= crate::tui::state::quantities::ROWS.len() {
        return None;
    }
    let dx = x - left;
    crate::tui::view::panels::cell_spans(app, r, usize::from(w - left))
        .into_iter()
        .find(|(_, a, b)| (*a..*b).contains(&dx))
        .map(|(c, _, _)| (r, c))
}

/// Where `x` falls along the bar of slider `c` (0–1), or `None` off the bar or for a
/// choice.
fn bar_fraction(c: Control, x: u16, left: u16) -> Option<f64> {
    c.range()?;
    let bar_w = crate::tui::view::panels::bar_width(left as usize) as u16;
    if bar_w < 2 || x < BAR_X || x >= BAR_X + bar_w {
        return None;
    }
    Some(f64::from(x - BAR_X) / f64::from(bar_w - 1))
}
