//! The lower panel: one picture at a time, chosen with Tab, and what the pictures share
//! (header, axes, bounds, labels). The K, G vs S curve is drawn in `curve`, z(h),
//! the k_n histogram and the pressure profile in `dist`, the pack slice in `slice`.

pub mod curve;
pub mod dist;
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
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let [head, body] = Layout::vertical([Constraint::Length(1), Constraint::Min(1)]).areas(inner);
    match app.view.picture {
        Picture::Curve => curve(app, frame, head, body, th),
        Picture::ZofH => z_of_h(app, frame, head, body, th),
        Picture::Histogram => histogram(app, frame, head, body, th),
        Picture::Slice => slice::draw(app, frame, head, body, th),
        Picture::Pressure => pressure(app, frame, head, body, th),
        Picture::Sensitivity => crate::tui::pictures::tornado::draw(app, frame, head, body, th),
    }
}

/// Header text with the level tag of the data shown.
pub fn header(
    frame: &mut Frame,
    area: Rect,
    th: Theme,
    text: String,
    level: Option<(Level, bool)>,
) {
    let mut spans = vec![Span::raw(text)];
    if let Some((l, fresh)) = level {
        let tag = if fresh {
            format!("  [{}]", l.tag())
        } else {
            format!("  [~{}]", l.tag())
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
