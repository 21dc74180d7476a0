//! A slice of the pack on a ratatui Canvas: the grains cut by a horizontal plane as
//! circles, the bonds between grains near the plane as segments. With pinned scenarios
//! their bonds are overlaid as dim glyphs where the current picture leaves the cell blank
//! (one pin: dots; several: each pin's mark, so that each reads without colour), and a
//! key line says which glyph is which.

use crate::tui::format::{fit, sig};
use crate::tui::pictures::{header, unavailable};
use crate::tui::state::app::App;
use crate::tui::theme::Theme;
use crate::tui::worker::compute::Slice;
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Color;
use ratatui::symbols::Marker;
use ratatui::text::Line;
use ratatui::widgets::Paragraph;
use ratatui::widgets::canvas::{Canvas, Circle, Line as CLine};

pub use crate::tui::state::compare::{PINNED_BOND, differing_bonds, pinned_slices};

/// Draw the slice.
pub fn draw(app: &App, frame: &mut Frame, head: Rect, body: Rect, th: Theme) {
    let Some((s, level, fresh)) = app.picture_data(|p| p.slice.as_ref()) else {
        header(frame, head, th, "slice of the pack".into(), None);
        return unavailable(frame, body, th, "pack slice not available from the engine");
    };
    let pinned = pinned_slices(app);
    let body = if pinned.is_empty() {
        body
    } else {
        key_line(frame, body, s.bonds.len(), &pinned, th)
    };
    // Terminal cells are about twice as tall as wide: a strip of the cell's full width and
    // of height L·(2 rows / cols) keeps circles round.
    let cell = s.cell.max(1e-9);
    let aspect = (2.0 * f64::from(body.height) / f64::from(body.width.max(1))).min(1.0);
    let (y0, y1) = (0.5 * cell * (1.0 - aspect), 0.5 * cell * (1.0 + aspect));
    header(
        frame,
        head,
        th,
        format!(
            "○ {} grains cut by z = {} R, ─ {} bonds; y {}–{} of {} R",
            s.grains.len(),
            sig(s.z),
            s.bonds.len(),
            sig(y0),
            sig(y1),
            sig(cell)
        ),
        Some((level, fresh)),
    );
    let (grain_c, bond_c) = if th.colour {
        (Color::Gray, Color::Yellow)
    } else {
        (Color::Reset, Color::Reset)
    };
    let canvas = Canvas::default()
        .marker(Marker::Braille)
        .x_bounds([0.0, cell])
        .y_bounds([y0, y1])
        .paint(|ctx| {
            for g in &s.grains {
                ctx.draw(&Circle::new(g[0], g[1], g[2], grain_c));
            }
            ctx.layer();
            for b in &s.bonds {
                ctx.draw(&CLine::new(b[0], b[1], b[2], b[3], bond_c));
            }
        });
    frame.render_widget(canvas, body);
    for (_, glyph, p) in &pinned {
        // A bond both scenarios have is drawn once, as the current one; the first pin's
        // glyphs go down first and keep their cells.
        overlay(
            frame,
            body,
            ([0.0, cell], [y0, y1]),
            &differing_bonds(s, p),
            (glyph, th),
        );
    }
}

/// The key to the glyphs on the first line of `body` (`n` bonds now, each pin's glyph
/// and bond count); returns the rest of `body`.
fn key_line(
    frame: &mut Frame,
    body: Rect,
    n: usize,
    pinned: &[(usize, &str, &Slice)],
    th: Theme,
) -> Rect {
    let [key, rest] = Layout::vertical([Constraint::Length(1), Constraint::Min(1)]).areas(body);
    let text = match pinned {
        [(_, g, p)] => format!(
            "key: ⠉⠒ bonds now ({n}), {g}{g} pinned bonds ({}, dim) where they differ",
            p.bonds.len()
        ),
        _ => {
            let each: Vec<String> = pinned
                .iter()
                .map(|(_, g, p)| format!("{g}{g} ({})", p.bonds.len()))
                .collect();
            format!(
                "key: ⠉⠒ bonds now ({n}), pinned bonds where they differ {}",
                each.join(" ")
            )
        }
    };
    let line = Line::styled(fit(&text, key.width as usize), th.dim());
    frame.render_widget(Paragraph::new(line), key);
    rest
}

/// Dots along `bonds` (segments in the canvas's coordinates `bounds`) in the cells of
/// `area` that the canvas left blank: where a current bond or grain is drawn it stays.
fn overlay(
    frame: &mut Frame,
    area: Rect,
    (xb, yb): ([f64; 2], [f64; 2]),
    bonds: &[[f64; 4]],
    (glyph, th): (&str, Theme),
) {
    let (w, h) = (f64::from(area.width), f64::from(area.height));
    // The canvas's own mapping onto its grid of 2×4 braille dots per cell.
    let at = |x: f64, y: f64| -> Option<(u16, u16)> {
        let fx = (x - xb[0]) / (xb[1] - xb[0]);
        let fy = (yb[1] - y) / (yb[1] - yb[0]);
        if !(0.0..=1.0).contains(&fx) || !(0.0..=1.0).contains(&fy) {
            return None;
        }
        let col = (fx * (2.0 * w - 1.0)) as u16 / 2;
        let row = (fy * (4.0 * h - 1.0)) as u16 / 4;
        Some((area.x + col, area.y + row))
    };
    let buf = frame.buffer_mut();
    for b in bonds {
        let cells =
            (b[2] - b[0]).abs() / (xb[1] - xb[0]) * w + (b[3] - b[1]).abs() / (yb[1] - yb[0]) * h;
        let n = (2.0 * cells).ceil().max(1.0) as usize;
        for i in 0..=n {
            let t = i as f64 / n as f64;
            let Some(pos) = at(b[0] + t * (b[2] - b[0]), b[1] + t * (b[3] - b[1])) else {
                continue;
            };
            if let Some(c) = buf.cell_mut(pos)
                && c.symbol() == " "
            {
                c.set_symbol(glyph).set_style(th.dim());
            }
        }
    }
}
