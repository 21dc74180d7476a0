//! The K, G vs S picture: the curve along the active slider (its axes and y quantities are
//! `crate::tui::state::curve`'s), and the pinned baseline's points on it.

use crate::tui::pictures::{bounds, header, labels, line_ds, log_labels, unavailable};
use crate::tui::state::app::{App, Curve};
use crate::tui::state::curve::{CurveAxis, curve_axis, curve_points};
use crate::tui::theme::Theme;
use crate::tui::worker::compute::Level;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::symbols::Marker;
use ratatui::widgets::{Axis, Chart, Dataset, GraphType};

/// Markers of the curve: K •, G ×-like block, and one mark where both share a cell;
/// the pinned baseline's points.
const K_MARK: &str = "•";
const G_MARK: &str = "▪";
const BOTH_MARK: &str = "◆";
const PINNED_MARK: &str = "∘";

/// The pinned baseline's points on the current curve's axes, when its curve runs along
/// the same slider; else the slider it runs along (said in the header).
fn pinned_points(app: &App, c: &Curve, ax: CurveAxis) -> Pinned {
    let b = app.results.baseline.as_ref()?.curve.as_ref()?;
    Some(if b.control == c.control {
        Ok(curve_points(b, ax, app.view.curve_y))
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
    let filling = if done < c.points.len() && app.results.refining {
        "…"
    } else {
        ""
    };
    let (ka, ga) = app.view.curve_y.names();
    let pinned_note = match pinned {
        None => String::new(),
        Some(Ok(_)) => format!(" · pinned {PINNED_MARK} ·"),
        Some(Err(along)) => format!(" (pinned curve: along {along})"),
    };
    format!(
        "{ka} {K_MARK} {ga} {G_MARK} both {BOTH_MARK}{pinned_note} {} vs {}{} · {} {}–{} · {done}/{}{filling}",
        app.view.curve_y.unit(),
        ax.name,
        if ax.log { " (log)" } else { "" },
        c.control.short_label(),
        r.min,
        r.max,
        c.points.len()
    )
}

pub(super) fn curve(app: &App, frame: &mut Frame, head: Rect, body: Rect, th: Theme) {
    let Some(c) = &app.results.curve else {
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
    let pts = curve_points(c, ax, app.view.curve_y);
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
                .title(app.view.curve_y.unit())
                .bounds(yb)
                .labels(labels(yb)),
        );
    frame.render_widget(chart, body);
}

/// The current scenario's x on the curve's axis, as a short vertical mark at the bottom.
fn now_point(app: &App, ax: CurveAxis, pts: &[(f64, f64, f64)]) -> Vec<(f64, f64)> {
    let x = if ax.along_s {
        app.number(|v| Some(v.network.saturation))
            .filter(|x| x.2)
            .map(|x| x.0.v)
    } else {
        app.results
            .curve
            .as_ref()
            .and_then(|c| c.control.value(&app.edit.scenario))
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
