//! The `?` overlay: every binding of the keymap table by context, then the result tags,
//! flowed top to bottom into as many 38-column columns as the terminal holds. When even
//! that is too little (80×24 with every context), the last visible line says so.

use super::compute::Level;
use super::keymap::{BINDINGS, Context, context_name};
use super::view::Theme;
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph};

/// Width of one column of the overlay.
const COLUMN: u16 = 38;

/// Contexts in the order the overlay lists them.
const ORDER: [Context; 6] = [
    Context::Main,
    Context::Global,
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

/// Draw the overlay over `area`.
pub fn draw(frame: &mut Frame, area: Rect, th: Theme) {
    let mut all = lines(th);
    let cols = (area.width.saturating_sub(2) / COLUMN).clamp(1, 4);
    let per = all.len().div_ceil(cols as usize) as u16;
    let w = (cols * COLUMN + 2).min(area.width);
    let h = (per + 2).min(area.height);
    let rect = area.centered(Constraint::Length(w), Constraint::Length(h));
    let rows = h.saturating_sub(2) as usize;
    if all.len() > rows * cols as usize {
        all.truncate(rows * cols as usize - 1);
        all.push(Line::styled("  … more in a larger terminal", th.dim()));
    }
    frame.render_widget(Clear, rect);
    let block = Block::bordered().title(" help — ? or Esc to close ");
    let inner = block.inner(rect);
    frame.render_widget(block, rect);
    let areas = Layout::horizontal(vec![Constraint::Length(COLUMN); cols as usize]).split(inner);
    for (chunk, a) in all.chunks(rows.max(1)).zip(areas.iter()) {
        frame.render_widget(Paragraph::new(chunk.to_vec()), *a);
    }
}
