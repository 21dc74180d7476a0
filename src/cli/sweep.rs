//! `cempack sweep`: one scenario parameter over a list or range, every point evaluated
//! (on the scenario's samples, as `solve` takes them) in parallel, one flat row per point (CSV with units, or JSON lines).

use super::args::{ParamArg, ScenarioArgs};
use crate::catalogue::Belongs;
use crate::error::{Error, Result};
use crate::network::Morphology;
use crate::scenario::{PackSource, Report, Samples, Scenario};
use crate::sweep::{self, Job, Param, rows};
use clap::{ArgGroup, Args};
use indicatif::{ProgressBar, ProgressStyle};
use std::io::{IsTerminal, Write};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Sweep one parameter of a preset (or of the default scenario) and write one row per value,
/// each row the full flattened `cempack solve --json` result.
///
/// Parameters are named by their flag, in the flag's unit (docs/quantities.md): alpha = a/R,
/// h0 in grain diameters d, delta = Δ/R, cement-g in Pa, … (older names a, gc, nuc are
/// accepted). Examples:
///   cempack sweep --param alpha --range 0.06:0.6:10 --log
///   cempack sweep --param h0 --values 0,0.01,0.05 --jsonl --out h0.jsonl
///   cempack sweep --param alpha --values 0.1,0.2 --emit-jobs > jobs.txt   (one job per line)
///   cempack sweep --jobs jobs.txt --out part1.csv ;  cempack sweep --merge part*.csv
///   cempack sweep --param cement-g --sensitivity 5   (d ln K / d ln G_c at the default)
///   cempack sweep --param all --sensitivity 5        (every continuous parameter, ranked)
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("what").args(["values", "range", "sensitivity"]).requires("param")))]
#[command(group(ArgGroup::new("mode").args(["param", "jobs", "merge"]).required(true)))]
pub struct SweepArgs {
    #[arg(long, value_enum, hide_possible_values = true, help = param_help())]
    pub param: Option<ParamArg>,
    /// Comma-separated values, e.g. 0.1,0.2,0.4.
    #[arg(long, allow_hyphen_values = true)]
    pub values: Option<String>,
    /// start:stop:n, n values inclusive.
    #[arg(long)]
    pub range: Option<String>,
    /// Local sensitivity d ln K/d ln x, d ln G/d ln x at the base scenario's value x₀ by
    /// central differences with a step of PCT % (and PCT/2 % to check linearity); prints a
    /// table, the four rows go to --out if given.
    #[arg(long, value_name = "PCT", allow_hyphen_values = true)]
    pub sensitivity: Option<f64>,
    /// Space the --range values evenly in log.
    #[arg(long, requires = "range")]
    pub log: bool,
    /// The base scenario: a preset and/or the scenario flags of `cempack solve` (default:
    /// the default scenario on the embedded pack).
    #[command(flatten)]
    pub scenario: super::args::ScenarioArgs,
    #[command(flatten)]
    pub compute: super::args::ComputeArgs,
    /// Deprecated: one sample is the default, as in `solve` (sample 0, or `--sample K`;
    /// `--samples all` for the mean over every sample). Kept as `--sample 0`.
    #[arg(long, conflicts_with_all = ["sample", "samples"])]
    pub one_sample: bool,
    /// Write JSON lines instead of CSV.
    #[arg(long)]
    pub jsonl: bool,
    /// Output file (default: standard output).
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Print the jobs (one JSON object per line: param, value, scenario) and run nothing.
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
        "Parameter to sweep, named by its flag: {}; with --sensitivity also `all` (every \
         continuous parameter of the scenario, ranked)",
        names.join(", ")
    )
}

/// Run `cempack sweep`.
pub fn run(a: SweepArgs) -> Result<()> {
    if !a.merge.is_empty() {
        return run_merge(&a);
    }
    let jobs = match &a.jobs {
        Some(path) => read_jobs(path)?,
        None => {
            let param = match (a.param, a.sensitivity) {
                (Some(ParamArg::One(p)), _) => Some(p),
                (Some(ParamArg::All), Some(_)) => None,
                _ => {
                    return Err(Error::param(
                        "param",
                        "all",
                        "`all` ranks sensitivities: it needs --sensitivity PCT",
                    ));
                }
            };
            let mut base = super::args::scenario_of(&scenario_args(&a, param)?, &a.compute)?;
            // The samples are the scenario's, as `solve` takes them: the same flags give
            // the same K in both.
            if a.one_sample {
                eprintln!("warning: --one-sample is deprecated: one sample is the default");
                base.samples = Samples::One(0);
            }
            let Some(param) = param else {
                let pct = a.sensitivity.unwrap_or_default();
                return run_sensitivity_all(&base, pct, &a);
            };
            if let Some(pct) = a.sensitivity {
                return run_sensitivity(&base, param, pct, &a);
            }
            let values = match (&a.values, &a.range) {
                (Some(v), _) => sweep::parse_values(v)?,
                (None, Some(r)) => sweep::parse_range(r, a.log)?,
                (None, None) => {
                    return Err(Error::param(
                        "param",
                        param.name(),
                        "needs --values or --range",
                    ));
                }
            };
            sweep::jobs(&base, param, &values)?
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
        reports.push(r.map_err(|e| {
            Error::Numerical(format!("sweep {} = {}: {e}", j.param.name(), j.value))
        })?);
    }
    write_job_rows(&jobs, &reports, &a)?;
    eprintln!(
        "sweep: {} point(s) in {:.1} s",
        jobs.len(),
        t0.elapsed().as_secs_f64()
    );
    Ok(())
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

/// `--sensitivity`: four jobs around the base value, the slope table on stdout.
fn run_sensitivity(base: &Scenario, param: Param, pct: f64, a: &SweepArgs) -> Result<()> {
    use crate::sweep::sensitivity as sens;
    let x0 = sens::base_value(param, base)?;
    let xs = sens::values(x0, pct)?;
    let jobs = sweep::jobs(base, param, &xs)?;
    let t0 = std::time::Instant::now();
    let mut reports = Vec::new();
    for (j, r) in jobs.iter().zip(run_with_progress(&jobs)) {
        reports.push(r.map_err(|e| {
            Error::Numerical(format!("sweep {} = {}: {e}", j.param.name(), j.value))
        })?);
    }
    if a.out.is_some() {
        write_job_rows(&jobs, &reports, a)?;
    }
    let slopes = sens::slopes(pct, &xs, &reports)?;
    let text = if a.jsonl {
        let mut s = String::new();
        for sl in &slopes {
            let line = serde_json::to_string(sl)
                .map_err(|e| Error::Numerical(format!("cannot serialise a slope: {e}")))?;
            s.push_str(&line);
            s.push('\n');
        }
        s
    } else {
        sens::table(param, x0, &slopes)
    };
    std::io::stdout()
        .write_all(text.as_bytes())
        .map_err(|e| Error::io("<stdout>", e))?;
    eprintln!("sweep: 4 points in {:.1} s", t0.elapsed().as_secs_f64());
    Ok(())
}

/// `--param all --sensitivity`: the four points of every continuous parameter in one
/// parallel run, the parameters ranked on stdout (JSON lines: one slope per line with its
/// `param`).
fn run_sensitivity_all(base: &Scenario, pct: f64, a: &SweepArgs) -> Result<()> {
    use crate::sweep::sensitivity as sens;
    let t0 = std::time::Instant::now();
    let plan = sens::plan(base, &sens::params_of(base), pct);
    let jobs = &plan.jobs;
    let ranked = plan.ranked(&run_with_progress(jobs));
    let text = if a.jsonl {
        let rows: Vec<String> = sens::json_rows(&ranked)
            .iter()
            .map(|v| v.to_string() + "\n")
            .collect();
        rows.concat()
    } else {
        sens::ranking_table(pct, &ranked)
    };
    std::io::stdout()
        .write_all(text.as_bytes())
        .map_err(|e| Error::io("<stdout>", e))?;
    eprintln!(
        "sweep: {} points in {:.1} s",
        jobs.len(),
        t0.elapsed().as_secs_f64()
    );
    Ok(())
}

/// Evaluate with an indicatif bar on a terminal, plain `done k/n` lines otherwise.
fn run_with_progress(jobs: &[Job]) -> Vec<Result<crate::scenario::Report>> {
    let n = jobs.len();
    let tty = std::io::stderr().is_terminal();
    let bar = tty.then(|| {
        let b = ProgressBar::new(n as u64);
        if let Ok(st) = ProgressStyle::with_template("{bar:40} {pos}/{len} {elapsed} eta {eta}") {
            b.set_style(st);
        }
        b
    });
    let count = AtomicUsize::new(0);
    let done = |k: usize| {
        let c = count.fetch_add(1, Ordering::Relaxed) + 1;
        match &bar {
            Some(b) => b.inc(1),
            None => eprintln!(
                "sweep: {c}/{n} done ({} = {})",
                jobs[k].param.name(),
                jobs[k].value
            ),
        }
    };
    let r = sweep::run(jobs, &sweep::eval::evaluate, &done);
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    r
}

fn read_jobs(path: &std::path::Path) -> Result<Vec<Job>> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path.display(), e))?;
    text.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(n, l)| {
            let j: Job = serde_json::from_str(l)
                .map_err(|e| Error::format(format!("{}:{}", path.display(), n + 1), e))?;
            let place = || format!("{}:{}", path.display(), n + 1);
            j.scenario
                .validate()
                .map_err(|e| Error::format(place(), e))?;
            if !j.param.fits(j.scenario.morphology) {
                return Err(Error::format(
                    place(),
                    format!(
                        "the job sweeps {}, which its scenario's morphology does not have",
                        j.param.name()
                    ),
                ));
            }
            Ok(j)
        })
        .collect()
}

/// The rows of `jobs` and their reports: JSON lines each with the `provenance` of its job
/// (its scenario, its packs), CSV after the provenance block of the whole sweep.
fn write_job_rows(jobs: &[Job], reports: &[Report], a: &SweepArgs) -> Result<()> {
    let scenarios = jobs.iter().map(|j| j.scenario.clone()).collect();
    let mut all = super::provenance::of(scenarios, &[]);
    let mut out = Vec::with_capacity(jobs.len());
    for (j, r) in jobs.iter().zip(reports) {
        all.add_packs(&r.packs);
        let mut row = rows::row(j, r);
        if a.jsonl {
            let p = super::provenance::of(vec![j.scenario.clone()], &r.packs);
            row.insert("provenance".into(), to_json(&p)?);
        }
        out.push(row);
    }
    write_rows(&out, &all, a)
}

fn to_json<T: serde::Serialize>(v: &T) -> Result<serde_json::Value> {
    serde_json::to_value(v).map_err(|e| Error::Numerical(format!("cannot serialise: {e}")))
}

/// `--merge`: the rows of the inputs in sweep order. A CSV output starts with the
/// provenance block of the merge (this command), the scenarios and packs the inputs
/// record, and one `input` line per file (its SHA-256 and the commit it was written by).
fn run_merge(a: &SweepArgs) -> Result<()> {
    let mut block = super::provenance::of(Vec::new(), &[]);
    let mut inputs = Vec::with_capacity(a.merge.len());
    let mut input_lines = String::new();
    let mut seen: Vec<(PathBuf, String, &PathBuf)> = Vec::new();
    for path in &a.merge {
        let input = rows::read_input(path)?;
        let canon = std::fs::canonicalize(path).map_err(|e| Error::io(path.display(), e))?;
        if let Some((_, _, first)) = seen
            .iter()
            .find(|(c, h, _)| *c == canon || *h == input.sha256)
        {
            return Err(Error::param(
                "merge",
                path.display(),
                &format!(
                    "is given twice: it is {} (same file or same contents); each input once",
                    first.display()
                ),
            ));
        }
        seen.push((canon, input.sha256.clone(), path));
        let mut commit = "unknown".to_string();
        let block_of_csv = crate::provenance::parse_comment_block(
            &input
                .comments
                .iter()
                .map(String::as_str)
                .collect::<Vec<_>>(),
        );
        for (k, v) in block_of_csv {
            match k {
                "commit" => commit = v.to_string(),
                "scenario" => {
                    let sc: Scenario = serde_json::from_str(v).map_err(|e| {
                        Error::format(path.display(), format!("provenance scenario: {e}"))
                    })?;
                    block.scenarios.push(sc);
                }
                "pack" => block.add_packs(&[pack_line(v, path)?]),
                _ => {}
            }
        }
        for row in &input.rows {
            if let Some(p) = row.get("provenance") {
                let p: crate::provenance::Provenance = serde_json::from_value(p.clone())
                    .map_err(|e| Error::format(path.display(), format!("provenance: {e}")))?;
                commit = p.commit.clone();
                block.scenarios.extend(p.scenarios);
                block.add_packs(&p.packs);
            }
        }
        input_lines.push_str(&format!(
            "# input: sha256 {} commit {commit} {}\n",
            input.sha256,
            path.display()
        ));
        inputs.push(input);
    }
    let rows = rows::merge_inputs(inputs);
    write_rows_with(&rows, &block, &input_lines, a)
}

/// A `# pack: sample K sha256 HEX FILE` value read back.
fn pack_line(v: &str, path: &std::path::Path) -> Result<crate::provenance::PackDigest> {
    let bad = || Error::format(path.display(), format!("provenance pack line `{v}`"));
    let mut w = v.splitn(5, ' ');
    let (Some("sample"), Some(k), Some("sha256"), Some(h), Some(f)) =
        (w.next(), w.next(), w.next(), w.next(), w.next())
    else {
        return Err(bad());
    };
    Ok(crate::provenance::PackDigest {
        sample: k.parse().map_err(|_| bad())?,
        file: f.to_string(),
        sha256: h.to_string(),
    })
}

fn write_rows(r: &[rows::Row], prov: &crate::provenance::Provenance, a: &SweepArgs) -> Result<()> {
    write_rows_with(r, prov, "", a)
}

/// Write `r` as JSON lines (as they are) or as CSV after the comment block of `prov` and
/// the `extra` comment lines (the rows' own `provenance` objects left out).
fn write_rows_with(
    r: &[rows::Row],
    prov: &crate::provenance::Provenance,
    extra: &str,
    a: &SweepArgs,
) -> Result<()> {
    let mut buf = Vec::new();
    let res = if a.jsonl {
        rows::write_jsonl(r, &mut buf)
    } else {
        buf.extend_from_slice(prov.comment_block().as_bytes());
        buf.extend_from_slice(extra.as_bytes());
        let flat: Vec<rows::Row> = r
            .iter()
            .map(|row| {
                let mut row = row.clone();
                row.remove("provenance");
                row
            })
            .collect();
        rows::write_csv(&flat, &mut buf)
    };
    res.map_err(|e| Error::io("<buffer>", e))?;
    match &a.out {
        Some(p) => std::fs::write(p, buf).map_err(|e| Error::io(p.display(), e)),
        None => std::io::stdout()
            .write_all(&buf)
            .map_err(|e| Error::io("<stdout>", e)),
    }
}
