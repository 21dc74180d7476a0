//! The `?` overlay: every binding of the keymap table by context, then the result tags,
//! flowed top to bottom into as many 38-column columns as the terminal holds. When even
//! that is too little (80×24 with every context), the overlay scrolls (↑↓ a line, PgUp/PgDn
//! a column) and "more ↑" / "more ↓" lines say what is hidden.

use crate::tui::state::keymap::{BINDINGS, Context, context_name};
use crate::tui::theme::Theme;
use crate::tui::worker::compute::Level;
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph};

/// Width of one column of the overlay.
const COLUMN: u16 = 38;

/// Contexts in the order the overlay lists them.
const ORDER: [Context; 7] = [
    Context::Main,
    Context::Global,
    Context::Help,
    Context::Prompt,
    Context::List,
    Context::Confirm,
    Context::Lesson,
];

/// Every line of the overlay, in order.
pub fn lines(th: Theme) -> Vec<Line<'static>> {
    let mut out = Vec::new();
    for ctx in ORDER {
        out.push(Line::styled(context_name(ctx), th.accent()));
        for bd in BINDINGS.iter().filter(|b| b.context == ctx) {
            out.push(Line::from(vec![
                Span::styled(
                    format!("  {:<10}", bd.keys_label()),
                    Style::new().add_modifier(Modifier::BOLD),
                ),
                Span::raw(bd.help),
            ]));
        }
    }
    out.push(Line::styled("result tags", th.accent()));
    for l in Level::ALL {
        out.push(Line::raw(format!("  {:<5} {}", l.tag(), l.brief())));
    }
    out.push(Line::raw("  ~tag  previous scenario (refining)"));
    out
}

/// The overlay's box in `area` and its layout: (box, columns, lines per column).
pub fn layout(area: Rect, n: usize) -> (Rect, u16, usize) {
    let cols = (area.width.saturating_sub(2) / COLUMN).clamp(1, 4);
    let per = n.div_ceil(cols as usize) as u16;
    let w = (cols * COLUMN + 2).min(area.width);
    let h = (per + 2).min(area.height);
    let rect = area.centered(Constraint::Length(w), Constraint::Length(h));
    (rect, cols, h.saturating_sub(2).max(1) as usize)
}

/// The largest useful scroll offset for `n` lines in `slots` places: from there on the
/// rest fits below the "more ↑" line.
pub fn max_offset(n: usize, slots: usize) -> usize {
    if n <= slots { 0 } else { n + 1 - slots.max(2) }
}

/// The lines shown from line `offset` in `slots` places, with a marker line where lines
/// are hidden above or below.
fn window(all: Vec<Line<'static>>, offset: usize, slots: usize, th: Theme) -> Vec<Line<'static>> {
    if all.len() <= slots {
        return all;
    }
    let off = offset.min(max_offset(all.len(), slots));
    let mut out = Vec::new();
    let mut room = slots;
    if off > 0 {
        out.push(Line::styled("  more ↑ (↑ or PgUp)", th.dim()));
        room -= 1;
    }
    let rest = &all[off..];
    if rest.len() > room {
        out.extend_from_slice(&rest[..room - 1]);
        out.push(Line::styled("  more ↓ (↓ or PgDn)", th.dim()));
    } else {
        out.extend_from_slice(rest);
    }
    out
}

/// Draw the overlay over `area`, scrolled to line `offset`.
pub fn draw(frame: &mut Frame, area: Rect, th: Theme, offset: usize) {
    let all = lines(th);
    let (rect, cols, rows) = layout(area, all.len());
    let all = window(all, offset, rows * cols as usize, th);
    frame.render_widget(Clear, rect);
    let block = Block::bordered().title(" help — ? or Esc to close ");
    let inner = block.inner(rect);
    frame.render_widget(block, rect);
    let areas = Layout::horizontal(vec![Constraint::Length(COLUMN); cols as usize]).split(inner);
    for (chunk, a) in all.chunks(rows).zip(areas.iter()) {
        frame.render_widget(Paragraph::new(chunk.to_vec()), *a);
    }
}
