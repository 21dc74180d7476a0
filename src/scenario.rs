//! The engine's one entry point for clients (CLI `solve`, the TUI, sweeps): a [`Scenario`]
//! in, a [`Report`] out. Presets are scenarios saved as RON (see `preset`).
//!
//! Everything in a scenario is SI or dimensionless at this edge, as a user types it.

use crate::bond::BondModelKind;
use crate::material::Materials;
use crate::network::Morphology;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// Current scenario/preset format version.
pub const SCENARIO_VERSION: u32 = 1;

/// Which pack(s) to cement.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum PackSource {
    /// The pack embedded in the binary (works from any directory).
    Embedded,
    /// One of the paper's initial states 1–8 shipped in `assets/` (Tables 1, 2).
    State(u8),
    /// A pack file: native format or a LAMMPS text dump.
    File(PathBuf),
}

/// Which samples of a state to use.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Samples {
    /// One sample, by index (0-based).
    One(usize),
    /// Every shipped sample; results are means with standard deviations.
    All,
}

/// A complete description of one computation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Scenario {
    /// Pack(s) before cementation.
    pub source: PackSource,
    /// Samples to use when the source has several.
    pub samples: Samples,
    /// Cement placement and its geometric parameters.
    pub morphology: Morphology,
    /// Grain and cement.
    pub materials: Materials,
    /// Bond stiffness model.
    pub model: BondModelKind,
    /// Angular stiffness coefficient c0 (eq. 13), dimensionless (paper default 1).
    pub c0: f64,
    /// Relative residual tolerance of the moduli solve, dimensionless.
    pub tol: f64,
}

impl Default for Scenario {
    /// Hydrate bridging, α = 0.2, h0 = 0.01 d, fit bonds, c0 = 1, on the embedded pack.
    fn default() -> Self {
        Scenario {
            source: PackSource::Embedded,
            samples: Samples::One(0),
            morphology: Morphology::Bridging {
                alpha: 0.2,
                h0_d: 0.01,
            },
            materials: Materials::HYDRATE,
            model: BondModelKind::Fit,
            c0: 1.0,
            tol: 1e-8,
        }
    }
}
