//! The lower panel: one picture at a time, chosen with Tab. K and G against S along the
//! active slider, z(h), the k_n histogram and the pressure profile are drawn here; the
//! pack slice is in `slice`.

use super::app::{App, Curve, Picture};
use super::compute::{Level, Numbers, Val};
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
        tabs.push(Span::styled(format!(" {} ", tab_title(app, p)), style));
        tabs.push(Span::raw(" "));
    }
    let block = Block::new()
        .borders(ratatui::widgets::Borders::TOP)
        .title(Line::from(tabs));
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let [head, body] = Layout::vertical([Constraint::Length(1), Constraint::Min(1)]).areas(inner);
    match app.picture {
        Picture::Curve => curve(app, frame, head, body, th),
        Picture::ZofH => z_of_h(app, frame, head, body, th),
        Picture::Histogram => histogram(app, frame, head, body, th),
        Picture::Slice => slice::draw(app, frame, head, body, th),
        Picture::Pressure => pressure(app, frame, head, body, th),
        Picture::Sensitivity => super::tornado::draw(app, frame, head, body, th),
    }
}

/// The tab title of picture `p`: the curve's follows its x quantity.
pub fn tab_title(app: &App, p: Picture) -> String {
    match p {
        Picture::Curve => format!("{} vs {}", app.curve_y.tab(), curve_axis(app).name),
        other => other.title().to_string(),
    }
}

/// The x axis of the curve: the quantity, and whether it is drawn on a log scale.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurveAxis {
    pub name: &'static str,
    /// True: x is S (else the slider value).
    pub along_s: bool,
    pub log: bool,
}

/// S when the curve's slider changes the saturation, else the slider itself (G_c, ν_c,
/// c0 leave S unchanged). Log when the slider is log, or for S when the solved points
/// span more than two decades.
pub fn curve_axis(app: &App) -> CurveAxis {
    let Some(c) = &app.curve else {
        return CurveAxis {
            name: "S",
            along_s: true,
            log: false,
        };
    };
    let ss: Vec<f64> = c
        .points
        .iter()
        .flatten()
        .filter_map(|n| n.saturation.map(|v| v.v))
        .collect();
    let (lo, hi) = ss
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    let moves_s = c.control.moves_saturation();
    let along_s = moves_s && (ss.len() < 2 || hi - lo > 1e-9 * hi.abs().max(1e-12));
    if along_s {
        CurveAxis {
            name: "S",
            along_s,
            log: lo > 0.0 && hi / lo > 100.0,
        }
    } else {
        CurveAxis {
            name: c.control.short_label(),
            along_s,
            log: c.control.range().is_some_and(|r| r.log),
        }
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

/// Axis labels of a log10 axis whose bounds are `b` (in log10 units): the values.
fn log_labels(b: [f64; 2]) -> Vec<Line<'static>> {
    [b[0], 0.5 * (b[0] + b[1]), b[1]]
        .iter()
        .map(|e| Line::raw(sig(10f64.powf(*e))))
        .collect()
}

/// The y quantities of the curve picture, cycled with `y`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CurveY {
    /// K and G, MPa.
    Moduli,
    /// K/K0 and G/G0: against the uncemented pack.
    Uncemented,
    /// K/Kᵛ and G/Gᵛ: against the Voigt (affine) estimate, eq. 19.
    Voigt,
    /// P- and S-wave velocities, m/s.
    Velocities,
}

impl CurveY {
    /// The next one (`y`).
    pub fn next(self) -> CurveY {
        match self {
            CurveY::Moduli => CurveY::Uncemented,
            CurveY::Uncemented => CurveY::Voigt,
            CurveY::Voigt => CurveY::Velocities,
            CurveY::Velocities => CurveY::Moduli,
        }
    }
    /// Names of the two series.
    pub fn names(self) -> (&'static str, &'static str) {
        match self {
            CurveY::Moduli => ("K", "G"),
            CurveY::Uncemented => ("K/K0", "G/G0"),
            CurveY::Voigt => ("K/Kᵛ", "G/Gᵛ"),
            CurveY::Velocities => ("Vp", "Vs"),
        }
    }
    /// The y axis title (unit, or "ratio").
    pub fn unit(self) -> &'static str {
        match self {
            CurveY::Moduli => "MPa",
            CurveY::Uncemented | CurveY::Voigt => "ratio",
            CurveY::Velocities => "m/s",
        }
    }
    /// The tab title's y part.
    pub fn tab(self) -> String {
        let (a, b) = self.names();
        format!("{a},{b}")
    }
    /// The two values of one point, both from its one outcome.
    pub fn values(self, n: &Numbers) -> Option<(f64, f64)> {
        let r = |a: Option<Val>, b: Option<Val>| match (a, b) {
            (Some(a), Some(b)) if b.v != 0.0 => Some(a.v / b.v),
            _ => None,
        };
        match self {
            CurveY::Moduli => Some((n.bulk_pa?.v / 1e6, n.shear_pa?.v / 1e6)),
            CurveY::Uncemented => Some((r(n.bulk_pa, n.bulk0_pa)?, r(n.shear_pa, n.shear0_pa)?)),
            CurveY::Voigt => Some((
                r(n.bulk_pa, n.bulk_voigt_pa)?,
                r(n.shear_pa, n.shear_voigt_pa)?,
            )),
            CurveY::Velocities => Some((n.vp_m_s?.v, n.vs_m_s?.v)),
        }
    }
}

/// A curve's solved points: (x on the axis, first y, second y); x is log10 on a log axis.
pub fn curve_points(c: &Curve, ax: CurveAxis, y: CurveY) -> Vec<(f64, f64, f64)> {
    c.points
        .iter()
        .zip(&c.xs)
        .filter_map(|(p, &x)| {
            let n = p.as_ref()?;
            let x = if ax.along_s { n.saturation?.v } else { x };
            let (a, b) = y.values(n)?;
            Some((x, a, b))
        })
        .filter(|(x, _, _)| !ax.log || *x > 0.0)
        .map(|(x, a, b)| (if ax.log { x.log10() } else { x }, a, b))
        .collect()
}

/// Markers of the curve: K •, G ×-like block, and one mark where both share a cell;
/// the pinned baseline's points.
const K_MARK: &str = "•";
const G_MARK: &str = "▪";
const BOTH_MARK: &str = "◆";
const PINNED_MARK: &str = "∘";

/// The pinned baseline's points on the current curve's axes, when its curve runs along
/// the same slider; else the slider it runs along (said in the header).
fn pinned_points(app: &App, c: &Curve, ax: CurveAxis) -> Pinned {
    let b = app.baseline.as_ref()?.curve.as_ref()?;
    Some(if b.control == c.control {
        Ok(curve_points(b, ax, app.curve_y))
    } else {
        Err(b.control.short_label())
    })
}

type Pinned = Option<Result<Vec<(f64, f64, f64)>, &'static str>>;

/// The curve's header: the legend (series, marks, the pinned baseline), the axes and how
/// many points are solved.
fn curve_header(app: &App, c: &Curve, ax: CurveAxis, pinned: &Pinned) -> String {
    let r = c.control.range().expect("slider");
    let done = c.points.iter().flatten().count();
    let filling = if done < c.points.len() && app.refining {
        "…"
    } else {
        ""
    };
    let (ka, ga) = app.curve_y.names();
    let pinned_note = match pinned {
        None => String::new(),
        Some(Ok(_)) => format!(" · pinned {PINNED_MARK} ·"),
        Some(Err(along)) => format!(" (pinned curve: along {along})"),
    };
    format!(
        "{ka} {K_MARK} {ga} {G_MARK} both {BOTH_MARK}{pinned_note} {} vs {}{} · {} {}–{} · {done}/{}{filling}",
        app.curve_y.unit(),
        ax.name,
        if ax.log { " (log)" } else { "" },
        c.control.short_label(),
        r.min,
        r.max,
        c.points.len()
    )
}

fn curve(app: &App, frame: &mut Frame, head: Rect, body: Rect, th: Theme) {
    let Some(c) = &app.curve else {
        return unavailable(frame, body, th, "no curve yet");
    };
    let ax = curve_axis(app);
    let pinned = pinned_points(app, c, ax);
    header(
        frame,
        head,
        th,
        curve_header(app, c, ax, &pinned),
        Some((Level::OneSample, true)),
    );
    let pts = curve_points(c, ax, app.curve_y);
    if pts.is_empty() {
        return unavailable(frame, body, th, "waiting for the first point…");
    }
    let base = match pinned {
        Some(Ok(p)) => p,
        _ => vec![],
    };
    let k: Vec<(f64, f64)> = pts.iter().map(|p| (p.0, p.1)).collect();
    let g: Vec<(f64, f64)> = pts.iter().map(|p| (p.0, p.2)).collect();
    let bk: Vec<(f64, f64)> = base.iter().map(|p| (p.0, p.1)).collect();
    let bg: Vec<(f64, f64)> = base.iter().map(|p| (p.0, p.2)).collect();
    let xb = bounds(k.iter().chain(&bk).map(|p| p.0));
    let yb = [
        0.0,
        bounds(k.iter().chain(&g).chain(&bk).chain(&bg).map(|p| p.1))[1] * 1.05,
    ];
    // A point of K and one of G closer than a cell row: one "both" mark instead.
    let rows = f64::from(body.height.saturating_sub(2).max(1));
    let cell = (yb[1] - yb[0]) / rows;
    let (both, k_only, g_only) = split_shared(&pts, cell);
    let now = now_point(app, ax, &pts);
    let bmarks: Vec<(f64, f64)> = bk.iter().chain(&bg).copied().collect();
    let ds = vec![
        mark_ds(&now, "│", th.dim()),
        line_ds(&bk, th.dim()),
        line_ds(&bg, th.dim()),
        line_ds(&k, th.bulk()),
        line_ds(&g, th.shear()),
        // The pinned points over the current lines, under the current points.
        mark_ds(&bmarks, PINNED_MARK, th.dim()),
        mark_ds(&k_only, K_MARK, th.bulk()),
        mark_ds(&g_only, G_MARK, th.shear()),
        mark_ds(&both, BOTH_MARK, th.accent()),
    ];
    let (x_title, xl) = if ax.log {
        (format!("{} (log)", ax.name), log_labels(xb))
    } else {
        (ax.name.to_string(), labels(xb))
    };
    let chart = Chart::new(ds)
        .legend_position(None)
        .x_axis(Axis::default().title(x_title).bounds(xb).labels(xl))
        .y_axis(
            Axis::default()
                .title(app.curve_y.unit())
                .bounds(yb)
                .labels(labels(yb)),
        );
    frame.render_widget(chart, body);
}

/// The current scenario's x on the curve's axis, as a short vertical mark at the bottom.
fn now_point(app: &App, ax: CurveAxis, pts: &[(f64, f64, f64)]) -> Vec<(f64, f64)> {
    let x = if ax.along_s {
        app.number(|n| n.saturation).filter(|x| x.2).map(|x| x.0.v)
    } else {
        app.curve
            .as_ref()
            .and_then(|c| c.control.value(&app.scenario))
    };
    match x {
        Some(x) if !ax.log || x > 0.0 => {
            let x = if ax.log { x.log10() } else { x };
            let top = pts.iter().map(|p| p.1.max(p.2)).fold(0.0, f64::max);
            vec![(x, 0.0), (x, 0.02 * top)]
        }
        _ => vec![],
    }
}

/// Points of K and G that share a cell (|K − G| < `cell`), and the rest of each.
type Pts = Vec<(f64, f64)>;
fn split_shared(pts: &[(f64, f64, f64)], cell: f64) -> (Pts, Pts, Pts) {
    let (mut both, mut k, mut g) = (vec![], vec![], vec![]);
    for &(x, kk, gg) in pts {
        if (kk - gg).abs() < cell {
            both.push((x, 0.5 * (kk + gg)));
        } else {
            k.push((x, kk));
            g.push((x, gg));
        }
    }
    (both, k, g)
}

fn line_ds(d: &[(f64, f64)], style: ratatui::style::Style) -> Dataset<'_> {
    Dataset::default()
        .marker(Marker::Braille)
        .graph_type(GraphType::Line)
        .style(style)
        .data(d)
}

fn mark_ds<'a>(
    d: &'a [(f64, f64)],
    mark: &'static str,
    style: ratatui::style::Style,
) -> Dataset<'a> {
    Dataset::default()
        .marker(Marker::Custom(mark.chars().next().unwrap_or('•')))
        .graph_type(GraphType::Scatter)
        .style(style)
        .data(d)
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
        format!(
            "z (─) vs h/d, Fig. 5; │ marks {name} = {} d{}",
            sig(mark),
            pinned_label(app)
        ),
        Some((level, fresh)),
    );
    let base: &[(f64, f64)] = app
        .baseline
        .as_ref()
        .and_then(|b| b.picture(|p| p.z_of_h.as_ref()))
        .map_or(&[][..], |v| v.as_slice());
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
    if app.baseline.is_some() {
        " · pinned: dim"
    } else {
        ""
    }
}

/// The pinned baseline's histogram, summed up for the header.
fn pinned_histogram(app: &App) -> String {
    match app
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
        format!(
            "traction p(ρ)/(Ẽg δ/a) under a bond at a contact (γ = 0) vs ρ = r/a; slab §4{}",
            pinned_label(app)
        ),
        Some((level, fresh)),
    );
    let base: &[(f64, f64)] = app
        .baseline
        .as_ref()
        .and_then(|b| b.picture(|p| p.pressure.as_ref()))
        .map_or(&[][..], |v| v.as_slice());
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
