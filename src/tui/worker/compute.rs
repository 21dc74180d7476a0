//! The boundary between the application and the engine: what the worker asks for
//! ([`Compute::evaluate`] at a [`Level`]) and what it gets back ([`Outcome`]): the engine's
//! typed [`Report`] as it is, with the picture data of the lower panel (in the units the
//! pictures are drawn in: h/d, the internal stiffness unit Ẽ_g R, R).
//!
//! The worker thread owns one `Box<dyn Compute>`; [`crate::tui::worker::engine::EngineCompute`] is the
//! real engine behind it. Tests drive the app with their own implementations.

use crate::Result;
use crate::mechanics::{ForceReport, Load};
use crate::scenario::{Report, Scenario};
use std::sync::atomic::AtomicBool;

/// Progressive refinement levels, cheapest first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Level {
    /// Network statistics, Voigt bounds and Dvorkin-Nur on the first sample: no solve.
    Instant,
    /// Moduli of one sample at a loose solver tolerance.
    OneSample,
    /// Every requested sample at the scenario's full tolerance (means ± spread).
    Full,
}

impl Level {
    /// The three levels in the order the worker runs them.
    pub const ALL: [Level; 3] = [Level::Instant, Level::OneSample, Level::Full];

    /// Short tag shown beside each number on screen.
    pub fn tag(self) -> &'static str {
        match self {
            Level::Instant => "inst",
            Level::OneSample => "1smp",
            Level::Full => "full",
        }
    }

    /// Short description (help overlay).
    pub fn brief(self) -> &'static str {
        match self {
            Level::Instant => "network stats, Voigt, DN",
            Level::OneSample => "one sample, loose tol",
            Level::Full => "requested samples, full tol",
        }
    }

    /// One-line description (headless report).
    pub fn describe(self) -> &'static str {
        match self {
            Level::Instant => "instant: network statistics, Voigt, Dvorkin-Nur",
            Level::OneSample => "one sample, loose tolerance",
            Level::Full => "the requested samples at the scenario's tolerance",
        }
    }
}

/// A histogram: `counts[i]` values fell in `[edges[i], edges[i+1])`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Histogram {
    /// Bin edges (n+1 of them), in the unit of the histogrammed quantity.
    pub edges: Vec<f64>,
    pub counts: Vec<u64>,
}

/// A slice of the pack, in units of R, for the canvas.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Slice {
    /// Cell side L, in R (the slice spans [0, L]² in x, y).
    pub cell: f64,
    /// Grains cut by the slice plane: centre (x, y) and radius of the cut circle, in R.
    pub grains: Vec<[f64; 3]>,
    /// Bonds with both grains near the plane: segment endpoints (x1, y1, x2, y2), in R.
    pub bonds: Vec<[f64; 4]>,
    /// Height of the plane (z), in R.
    pub z: f64,
}

/// The numbers of one bond at the scenario's bond radius between two grains touching at
/// one point (γ = h_m R/a² = 0, b/a = 0), as `cempack bond --alpha α --gamma 0` prints
/// them: the material numbers Λ_n, Λ_t (eqs. 9–10), β_n, β_t at α, and the stiffness
/// ratios k_n/k_n^R, k_t/k_t^R of the bond model (Appendix A) against the rigid bond.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BondPane {
    /// The bond model's name (fit, table or slab).
    pub model: &'static str,
    /// α = a/R: the bridging radius, or a₀ of eq. 15 for a coating at a contact.
    pub alpha: f64,
    pub lambda_n: f64,
    pub lambda_t_eff: f64,
    pub beta_n: f64,
    pub beta_t: f64,
    pub kn_over_knr: f64,
    pub kt_over_ktr: f64,
    /// Outside the range the model was fitted or tabulated on.
    pub extrapolated: bool,
}

/// The pictures of the lower panel. `None`: not provided by the engine or this level.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Pictures {
    /// z(h): coordination number against bonding range, points (h/d, z) (Fig. 5).
    pub z_of_h: Option<Vec<(f64, f64)>>,
    /// Histogram of k_n over the bonds, in Ẽ_g R.
    pub kn_hist: Option<Histogram>,
    /// A slice of the pack with its bonds.
    pub slice: Option<Slice>,
    /// Pressure under one bond, points (ρ = r/a, p / (Ẽ_g δ/a)) (slab model, section 4).
    pub pressure: Option<Vec<(f64, f64)>>,
    /// The bond at the scenario's radius (shown beside the pressure profile).
    pub bond: Option<BondPane>,
}

/// What one evaluation produced.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Outcome {
    /// The engine's typed report: every number on screen is one of its fields (those
    /// `cempack solve --json` prints), and export writes it as it is.
    pub report: Report,
    pub pictures: Pictures,
    /// One line describing the pack (protocol, N, Φ, …), if the engine provides it.
    pub pack: Option<String>,
    /// One line on how the numbers were obtained (solver, iterations, residual, time).
    pub note: String,
}

/// One bond of the force slice: its segment (x1, y1, x2, y2) in R, drawn from grain i
/// along the branch vector (minimum image), and its normal force f_n over the network's
/// mean ⟨|f_n|⟩ (positive in compression, negative in tension; dimensionless).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ForceBond {
    pub segment: [f64; 4],
    pub f: f64,
}

/// The bonds of a slab of the pack under one load, for the force slice.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ForceSlice {
    /// Cell side L, in R (the slice spans [0, L]² in x, y).
    pub cell: f64,
    /// Height of the slab's mid-plane (z), in R; the slab holds the grains whose centres
    /// lie within one radius of it.
    pub z: f64,
    /// Grains in the slab.
    pub grains: usize,
    /// The cemented bonds between two grains of the slab.
    pub bonds: Vec<ForceBond>,
}

/// The bond forces of one sample under one load ([`crate::scenario::Engine::bond_forces`]):
/// the engine's statistics as they are (P(f/⟨f⟩), tension, the strongest 10 %, cemented
/// and uncemented) and the slab of the pack the force slice draws.
#[derive(Clone, Debug, PartialEq)]
pub struct ForcePictures {
    pub load: Load,
    /// The engine's statistics of this load (what `cempack solve --bond-forces` prints).
    pub report: ForceReport,
    pub slice: ForceSlice,
}

/// The engine as seen by the worker thread.
pub trait Compute: Send {
    /// Evaluate `scenario` at `level`. Must return `Err(Error::Cancelled)` soon after
    /// `cancel` becomes true (between batches of bonds and between solver iterations).
    fn evaluate(
        &mut self,
        scenario: &Scenario,
        level: Level,
        cancel: &AtomicBool,
    ) -> Result<Outcome>;

    /// The bond forces of the first sample of `scenario` under `load`, at the scenario's
    /// tolerance (the solve of its full level is reused when it is current). Asked for
    /// only while the forces picture is shown.
    fn forces(
        &mut self,
        scenario: &Scenario,
        load: Load,
        cancel: &AtomicBool,
    ) -> Result<ForcePictures> {
        let _ = (scenario, load, cancel);
        Err(crate::Error::Numerical(
            "bond forces are not provided by this engine".into(),
        ))
    }

    /// Forget caches (called after a panic inside `evaluate`, whose state may be broken).
    fn reset(&mut self) {}
}
