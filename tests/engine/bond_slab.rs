//! The slab bond model (docs/bond-model.md): analytic limits, mesh convergence, invariants.

use cempack::bond::slab::{SlabModel, SlabSolver, hertz_gap};
use cempack::bond::{BondModel, Shape};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::f64::consts::PI;
use std::sync::OnceLock;

fn model() -> &'static SlabModel {
    static M: OnceLock<SlabModel> = OnceLock::new();
    M.get_or_init(SlabModel::default)
}

#[test]
fn rigid_punch_limit_within_1e4() {
    // β → 0: the p ∝ 1/√(1-ρ²) punch, k = k^R, whatever the shape (within 1e-4).
    for beta in [0.0, 1e-7] {
        for shape in [
            Shape::Gamma(0.0),
            Shape::Gamma(1.0),
            Shape::Gamma(750.0),
            Shape::Delta(0.3),
            Shape::Delta(0.8),
        ] {
            let r = model().ratio(beta, shape);
            assert!((r - 1.0).abs() <= 1e-4, "β={beta} {shape:?}: {r}");
        }
    }
}

#[test]
fn soft_cement_limit_within_2_percent() {
    // β(γ+ρ²) ≫ 1: grains rigid, k/k^R → (π²/(2β)) ln(1+1/γ). The next correction is of
    // relative order 1/(β γ), so β γ ≥ 500 keeps it well inside 2 %.
    for (beta, gamma) in [(100.0, 5.0), (50.0, 10.0), (100.0, 100.0)] {
        let r = model().ratio(beta, Shape::Gamma(gamma));
        let soft = PI * PI / (2.0 * beta) * (1.0 + 1.0 / gamma).ln();
        assert!(
            (r / soft - 1.0).abs() < 0.02,
            "β={beta} γ={gamma}: {r} vs {soft}"
        );
        assert!(r < soft, "the grains only add compliance");
    }
}

#[test]
fn mesh_convergence_is_second_order() {
    // Plain N-ring solutions: the error vs a fine Richardson reference drops ~4× per doubling
    // (O(N⁻²)); accept 3× to leave room for the pre-asymptotic regime.
    let cases = [
        (5.0, Shape::Gamma(0.0)),
        (20.0, Shape::Gamma(0.1)),
        (10.0, Shape::Delta(0.4)),
    ];
    let fine = SlabModel::with_rings(320);
    for (beta, shape) in cases {
        let reference = fine.ratio(beta, shape);
        let e: Vec<f64> = [20, 40, 80]
            .iter()
            .map(|&n| (SlabModel::plain(n).ratio(beta, shape) / reference - 1.0).abs())
            .collect();
        assert!(
            e[0] > 3.0 * e[1] && e[1] > 3.0 * e[2],
            "{shape:?} β={beta}: {e:?}"
        );
        assert!(e[2] < 1e-3, "{e:?}");
    }
}

#[test]
fn with_tolerance_meets_its_tolerance_over_the_validated_range() {
    // Sweep β ∈ [0, 100] × γ ∈ [0, 1000] and × δ ∈ [0.02, 0.98] against a 256-ring
    // extrapolated reference (its own error is ~1e-6, negligible against 1e-4).
    let reference = SlabModel::with_rings(256);
    let betas = [0.0, 0.1, 1.0, 5.0, 35.0, 100.0];
    let mut cases: Vec<(f64, Shape)> = Vec::new();
    for &b in &betas {
        for g in [0.0, 1e-3, 0.01, 0.1, 1.0, 10.0, 1000.0] {
            cases.push((b, Shape::Gamma(g)));
        }
        for d in [0.02, 0.1, 0.5, 0.9, 0.98] {
            cases.push((b, Shape::Delta(d)));
        }
    }
    let refs: Vec<f64> = cases.iter().map(|&(b, s)| reference.ratio(b, s)).collect();
    for tol in [1e-3, 1e-4] {
        let m = SlabModel::with_tolerance(tol);
        for (&(b, s), r) in cases.iter().zip(&refs) {
            let e = (m.ratio(b, s) / r - 1.0).abs();
            assert!(e <= tol, "tol {tol}: β={b} {s:?}: error {e:.2e}");
        }
    }
}

#[test]
fn hertz_gap_limits() {
    // δ = 0 is the γ = 0 gap ρ²; far away c → ρ² - 2δ²; c ∝ (ρ-δ)^{3/2} at the contact edge.
    assert!((hertz_gap(0.7, 0.0) - 0.49).abs() < 1e-15);
    let d = 0.3;
    assert!((hertz_gap(100.0, d) - (1e4 - 2.0 * d * d)).abs() < 1e-3);
    assert_eq!(hertz_gap(0.2, d), 0.0);
    let (c1, c2) = (hertz_gap(d + 1e-4, d), hertz_gap(d + 4e-4, d));
    assert!((c2 / c1 - 8.0).abs() < 0.01, "{}", c2 / c1);
}

#[test]
fn contact_with_zero_delta_is_the_touching_gap_bond() {
    for beta in [1.0, 17.0] {
        let a = model().ratio(beta, Shape::Gamma(0.0));
        let b = model().ratio(beta, Shape::Delta(0.0));
        let c = model().ratio(beta, Shape::Delta(1e-6));
        assert!((a - b).abs() < 1e-12 && (a - c).abs() < 1e-4, "{a} {b} {c}");
    }
}

#[test]
fn tangential_is_the_normal_equation_with_beta_t() {
    let m = model();
    let s = Shape::Gamma(0.2);
    assert_eq!(
        m.normal_ratio(4.0, s).value,
        m.tangential_ratio(4.0, s).value
    );
}

#[test]
fn extrapolation_is_flagged_outside_the_checked_range() {
    let m = model();
    assert!(!m.normal_ratio(30.0, Shape::Gamma(700.0)).extrapolated);
    assert!(m.normal_ratio(500.0, Shape::Gamma(0.0)).extrapolated);
    assert!(m.normal_ratio(1.0, Shape::Gamma(1e5)).extrapolated);
    assert!(m.normal_ratio(-1.0, Shape::Delta(0.5)).extrapolated);
}

#[test]
fn traction_is_the_punch_profile_at_beta_zero() {
    // p = 1/(π² √(1-ρ²)) for the rigid punch (∫ p/s dA = π² p₀ a).
    let s = SlabSolver::new(200);
    let p = s.traction(0.0, Shape::Gamma(0.0));
    for (i, &rho) in s.mesh().nodes.iter().enumerate() {
        if rho < 0.9 {
            let exact = 1.0 / (PI * PI * (1.0 - rho * rho).sqrt());
            assert!(
                (p[i] / exact - 1.0).abs() < 2e-3,
                "ρ={rho}: {} vs {exact}",
                p[i]
            );
        }
    }
}

fn runner() -> TestRunner {
    let cfg = Config {
        cases: 24,
        failure_persistence: None,
        ..Config::default()
    };
    TestRunner::new_with_rng(cfg, TestRng::from_seed(RngAlgorithm::ChaCha, &[7; 32]))
}

#[test]
fn property_positive_below_punch_and_monotone() {
    let m = SlabModel::with_tolerance(1e-3);
    runner()
        .run(
            &(0.0..40.0f64, 0.0..50.0f64, 0.0..0.95f64),
            |(beta, gamma, delta)| {
                let g1 = m.ratio(beta, Shape::Gamma(gamma));
                let g2 = m.ratio(beta, Shape::Gamma(gamma * 1.5 + 0.05));
                let d1 = m.ratio(beta, Shape::Delta(delta));
                let d2 = m.ratio(beta, Shape::Delta(delta + 0.05));
                // 1e-9 slack: round-off of the ring solve at β = 0.
                for r in [g1, g2, d1, d2] {
                    prop_assert!(r > 0.0 && r <= 1.0 + 1e-9, "{r}");
                }
                prop_assert!(g2 <= g1 + 1e-9, "γ: {g1} → {g2}");
                prop_assert!(d2 >= d1 - 1e-9, "δ: {d1} → {d2}");
                // Thicker cement (larger β) is softer.
                prop_assert!(m.ratio(beta + 1.0, Shape::Gamma(gamma)) < g1);
                Ok(())
            },
        )
        .unwrap();
}
