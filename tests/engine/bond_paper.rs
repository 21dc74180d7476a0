//! The paper's stated numbers (sections 2.3–3.3, Appendix A) and model-wide properties.

use cempack::bond::fit::FitModel;
use cempack::bond::table::TableModel;
use cempack::bond::{BondGeometry, BondModel, Shape, bond_stiffness, c0_rigid};
use cempack::material::Materials;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

#[test]
fn hydrate_and_stiff_lambdas() {
    let h = Materials::HYDRATE;
    assert!((h.lambda_n() - 0.103).abs() < 5e-4);
    assert!((h.lambda_t_eff() - 0.0357).abs() < 5e-5);
    // Stiff cement (G_c = G_g, ν_c = 0.125): Λ_t(1-ν_g/2) ≈ 0.27 and Λ_n ≈ 0.52 as stated;
    // with ν_c = ν_g eq. (5) gives Λ_n 0.78 instead (crates/engine/src/material.rs, docs/bond-model.md).
    let s = Materials::stiff_cement();
    assert!((s.lambda_t_eff() - 0.27).abs() < 5e-3);
    assert!((s.lambda_n() - 0.52).abs() < 5e-3);
    assert!((h.with_stiff_cement_same_poisson().lambda_n() - 0.78).abs() < 5e-3);
}

#[test]
fn beta_ranges_of_section_3_3() {
    // α from 0.06 to 0.6: β_n 0.58–5.8, β_t 1.68–16.8 (hydrate); β_n 0.115–1.15 and
    // β_t 0.222–2.22 (stiff).
    let h = Materials::HYDRATE;
    for (a, bn, bt) in [(0.06, 0.58, 1.68), (0.6, 5.8, 16.8)] {
        assert!((h.beta_n(a) / bn - 1.0).abs() < 0.01, "{}", h.beta_n(a));
        assert!((h.beta_t(a) / bt - 1.0).abs() < 0.01, "{}", h.beta_t(a));
    }
    let s = Materials::stiff_cement();
    assert!(
        (s.beta_n(0.06) / 0.115 - 1.0).abs() < 0.01 && (s.beta_n(0.6) / 1.15 - 1.0).abs() < 0.01
    );
    assert!(
        (s.beta_t(0.06) / 0.222 - 1.0).abs() < 0.01 && (s.beta_t(0.6) / 2.22 - 1.0).abs() < 0.01
    );
}

#[test]
fn rigid_limits() {
    let m = Materials::HYDRATE;
    assert!((m.e_star_over_e_tilde() - 0.824).abs() < 5e-4);
    assert!((c0_rigid(0.3) - 1.1333).abs() < 1e-4);
    // A vanishing bond is a rigid punch: k_t/k_n → 0.824 for both models.
    let table = TableModel::shared();
    for model in [&FitModel as &dyn BondModel, table.as_ref()] {
        let s = bond_stiffness(model, &m, 1e-5, BondGeometry::Contact { b: 0.0 }, 1.0);
        assert!(
            (s.kt / s.kn - 0.824).abs() < 0.03,
            "{:?}: {}",
            model.kind(),
            s.kt / s.kn
        );
        assert!((s.kn / 1e-5 - 1.0).abs() < 0.01);
    }
}

#[test]
fn touching_grains_at_alpha_06_are_about_30_percent_below_rigid() {
    // Section 3.3: "k_n about 30 % lower than k_n^R with the largest bond radii" (α = 0.6).
    let m = Materials::HYDRATE;
    let t = TableModel::shared();
    let r = t.normal_ratio(m.beta_n(0.6), Shape::Gamma(0.0)).value;
    assert!((0.6..0.75).contains(&r), "slab/table: {r}");
}

fn runner() -> TestRunner {
    let cfg = Config {
        cases: 64,
        failure_persistence: None,
        ..Config::default()
    };
    TestRunner::new_with_rng(cfg, TestRng::from_seed(RngAlgorithm::ChaCha, &[11; 32]))
}

#[test]
fn property_all_models_positive_decreasing_in_gamma_increasing_in_delta() {
    let table = TableModel::shared();
    runner()
        .run(
            &(0.0..30.0f64, 0.0..700.0f64, 0.0..0.9f64),
            |(beta, gamma, delta)| {
                for model in [&FitModel as &dyn BondModel, table.as_ref()] {
                    for ratio in [
                        |m: &dyn BondModel, b, s| m.normal_ratio(b, s).value,
                        |m: &dyn BondModel, b, s| m.tangential_ratio(b, s).value,
                    ] {
                        let g1 = ratio(model, beta, Shape::Gamma(gamma));
                        let g2 = ratio(model, beta, Shape::Gamma(gamma + 1.0));
                        let d1 = ratio(model, beta, Shape::Delta(delta));
                        let d2 = ratio(model, beta, Shape::Delta(delta + 0.1));
                        prop_assert!(g1 > 0.0 && d1 > 0.0);
                        prop_assert!(g2 < g1, "{:?} γ: {g1} → {g2}", model.kind());
                        prop_assert!(d2 > d1, "{:?} δ: {d1} → {d2}", model.kind());
                    }
                }
                // The table never exceeds the rigid punch (1e-9: round-off at β = 0).
                prop_assert!(table.normal_ratio(beta, Shape::Gamma(gamma)).value <= 1.0 + 1e-9);
                prop_assert!(table.normal_ratio(beta, Shape::Delta(delta)).value <= 1.0 + 1e-9);
                Ok(())
            },
        )
        .unwrap();
}
