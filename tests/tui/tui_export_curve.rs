//! What `x` writes for the curve picture: the axis, the legend and the CSV follow the y
//! quantity shown (`y` then `x`), and a pinned curve drawn on the same axes is exported as
//! a second series whose legend names each scenario (and its own CSV).

use crate::tui_compare::fill;
use crate::tui_support::*;
use cempack::tui::state::app::Picture;
use cempack::tui::state::controls::Control;
use cempack::tui::state::curve::CurveY;
use cempack::tui::update::export::job;
use cempack::tui::update::resubmit;
use ratatui::crossterm::event::KeyCode;

fn file(j: &cempack::tui::io::export::ExportJob, name: &str) -> Vec<Vec<String>> {
    let text = &j
        .data
        .iter()
        .find(|(n, _)| n == name)
        .unwrap_or_else(|| panic!("{name} in {:?}", j.data))
        .1;
    text.lines()
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect()
}

#[test]
fn the_exported_axis_legend_and_csv_follow_the_y_quantity_shown() {
    let mut app = app_in(std::path::Path::new("presets"));
    resubmit(&mut app);
    fill(&mut app, 1.0);
    let c = app.results.curve.clone().unwrap();
    for (y, ids, unit) in [
        (CurveY::Uncemented, ["k_over_k0", "g_over_g0"], "1"),
        (CurveY::Voigt, ["k_over_kv", "g_over_gv"], "1"),
        (CurveY::Velocities, ["vp_m_s", "vs_m_s"], "m/s"),
        (CurveY::Moduli, ["bulk_pa", "shear_pa"], "Pa"),
    ] {
        press(&mut app, KeyCode::Char('y'));
        assert_eq!(app.view.curve_y, y);
        let j = job(&app, std::path::Path::new("out"));
        let rows = file(&j, "curve.csv");
        assert_eq!(
            rows[0][2..],
            [
                format!("{} [{unit}]", ids[0]),
                format!("{} [{unit}]", ids[1])
            ],
            "{y:?}"
        );
        // Each row holds the values the picture shows, in SI.
        let (scale, _) = if y == CurveY::Moduli {
            (1e6, 0)
        } else {
            (1.0, 0)
        };
        let shown: Vec<(f64, f64)> = c
            .points
            .iter()
            .flatten()
            .filter_map(|n| y.values(n))
            .collect();
        assert_eq!(rows.len() - 1, shown.len());
        for (r, (a, b)) in rows[1..].iter().zip(&shown) {
            let got: f64 = r[2].parse().unwrap();
            assert!(
                (got - a * scale).abs() <= 1e-12 * (a * scale).abs(),
                "{r:?}"
            );
            let got: f64 = r[3].parse().unwrap();
            assert!(
                (got - b * scale).abs() <= 1e-12 * (b * scale).abs(),
                "{r:?}"
            );
        }
        let fig = j.figure.expect("a figure");
        let p = &fig.panels[0];
        let (na, nb) = y.names();
        assert!(
            p.y_label.contains(na) && p.y_label.contains(nb) && p.y_label.contains(y.unit()),
            "{}",
            p.y_label
        );
        let labels: Vec<&str> = p.series.iter().map(|s| s.label.as_str()).collect();
        assert_eq!(labels, [na, nb]);
        let svg = cempack::figures::plot::svg_text(&fig).unwrap();
        assert!(svg.contains(na) && !svg.contains("modulus (MPa)") || y == CurveY::Moduli);
    }
}

#[test]
fn a_pinned_curve_on_the_same_axes_is_drawn_and_exported_as_a_second_series() {
    let mut app = app_in(std::path::Path::new("presets"));
    resubmit(&mut app);
    fill(&mut app, 1.0);
    press(&mut app, KeyCode::Char('p'));
    // Another cement stiffness: the curve still runs along a/R, x is S for both.
    select(&mut app, Control::CementShear);
    press(&mut app, KeyCode::Right);
    select(&mut app, Control::Alpha);
    resubmit(&mut app);
    fill(&mut app, 1.5);
    assert!(app.results.baseline().is_some());
    app.view.picture = Picture::Curve;
    let s = render(&app, 160, 48);
    assert!(s.contains("pinned ∘"), "the pinned curve is drawn:\n{s}");
    assert!(s.contains('∘'), "{s}");
    let j = job(&app, std::path::Path::new("out"));
    let fig = j.figure.clone().expect("a figure");
    let labels: Vec<String> = fig.panels[0]
        .series
        .iter()
        .map(|s| s.label.clone())
        .collect();
    assert_eq!(labels.len(), 4, "{labels:?}");
    let now = labels.iter().filter(|l| l.contains("now: G_c")).count();
    let was = labels.iter().filter(|l| l.contains("pinned: G_c")).count();
    assert_eq!((now, was), (2, 2), "{labels:?}");
    // The pinned series hold the pinned curve's values: K of the pinned curve is 1/1.5 of
    // the current one at every point.
    let cur = &fig.panels[0].series[0].points;
    let pin = &fig.panels[0].series[2].points;
    assert_eq!(cur.len(), pin.len());
    for (a, b) in cur.iter().zip(pin) {
        assert!((a.1 / b.1 - 1.5).abs() < 1e-9, "{a:?} {b:?}");
    }
    let base = file(&j, "curve_pinned.csv");
    assert_eq!(base[0], file(&j, "curve.csv")[0]);
    assert_eq!(base.len(), file(&j, "curve.csv").len());
    let svg = cempack::figures::plot::svg_text(&fig).unwrap();
    assert!(
        svg.contains("pinned: G_c"),
        "the legend names the pinned scenario"
    );
}

#[test]
fn a_pinned_curve_along_another_slider_that_moves_s_is_drawn_on_s() {
    let mut app = app_in(std::path::Path::new("presets"));
    resubmit(&mut app);
    fill(&mut app, 1.0);
    press(&mut app, KeyCode::Char('p'));
    // Coating now: the curve runs along Δ/R, x is S for both curves.
    press(&mut app, KeyCode::Char('m'));
    fill(&mut app, 1.2);
    let c = app.results.curve.as_ref().unwrap();
    let b = app.results.baseline().unwrap().curve.as_ref().unwrap();
    assert_ne!(c.control, b.control);
    let s = render(&app, 160, 48);
    assert!(!s.contains("(pinned curve: vs"), "{s}");
    assert!(s.contains("pinned ∘"), "{s}");
    let j = job(&app, std::path::Path::new("out"));
    assert_eq!(j.figure.as_ref().unwrap().panels[0].series.len(), 4);
    let rows = file(&j, "curve_pinned.csv");
    assert!(
        rows[0][0].starts_with("alpha"),
        "the pinned curve's own slider: {:?}",
        rows[0]
    );
}

#[test]
fn the_exported_svg_names_the_scenario_and_the_level() {
    let mut app = app_in(std::path::Path::new("presets"));
    select(&mut app, Control::Alpha);
    press(&mut app, KeyCode::Right);
    resubmit(&mut app);
    fill(&mut app, 1.0);
    let a = Control::Alpha.display(&app.edit.scenario);
    assert_ne!(a, "0.20", "a/R moved");
    let j = job(&app, std::path::Path::new("out"));
    let fig = j.figure.clone().expect("a figure");
    let svg = svg_words(&cempack::figures::plot::svg_text(&fig).unwrap());
    for want in [
        "embedded".to_string(),
        "bridging".into(),
        format!("a/R {a}"),
        "h0/d 0.010".into(),
        "G_c 3.55 GPa".into(),
        "c0 1.00".into(),
        "sample 1".into(),
        "fit bonds".into(),
        "each point: one sample, loose tolerance".into(),
    ] {
        assert!(fig.caption.contains(&want), "{want} in {}", fig.caption);
        assert!(svg.contains(&want), "{want} in the SVG");
    }
    assert!(fig.panels[0].title.contains("embedded, bridging"));
    // The sensitivity table says each parameter's unit, no placeholder.
    fill_sensitivity(&mut app);
    app.view.picture = cempack::tui::state::app::Picture::Sensitivity;
    let j = job(&app, std::path::Path::new("out"));
    let rows = file(&j, "sensitivity.csv");
    assert_eq!(
        rows[0],
        [
            "param",
            "unit",
            "x_lo",
            "x_hi",
            "dlnK_dlnx [1]",
            "dlnG_dlnx [1]"
        ]
    );
    let g = rows.iter().find(|r| r[0] == "cement-g").expect("G_c's row");
    assert_eq!(g[1], cempack::catalogue::entry("cement-g").unwrap().unit);
}

/// The text of an SVG's `<text>` elements joined by spaces (a wrapped caption reads as
/// one line).
fn svg_words(svg: &str) -> String {
    svg.split("</text>")
        .filter_map(|chunk| chunk.rsplit_once('>').map(|(_, t)| t.trim().to_string()))
        .filter(|t| !t.is_empty())
        .collect::<Vec<_>>()
        .join(" ")
}
