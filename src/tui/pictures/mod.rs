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
use crate::tui::state::curve::tab_title;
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
    for p in Picture::ALL {
        let style = if p == app.view.picture {
            th.selected()
        } else {
            th.dim()
        };
        tabs.push(Span::styled(format!(" {} ", tab_title(app, p)), style));
        tabs.push(Span::raw(" "));
    }
    let block = Block::new()
        .borders(ratatui::widgets::Borders::TOP)
        .title(Line::from(tabs));
    let mut inner = block.inner(area);
    frame.render_widget(block, area);
    // The pins' legend above the picture: each pinned scenario's mark and what differs
    // from the current one, wrapped rather than cut so that every difference shows.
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

/// The legend of the pinned scenarios in lines of at most `width` columns: `pinned ∘ state
/// 4, a/R 0.35 · × slab` (each pin's mark, then its values where it differs from the
/// current scenario). A line breaks between two differences, never inside one (a
/// difference longer than the line is cut). Empty without pins.
pub fn pin_legend(app: &App, width: usize) -> Vec<String> {
    use crate::tui::state::compare::{PIN_MARKS, pin_name};
    // (starts a pin, text)
    let mut words: Vec<(bool, String)> = Vec::new();
    for (i, p) in app.results.pins.iter().enumerate() {
        let name = pin_name(&app.edit.scenario, &p.scenario);
        let parts: Vec<&str> = name.split(", ").collect();
        let last = parts.len() - 1;
        for (k, part) in parts.iter().enumerate() {
            let mut w = if k == 0 {
                format!("{} {part}", PIN_MARKS[i])
            } else {
                (*part).to_string()
            };
            if k < last {
                w.push(',');
            }
            words.push((k == 0, w));
        }
    }
    if words.is_empty() {
        return vec![];
    }
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::from("pinned");
    for (i, (starts, w)) in words.into_iter().enumerate() {
        let sep = if starts && i > 0 { " · " } else { " " };
        let len = |t: &str| t.chars().count();
        if len(&line) + len(sep) + len(&w) > width {
            lines.push(std::mem::take(&mut line));
            line = crate::tui::format::fit(&w, width);
        } else {
            line.push_str(sep);
            line.push_str(&w);
        }
    }
    lines.push(line);
    lines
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
