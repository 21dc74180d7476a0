//! Axes that leave zero out say so: on screen a break glyph on the axis line beside the
//! corner, in the exported SVG a break mark (a gap between two strokes); an axis from zero
//! and a log axis carry none.

use crate::tui_compare::fill;
use crate::tui_support::*;
use cempack::figures::plot::{Figure, Panel, Series, svg_text};
use cempack::tui::pictures::AXIS_BREAK;
use cempack::tui::state::app::{App, Picture};
use cempack::tui::update::resubmit;

fn filled() -> App {
    let mut app = app_in(std::path::Path::new("presets"));
    resubmit(&mut app);
    fill(&mut app, 1.0);
    app
}

/// The glyphs just above and just right of the chart's corner `└` on screen `s`.
fn beside_corner(s: &str) -> (String, String) {
    let rows: Vec<Vec<char>> = s.lines().map(|l| l.chars().collect()).collect();
    let (r, c) = rows
        .iter()
        .enumerate()
        .find_map(|(r, l)| l.iter().position(|&ch| ch == '└').map(|c| (r, c)))
        .unwrap_or_else(|| panic!("a chart corner in\n{s}"));
    (rows[r - 1][c].to_string(), rows[r][c + 1].to_string())
}

#[test]
fn z_of_h_marks_its_y_axis_which_starts_near_the_contact_coordination() {
    let mut app = filled();
    app.view.picture = Picture::ZofH;
    let s = render(&app, 80, 24);
    let (above, right) = beside_corner(&s);
    assert_eq!(above, AXIS_BREAK, "{s}");
    // h runs from 0: no break on x.
    assert_eq!(right, "─", "{s}");
}

#[test]
fn the_curve_marks_its_linear_x_axis_from_the_first_point_and_not_its_y_axis() {
    let mut app = filled();
    app.view.picture = Picture::Curve;
    let s = render(&app, 80, 24);
    let (above, right) = beside_corner(&s);
    assert_eq!(right, AXIS_BREAK, "S from 0.005: {s}");
    assert_eq!(above, "│", "K, G from 0: {s}");
}

#[test]
fn the_collapse_picture_starts_both_axes_at_zero() {
    let mut app = filled();
    app.view.picture = Picture::Collapse;
    let s = render(&app, 80, 24);
    assert!(!s.contains(AXIS_BREAK), "{s}");
}

/// The SVG of one panel through points `pts`, `zero`: both axes from zero.
fn svg(pts: Vec<(f64, f64)>, zero: bool, log_x: bool) -> String {
    let p = Panel {
        title: "t".into(),
        series: vec![Series::markers("s", pts)],
        y_zero: zero,
        x_zero: zero,
        log_x,
        mark_breaks: [true, true],
        ..Panel::default()
    };
    let fig = Figure {
        id: "t".into(),
        panels: vec![p],
        ..Figure::default()
    };
    svg_text(&fig).unwrap()
}

/// The break marks' gaps in an SVG: white rectangles 12 × 6 (or 6 × 12) pixels.
fn gaps(svg: &str) -> usize {
    svg.lines()
        .filter(|l| l.contains("<rect") && l.contains("#FFFFFF"))
        .filter(|l| {
            (l.contains("width=\"12\"") && l.contains("height=\"6\""))
                || (l.contains("width=\"6\"") && l.contains("height=\"12\""))
        })
        .count()
}

#[test]
fn an_exported_axis_that_leaves_zero_out_carries_a_break_mark() {
    let pts = vec![(1.0, 5.0), (2.0, 6.0)];
    assert_eq!(gaps(&svg(pts.clone(), true, false)), 0);
    assert_eq!(gaps(&svg(pts.clone(), false, false)), 2);
    // A log x axis has no zero to reach: only y is marked.
    assert_eq!(gaps(&svg(pts, false, true)), 1);
}

#[test]
fn the_exported_curve_marks_its_x_axis_when_it_leaves_zero_out() {
    let mut app = filled();
    app.view.picture = Picture::Curve;
    let fig = |app: &App| {
        let j = cempack::tui::update::export::job(app, std::path::Path::new("out"));
        svg_text(j.figure.as_ref().unwrap()).unwrap()
    };
    // S from 0.005: the padded axis reaches zero, no break.
    assert_eq!(gaps(&fig(&app)), 0);
    for (i, p) in app
        .results
        .curve
        .as_mut()
        .unwrap()
        .points
        .iter_mut()
        .flatten()
        .enumerate()
    {
        p.network.saturation = 0.5 + 0.01 * i as f64;
    }
    assert_eq!(gaps(&fig(&app)), 1, "x from S = 0.5, y from 0");
}
