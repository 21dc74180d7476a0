//! Drawing of one figure (one or more panels of x–y series) to SVG and PNG with plotters.
//! PNG text uses the bundled DejaVu Sans (assets/fonts), so no system font is needed.

use crate::error::{Error, Result};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::Once;

static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The font is bundled and valid; a failure would only lose text in the PNG.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// One curve: points (x, y), optional symmetric error bars (same unit as y).
#[derive(Clone, Debug, Default)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    /// Standard deviation of each y (error bars), if several samples were averaged.
    pub err: Option<Vec<f64>>,
    /// Draw markers only (no line): used for the slab model and for scattered data.
    pub markers: bool,
    /// Palette index (default: the series' position), to pair fit lines with slab dots.
    pub color: Option<usize>,
}

impl Series {
    /// A line through `points`.
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>) -> Series {
        Series {
            label: label.into(),
            points,
            ..Series::default()
        }
    }
    /// The same series drawn in palette colour `k`.
    pub fn colored(mut self, k: usize) -> Series {
        self.color = Some(k);
        self
    }
    /// Markers at `points`.
    pub fn markers(label: impl Into<String>, points: Vec<(f64, f64)>) -> Series {
        Series {
            label: label.into(),
            points,
            markers: true,
            ..Series::default()
        }
    }
}

/// One panel: axes and series.
#[derive(Clone, Debug, Default)]
pub struct Panel {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    /// Logarithmic x axis (x > 0 values only).
    pub log_x: bool,
}

/// A figure: an id (file stem, e.g. "fig3"), a caption naming the bond model and pack, and
/// its panels side by side.
#[derive(Clone, Debug, Default)]
pub struct Figure {
    pub id: String,
    pub caption: String,
    pub panels: Vec<Panel>,
}

const PANEL_W: u32 = 560;
const PANEL_H: u32 = 440;

/// Write `DIR/<id>.svg` and `DIR/<id>.png`; returns both paths.
pub fn render(fig: &Figure, dir: &Path) -> Result<Vec<PathBuf>> {
    register_font();
    let w = PANEL_W * fig.panels.len().max(1) as u32;
    let h = PANEL_H + 30;
    let svg = dir.join(format!("{}.svg", fig.id));
    let png = dir.join(format!("{}.png", fig.id));
    {
        let root = SVGBackend::new(&svg, (w, h)).into_drawing_area();
        draw(root, fig).map_err(|e| Error::io(svg.display(), e))?;
    }
    {
        let root = BitMapBackend::new(&png, (w, h)).into_drawing_area();
        draw(root, fig).map_err(|e| Error::io(png.display(), e))?;
    }
    Ok(vec![svg, png])
}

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

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    fig: &Figure,
) -> std::result::Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| x.to_string();
    root.fill(&WHITE).map_err(e)?;
    let (top, bottom) = root.split_vertically(PANEL_H);
    bottom
        .draw_text(
            &fig.caption,
            &TextStyle::from(("sans-serif", 13).into_font()).color(&BLACK),
            (10, 8),
        )
        .map_err(e)?;
    let areas = top.split_evenly((1, fig.panels.len().max(1)));
    for (panel, area) in fig.panels.iter().zip(areas) {
        draw_panel(&area, panel).map_err(e)?;
    }
    root.present().map_err(e)?;
    Ok(())
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    p: &Panel,
) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let tx = |x: f64| if p.log_x { x.log10() } else { x };
    let all = || p.series.iter().flat_map(|s| s.points.iter());
    let (x0, x1) = bounds(all().filter(|q| !p.log_x || q.0 > 0.0).map(|q| tx(q.0)));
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
    let (y0, y1) = bounds(ys);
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
    chart
        .configure_mesh()
        .x_desc(&p.x_label)
        .y_desc(&p.y_label)
        .x_label_formatter(&fmt_x)
        .y_label_formatter(&|v| format_sig(*v))
        .light_line_style(WHITE.mix(0.0))
        .draw()?;
    for (k, s) in p.series.iter().enumerate() {
        let color = Palette99::pick(s.color.unwrap_or(k)).to_rgba();
        let pts: Vec<(f64, f64)> = s
            .points
            .iter()
            .filter(|q| q.1.is_finite() && (!p.log_x || q.0 > 0.0))
            .map(|q| (tx(q.0), q.1))
            .collect();
        let anno = if s.markers {
            chart.draw_series(pts.iter().map(|&q| Circle::new(q, 3, color.filled())))?
        } else {
            chart.draw_series(LineSeries::new(pts.clone(), color.stroke_width(2)))?
        };
        if !s.label.is_empty() {
            anno.label(&s.label).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(2))
            });
        }
        if let Some(err) = &s.err {
            chart.draw_series(
                s.points
                    .iter()
                    .zip(err)
                    .filter(|(q, _)| q.1.is_finite())
                    .map(|(q, e)| {
                        ErrorBar::new_vertical(
                            tx(q.0),
                            q.1 - e,
                            q.1,
                            q.1 + e,
                            color.stroke_width(1),
                            6,
                        )
                    }),
            )?;
        }
    }
    if p.series.iter().any(|s| !s.label.is_empty()) {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 12))
            .position(SeriesLabelPosition::UpperRight)
            .draw()?;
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
