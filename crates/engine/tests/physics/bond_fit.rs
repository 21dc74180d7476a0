//! The Appendix A fits (eqs. A.1–A.7): values against the paper's equations restated here
//! term by term, the validity flags at their bounds, and the shared-ln γ fast path.

use cempack_engine::bond::fit::{self, FitModel, G1_BETA_MAX, G1_GAMMA_MAX, G2_BETA_MAX};
use cempack_engine::bond::{BondModel, BondModelKind, Shape};

/// g₁(β, γ) = c + dβ + eβ² + hβ³ (eq. A.2) with the coefficients of eq. (A.3) (normal)
/// or (A.4) (tangential, with c₁ᵗ's γ coefficient 0.07682), each γ^p written with `powf`.
fn g1_paper(normal: bool, beta: f64, gamma: f64) -> f64 {
    let p = |x: f64| gamma.powf(x);
    let (c, d, e, h) = if normal {
        (
            0.9769 + 0.0607 * p(0.0959),
            0.1147 + 0.4051 * gamma,
            -0.0054 + 0.0036 * p(0.0869),
            0.00009 - 0.00006 * p(0.1060),
        )
    } else {
        (
            0.9705 + 0.07682 * p(0.0910),
            0.1356 + 0.4765 * gamma,
            -0.0073 + 0.0052 * p(0.0731),
            0.00013 - 0.00009 * p(0.0794),
        )
    };
    c + d * beta + e * beta * beta + h * beta * beta * beta
}

/// g₂(β, δ) = c + d β^e (eq. A.5) with the cubics of eq. (A.6) (normal) or (A.7).
fn g2_paper(normal: bool, beta: f64, delta: f64) -> f64 {
    let cub = |k: [f64; 4]| k[0] + k[1] * delta + k[2] * delta.powi(2) + k[3] * delta.powi(3);
    let (c, d, e) = if normal {
        (
            cub([1.0037, -0.4542, 0.7588, -0.3034]),
            cub([0.1638, 0.7295, -1.7095, 0.8134]),
            cub([0.7216, -1.2590, 1.1270, -0.2670]),
        )
    } else {
        (
            cub([0.9974, -0.1447, 0.1980, -0.0461]),
            cub([0.2086, 0.2350, -0.8396, 0.3906]),
            cub([0.7048, -0.6034, 0.0604, 0.2614]),
        )
    };
    c + d * beta.powf(e)
}

const BETAS: [f64; 7] = [0.0, 0.05, 0.7, 2.0, 9.0, 30.0, 60.0];
const GAMMAS: [f64; 8] = [0.0, 1e-4, 0.02, 0.5, 1.0, 3.7, 120.0, 750.0];
const DELTAS: [f64; 7] = [0.0, 0.1, 0.3, 0.5, 0.77, 0.95, 1.0];

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

#[test]
fn g1_matches_eqs_a2_to_a4_over_the_fit_range() {
    for &b in &BETAS {
        for &g in &GAMMAS {
            let (n, t) = (fit::g1_normal(b, g), fit::g1_tangential(b, g));
            assert!(close(n, g1_paper(true, b, g), 1e-13), "g1n({b}, {g}) = {n}");
            assert!(
                close(t, g1_paper(false, b, g), 1e-13),
                "g1t({b}, {g}) = {t}"
            );
        }
    }
}

#[test]
fn g2_matches_eqs_a5_to_a7_over_the_fit_range() {
    for &b in &BETAS {
        for &d in &DELTAS {
            let (n, t) = (fit::g2_normal(b, d), fit::g2_tangential(b, d));
            assert!(close(n, g2_paper(true, b, d), 1e-13), "g2n({b}, {d}) = {n}");
            assert!(
                close(t, g2_paper(false, b, d), 1e-13),
                "g2t({b}, {d}) = {t}"
            );
        }
    }
}

#[test]
fn g2_treats_a_negative_beta_as_zero() {
    // β is a ratio of positive moduli; a negative input is clamped to the rigid punch.
    for &d in &DELTAS {
        assert_eq!(fit::g2_normal(-3.0, d), fit::g2_normal(0.0, d));
        assert_eq!(fit::g2_tangential(-3.0, d), fit::g2_tangential(0.0, d));
    }
}

#[test]
fn g1_at_gamma_zero_is_the_limit_of_small_gaps() {
    // γ = 0 is the touching bond: every γ^p vanishes, so g₁ is continuous as γ → 0⁺.
    for &b in &BETAS {
        let at0 = fit::g1_normal(b, 0.0);
        assert!(close(
            at0,
            0.9769 + 0.1147 * b - 0.0054 * b * b + 0.00009 * b.powi(3),
            1e-14
        ));
        assert!(close(fit::g1_normal(b, 1e-300), at0, 1e-12));
        let t0 = fit::g1_tangential(b, 0.0);
        assert!(close(
            t0,
            0.9705 + 0.1356 * b - 0.0073 * b * b + 0.00013 * b.powi(3),
            1e-14
        ));
        assert!(close(fit::g1_tangential(b, 1e-300), t0, 1e-12));
    }
}

#[test]
fn fit_ratios_are_the_inverse_corrections() {
    let m = FitModel;
    for &b in &BETAS {
        for &g in &GAMMAS {
            let s = Shape::Gamma(g);
            assert_eq!(m.normal_ratio(b, s).value, 1.0 / fit::g1_normal(b, g));
            assert_eq!(
                m.tangential_ratio(b, s).value,
                1.0 / fit::g1_tangential(b, g)
            );
        }
        for &d in &DELTAS {
            let s = Shape::Delta(d);
            assert_eq!(m.normal_ratio(b, s).value, 1.0 / fit::g2_normal(b, d));
            assert_eq!(
                m.tangential_ratio(b, s).value,
                1.0 / fit::g2_tangential(b, d)
            );
        }
    }
}

#[test]
fn shared_ln_gamma_fast_path_equals_the_two_ratios() {
    // `ratios` shares ln γ between both fits; it must equal the separate calls bit for bit,
    // extrapolation flags included, for normal and tangential β on either side of the bound.
    let m = FitModel;
    for &(bn, bt) in &[
        (0.3, 2.0),
        (29.0, 31.0),
        (31.0, 29.0),
        (30.0, 30.0),
        (0.0, 0.0),
    ] {
        for &g in GAMMAS.iter().chain(&[749.0, 750.0, 751.0, 2000.0]) {
            let s = Shape::Gamma(g);
            let (n, t) = m.ratios(bn, bt, s);
            assert_eq!(n, m.normal_ratio(bn, s), "β_n {bn} γ {g}");
            assert_eq!(t, m.tangential_ratio(bt, s), "β_t {bt} γ {g}");
        }
        for &d in &DELTAS {
            let s = Shape::Delta(d);
            let (n, t) = m.ratios(bn, bt, s);
            assert_eq!((n, t), (m.normal_ratio(bn, s), m.tangential_ratio(bt, s)));
        }
    }
}

#[test]
fn extrapolation_flags_follow_the_stated_validity_bounds() {
    // Appendix A: g₁ valid for β ≤ 30 and γ ≤ 750, g₂ for β ≤ 35 and δ ≤ 1; the bounds
    // themselves are inside.
    assert_eq!(
        (G1_BETA_MAX, G1_GAMMA_MAX, G2_BETA_MAX),
        (30.0, 750.0, 35.0)
    );
    let m = FitModel;
    let ex = |b: f64, s: Shape| {
        let (n, t) = (m.normal_ratio(b, s), m.tangential_ratio(b, s));
        assert_eq!(n.extrapolated, t.extrapolated);
        n.extrapolated
    };
    assert!(!ex(30.0, Shape::Gamma(750.0)));
    assert!(!ex(0.0, Shape::Gamma(0.0)));
    assert!(!ex(10.0, Shape::Gamma(10.0)));
    assert!(ex(30.5, Shape::Gamma(1.0)));
    assert!(ex(1.0, Shape::Gamma(751.0)));
    assert!(ex(31.0, Shape::Gamma(800.0)));
    // Between the two β bounds: only g₁ extrapolates.
    assert!(ex(33.0, Shape::Gamma(0.5)) && !ex(33.0, Shape::Delta(0.5)));
    assert!(!ex(35.0, Shape::Delta(1.0)));
    assert!(!ex(1.0, Shape::Delta(0.0)));
    assert!(ex(35.5, Shape::Delta(0.2)));
    assert!(ex(1.0, Shape::Delta(1.2)));
    assert!(ex(40.0, Shape::Delta(1.2)));
}

#[test]
fn fit_model_names_itself() {
    assert_eq!(FitModel.kind(), BondModelKind::Fit);
    assert_eq!(BondModelKind::Fit.build().kind(), BondModelKind::Fit);
}

#[test]
fn stiffness_falls_with_gap_and_beta_in_the_fit_range() {
    // Monotonic where the fits are valid: a softer bond for a thicker cement layer (larger γ)
    // or a more compliant cement relative to its size (larger β).
    for normal in [true, false] {
        let g1 = if normal {
            fit::g1_normal
        } else {
            fit::g1_tangential
        };
        for w in BETAS[..6].windows(2) {
            for &g in &GAMMAS {
                assert!(g1(w[1], g) > g1(w[0], g), "β {w:?} γ {g}");
            }
        }
        for w in GAMMAS.windows(2) {
            for &b in &BETAS[..6] {
                assert!(g1(b, w[1]) >= g1(b, w[0]), "γ {w:?} β {b}");
            }
        }
    }
}
