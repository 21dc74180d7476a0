//! The boundary between the application and the engine: what the worker asks for
//! ([`Compute::evaluate`] at a [`Level`]) and what it gets back ([`Outcome`]), already
//! in the units the screen shows (SI, or dimensionless, or the internal stiffness unit
//! Ẽ_g R where the paper plots it so).
//!
//! The worker thread owns one `Box<dyn Compute>`; [`crate::tui::worker::engine::EngineCompute`] is the
//! real engine behind it. Tests drive the app with their own implementations.

use crate::Result;
use crate::scenario::Scenario;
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
            Level::Full => "all samples, full tol",
        }
    }

    /// One-line description (headless report).
    pub fn describe(self) -> &'static str {
        match self {
            Level::Instant => "instant: network statistics, Voigt, Dvorkin-Nur",
            Level::OneSample => "one sample, loose tolerance",
            Level::Full => "all samples, full tolerance",
        }
    }
}

/// One reported quantity: value and, when several samples were averaged, their standard
/// deviation (same unit as the value).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Val {
    pub v: f64,
    pub std: Option<f64>,
}

impl Val {
    /// A single value without spread.
    pub fn one(v: f64) -> Val {
        Val { v, std: None }
    }
}

/// The numbers of the results panel. `None` means "this level does not compute it" (or the
/// engine does not provide it); the app keeps the value of the best level that did.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Numbers {
    /// Coordination number z = 2 N_bonds / N (section 3.2), dimensionless.
    pub z: Option<Val>,
    /// Rattler-corrected coordination z* (eq. 17), dimensionless.
    pub z_star: Option<Val>,
    /// Fraction of grains pruned after cementation, x₁, dimensionless (0–1).
    pub x1: Option<Val>,
    /// Saturation S = cement volume / pore volume, dimensionless (exact geometry).
    pub saturation: Option<Val>,
    /// Mean normal bond stiffness ⟨k_n⟩, in Ẽ_g R (Figs. 7–8).
    pub kn_mean: Option<Val>,
    /// Mean tangential bond stiffness ⟨k_t⟩, in Ẽ_g R.
    pub kt_mean: Option<Val>,
    /// Bulk modulus K of the cemented pack, Pa.
    pub bulk_pa: Option<Val>,
    /// Shear modulus G of the cemented pack, Pa.
    pub shear_pa: Option<Val>,
    /// Uncemented (Hertz-Mindlin) bulk modulus K0, Pa.
    pub bulk0_pa: Option<Val>,
    /// Uncemented shear modulus G0, Pa.
    pub shear0_pa: Option<Val>,
    /// Voigt (affine) bulk modulus K^V, Pa.
    pub bulk_voigt_pa: Option<Val>,
    /// Voigt shear modulus G^V, Pa.
    pub shear_voigt_pa: Option<Val>,
    /// Reuss bulk modulus K^R (eq. 20, corrected), Pa.
    pub bulk_reuss_pa: Option<Val>,
    /// Dvorkin-Nur bulk modulus, Pa (docs/quantities.md).
    pub bulk_dn_pa: Option<Val>,
    /// Dvorkin-Nur shear modulus, Pa.
    pub shear_dn_pa: Option<Val>,
    /// Effective Poisson ratio ν* of the pack, dimensionless.
    pub poisson: Option<Val>,
    /// P-wave velocity Vp = sqrt((K + 4G/3)/ρ), m/s.
    pub vp_m_s: Option<Val>,
    /// S-wave velocity Vs = sqrt(G/ρ), m/s.
    pub vs_m_s: Option<Val>,
    /// Bonds of the network after pruning, N_bonds (a count; mean over samples).
    pub n_bonds: Option<Val>,
    /// Bonds outside the bond model's validity range, whose stiffness is extrapolated
    /// (Appendix A; a count, mean over samples).
    pub n_extrapolated: Option<Val>,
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
}

/// What one evaluation produced.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Outcome {
    pub numbers: Numbers,
    pub pictures: Pictures,
    /// Samples behind the numbers.
    pub samples: usize,
    /// One line describing the pack (protocol, N, Φ, …), if the engine provides it.
    pub pack: Option<String>,
    /// One line on how the numbers were obtained (solver, iterations, residual, time).
    pub note: String,
    /// The engine's report behind the numbers (what export writes).
    pub report: Option<Box<crate::scenario::Report>>,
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

    /// Forget caches (called after a panic inside `evaluate`, whose state may be broken).
    fn reset(&mut self) {}
}
