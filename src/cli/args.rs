//! The scenario flags shared by `solve`, `network`, `sweep` and the application launcher
//! (`cempack` without a subcommand; a clap `flatten` struct):
//! a preset (optional), then flags that override its fields. What to compute on top of the
//! scenario (tolerance, references) is [`ComputeArgs`], shared by `solve` and `sweep`. How
//! the flags combine, and the help of those that are not catalogue parameters, are the
//! engine's ([`flags`]), shared with the Python package.

use crate::bond::BondModelKind;
use crate::catalogue::{Flag, Param};
use crate::error::Result;
use crate::scenario::Scenario;
use crate::scenario::flags::{self, Given, Reference};
use clap::{ArgMatches, Args, FromArgMatches};
use std::path::PathBuf;

/// The scenario: a preset (optional), then flags that override its fields.
#[derive(Clone, Debug, Default, Args)]
pub struct ScenarioArgs {
    #[arg(long, value_name = "FILE", help = flags::help("preset"))]
    pub preset: Option<PathBuf>,
    #[arg(long, conflicts_with = "pack", help = crate::catalogue::help("state"))]
    pub state: Option<u8>,
    #[arg(long, help = flags::help("sample"))]
    pub sample: Option<usize>,
    #[arg(long, value_enum, help = flags::help("samples"))]
    pub samples: Option<SamplesArg>,
    // Several values after one `--pack` are what a shell glob expands to.
    #[arg(
        long,
        value_name = "FILE|DIR|GLOB",
        num_args = 1..,
        action = clap::ArgAction::Append,
        help = flags::help("pack")
    )]
    pub pack: Vec<PathBuf>,
    #[arg(long, conflicts_with = "coating", help = flags::help("bridging"))]
    pub bridging: bool,
    #[arg(long, help = flags::help("coating"))]
    pub coating: bool,
    #[arg(long, value_enum, help = flags::help("model"))]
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
    #[arg(long, help = flags::help("rigid"))]
    pub rigid: bool,
    #[arg(long, help = flags::help("rigid-punch"))]
    pub rigid_punch: bool,
    #[arg(long, help = flags::help("saturation-union"))]
    pub saturation_union: bool,
    #[arg(long, help = flags::help("c0-sensitivity"))]
    pub c0_sensitivity: bool,
    #[arg(long, help = flags::help("no-uncemented"))]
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
    /// Every sample of the state or of the --pack set (means and standard deviations).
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
    let mut given = a.given();
    c.add_to(&mut given);
    flags::apply(base, &given)
}

/// `base` (the scenario of the preset the caller resolved) with the scenario flags applied,
/// validated.
pub fn scenario_from(a: &ScenarioArgs, base: Scenario) -> Result<Scenario> {
    flags::apply(base, &a.given())
}

impl ScenarioArgs {
    /// The value given for parameter `p` on the command line, if any.
    pub fn value(&self, p: Param) -> Option<f64> {
        self.params.get(p)
    }

    /// The scenario flags given (not the preset), for [`flags::apply`].
    fn given(&self) -> Given {
        let mut params: Vec<(Param, f64)> = self
            .state
            .map(|st| (Param::State, f64::from(st)))
            .into_iter()
            .collect();
        params.extend(self.params.values.iter().copied());
        Given {
            packs: self.pack.clone(),
            sample: self.sample,
            all_samples: self.samples == Some(SamplesArg::All),
            bridging: self.bridging,
            coating: self.coating,
            model: self.model.map(BondModelKind::from),
            params,
            references: Vec::new(),
        }
    }
}

impl ComputeArgs {
    /// Add the tolerance and the references asked for to `g`.
    fn add_to(&self, g: &mut Given) {
        g.params.extend(self.params.values.iter().copied());
        let on = [
            (Reference::Rigid, self.rigid),
            (Reference::RigidPunch, self.rigid_punch),
            (Reference::SaturationUnion, self.saturation_union),
            (Reference::C0Sensitivity, self.c0_sensitivity),
            (Reference::NoUncemented, self.no_uncemented),
        ];
        g.references
            .extend(on.into_iter().filter(|(_, on)| *on).map(|(r, _)| (r, true)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[derive(clap::Parser)]
    struct Both {
        #[command(flatten)]
        scenario: ScenarioArgs,
        #[command(flatten)]
        compute: ComputeArgs,
    }

    #[test]
    fn the_scenario_flags_are_the_engines_flag_table() {
        let mut cli: Vec<String> = Both::command()
            .get_arguments()
            .filter_map(|a| a.get_long().map(str::to_string))
            .collect();
        let mut engine: Vec<String> = flags::all().iter().map(|f| f.name().into()).collect();
        cli.sort();
        engine.sort();
        assert_eq!(cli, engine);
    }

    #[test]
    fn parsed_flags_reach_the_scenario() {
        use clap::Parser;
        let b = Both::try_parse_from([
            "x",
            "--state",
            "2",
            "--samples",
            "all",
            "--delta",
            "0.02",
            "--model",
            "slab",
            "--c0",
            "0.5",
            "--tol",
            "1e-6",
            "--rigid",
            "--no-uncemented",
        ])
        .unwrap();
        let s = scenario_of(&b.scenario, &b.compute).unwrap();
        assert_eq!(s.source, crate::scenario::PackSource::State(2));
        assert_eq!(s.samples, crate::scenario::Samples::All);
        assert_eq!(
            s.morphology,
            crate::network::Morphology::Coating { delta: 0.02 }
        );
        assert_eq!((s.model, s.c0, s.tol), (BondModelKind::Slab, 0.5, 1e-6));
        assert!(s.references.rigid && !s.references.uncemented);
    }
}
