//! A slice of the pack on a ratatui Canvas: the grains cut by a horizontal plane as
//! circles, the bonds between grains near the plane as segments.

use super::app::App;
use super::charts::{header, unavailable};
use super::view::Theme;
use ratatui::Frame;
use ratatui::layout::{Constraint, Rect};
use ratatui::style::Color;
use ratatui::symbols::Marker;
use ratatui::widgets::canvas::{Canvas, Circle, Line as CLine};

/// Draw the slice (square in cell units; terminal cells are about twice as tall as wide,
/// so the canvas is twice as many columns as rows).
pub fn draw(app: &App, frame: &mut Frame, head: Rect, body: Rect, th: Theme) {
    let Some((s, level, fresh)) = app.picture_data(|p| p.slice.as_ref()) else {
        header(frame, head, th, "slice of the pack".into(), None);
        return unavailable(frame, body, th, "pack slice not available from the engine");
    };
    header(
        frame,
        head,
        th,
        format!(
            "slice z = {:.1} R of the {:.1} R cell: {} grains cut, {} bonds",
            s.z,
            s.cell,
            s.grains.len(),
            s.bonds.len()
        ),
        Some((level, fresh)),
    );
    let w = (body.height * 2).min(body.width);
    let area = body.centered_horizontally(Constraint::Length(w));
    let (grain_c, bond_c) = if th.colour {
        (Color::Gray, Color::Yellow)
    } else {
        (Color::Reset, Color::Reset)
    };
    let cell = s.cell.max(1e-9);
    let canvas = Canvas::default()
        .marker(Marker::Braille)
        .x_bounds([0.0, cell])
        .y_bounds([0.0, cell])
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
