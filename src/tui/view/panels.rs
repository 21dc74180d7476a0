//! The controls panel (left) and the results panel (right); the results' cells, at the
//! detail the width allows, are built in `cells`.

use crate::scenario::PackSource;
use crate::tui::format::{fit, sig, slope};
use crate::tui::state::app::App;
use crate::tui::state::controls::{self, Control};
use crate::tui::state::quantities;
use crate::tui::theme::Theme;
use crate::tui::worker::compute::Level;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Paragraph};

pub(super) use super::cells::table_row;
pub use super::cells::{Against, Detail, cell_spans, cell_text, detail_for};

/// The mark after a value (results cell or control) that a rule of validity concerns
/// (`crate::scenario::validity`): outside the paper's range, a model's validity, or not
/// physical; `i` explains it.
pub const WARNING_MARK: &str = "!";

/// Columns before a slider's bar: marker (2), label (8), value (10).
pub const BAR_X: usize = 20;

/// Columns of the sensitivity column beside the bars in a controls panel `panel_w` wide:
/// d ln K/d ln x alone (6), or with d ln G/d ln x (12) from 46 columns.
pub fn sensitivity_width(panel_w: usize) -> usize {
    if panel_w >= 46 { 12 } else { 6 }
}

/// Cells of a slider's bar in a controls panel `panel_w` wide.
pub fn bar_width(panel_w: usize) -> usize {
    panel_w.saturating_sub(BAR_X + sensitivity_width(panel_w))
}

/// Draw the controls: label, value, a slider bar for the sliders and, beside it, the
/// slider's sensitivity d ln K/d ln x (and d ln G/d ln x when there is room).
pub fn controls(app: &App, frame: &mut Frame, area: Rect, th: Theme) {
    let inner_w = area.width as usize;
    let bar_w = bar_width(inner_w);
    let sens_w = sensitivity_width(inner_w);
    let mut lines = Vec::new();
    let sel = app.selected_control();
    for c in app.controls() {
        if c == Control::Grain {
            lines.push(Line::styled(
                format!("{:─^w$}", " advanced ", w = inner_w),
                th.dim(),
            ));
        }
        // While the results have the cursor (`v`), no control is marked.
        let selected = c == sel && app.view.result_cursor.is_none();
        let marker = if selected { "▶ " } else { "  " };
        let mut value = c.display(&app.edit.scenario);
        let mut value_style = ratatui::style::Style::new();
        if c == Control::State
            && let PackSource::State(n) = app.edit.scenario.source
            && !app.edit.shipped_states.contains(&n)
        {
            value.push_str(" n/a");
            value_style = th.dim();
        }
        if control_warned(app, c) {
            value.push_str(WARNING_MARK);
            value_style = th.error();
        }
        let bar = match (c.range(), c.value(&app.edit.scenario)) {
            (Some(r), Some(v)) => slider_bar(r.fraction(v), bar_w),
            _ => String::new(),
        };
        // The pins that differ here, after the value (their values: the status line).
        let marks = super::compare::differing_marks(app, c);
        let marks = if marks.is_empty() {
            marks
        } else {
            format!(" {marks}")
        };
        let pad = 10usize.saturating_sub(value.chars().count() + marks.chars().count());
        let label = Span::raw(format!("{marker}{:<8}", c.label()));
        let mut spans = vec![
            label,
            Span::styled(value, value_style),
            Span::styled(format!("{marks}{}", " ".repeat(pad)), th.bulk()),
            Span::styled(bar, th.dim()),
        ];
        if selected {
            for s in &mut spans[..2] {
                s.style = th.selected();
            }
        }
        if c.range().is_some() {
            spans.push(sensitivity_cell(app, c, sens_w, th));
        }
        lines.push(Line::from(spans));
    }
    // Right-aligned over the column: `dlnK  dlnG` sits over `+0.90 +1.10`.
    let head = if sens_w >= 12 {
        " per dlnx:  dlnK  dlnG"
    } else {
        " dlnK/dlnx"
    };
    let block = panel_block(" controls ").title_top(Line::from(head).right_aligned());
    frame.render_widget(Paragraph::new(lines).block(block), area);
}

/// True when control `c`'s parameter lies outside the paper's range in the scenario being
/// edited (the engine's rule, [`crate::scenario::validity::paper_range`]).
pub fn control_warned(app: &App, c: Control) -> bool {
    let Some(p) = c.param() else {
        return false;
    };
    crate::scenario::validity::paper_range(&app.edit.scenario)
        .iter()
        .any(|(keys, _)| keys.contains(&p.id()))
}

/// The sensitivity of slider `c`, right-aligned in `w` columns: the slope(s), dimmed while
/// they are the previous scenario's, `…` while being solved, `–` where there is none.
fn sensitivity_cell<'a>(app: &App, c: Control, w: usize, th: Theme) -> Span<'a> {
    use crate::tui::state::sensitivity::State;
    let entry = app.results.sensitivity.as_ref().and_then(|s| s.entry(c));
    let (text, style) = match entry.map(|e| e.state()) {
        Some(State::Done(s)) => (pair(&s, w), ratatui::style::Style::new()),
        Some(State::Pending(Some(s))) => (pair(&s, w), th.dim()),
        Some(State::Pending(None)) => ("…".to_string(), th.dim()),
        Some(State::Failed(_)) | None => ("–".to_string(), th.dim()),
    };
    fn pair(s: &crate::sweep::sensitivity::Slope, w: usize) -> String {
        if w >= 12 {
            format!("{} {}", slope(s.dlnk_dlnx), slope(s.dlng_dlnx))
        } else {
            slope(s.dlnk_dlnx)
        }
    }
    Span::styled(format!("{text:>w$}"), style)
}

/// The panels' frame: a title rule on top, no sides (the picture keeps the height).
pub fn panel_block(title: &str) -> Block<'_> {
    Block::new().borders(Borders::TOP).title(title)
}

/// A text slider `──●────` of `width` cells with the knob at fraction `f` (0–1).
pub fn slider_bar(f: f64, width: usize) -> String {
    if width == 0 {
        return String::new();
    }
    let f = if f.is_nan() { 0.0 } else { f.clamp(0.0, 1.0) };
    let knob = ((f * (width - 1) as f64).round() as usize).min(width - 1);
    (0..width)
        .map(|i| match i.cmp(&knob) {
            std::cmp::Ordering::Less => '━',
            std::cmp::Ordering::Equal => '●',
            std::cmp::Ordering::Greater => '─',
        })
        .collect()
}

/// Draw the results: numbers with the level that produced each row (and, with a pinned
/// baseline, its values and the differences).
pub fn results(app: &App, frame: &mut Frame, area: Rect, th: Theme) {
    let w = area.width as usize;
    let mut lines = vec![Line::styled(fit(&pack_line(app), w), th.accent())];
    for r in (0..quantities::ROWS.len()).filter(|&r| app.row_shown(r)) {
        let detail = detail_for(app, r, w, th);
        lines.push(table_row(app, r, detail, th).line(w, th));
    }
    lines.push(levels_line(app, th, w));
    let title = match app.results.pins.len() {
        0 => " results ",
        1 => " results (pinned) Δ % ",
        _ => " results Δ % vs ∘ ",
    };
    frame.render_widget(Paragraph::new(lines).block(panel_block(title)), area);
}

/// Pressure in kPa as the header shows it: kPa below 1000, else MPa.
fn pressure(kpa: f64) -> String {
    if kpa >= 1000.0 {
        format!("{} MPa", sig(kpa / 1e3))
    } else {
        format!("{} kPa", sig(kpa))
    }
}

/// What pack the numbers are on: the paper's state data (its z*c is the contact
/// coordination of Tables 1–2, not the bond network's z*), or the engine's description.
pub(super) fn pack_line(app: &App) -> String {
    let engine = app.best().and_then(|(_, o, _)| o.pack.clone());
    match &app.edit.scenario.source {
        PackSource::State(n) => {
            let paper = crate::states::paper(*n)
                .map(|p| {
                    format!(
                        "({}, {}) paper Φ {}, z*c {}",
                        p.protocol,
                        pressure(p.pressure_pa / 1e3),
                        p.phi,
                        p.z_star
                    )
                })
                .unwrap_or_default();
            if app.edit.shipped_states.contains(n) {
                format!("state {n} {paper}")
            } else {
                format!("state {n} not shipped {paper}")
            }
        }
        _ => engine.unwrap_or_else(|| controls::Control::State.display(&app.edit.scenario)),
    }
}

/// Which levels have arrived for the current scenario.
/// With a failure, the marks are followed by its message (cut to the width).
pub(super) fn levels_line<'a>(app: &App, th: Theme, width: usize) -> Line<'a> {
    let failure = app.results.failures.first();
    let mut spans = vec![Span::raw(if failure.is_some() { "" } else { "levels " })];
    for (i, l) in Level::ALL.iter().enumerate() {
        let done = matches!(&app.results.levels[i], Some((g, _)) if *g == app.results.generation);
        let failed = app.results.failures.iter().any(|(fl, _)| fl == l);
        let (mark, style) = if failed {
            ("✗", th.error())
        } else if done {
            ("✓", th.good())
        } else if app.results.refining {
            ("…", th.accent())
        } else {
            ("·", th.dim())
        };
        // With a failure the message needs the room: the levels' short names then.
        let tag = if failure.is_some() {
            l.tag().to_string()
        } else {
            app.level_tag(*l)
        };
        spans.push(Span::styled(format!("{tag} {mark} "), style));
    }
    if let Some((l, m)) = failure {
        let used: usize = spans.iter().map(|s| s.content.chars().count()).sum();
        let msg = format!("{}: {m}", l.tag());
        spans.push(Span::styled(
            fit(&msg, width.saturating_sub(used)),
            th.error(),
        ));
        return Line::from(spans);
    }
    Line::from(spans)
}
