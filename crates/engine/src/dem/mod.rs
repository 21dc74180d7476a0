//! The DEM generator of initial states (paper section 3.1, Tables 1–2; docs/dem.md).
//!
//! A real discrete element simulation: N identical spheres in a periodic cubic cell, Hertz
//! normal contact, Mindlin tangential stiffness, Coulomb friction, viscous normal damping
//! ([`contact`]); velocity-Verlet integration ([`sim`]) with a Verlet list built from cell lists
//! ([`neighbor`]); an isotropic stress-controlled cell and an equilibrium criterion
//! ([`control`]); the assembly protocols ([`protocol`]) run as a resumable stage machine
//! ([`run`]) with checkpoints ([`checkpoint`]). The engine prints nothing: a run reports
//! its [`run::Status`] to the caller's observer ([`run::Run::advance`]), which the binary
//! shows as a progress bar.
//!
//! # Reduced units (internal)
//!
//! | quantity | unit |
//! |---|---|
//! | length | grain radius R |
//! | force | Ẽ_g R² (as the rest of the engine, [`crate::units`]) |
//! | mass | grain mass m = ρ (4/3)π R³ |
//! | time | τ = √(m / (Ẽ_g R)) (1.84e-8 s for glass beads of d = 0.1 mm) |
//! | stress | Ẽ_g (P = 100 kPa is 1.3e-6) |
//!
//! Dimensionless results (Φ, z, x0) then depend only on κ = (Ẽ_g/P)^(2/3) (eq. 16), ν, μ, ζ
//! and the inertial number; R and the density only set the SI time.
//!
//! # Determinism
//!
//! Pair forces are computed in parallel (rayon), each grain's summed in the list's order
//! ([`forces`]), and the neighbour list is built in parallel into the same sorted list, so
//! a run is bitwise reproducible for a given seed, whatever the thread count.

pub mod batch;
pub mod checkpoint;
pub mod cohesion;
pub mod contact;
pub mod control;
pub mod forces;
pub mod lanes;
pub mod measure;
pub mod neighbor;
pub mod protocol;
pub mod run;
pub mod sim;

use crate::material::Grain;
use control::{Controller, Equilibrium};
use serde::{Deserialize, Serialize};

/// Every parameter of an assembly, with its default.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DemParams {
    /// Grain material (glass: 70 GPa, ν 0.3, 2500 kg/m³).
    pub grain: Grain,
    /// Grain radius R, m (default 5e-5: d = 0.1 mm, as the LAMMPS reference).
    pub radius_m: f64,
    /// Final friction coefficient μ (default 0.3).
    pub friction: f64,
    /// Normal damping, fraction of critical ζ (default 0.98).
    pub damping: f64,
    /// Tangential damping, a multiple of the normal damping coefficient (default 0:
    /// normal damping only, docs/dem.md; 1 is LAMMPS's Tsuji model with x_γt = 1).
    #[serde(default)]
    pub tangential_damping: f64,
    /// Solid fraction of the initial gas Φ0 (default 0.30).
    pub phi0: f64,
    /// Rms velocity per component of the initial gas, R/τ (default 3.7e-4, about 1 m/s).
    pub gas_speed: f64,
    /// Time step as a fraction of √(m*/K) ([`run::Run::dt_for`]) (default 0.15).
    pub dt_factor: f64,
    /// Verlet skin, R (default 0.2).
    pub skin: f64,
    /// Stress controller (the target pressure is set per stage).
    pub controller: Controller,
    /// Static-equilibrium criterion.
    pub equilibrium: Equilibrium,
    /// Steps between criterion checks (default 50).
    pub check_every: u64,
    /// Step limit of one stage (default 5 000 000): the stage ends unconverged there.
    pub max_stage_steps: u64,
    /// Protocol C's dilation and mixing (defaults: [`protocol::C_DILATION`],
    /// [`protocol::C_MIX_SPEED`], [`protocol::C_MIX_DURATION`]).
    #[serde(default)]
    pub c_mix: protocol::CMix,
    /// Criterion of the assembly stage of protocols A (μ = 0) and B (μ = 0.02), whose state
    /// gets μ and is brought to equilibrium again next (None, the default: the run's
    /// criterion, as every shipped A and B sample; `generate --pre-tolerance`).
    #[serde(default)]
    pub pre_tolerance: Option<Equilibrium>,
}

impl Default for DemParams {
    fn default() -> Self {
        DemParams {
            grain: Grain::GLASS,
            radius_m: 5e-5,
            friction: 0.3,
            damping: 0.98,
            tangential_damping: 0.0,
            phi0: 0.30,
            gas_speed: 3.7e-4,
            dt_factor: 0.15,
            skin: 0.2,
            controller: Controller::new(1.0),
            equilibrium: Equilibrium::default(),
            check_every: 50,
            max_stage_steps: 5_000_000,
            c_mix: protocol::CMix::default(),
            pre_tolerance: None,
        }
    }
}

impl DemParams {
    /// The time unit τ = √(m/(Ẽ_g R)), s.
    pub fn tau_s(&self) -> f64 {
        tau_s(self.grain, self.radius_m)
    }

    /// The SI scales of the assembly (R and Ẽ_g of its grain): the one conversion between
    /// the pressures a user gives in Pa and the simulation's units ([`crate::units`]).
    pub fn scales(&self) -> crate::units::Scales {
        crate::units::Scales {
            radius_m: self.radius_m,
            e_tilde_pa: self.grain.e_tilde_pa(),
        }
    }
}

/// The time unit τ = √(m/(Ẽ_g R)) for `grain` of radius `radius_m` (m), s.
pub fn tau_s(grain: Grain, radius_m: f64) -> f64 {
    let m = grain.density_kg_m3 * 4.0 / 3.0 * std::f64::consts::PI * radius_m.powi(3);
    (m / (grain.e_tilde_pa() * radius_m)).sqrt()
}

/// The normal damping fraction ζ (of [`contact::ContactLaw`]) equivalent to LAMMPS's Tsuji
/// damping for restitution coefficient `e`: LAMMPS uses η_n = α(e) √(m* F_N/h) with Tsuji's
/// polynomial α(e); for Hertz F_N/h = (2/3) K_N, so η_n = 2ζ√(m* K_N) gives ζ = α √(2/3) / 2
/// (e = 0.05: ζ = 0.4425).
pub fn zeta_of_tsuji(e: f64) -> f64 {
    let a = 1.2728 - 4.2783 * e + 11.087 * e.powi(2) - 22.348 * e.powi(3) + 27.467 * e.powi(4)
        - 18.022 * e.powi(5)
        + 4.8218 * e.powi(6);
    a * (2.0f64 / 3.0).sqrt() / 2.0
}
