//! The lower panel: one picture at a time, chosen with Tab, and what the pictures share
//! (header, axes, bounds, labels). The K, G vs S curve is drawn in `curve`, z(h),
//! the k_n histogram and the pressure profile in `dist`, the pack slice in `slice`, the
//! bond forces (P(f/⟨f⟩) and the force slice) in `forces`, the sensitivities in
//! `tornado`, Fig. 12's collapse in `collapse`.

pub mod collapse;
pub mod curve;
pub mod dist;
pub mod forces;
pub mod slice;
pub mod tornado;

use crate::tui::format::sig;
use crate::tui::pictures::curve::curve;
use crate::tui::pictures::dist::{histogram, pressure, z_of_h};
use crate::tui::state::app::{App, Picture};
use crate::tui::state::curve::tab_titles;
use crate::tui::theme::Theme;
use crate::tui::worker::compute::Level;
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Dataset, GraphType, Paragraph};

/// Draw the picture panel with its tab titles.
pub fn pictures(app: &App, frame: &mut Frame, area: Rect, th: Theme) {
    let mut tabs = vec![Span::raw(" ")];
    for (p, title) in tab_titles(app, area.width as usize) {
        let style = if p == app.view.picture {
            th.selected()
        } else {
            th.dim()
        };
        tabs.push(Span::styled(format!(" {title} "), style));
        tabs.push(Span::raw(" "));
    }
    let block = Block::new()
        .borders(ratatui::widgets::Borders::TOP)
        .title(Line::from(tabs));
    let mut inner = block.inner(area);
    frame.render_widget(block, area);
    // The pins' legend above the picture: each pinned scenario's mark and what differs
    // from the current one, on one line so that the picture keeps its rows.
    let legend = pin_legend(app, inner.width as usize);
    if !legend.is_empty() {
        let n = (legend.len() as u16).min(inner.height.saturating_sub(2));
        let [top, rest] =
            Layout::vertical([Constraint::Length(n), Constraint::Min(1)]).areas(inner);
        let lines: Vec<Line> = legend
            .into_iter()
            .map(|l| Line::styled(l, th.dim()))
            .collect();
        frame.render_widget(Paragraph::new(lines), top);
        inner = rest;
    }
    let [head, body] = Layout::vertical([Constraint::Length(1), Constraint::Min(1)]).areas(inner);
    match app.view.picture {
        Picture::Curve => curve(app, frame, head, body, th),
        Picture::ZofH => z_of_h(app, frame, head, body, th),
        Picture::Histogram => histogram(app, frame, head, body, th),
        Picture::Slice => slice::draw(app, frame, head, body, th),
        Picture::Forces => forces::draw(app, frame, head, body, th),
        Picture::Pressure => pressure(app, frame, head, body, th),
        Picture::Sensitivity => crate::tui::pictures::tornado::draw(app, frame, head, body, th),
        Picture::Collapse => collapse::draw(app, frame, head, body, th),
    }
}

/// The legend of the pinned scenarios, one line of at most `width` columns: `pinned ∘
/// state 4, a/R 0.35 · × slab` (each pin's mark, then its values where it differs from
/// the current scenario). When every difference does not fit, each pin keeps its first
/// ones that do and says how many more it has (`(4 more)`): the controls panel marks
/// every control a pin differs in, and the status line gives the selected control's
/// value in every pin. Empty without pins.
pub fn pin_legend(app: &App, width: usize) -> Vec<String> {
    use crate::tui::state::compare::pin_name;
    let names: Vec<Vec<String>> = app
        .results
        .pins
        .iter()
        .map(|p| {
            pin_name(&app.edit.scenario, &p.scenario)
                .split(", ")
                .map(str::to_string)
                .collect()
        })
        .collect();
    if names.is_empty() {
        return vec![];
    }
    let len = |t: &str| t.chars().count();
    // Each pin's first difference, then one more per pin in turn while the line fits.
    let mut shown = vec![1; names.len()];
    loop {
        let mut grew = false;
        for i in 0..names.len() {
            if shown[i] < names[i].len() {
                shown[i] += 1;
                if len(&legend_text(&names, &shown)) <= width {
                    grew = true;
                } else {
                    shown[i] -= 1;
                }
            }
        }
        if !grew {
            break;
        }
    }
    vec![crate::tui::format::fit(&legend_text(&names, &shown), width)]
}

/// The legend line with the first `shown[i]` differences of pin `i` (`names[i]`).
fn legend_text(names: &[Vec<String>], shown: &[usize]) -> String {
    use crate::tui::state::compare::PIN_MARKS;
    let mut line = String::from("pinned");
    for (i, parts) in names.iter().enumerate() {
        let k = shown[i].min(parts.len());
        line.push_str(if i == 0 { " " } else { " · " });
        line.push_str(PIN_MARKS[i]);
        line.push(' ');
        line.push_str(&parts[..k].join(", "));
        if k < parts.len() {
            line.push_str(&format!(" ({} more)", parts.len() - k));
        }
    }
    line
}

/// Header text with the level tag of the data shown.
pub fn header(
    frame: &mut Frame,
    area: Rect,
    th: Theme,
    text: String,
    level: Option<(Level, bool)>,
) {
    header_tagged(
        frame,
        area,
        th,
        text,
        level.map(|(l, f)| (l.tag().to_string(), f)),
    );
}

/// Header text with a tag in brackets (`~` before it while the data are stale).
pub fn header_tagged(
    frame: &mut Frame,
    area: Rect,
    th: Theme,
    text: String,
    tag: Option<(String, bool)>,
) {
    let mut spans = vec![Span::raw(text)];
    if let Some((t, fresh)) = tag {
        let tag = if fresh {
            format!("  [{t}]")
        } else {
            format!("  [~{t}]")
        };
        spans.push(Span::styled(
            tag,
            if fresh { th.accent() } else { th.dim() },
        ));
    }
    frame.render_widget(Paragraph::new(Line::from(spans)), area);
}

/// Message in place of a picture the engine does not provide.
pub fn unavailable(frame: &mut Frame, area: Rect, th: Theme, what: &str) {
    frame.render_widget(
        Paragraph::new(Line::styled(what.to_string(), th.dim())),
        area,
    );
}

/// The glyph that marks a linear axis which does not start at zero, drawn on the axis
/// line beside the corner (the y axis just above it, the x axis just right of it).
pub const AXIS_BREAK: &str = "≈";

/// True when a linear axis with bounds `b` leaves zero out: it then carries a break mark,
/// so that no difference on it looks larger than it is.
pub fn breaks(b: [f64; 2]) -> bool {
    b[0] > 0.0 || b[1] < 0.0
}

/// Mark the axes of the chart drawn in `area` that leave zero out (`x`, `y`: bounds of the
/// linear axes; `None` for a log axis, which has no zero): the break glyph on the axis
/// line next to the corner `└` the chart drew.
pub(super) fn mark_breaks(frame: &mut Frame, area: Rect, [x, y]: [Option<[f64; 2]>; 2], th: Theme) {
    let buf = frame.buffer_mut();
    let corner = (area.top()..area.bottom())
        .flat_map(|r| (area.left()..area.right()).map(move |c| (c, r)))
        .find(|&p| buf.cell(p).is_some_and(|c| c.symbol() == "└"));
    let Some((cx, cy)) = corner else { return };
    let mut put = |p: (u16, u16), line: &str| {
        if let Some(c) = buf.cell_mut(p)
            && c.symbol() == line
        {
            c.set_symbol(AXIS_BREAK).set_style(th.dim());
        }
    };
    if y.is_some_and(breaks) && cy > area.top() {
        put((cx, cy - 1), "│");
    }
    if x.is_some_and(breaks) {
        put((cx + 1, cy), "─");
    }
}

pub(super) fn bounds(xs: impl Iterator<Item = f64>) -> [f64; 2] {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for x in xs.filter(|x| x.is_finite()) {
        lo = lo.min(x);
        hi = hi.max(x);
    }
    if !lo.is_finite() {
        return [0.0, 1.0];
    }
    if hi - lo < 1e-12 * hi.abs().max(1e-300) {
        let d = if hi == 0.0 { 1.0 } else { 0.1 * hi.abs() };
        return [lo - d, hi + d];
    }
    [lo, hi]
}

pub(super) fn labels(b: [f64; 2]) -> Vec<Line<'static>> {
    vec![
        Line::raw(sig(b[0])),
        Line::raw(sig(0.5 * (b[0] + b[1]))),
        Line::raw(sig(b[1])),
    ]
}

/// Axis labels of a log10 axis whose bounds are `b` (in log10 units): the values.
pub(super) fn log_labels(b: [f64; 2]) -> Vec<Line<'static>> {
    [b[0], 0.5 * (b[0] + b[1]), b[1]]
        .iter()
        .map(|e| Line::raw(sig(10f64.powf(*e))))
        .collect()
}

pub(super) fn line_ds(d: &[(f64, f64)], style: ratatui::style::Style) -> Dataset<'_> {
    Dataset::default()
        .marker(Marker::Braille)
        .graph_type(GraphType::Line)
        .style(style)
        .data(d)
}
