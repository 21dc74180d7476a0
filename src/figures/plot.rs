//! Drawing of one figure (one or more panels of x–y series) to SVG and PNG with plotters.
//! PNG text uses the bundled DejaVu Sans (assets/fonts), so no system font is needed.
//! The pixel layout, the legend and the caption are in [`super::legend`].

use crate::error::{Error, Result};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::Once;

pub use super::legend::{LegendEntry, PANEL_H, PANEL_W};
use super::legend::{draw_caption, draw_legend};

mod panel;
pub(super) use panel::draw_marker;
use panel::draw_panel;

static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The font is bundled and valid; a failure would only lose text in the PNG.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// Marker shape of a series drawn with markers (the family of a point in the moduli
/// figures: colour says the pack, shape the cementation series).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Marker {
    #[default]
    Circle,
    Square,
    Triangle,
    Diamond,
    Cross,
    /// Outlined versions of the first three.
    CircleOpen,
    SquareOpen,
    TriangleOpen,
}

impl Marker {
    /// The k-th shape, cycling over the eight.
    pub fn nth(k: usize) -> Marker {
        [
            Marker::Circle,
            Marker::Square,
            Marker::Triangle,
            Marker::Diamond,
            Marker::Cross,
            Marker::CircleOpen,
            Marker::SquareOpen,
            Marker::TriangleOpen,
        ][k % 8]
    }
}

/// First palette index of the continuous colour scale: `SCALE + k` for k in 0..=100 is the
/// point k/100 of a viridis-like scale (dark blue → green → yellow), for colour-coded values.
pub const SCALE: usize = 100;

/// The palette index of the value `t` ∈ [0, 1] on the continuous scale.
pub fn scale_index(t: f64) -> usize {
    SCALE + (100.0 * t.clamp(0.0, 1.0)).round() as usize
}

fn scale_rgb(t: f64) -> (u8, u8, u8) {
    // Five stops of viridis, linearly interpolated.
    const STOPS: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let x = t.clamp(0.0, 1.0) * 4.0;
    let k = (x.floor() as usize).min(3);
    let f = x - k as f64;
    let (a, b) = (STOPS[k], STOPS[k + 1]);
    let mix = |p: f64, q: f64| (p + (q - p) * f).round() as u8;
    (mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// One curve: points (x, y), optional symmetric error bars (same unit as y).
#[derive(Clone, Debug, Default)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    /// Standard deviation of each y (error bars), if several samples were averaged.
    pub err: Option<Vec<f64>>,
    /// Draw markers (no line unless `joined`): the slab model and scattered data.
    pub markers: bool,
    /// With `markers`: also join the points by a thin line (a one-parameter family).
    pub joined: bool,
    /// Marker shape (with `markers`).
    pub shape: Marker,
    /// Palette index (default: the series' position), to pair fit lines with slab dots.
    pub color: Option<usize>,
    /// Filled rectangles `[x0, y0, x1, y1]` in data units, drawn before the points: the
    /// bars of a histogram (a count is an area over its bin, not a point on a line) or of
    /// a tornado.
    pub rects: Vec<[f64; 4]>,
    /// The scenario values of the points, written as columns of the figure's CSV: (column,
    /// one value per point, or one value for every point). A column `series` names the
    /// series in the CSV where the legend does not (single-point series).
    pub columns: Vec<(String, Vec<String>)>,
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
    /// Bars: one filled rectangle per bin `[low, high)` from zero up to its value.
    pub fn bars(label: impl Into<String>, bins: &[(f64, f64, f64)]) -> Series {
        Series {
            label: label.into(),
            rects: bins.iter().map(|&(lo, hi, v)| [lo, 0.0, hi, v]).collect(),
            ..Series::default()
        }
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
    /// The y axis reaches zero (a quantity that cannot be negative is not drawn as if its
    /// smallest value were nothing).
    pub y_zero: bool,
    /// The same for a linear x axis.
    pub x_zero: bool,
    /// One data unit is as long in x as in y (a slice of the pack: circles stay round).
    pub equal_aspect: bool,
    /// Text drawn at data coordinates (x, y), left-aligned (the names of a tornado's bars).
    pub texts: Vec<(f64, f64, String)>,
    /// No tick labels on the y axis (its positions are categories named by `texts`).
    pub hide_y_ticks: bool,
    /// Which linear axes (x, y) carry a break mark when their range leaves zero out: an
    /// axis that does not start at zero says so. Off for an axis of logarithms (log10 P
    /// plotted linearly has no zero to reach) and for the paper's figures, which span
    /// their data as the paper does.
    pub mark_breaks: [bool; 2],
}

/// A figure: an id (file stem, e.g. "fig3"), a caption naming the bond model and pack, and
/// its panels in rows of `cols` (0: all in one row). The legend is drawn below the panels,
/// outside every plot area; when `legend` is empty it lists the labelled series.
#[derive(Clone, Debug, Default)]
pub struct Figure {
    pub id: String,
    pub caption: String,
    pub panels: Vec<Panel>,
    pub cols: usize,
    pub legend: Vec<LegendEntry>,
}

/// Write `DIR/<id>.svg`, `DIR/<id>.png` and the plotted data as `DIR/<id>.csv` (after the
/// comment block `comments`); returns the three paths. The SVG and the PNG carry the same
/// block in their metadata ([`svg_text_with`], [`png_bytes`]).
pub fn render(fig: &Figure, dir: &Path, comments: &str) -> Result<Vec<PathBuf>> {
    let svg = dir.join(format!("{}.svg", fig.id));
    let png = dir.join(format!("{}.png", fig.id));
    let csv = dir.join(format!("{}.csv", fig.id));
    let text = svg_text_with(fig, comments)?;
    crate::atomic::write(&svg, text.as_bytes())?;
    let bytes = png_bytes(fig, comments).map_err(|e| Error::io(png.display(), e))?;
    crate::atomic::write(&png, &bytes)?;
    let text = format!("{comments}{}", super::csv::data_csv(fig)?);
    crate::atomic::write(&csv, text.as_bytes())?;
    Ok(vec![svg, png, csv])
}

/// `fig` as SVG text with its title and caption as the SVG's `<title>` (what a viewer
/// names the file by).
pub fn svg_text(fig: &Figure) -> Result<String> {
    svg_text_with(fig, "")
}

/// `fig` as SVG text whose `<title>` names the figure (its panels' titles and the
/// caption) and whose `<desc>` holds `comments` (the provenance block: `# key: value`
/// lines), so that the file says where it comes from after it is separated from its CSV.
pub fn svg_text_with(fig: &Figure, comments: &str) -> Result<String> {
    register_font();
    let (w, ph, lh, ch) = fig.layout();
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (w, ph + lh + ch)).into_drawing_area();
        draw(root, fig).map_err(|e| Error::Numerical(format!("cannot draw the figure: {e}")))?;
    }
    Ok(with_metadata(&out, &title_of(fig), comments))
}

/// What the file's metadata names the figure: its panels' titles and the caption.
pub fn title_of(fig: &Figure) -> String {
    let titles: Vec<&str> = fig
        .panels
        .iter()
        .map(|p| p.title.as_str())
        .filter(|t| !t.is_empty())
        .collect();
    match (titles.is_empty(), fig.caption.is_empty()) {
        (false, false) => format!("{}: {}", titles.join("; "), fig.caption),
        (false, true) => titles.join("; "),
        _ => fig.caption.clone(),
    }
}

/// `svg` with `<title>` and `<desc>` (when `desc` is not empty) as the first children of
/// its `<svg>` element, text escaped for XML.
pub fn with_metadata(svg: &str, title: &str, desc: &str) -> String {
    let Some(open) = svg.find("<svg") else {
        return svg.to_string();
    };
    let Some(end) = svg[open..].find('>').map(|i| open + i + 1) else {
        return svg.to_string();
    };
    let mut meta = format!("\n<title>{}</title>", xml_escape(title));
    if !desc.is_empty() {
        meta.push_str(&format!("\n<desc>{}</desc>", xml_escape(desc.trim_end())));
    }
    format!("{}{meta}{}", &svg[..end], &svg[end..])
}

/// `s` with the five XML special characters escaped.
pub fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
        .replace('\'', "&apos;")
}

/// `fig` as PNG bytes with text chunks: `Title` (as [`title_of`]) and one chunk per line
/// of `comments` (`# key: value` → keyword `key`, the value as text; `tEXt` when the text
/// is ASCII, else the UTF-8 `iTXt`).
pub fn png_bytes(fig: &Figure, comments: &str) -> std::result::Result<Vec<u8>, String> {
    register_font();
    let (w, ph, lh, ch) = fig.layout();
    let h = ph + lh + ch;
    let mut rgb = vec![0u8; (w * h * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
        draw(root, fig)?;
    }
    let mut out = Vec::new();
    let mut enc = png::Encoder::new(&mut out, w, h);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    let mut chunks = vec![("Title".to_string(), title_of(fig))];
    for (k, v) in crate::provenance::parse_comment_block(&comments.lines().collect::<Vec<_>>()) {
        chunks.push((k.to_string(), v.to_string()));
    }
    for (k, v) in chunks {
        let r = if v.is_ascii() {
            enc.add_text_chunk(k, v)
        } else {
            enc.add_itxt_chunk(k, v)
        };
        r.map_err(|e| e.to_string())?;
    }
    let mut wr = enc.write_header().map_err(|e| e.to_string())?;
    wr.write_image_data(&rgb).map_err(|e| e.to_string())?;
    wr.finish().map_err(|e| e.to_string())?;
    Ok(out)
}

/// Write `fig` as SVG only, at `path` (with its `<title>`).
pub fn render_svg(fig: &Figure, path: &Path) -> Result<()> {
    let text = svg_text(fig)?;
    crate::atomic::write(path, text.as_bytes())
}

/// Ten well-separated colours (matplotlib's "tab10"), cycled.
const PALETTE: [(u8, u8, u8); 10] = [
    (31, 119, 180),
    (255, 127, 14),
    (44, 160, 44),
    (214, 39, 40),
    (148, 103, 189),
    (140, 86, 75),
    (227, 119, 194),
    (127, 127, 127),
    (188, 189, 34),
    (23, 190, 207),
];

pub(super) fn color_of(k: Option<usize>) -> RGBAColor {
    match k {
        Some(k) if k >= SCALE => {
            let (r, g, b) = scale_rgb((k - SCALE) as f64 / 100.0);
            RGBColor(r, g, b).to_rgba()
        }
        Some(k) => {
            let (r, g, b) = PALETTE[k % PALETTE.len()];
            RGBColor(r, g, b).to_rgba()
        }
        None => BLACK.to_rgba(),
    }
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
    let (w, ph, lh, _) = fig.layout();
    let (top, rest) = root.split_vertically(ph);
    let (legend, bottom) = rest.split_vertically(lh);
    draw_caption(&bottom, fig, w).map_err(e)?;
    draw_legend(&legend, fig, w).map_err(e)?;
    let (cols, rows) = fig.grid();
    let areas = top.split_evenly((rows as usize, cols as usize));
    for (panel, area) in fig.panels.iter().zip(areas) {
        draw_panel(&area, panel).map_err(e)?;
    }
    root.present().map_err(e)?;
    Ok(())
}
