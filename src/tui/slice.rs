//! A slice of the pack on a ratatui Canvas: the grains cut by a horizontal plane as
//! circles, the bonds between grains near the plane as segments.

use super::app::App;
use super::charts::{header, unavailable};
use super::format::sig;
use super::view::Theme;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::Color;
use ratatui::symbols::Marker;
use ratatui::widgets::canvas::{Canvas, Circle, Line as CLine};

/// Draw the slice.
pub fn draw(app: &App, frame: &mut Frame, head: Rect, body: Rect, th: Theme) {
    let Some((s, level, fresh)) = app.picture_data(|p| p.slice.as_ref()) else {
        header(frame, head, th, "slice of the pack".into(), None);
        return unavailable(frame, body, th, "pack slice not available from the engine");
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
    let area = body;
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
    frame.render_widget(canvas, area);
}
