//! The scenario flags shared by `solve`, `network`, `sweep` and the application launcher
//! (`cempack` without a subcommand; a clap `flatten` struct):
//! a preset (optional), then flags that override its fields. What to compute on top of the
//! scenario (tolerance, references) is [`ComputeArgs`], shared by `solve` and `sweep`.

use crate::bond::BondModelKind;
use crate::error::{Error, Result};
use crate::network::Morphology;
use crate::scenario::{PackSource, Samples, Scenario};
use clap::Args;
use std::path::PathBuf;

/// The scenario: a preset (optional), then flags that override its fields.
#[derive(Clone, Debug, Default, Args)]
pub struct ScenarioArgs {
    /// Start from this preset (RON); flags override its fields.
    #[arg(long, value_name = "FILE")]
    pub preset: Option<PathBuf>,
    #[arg(long, conflicts_with = "pack", help = crate::catalogue::help("state"))]
    pub state: Option<u8>,
    /// Sample of the state, 0-based.
    #[arg(long)]
    pub sample: Option<usize>,
    /// `--samples all`: every shipped sample of the state (means and standard deviations).
    #[arg(long, value_name = "all")]
    pub samples: Option<String>,
    /// A pack file: native .cpk or LAMMPS text dump. Its grain material (the file's
    /// metadata) is used; --grain-e/--grain-nu that differ from it are refused.
    #[arg(long)]
    pub pack: Option<PathBuf>,
    /// Bridging cementation with bond radius α = a/R and range h0 (in d).
    #[arg(long, conflicts_with = "coating")]
    pub bridging: bool,
    #[arg(long, help = crate::catalogue::help("alpha"))]
    pub alpha: Option<f64>,
    #[arg(long, help = crate::catalogue::help("h0"))]
    pub h0: Option<f64>,
    /// Grain coating of thickness Δ.
    #[arg(long)]
    pub coating: bool,
    #[arg(long, help = crate::catalogue::help("delta"))]
    pub delta: Option<f64>,
    /// Bond stiffness model.
    #[arg(long, value_enum)]
    pub model: Option<ModelArg>,
    #[arg(long, help = crate::catalogue::help("grain-e"))]
    pub grain_e: Option<f64>,
    #[arg(long, help = crate::catalogue::help("grain-nu"))]
    pub grain_nu: Option<f64>,
    #[arg(long, help = crate::catalogue::help("cement-g"))]
    pub cement_g: Option<f64>,
    #[arg(long, help = crate::catalogue::help("cement-nu"))]
    pub cement_nu: Option<f64>,
    #[arg(long, help = crate::catalogue::help("c0"))]
    pub c0: Option<f64>,
}

/// What to compute on the scenario besides the moduli: the solve's tolerance and the
/// optional references.
#[derive(Debug, Default, Args)]
pub struct ComputeArgs {
    #[arg(long, help = crate::catalogue::help("tol"))]
    pub tol: Option<f64>,
    /// Also compute the stiff-cement reference of Fig. 14 (the same bond model with
    /// G_c = G_g, ν_c = 0.125): keys bulk_stiff_cement_pa, shear_stiff_cement_pa.
    #[arg(long)]
    pub rigid: bool,
    /// Also compute the rigid-punch reference (eqs. 7, 11): keys bulk_rigid_punch_pa,
    /// shear_rigid_punch_pa (and their deprecated aliases bulk_rigid_pa, shear_rigid_pa).
    #[arg(long)]
    pub rigid_punch: bool,
    /// Also compute the union saturation (overlapping bridges counted once): keys
    /// saturation_union, saturation_union_error.
    #[arg(long)]
    pub saturation_union: bool,
    /// Also compute the c0 sensitivity K1/K0c, G1/G0c.
    #[arg(long)]
    pub c0_sensitivity: bool,
    /// Skip the uncemented reference.
    #[arg(long)]
    pub no_uncemented: bool,
}

/// `--model` values: the bond models of [`BondModelKind`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ModelArg {
    /// Appendix A fits of the rigid punch (the paper's numbers).
    Fit,
    /// The bond problem of section 4 solved numerically.
    Slab,
    /// The slab model tabulated and interpolated.
    Table,
}

impl From<ModelArg> for BondModelKind {
    fn from(m: ModelArg) -> BondModelKind {
        match m {
            ModelArg::Fit => BondModelKind::Fit,
            ModelArg::Slab => BondModelKind::Slab,
            ModelArg::Table => BondModelKind::Table,
        }
    }
}

/// The validated scenario described by the arguments (preset, then scenario flags, then
/// what to compute).
pub fn scenario_of(a: &ScenarioArgs, c: &ComputeArgs) -> Result<Scenario> {
    let base = match &a.preset {
        Some(p) => crate::preset::load(p)?.scenario,
        None => Scenario::default(),
    };
    let mut s = a.override_fields(base)?;
    c.apply(&mut s);
    s.validate()?;
    Ok(s)
}

/// `base` (the scenario of the preset the caller resolved) with the scenario flags applied,
/// validated.
pub fn scenario_from(a: &ScenarioArgs, base: Scenario) -> Result<Scenario> {
    let s = a.override_fields(base)?;
    s.validate()?;
    Ok(s)
}

impl ScenarioArgs {
    /// `s` with the fields the flags give replaced (not validated).
    fn override_fields(&self, mut s: Scenario) -> Result<Scenario> {
        apply_source(self, &mut s)?;
        apply_morphology(self, &mut s)?;
        if let Some(m) = self.model {
            s.model = m.into();
        }
        if let Some(p) = &self.pack {
            // The pack's own grain, so that a modulus the file states is used (grain flags
            // below may restate it; a different one is refused by the engine).
            s.materials.grain = PackSource::File(p.clone()).load(0)?.meta.grain;
        }
        if let Some(v) = self.grain_e {
            s.materials.grain.young_pa = v;
        }
        if let Some(v) = self.grain_nu {
            s.materials.grain.poisson = v;
        }
        if let Some(v) = self.cement_g {
            s.materials.cement.shear_pa = v;
        }
        if let Some(v) = self.cement_nu {
            s.materials.cement.poisson = v;
        }
        if let Some(v) = self.c0 {
            s.c0 = v;
        }
        Ok(s)
    }
}

/// `--state`, `--pack`, `--sample`, `--samples`.
fn apply_source(a: &ScenarioArgs, s: &mut Scenario) -> Result<()> {
    if let Some(st) = a.state {
        s.source = PackSource::State(st);
    }
    if let Some(p) = &a.pack {
        s.source = PackSource::File(p.clone());
    }
    if let Some(k) = a.sample {
        s.samples = Samples::One(k);
    }
    match a.samples.as_deref() {
        None => Ok(()),
        Some("all") => {
            s.samples = Samples::All;
            Ok(())
        }
        Some(x) => Err(Error::param("samples", x, "the only value is `all`")),
    }
}

/// `--coating`/`--delta`, else `--bridging`/`--alpha`/`--h0` (the missing one of α, h0
/// from the preset's bridging, else from the default).
fn apply_morphology(a: &ScenarioArgs, s: &mut Scenario) -> Result<()> {
    if a.coating || a.delta.is_some() {
        let delta = match (a.delta, s.morphology) {
            (Some(d), _) => d,
            (None, Morphology::Coating { delta }) => delta,
            _ => return Err(Error::param("coating", "", "needs --delta")),
        };
        s.morphology = Morphology::Coating { delta };
    } else if a.bridging || a.alpha.is_some() || a.h0.is_some() {
        let (a0, h0) = match (s.morphology, crate::scenario::DEFAULT_BRIDGING) {
            (Morphology::Bridging { alpha, h0_d }, _)
            | (_, Morphology::Bridging { alpha, h0_d }) => (alpha, h0_d),
            _ => unreachable!("the default morphology is bridging"),
        };
        s.morphology = Morphology::Bridging {
            alpha: a.alpha.unwrap_or(a0),
            h0_d: a.h0.unwrap_or(h0),
        };
    }
    Ok(())
}

impl ComputeArgs {
    /// Set the tolerance and the references asked for on `s`.
    fn apply(&self, s: &mut Scenario) {
        if let Some(v) = self.tol {
            s.tol = v;
        }
        s.references.rigid |= self.rigid;
        s.references.rigid_punch |= self.rigid_punch;
        s.references.saturation_union |= self.saturation_union;
        s.references.c0_sensitivity |= self.c0_sensitivity;
        if self.no_uncemented {
            s.references.uncemented = false;
        }
    }
}
