//! Appendix A fits: k = k^R / g, with g₁(β, γ) for distant grains (eqs. A.1–A.4) and
//! g₂(β, δ) for precompressed contacts (eqs. A.5–A.7).
//!
//! Validity stated by the paper: β ≤ 30 and γ ≤ 750 for g₁ (error < 5 %), β ≤ 35 and
//! δ ≤ 1 for g₂ (error < 4 % normal, < 3 % tangential). Outside, the value is still
//! returned but flagged as extrapolated.

use super::{BondModel, BondModelKind, Ratio, Shape};

/// Largest β for which g₁ is valid (Appendix A; the transcription reads "β = ≤ 30").
pub const G1_BETA_MAX: f64 = 30.0;
/// Largest γ = h_m R/a² for which g₁ is valid (Appendix A).
pub const G1_GAMMA_MAX: f64 = 750.0;
/// Largest β for which g₂ is valid (Appendix A).
pub const G2_BETA_MAX: f64 = 35.0;

/// Constant term of c₁ᵗ(γ) = 0.9705 + C1T_GAMMA_COEF γ^0.0910 (eq. A.4).
pub const C1T_CONST: f64 = 0.9705;
/// Coefficient of γ^0.0910 in c₁ᵗ (eq. A.4). The transcription prints 0.7682; that value
/// breaks the rigid-punch limit (g₁ → 1 as β → 0 for every γ, as c₁ⁿ does) and makes k_t
/// jump by 40 % as γ leaves 0. A dropped zero: 0.07682 (docs/bond-model.md, "Reading the paper").
pub const C1T_GAMMA_COEF: f64 = 0.07682;

/// γ^p = exp(p ln γ) for p > 0 from `ln_g` = ln γ (−∞ for γ = 0 gives 0^p = 0).
#[inline]
fn pow_ln(ln_g: f64, p: f64) -> f64 {
    (p * ln_g).exp()
}

/// ln γ, with ln 0 = −∞ (so that [`pow_ln`] gives 0^p = 0).
#[inline]
fn ln0(gamma: f64) -> f64 {
    if gamma <= 0.0 {
        f64::NEG_INFINITY
    } else {
        gamma.ln()
    }
}

/// g₁ⁿ(β, γ), eqs. (A.2), (A.3).
pub fn g1_normal(beta: f64, gamma: f64) -> f64 {
    g1_normal_ln(beta, gamma, ln0(gamma))
}

/// g₁ⁿ with ln γ precomputed.
#[inline]
fn g1_normal_ln(beta: f64, gamma: f64, lg: f64) -> f64 {
    let c = 0.9769 + 0.0607 * pow_ln(lg, 0.0959);
    let d = 0.1147 + 0.4051 * gamma;
    let e = -0.0054 + 0.0036 * pow_ln(lg, 0.0869);
    let h = 0.00009 - 0.00006 * pow_ln(lg, 0.1060);
    c + beta * (d + beta * (e + beta * h))
}

/// g₁ᵗ(β, γ), eqs. (A.2), (A.4) with the corrected [`C1T_GAMMA_COEF`].
pub fn g1_tangential(beta: f64, gamma: f64) -> f64 {
    g1_tangential_ln(beta, gamma, ln0(gamma))
}

/// g₁ᵗ with ln γ precomputed.
#[inline]
fn g1_tangential_ln(beta: f64, gamma: f64, lg: f64) -> f64 {
    let c = C1T_CONST + C1T_GAMMA_COEF * pow_ln(lg, 0.0910);
    let d = 0.1356 + 0.4765 * gamma;
    let e = -0.0073 + 0.0052 * pow_ln(lg, 0.0731);
    let h = 0.00013 - 0.00009 * pow_ln(lg, 0.0794);
    c + beta * (d + beta * (e + beta * h))
}

/// g₂ⁿ(β, δ), eqs. (A.5), (A.6).
pub fn g2_normal(beta: f64, delta: f64) -> f64 {
    let c = cubic([1.0037, -0.4542, 0.7588, -0.3034], delta);
    let d = cubic([0.1638, 0.7295, -1.7095, 0.8134], delta);
    let e = cubic([0.7216, -1.2590, 1.1270, -0.2670], delta);
    c + d * beta.max(0.0).powf(e)
}

/// g₂ᵗ(β, δ), eqs. (A.5), (A.7).
pub fn g2_tangential(beta: f64, delta: f64) -> f64 {
    let c = cubic([0.9974, -0.1447, 0.1980, -0.0461], delta);
    let d = cubic([0.2086, 0.2350, -0.8396, 0.3906], delta);
    let e = cubic([0.7048, -0.6034, 0.0604, 0.2614], delta);
    c + d * beta.max(0.0).powf(e)
}

fn cubic(c: [f64; 4], x: f64) -> f64 {
    c[0] + x * (c[1] + x * (c[2] + x * c[3]))
}

/// The Appendix A fit model (the fast path; ~20 ns per bond).
#[derive(Clone, Copy, Debug, Default)]
pub struct FitModel;

impl FitModel {
    fn ratio(beta: f64, shape: Shape, g1: fn(f64, f64) -> f64, g2: fn(f64, f64) -> f64) -> Ratio {
        match shape {
            Shape::Gamma(gamma) => Ratio {
                value: 1.0 / g1(beta, gamma),
                extrapolated: beta > G1_BETA_MAX || gamma > G1_GAMMA_MAX,
            },
            Shape::Delta(delta) => Ratio {
                value: 1.0 / g2(beta, delta),
                extrapolated: beta > G2_BETA_MAX || delta > 1.0,
            },
        }
    }
}

impl BondModel for FitModel {
    fn kind(&self) -> BondModelKind {
        BondModelKind::Fit
    }
    fn normal_ratio(&self, beta_n: f64, shape: Shape) -> Ratio {
        Self::ratio(beta_n, shape, g1_normal, g2_normal)
    }
    fn tangential_ratio(&self, beta_t: f64, shape: Shape) -> Ratio {
        Self::ratio(beta_t, shape, g1_tangential, g2_tangential)
    }
    /// One ln γ shared by both g₁ (the per-bond fast path).
    fn ratios(&self, beta_n: f64, beta_t: f64, shape: Shape) -> (Ratio, Ratio) {
        match shape {
            Shape::Gamma(gamma) => {
                let lg = ln0(gamma);
                let ex = |b: f64| b > G1_BETA_MAX || gamma > G1_GAMMA_MAX;
                (
                    Ratio {
                        value: 1.0 / g1_normal_ln(beta_n, gamma, lg),
                        extrapolated: ex(beta_n),
                    },
                    Ratio {
                        value: 1.0 / g1_tangential_ln(beta_t, gamma, lg),
                        extrapolated: ex(beta_t),
                    },
                )
            }
            Shape::Delta(_) => (
                self.normal_ratio(beta_n, shape),
                self.tangential_ratio(beta_t, shape),
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rigid_limit_for_every_gamma() {
        // docs/bond-model.md: g₁ → ~1 as β → 0 for γ in [0, 750]; fits are good to a few %.
        for &g in &[0.0, 1e-3, 0.1, 1.0, 10.0, 100.0, 750.0] {
            let n = 1.0 / g1_normal(0.0, g);
            let t = 1.0 / g1_tangential(0.0, g);
            assert!((n - 1.0).abs() < 0.1, "γ={g}: k_n/k_n^R={n}");
            assert!((t - 1.0).abs() < 0.1, "γ={g}: k_t/k_t^R={t}");
        }
    }

    #[test]
    fn g2_tends_to_one_as_delta_tends_to_one() {
        for &b in &[0.0, 1.0, 5.0, 10.0, 35.0] {
            assert!(
                (g2_normal(b, 1.0) - 1.0).abs() < 0.02,
                "β={b}: {}",
                g2_normal(b, 1.0)
            );
            assert!((g2_tangential(b, 1.0) - 1.0).abs() < 0.02);
        }
    }

    #[test]
    fn thirty_percent_below_rigid_at_alpha_06_touching() {
        // Section 3.3: k_n about 30 % below k_n^R at α = 0.6 for barely touching grains.
        // g₁(γ = 0) gives 32 %; g₂(δ = 0), which should describe the same bond, gives 37 %
        // (the two fit families disagree, docs/bond-model.md).
        let m = crate::material::Materials::HYDRATE;
        let r = FitModel
            .normal_ratio(m.beta_n(0.6), Shape::Gamma(0.0))
            .value;
        assert!((r - 0.7).abs() < 0.05, "k_n/k_n^R = {r}");
        let r2 = FitModel
            .normal_ratio(m.beta_n(0.6), Shape::Delta(0.0))
            .value;
        assert!((r2 - 0.63).abs() < 0.01, "g₂ family: k_n/k_n^R = {r2}");
    }
}
