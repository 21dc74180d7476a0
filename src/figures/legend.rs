//! Layout of a figure in pixels (panel grid, legend rows, wrapped caption) and the drawing of
//! its legend and caption below the panels, outside every plot area.

use super::plot::{Figure, Marker, color_of, draw_marker};
use plotters::coord::Shift;
use plotters::prelude::*;

/// One legend line: a colour swatch (line and/or marker) and its text. `color: None` draws
/// black (used for "marker = family" entries). An entry with no colour, no marker and no
/// line is a heading: it starts a new legend row and prints its text only.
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
const LEGEND_COL_W: u32 = 186;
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
    /// A figure of several panels whose legend has no heading gets one saying that the
    /// legend holds for every panel.
    pub fn legend_entries(&self) -> Vec<LegendEntry> {
        let mut v: Vec<LegendEntry> = if !self.legend.is_empty() {
            self.drawn_entries()
        } else {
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
        };
        if self.panels.len() > 1 && !v.is_empty() && !v.iter().any(LegendEntry::is_heading) {
            v.insert(0, LegendEntry::heading("all panels:"));
        }
        v
    }

    /// The explicit legend without the entries no drawn series matches (a colour, a
    /// marker shape or both that no series with points has), and without the headings
    /// left with nothing under them: a legend names only what the panels show.
    fn drawn_entries(&self) -> Vec<LegendEntry> {
        let drawn = |e: &LegendEntry| {
            self.panels.iter().any(|p| {
                p.series.iter().enumerate().any(|(k, s)| {
                    (!s.points.is_empty() || !s.rects.is_empty())
                        && e.color.is_none_or(|c| s.color.unwrap_or(k) == c)
                        && e.shape.is_none_or(|m| s.markers && s.shape == m)
                })
            })
        };
        let kept: Vec<&LegendEntry> = self
            .legend
            .iter()
            .filter(|e| e.is_heading() || drawn(e))
            .collect();
        kept.iter()
            .enumerate()
            .filter(|(i, e)| !e.is_heading() || kept.get(i + 1).is_some_and(|n| !n.is_heading()))
            .map(|(_, e)| (*e).clone())
            .collect()
    }

    /// Legend cells (entry, column, row): rows of `LEGEND_COL_W`-wide columns across the
    /// figure width `w`; a heading starts a new row, and so does the first black (marker)
    /// entry after coloured ones, so that colours and markers read as separate keys.
    pub(super) fn legend_cells(&self, w: u32) -> Vec<(LegendEntry, usize, usize)> {
        let per_row = (w / LEGEND_COL_W).max(1) as usize;
        let (mut col, mut row) = (0usize, 0usize);
        let mut out = Vec::new();
        let mut prev_coloured = false;
        for e in self.legend_entries() {
            let new_group = e.is_heading() || (prev_coloured && e.color.is_none());
            if (new_group && col > 0) || col == per_row {
                col = 0;
                row += 1;
            }
            prev_coloured = e.color.is_some();
            out.push((e, col, row));
            col += 1;
        }
        out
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
        let cells = self.legend_cells(w);
        let legend_h = match cells.last() {
            None => 0,
            Some(&(_, _, row)) => (row as u32 + 1) * LEGEND_ROW_H + 8,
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

/// The legend cells of [`Figure::legend_cells`] (`w`: figure width, px).
pub(super) fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    fig: &Figure,
    w: u32,
) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let font = TextStyle::from(("sans-serif", 12).into_font()).color(&BLACK);
    for (en, col, row) in fig.legend_cells(w) {
        let x = 10 + col as i32 * LEGEND_COL_W as i32;
        let y = 4 + row as i32 * LEGEND_ROW_H as i32 + LEGEND_ROW_H as i32 / 2;
        if en.is_heading() {
            area.draw_text(&en.label, &font, (x, y - 7))?;
            continue;
        }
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

impl LegendEntry {
    /// A heading: text only, on a new legend row.
    pub fn heading(label: impl Into<String>) -> LegendEntry {
        LegendEntry {
            label: label.into(),
            ..LegendEntry::default()
        }
    }
    /// True for a heading (no colour, marker or line).
    pub fn is_heading(&self) -> bool {
        self.color.is_none() && self.shape.is_none() && !self.line
    }
}
