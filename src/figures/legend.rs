//! Layout of a figure in pixels (panel grid, legend rows, wrapped caption) and the drawing of
//! its legend and caption below the panels, outside every plot area.

use super::plot::{Figure, Marker, color_of, draw_marker};
use plotters::coord::Shift;
use plotters::prelude::*;

/// One legend line: a colour swatch (line and/or marker) and its text. `color: None` draws
/// black (used for "marker = family" entries).
#[derive(Clone, Debug, Default)]
pub struct LegendEntry {
    pub label: String,
    pub color: Option<usize>,
    pub shape: Option<Marker>,
    pub line: bool,
}

/// Width and height of one panel, px.
pub const PANEL_W: u32 = 560;
pub const PANEL_H: u32 = 440;
const LEGEND_COL_W: u32 = 200;
const LEGEND_ROW_H: u32 = 18;
const CAPTION_LINE_H: u32 = 17;
/// Caption characters per px of width (DejaVu Sans 13 px averages about 7 px a character).
const CAPTION_PX_PER_CHAR: u32 = 7;

impl Figure {
    pub(super) fn grid(&self) -> (u32, u32) {
        let n = self.panels.len().max(1) as u32;
        let cols = if self.cols == 0 { n } else { self.cols as u32 };
        (cols, n.div_ceil(cols))
    }

    /// The legend entries to draw (explicit or from the labelled series, first style wins).
    pub fn legend_entries(&self) -> Vec<LegendEntry> {
        if !self.legend.is_empty() {
            return self.legend.clone();
        }
        let mut v: Vec<LegendEntry> = Vec::new();
        for p in &self.panels {
            for (k, s) in p.series.iter().enumerate() {
                if s.label.is_empty() || v.iter().any(|e| e.label == s.label) {
                    continue;
                }
                v.push(LegendEntry {
                    label: s.label.clone(),
                    color: Some(s.color.unwrap_or(k)),
                    shape: s.markers.then_some(s.shape),
                    line: !s.markers || s.joined,
                });
            }
        }
        v
    }

    pub(super) fn caption_lines(&self, width: u32) -> Vec<String> {
        let per = (width.saturating_sub(20) / CAPTION_PX_PER_CHAR).max(20) as usize;
        let mut lines = Vec::new();
        let mut cur = String::new();
        for w in self.caption.split_whitespace() {
            if !cur.is_empty() && cur.chars().count() + 1 + w.chars().count() > per {
                lines.push(std::mem::take(&mut cur));
            }
            if !cur.is_empty() {
                cur.push(' ');
            }
            cur.push_str(w);
        }
        if !cur.is_empty() {
            lines.push(cur);
        }
        lines
    }

    /// Pixel layout: (width, panels height, legend height, caption height).
    pub fn layout(&self) -> (u32, u32, u32, u32) {
        let (cols, rows) = self.grid();
        let w = PANEL_W * cols;
        let per_row = (w / LEGEND_COL_W).max(1) as usize;
        let n = self.legend_entries().len();
        let legend_h = if n == 0 {
            0
        } else {
            n.div_ceil(per_row) as u32 * LEGEND_ROW_H + 8
        };
        let cap_h = self.caption_lines(w).len().max(1) as u32 * CAPTION_LINE_H + 10;
        (w, PANEL_H * rows, legend_h, cap_h)
    }
}

/// The caption lines in the bottom strip of the figure (`w`: figure width, px).
pub(super) fn draw_caption<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    fig: &Figure,
    w: u32,
) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let font = TextStyle::from(("sans-serif", 13).into_font()).color(&BLACK);
    for (i, line) in fig.caption_lines(w).iter().enumerate() {
        let y = 4 + i as i32 * CAPTION_LINE_H as i32;
        area.draw_text(line, &font, (10, y))?;
    }
    Ok(())
}

/// The legend entries in rows of `LEGEND_COL_W`-wide columns (`w`: figure width, px).
pub(super) fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    fig: &Figure,
    w: u32,
) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let per_row = (w / LEGEND_COL_W).max(1) as usize;
    let font = TextStyle::from(("sans-serif", 12).into_font()).color(&BLACK);
    for (i, en) in fig.legend_entries().iter().enumerate() {
        let x = 10 + (i % per_row) as i32 * LEGEND_COL_W as i32;
        let y = 4 + (i / per_row) as i32 * LEGEND_ROW_H as i32 + LEGEND_ROW_H as i32 / 2;
        let c = color_of(en.color);
        if en.line {
            area.draw(&PathElement::new(
                vec![(x, y), (x + 22, y)],
                c.stroke_width(2),
            ))?;
        }
        if let Some(m) = en.shape {
            draw_marker(area, m, (x + 11, y), c)?;
        }
        area.draw_text(&en.label, &font, (x + 28, y - 7))?;
    }
    Ok(())
}
