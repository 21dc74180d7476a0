//! The lesson pane (`L`), drawn in the controls' place: the list of lessons (with the
//! path prompt of "open a lesson file…"), or the current step: the answer to the previous
//! question, a strip of the controls the step sets (and those the lesson set before, so
//! they stay visible while the pane hides the controls), the text, the question and the
//! values it refers to as then → now (the previous step's, recorded as they arrived).

use crate::scenario::Scenario;
use crate::tui::format::sig;
use crate::tui::state::app::App;
use crate::tui::state::controls::Control;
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

/// The controls whose value differs between scenarios `a` and `b`, as "label value" in
/// `b` (the controls `b` shows, in panel order).
fn changed(a: &Scenario, b: &Scenario) -> Vec<String> {
    Control::visible(b)
        .into_iter()
        .filter(|c| c.display(a) != c.display(b))
        .map(|c| match c.range() {
            // A choice's value names itself ("state 4", "coating", "sample 1").
            None if c != Control::Model => c.display(b),
            _ => format!("{} {}", c.short_label(), c.display(b)),
        })
        .collect()
}

/// The compact strip: what step `k` sets (over the previous step, or over the scenario the
/// lesson started from), then the other controls the lesson has set so far, with their
/// values now.
pub fn strip(st: &LessonState, k: usize) -> (String, String) {
    let l = st.lesson();
    let now = l.scenario_at(&st.base, k);
    let before = match k {
        0 => st.base.clone(),
        _ => l.scenario_at(&st.base, k - 1),
    };
    let sets = changed(&before, &now);
    let with: Vec<String> = changed(&st.base, &now)
        .into_iter()
        .filter(|s| !sets.contains(s))
        .collect();
    let sets = match sets.is_empty() {
        true => "sets nothing new".to_string(),
        false => format!("sets {}", sets.join(", ")),
    };
    let with = match with.is_empty() {
        true => String::new(),
        false => format!("; with {}", with.join(", ")),
    };
    (sets, with)
}

/// The values the step looks at, as "then → now" from the previous step's (step `k` > 0,
/// once both are known), else the symbols to look at.
pub fn then_now(app: &App, st: &LessonState, k: usize) -> String {
    let l = st.lesson();
    let rows = &l.steps[k].look.rows;
    let mut pairs = Vec::new();
    if k > 0 {
        for id in rows {
            let Some((r, c)) = crate::tui::state::lesson::cell_of(id) else {
                continue;
            };
            let (_, _, q) = crate::tui::state::quantities::cell(r, c);
            let now = app.value_of(q).map(|(v, _, _)| v.v);
            if let (Some(then), Some(now)) = (st.seen_at(k - 1, id), now) {
                let symbol = crate::catalogue::entry(id).map_or(q.label, |e| e.symbol);
                pairs.push(format!("{symbol} {}→{}", sig(then), sig(now)));
            }
        }
    }
    if pairs.is_empty() {
        return format!("look: {}", look_text(l, k));
    }
    format!("step {}→{}: {}", k, k + 1, pairs.join(", "))
}

/// The lines of step `k`: the previous question's answer, the strip, the text, the
/// question (and its answer once asked for on the last step), then → now.
pub fn step_lines(app: &App, st: &LessonState, k: usize, th: Theme) -> Vec<Line<'static>> {
    let bold = Style::new().add_modifier(Modifier::BOLD);
    let l = st.lesson();
    let step = &l.steps[k];
    let mut lines = Vec::new();
    let last_answered = st.answered && k + 1 == l.steps.len() && !step.answer.is_empty();
    // Once the last answer shows, the previous one gives it its rows.
    if k > 0 && !l.steps[k - 1].answer.is_empty() && !last_answered {
        lines.push(Line::styled(
            format!("✓ {}", l.steps[k - 1].answer),
            th.good(),
        ));
    }
    let (sets, with) = strip(st, k);
    lines.push(Line::from(vec![
        Span::styled(sets, th.accent()),
        Span::styled(with, th.dim()),
    ]));
    lines.push(Line::raw(step.text.clone()));
    lines.push(Line::styled(format!("? {}", step.question), bold));
    if last_answered {
        lines.push(Line::styled(format!("✓ {}", step.answer), th.good()));
    }
    lines.push(Line::styled(then_now(app, st, k), th.dim()));
    lines
}

/// Draw the lesson pane over `area` (the controls panel).
pub fn draw(app: &App, st: &LessonState, frame: &mut Frame, area: Rect, th: Theme) {
    frame.render_widget(Clear, area);
    let bold = Style::new().add_modifier(Modifier::BOLD);
    let (title, lines) = match st.step {
        None => (
            " lessons ".to_string(),
            window(list_lines(st, th), st.lessons.len() + 1, st.cursor, area),
        ),
        Some(_) if st.leaving => (
            " leave the lesson ".to_string(),
            vec![
                Line::styled("restore the scenario you had?", bold),
                Line::raw("y restores it; n or Esc keeps this step's scenario to explore"),
            ],
        ),
        Some(k) => (
            format!(" step {}/{} · Esc leaves ", k + 1, st.lesson().steps.len()),
            step_lines(app, st, k, th),
        ),
    };
    let block = Block::new()
        .borders(Borders::TOP)
        .title(Span::styled(title, th.accent()));
    frame.render_widget(
        Paragraph::new(lines).wrap(Wrap { trim: true }).block(block),
        area,
    );
}
