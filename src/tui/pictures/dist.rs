//! The distributions: the coordination number z against the bonding range h, the
//! histogram of the bond stiffnesses k_n and the pressure profile under one bond.

use crate::network::Morphology;
use crate::tui::format::sig;
use crate::tui::pictures::{bounds, header, labels, line_ds, unavailable};
use crate::tui::state::app::App;
use crate::tui::theme::Theme;
use crate::tui::worker::compute::Pictures;
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::symbols::Marker;
use ratatui::text::Line;
use ratatui::widgets::{Axis, Bar, BarChart, BarGroup, Chart, Dataset, GraphType, Paragraph};

pub(super) fn z_of_h(app: &App, frame: &mut Frame, head: Rect, body: Rect, th: Theme) {
    let Some((pts, level, fresh)) = app.picture_data(|p| p.z_of_h.as_ref()) else {
        header(
            frame,
            head,
            th,
            "z(h): coordination number vs bonding range".into(),
            None,
        );
        return unavailable(frame, body, th, "z(h) not available from the engine");
    };
    // The bonding range of the scenario, in d: h0 for bridging, 2Δ/d = Δ/R for coating.
    let (mark, name) = match app.edit.scenario.morphology {
        Morphology::Bridging { h0_d, .. } => (h0_d, "h0"),
        Morphology::Coating { delta } => (delta, "2Δ"),
    };
    header(
        frame,
        head,
        th,
        format!(
            "z (─) vs h/d, Fig. 5; │ marks {name} = {} d{}",
            sig(mark),
            pinned_label(app)
        ),
        Some((level, fresh)),
    );
    let base = pinned_points(app, |p| p.z_of_h.as_ref());
    let xb = bounds(pts.iter().chain(base).map(|p| p.0).chain([mark]));
    // z starts near the uncemented coordination, not at 0: the axis spans the data.
    let yd = bounds(pts.iter().chain(base).map(|p| p.1));
    let pad = 0.05 * (yd[1] - yd[0]);
    let yb = [yd[0] - pad, yd[1] + pad];
    let line = [(mark, yb[0]), (mark, yb[1])];
    let ds = vec![
        Dataset::default()
            .name("z")
            .marker(Marker::Braille)
            .graph_type(GraphType::Line)
            .style(th.bulk())
            .data(pts),
        Dataset::default()
            .name(name)
            .marker(Marker::Dot)
            .graph_type(GraphType::Line)
            .style(th.accent())
            .data(&line),
        line_ds(base, th.dim()),
    ];
    let chart = Chart::new(ds)
        .legend_position(None)
        .x_axis(Axis::default().title("h/d").bounds(xb).labels(labels(xb)))
        .y_axis(Axis::default().title("z").bounds(yb).labels(labels(yb)));
    frame.render_widget(chart, body);
}

/// The header's note on the pinned baseline's line in a picture.
fn pinned_label(app: &App) -> &'static str {
    if app.results.baseline.is_some() {
        " · pinned: dim"
    } else {
        ""
    }
}

/// The pinned baseline's points of the curve `pick` chooses (none without a baseline).
fn pinned_points(app: &App, pick: impl Fn(&Pictures) -> Option<&Vec<(f64, f64)>>) -> &[(f64, f64)] {
    app.results
        .baseline
        .as_ref()
        .and_then(|b| b.picture(pick))
        .map_or(&[][..], |v| v.as_slice())
}

/// The pinned baseline's histogram, summed up for the header.
fn pinned_histogram(app: &App) -> String {
    match app
        .results
        .baseline
        .as_ref()
        .and_then(|b| b.picture(|p| p.kn_hist.as_ref()))
    {
        Some(h) => format!(
            " · pinned: {} bonds, tallest {}",
            h.counts.iter().sum::<u64>(),
            h.counts.iter().copied().max().unwrap_or(0)
        ),
        None => String::new(),
    }
}

pub(super) fn histogram(app: &App, frame: &mut Frame, head: Rect, body: Rect, th: Theme) {
    let Some((h, level, fresh)) = app.picture_data(|p| p.kn_hist.as_ref()) else {
        header(frame, head, th, "bond stiffness histogram".into(), None);
        return unavailable(
            frame,
            body,
            th,
            "k_n histogram not available from the engine",
        );
    };
    let n = h.counts.len().max(1);
    let total: u64 = h.counts.iter().sum();
    let top = h.counts.iter().copied().max().unwrap_or(0);
    header(
        frame,
        head,
        th,
        format!(
            "bonds per k_n/(ẼgR) bin: {total} bonds in {n} bins, tallest {top}{}",
            pinned_histogram(app)
        ),
        Some((level, fresh)),
    );
    // Bars with their counts on top, a y label column with the tallest count, and the
    // k_n axis (bin edges) underneath.
    let [yaxis, plot] = Layout::horizontal([Constraint::Length(6), Constraint::Min(1)]).areas(body);
    let [bars_area, xaxis] =
        Layout::vertical([Constraint::Min(1), Constraint::Length(2)]).areas(plot);
    let width = ((bars_area.width as usize / n).max(2) as u16).min(12);
    let bars: Vec<Bar> = h
        .counts
        .iter()
        .map(|&c| {
            let label = c.to_string();
            let text = if label.len() < width as usize {
                label
            } else {
                String::new()
            };
            Bar::default().value(c).text_value(text)
        })
        .collect();
    let chart = BarChart::default()
        .data(BarGroup::default().bars(&bars))
        .bar_width(width - 1)
        .bar_gap(1)
        .bar_style(th.bulk())
        .value_style(th.selected());
    frame.render_widget(chart, bars_area);
    let ylab = vec![
        Line::raw(format!("{top:>5}")),
        Line::raw(format!("{:>5}", "count")),
    ];
    frame.render_widget(Paragraph::new(ylab), yaxis);
    let lo = h.edges.first().copied().unwrap_or(0.0);
    let hi = h.edges.last().copied().unwrap_or(0.0);
    let used = (width as usize * n).min(xaxis.width as usize);
    let (a, b) = (sig(lo), sig(hi));
    let mid = "k_n/(ẼgR)";
    let gap = used.saturating_sub(a.chars().count() + b.chars().count() + mid.chars().count());
    let axis = vec![
        Line::raw("─".repeat(used)),
        Line::raw(format!(
            "{a}{}{mid}{}{b}",
            " ".repeat(gap / 2),
            " ".repeat(gap - gap / 2)
        )),
    ];
    frame.render_widget(Paragraph::new(axis), xaxis);
}

pub(super) fn pressure(app: &App, frame: &mut Frame, head: Rect, body: Rect, th: Theme) {
    let Some((pts, level, fresh)) = app.picture_data(|p| p.pressure.as_ref()) else {
        header(
            frame,
            head,
            th,
            "pressure under one bond (slab model)".into(),
            None,
        );
        return unavailable(
            frame,
            body,
            th,
            "not available: the engine does not expose the slab pressure profile p(ρ)",
        );
    };
    header(
        frame,
        head,
        th,
        format!(
            "traction p(ρ)/(Ẽg δ/a) under a bond at a contact (γ = 0) vs ρ = r/a; slab §4{}",
            pinned_label(app)
        ),
        Some((level, fresh)),
    );
    let base = pinned_points(app, |p| p.pressure.as_ref());
    let xb = [0.0, 1.0];
    let yb = [0.0, bounds(pts.iter().chain(base).map(|p| p.1))[1] * 1.05];
    let ds = vec![
        Dataset::default()
            .name("p")
            .marker(Marker::Braille)
            .graph_type(GraphType::Line)
            .style(th.bulk())
            .data(pts),
        line_ds(base, th.dim()),
    ];
    let chart = Chart::new(ds)
        .legend_position(None)
        .x_axis(
            Axis::default()
                .title("ρ = r/a")
                .bounds(xb)
                .labels(labels(xb)),
        )
        .y_axis(
            Axis::default()
                .title("p/(Ẽg δ/a)")
                .bounds(yb)
                .labels(labels(yb)),
        );
    frame.render_widget(chart, body);
}
