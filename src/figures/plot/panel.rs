//! Drawing of one panel of a figure: axes, series (lines, markers), error bars.

use super::{Marker, Panel, Series, color_of};
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

fn bounds(v: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for x in v.filter(|x| x.is_finite()) {
        lo = lo.min(x);
        hi = hi.max(x);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo < 1e-12 * (1.0 + hi.abs()) {
        return (
            lo - 0.5 * (1.0 + lo.abs()) * 0.1,
            hi + 0.5 * (1.0 + hi.abs()) * 0.1,
        );
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}

/// One marker at pixel position `p` of a drawing area.
pub(in crate::figures) fn draw_marker<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    m: Marker,
    p: (i32, i32),
    c: RGBAColor,
) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (x, y) = p;
    match m {
        Marker::Circle => area.draw(&Circle::new(p, 4, c.filled())),
        Marker::Square => area.draw(&Rectangle::new(
            [(x - 3, y - 3), (x + 3, y + 3)],
            c.filled(),
        )),
        Marker::Triangle => area.draw(&TriangleMarker::new(p, 5, c.filled())),
        Marker::Diamond => area.draw(&Polygon::new(
            vec![(x, y - 5), (x + 4, y), (x, y + 5), (x - 4, y)],
            c.filled(),
        )),
        Marker::Cross => area.draw(&Cross::new(p, 4, c.stroke_width(2))),
        Marker::CircleOpen => area.draw(&Circle::new(p, 4, c.stroke_width(2))),
        Marker::SquareOpen => area.draw(&Rectangle::new(
            [(x - 3, y - 3), (x + 3, y + 3)],
            c.stroke_width(2),
        )),
        Marker::TriangleOpen => area.draw(&TriangleMarker::new(p, 5, c.stroke_width(2))),
    }
}

/// The pixel size of a panel's plot area in `area` (the margins, label areas and caption
/// of [`draw_panel`]), for an equal-aspect panel.
fn plot_px(area_w: u32, area_h: u32) -> (f64, f64) {
    (
        (area_w.saturating_sub(60 + 20)).max(1) as f64,
        (area_h.saturating_sub(40 + 20 + 26)).max(1) as f64,
    )
}

/// `(lo, hi)` widened to reach zero.
fn with_zero((lo, hi): (f64, f64)) -> (f64, f64) {
    (lo.min(0.0), hi.max(0.0))
}

/// `(x0, x1)`, `(y0, y1)` widened about their centres so that one data unit spans as many
/// pixels in x as in y on a plot area of `px` pixels.
fn equal_aspect(x: (f64, f64), y: (f64, f64), px: (f64, f64)) -> ((f64, f64), (f64, f64)) {
    let per_px = ((x.1 - x.0) / px.0).max((y.1 - y.0) / px.1);
    let widen = |(lo, hi): (f64, f64), n: f64| {
        let (c, half) = (0.5 * (lo + hi), 0.5 * per_px * n);
        (c - half, c + half)
    };
    (widen(x, px.0), widen(y, px.1))
}

pub(super) fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    p: &Panel,
) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let tx = |x: f64| if p.log_x { x.log10() } else { x };
    let rect_corners = || {
        p.series
            .iter()
            .flat_map(|s| s.rects.iter().flat_map(|r| [(r[0], r[1]), (r[2], r[3])]))
    };
    let all = || {
        p.series
            .iter()
            .flat_map(|s| s.points.iter().copied())
            .chain(rect_corners())
    };
    let mut xr = bounds(all().filter(|q| !p.log_x || q.0 > 0.0).map(|q| tx(q.0)));
    let ys = p.series.iter().flat_map(|s| {
        s.points.iter().enumerate().flat_map(move |(i, q)| {
            let e = s
                .err
                .as_ref()
                .and_then(|e| e.get(i))
                .copied()
                .unwrap_or(0.0);
            [q.1 - e, q.1 + e]
        })
    });
    let mut yr = bounds(ys.chain(rect_corners().map(|q| q.1)));
    if p.y_zero {
        yr = with_zero(yr);
    }
    if p.x_zero && !p.log_x {
        xr = with_zero(xr);
    }
    if p.equal_aspect {
        let (w, h) = area.dim_in_pixel();
        (xr, yr) = equal_aspect(xr, yr, plot_px(w, h));
    }
    let ((x0, x1), (y0, y1)) = (xr, yr);
    let mut chart = ChartBuilder::on(area)
        .caption(&p.title, ("sans-serif", 16))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    let log_x = p.log_x;
    let fmt_x = move |v: &f64| {
        let x = if log_x { 10f64.powf(*v) } else { *v };
        format_sig(x)
    };
    let hide_y = p.hide_y_ticks;
    let fmt_y = move |v: &f64| {
        if hide_y {
            String::new()
        } else {
            format_sig(*v)
        }
    };
    chart
        .configure_mesh()
        .x_desc(&p.x_label)
        .y_desc(&p.y_label)
        .x_label_formatter(&fmt_x)
        .y_label_formatter(&fmt_y)
        .light_line_style(WHITE.mix(0.0))
        .draw()?;
    let [bx, by] = axis_breaks(p, xr, yr);
    if bx || by {
        let base = area.get_base_pixel();
        let (cx, cy) = chart.backend_coord(&(x0, y0));
        let corner = (cx - base.0, cy - base.1);
        if by {
            draw_break(area, (corner.0, corner.1 - BREAK_OFFSET), true)?;
        }
        if bx {
            draw_break(area, (corner.0 + BREAK_OFFSET, corner.1), false)?;
        }
    }
    for (k, s) in p.series.iter().enumerate() {
        let color = color_of(Some(s.color.unwrap_or(k)));
        if !s.rects.is_empty() {
            chart.draw_series(s.rects.iter().map(|r| {
                Rectangle::new(
                    [(tx(r[0]), r[1]), (tx(r[2]), r[3])],
                    color.mix(0.8).filled(),
                )
            }))?;
            if s.points.is_empty() {
                continue;
            }
        }
        let pts: Vec<(f64, f64)> = s
            .points
            .iter()
            .filter(|q| q.1.is_finite() && (!p.log_x || q.0 > 0.0))
            .map(|q| (tx(q.0), q.1))
            .collect();
        draw_points(&mut chart, s, &pts, color)?;
        if let Some(err) = &s.err {
            draw_error_bars(&mut chart, s, err, &tx, color)?;
        }
    }
    let font = ("sans-serif", 13).into_font();
    chart.draw_series(
        p.texts
            .iter()
            .map(|(x, y, t)| Text::new(t.clone(), (tx(*x), *y), font.clone())),
    )?;
    Ok(())
}

/// Pixels from the plot's corner to the centre of a break mark.
const BREAK_OFFSET: i32 = 14;

/// Which axes of panel `p`, drawn over ranges `x`, `y`, carry a break mark: those allowed
/// to ([`Panel::mark_breaks`]), linear, and whose range leaves zero out.
pub fn axis_breaks(p: &Panel, x: (f64, f64), y: (f64, f64)) -> [bool; 2] {
    let leaves_zero = |(lo, hi): (f64, f64)| lo > 0.0 || hi < 0.0;
    [
        p.mark_breaks[0] && !p.log_x && leaves_zero(x),
        p.mark_breaks[1] && leaves_zero(y),
    ]
}

/// A break mark centred at pixel `at` on an axis line (`on_y`: the vertical axis): a gap
/// in the line between two short slanted strokes.
fn draw_break<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (x, y): (i32, i32),
    on_y: bool,
) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (gap, strokes) = if on_y {
        (
            [(x - 6, y - 3), (x + 6, y + 3)],
            [[(x - 6, y), (x + 6, y - 6)], [(x - 6, y + 6), (x + 6, y)]],
        )
    } else {
        (
            [(x - 3, y - 6), (x + 3, y + 6)],
            [[(x - 6, y + 6), (x, y - 6)], [(x, y + 6), (x + 6, y - 6)]],
        )
    };
    area.draw(&Rectangle::new(gap, WHITE.filled()))?;
    for s in strokes {
        area.draw(&PathElement::new(s.to_vec(), BLACK.stroke_width(1)))?;
    }
    Ok(())
}

/// A tick label with at most 3 significant digits.
fn format_sig(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    let a = x.abs();
    if !(1e-3..1e5).contains(&a) {
        return format!("{x:.1e}");
    }
    let s = format!("{x:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.').to_string();
    if s.is_empty() || s == "-" {
        "0".into()
    } else {
        s
    }
}

/// The chart of one panel: linear axes in x (log10 x when the panel is log in x) and y.
type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The points `pts` (already in chart coordinates) of series `s`: a line, or markers of its
/// shape, joined by a thin line when `s.joined`.
fn draw_points<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    s: &Series,
    pts: &[(f64, f64)],
    color: RGBAColor,
) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    if !s.markers {
        chart.draw_series(LineSeries::new(pts.to_vec(), color.stroke_width(2)))?;
    } else {
        if s.joined {
            chart.draw_series(LineSeries::new(pts.to_vec(), color.stroke_width(1)))?;
        }
        let st = color.filled();
        match s.shape {
            Marker::Circle => {
                chart.draw_series(pts.iter().map(|&q| Circle::new(q, 4, st)))?;
            }
            Marker::Square => {
                chart.draw_series(
                    pts.iter()
                        .map(|&q| EmptyElement::at(q) + Rectangle::new([(-3, -3), (3, 3)], st)),
                )?;
            }
            Marker::Triangle => {
                chart.draw_series(pts.iter().map(|&q| TriangleMarker::new(q, 5, st)))?;
            }
            Marker::Diamond => {
                chart.draw_series(pts.iter().map(|&q| {
                    EmptyElement::at(q) + Polygon::new(vec![(0, -5), (4, 0), (0, 5), (-4, 0)], st)
                }))?;
            }
            Marker::Cross => {
                let cs = color.stroke_width(2);
                chart.draw_series(pts.iter().map(|&q| Cross::new(q, 4, cs)))?;
            }
            Marker::CircleOpen => {
                let cs = color.stroke_width(2);
                chart.draw_series(pts.iter().map(|&q| Circle::new(q, 4, cs)))?;
            }
            Marker::SquareOpen => {
                let cs = color.stroke_width(2);
                chart.draw_series(
                    pts.iter()
                        .map(|&q| EmptyElement::at(q) + Rectangle::new([(-3, -3), (3, 3)], cs)),
                )?;
            }
            Marker::TriangleOpen => {
                let cs = color.stroke_width(2);
                chart.draw_series(pts.iter().map(|&q| TriangleMarker::new(q, 5, cs)))?;
            }
        }
    }
    Ok(())
}

/// The vertical error bars `err` of series `s`, x through `tx`.
fn draw_error_bars<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    s: &Series,
    err: &[f64],
    tx: &dyn Fn(f64) -> f64,
    color: RGBAColor,
) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    chart.draw_series(
        s.points
            .iter()
            .zip(err)
            .filter(|(q, _)| q.1.is_finite())
            .map(|(q, e)| {
                ErrorBar::new_vertical(tx(q.0), q.1 - e, q.1, q.1 + e, color.stroke_width(1), 6)
            }),
    )?;
    Ok(())
}
