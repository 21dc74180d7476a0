//! The stiffness of one bond as `cempack bond` reports it (and the Python package's `bond`,
//! element by element): the bond model's corrections at (β, γ) or (β, δ), with every input
//! checked (names as on the command line).

use super::{BondModel, BondModelKind, Shape, c0_rigid};
use crate::catalogue::Param;
use crate::error::{Error, Result};
use crate::material::Materials;
use serde::Serialize;

/// One bond to evaluate: its radius, its shape, c0 and the materials (SI), unchecked.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BondQuery {
    /// Bond radius α = a/R, dimensionless (> 0).
    pub alpha: f64,
    /// Gap bond: γ = h_m R/a² ≥ 0 (exclusive with `b_over_a`).
    pub gamma: Option<f64>,
    /// Precompressed contact: δ = b/a ∈ [0, 1], the Hertz contact radius over the bond
    /// radius (Appendix A's δ; exclusive with `gamma`).
    pub b_over_a: Option<f64>,
    /// Angular coefficient c0 of eq. (13), k_r = c0 a² k_n, dimensionless (≥ 0).
    pub c0: f64,
    pub materials: Materials,
}

/// The result of `cempack bond`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BondReport {
    pub model: &'static str,
    pub alpha: f64,
    pub gamma: Option<f64>,
    /// δ = b/a of a precompressed contact (the value of --b-over-a).
    pub delta: Option<f64>,
    pub c0: f64,
    /// Rigid-punch angular coefficient (4−2ν_g)/3 (eq. 12), for comparison with `c0`.
    pub c0_rigid: f64,
    /// Λ_n (eq. 6), dimensionless.
    pub lambda_n: f64,
    /// Λ_t (1 − ν_g/2) (eq. 10), dimensionless.
    pub lambda_t_eff: f64,
    /// β_n, β_t (eqs. 6, 10), dimensionless.
    pub beta_n: f64,
    pub beta_t: f64,
    /// k_n/k_n^R, k_t/k_t^R: the corrections to the rigid punch (eqs. 7, 11).
    pub kn_over_knr: f64,
    pub kt_over_ktr: f64,
    pub kt_over_kn: f64,
    /// k_r/(k_n a²) = c0 (eq. 13).
    pub kr_over_kn_a2: f64,
    /// k_n in N/m per metre of grain radius (k_n / R), i.e. Ẽ_g a (k_n/k_n^R) / R, Pa.
    pub kn_over_r_pa: f64,
    /// The bond model extrapolated beyond its validity range.
    pub extrapolated: bool,
}

/// The bond model named `name` (fit, slab or table).
pub fn model_kind(name: &str) -> Result<BondModelKind> {
    BondModelKind::parse(name)
        .ok_or_else(|| Error::param("model", name, "must be fit, slab or table"))
}

fn finite(name: &str, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::param(name, v, "must be a finite number"))
    }
}

/// The shape number of `q`: exactly one of γ ≥ 0 and δ = b/a ∈ [0, 1].
fn shape(q: &BondQuery) -> Result<Shape> {
    match (q.gamma, q.b_over_a) {
        (Some(_), Some(_)) => Err(Error::param(
            "gamma",
            "and --b-over-a",
            "give only one of --gamma and --b-over-a",
        )),
        (None, None) => Err(Error::param(
            "gamma/b-over-a",
            "none",
            "give --gamma G (gap bond) or --b-over-a D (precompressed contact)",
        )),
        (Some(g), None) => {
            let g = finite("gamma", g)?;
            if g < 0.0 {
                return Err(Error::param(
                    "gamma",
                    g,
                    "the gap number h_m R/a² must be ≥ 0",
                ));
            }
            Ok(Shape::Gamma(g))
        }
        (None, Some(d)) => {
            let d = finite("b-over-a", d)?;
            if !(0.0..=1.0).contains(&d) {
                return Err(Error::param(
                    "b-over-a",
                    d,
                    "δ = b/a must lie in [0, 1] (b > a is a rigid punch of radius b: use --alpha b/R --b-over-a 1)",
                ));
            }
            Ok(Shape::Delta(d))
        }
    }
}

/// The report of bond `q` with `model` (of kind `kind`, built once by the caller for many
/// bonds): checks α, the shape, the materials and c0 against the catalogue's ranges, in that
/// order.
pub fn report(kind: BondModelKind, model: &dyn BondModel, q: &BondQuery) -> Result<BondReport> {
    // The catalogue's ranges and messages, as for a scenario: one validator.
    let alpha = q.alpha;
    Param::Alpha.check(alpha)?;
    let shape = shape(q)?;
    let m = q.materials;
    m.validate()?;
    let c0 = q.c0;
    Param::C0.check(c0)?;
    let (beta_n, beta_t) = (m.beta_n(alpha), m.beta_t(alpha));
    let rn = model.normal_ratio(beta_n, shape);
    let rt = model.tangential_ratio(beta_t, shape);
    Ok(BondReport {
        model: kind.name(),
        alpha,
        gamma: q.gamma,
        delta: q.b_over_a,
        c0,
        c0_rigid: c0_rigid(m.grain.poisson),
        lambda_n: m.lambda_n(),
        lambda_t_eff: m.lambda_t_eff(),
        beta_n,
        beta_t,
        kn_over_knr: rn.value,
        kt_over_ktr: rt.value,
        kt_over_kn: m.e_star_over_e_tilde() * rt.value / rn.value,
        kr_over_kn_a2: c0,
        kn_over_r_pa: m.grain.e_tilde_pa() * alpha * rn.value,
        extrapolated: rn.extrapolated || rt.extrapolated,
    })
}
