//! Which bonds carry the load: the force and moment in every bond of a solved network under
//! one macroscopic strain, their statistics, and the pack with its bonds written for 3D
//! viewers (`export`).
//!
//! # Forces from the solution (paper section 3.4, eqs. 1–3)
//! The moduli solve already holds, for each of the 6 unit Voigt strains, the fluctuating
//! translation ũ and rotation θ of every kept grain. A [`Load`] is a combination of those
//! strains, so its grain motions are the same combination: no further solve. With the
//! solver's kinematics (`solver::assembly`: branch vector r from i to j, minimum image,
//! n = r/|r|, lever arm ℓ = |r|/2 on each side), the relative displacement and rotation
//! at the contact are δu = ε r + ũ_j − ũ_i + ℓ n × (θ_i + θ_j) and Δθ = θ_j − θ_i, and
//! the bond acts on grain j with
//!
//! - the force F = −[k_n (δu·n) n + k_t (δu − (δu·n) n)], split into the normal force
//!   f_n = F·n (**positive in compression**: F pushes j away from i) and the tangential
//!   force f_t = F − f_n n;
//! - the couple M = −[k_p (Δθ·n) n + k_r (Δθ − (Δθ·n) n)], split into the twisting
//!   moment M·n (k_p) and the rolling moment M − (M·n) n (k_r);
//!
//! and on grain i with −F and −M. These are exactly the forces whose work is the energy
//! the stiffness matrix is assembled from, so they balance at every grain to the solver's
//! residual ([`grain_balance`]) and their volume average (1/V) Σ r ⊗ F is the stress
//! C·ε of the reported tensor ([`stress`]).
//!
//! # Units
//! Forces and moments are **per unit macroscopic strain** of the load (the load's
//! normalisation is in [`Load::strain`]): inside the engine in Ẽ_g R² and Ẽ_g R³ per unit
//! strain, in N and N·m per unit strain at the edges ([`ForceStats`], the CSV and the 3D
//! files). The response is linear: the forces at a strain of 10⁻⁵ are 10⁻⁵ times these.
//! For the cemented bonds a negative f_n is tension in the cement; for the uncemented
//! contacts it is an incremental force that unloads the contact (which stays closed as long
//! as the decrease is smaller than its force before the strain).

pub mod export;
mod forces;
mod stats;

pub use forces::{BondForce, bond_forces, grain_balance, stress};
pub use stats::{BIN_WIDTH, ForceReport, ForceStats};

use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};

/// A macroscopic strain under which bond forces are computed, each normalised to one unit of
/// strain ([`Load::strain`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Load {
    /// Isotropic compression of unit volumetric strain: ε = −(1/3) I. Its conjugate stress
    /// is the pressure p = −tr σ / 3, which equals K for an isotropic tensor.
    Isotropic,
    /// Pure shear in the xy plane of unit (engineering) shear strain: ε_xx = ½, ε_yy = −½,
    /// i.e. γ = 1 on the axes at 45°. A deviatoric strain: its conjugate stress
    /// τ = (σ_xx − σ_yy)/2 equals G for an isotropic tensor. (The reported G is the
    /// isotropic projection: the mean of this reading over five orthogonal deviatoric
    /// strains.)
    Shear,
    /// One of the six unit Voigt strains of the solve, 0..6 = xx, yy, zz, yz, xz, xy
    /// (extension +1, or engineering shear γ = 1). Its conjugate stress is σ_m = C_mm.
    Voigt(usize),
}

/// The names of the Voigt components, in Voigt order.
const VOIGT_NAMES: [&str; 6] = ["xx", "yy", "zz", "yz", "xz", "xy"];

impl Load {
    /// Every load, as offered to users: isotropic, shear, then the six Voigt strains.
    pub const ALL: [Load; 8] = [
        Load::Isotropic,
        Load::Shear,
        Load::Voigt(0),
        Load::Voigt(1),
        Load::Voigt(2),
        Load::Voigt(3),
        Load::Voigt(4),
        Load::Voigt(5),
    ];

    /// "isotropic", "shear", or the Voigt component ("xx", …, "xy").
    pub fn name(self) -> &'static str {
        match self {
            Load::Isotropic => "isotropic",
            Load::Shear => "shear",
            Load::Voigt(m) => VOIGT_NAMES[m.min(5)],
        }
    }

    /// The load named `s` (one of [`Load::name`]); a one-line error listing the names
    /// otherwise, for the flag or field `what`.
    pub fn parse(what: &str, s: &str) -> Result<Load> {
        Load::ALL
            .into_iter()
            .find(|l| l.name() == s)
            .ok_or_else(|| {
                let names: Vec<&str> = Load::ALL.iter().map(|l| l.name()).collect();
                Error::param(what, s, &format!("must be one of {}", names.join(", ")))
            })
    }

    /// The strain in Voigt order (xx, yy, zz, yz, xz, xy; engineering shear strains), the
    /// coefficients of the solver's six unit strains. Dimensionless.
    pub fn voigt(self) -> [f64; 6] {
        match self {
            Load::Isotropic => [-1.0 / 3.0, -1.0 / 3.0, -1.0 / 3.0, 0.0, 0.0, 0.0],
            Load::Shear => [0.5, -0.5, 0.0, 0.0, 0.0, 0.0],
            Load::Voigt(m) => {
                let mut e = [0.0; 6];
                e[m.min(5)] = 1.0;
                e
            }
        }
    }

    /// The strain as a symmetric 3×3 tensor (tensor shear components ε_ij = γ_ij / 2).
    pub fn strain(self) -> [[f64; 3]; 3] {
        let v = self.voigt();
        [
            [v[0], v[5] / 2.0, v[4] / 2.0],
            [v[5] / 2.0, v[1], v[3] / 2.0],
            [v[4] / 2.0, v[3] / 2.0, v[2]],
        ]
    }

    /// The strain in words, with its normalisation (what "per unit strain" means).
    pub fn description(self) -> String {
        match self {
            Load::Isotropic => {
                "isotropic compression of unit volumetric strain, ε = −I/3 (conjugate stress p = K)"
                    .into()
            }
            Load::Shear => {
                "pure shear γ = 1 in the xy plane, ε_xx = ½, ε_yy = −½ (conjugate stress τ = (σ_xx − σ_yy)/2 = G)"
                    .into()
            }
            Load::Voigt(m) if m < 3 => format!(
                "unit extension ε_{0} = 1 (conjugate stress σ_{0} = C_{1}{1})",
                VOIGT_NAMES[m],
                m + 1
            ),
            Load::Voigt(m) => format!(
                "unit engineering shear γ_{0} = 1 (conjugate stress σ_{0} = C_{1}{1})",
                VOIGT_NAMES[m.min(5)],
                m.min(5) + 1
            ),
        }
    }

    /// The stress conjugate to this load, from a stress in Voigt order (tension positive):
    /// p = −tr σ / 3 (isotropic), (σ_xx − σ_yy)/2 (shear), σ_m (Voigt m). Per unit strain of
    /// the load it is the load's modulus: K, G, C_mm for an isotropic tensor.
    pub fn conjugate(self, sigma: &[f64; 6]) -> f64 {
        match self {
            Load::Isotropic => -(sigma[0] + sigma[1] + sigma[2]) / 3.0,
            Load::Shear => (sigma[0] - sigma[1]) / 2.0,
            Load::Voigt(m) => sigma[m.min(5)],
        }
    }

    /// Whether the load is well formed (a Voigt index in 0..6).
    pub fn check(self) -> Result<()> {
        match self {
            Load::Voigt(m) if m >= 6 => Err(Error::param("load", m, "Voigt index must be 0..6")),
            _ => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_parse_back_and_strains_are_symmetric() {
        for l in Load::ALL {
            assert_eq!(Load::parse("bond-forces", l.name()).unwrap(), l);
            let e = l.strain();
            assert!((0..9).all(|k| e[k / 3][k % 3] == e[k % 3][k / 3]), "{l:?}");
        }
        let err = Load::parse("bond-forces", "twist").unwrap_err().to_string();
        assert!(
            err.starts_with(
                "invalid parameter bond-forces = twist: must be one of isotropic, shear, xx"
            ),
            "{err}"
        );
        assert!(Load::Voigt(6).check().is_err());
    }

    #[test]
    fn the_conjugate_stress_of_an_isotropic_tensor_is_its_modulus() {
        // σ = C ε for K = 2, G = 0.7.
        let c = crate::solver::tensor::isotropic_tensor(2.0, 0.7);
        for (l, want) in [
            (Load::Isotropic, 2.0),
            (Load::Shear, 0.7),
            (Load::Voigt(0), 2.0 + 4.0 * 0.7 / 3.0),
            (Load::Voigt(4), 0.7),
        ] {
            let e = l.voigt();
            let s: [f64; 6] = std::array::from_fn(|m| (0..6).map(|n| c[m][n] * e[n]).sum());
            assert!((l.conjugate(&s) - want).abs() < 1e-14, "{l:?}");
        }
        // Unit volumetric strain: tr ε = −1; pure shear is deviatoric.
        let tr = |l: Load| (0..3).map(|k| l.strain()[k][k]).sum::<f64>();
        assert!((tr(Load::Isotropic) + 1.0).abs() < 1e-15 && tr(Load::Shear) == 0.0);
    }
}
