//! The lower panel: one picture at a time, chosen with Tab. K and G against S along the
//! active slider, z(h), the k_n histogram and the pressure profile are drawn here; the
//! pack slice is in `slice`.

use super::app::{App, Picture};
use super::compute::Level;
use super::panels::sig;
use super::slice;
use super::view::Theme;
use crate::network::Morphology;
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{
    Axis, Bar, BarChart, BarGroup, Block, Chart, Dataset, GraphType, Paragraph,
};

/// Draw the picture panel with its tab titles.
pub fn pictures(app: &App, frame: &mut Frame, area: Rect, th: Theme) {
    let mut tabs = vec![Span::raw(" ")];
    for p in Picture::ALL {
        let style = if p == app.picture {
            th.selected()
        } else {
            th.dim()
        };
        tabs.push(Span::styled(format!(" {} ", p.title()), style));
        tabs.push(Span::raw(" "));
    }
    let block = Block::bordered().title(Line::from(tabs));
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let [head, body] = Layout::vertical([Constraint::Length(1), Constraint::Min(1)]).areas(inner);
    match app.picture {
        Picture::Curve => curve(app, frame, head, body, th),
        Picture::ZofH => z_of_h(app, frame, head, body, th),
        Picture::Histogram => histogram(app, frame, head, body, th),
        Picture::Slice => slice::draw(app, frame, head, body, th),
        Picture::Pressure => pressure(app, frame, head, body, th),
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

fn bounds(xs: impl Iterator<Item = f64>) -> [f64; 2] {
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

fn labels(b: [f64; 2]) -> Vec<Line<'static>> {
    vec![
        Line::raw(sig(b[0])),
        Line::raw(sig(0.5 * (b[0] + b[1]))),
        Line::raw(sig(b[1])),
    ]
}

fn curve(app: &App, frame: &mut Frame, head: Rect, body: Rect, th: Theme) {
    let Some(c) = &app.curve else {
        return unavailable(frame, body, th, "no curve yet");
    };
    let r = c.control.range().expect("slider");
    let done = c.points.iter().flatten().count();
    let filling = if done < c.points.len() && app.refining {
        " (filling…)"
    } else {
        ""
    };
    // (x, S, K, G) of the solved points: x is the slider value.
    let pts: Vec<(f64, f64, f64, f64)> = c
        .points
        .iter()
        .zip(&c.xs)
        .filter_map(|(p, &x)| p.map(|(s, k, g)| (x, s, k, g)))
        .collect();
    // Along sliders that leave the saturation unchanged (G_c, ν_c, c0) the curve is
    // drawn against the slider value instead of S.
    let (s_lo, s_hi) = pts
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.1), b.max(p.1))
        });
    let along_s = pts.len() < 2 || s_hi - s_lo > 1e-9 * s_hi.abs().max(1e-12);
    let x_name = if along_s { "S" } else { c.control.label() };
    header(
        frame,
        head,
        th,
        format!(
            "K (•) and G (⠤) MPa vs {x_name} along {} {}–{}: {done}/{} points{filling}",
            c.control.label(),
            r.min,
            r.max,
            c.points.len()
        ),
        Some((Level::OneSample, true)),
    );
    if pts.is_empty() {
        return unavailable(frame, body, th, "waiting for the first point…");
    }
    let xof = |p: &(f64, f64, f64, f64)| if along_s { p.1 } else { p.0 };
    let k: Vec<(f64, f64)> = pts.iter().map(|p| (xof(p), p.2 / 1e6)).collect();
    let g: Vec<(f64, f64)> = pts.iter().map(|p| (xof(p), p.3 / 1e6)).collect();
    let xb = bounds(k.iter().map(|p| p.0));
    let yb = [0.0, bounds(k.iter().chain(&g).map(|p| p.1))[1] * 1.05];
    let x_now = if along_s {
        app.number(|n| n.saturation).filter(|x| x.2).map(|x| x.0.v)
    } else {
        c.control.value(&app.scenario)
    };
    let now: Vec<(f64, f64)> = match (x_now, app.number(|n| n.bulk_pa), app.number(|n| n.shear_pa))
    {
        (Some(x), Some((kk, _, true)), Some((gg, _, true))) => {
            vec![(x, kk.v / 1e6), (x, gg.v / 1e6)]
        }
        _ => vec![],
    };
    let ds = vec![
        Dataset::default()
            .name("K")
            .marker(Marker::Dot)
            .graph_type(GraphType::Line)
            .style(th.bulk())
            .data(&k),
        Dataset::default()
            .name("G")
            .marker(Marker::Braille)
            .graph_type(GraphType::Line)
            .style(th.shear())
            .data(&g),
        Dataset::default()
            .name("now")
            .marker(Marker::Block)
            .graph_type(GraphType::Scatter)
            .style(th.accent())
            .data(&now),
    ];
    let chart = Chart::new(ds)
        .x_axis(Axis::default().title(x_name).bounds(xb).labels(labels(xb)))
        .y_axis(Axis::default().title("MPa").bounds(yb).labels(labels(yb)));
    frame.render_widget(chart, body);
}

fn z_of_h(app: &App, frame: &mut Frame, head: Rect, body: Rect, th: Theme) {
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
    let (mark, name) = match app.scenario.morphology {
        Morphology::Bridging { h0_d, .. } => (h0_d, "h0"),
        Morphology::Coating { delta } => (delta, "2Δ"),
    };
    header(
        frame,
        head,
        th,
        format!("z vs h/d (Fig. 5); │ marks {name} = {} d", sig(mark)),
        Some((level, fresh)),
    );
    let xb = bounds(pts.iter().map(|p| p.0).chain([mark]));
    let yb = [0.0, bounds(pts.iter().map(|p| p.1))[1] * 1.05];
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
    ];
    let chart = Chart::new(ds)
        .x_axis(Axis::default().title("h/d").bounds(xb).labels(labels(xb)))
        .y_axis(Axis::default().title("z").bounds(yb).labels(labels(yb)));
    frame.render_widget(chart, body);
}

fn histogram(app: &App, frame: &mut Frame, head: Rect, body: Rect, th: Theme) {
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
    let lo = h.edges.first().copied().unwrap_or(0.0);
    let hi = h.edges.last().copied().unwrap_or(0.0);
    header(
        frame,
        head,
        th,
        format!(
            "k_n / (Ẽg R) over the bonds: {} bins from {} to {}",
            n,
            sig(lo),
            sig(hi)
        ),
        Some((level, fresh)),
    );
    let width = (body.width as usize / n).max(2) as u16;
    // The range is in the header; bars this narrow cannot carry readable labels.
    let bars: Vec<Bar> = h
        .counts
        .iter()
        .map(|&c| Bar::default().value(c).text_value(String::new()))
        .collect();
    let chart = BarChart::default()
        .data(BarGroup::default().bars(&bars))
        .bar_width(width - 1)
        .bar_gap(1)
        .bar_style(th.bulk());
    frame.render_widget(chart, body);
}

fn pressure(app: &App, frame: &mut Frame, head: Rect, body: Rect, th: Theme) {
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
        "traction p(ρ) under a bond at a point contact (γ = 0), ρ = r/a; slab model §4".into(),
        Some((level, fresh)),
    );
    let xb = [0.0, 1.0];
    let yb = [0.0, bounds(pts.iter().map(|p| p.1))[1] * 1.05];
    let ds = vec![
        Dataset::default()
            .name("p")
            .marker(Marker::Braille)
            .graph_type(GraphType::Line)
            .style(th.bulk())
            .data(pts),
    ];
    let chart = Chart::new(ds)
        .x_axis(Axis::default().title("ρ").bounds(xb).labels(labels(xb)))
        .y_axis(Axis::default().title("p").bounds(yb).labels(labels(yb)));
    frame.render_widget(chart, body);
}
