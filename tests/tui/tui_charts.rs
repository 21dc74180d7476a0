//! The pictures' axes and marks: the curve's tab and x axis follow the quantity it runs
//! along (log where it spans decades), K and G sharing a cell get one mark and the legend
//! stays outside the plot, the picture keeps its height at 80×24, the histogram has its
//! axes and counts. Rendered on a ratatui TestBackend from synthetic outcomes.

use crate::tui_support::*;
use cempack::tui::state::app::Picture;
use cempack::tui::state::controls::Control;
use cempack::tui::update::resubmit;
use cempack::tui::worker::Reply;
use cempack::tui::worker::compute::Level;
use ratatui::crossterm::event::KeyCode;

#[test]
fn the_curve_tab_follows_the_x_quantity_and_log_axes() {
    use cempack::tui::state::curve::CurveX;
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    resubmit(&mut app);
    let n = app.results.curve.as_ref().unwrap().points.len();
    let fill_up = |app: &mut cempack::tui::state::app::App| {
        for i in 0..n {
            let mut o = outcome(Level::OneSample);
            o.report.values.bulk_pa = Some((0.5 + i as f64) * 1e8);
            o.report.values.network.saturation = 0.01 * (i + 1) as f64;
            deliver(app, Reply::CurvePoint(i, Box::new(o)));
        }
    };
    fill_up(&mut app);
    assert!(screen(&app, 80, 24).contains("K,G vs S"));
    // `a`: a/R runs along the same slider, only the axis changes (no job).
    let e = press(&mut app, KeyCode::Char('a'));
    assert!(solve_jobs(&e).is_empty(), "{e:?}");
    let scr = screen(&app, 80, 24);
    assert!(
        scr.contains("K,G vs a/R") && !scr.contains("K,G vs S"),
        "{scr}"
    );
    // Selecting and moving another slider keeps the x the user picked.
    select(&mut app, Control::CementShear);
    press(&mut app, KeyCode::Right);
    fill_up(&mut app);
    assert!(screen(&app, 80, 24).contains("K,G vs a/R"));
    // h0/d: another slider, its points solved.
    let e = press(&mut app, KeyCode::Char('a'));
    assert_eq!(app.view.curve_x, CurveX::H0);
    assert_eq!(solve_jobs(&e)[0].curve.len(), n);
    assert_eq!(app.results.curve.as_ref().unwrap().control, Control::H0);
    fill_up(&mut app);
    assert!(screen(&app, 80, 24).contains("K,G vs h0/d"));
    // Δ/R is not a bridging parameter: refused in the picture, not replaced.
    press(&mut app, KeyCode::Char('a'));
    assert!(app.results.curve.is_none());
    let scr = screen(&app, 80, 24);
    assert!(scr.contains("Δ/R is not a parameter of bridging"), "{scr}");
    // Coating has it, on a log slider.
    press(&mut app, KeyCode::Char('m'));
    assert_eq!(app.results.curve.as_ref().unwrap().control, Control::Delta);
    fill_up(&mut app);
    let scr = screen(&app, 80, 24);
    assert!(
        scr.contains("K,G vs Δ/R") && scr.contains("Δ/R (log)"),
        "{scr}"
    );
    // S spanning more than two decades: log S.
    let mut app = app_in(d.path());
    select(&mut app, Control::Alpha);
    resubmit(&mut app);
    for i in 0..n {
        let mut o = outcome(Level::OneSample);
        o.report.values.network.saturation = 3e-5 * 10f64.powf(i as f64 * 0.5);
        deliver(&mut app, Reply::CurvePoint(i, Box::new(o)));
    }
    let scr = screen(&app, 80, 24);
    assert!(scr.contains("S (log)") && scr.contains("3.00e-5"), "{scr}");
}

#[test]
fn k_and_g_sharing_a_cell_get_one_mark_and_the_legend_is_outside() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    resubmit(&mut app);
    let n = app.results.curve.as_ref().unwrap().points.len();
    for i in 0..n {
        let mut o = outcome(Level::OneSample);
        let v = &mut o.report.values;
        v.network.saturation = 0.01 * (i + 1) as f64;
        v.bulk_pa = Some(1e9);
        v.shear_pa = Some(if i == 0 { 1e9 } else { 0.3e9 });
        deliver(&mut app, Reply::CurvePoint(i, Box::new(o)));
    }
    let scr = screen(&app, 120, 40);
    assert!(
        scr.contains('◆') && scr.contains('•') && scr.contains('▪'),
        "{scr}"
    );
    // No legend box inside the picture (the legend is the header line).
    let pic: String = scr.lines().skip(14).collect::<Vec<_>>().join("\n");
    assert!(!pic.contains('┌'), "{pic}");
}

#[test]
fn the_picture_keeps_its_height_at_80x24() {
    let d = tempfile::tempdir().unwrap();
    let mut app = with_all_levels(app_in(d.path()));
    app.view.picture = Picture::ZofH;
    let scr = screen(&app, 80, 24);
    // Rows with a y axis bar (or its break mark): the plot's height.
    let axis = |l: &str| l.contains('│') || l.contains(cempack::tui::pictures::AXIS_BREAK);
    let rows = scr.lines().filter(|l| axis(l) && !l.contains("└")).count();
    assert!(rows >= 5, "{rows} plot rows:\n{scr}");
    // z(h) does not start at 0: synthetic z spans 4.6–7.6.
    assert!(!scr.lines().any(|l| l.starts_with("0 ")), "{scr}");
}

#[test]
fn the_histogram_has_axes_and_counts() {
    let d = tempfile::tempdir().unwrap();
    let mut app = with_all_levels(app_in(d.path()));
    app.view.picture = Picture::Histogram;
    let scr = screen(&app, 80, 24);
    for want in ["135 bonds", "tallest 40", "count", "k_n/(ẼgR)", "0.160"] {
        assert!(scr.contains(want), "{want}:\n{scr}");
    }
}
