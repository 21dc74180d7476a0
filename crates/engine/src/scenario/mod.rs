//! The engine's one entry point for clients (CLI `solve`, the TUI, sweeps): a [`Scenario`]
//! in, a [`Report`] out. Presets are scenarios saved as RON (see `preset`).
//!
//! Everything in a scenario is SI or dimensionless at this edge, as a user types it.
//!
//! Modules: the scenario types and their validation (here), the evaluator with its caches
//! and warm starts (`engine`) with its bounded pack cache (`cache`), the estimates
//! written into a report (`estimates`), the rules of validity whose warnings a report
//! carries (`validity`), what clients draw beside a report (`pictures`: z(h), the traction
//! under a bond), the scenario as command-line flags and Python keywords (`flags`), how a
//! report over several samples combined them (`aggregation`).

pub mod aggregation;
mod cache;
pub mod dn_set;
mod engine;
pub mod estimates;
pub mod flags;
mod pictures;
pub mod report;
pub mod validity;

pub use aggregation::Aggregation;
pub use engine::{
    Engine, Fidelity, ForceSet, ForceView, NetworkSummary, NetworkView, check_packs, evaluate,
};
pub use pictures::BondTraction;
pub use report::{Count, Report, SampleValues, Spread, Stat};
pub use validity::{Rule, Warning};

use crate::bond::BondModelKind;
use crate::material::Materials;
use crate::network::Morphology;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// The default bridging morphology: α = a/R = 0.2, h0 = 0.01 d (also the bridging
/// parameters a coating scenario takes when switched to bridging).
pub const DEFAULT_BRIDGING: Morphology = Morphology::Bridging {
    alpha: 0.2,
    h0_d: 0.01,
};

/// The coating a scenario takes when switched to coating without a thickness: Δ = 0.01 R.
pub const DEFAULT_COATING: Morphology = Morphology::Coating { delta: 0.01 };

/// Current scenario/preset format version.
pub const SCENARIO_VERSION: u32 = 1;

/// Which pack(s) to cement.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum PackSource {
    /// The pack embedded in the binary (works from any directory).
    Embedded,
    /// One of the paper's initial states 1–8 shipped in `assets/` (Tables 1, 2).
    State(u8),
    /// A pack file: native format or a LAMMPS text dump.
    File(PathBuf),
    /// A sample set of one's own: pack files (native or LAMMPS dumps), sample k being the
    /// k-th file. Every pack must be of one material and one state (the same grain, grain
    /// radius and assembly protocol, confining pressures within
    /// [`SET_PRESSURE_SPREAD`]), so that a mean over them is a mean over samples of one
    /// thing.
    Files(Vec<PathBuf>),
}

/// The largest relative difference of confining pressure between two packs of one sample
/// set ([`PackSource::Files`]): the equilibrium pressure of a DEM sample scatters about its
/// target by far less (the LAMMPS fixture is at 0.999 of its target), while the paper's
/// states differ by a factor of 10 or more.
pub const SET_PRESSURE_SPREAD: f64 = 0.05;

impl PackSource {
    /// Load sample `sample` of this source (a pack file and the embedded pack have only
    /// sample 0, which any index reads; a sample set's index must name one of its files). A pack file must also be plausible
    /// ([`crate::pack::plausibility`]: contacts, a solid fraction of a sphere pack), else it
    /// is refused with the reason.
    pub fn load(&self, sample: usize) -> crate::Result<crate::pack::Pack> {
        self.read(sample).map(|(p, _)| p)
    }

    /// [`PackSource::load`] with the SHA-256 of the bytes it decoded (the file, or the
    /// embedded copy): what a result's provenance lists.
    pub fn read(
        &self,
        sample: usize,
    ) -> crate::Result<(crate::pack::Pack, crate::pack::PackDigest)> {
        match self {
            PackSource::Embedded => Ok((
                crate::assets::default_pack(),
                crate::assets::default_pack_digest(),
            )),
            PackSource::State(s) => crate::assets::state_pack_read(*s, sample),
            PackSource::File(p) => read_file(p, 0),
            PackSource::Files(v) => match v.get(sample) {
                Some(p) => read_file(p, sample),
                None => Err(crate::Error::param(
                    "sample",
                    sample,
                    &format!(
                        "the sample set has {} packs (0 to {})",
                        v.len(),
                        v.len() - 1
                    ),
                )),
            },
        }
    }

    /// The sample indices available for this source (the samples of a state, see
    /// [`crate::assets::available_samples`]; 0 otherwise).
    pub fn available_samples(&self) -> Vec<usize> {
        match self {
            PackSource::State(s) => crate::assets::available_samples(*s),
            PackSource::Files(v) => (0..v.len()).collect(),
            _ => vec![0],
        }
    }

    /// The pack files of this source (none for the embedded pack and the states).
    pub fn files(&self) -> &[PathBuf] {
        match self {
            PackSource::File(p) => std::slice::from_ref(p),
            PackSource::Files(v) => v,
            _ => &[],
        }
    }

    /// The source of the pack files `files`: one file, or a sample set of several (empty:
    /// none).
    pub fn of_files(files: &[PathBuf]) -> Option<PackSource> {
        match files {
            [] => None,
            [one] => Some(PackSource::File(one.clone())),
            many => Some(PackSource::Files(many.to_vec())),
        }
    }
}

/// Pack file `p` as sample `sample`, checked for plausibility, with the SHA-256 of its bytes.
fn read_file(
    p: &std::path::Path,
    sample: usize,
) -> crate::Result<(crate::pack::Pack, crate::pack::PackDigest)> {
    let place = p.display().to_string();
    let bytes = std::fs::read(p).map_err(|e| crate::Error::io(&place, e))?;
    let pack = crate::pack::decode(&bytes, &place)?;
    crate::pack::plausibility(&pack).map_err(|why| crate::Error::format(&place, why))?;
    Ok((pack, crate::pack::PackDigest::of(sample, place, &bytes)))
}

/// Which samples of a state to use.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Samples {
    /// One sample, by index (0-based).
    One(usize),
    /// Every sample of the source (at least two); results are means with standard
    /// deviations.
    All,
}

/// Optional reference computations of a [`Scenario`] (each costs one more solve per sample).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct References {
    /// Uncemented reference K0, G0: the same solver on the force-carrying contact network
    /// with Hertz-Mindlin stiffnesses (k_n = Ẽ_g b, k_t = E*_g b, no angular stiffness).
    pub uncemented: bool,
    /// Stiff-cement reference K^rigid, G^rigid of Fig. 14: the same network and bond model
    /// with a cement as stiff as the grain ([`Materials::with_stiff_cement`]: G_c = G_g,
    /// ν_c = 0.125). A preset's `rigid: true` means this reference (docs/bond-model.md).
    pub rigid: bool,
    /// Rigid-punch reference: the same network with k_n = Ẽ_g a, k_t = E*_g a (eqs. 7, 11;
    /// [`crate::bond::rigid_punch`]), the β → 0 limit of every bond model.
    pub rigid_punch: bool,
    /// c0 sensitivity K1/K0c, G1/G0c: the same network with c0 = 1 and with c0 = 0.
    pub c0_sensitivity: bool,
    /// The true cement volume of bridging (the union of overlapping bridges,
    /// [`crate::network::NetworkBuilder::saturation_union`]) as `saturation_union`.
    pub saturation_union: bool,
}

impl Default for References {
    /// The uncemented reference only.
    fn default() -> Self {
        References {
            uncemented: true,
            rigid: false,
            rigid_punch: false,
            c0_sensitivity: false,
            saturation_union: false,
        }
    }
}

/// A complete description of one computation. Every field may be omitted in a preset and
/// then takes its value from [`Scenario::default`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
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
    /// Optional reference computations.
    pub references: References,
}

impl Default for Scenario {
    /// Hydrate bridging, α = 0.2, h0 = 0.01 d, fit bonds, c0 = 1, on the embedded pack.
    fn default() -> Self {
        Scenario {
            source: PackSource::Embedded,
            samples: Samples::One(0),
            morphology: DEFAULT_BRIDGING,
            materials: Materials::HYDRATE,
            model: BondModelKind::Fit,
            c0: 1.0,
            tol: 1e-8,
            references: References::default(),
        }
    }
}

impl Scenario {
    /// Check every parameter a user can type against its range in [`crate::catalogue`]
    /// (names as in the CLI and presets): the one validator of CLI flags, presets, sweeps
    /// and the terminal application. The limits are the ones the network builder needs
    /// (h0 ≤ 0.2 d and Δ ≤ 0.15 R: the neighbour list's reach), so a scenario accepted
    /// here builds.
    pub fn validate(&self) -> crate::Result<()> {
        for (p, v) in self.parameters() {
            p.check(v)?;
        }
        Ok(())
    }

    /// The sample a one-sample evaluation uses: the chosen one, or the first shipped
    /// sample when every sample is asked for.
    pub fn first_sample(&self) -> usize {
        match self.samples {
            Samples::One(k) => k,
            Samples::All => self
                .source
                .available_samples()
                .first()
                .copied()
                .unwrap_or(0),
        }
    }

    /// Every parameter the scenario has, with its value, in catalogue order (α and h0 of
    /// a bridging scenario or Δ of a coating one; the state of a state source).
    pub fn parameters(&self) -> Vec<(crate::catalogue::Param, f64)> {
        crate::catalogue::Param::ALL
            .into_iter()
            .filter_map(|p| p.get(self).map(|v| (p, v)))
            .collect()
    }
}
