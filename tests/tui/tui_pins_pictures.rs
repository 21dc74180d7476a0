//! Three pins in the slice and the sensitivity pictures: each pin's bonds overlaid with its
//! own mark and counted in the key line, each pin's slopes on every row after its mark,
//! and the exports hold each pin's series and file.

use crate::tui_compare::fill;
use crate::tui_support::*;
use cempack::tui::state::app::{App, Picture};
use cempack::tui::state::compare::PIN_MARKS;
use cempack::tui::state::controls::Control;
use cempack::tui::update::export::job;
use cempack::tui::update::resubmit;
use cempack::tui::worker::Reply;
use ratatui::crossterm::event::KeyCode;

/// A bond only pin `k` has, across the middle of the slice where 80×24 shows it.
fn own_bond(k: usize) -> [f64; 4] {
    let y = 4.6 + 0.3 * k as f64;
    [1.0, y, 9.0, y + 0.4]
}

/// Deliver every sensitivity point of the current job with slopes [`SLOPES`] times `f`.
fn slopes_times(app: &mut App, f: f64) {
    let entries = app.results.sensitivity.as_ref().unwrap().entries.clone();
    for (i, e) in entries.iter().enumerate() {
        let (sk, sg) = SLOPES[i % SLOPES.len()];
        for side in 0..2 {
            let x = e.xs[side];
            let kg = (1.2e9 * x.powf(sk * f), 0.75e9 * x.powf(sg * f));
            deliver(app, Reply::SensitivityPoint(2 * i + side, Ok(kg)));
        }
    }
}

/// Three pins, each with a bond of its own in the slice and slopes 1, 1.5, 2 times
/// [`SLOPES`], then the current scenario with slopes 2.5 times.
fn pinned_three() -> App {
    let mut app = app_in(std::path::Path::new("presets"));
    resubmit(&mut app);
    let steps = [Control::Alpha, Control::H0, Control::CementPoisson];
    for k in 0..4 {
        if k > 0 {
            select(&mut app, steps[k - 1]);
            press(&mut app, KeyCode::Right);
        }
        fill(&mut app, 1.0 + 0.1 * k as f64);
        slopes_times(&mut app, 1.0 + 0.5 * k as f64);
        if k < 3 {
            for o in current_outcomes(&mut app) {
                o.pictures.slice.as_mut().unwrap().bonds.push(own_bond(k));
            }
            press(&mut app, KeyCode::Char('p'));
        }
    }
    app
}

fn file<'a>(j: &'a cempack::tui::io::export::ExportJob, name: &str) -> &'a str {
    &j.data
        .iter()
        .find(|(n, _)| n == name)
        .unwrap_or_else(|| {
            panic!(
                "{name} in {:?}",
                j.data.iter().map(|d| &d.0).collect::<Vec<_>>()
            )
        })
        .1
}

const PINNED_FILES: [&str; 3] = ["_pinned.csv", "_pinned_2.csv", "_pinned_3.csv"];

#[test]
fn the_slice_overlays_each_pins_bonds_with_its_mark() {
    let mut app = pinned_three();
    app.view.picture = Picture::Slice;
    let s = render(&app, 80, 24);
    // The key counts each pin's bonds (two shared, one its own) after its glyph.
    assert!(
        s.contains("pinned bonds where they differ ∘∘ (3) ×× (3) ++ (3)"),
        "{s}"
    );
    let body: String = s.lines().skip(16).collect::<Vec<_>>().join("\n");
    for m in PIN_MARKS {
        assert!(body.matches(m).count() > 3, "{m} drawn:\n{s}");
    }
}

#[test]
fn the_slice_export_holds_each_pins_bonds() {
    let mut app = pinned_three();
    app.view.picture = Picture::Slice;
    let j = job(&app, std::path::Path::new("out"));
    for (k, suffix) in PINNED_FILES.iter().enumerate() {
        let text = file(&j, &format!("slice_bonds{suffix}"));
        let b = own_bond(k);
        let row = b.map(|x| format!("{x:e}")).join(",");
        assert!(text.lines().any(|l| l == row), "pin {k}: {row} in\n{text}");
        // Only its own bond: the others' are not in its file.
        let other = own_bond((k + 1) % 3).map(|x| format!("{x:e}")).join(",");
        assert!(!text.contains(&other), "{text}");
    }
    let fig = j.figure.as_ref().unwrap();
    for m in PIN_MARKS {
        let label = format!("bonds of pinned {m}:");
        let s = fig.panels[0]
            .series
            .iter()
            .find(|s| s.label.starts_with(&label))
            .unwrap_or_else(|| panic!("{label}"));
        assert_eq!(s.points.len(), 2, "one segment: {:?}", s.points);
    }
}

#[test]
fn the_sensitivity_picture_shows_each_pins_slopes_after_its_mark() {
    let mut app = pinned_three();
    app.view.picture = Picture::Sensitivity;
    let s = render(&app, 80, 24);
    assert!(s.contains("pinned ∘×+"), "{s}");
    let f = cempack::tui::format::slope;
    // The a/R row: the strongest, its pins' slopes 1, 1.5 and 2 times SLOPES[0].
    let row = s.lines().find(|l| l.starts_with("a/R")).expect("a/R row");
    for (k, m) in PIN_MARKS.iter().enumerate() {
        let t = 1.0 + 0.5 * k as f64;
        let want = format!("{m}{}/{}", f(SLOPES[0].0 * t), f(SLOPES[0].1 * t));
        assert!(row.contains(&want), "{want} in {row}");
    }
}

#[test]
fn the_sensitivity_export_holds_each_pins_slopes() {
    let mut app = pinned_three();
    app.view.picture = Picture::Sensitivity;
    let j = job(&app, std::path::Path::new("out"));
    for (k, suffix) in PINNED_FILES.iter().enumerate() {
        let text = file(&j, &format!("sensitivity{suffix}"));
        let t = 1.0 + 0.5 * k as f64;
        let a = text
            .lines()
            .find(|l| l.starts_with("alpha,"))
            .expect("alpha row");
        let cols: Vec<f64> = a.split(',').skip(4).map(|x| x.parse().unwrap()).collect();
        assert!((cols[0] - SLOPES[0].0 * t).abs() < 1e-6, "pin {k}: {a}");
        assert!((cols[1] - SLOPES[0].1 * t).abs() < 1e-6, "pin {k}: {a}");
    }
    let fig = j.figure.as_ref().unwrap();
    for m in PIN_MARKS {
        let n = fig.panels[0]
            .series
            .iter()
            .filter(|s| s.label.contains(&format!("pinned {m}:")))
            .count();
        assert_eq!(n, 2, "d ln K and d ln G of pin {m}");
    }
}
