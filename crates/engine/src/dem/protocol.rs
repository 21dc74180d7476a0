//! Assembly protocols A, B, C, D, L and pressure paths (paper section 3.1; docs/dem.md),
//! as a list of [`Stage`]s run one after the other by [`super::run::Run`].
//!
//! * D: direct compression from the gas with μ (0.3).
//! * A: compression with μ = 0 to equilibrium, then μ switched on and equilibrium again.
//! * B: as A with μ = 0.02 during assembly.
//! * C: frictionless equilibrium, lengths dilated by `C_DILATION` (1 %), mixed at fixed volume
//!   without friction or damping (random velocities, `C_MIX_DURATION`), then compressed with μ.
//! * L: compression with capillary cohesion ([`super::cohesion`]) to a low pressure
//!   `L_WET_PRESSURE_RATIO` × P, then the menisci removed (dried) and compressed with μ to P.
//!
//! After the assembly pressure, each further level of the path is a quasi-static pressure
//! step with μ, and a pack is saved at each level.

use super::control::Equilibrium;
use super::sim::Cohesion;
use serde::{Deserialize, Serialize};

/// Protocol letters of the paper's states.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Protocol {
    A,
    B,
    C,
    D,
    L,
}

impl std::str::FromStr for Protocol {
    type Err = crate::Error;
    fn from_str(s: &str) -> crate::Result<Self> {
        match s.trim().to_ascii_uppercase().as_str() {
            "A" => Ok(Protocol::A),
            "B" => Ok(Protocol::B),
            "C" => Ok(Protocol::C),
            "D" => Ok(Protocol::D),
            "L" => Ok(Protocol::L),
            _ => Err(crate::Error::param(
                "protocol",
                s,
                "expected one of A, B, C, D, L",
            )),
        }
    }
}

impl std::fmt::Display for Protocol {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{self:?}")
    }
}

/// Friction during assembly of protocol B (dimensionless).
pub const B_FRICTION: f64 = 0.02;
/// Protocol C: factor applied to all lengths before mixing (1 % dilation).
pub const C_DILATION: f64 = 1.01;
/// Protocol C: mixing time at fixed volume, τ.
pub const C_MIX_DURATION: f64 = 2.0e4;
/// Protocol C: rms velocity per component given for mixing, in units of √(P/ρ).
pub const C_MIX_SPEED: f64 = 0.1;
/// Protocol C's dilation and mixing, adjustable for experiments (`generate --c-dilation`,
/// `--c-mix-speed`, `--c-mix-duration`); the shipped states use the defaults.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CMix {
    /// Factor applied to all lengths before mixing (≥ 1).
    pub dilation: f64,
    /// Rms velocity per component for mixing, in units of √(P/ρ) (P the assembly pressure).
    pub speed: f64,
    /// Mixing time at fixed volume, τ.
    pub duration: f64,
}

impl Default for CMix {
    fn default() -> Self {
        CMix {
            dilation: C_DILATION,
            speed: C_MIX_SPEED,
            duration: C_MIX_DURATION,
        }
    }
}

/// Protocol C: criterion of the frictionless stage. Its state is dilated and mixed next, so
/// only its density matters: a frictionless pack with normal damping only creeps towards
/// force balance over ~10⁶ steps (at N = 4000: unbalanced 1.3e-2 after 9e5 steps, Φ within
/// 0.003 of its final value after 4e5), and a strict criterion would waste them.
pub const C_PRE_MIX_TOLERANCE: Equilibrium = Equilibrium {
    force_tol: 2e-2,
    pressure_tol: 1e-2,
    kinetic_tol: 5e-2,
};
/// Protocol L: criterion of the wet stage (its state is dried and compressed next): forces
/// balanced to 1e-3, pressure within 5 %, no kinetic condition (the cohesive loose network
/// keeps vibrating: Ek/Ee stays near 8e-2 at N = 4000). "No condition" is `f64::MAX`, not
/// infinity: a checkpoint is JSON, which writes infinity as `null` and cannot read it back.
pub const L_WET_TOLERANCE: Equilibrium = Equilibrium {
    force_tol: 1e-3,
    pressure_tol: 5e-2,
    kinetic_tol: f64::MAX,
};
/// Protocol L: wet assembly pressure as a fraction of the final pressure.
pub const L_WET_PRESSURE_RATIO: f64 = 0.02;
/// Protocol L: meniscus force f0 in units of P_wet d² (reduced pressure P* = P d²/f0 = 0.1).
pub const L_MENISCUS_FORCE: f64 = 10.0;
/// Protocol L: meniscus rupture distance, R.
pub const L_RUPTURE: f64 = 0.05;

/// One stage of an assembly.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Stage {
    /// Servo the cell to `pressure` (Ẽ_g) with friction `friction` (and optional menisci:
    /// `cohesion` = (f0 in Ẽ_g R², rupture in R)), run to static equilibrium; `save` keeps a pack.
    ///
    /// `tolerance`: a criterion of its own for an intermediate stage whose state is not kept
    /// (None: the run's). `rate_pressure`: while the pack is still a gas (z below the
    /// controller's `gas_z`), the compression-rate cap is that of this pressure (Ẽ_g) instead
    /// of the target's (None: the target's); once a contact network exists the target's cap
    /// applies (see [`super::run::Run::advance`] for why).
    Equilibrate {
        pressure: f64,
        friction: f64,
        cohesion: Option<(f64, f64)>,
        save: bool,
        #[serde(default)]
        tolerance: Option<Equilibrium>,
        #[serde(default)]
        rate_pressure: Option<f64>,
    },
    /// Multiply all lengths (cell and positions) by `factor`.
    Dilate { factor: f64 },
    /// Fixed volume, μ = 0, no damping, fresh random velocities of rms `v0` (R/τ) per
    /// component, for `duration` τ.
    Mix { v0: f64, duration: f64, seed: u64 },
}

impl Stage {
    /// Short label for logs.
    pub fn label(&self) -> String {
        match self {
            Stage::Equilibrate {
                pressure,
                friction,
                cohesion,
                ..
            } => format!(
                "equilibrate P={:.3e} Ẽ μ={friction}{}",
                pressure,
                if cohesion.is_some() { " wet" } else { "" }
            ),
            Stage::Dilate { factor } => format!("dilate ×{factor}"),
            Stage::Mix { duration, .. } => format!("mix {duration:.0} τ"),
        }
    }
    /// Capillary cohesion of an equilibrate stage.
    pub fn cohesion(&self) -> Option<Cohesion> {
        match self {
            Stage::Equilibrate {
                cohesion: Some((f0, rupture)),
                ..
            } => Some(Cohesion {
                f0: *f0,
                rupture: *rupture,
            }),
            _ => None,
        }
    }
}

/// The stages of `protocol` at assembly pressure `path[0]` then the other levels of `path`
/// (pressures in Ẽ_g), with the final friction, protocol C's mixing and the A/B assembly
/// criterion of `params`.
pub fn stages(
    protocol: Protocol,
    path: &[f64],
    params: &super::DemParams,
    seed: u64,
) -> Vec<Stage> {
    let (mu, c_mix) = (params.friction, params.c_mix);
    let p0 = path[0];
    let eq = |pressure: f64, friction: f64, save: bool| Stage::Equilibrate {
        pressure,
        friction,
        cohesion: None,
        save,
        tolerance: None,
        rate_pressure: None,
    };
    let mut s = match protocol {
        Protocol::D => vec![eq(p0, mu, true)],
        Protocol::A | Protocol::B => {
            let friction = if protocol == Protocol::A {
                0.0
            } else {
                B_FRICTION
            };
            vec![
                Stage::Equilibrate {
                    pressure: p0,
                    friction,
                    cohesion: None,
                    save: false,
                    tolerance: params.pre_tolerance,
                    rate_pressure: None,
                },
                eq(p0, mu, true),
            ]
        }
        Protocol::C => vec![
            Stage::Equilibrate {
                pressure: p0,
                friction: 0.0,
                cohesion: None,
                save: false,
                tolerance: Some(C_PRE_MIX_TOLERANCE),
                rate_pressure: None,
            },
            Stage::Dilate {
                factor: c_mix.dilation,
            },
            Stage::Mix {
                v0: c_mix.speed * (p0 / super::control::RHO).sqrt(),
                duration: c_mix.duration,
                seed: seed ^ 0x5eed_c0de,
            },
            eq(p0, mu, true),
        ],
        Protocol::L => {
            let pw = L_WET_PRESSURE_RATIO * p0;
            vec![
                Stage::Equilibrate {
                    pressure: pw,
                    friction: mu,
                    cohesion: Some((L_MENISCUS_FORCE * pw * 4.0, L_RUPTURE)),
                    save: false,
                    tolerance: Some(L_WET_TOLERANCE),
                    rate_pressure: Some(p0),
                },
                eq(p0, mu, true),
            ]
        }
    };
    for &p in &path[1..] {
        s.push(eq(p, mu, true));
    }
    s
}
