//! The scenario flags shared by `solve`, `network`, `sweep` and the application launcher
//! (`cempack` without a subcommand; a clap `flatten` struct):
//! a preset (optional), then flags that override its fields. What to compute on top of the
//! scenario (tolerance, references) is [`ComputeArgs`], shared by `solve` and `sweep`.

use crate::bond::BondModelKind;
use crate::catalogue::{Belongs, Flag, Param};
use crate::error::{Error, Result};
use crate::network::Morphology;
use crate::scenario::{PackSource, Samples, Scenario};
use clap::{ArgMatches, Args, FromArgMatches};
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
    /// `--samples all`: every sample of the state (means and standard deviations).
    #[arg(long, value_enum)]
    pub samples: Option<SamplesArg>,
    /// A pack file: native .cpk or LAMMPS text dump. Its grain material (the file's
    /// metadata) is used; --grain-e/--grain-nu that differ from it are refused.
    #[arg(long)]
    pub pack: Option<PathBuf>,
    /// Bridging cementation with bond radius α = a/R and range h0 (in d).
    #[arg(long, conflicts_with = "coating")]
    pub bridging: bool,
    /// Grain coating of thickness Δ.
    #[arg(long)]
    pub coating: bool,
    /// Bond stiffness model.
    #[arg(long, value_enum)]
    pub model: Option<ModelArg>,
    /// The parameter flags of the catalogue (`--alpha`, `--h0`, `--delta`, `--cement-g`, …).
    #[command(flatten)]
    pub params: ParamFlags<false>,
}

/// What to compute on the scenario besides the moduli: the solve's tolerance and the
/// optional references.
#[derive(Debug, Default, Args)]
pub struct ComputeArgs {
    /// The compute flags of the catalogue (`--tol`).
    #[command(flatten)]
    pub params: ParamFlags<true>,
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

/// One flag `--{id}` per catalogue parameter of a flag group (the scenario's, or with
/// `COMPUTE` what to compute): declared from [`crate::catalogue::PARAMETERS`], help text
/// from [`crate::catalogue::help`]. The values given, in catalogue order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ParamFlags<const COMPUTE: bool> {
    pub values: Vec<(Param, f64)>,
}

impl<const COMPUTE: bool> ParamFlags<COMPUTE> {
    /// The parameters of this group.
    fn params() -> impl Iterator<Item = Param> {
        let group = if COMPUTE {
            Flag::Compute
        } else {
            Flag::Scenario
        };
        Param::ALL
            .into_iter()
            .filter(move |p| p.def().flag == group)
    }

    /// The value given for `p`, if any.
    pub fn get(&self, p: Param) -> Option<f64> {
        self.values.iter().find(|(q, _)| *q == p).map(|(_, v)| *v)
    }
}

impl<const COMPUTE: bool> FromArgMatches for ParamFlags<COMPUTE> {
    fn from_arg_matches(m: &ArgMatches) -> std::result::Result<Self, clap::Error> {
        let mut f = ParamFlags::default();
        f.update_from_arg_matches(m)?;
        Ok(f)
    }

    fn update_from_arg_matches(&mut self, m: &ArgMatches) -> std::result::Result<(), clap::Error> {
        for p in Self::params() {
            if let Some(v) = m.get_one::<f64>(p.id()) {
                self.values.retain(|(q, _)| *q != p);
                self.values.push((p, *v));
            }
        }
        self.values.sort_by_key(|(p, _)| *p);
        Ok(())
    }
}

impl<const COMPUTE: bool> Args for ParamFlags<COMPUTE> {
    fn augment_args(mut cmd: clap::Command) -> clap::Command {
        for p in Self::params() {
            cmd = cmd.arg(
                clap::Arg::new(p.id())
                    .long(p.id())
                    .value_parser(clap::value_parser!(f64))
                    .allow_negative_numbers(true)
                    .help(crate::catalogue::help(p.id())),
            );
        }
        cmd
    }

    fn augment_args_for_update(cmd: clap::Command) -> clap::Command {
        Self::augment_args(cmd)
    }
}

/// A clap [`clap::ValueEnum`] over an engine enum that lists its values (`ALL`) and names
/// them (`name()`): the command line offers exactly the engine's names, and a wrong one is
/// clap's one-line error listing them.
macro_rules! engine_value_enum {
    ($(#[$doc:meta])* $arg:ident, $ty:ty) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub struct $arg(pub $ty);

        impl clap::ValueEnum for $arg {
            fn value_variants<'a>() -> &'a [Self] {
                static ALL: std::sync::OnceLock<Vec<$arg>> = std::sync::OnceLock::new();
                ALL.get_or_init(|| <$ty>::ALL.iter().map(|&x| $arg(x)).collect())
            }
            fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
                Some(clap::builder::PossibleValue::new(self.0.name()))
            }
        }
    };
}

engine_value_enum!(
    /// `--precond` values: [`crate::solver::Preconditioner`] by name.
    PrecondArg,
    crate::solver::Preconditioner
);
engine_value_enum!(
    /// `--krylov` values: [`crate::solver::Krylov`] by name.
    KrylovArg,
    crate::solver::Krylov
);

/// `--samples` values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum SamplesArg {
    /// Every sample of the state (means and standard deviations).
    All,
}

/// `sweep --param` values: a catalogue parameter by its id (older names are aliases), or
/// `all` (sensitivities of every continuous parameter).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParamArg {
    One(Param),
    All,
}

impl clap::ValueEnum for ParamArg {
    fn value_variants<'a>() -> &'a [Self] {
        static ALL: std::sync::OnceLock<Vec<ParamArg>> = std::sync::OnceLock::new();
        ALL.get_or_init(|| {
            let mut v: Vec<ParamArg> = Param::ALL.into_iter().map(ParamArg::One).collect();
            v.push(ParamArg::All);
            v
        })
    }
    fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
        Some(match self {
            ParamArg::One(p) => {
                clap::builder::PossibleValue::new(p.id()).aliases(p.def().aliases.iter().copied())
            }
            ParamArg::All => clap::builder::PossibleValue::new("all"),
        })
    }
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
    c.apply(&mut s)?;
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
    /// The value given for parameter `p` on the command line, if any.
    pub fn value(&self, p: Param) -> Option<f64> {
        self.params.get(p)
    }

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
        for &(p, v) in &self.params.values {
            p.set(&mut s, v)?;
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
    if a.samples == Some(SamplesArg::All) {
        s.samples = Samples::All;
    }
    Ok(())
}

/// The morphology the flags ask for: `--bridging` or a bridging parameter (`--alpha`,
/// `--h0`), `--coating` or a coating parameter (`--delta`); both at once is refused. A
/// scenario of the other morphology is switched: to bridging with the default α and h0
/// (the flags then override them); to coating with the `--delta` given (coating without a
/// thickness is refused).
fn apply_morphology(a: &ScenarioArgs, s: &mut Scenario) -> Result<()> {
    let given = |b: Belongs| {
        a.params
            .values
            .iter()
            .filter(|(p, _)| p.def().belongs == b)
            .map(|(p, _)| format!("--{}", p.id()))
            .collect::<Vec<_>>()
    };
    let (mut bridging, mut coating) = (given(Belongs::Bridging), given(Belongs::Coating));
    if a.bridging {
        bridging.insert(0, "--bridging".into());
    }
    if a.coating {
        coating.insert(0, "--coating".into());
    }
    match (bridging.is_empty(), coating.is_empty()) {
        (false, false) => Err(Error::param(
            "morphology",
            format!("{} {}", bridging.join(" "), coating.join(" ")),
            &format!(
                "{} ask for bridging and {} for coating: choose one",
                bridging.join(", "),
                coating.join(", ")
            ),
        )),
        (true, false) if !matches!(s.morphology, Morphology::Coating { .. }) => {
            let delta = a
                .value(Param::Delta)
                .ok_or_else(|| Error::param("coating", "", "needs --delta"))?;
            s.morphology = Morphology::Coating { delta };
            Ok(())
        }
        (false, true) if !matches!(s.morphology, Morphology::Bridging { .. }) => {
            s.morphology = crate::scenario::DEFAULT_BRIDGING;
            Ok(())
        }
        _ => Ok(()),
    }
}

impl ComputeArgs {
    /// Set the tolerance and the references asked for on `s`.
    fn apply(&self, s: &mut Scenario) -> Result<()> {
        for &(p, v) in &self.params.values {
            p.set(s, v)?;
        }
        s.references.rigid |= self.rigid;
        s.references.rigid_punch |= self.rigid_punch;
        s.references.saturation_union |= self.saturation_union;
        s.references.c0_sensitivity |= self.c0_sensitivity;
        if self.no_uncemented {
            s.references.uncemented = false;
        }
        Ok(())
    }
}
