//! `cempack sweep`: scenario parameters over lists or ranges (one, or several as a grid,
//! over one state or several), every point evaluated on the scenario's samples (as `solve`
//! takes them: one by default) in parallel, one tidy
//! row per point (or per point and sample; CSV with units, or JSON lines).

mod jobs;
mod merge;
mod output;
mod sensitivity;

use super::args::{ParamArg, PrecondArg, ScenarioArgs};
use crate::catalogue::Belongs;
use crate::error::{Error, Result};
use crate::network::Morphology;
use crate::scenario::{PackSource, Samples};
use crate::sweep::{self, Job, Param, tidy};
use clap::{ArgGroup, Args};
use jobs::{read_jobs, run_with_progress};
use output::write_job_rows;
use std::io::Write;
use std::path::PathBuf;

/// Sweep scenario parameters of a preset (or of the default scenario) and write one row
/// per point: the tidy table (docs/formats.md), or every report key with --wide.
///
/// Parameters are named by their flag, in the flag's unit (docs/quantities.md): alpha = a/R,
/// h0 in grain diameters d, delta = Δ/R, cement-g in Pa, … (older names a, gc, nuc are
/// accepted). Several parameters make a grid: one --values (or --range) per parameter, in
/// the order of --param; the first parameter varies slowest. Examples:
///   cempack sweep --param alpha --range 0.06:0.6:10 --log
///   cempack sweep --param alpha,h0 --values 0.1,0.2 --values 0,0.01 --states 1,3,5
///   cempack sweep --param h0 --values 0,0.01,0.05 --state 1 --per-sample --out h0.csv
///   cempack sweep --param alpha --values 0.1,0.2 --emit-jobs > jobs.txt   (one job per line)
///   cempack sweep --jobs jobs.txt --out part1.csv ;  cempack sweep --merge part*.csv
///   cempack sweep --param cement-g --sensitivity 5   (d ln K / d ln G_c at the default)
///   cempack sweep --param all --sensitivity 5        (every continuous parameter, ranked)
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("what").args(["values", "range", "sensitivity"]).requires("param")))]
#[command(group(ArgGroup::new("mode").args(["param", "jobs", "merge"]).required(true)))]
pub struct SweepArgs {
    #[arg(long, value_enum, hide_possible_values = true, value_delimiter = ',', help = param_help())]
    pub param: Vec<ParamArg>,
    /// Comma-separated values, e.g. 0.1,0.2,0.4; once per parameter of a grid, in the
    /// order of --param.
    #[arg(long, allow_hyphen_values = true, conflicts_with = "range")]
    pub values: Vec<String>,
    /// start:stop:n, n values inclusive; once per parameter of a grid, in the order of
    /// --param.
    #[arg(long)]
    pub range: Vec<String>,
    /// Local sensitivity d ln K/d ln x, d ln G/d ln x at the base scenario's value x₀ by
    /// central differences with a step of PCT % (and PCT/2 % to check linearity); prints a
    /// table, the four rows go to --out if given.
    #[arg(long, value_name = "PCT", allow_hyphen_values = true)]
    pub sensitivity: Option<f64>,
    /// Space the --range values evenly in log.
    #[arg(long, requires = "range")]
    pub log: bool,
    /// Run every point on each of these states (comma-separated, e.g. 1,3,5): one more
    /// axis of the grid, after the parameters.
    #[arg(long, value_name = "LIST", conflicts_with_all = ["state", "pack"])]
    pub states: Option<String>,
    /// The base scenario: a preset and/or the scenario flags of `cempack solve` (default:
    /// the default scenario on the embedded pack).
    #[command(flatten)]
    pub scenario: super::args::ScenarioArgs,
    #[command(flatten)]
    pub compute: super::args::ComputeArgs,
    /// Threads of each point's solve, 1 to 256 (default 1: the points run side by side).
    /// A job carries its count, so its rows are the same bits however the jobs are split,
    /// and those of `cempack solve --threads N`.
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// PCG preconditioner of each point's solve, as `cempack solve --precond`.
    #[arg(long, value_name = "NAME", value_enum)]
    pub precond: Option<PrecondArg>,
    /// Deprecated: one sample is the default, as in `solve` (sample 0, or `--sample K`;
    /// `--samples all` for the mean over every sample). Kept as `--sample 0`.
    #[arg(long, conflicts_with_all = ["sample", "samples"])]
    pub one_sample: bool,
    /// One row per point and sample (the values of each sample) instead of one row of
    /// means and spreads per point.
    #[arg(long, conflicts_with = "wide")]
    pub per_sample: bool,
    /// The columns of the table, comma-separated, in this order (default: the columns of
    /// docs/formats.md that some row fills); an unknown name is refused with the list.
    #[arg(
        long,
        value_name = "LIST",
        value_delimiter = ',',
        conflicts_with = "wide"
    )]
    pub columns: Option<Vec<String>>,
    /// The wide table: every key of each point's `cempack solve --json` report, flattened.
    #[arg(long)]
    pub wide: bool,
    /// Write JSON lines instead of CSV.
    #[arg(long)]
    pub jsonl: bool,
    /// Output file (default: standard output).
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Print the jobs (one JSON object per line: parameters, values, scenario, solver
    /// threads) and run nothing.
    #[arg(long)]
    pub emit_jobs: bool,
    /// Run the jobs of a file written by --emit-jobs (or any subset of its lines).
    #[arg(long, value_name = "FILE")]
    pub jobs: Option<PathBuf>,
    /// Join sweep outputs (CSV and/or JSON lines) into one, in sweep order.
    #[arg(long, num_args = 1.., value_name = "FILES")]
    pub merge: Vec<PathBuf>,
}

/// The help of `--param`: the parameters by name (from the catalogue), their aliases, and
/// `all` for sensitivities.
fn param_help() -> String {
    let names: Vec<String> = Param::ALL
        .iter()
        .map(|p| match p.def().aliases {
            [] => p.id().to_string(),
            al => format!("{} (or {})", p.id(), al.join(", ")),
        })
        .collect();
    format!(
        "Parameters to sweep, comma-separated (several make a grid), named by their flag: {}; \
         with --sensitivity one, or `all` (every continuous parameter of the scenario, ranked)",
        names.join(", ")
    )
}

/// Run `cempack sweep`.
pub fn run(a: SweepArgs) -> Result<()> {
    check_flags(&a)?;
    if !a.merge.is_empty() {
        return merge::run_merge(&a);
    }
    let jobs = match &a.jobs {
        Some(path) => read_jobs(path)?,
        None => {
            let Some(mut jobs) = plan(&a)? else {
                return Ok(());
            };
            for j in &mut jobs {
                pin(j, &a);
            }
            jobs
        }
    };
    if a.emit_jobs {
        let mut out = std::io::stdout().lock();
        for j in &jobs {
            // A job runs from any directory: a relative pack path is made absolute.
            let mut j = j.clone();
            let files = j.scenario.source.files();
            if files.iter().any(|p| p.is_relative()) {
                let abs = files
                    .iter()
                    .map(|p| std::path::absolute(p).map_err(|e| Error::io(p.display(), e)))
                    .collect::<Result<Vec<_>>>()?;
                if let Some(src) = PackSource::of_files(&abs) {
                    j.scenario.source = src;
                }
            }
            let line = serde_json::to_string(&j)
                .map_err(|e| Error::Numerical(format!("cannot serialise a job: {e}")))?;
            writeln!(out, "{line}").map_err(|e| Error::io("<stdout>", e))?;
        }
        return Ok(());
    }
    let t0 = std::time::Instant::now();
    let results = run_with_progress(&jobs);
    let mut reports = Vec::with_capacity(jobs.len());
    for (j, r) in jobs.iter().zip(results) {
        reports.push(r.map_err(|e| Error::Numerical(format!("sweep {}: {e}", point_text(j))))?);
    }
    write_job_rows(&jobs, &reports, &a)?;
    eprintln!(
        "sweep: {} point(s) in {:.1} s",
        jobs.len(),
        t0.elapsed().as_secs_f64()
    );
    Ok(())
}

/// The flags that do not apply to what was asked are refused, each with the reason.
fn check_flags(a: &SweepArgs) -> Result<()> {
    // A flag misplaced is not a bad value: the message names the flag itself.
    let refuse = |flag: &str, why: &str| Err(Error::format(format!("--{flag}"), why));
    if let Some(t) = a.threads {
        crate::solver::check_threads(t)?;
    }
    if let Some(c) = &a.columns {
        tidy::check_columns(c)?;
    }
    let table_flag = if a.per_sample {
        Some("per-sample")
    } else if a.columns.is_some() {
        Some("columns")
    } else if a.wide {
        Some("wide")
    } else {
        None
    };
    if !a.merge.is_empty()
        && let Some(f) = table_flag
    {
        return refuse(
            f,
            "does not apply to --merge: the merge keeps its inputs' table",
        );
    }
    if a.jobs.is_some() || !a.merge.is_empty() {
        for (set, f) in [
            (a.threads.is_some(), "threads"),
            (a.precond.is_some(), "precond"),
        ] {
            if set {
                return refuse(
                    f,
                    "does not apply to --jobs or --merge: each job carries its own",
                );
            }
        }
    }
    if a.emit_jobs
        && let Some(f) = table_flag
    {
        return refuse(
            f,
            "does not apply to --emit-jobs: give it to the command that runs the jobs (--jobs)",
        );
    }
    if a.sensitivity.is_some() {
        if a.states.is_some() {
            return refuse(
                "states",
                "does not apply to --sensitivity: one scenario's slopes",
            );
        }
        if let Some(f) = table_flag {
            return refuse(f, "does not apply to --sensitivity");
        }
    }
    Ok(())
}

/// The solver settings of the flags pinned in a job built here.
fn pin(j: &mut Job, a: &SweepArgs) {
    j.threads = a.threads.unwrap_or(1);
    j.precond = a.precond.map(|p| p.0);
}

/// A point as text for messages: `alpha = 0.1, h0 = 0`.
fn point_text(j: &Job) -> String {
    let c: Vec<String> = j
        .coordinates()
        .iter()
        .map(|(p, v)| format!("{} = {v}", p.name()))
        .collect();
    c.join(", ")
}

/// The jobs of the flags' grid (`None` once a sensitivity table has been printed).
fn plan(a: &SweepArgs) -> Result<Option<Vec<Job>>> {
    let params: Vec<Option<Param>> = a
        .param
        .iter()
        .map(|p| match p {
            ParamArg::One(p) => Some(*p),
            ParamArg::All => None,
        })
        .collect();
    if a.sensitivity.is_some() && params.len() > 1 {
        return Err(Error::param(
            "param",
            a.param.len(),
            "--sensitivity takes one parameter (or `all`)",
        ));
    }
    if params.contains(&None) && (a.sensitivity.is_none() || params.len() > 1) {
        return Err(Error::param(
            "param",
            "all",
            "`all` ranks sensitivities: it needs --sensitivity PCT",
        ));
    }
    let first = params.first().copied().flatten();
    let mut base = super::args::scenario_of(&scenario_args(a, first)?, &a.compute)?;
    let states =
        match &a.states {
            Some(s) => Some(sweep::parse_values(s).map_err(|_| {
                Error::param("states", s, "must be a comma-separated list of states")
            })?),
            None => None,
        };
    // The samples are the scenario's, as `solve` takes them: the same flags give the same
    // K in both.
    if a.one_sample {
        eprintln!("warning: --one-sample is deprecated: one sample is the default");
        base.samples = Samples::One(0);
    }
    if a.sensitivity.is_some() {
        let pct = a.sensitivity.unwrap_or_default();
        match first {
            None => sensitivity::run_sensitivity_all(&base, pct, a)?,
            Some(p) => sensitivity::run_sensitivity(&base, p, pct, a)?,
        }
        return Ok(None);
    }
    let params: Vec<Param> = params.into_iter().flatten().collect();
    let specs: Vec<Vec<f64>> = match (a.values.len(), a.range.len()) {
        (n, 0) if n == params.len() => a
            .values
            .iter()
            .map(|v| sweep::parse_values(v))
            .collect::<Result<_>>()?,
        (0, n) if n == params.len() => a
            .range
            .iter()
            .map(|r| sweep::parse_range(r, a.log))
            .collect::<Result<_>>()?,
        (0, 0) => {
            return Err(Error::param(
                "param",
                params[0].name(),
                "needs --values or --range",
            ));
        }
        (v, r) => {
            return Err(Error::param(
                "param",
                params
                    .iter()
                    .map(|p| p.name())
                    .collect::<Vec<_>>()
                    .join(","),
                &format!(
                    "names {} parameter(s) but {} value list(s) were given: one --values (or \
                     one --range) per parameter, in the order of --param",
                    params.len(),
                    v + r
                ),
            ));
        }
    };
    let mut axes: Vec<(Param, Vec<f64>)> = params.into_iter().zip(specs).collect();
    if let Some(s) = states {
        if axes.iter().any(|(p, _)| *p == Param::State) {
            return Err(Error::format(
                "--states",
                "the grid already sweeps state (--param state)",
            ));
        }
        axes.push((Param::State, s));
    }
    sweep::grid(&base, &axes).map(Some)
}

/// The scenario flags of a sweep of `param`: Δ is a coating parameter, so a sweep of it on
/// the default scenario (no preset, no morphology flag) or with `--coating` alone runs
/// coating (each point sets its own Δ). α, h0 and Δ asked of the other morphology are
/// refused by [`Param::apply`].
fn scenario_args(a: &SweepArgs, param: Option<Param>) -> Result<ScenarioArgs> {
    let mut s = a.scenario.clone();
    let bridging_flags = s.bridging
        || s.params
            .values
            .iter()
            .any(|(p, _)| p.def().belongs == Belongs::Bridging);
    if param == Some(Param::Delta) && s.value(Param::Delta).is_none() && !bridging_flags {
        let preset_coats = match &s.preset {
            Some(p) => matches!(
                crate::preset::load(p)?.scenario.morphology,
                Morphology::Coating { .. }
            ),
            None => false,
        };
        if !preset_coats && (s.coating || s.preset.is_none()) {
            let Morphology::Coating { delta } = crate::scenario::DEFAULT_COATING else {
                unreachable!("the default coating is a coating")
            };
            s.coating = true;
            s.params.values.push((Param::Delta, delta));
            s.params.values.sort_by_key(|(p, _)| *p);
        }
    }
    Ok(s)
}
