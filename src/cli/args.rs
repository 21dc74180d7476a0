//! The scenario flags shared by `solve`, `network`, `sweep` and the application launcher
//! (`cempack` without a subcommand; a clap `flatten` struct):
//! a preset (optional), then flags that override its fields. What to compute on top of the
//! scenario (tolerance, references) is [`ComputeArgs`], shared by `solve` and `sweep`. How
//! the flags combine is the engine's ([`flags::apply`]), shared with the Python package.

use crate::bond::BondModelKind;
use crate::error::Result;
use crate::scenario::Scenario;
use crate::scenario::flags::{self, FlagValue};
use clap::Args;
use std::path::PathBuf;

/// The scenario: a preset (optional), then flags that override its fields.
#[derive(Debug, Default, Args)]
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
    /// A pack file: native .cpk or LAMMPS text dump.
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
    let mut given = Vec::new();
    if let Some(p) = &a.preset {
        given.push((
            "preset".to_string(),
            FlagValue::Text(p.display().to_string()),
        ));
    }
    given.extend(a.flags());
    given.extend(c.flags());
    crate::preset::apply_flags(Scenario::default(), &given)
}

/// `base` (the scenario of the preset the caller resolved) with the scenario flags applied,
/// validated.
pub fn scenario_from(a: &ScenarioArgs, base: Scenario) -> Result<Scenario> {
    flags::apply(base, &a.flags())
}

fn number(name: &str, v: Option<f64>) -> Option<(String, FlagValue)> {
    v.map(|x| (name.to_string(), FlagValue::Number(x)))
}

fn switch(name: &str, on: bool) -> Option<(String, FlagValue)> {
    on.then(|| (name.to_string(), FlagValue::Switch(true)))
}

fn text(name: &str, v: Option<String>) -> Option<(String, FlagValue)> {
    v.map(|t| (name.to_string(), FlagValue::Text(t)))
}

impl ScenarioArgs {
    /// The scenario flags given (not the preset), for [`flags::apply`].
    fn flags(&self) -> Vec<(String, FlagValue)> {
        let path = |p: &Option<PathBuf>| p.as_ref().map(|p| p.display().to_string());
        [
            number("state", self.state.map(f64::from)),
            text("pack", path(&self.pack)),
            number("sample", self.sample.map(|k| k as f64)),
            text("samples", self.samples.clone()),
            switch("bridging", self.bridging),
            number("alpha", self.alpha),
            number("h0", self.h0),
            switch("coating", self.coating),
            number("delta", self.delta),
            text(
                "model",
                self.model.map(|m| BondModelKind::from(m).name().into()),
            ),
            number("grain-e", self.grain_e),
            number("grain-nu", self.grain_nu),
            number("cement-g", self.cement_g),
            number("cement-nu", self.cement_nu),
            number("c0", self.c0),
        ]
        .into_iter()
        .flatten()
        .collect()
    }
}

impl ComputeArgs {
    /// The tolerance and the references asked for, for [`flags::apply`].
    fn flags(&self) -> Vec<(String, FlagValue)> {
        [
            number("tol", self.tol),
            switch("rigid", self.rigid),
            switch("rigid-punch", self.rigid_punch),
            switch("saturation-union", self.saturation_union),
            switch("c0-sensitivity", self.c0_sensitivity),
            switch("no-uncemented", self.no_uncemented),
        ]
        .into_iter()
        .flatten()
        .collect()
    }
}
