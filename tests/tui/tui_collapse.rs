//! Fig. 12's collapse picture: K d/⟨k_n⟩ and G d/⟨k_n⟩ against z Φ for the current
//! scenario, each pin and the curve's points. Its numbers are the report's (K, G, ⟨k_n⟩,
//! z, Φ and the grain's Ẽ_g), on screen and in the exported CSV and SVG. Snapshot at 80×24
//! with three pins.

use crate::tui_compare::fill;
use crate::tui_support::*;
use cempack::scenario::SampleValues;
use cempack::tui::state::app::{App, Picture};
use cempack::tui::state::collapse::drawn;
use cempack::tui::state::compare::PIN_MARKS;
use cempack::tui::state::controls::Control;
use cempack::tui::update::export::job;
use cempack::tui::update::resubmit;
use ratatui::crossterm::event::KeyCode;

/// Give every outcome of the current generation, and the curve's points, coordination
/// `z` (the curve's point i: z + 0.1 i), so that the points spread along z Φ.
fn at_z(app: &mut App, z: f64) {
    for o in current_outcomes(app) {
        let r = &mut o.report;
        for v in std::iter::once(&mut r.values).chain(&mut r.per_sample) {
            v.network.z = z;
        }
    }
    if let Some(c) = &mut app.results.curve {
        for (i, p) in c.points.iter_mut().flatten().enumerate() {
            p.network.z = z + 0.1 * i as f64;
        }
    }
}

/// Three pins at z 4.6, 5.0 and 5.4 (K, G scaled by 1, 1.1, 1.2), the current scenario at
/// z 5.8 (scaled by 1.3), each a control step from the last.
fn collapsed() -> App {
    let mut app = app_in(std::path::Path::new("presets"));
    resubmit(&mut app);
    let steps = [Control::Alpha, Control::H0, Control::CementPoisson];
    for (k, scale) in [1.0, 1.1, 1.2, 1.3].into_iter().enumerate() {
        if k > 0 {
            select(&mut app, steps[k - 1]);
            press(&mut app, KeyCode::Right);
        }
        fill(&mut app, scale);
        at_z(&mut app, 4.6 + 0.4 * k as f64);
        if k < 3 {
            press(&mut app, KeyCode::Char('p'));
        }
    }
    app.view.picture = Picture::Collapse;
    app
}

/// Fig. 12's coordinates of one set of report values, computed here from the fields:
/// K d/⟨k_n⟩ with d = 2R and ⟨k_n⟩ = kn_mean_egr · Ẽ_g R.
fn expected(v: &SampleValues, e_tilde: f64) -> (f64, f64, f64) {
    let kn_over_d = v.network.kn_mean_egr * e_tilde / 2.0;
    (
        v.network.z * v.network.phi,
        v.bulk_pa.unwrap() / kn_over_d,
        v.shear_pa.unwrap() / kn_over_d,
    )
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * b.abs().max(1e-300)
}

#[test]
fn the_plotted_points_are_the_reports_numbers() {
    let app = collapsed();
    let d = drawn(&app);
    let e = app.edit.scenario.materials.grain.e_tilde_pa();
    let (l, o, fresh) = app.best().unwrap();
    assert!(fresh);
    let (now, at) = d.now.expect("current point");
    assert_eq!(at, l);
    let want = expected(&o.report.values, e);
    assert!(close(now.z_phi, want.0) && close(now.k, want.1) && close(now.g, want.2));
    assert!(close(now.z_phi, 5.8 * 0.64), "{now:?}");
    assert_eq!(d.pins.len(), 3);
    for (i, p) in &d.pins {
        let b = &app.results.pins[*i];
        let r = b.results[l as usize].as_ref().unwrap();
        let w = expected(&r.report.values, b.scenario.materials.grain.e_tilde_pa());
        assert!(
            close(p.z_phi, w.0) && close(p.k, w.1) && close(p.g, w.2),
            "pin {i}"
        );
        assert!(
            close(p.z_phi, (4.6 + 0.4 * *i as f64) * 0.64),
            "pin {i}: {p:?}"
        );
    }
    let c = app.results.curve.as_ref().unwrap();
    assert_eq!(d.path.len(), c.points.iter().flatten().count());
    for (p, v) in d.path.iter().zip(c.points.iter().flatten()) {
        let w = expected(v, e);
        assert!(close(p.z_phi, w.0) && close(p.k, w.1) && close(p.g, w.2));
    }
    // The header prints the current point's numbers.
    let s = render(&app, 120, 30);
    let shown = format!(
        "zΦ {} K {} G {}",
        cempack::tui::format::sig(now.z_phi),
        cempack::tui::format::sig(now.k),
        cempack::tui::format::sig(now.g)
    );
    assert!(s.contains(&shown), "{shown}:\n{s}");
}

#[test]
fn the_export_holds_every_point_and_both_panels() {
    let app = collapsed();
    let d = drawn(&app);
    let j = job(&app, std::path::Path::new("out"));
    let text = &j.data.iter().find(|(n, _)| n == "collapse.csv").unwrap().1;
    // The point's name is quoted (it holds commas), the numbers follow it.
    let split = |l: &str| -> Vec<String> {
        match l.strip_prefix('"').and_then(|r| r.split_once("\",")) {
            Some((name, rest)) => std::iter::once(name.to_string())
                .chain(rest.split(',').map(str::to_string))
                .collect(),
            None => l.split(',').map(str::to_string).collect(),
        }
    };
    let rows: Vec<Vec<String>> = text.lines().map(split).collect();
    assert_eq!(
        rows[0][..4],
        ["point", "z_phi [1]", "kd_over_kn [1]", "gd_over_kn [1]"]
    );
    assert!(rows.iter().all(|r| r.len() == rows[0].len()), "{text}");
    let num = |r: &[String], k: usize| r[k].parse::<f64>().unwrap();
    let row = |name: &str| {
        rows.iter()
            .find(|r| r[0].starts_with(name))
            .unwrap_or_else(|| panic!("{name} in\n{text}"))
    };
    let (now, _) = d.now.unwrap();
    let r = row("now");
    assert!(close(num(r, 1), now.z_phi) && close(num(r, 2), now.k) && close(num(r, 3), now.g));
    for (i, p) in &d.pins {
        let r = row(&format!("pinned {}", PIN_MARKS[*i]));
        assert!(
            close(num(r, 1), p.z_phi) && close(num(r, 2), p.k),
            "pin {i}"
        );
    }
    let curve_rows = rows.iter().filter(|r| r[0].starts_with("curve ")).count();
    assert_eq!(curve_rows, d.path.len());
    let fig = j.figure.as_ref().expect("figure");
    assert_eq!(fig.panels.len(), 2);
    assert!(
        fig.panels[0].title.contains("(a) bulk"),
        "{}",
        fig.panels[0].title
    );
    assert!(
        fig.caption.contains("current point: mean of 5 samples"),
        "{}",
        fig.caption
    );
    // Each panel: the current point, three pins, the curve's points.
    for p in &fig.panels {
        assert_eq!(
            p.series.len(),
            5,
            "{:?}",
            p.series.iter().map(|s| &s.label).collect::<Vec<_>>()
        );
        assert!(p.x_zero && p.y_zero);
    }
    assert!(j.pictures.iter().any(|(n, _)| n == "collapse.svg"));
}

#[test]
fn the_collapse_picture_with_three_pins_at_80x24() {
    let app = collapsed();
    let s = render(&app, 80, 24);
    for m in PIN_MARKS {
        assert!(s.matches(m).count() >= 2, "{m} drawn:\n{s}");
    }
    assert!(s.contains("K d/⟨kn⟩") && s.contains("G d/⟨kn⟩"), "{s}");
    insta::assert_snapshot!(screen(&app, 80, 24));
}

#[test]
fn i_explains_the_collapse_picture_on_the_whole_screen() {
    let mut app = collapsed();
    app.view.full_picture = true;
    press(&mut app, KeyCode::Char('i'));
    let s = render(&app, 80, 24);
    assert!(s.contains("zΦ — i or Esc to close"), "{s}");
    assert!(s.contains("section 3.4"), "{s}");
}
