//! Pin and compare (`p`, `P`), the curve's y quantity (`y`) and the full-screen picture
//! (`f`): update-level tests on synthetic outcomes (tui_support::outcome) and insta
//! snapshots of every picture with a pinned baseline at 80×24 and 160×48.

use crate::tui_support::*;
use cempack::tui::state::app::{App, Picture};
use cempack::tui::state::controls::Control;
use cempack::tui::state::curve::CurveY;
use cempack::tui::update::{resubmit, update};
use cempack::tui::worker::Reply;
use cempack::tui::worker::compute::{Level, Outcome};
use ratatui::crossterm::event::KeyCode;

/// The synthetic outcome with K and G multiplied by `scale`.
fn scaled(level: Level, scale: f64) -> Outcome {
    let mut o = outcome(level);
    let r = &mut o.report;
    for v in std::iter::once(&mut r.values).chain(&mut r.per_sample) {
        for x in [&mut v.bulk_pa, &mut v.shear_pa].into_iter().flatten() {
            *x *= scale;
        }
    }
    o
}

/// Deliver every level and every curve point of the current generation, K and G
/// multiplied by `scale`.
pub(crate) fn fill(app: &mut App, scale: f64) {
    for l in Level::ALL {
        deliver(app, Reply::Level(l, Box::new(scaled(l, scale))));
    }
    let n = app.results.curve.as_ref().unwrap().points.len();
    for i in 0..n {
        let f = i as f64 / (n - 1) as f64;
        let mut o = scaled(Level::OneSample, scale);
        let v = &mut o.report.values;
        v.network.saturation = 0.005 + 0.1 * f * f;
        v.bulk_pa = Some((0.3 + 2.0 * f) * 1e9 * scale);
        v.shear_pa = Some((0.2 + 1.5 * f) * 1e9 * scale);
        deliver(app, Reply::CurvePoint(i, Box::new(o)));
    }
    deliver(app, Reply::Done);
}

/// A bond across the middle of the slice, where the 80×24 strip shows it.
const MIDDLE_BOND: [f64; 4] = [1.0, 4.8, 9.0, 5.3];

/// A final app, pinned, then switched to the table bond model whose K and G are 10 %
/// higher (synthetic): the curve runs along a/R for both. The pinned slice has one bond
/// more than the current one ([`MIDDLE_BOND`]).
fn compared() -> App {
    let mut app = app_in(std::path::Path::new("presets"));
    resubmit(&mut app);
    fill(&mut app, 1.0);
    for (_, o) in app.results.levels.iter_mut().flatten() {
        o.pictures.slice.as_mut().unwrap().bonds.push(MIDDLE_BOND);
    }
    press(&mut app, KeyCode::Char('p'));
    select(&mut app, Control::Model);
    press(&mut app, KeyCode::Right);
    fill(&mut app, 1.1);
    app
}

#[test]
fn p_pins_the_results_and_the_panel_shows_the_differences() {
    let app = compared();
    let b = app.results.baseline().expect("pinned");
    assert_eq!(b.scenario.model, cempack::bond::BondModelKind::Fit);
    let s = render(&app, 80, 24);
    assert!(
        s.contains("pinned: table vs fit"),
        "title says what differs:\n{s}"
    );
    // 80 columns: the value and Δ %, or Δ % only on the wide rows.
    assert!(
        s.contains("K 1320 +10.0%") && s.contains("G 825 +10.0%"),
        "{s}"
    );
    assert!(s.contains("z 5.10 ±0.0%"), "{s}");
    assert!(s.lines().all(|l| l.chars().count() <= 80));
    // 160 columns: value ± spread, the baseline in brackets, Δ.
    let s = render(&app, 160, 48);
    assert!(s.contains("K 1320±26 (1200) +10.0%"), "{s}");
    assert!(s.contains("K/K_u 12.0 (10.9) +10.0%"), "{s}");
}

#[test]
fn capital_p_clears_the_baseline() {
    let mut app = compared();
    press(&mut app, KeyCode::Char('P'));
    assert!(app.results.baseline().is_none());
    let s = render(&app, 80, 24);
    assert!(
        !s.contains("pinned") && s.contains("K 1320±26  G 825"),
        "{s}"
    );
}

#[test]
fn a_baseline_pinned_while_refining_takes_its_own_later_results_only() {
    let mut app = app_in(std::path::Path::new("presets"));
    resubmit(&mut app);
    deliver(
        &mut app,
        Reply::Level(Level::Instant, Box::new(outcome(Level::Instant))),
    );
    press(&mut app, KeyCode::Char('p'));
    let b = app.results.baseline().unwrap();
    assert!(b.results[0].is_some() && b.results[2].is_none());
    // Its full level arrives: the baseline takes it.
    deliver(
        &mut app,
        Reply::Level(Level::Full, Box::new(outcome(Level::Full))),
    );
    assert!(app.results.baseline().unwrap().results[2].is_some());
    // A newer scenario's results never enter the baseline.
    select(&mut app, Control::C0);
    press(&mut app, KeyCode::Right);
    deliver(
        &mut app,
        Reply::Level(Level::Full, Box::new(scaled(Level::Full, 2.0))),
    );
    let b = app.results.baseline().unwrap();
    let k = b.results[2]
        .as_ref()
        .unwrap()
        .report
        .values
        .bulk_pa
        .unwrap();
    assert_eq!(k, 1.2e9);
    // Pinned before anything of its scenario arrived: nothing stale is kept.
    let mut app = app_in(std::path::Path::new("presets"));
    resubmit(&mut app);
    fill(&mut app, 1.0);
    select(&mut app, Control::C0);
    press(&mut app, KeyCode::Right);
    press(&mut app, KeyCode::Char('p'));
    assert!(
        app.results
            .baseline()
            .unwrap()
            .results
            .iter()
            .all(Option::is_none)
    );
}

#[test]
fn a_delta_never_mixes_generations() {
    let mut app = compared();
    // Pin the table scenario alone, then change c0: only the new instant level has
    // arrived (a new Voigt K, no K yet), so K/Kᵛ is still the previous scenario's own ratio.
    press(&mut app, KeyCode::Char('P'));
    press(&mut app, KeyCode::Char('p'));
    select(&mut app, Control::C0);
    press(&mut app, KeyCode::Right);
    let mut inst = scaled(Level::Instant, 1.1);
    inst.report.values.bulk_voigt_pa = Some(4.0e9);
    deliver(&mut app, Reply::Level(Level::Instant, Box::new(inst)));
    let s = render(&app, 160, 48);
    // The stale ratio 1320/1900 = 0.695 beside the pinned 0.695, its Δ waiting for
    // this scenario's K; never 1320/4000 = 0.330 (−52.5 %).
    assert!(s.contains("K/Kᵛ 0.695 (0.695) Δ …"), "{s}");
    assert!(!s.contains("0.330") && !s.contains("−52.5%"), "{s}");
    // Voigt K itself is the new instant value against the pinned one at that level.
    assert!(s.contains("Voigt K 4000 (1900) +111%"), "{s}");
}

/// The lines of screen `s` from the picture panel's tab line down.
pub(crate) fn picture_part(s: &str) -> String {
    s.lines()
        .skip_while(|l| !l.contains(" zΦ "))
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn the_curve_overlays_the_pinned_curve() {
    let app = compared();
    let s = render(&app, 80, 24);
    assert!(s.contains("pinned ∘"), "legend names the baseline:\n{s}");
    assert!(s.matches('∘').count() > 3, "baseline points drawn:\n{s}");
    // Against another x the baseline's curve is not drawn; the header says why.
    let mut app = compared();
    press(&mut app, KeyCode::Char('a'));
    let s = render(&app, 80, 24);
    assert!(s.contains("(pinned curve: vs S)"), "{s}");
    // In the picture (the controls mark the bond model the pin differs in).
    let picture = picture_part(&s);
    assert_eq!(
        picture.matches('∘').count(),
        1,
        "only the legend's mark:\n{s}"
    );
}

#[test]
fn y_cycles_the_curves_quantity_and_the_titles_follow() {
    let mut app = app_in(std::path::Path::new("presets"));
    resubmit(&mut app);
    fill(&mut app, 1.0);
    let mut seen = Vec::new();
    for _ in 0..4 {
        seen.push(app.view.curve_y);
        press(&mut app, KeyCode::Char('y'));
    }
    assert_eq!(
        seen,
        [
            CurveY::Moduli,
            CurveY::Uncemented,
            CurveY::Voigt,
            CurveY::Velocities
        ]
    );
    assert_eq!(app.view.curve_y, CurveY::Moduli, "back to K, G");
    press(&mut app, KeyCode::Char('y'));
    let s = render(&app, 100, 30);
    assert!(
        s.contains("K/K_u,G/G_u vs S") && s.contains("ratio vs S"),
        "{s}"
    );
    // At 80 columns the tab keeps the x (every tab stays on the line), the header the y.
    let s = render(&app, 80, 24);
    assert!(
        s.contains(" vs S ") && s.contains("K/K_u • G/G_u") && s.contains(" zΦ "),
        "{s}"
    );
    press(&mut app, KeyCode::Char('y'));
    press(&mut app, KeyCode::Char('y'));
    let s = render(&app, 80, 24);
    assert!(s.contains("Vp,Vs vs S") && s.contains("m/s"), "{s}");
    // Vp of the synthetic points is 1650 m/s everywhere: the axis reaches just above.
    let top = cempack::tui::format::sig(1650.0 * 1.05);
    assert!(s.contains(&top), "{top} at the top of the axis:\n{s}");
}

#[test]
fn f_shows_the_picture_full_screen_and_back() {
    let mut app = app_in(std::path::Path::new("presets"));
    app.view.size = Some((80, 24));
    resubmit(&mut app);
    fill(&mut app, 1.0);
    let rows = |s: &str| s.lines().filter(|l| l.contains('│')).count();
    let small = rows(&render(&app, 80, 24));
    press(&mut app, KeyCode::Char('f'));
    let s = render(&app, 80, 24);
    assert!(!s.contains(" controls ") && !s.contains(" results "), "{s}");
    assert!(
        rows(&s) >= small + 10,
        "{} vs {small} plot rows:\n{s}",
        rows(&s)
    );
    // The tabs sit on the second line: a click there picks a picture.
    let click = ratatui::crossterm::event::MouseEvent {
        kind: ratatui::crossterm::event::MouseEventKind::Down(
            ratatui::crossterm::event::MouseButton::Left,
        ),
        column: 15,
        row: 1,
        modifiers: ratatui::crossterm::event::KeyModifiers::NONE,
    };
    let a = cempack::tui::update::mouse::action_for(&app, &click).expect("a tab");
    update(&mut app, a);
    assert_eq!(app.view.picture, Picture::ZofH);
    press(&mut app, KeyCode::Char('f'));
    assert!(render(&app, 80, 24).contains(" controls "));
}

#[test]
fn the_slice_overlays_the_pinned_bonds_with_a_key() {
    let mut app = compared();
    app.view.picture = Picture::Slice;
    for (w, h) in [(80, 24), (160, 48)] {
        let s = render(&app, w, h);
        let key = s
            .lines()
            .find(|l| l.starts_with("key:"))
            .unwrap_or_else(|| panic!("no key line:\n{s}"));
        assert!(
            key.contains("bonds now (2)") && key.contains("· pinned bonds (3"),
            "{key}"
        );
        // The pinned bond the current slice lacks is drawn in its own glyph (no colour
        // here: NO_COLOR), a dot per cell along it.
        let dots = s
            .matches(cempack::tui::pictures::slice::PINNED_BOND)
            .count();
        assert!(dots >= usize::from(w) / 4, "{dots} dots at {w}×{h}:\n{s}");
        // Without a baseline: no key, no dots.
        let mut none = compared();
        none.view.picture = Picture::Slice;
        none.results.pins.clear();
        let plain = render(&none, w, h);
        assert!(!plain.contains("key:") && !plain.contains('·'), "{plain}");
    }
}

/// Snapshot name of a picture.
fn name(p: Picture) -> String {
    p.title().replace([' ', ',', '(', ')'], "_")
}

#[test]
fn every_picture_with_a_baseline_at_80x24_and_160x48() {
    let mut app = compared();
    for p in Picture::ALL {
        app.view.picture = p;
        insta::assert_snapshot!(format!("pinned_{}", name(p)), render(&app, 80, 24));
        insta::assert_snapshot!(format!("pinned_160x48_{}", name(p)), render(&app, 160, 48));
    }
}

#[test]
fn the_sensitivity_picture_shows_the_pinned_slopes() {
    let mut app = app_in(std::path::Path::new("presets"));
    resubmit(&mut app);
    fill(&mut app, 1.0);
    fill_sensitivity(&mut app);
    press(&mut app, KeyCode::Char('p'));
    let pinned = app.results.generation;
    select(&mut app, Control::C0);
    press(&mut app, KeyCode::Right);
    // The pinned slopes stay with the baseline; the current ones are being solved.
    let b = app
        .results
        .baseline()
        .unwrap()
        .sensitivity
        .as_ref()
        .unwrap();
    assert_eq!((b.generation, b.progress()), (pinned, (5, 5)));
    app.view.picture = Picture::Sensitivity;
    let s = render(&app, 80, 24);
    assert!(s.contains("(pinned)") && s.contains("0/5"), "{s}");
    fill_sensitivity(&mut app);
    let s = render(&app, 80, 24);
    let row = s.lines().find(|l| l.starts_with("a/R ")).unwrap();
    assert!(row.ends_with("K +0.90 G +1.10 (+0.90 +1.10)"), "{row}");
}
