//! Up to three pinned scenarios: each is overlaid in the pictures with its own mark, the
//! one-line legend above the picture names each by what differs from the current scenario
//! (every difference on screen at 80 columns: the controls a pin differs in carry its
//! mark, the selected one's value in every pin is on the status line), a fourth pin is
//! refused with the way out, and the export writes each drawn pin as its own series and
//! file. Snapshot at 80×24.

use crate::tui_compare::fill;
use crate::tui_support::*;
use cempack::tui::state::app::{App, Picture};
use cempack::tui::state::compare::{MAX_PINS, PIN_MARKS, pin_name};
use cempack::tui::state::controls::Control;
use cempack::tui::update::export::job;
use cempack::tui::update::resubmit;
use ratatui::crossterm::event::KeyCode;

/// Move each of `controls` one step right, then deliver the new scenario's results with
/// K and G multiplied by `scale`.
fn change(app: &mut App, controls: &[Control], scale: f64) {
    for &c in controls {
        select(app, c);
        press(app, KeyCode::Right);
    }
    fill(app, scale);
}

/// The default scenario's results, then for each step a pin and the step's controls
/// moved one step right, with K and G multiplied by the step's scale.
pub(crate) fn pinned_along(steps: &[(&[Control], f64)]) -> App {
    let mut app = app_in(std::path::Path::new("presets"));
    resubmit(&mut app);
    fill(&mut app, 1.0);
    for (controls, scale) in steps {
        press(&mut app, KeyCode::Char('p'));
        change(&mut app, controls, *scale);
    }
    app.view.picture = Picture::Curve;
    app
}

/// Three pins, each three controls away from the next, and the current scenario three
/// controls away from the last pin.
pub(crate) fn three_pins() -> App {
    pinned_along(&[
        (&[Control::Model, Control::C0, Control::CementPoisson], 1.1),
        (&[Control::Alpha, Control::H0, Control::CementShear], 1.2),
        (&[Control::Model, Control::C0, Control::CementPoisson], 1.3),
    ])
}

#[test]
fn a_pin_of_the_other_morphology_marks_the_morphology_not_its_sliders() {
    let mut app = app_in(std::path::Path::new("presets"));
    resubmit(&mut app);
    fill(&mut app, 1.0);
    press(&mut app, KeyCode::Char('p'));
    press(&mut app, KeyCode::Char('m'));
    fill(&mut app, 1.3);
    let s = render(&app, 80, 24);
    assert!(s.contains("pinned ∘ bridging"), "{s}");
    // Coating's Δ/R has no value in the bridging pin: not a difference, as in its name.
    let lines: Vec<&str> = s.lines().collect();
    for (c, y) in cempack::tui::update::mouse::control_rows(&app) {
        let row = lines[usize::from(y)];
        assert_eq!(row.contains('∘'), c == Control::Morphology, "{c:?}: {row}");
    }
}

#[test]
fn three_pins_are_overlaid_and_named_with_every_difference_at_80_columns() {
    let mut app = three_pins();
    assert_eq!(app.results.pins.len(), MAX_PINS);
    let s = render(&app, 80, 24);
    assert!(s.lines().all(|l| l.chars().count() <= 80), "{s}");
    // The legend is one line, under the tab line; the picture's header follows it.
    let lines: Vec<&str> = s.lines().collect();
    let tabs = lines.iter().position(|l| l.contains(" zΦ ")).expect("tabs");
    let legend = lines[tabs + 1];
    assert!(legend.starts_with("pinned ∘ "), "{s}");
    assert!(lines[tabs + 2].starts_with("K • G"), "{s}");
    // Every pin is named there by its first difference, whole, after its mark.
    for (p, m) in app.results.pins.iter().zip(PIN_MARKS) {
        let name = pin_name(&app.edit.scenario, &p.scenario);
        let parts: Vec<&str> = name.split(", ").collect();
        assert!(parts.len() >= 3, "three differences at least: {name}");
        assert!(
            legend.contains(&format!("{m} {}", parts[0])),
            "{name}:\n{s}"
        );
    }
    // Every difference of every pin is on screen: the control's row carries the marks of
    // the pins that differ there, and with it selected the status line gives each
    // pin's value.
    let rows = cempack::tui::update::mouse::control_rows(&app);
    let mut differences = 0;
    for (c, y) in rows {
        let now = c.display(&app.edit.scenario);
        let marks: String = app
            .results
            .pins
            .iter()
            .zip(PIN_MARKS)
            .filter(|(p, _)| c.display(&p.scenario) != now)
            .map(|(_, m)| m)
            .collect();
        if marks.is_empty() {
            continue;
        }
        let row = lines[usize::from(y)];
        // After the value (and its warning mark, if any): exactly these pins' marks.
        let after = row.split_once(&now).map(|(_, r)| r).unwrap_or_default();
        let after = after.trim_start_matches('!');
        assert!(after.starts_with(&format!(" {marks} ")), "{c:?}: {row}");
        select(&mut app, c);
        cempack::tui::update::expire_status(
            &mut app,
            std::time::Instant::now() + cempack::tui::state::app::STATUS_TTL,
        );
        let shown = render(&app, 80, 24);
        let status = shown.lines().nth(22).expect("the status line");
        for (p, m) in app.results.pins.iter().zip(PIN_MARKS) {
            let want = format!("{m} {}", c.display(&p.scenario));
            assert!(status.contains(&want), "{c:?}: {want} in {status}");
            differences += usize::from(c.display(&p.scenario) != now);
        }
    }
    let named: usize = app
        .results
        .pins
        .iter()
        .map(|p| {
            pin_name(&app.edit.scenario, &p.scenario)
                .split(", ")
                .count()
        })
        .sum();
    assert_eq!(differences, named, "every named difference is on screen");
    // Each pin's curve drawn with its own mark, the header lists the marks.
    assert!(s.contains("pinned ∘×+"), "{s}");
    for m in PIN_MARKS {
        assert!(s.matches(m).count() > 2, "{m} drawn:\n{s}");
    }
    assert!(s.contains("3 pinned, Δ vs ∘"), "{s}");
    insta::assert_snapshot!(s);
}

#[test]
fn a_fourth_pin_is_refused_and_capital_p_clears_them_all() {
    let mut app = three_pins();
    press(&mut app, KeyCode::Char('p'));
    assert_eq!(app.results.pins.len(), MAX_PINS);
    let st = app.view.status.as_ref().expect("a status line");
    assert!(st.error && st.text.contains("P clears them"), "{st:?}");
    press(&mut app, KeyCode::Char('P'));
    assert!(app.results.pins.is_empty());
    let s = render(&app, 80, 24);
    assert!(!s.contains("pinned ∘"), "{s}");
}

#[test]
fn the_export_writes_every_drawn_pin_as_its_own_series_and_file() {
    let app = three_pins();
    let j = job(&app, std::path::Path::new("out"));
    let fig = j.figure.clone().expect("a figure");
    let labels: Vec<&str> = fig.panels[0]
        .series
        .iter()
        .map(|s| s.label.as_str())
        .collect();
    assert_eq!(labels.len(), 2 + 2 * MAX_PINS, "{labels:?}");
    for m in PIN_MARKS {
        assert_eq!(
            labels
                .iter()
                .filter(|l| l.contains(&format!("pinned {m}:")))
                .count(),
            2,
            "{labels:?}"
        );
    }
    for name in [
        "curve_pinned.csv",
        "curve_pinned_2.csv",
        "curve_pinned_3.csv",
    ] {
        assert!(j.data.iter().any(|(n, _)| n == name), "{name}");
    }
    // The third pin's series hold its own values: K 1.2/1.3 of the current one.
    let cur = &fig.panels[0].series[0].points;
    let third = &fig.panels[0].series[6].points;
    for (a, b) in cur.iter().zip(third) {
        assert!((b.1 / a.1 - 1.2 / 1.3).abs() < 1e-9, "{a:?} {b:?}");
    }
}
