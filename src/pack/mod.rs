//! Periodic packs of identical spheres (paper section 3.1).
//!
//! A [`Pack`] is the state before cementation: a cubic periodic cell, grain centres, and the
//! force-carrying contacts with their forces (from DEM, or from Hertz overlaps for imports).
//! Positions and lengths are in units of the grain radius R, forces in Ẽ_g R²
//! ([`crate::units`]); [`PackMeta`] carries the SI scales.

use crate::material::Grain;
use crate::units::Scales;
use serde::{Deserialize, Serialize};

/// One force-carrying contact before cementation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Contact {
    /// Grain indices, `i < j`.
    pub i: u32,
    pub j: u32,
    /// Normal contact force F_N ≥ 0, in Ẽ_g R² (compressive positive).
    pub f_n: f64,
    /// Tangential contact force vector F_T (⊥ to the normal), in Ẽ_g R²; zero if unknown.
    pub f_t: [f64; 3],
}

/// Where a pack comes from and the physical scales it was made at.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PackMeta {
    /// Assembly protocol: "A", "B", "C", "D", "L", or e.g. "lammps" for imports.
    pub protocol: String,
    /// Confining pressure at equilibrium, Pa.
    pub pressure_pa: f64,
    /// Grain radius R, m.
    pub radius_m: f64,
    /// Grain material of the DEM run.
    pub grain: Grain,
    /// Friction coefficient during assembly (dimensionless).
    pub friction_assembly: f64,
    /// Friction coefficient at the end of assembly (dimensionless).
    pub friction_final: f64,
    /// RNG seed of the assembly (0 if unknown).
    pub seed: u64,
    /// Program and version that made the pack, e.g. "cempack-dem 0.1.0" or "LAMMPS dump".
    pub generator: String,
    /// Free-form origin note (file name, paper state …).
    pub source: String,
}

impl PackMeta {
    /// Stiffness number κ = (Ẽ_g/P)^(2/3) (eq. 16).
    pub fn kappa(&self) -> f64 {
        self.grain.kappa(self.pressure_pa)
    }
    /// The SI scales of this pack.
    pub fn scales(&self) -> Scales {
        Scales {
            radius_m: self.radius_m,
            e_tilde_pa: self.grain.e_tilde_pa(),
        }
    }
}

/// A periodic cubic pack of N identical spheres of radius R (= 1 internally).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pack {
    /// Cell side L, in R.
    pub cell: f64,
    /// Grain centres, in R, each coordinate in [0, cell).
    pub positions: Vec<[f64; 3]>,
    /// Force-carrying contacts (i < j), forces in Ẽ_g R².
    pub contacts: Vec<Contact>,
    /// Provenance and scales.
    pub meta: PackMeta,
}

impl Pack {
    /// Number of grains N.
    pub fn n(&self) -> usize {
        self.positions.len()
    }
    /// Solid fraction Φ = N (4/3)π R³ / L³, dimensionless.
    pub fn solid_fraction(&self) -> f64 {
        self.n() as f64 * 4.0 / 3.0 * std::f64::consts::PI / self.cell.powi(3)
    }
    /// Minimum-image vector from grain `i` to grain `j`, in R.
    pub fn branch(&self, i: usize, j: usize) -> [f64; 3] {
        let (p, q) = (self.positions[i], self.positions[j]);
        let mut d = [0.0; 3];
        for k in 0..3 {
            let mut x = q[k] - p[k];
            x -= self.cell * (x / self.cell).round();
            d[k] = x;
        }
        d
    }
}
