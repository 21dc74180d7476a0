//! Stiffness of one cement bond (paper section 2, Appendix A; docs/bond-model.md).
//!
//! A bond of radius `a` (in R) joins two grains either at a precompressed contact of Hertz
//! radius `b` or across a surface gap `h_m`. Its normal and tangential stiffnesses are the
//! rigid-punch values (eqs. 7, 11) divided by a correction that depends on two dimensionless
//! numbers only: β (β_n or β_t, eqs. 6, 10) and the shape number γ = h_m R/a² or δ = b/a.
//! Three interchangeable [`BondModel`]s compute that correction:
//! [`fit::FitModel`] (Appendix A), `slab` (the bond problem solved numerically) and `table`
//! (slab results tabulated and interpolated). [`report`] is one bond as `cempack bond` reports it.

pub mod elliptic;
pub mod fit;
pub mod report;
pub mod slab;
pub mod table;

use crate::material::Materials;
use serde::{Deserialize, Serialize};

/// Geometry of one bond before cementation, lengths in R.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum BondGeometry {
    /// Precompressed contact (Fig. 2a): Hertz contact radius `b` ≥ 0, in R.
    Contact { b: f64 },
    /// Distant grains (Fig. 2b): surface gap `h_m` ≥ 0, in R.
    Gap { h_m: f64 },
}

/// Dimensionless shape number of a bond.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// γ = h_m R / a² (gap bonds, Appendix A "distant grains").
    Gamma(f64),
    /// δ = b / a ∈ [0, 1] (precompressed contacts, Appendix A).
    Delta(f64),
}

impl Shape {
    /// The shape number of `geometry` for a bond of radius `a` (in R).
    ///
    /// A contact with b ≥ a is already bonded over radius b (docs/bond-model.md, "Reading the paper"): it is
    /// δ = 1 (a rigid punch of radius b); [`effective_radius`] gives that radius.
    pub fn of(geometry: BondGeometry, a: f64) -> Shape {
        match geometry {
            BondGeometry::Contact { b } => Shape::Delta((b / a).min(1.0)),
            BondGeometry::Gap { h_m } => Shape::Gamma(h_m / (a * a)),
        }
    }
}

/// Radius over which a bond acts, in R: `a`, or `b` for a contact whose Hertz radius
/// already exceeds the cement radius (docs/bond-model.md: treated as δ = 1 with a := b).
pub fn effective_radius(geometry: BondGeometry, a: f64) -> f64 {
    match geometry {
        BondGeometry::Contact { b } if b > a => b,
        _ => a,
    }
}

/// A stiffness ratio k/k^R (dimensionless) and whether the model extrapolated to get it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ratio {
    /// k_n/k_n^R or k_t/k_t^R, dimensionless, in (0, 1] for a physical model.
    pub value: f64,
    /// True when (β, shape) lies outside the model's validity range.
    pub extrapolated: bool,
}

/// Which bond model to use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum BondModelKind {
    /// Rigid punch corrected by the Appendix A fits (fast, ±5 % per the paper).
    #[default]
    Fit,
    /// The bond problem of section 4 solved numerically (accurate path).
    Slab,
    /// Slab results tabulated over (β, γ) and (β, δ) and interpolated (fast path of slab).
    Table,
}

impl BondModelKind {
    /// The model of this kind, ready to share between threads: the fit, the default slab
    /// ([`slab::SlabModel::default`], relative error ≤ 1e-4), or the process-wide table
    /// ([`table::TableModel::shared`], built on first use).
    pub fn build(self) -> std::sync::Arc<dyn BondModel> {
        match self {
            BondModelKind::Fit => std::sync::Arc::new(fit::FitModel),
            BondModelKind::Slab => std::sync::Arc::new(slab::SlabModel::default()),
            BondModelKind::Table => table::TableModel::shared(),
        }
    }

    /// Parse a lowercase name ("fit", "slab", "table").
    pub fn parse(name: &str) -> Option<BondModelKind> {
        [
            BondModelKind::Fit,
            BondModelKind::Slab,
            BondModelKind::Table,
        ]
        .into_iter()
        .find(|k| k.name() == name)
    }

    /// Lowercase name as in the CLI and presets.
    pub fn name(self) -> &'static str {
        match self {
            BondModelKind::Fit => "fit",
            BondModelKind::Slab => "slab",
            BondModelKind::Table => "table",
        }
    }
}

/// A bond model: the correction to the rigid punch as a function of β and shape.
///
/// Implementations are universal functions of these dimensionless numbers, so they are
/// shared between threads and built once.
pub trait BondModel: Send + Sync {
    /// Which model this is.
    fn kind(&self) -> BondModelKind;
    /// k_n / k_n^R for β_n (eq. 6) and `shape`.
    fn normal_ratio(&self, beta_n: f64, shape: Shape) -> Ratio;
    /// k_t / k_t^R for β_t (eq. 10) and `shape`.
    fn tangential_ratio(&self, beta_t: f64, shape: Shape) -> Ratio;
    /// Both ratios of one bond, (normal, tangential); models override it to share the work
    /// that depends on the shape only (this is the per-bond fast path).
    fn ratios(&self, beta_n: f64, beta_t: f64, shape: Shape) -> (Ratio, Ratio) {
        (
            self.normal_ratio(beta_n, shape),
            self.tangential_ratio(beta_t, shape),
        )
    }
}

/// All four stiffnesses of one bond, internal units (see [`crate::units`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BondStiffness {
    /// Radius over which the bond acts, in R ([`effective_radius`]).
    pub a: f64,
    /// Normal stiffness k_n, Ẽ_g R (eq. 1).
    pub kn: f64,
    /// Tangential stiffness k_t, Ẽ_g R (eq. 2).
    pub kt: f64,
    /// Rolling stiffness k_r = c0 a² k_n, Ẽ_g R³ (eq. 13).
    pub kr: f64,
    /// Pivoting stiffness k_p = c0 a² k_t, Ẽ_g R³ (eq. 13).
    pub kp: f64,
    /// True if the model extrapolated outside its validity range.
    pub extrapolated: bool,
}

/// Stiffnesses of a bond of radius `a` (in R) with `geometry`, between grains of
/// `materials`, with angular coefficient `c0` (eq. 13, dimensionless).
///
/// k_n = Ẽ_g a · (k_n/k_n^R)  (eq. 7), k_t = E*_g a · (k_t/k_t^R)  (eq. 11),
/// k_r = c0 a² k_n, k_p = c0 a² k_t (eq. 13). In internal units Ẽ_g = R = 1.
pub fn bond_stiffness(
    model: &dyn BondModel,
    materials: &Materials,
    a: f64,
    geometry: BondGeometry,
    c0: f64,
) -> BondStiffness {
    let a_eff = effective_radius(geometry, a);
    let shape = Shape::of(geometry, a_eff);
    let (rn, rt) = model.ratios(materials.beta_n(a_eff), materials.beta_t(a_eff), shape);
    let kn = a_eff * rn.value;
    let kt = materials.e_star_over_e_tilde() * a_eff * rt.value;
    BondStiffness {
        a: a_eff,
        kn,
        kt,
        kr: angular_stiffness(c0, a_eff, kn),
        kp: angular_stiffness(c0, a_eff, kt),
        extrapolated: rn.extrapolated || rt.extrapolated,
    }
}

/// Angular stiffness of eq. (13), Ẽ_g R³: k_r = c0 a² k_n from the normal stiffness `k`
/// = k_n (rolling), k_p = c0 a² k_t from `k` = k_t (pivoting); `a` in R, `k` in Ẽ_g R,
/// `c0` dimensionless. The one place eq. (13) is written: the builder, the engine's c0
/// moves ([`crate::network::BondNetwork::set_c0`]) and its references all call it, so a
/// network rescaled to a new c0 equals the one built at that c0 bit for bit.
pub fn angular_stiffness(c0: f64, a: f64, k: f64) -> f64 {
    c0 * a * a * k
}

/// Rigid-punch stiffnesses of a bond acting over radius `a` (in R) between grains of
/// `materials`, internal units: k_n^R = Ẽ_g a (eq. 7), k_t^R = E*_g a (eq. 11), and the
/// angular stiffnesses of eq. (13) on them, k_r = c0 a² k_n^R, k_p = c0 a² k_t^R.
///
/// This is the limit β → 0 of every [`BondModel`] (a cement that does not deform), not the
/// paper's stiff-cement reference of Fig. 14, which runs the bond model with a cement as
/// stiff as the grain ([`Materials::with_stiff_cement`]); docs/bond-model.md compares them.
pub fn rigid_punch(materials: &Materials, a: f64, c0: f64) -> BondStiffness {
    let kn = a;
    let kt = materials.e_star_over_e_tilde() * a;
    BondStiffness {
        a,
        kn,
        kt,
        kr: angular_stiffness(c0, a, kn),
        kp: angular_stiffness(c0, a, kt),
        extrapolated: false,
    }
}

/// Rigid-limit angular coefficient c0 = (4-2ν_g)/3 implied by eq. (12), dimensionless.
pub fn c0_rigid(nu_g: f64) -> f64 {
    (4.0 - 2.0 * nu_g) / 3.0
}

/// Contact radius b (in R) of two identical Hertz spheres pressed by normal force `f_n`
/// (in Ẽ_g R²): b = (3 F_N R / (4 Ẽ_g))^(1/3) (docs/bond-model.md, "Reading the paper").
pub fn hertz_radius_from_force(f_n: f64) -> f64 {
    (0.75 * f_n.max(0.0)).cbrt()
}

/// Contact radius b (in R) of two identical spheres with overlap `h` (in R):
/// b = sqrt(R h / 2) (docs/bond-model.md, "Reading the paper").
pub fn hertz_radius_from_overlap(h: f64) -> f64 {
    (0.5 * h.max(0.0)).sqrt()
}

/// Coating-bond radius a (in R) for a gap `h_m` < 2Δ (eq. 14), lengths in R:
/// a = sqrt((2Δ - h_m)R + Δ² - h_m²/4). Returns 0 when h_m ≥ 2Δ.
pub fn coating_radius(delta: f64, h_m: f64) -> f64 {
    let s = (2.0 * delta - h_m) + delta * delta - 0.25 * h_m * h_m;
    if h_m >= 2.0 * delta || s <= 0.0 {
        0.0
    } else {
        s.sqrt()
    }
}

/// Coating-bond radius at a contact, a_0 = sqrt(2ΔR + Δ²) in R (eq. 15).
pub fn coating_radius_contact(delta: f64) -> f64 {
    (2.0 * delta + delta * delta).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coating_radius_at_zero_gap_is_a0() {
        for d in [1e-3, 0.01, 0.055] {
            let a = coating_radius(d, 0.0);
            assert!((a - coating_radius_contact(d)).abs() < 1e-12);
        }
        // Paper section 3.2: Δ/R from 1e-3 to 0.055 gives a_0 from 0.0447 R to 0.336 R.
        assert!((coating_radius_contact(1e-3) - 0.0447).abs() < 1e-4);
        assert!((coating_radius_contact(0.055) - 0.336).abs() < 1e-3);
        assert_eq!(coating_radius(0.01, 0.02), 0.0);
    }

    #[test]
    fn hertz_radius_from_force_and_overlap_agree() {
        // F_N = (Ẽ sqrt(d)/3) h^{3/2} with d = 2 in units of R, Ẽ = 1.
        let h: f64 = 2.7e-4 * 2.0;
        let f = 2f64.sqrt() / 3.0 * h.powf(1.5);
        let b1 = hertz_radius_from_force(f);
        let b2 = hertz_radius_from_overlap(h);
        assert!((b1 - b2).abs() < 1e-12 * b2.max(1.0), "{b1} {b2}");
    }

    #[test]
    fn rigid_punch_is_the_small_beta_limit_of_the_fit() {
        // G_c × 10⁴: β_n ≈ 2e-5 at α = 0.2, so the fit's correction is within its β → 0 error.
        let mut m = Materials::HYDRATE;
        m.cement.shear_pa *= 1e4;
        let g = BondGeometry::Contact { b: 0.0 };
        let r = rigid_punch(&m, 0.2, 1.0);
        let f = bond_stiffness(&fit::FitModel, &m, 0.2, g, 1.0);
        assert_eq!((r.kn, r.a), (0.2, 0.2));
        assert!((r.kt / r.kn - m.grain.rigid_kt_over_kn()).abs() < 1e-12);
        assert!((r.kr - 0.04 * r.kn).abs() < 1e-15 && (r.kp - 0.04 * r.kt).abs() < 1e-15);
        assert!((f.kn / r.kn - 1.0).abs() < 0.03, "{}", f.kn / r.kn);
        assert!((f.kt / r.kt - 1.0).abs() < 0.03, "{}", f.kt / r.kt);
    }

    #[test]
    fn contact_wider_than_cement_is_a_rigid_punch_of_radius_b() {
        let m = Materials::HYDRATE;
        let s = bond_stiffness(
            &fit::FitModel,
            &m,
            0.05,
            BondGeometry::Contact { b: 0.08 },
            1.0,
        );
        assert_eq!(s.a, 0.08);
        assert!(s.kn <= 0.08 * (1.0 + 1e-2));
    }
}
