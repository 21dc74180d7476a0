//! Cement bond networks (paper sections 3.2–3.3, Appendix B; docs/saturation.md).
//!
//! A [`BondNetwork`] is what the moduli solver consumes: bonds between kept grains (rattlers
//! and islands removed), each with its branch vector and its four stiffnesses in internal
//! units ([`crate::units`]). The uncemented reference (Hertz-Mindlin contacts) uses the same
//! type with zero angular stiffnesses.

use crate::bond::BondGeometry;
use serde::{Deserialize, Serialize};

pub mod cementation;
pub mod prune;
pub mod reference;
pub mod saturation;
pub mod stats;

pub use cementation::{CurvePoint, NetworkBuilder, build};
pub use reference::contact_network;
pub use stats::NetworkStats;

/// How cement is placed (section 2.1, Fig. 1).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Morphology {
    /// Bridging cementation: every pair with surface gap h < h0 gets a cylinder of radius a.
    Bridging {
        /// α = a/R, dimensionless (paper: 0.06–0.6).
        alpha: f64,
        /// Bonding range h0, in units of the diameter d (paper: 0–0.1).
        h0_d: f64,
    },
    /// Grain coating: a layer of thickness Δ on every grain; pairs with h < 2Δ are bonded
    /// with radius from eq. (14), contacts with a_0 from eq. (15).
    Coating {
        /// Δ/R, dimensionless (paper: 1e-3–0.055).
        delta: f64,
    },
}

/// One bond of the network.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Bond {
    /// Grain indices into the pack (i < j).
    pub i: u32,
    pub j: u32,
    /// Branch vector from the centre of i to the centre of j (minimum image), in R.
    pub branch: [f64; 3],
    /// Geometry before cementation (contact radius b or gap h_m, in R).
    pub geometry: BondGeometry,
    /// Radius over which the bond acts, in R (after the b ≥ a rule).
    pub a: f64,
    /// Normal stiffness, Ẽ_g R.
    pub kn: f64,
    /// Tangential stiffness, Ẽ_g R.
    pub kt: f64,
    /// Rolling stiffness, Ẽ_g R³.
    pub kr: f64,
    /// Pivoting stiffness, Ẽ_g R³.
    pub kp: f64,
    /// Pre-cementation normal contact force, Ẽ_g R² (0 for gap bonds).
    pub f_n: f64,
    /// Pre-cementation tangential contact force, Ẽ_g R² (0 for gap bonds or if unknown).
    pub f_t: [f64; 3],
    /// The bond model extrapolated for this bond.
    pub extrapolated: bool,
}

/// A bond network on a periodic pack, after pruning.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BondNetwork {
    /// Number of grains in the pack, N (kept or not).
    pub n_grains: usize,
    /// Cell side L, in R.
    pub cell: f64,
    /// `kept[g]`: grain g belongs to the main rigid cluster (not a rattler, not on an island).
    pub kept: Vec<bool>,
    /// Bonds between kept grains only.
    pub bonds: Vec<Bond>,
}

impl BondNetwork {
    /// Number of kept grains.
    pub fn n_kept(&self) -> usize {
        self.kept.iter().filter(|&&k| k).count()
    }
    /// Fraction of grains removed by pruning, x₁ (section 3.2), dimensionless.
    pub fn x1(&self) -> f64 {
        if self.n_grains == 0 {
            0.0
        } else {
            1.0 - self.n_kept() as f64 / self.n_grains as f64
        }
    }
    /// Coordination number z = 2 N_bonds / N (section 3.2).
    pub fn z(&self) -> f64 {
        if self.n_grains == 0 {
            0.0
        } else {
            2.0 * self.bonds.len() as f64 / self.n_grains as f64
        }
    }
    /// Rattler-corrected coordination number z* = z/(1-x₁) (eq. 17, section 3.2).
    pub fn z_star(&self) -> f64 {
        let k = self.n_kept();
        if k == 0 {
            0.0
        } else {
            2.0 * self.bonds.len() as f64 / k as f64
        }
    }
    /// Cell volume V = L³, in R³.
    pub fn volume(&self) -> f64 {
        self.cell.powi(3)
    }

    /// Set the angular stiffnesses for coefficient `c0` (eq. 13), dimensionless:
    /// k_r = c0 a² k_n, k_p = c0 a² k_t ([`crate::bond::angular_stiffness`], as in
    /// [`crate::bond::bond_stiffness`]). k_n, k_t and a do not depend on c0, so the network
    /// becomes the one [`NetworkBuilder::build`] makes at this c0, bit for bit
    /// (tests/solver/solver_warm.rs): a c0 move of the engine needs no rebuild.
    pub fn set_c0(&mut self, c0: f64) {
        for b in &mut self.bonds {
            b.kr = crate::bond::angular_stiffness(c0, b.a, b.kn);
            b.kp = crate::bond::angular_stiffness(c0, b.a, b.kt);
        }
    }
}
