//! The `?` overlay as the keys see it: open it at its top, scroll it within what the
//! terminal hides (the overlay's layout is the view's, `crate::tui::view::help`), close it.

use crate::tui::state::action::{Action, Step};
use crate::tui::state::app::{App, MIN_HEIGHT, MIN_WIDTH, Mode};
use crate::tui::theme::Theme;
use crate::tui::update::Effect;
use crate::tui::view::help::{layout, lines, max_offset};
use ratatui::layout::Rect;

/// `?`: open the overlay at its top.
pub fn open(app: &mut App) {
    app.view.mode = Mode::Help;
    app.view.help_scroll = 0;
}

/// `g`: the overlay at its glossary (its heading at the top, as far as the overlay
/// scrolls).
pub fn glossary(app: &mut App) {
    open(app);
    let at = lines(Theme { colour: false })
        .iter()
        .position(|l| l.to_string() == crate::tui::view::help::GLOSSARY_TITLE)
        .unwrap_or(0);
    let (w, h) = app.view.size.unwrap_or((MIN_WIDTH, MIN_HEIGHT));
    let n = lines(Theme { colour: false }).len();
    let (_, cols, rows) = layout(Rect::new(0, 0, w, h), n);
    app.view.help_scroll = at.min(max_offset(n, rows * cols as usize));
}

/// An action while the overlay is shown: scroll, or close.
pub fn update(app: &mut App, action: Action) -> Vec<Effect> {
    match action {
        Action::ToggleHelp | Action::Cancel => app.view.mode = Mode::Normal,
        Action::Scroll(step) => scroll(app, step),
        _ => {}
    }
    vec![]
}

/// Scroll the overlay by `step` (a line, or a page: every line shown but the "more"
/// markers), within what the terminal size of `app` hides.
pub fn scroll(app: &mut App, step: Step) {
    let (w, h) = app.view.size.unwrap_or((MIN_WIDTH, MIN_HEIGHT));
    let n = lines(Theme { colour: false }).len();
    let (_, cols, rows) = layout(Rect::new(0, 0, w, h), n);
    let max = max_offset(n, rows * cols as usize);
    let now = app.view.help_scroll.min(max) as i64;
    let next = match step {
        Step::Fine(d) => now + i64::from(d),
        Step::Coarse(d) => {
            now + i64::from(d) * (rows * cols as usize).saturating_sub(2).max(1) as i64
        }
        Step::Min => 0,
        Step::Max => max as i64,
    };
    app.view.help_scroll = next.clamp(0, max as i64) as usize;
}
