//! The curve picture: K, G (or the y quantity of `y`) against the x quantity of `a` (its
//! axes are `crate::tui::state::curve`'s), and the pinned baseline's points on it.

use crate::tui::pictures::{bounds, header, labels, line_ds, log_labels, unavailable};
use crate::tui::state::app::{App, Curve};
use crate::tui::state::compare::PIN_MARKS;
use crate::tui::state::curve::{CurveAxis, curve_axis, curve_points, pinned_curves};
use crate::tui::theme::Theme;
use crate::tui::worker::compute::Level;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::symbols::Marker;
use ratatui::widgets::{Axis, Chart, Dataset, GraphType};

/// Markers of the curve: K •, G ×-like block, and one mark where both share a cell (the
/// pinned scenarios' points carry their pin's mark, [`PIN_MARKS`]).
const K_MARK: &str = "•";
const G_MARK: &str = "▪";
const BOTH_MARK: &str = "◆";

/// Each pin's points on the current curve's axes, when its curve can be drawn on them
/// ([`pinned_curves`]); else the x quantity it runs against (said in the header).
fn pinned_points(app: &App, ax: CurveAxis) -> Pinned {
    pinned_curves(app)
        .into_iter()
        .map(|(i, b)| (i, b.map(|b| curve_points(b, ax, app.view.curve_y))))
        .collect()
}

type Pinned = Vec<(usize, Result<Vec<(f64, f64, f64)>, &'static str>)>;

/// The curve's header: the legend (series, marks, the pinned scenarios' marks), the axes
/// and how many points are solved.
fn curve_header(app: &App, c: &Curve, ax: CurveAxis, pinned: &Pinned) -> String {
    let r = c.control.range().expect("slider");
    let done = c.points.iter().flatten().count();
    let filling = if done < c.points.len() && app.results.refining {
        "…"
    } else {
        ""
    };
    let (ka, ga) = app.view.curve_y.names();
    let drawn: String = pinned
        .iter()
        .filter(|(_, p)| p.is_ok())
        .map(|(i, _)| PIN_MARKS[*i])
        .collect();
    let mut pinned_note = if drawn.is_empty() {
        String::new()
    } else {
        format!(" · pinned {drawn} ·")
    };
    // A pinned curve against another x is not drawn: the header says against what.
    for (i, p) in pinned {
        if let Err(x) = p {
            let mark = if app.results.pins.len() > 1 {
                format!("{} ", PIN_MARKS[*i])
            } else {
                String::new()
            };
            pinned_note.push_str(&format!(" (pinned {mark}curve: vs {x})"));
        }
    }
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
        let x = app.view.curve_x;
        // Refused, not replaced by another quantity: the user picked this one.
        let why = if x.control(&app.edit.scenario).is_none() {
            format!(
                "{} is not a parameter of {}: a picks another x",
                x.name(),
                crate::tui::state::controls::Control::Morphology.display(&app.edit.scenario)
            )
        } else {
            "no curve yet".to_string()
        };
        return unavailable(frame, body, th, &why);
    };
    let ax = curve_axis(app);
    let pinned = pinned_points(app, ax);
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
    // Each pin drawn: its K and G lines and its points with its mark.
    let pins: Vec<(usize, Pts, Pts)> = pinned
        .into_iter()
        .filter_map(|(i, p)| {
            let p = p.ok()?;
            Some((
                i,
                p.iter().map(|p| (p.0, p.1)).collect(),
                p.iter().map(|p| (p.0, p.2)).collect(),
            ))
        })
        .collect();
    let k: Vec<(f64, f64)> = pts.iter().map(|p| (p.0, p.1)).collect();
    let g: Vec<(f64, f64)> = pts.iter().map(|p| (p.0, p.2)).collect();
    let pinned_xy = || pins.iter().flat_map(|(_, bk, bg)| bk.iter().chain(bg));
    let xb = bounds(k.iter().chain(pinned_xy()).map(|p| p.0));
    let yb = [
        0.0,
        bounds(k.iter().chain(&g).chain(pinned_xy()).map(|p| p.1))[1] * 1.05,
    ];
    // A point of K and one of G closer than a cell row: one "both" mark instead.
    let rows = f64::from(body.height.saturating_sub(2).max(1));
    let cell = (yb[1] - yb[0]) / rows;
    let (both, k_only, g_only) = split_shared(&pts, cell);
    let now = now_point(app, ax, &pts);
    let bmarks: Vec<(usize, Vec<(f64, f64)>)> = pins
        .iter()
        .map(|(i, bk, bg)| (*i, bk.iter().chain(bg).copied().collect()))
        .collect();
    let mut ds = vec![mark_ds(&now, "│", th.dim())];
    for (_, bk, bg) in &pins {
        ds.push(line_ds(bk, th.dim()));
        ds.push(line_ds(bg, th.dim()));
    }
    ds.push(line_ds(&k, th.bulk()));
    ds.push(line_ds(&g, th.shear()));
    // The pinned points over the current lines, under the current points.
    for (i, m) in &bmarks {
        ds.push(mark_ds(m, PIN_MARKS[*i], th.dim()));
    }
    ds.push(mark_ds(&k_only, K_MARK, th.bulk()));
    ds.push(mark_ds(&g_only, G_MARK, th.shear()));
    ds.push(mark_ds(&both, BOTH_MARK, th.accent()));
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
    let x = (!ax.log).then_some(xb);
    crate::tui::pictures::mark_breaks(frame, body, [x, Some(yb)], th);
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
