//! The bond pane beside the pressure profile: Λ_n, Λ_t(1−ν_g/2), β_n, β_t and the
//! stiffness ratios at the scenario's bond radius are those `cempack bond` computes, the
//! application's engine adapter provides them at the instant level, and `i` on the full
//! screen picture explains them.

use crate::tui_support::*;
use cempack::bond::BondModelKind;
use cempack::cli::bond::{BondArgs, MaterialArgs, compute};
use cempack::network::Morphology;
use cempack::scenario::Scenario;
use cempack::tui::format::sig;
use cempack::tui::state::app::Picture;
use cempack::tui::worker::Reply;
use cempack::tui::worker::compute::{Compute, Level};
use cempack::tui::worker::engine::EngineCompute;
use cempack::tui::worker::pictures::bond_pane;
use ratatui::crossterm::event::KeyCode;
use std::sync::atomic::AtomicBool;

fn cli(alpha: f64, s: &Scenario, model: &str) -> cempack::bond::report::BondReport {
    let m = &s.materials;
    compute(&BondArgs {
        alpha,
        gamma: Some(0.0),
        b_over_a: None,
        delta: None,
        model: model.into(),
        c0: None,
        materials: MaterialArgs {
            grain_e: m.grain.young_pa,
            grain_nu: m.grain.poisson,
            cement_g: m.cement.shear_pa,
            cement_nu: m.cement.poisson,
            grain_density: m.grain.density_kg_m3,
            cement_density: m.cement.density_kg_m3,
        },
        json: true,
    })
    .unwrap()
}

#[test]
fn the_bond_pane_holds_the_numbers_of_cempack_bond() {
    let mut s = Scenario::default();
    if let Morphology::Bridging { alpha, .. } = &mut s.morphology {
        *alpha = 0.35;
    }
    s.materials.cement.shear_pa = 1.2e9;
    for (model, name) in [(BondModelKind::Fit, "fit"), (BondModelKind::Table, "table")] {
        let b = bond_pane(&s, model).expect("the bond of a valid scenario");
        let r = cli(0.35, &s, name);
        assert_eq!(b.alpha, r.alpha);
        assert_eq!(b.model, r.model);
        assert_eq!(
            [
                b.lambda_n,
                b.lambda_t_eff,
                b.beta_n,
                b.beta_t,
                b.kn_over_knr,
                b.kt_over_ktr
            ],
            [
                r.lambda_n,
                r.lambda_t_eff,
                r.beta_n,
                r.beta_t,
                r.kn_over_knr,
                r.kt_over_ktr
            ]
        );
        assert_eq!(b.extrapolated, r.extrapolated);
    }
    // The engine adapter gives the pane at the instant level, for the scenario's radius.
    let out = EngineCompute::new()
        .evaluate(&s, Level::Instant, &AtomicBool::new(false))
        .unwrap();
    assert_eq!(out.pictures.bond, bond_pane(&s, BondModelKind::Fit));
}

#[test]
fn the_bond_pane_is_drawn_beside_the_profile_and_explained() {
    let s = Scenario::default();
    let mut app = app_in(std::path::Path::new("presets"));
    cempack::tui::update::resubmit(&mut app);
    for l in Level::ALL {
        let mut o = outcome(l);
        o.pictures.bond = bond_pane(&s, BondModelKind::Fit);
        o.pictures.pressure = Some(vec![(0.1, 1.0), (0.5, 1.2), (0.9, 2.0)]);
        deliver(&mut app, Reply::Level(l, Box::new(o)));
    }
    deliver(&mut app, Reply::Done);
    app.view.picture = Picture::Pressure;
    let b = bond_pane(&s, BondModelKind::Fit).expect("the bond of a valid scenario");
    let screen80 = screen(&app, 80, 24);
    for want in [
        format!("bond a/R {} (fit)", sig(b.alpha)),
        format!("βn {}  βt {}", sig(b.beta_n), sig(b.beta_t)),
        format!("kn/knᴿ {}", sig(b.kn_over_knr)),
    ] {
        assert!(screen80.contains(&want), "{want}:\n{screen80}");
    }
    insta::assert_snapshot!("bond_pane_80x24", screen80);
    app.view.full_picture = true;
    press(&mut app, KeyCode::Char('i'));
    let s = screen(&app, 80, 24);
    assert!(
        s.contains("bond — i or Esc to close") && s.contains("2 M_c/(π Ẽ_g)"),
        "{s}"
    );
}
