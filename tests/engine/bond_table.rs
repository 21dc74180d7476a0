//! The table model against the slab it tabulates (≤ 1e-3 relative error).

use cempack::bond::slab::SlabModel;
use cempack::bond::table::{TABLE_BETA_MAX, TableModel};
use cempack::bond::{BondModel, BondModelKind, Shape};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

#[test]
fn table_matches_slab_within_1e3_at_random_points() {
    let table = TableModel::shared();
    let slab = table.slab();
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let mut worst: f64 = 0.0;
    for k in 0..400 {
        // β log-uniform-ish over [0, 100], γ log-uniform over [1e-4, 1000], δ uniform.
        let beta = (rng.random::<f64>() * TABLE_BETA_MAX.ln_1p()).exp_m1();
        let shape = if k % 2 == 0 {
            Shape::Gamma(10f64.powf(rng.random_range(-4.0..3.0)))
        } else {
            Shape::Delta(rng.random::<f64>())
        };
        let t = table.ratio(beta, shape);
        assert!(!t.extrapolated);
        let s = slab.ratio(beta, shape);
        worst = worst.max((t.value / s - 1.0).abs());
    }
    println!("table max relative error vs slab over 400 random points: {worst:.2e}");
    assert!(worst <= 1e-3, "{worst}");
}

#[test]
fn table_falls_back_to_slab_outside_its_axes() {
    let table = TableModel::shared();
    let r = table.normal_ratio(500.0, Shape::Gamma(0.1));
    assert!(r.extrapolated);
    let s = SlabModel::default().ratio(500.0, Shape::Gamma(0.1));
    assert!((r.value - s).abs() < 1e-12);
}

#[test]
fn every_kind_builds_its_model() {
    for k in [
        BondModelKind::Fit,
        BondModelKind::Slab,
        BondModelKind::Table,
    ] {
        let m = k.build();
        assert_eq!(m.kind(), k);
        assert_eq!(BondModelKind::parse(k.name()), Some(k));
        let r = m.normal_ratio(1.0, Shape::Gamma(0.0)).value;
        assert!(r > 0.7 && r < 1.0, "{k:?}: {r}");
    }
}

#[test]
fn shared_work_fast_path_equals_the_separate_calls() {
    let table = TableModel::shared();
    let fit = cempack::bond::fit::FitModel;
    for model in [table.as_ref() as &dyn BondModel, &fit] {
        for shape in [
            Shape::Gamma(0.0),
            Shape::Gamma(0.3),
            Shape::Delta(0.0),
            Shape::Delta(0.4),
        ] {
            for (bn, bt) in [(0.0, 0.0), (2.0, 5.8), (40.0, 120.0)] {
                let (n, t) = model.ratios(bn, bt, shape);
                assert_eq!(n, model.normal_ratio(bn, shape), "{shape:?} {bn}");
                assert_eq!(t, model.tangential_ratio(bt, shape), "{shape:?} {bt}");
            }
        }
    }
}
