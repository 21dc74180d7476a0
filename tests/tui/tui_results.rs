//! The results panel on screen: every row fits 80 columns with the spreads over samples,
//! the paper's state header fits, a ratio never mixes the values of two scenarios, and an
//! estimate outside its validity (a warning of the report it comes from) is marked on its
//! row. Numbers are synthetic test data (tui_support::outcome); the warnings are the
//! engine's rules applied to them.

use crate::tui_support::*;
use cempack::network::Morphology;
use cempack::scenario::{PackSource, Scenario};
use cempack::tui::state::app::App;
use cempack::tui::update::resubmit;
use cempack::tui::worker::Reply;
use cempack::tui::worker::compute::Level;
use ratatui::crossterm::event::KeyCode;

#[test]
fn all_samples_rows_fit_80_columns() {
    let d = tempfile::tempdir().unwrap();
    let mut app = app_in(d.path());
    resubmit(&mut app);
    let mut o = outcome(Level::Full);
    set(&mut o, 0.004, Some(7.2e-4), |s, x| s.network.x1 = x);
    set(&mut o, 0.0313, Some(0.0021), |s, x| {
        s.network.saturation = x
    });
    set(&mut o, 0.121, Some(0.0123), |s, x| s.poisson = Some(x));
    set(&mut o, 0.0912, Some(0.0011), |s, x| {
        s.network.kn_mean_egr = x
    });
    set(&mut o, 0.0311, Some(0.0005), |s, x| {
        s.network.kt_mean_egr = x
    });
    o.note =
        "pcg 42 it · 1 bond lies outside the bond model's validity range (extrapolated)".into();
    deliver(&mut app, Reply::Level(Level::Full, Box::new(o)));
    let scr = screen(&app, 80, 24);
    for want in [
        "x1 0.00400±0.00072",
        "S 0.0313±0.0021",
        "ν* 0.121±0.012",
        "⟨kt⟩ 0.0311±0.0005",
        "1 bond lies outside",
    ] {
        assert!(scr.contains(want), "{want}:\n{scr}");
    }
    insta::assert_snapshot!(scr);
}

#[test]
fn the_state_8_header_fits() {
    let d = tempfile::tempdir().unwrap();
    let mut app = App::new(Scenario::default(), vec![8], d.path().to_path_buf());
    app.edit.scenario.source = PackSource::State(8);
    let scr = screen(&app, 80, 24);
    assert!(
        scr.contains("state 8 (D, 10.0 MPa) paper Φ 0.606, z*c 5.48"),
        "{scr}"
    );
}

#[test]
fn a_ratio_never_mixes_two_scenarios() {
    let d = tempfile::tempdir().unwrap();
    let mut app = with_all_levels(app_in(d.path()));
    // New scenario: only its instant level (new Voigt value, no K yet) has arrived.
    press(&mut app, KeyCode::Down);
    press(&mut app, KeyCode::Down);
    press(&mut app, KeyCode::Down);
    press(&mut app, KeyCode::Right);
    let mut inst = outcome(Level::Instant);
    inst.report.values.bulk_voigt_pa = Some(4.0e9);
    deliver(&mut app, Reply::Level(Level::Instant, Box::new(inst)));
    let scr = screen(&app, 80, 24);
    // Old K 1200 over old Voigt 1900 = 0.632 (stale), never 1200/4000 = 0.300.
    assert!(scr.contains("K/Kᵛ 0.632"), "{scr}");
    assert!(!scr.contains("K/Kᵛ 0.300"), "{scr}");
}

#[test]
fn dvorkin_nur_is_marked_outside_its_validity() {
    let d = tempfile::tempdir().unwrap();
    let app = with_all_levels(app_in(d.path()));
    assert!(
        screen(&app, 80, 24).contains("outside validity"),
        "h0 = 0.01 d"
    );
    let mut app = app_in(d.path());
    app.edit.scenario.morphology = Morphology::Bridging {
        alpha: 0.2,
        h0_d: 0.0,
    };
    let app = with_all_levels(app);
    assert!(!screen(&app, 80, 24).contains("outside validity"));
}
