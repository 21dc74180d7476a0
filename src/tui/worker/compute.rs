//! The boundary between the application and the engine: what the worker asks for
//! ([`Compute::evaluate`] at a [`Level`]) and what it gets back ([`Outcome`]): the engine's
//! typed [`Report`] as it is, with the picture data of the lower panel (in the units the
//! pictures are drawn in: h/d, the internal stiffness unit Ẽ_g R, R).
//!
//! The worker thread owns one `Box<dyn Compute>`; [`crate::tui::worker::engine::EngineCompute`] is the
//! real engine behind it. Tests drive the app with their own implementations.

use crate::Result;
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
    /// The engine's typed report: every number on screen is one of its fields (those
    /// `cempack solve --json` prints), and export writes it as it is.
    pub report: Report,
    pub pictures: Pictures,
    /// One line describing the pack (protocol, N, Φ, …), if the engine provides it.
    pub pack: Option<String>,
    /// One line on how the numbers were obtained (solver, iterations, residual, time).
    pub note: String,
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
