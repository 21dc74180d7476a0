//! Stress-controlled cell and the static-equilibrium criterion (docs/dem.md).
//!
//! The isotropic cell strains at the rate
//! $\dot\varepsilon = \dot\varepsilon_{max}\,\mathrm{clamp}\big(g\,(P-P_t)/P_t,\,-1,\,1\big)$,
//! proportional to the stress error and capped so that the inertial number
//! $I = \dot\varepsilon\, d\sqrt{\rho/P_t}$ never exceeds `inertial_max`. While the pack is
//! still a gas (fewer than `gas_z` contacts per grain), the cap is multiplied by `gas_factor`:
//! no contact network exists yet to be kept quasi-static, and the gas phase would otherwise
//! dominate the cost.

use super::sim::Sim;

/// Grain density in reduced units: m / (4/3 π R³) with m = R = 1.
pub const RHO: f64 = 3.0 / (4.0 * std::f64::consts::PI);

/// Controller parameters.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Controller {
    /// Target pressure P_t, Ẽ_g.
    pub target: f64,
    /// Largest inertial number I during compression, dimensionless (default 1e-3).
    pub inertial_max: f64,
    /// Dimensionless gain g: full rate once |P/P_t − 1| ≥ 1/g (default 2).
    pub gain: f64,
    /// Rate-cap multiplier while the pack is a gas (default 1).
    pub gas_factor: f64,
    /// Contacts per grain below which the pack counts as a gas (default 1).
    pub gas_z: f64,
}

impl Controller {
    /// Defaults for target pressure `target` (Ẽ_g).
    pub fn new(target: f64) -> Self {
        Controller {
            target,
            inertial_max: 1e-3,
            gain: 2.0,
            gas_factor: 1.0,
            gas_z: 1.0,
        }
    }
    /// Largest strain rate |ε̇| = I_max / (d √(ρ/P_t)), 1/τ.
    pub fn max_rate(&self) -> f64 {
        self.inertial_max / (2.0 * (RHO / self.target).sqrt())
    }
    /// Strain rate for the current state, 1/τ.
    pub fn rate(&self, sim: &Sim) -> f64 {
        let err = (sim.obs.pressure - self.target) / self.target;
        let z = 2.0 * sim.obs.contacts as f64 / sim.n().max(1) as f64;
        let cap = if z < self.gas_z {
            self.max_rate() * self.gas_factor
        } else {
            self.max_rate()
        };
        cap * (self.gain * err).clamp(-1.0, 1.0)
    }
}

/// Static-equilibrium criterion; all dimensionless.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Equilibrium {
    /// Mean |net force| per grain / mean contact force (default 1e-4).
    pub force_tol: f64,
    /// |P/P_t − 1| (default 1e-3).
    pub pressure_tol: f64,
    /// Kinetic energy of the non-rattlers / elastic energy (default 1e-3). Damping is normal
    /// only (as specified), so rotational/tangential oscillations of a static network decay
    /// slowly; the force criterion (which includes torques) is the stringent one.
    pub kinetic_tol: f64,
}

impl Default for Equilibrium {
    fn default() -> Self {
        Equilibrium {
            force_tol: 1e-4,
            pressure_tol: 1e-3,
            kinetic_tol: 1e-3,
        }
    }
}

/// The criterion's values at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Measures {
    /// Mean |net force| (or |torque|/R) per grain / mean contact force.
    pub unbalanced: f64,
    /// P / P_t.
    pub pressure_ratio: f64,
    /// Kinetic energy of the non-rattlers (pruned network) / elastic energy.
    pub kinetic: f64,
    /// Solid fraction Φ.
    pub phi: f64,
    /// Contacts per grain z (all grains, rattlers included).
    pub z: f64,
}

impl Measures {
    /// Measure `sim` against target pressure `target` (Ẽ_g).
    pub fn of(sim: &Sim, target: f64) -> Self {
        let fm = sim.mean_contact_force();
        let el = sim.elastic_energy();
        Measures {
            unbalanced: if fm > 0.0 {
                sim.mean_net_force() / fm
            } else {
                f64::INFINITY
            },
            pressure_ratio: sim.obs.pressure / target,
            kinetic: if el > 0.0 {
                sim.kinetic_energy_network() / el
            } else {
                f64::INFINITY
            },
            phi: sim.solid_fraction(),
            z: 2.0 * sim.obs.contacts as f64 / sim.n().max(1) as f64,
        }
    }
}

impl Equilibrium {
    /// Whether `m` satisfies the criterion.
    pub fn met(&self, m: &Measures) -> bool {
        m.unbalanced < self.force_tol
            && (m.pressure_ratio - 1.0).abs() < self.pressure_tol
            && m.kinetic < self.kinetic_tol
    }
}
