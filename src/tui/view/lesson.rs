//! The lesson pane (`L`), drawn in the controls' place: the list of lessons (with the
//! path prompt of "open a lesson file…"), or the current step's text, question and what
//! to look at.

use crate::tui::state::lesson::{Lesson, LessonState};
use crate::tui::theme::Theme;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Clear, Paragraph, Wrap};

/// The label of the list's last entry.
pub const OPEN_FILE: &str = "open a lesson file…";

/// The symbols of the rows to look at (catalogue symbols).
pub fn look_text(lesson: &Lesson, k: usize) -> String {
    let look = &lesson.steps[k].look;
    let mut parts: Vec<String> = look
        .rows
        .iter()
        .map(|id| {
            crate::catalogue::entry(id)
                .map_or(id.as_str(), |e| e.symbol)
                .to_string()
        })
        .collect();
    if let Some(p) = look.picture {
        parts.push(format!("picture {}", p.title()));
    }
    parts.join(", ")
}

/// The list of lessons: titles (with their origin unless shipped), the "open a file…"
/// entry, then the selection's reference, or the path prompt.
/// The list's `lines` cut to the pane `area` (below its title rule): the first `entries`
/// lines are the entries, the rest the selected entry's details, which always show; the
/// entries scroll so that the one at `cursor` is in view.
fn window(
    mut lines: Vec<Line<'static>>,
    entries: usize,
    cursor: usize,
    area: Rect,
) -> Vec<Line<'static>> {
    let width = usize::from(area.width.max(1));
    let details = lines.split_off(entries.min(lines.len()));
    // Rows the details take once wrapped.
    let detail_rows: usize = details
        .iter()
        .map(|l| l.width().max(1).div_ceil(width))
        .sum();
    let room = usize::from(area.height)
        .saturating_sub(1 + detail_rows)
        .max(1);
    let start = (cursor + 1)
        .saturating_sub(room)
        .min(entries.saturating_sub(room));
    let mut out: Vec<Line<'static>> = lines.into_iter().skip(start).take(room).collect();
    out.extend(details);
    out
}

fn list_lines(st: &LessonState, th: Theme) -> Vec<Line<'static>> {
    let entry = |i: usize, text: String, origin: &str| {
        let here = i == st.cursor;
        let mark = if here { "▶ " } else { "  " };
        let style = if here { th.selected() } else { Style::new() };
        let mut spans = vec![Span::styled(format!("{mark}{text}"), style)];
        if !origin.is_empty() {
            spans.push(Span::styled(format!("  {origin}"), th.dim()));
        }
        Line::from(spans)
    };
    let mut lines: Vec<Line> = st
        .lessons
        .iter()
        .zip(&st.origins)
        .enumerate()
        .map(|(i, (l, o))| entry(i, l.title.clone(), o))
        .collect();
    lines.push(entry(st.lessons.len(), OPEN_FILE.into(), ""));
    match &st.prompt {
        Some((buffer, fresh)) => {
            let text = if *fresh {
                Span::styled(buffer.clone(), th.selected())
            } else {
                Span::styled(
                    format!("{buffer}_"),
                    Style::new().add_modifier(Modifier::BOLD),
                )
            };
            lines.push(Line::from(vec![Span::raw("file: "), text]));
            lines.push(Line::styled(
                "checked as `cempack lesson check`; Enter opens, Esc back",
                th.dim(),
            ));
        }
        None if st.on_file_entry() => {
            lines.push(Line::styled("a lesson (.ron) of yours, by path", th.dim()));
            lines.push(Line::styled(
                "Enter asks for the path, Esc closes",
                th.dim(),
            ));
        }
        None => {
            lines.push(Line::styled(st.lesson().cites.clone(), th.dim()));
            lines.push(Line::styled("Enter starts, Esc closes", th.dim()));
        }
    }
    lines
}

/// Draw the lesson pane over `area` (the controls panel).
pub fn draw(st: &LessonState, frame: &mut Frame, area: Rect, th: Theme) {
    frame.render_widget(Clear, area);
    let bold = Style::new().add_modifier(Modifier::BOLD);
    let (title, lines) = match st.step {
        None => (
            " lessons ".to_string(),
            window(list_lines(st, th), st.lessons.len() + 1, st.cursor, area),
        ),
        Some(k) => {
            let l = st.lesson();
            let step = &l.steps[k];
            let lines = vec![
                Line::styled(format!("{} ({})", l.title, l.cites), th.accent()),
                Line::raw(step.text.clone()),
                Line::styled(format!("? {}", step.question), bold),
                Line::from(vec![
                    Span::styled("look: ", th.dim()),
                    Span::raw(look_text(l, k)),
                ]),
            ];
            (
                format!(" step {}/{} · Esc leaves ", k + 1, l.steps.len()),
                lines,
            )
        }
    };
    let block = Block::new()
        .borders(Borders::TOP)
        .title(Span::styled(title, th.accent()));
    frame.render_widget(
        Paragraph::new(lines).wrap(Wrap { trim: true }).block(block),
        area,
    );
}
