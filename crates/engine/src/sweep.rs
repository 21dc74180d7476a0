//! Parameter sweeps: one scenario parameter over a list or range of values →
//! a list of independent [`Job`]s, evaluated in parallel (rayon) into typed [`Report`]s,
//! which only the writers of [`rows`] flatten into rows (CSV with a units header, or JSON
//! lines).
//!
//! A job is self-contained (parameter, value, full scenario), so a sweep can be cut into
//! lines for a batch scheduler (`--emit-jobs`), run anywhere, and joined again
//! ([`rows::merge`]). The engine side knows nothing of the terminal: progress is a
//! callback.

pub mod eval;
pub mod rows;
pub mod sensitivity;
pub mod tidy;

use crate::error::{Error, Result};
use crate::scenario::{Report, Scenario};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// A sweepable scenario parameter: every parameter of the catalogue, named by its flag
/// (`alpha`, `h0`, `delta`, `cement-g`, …; older names such as `a` and `gc` are aliases).
pub use crate::catalogue::Param;

/// Parse `v1,v2,…`.
pub fn parse_values(text: &str) -> Result<Vec<f64>> {
    let v: Vec<f64> = text
        .split(',')
        .map(|t| {
            t.trim()
                .parse::<f64>()
                .map_err(|_| Error::param("values", t, "must be a comma-separated list of numbers"))
        })
        .collect::<Result<_>>()?;
    if v.is_empty() {
        return Err(Error::param("values", text, "is empty"));
    }
    Ok(v)
}

/// Parse `start:stop:n`: n values from start to stop inclusive, evenly spaced (or evenly in
/// log if `log`, which needs start, stop > 0), each rounded to 12 significant digits
/// ([`tidy()`]): `0.1:0.5:5` gives 0.3, not 0.30000000000000004, and the ends are the values
/// typed.
pub fn parse_range(text: &str, log: bool) -> Result<Vec<f64>> {
    let bad = |why: &str| Error::param("range", text, why);
    let parts: Vec<&str> = text.split(':').collect();
    if parts.len() != 3 {
        return Err(bad("must read start:stop:n"));
    }
    let start: f64 = parts[0]
        .trim()
        .parse()
        .map_err(|_| bad("start is not a number"))?;
    let stop: f64 = parts[1]
        .trim()
        .parse()
        .map_err(|_| bad("stop is not a number"))?;
    let n: usize = parts[2]
        .trim()
        .parse()
        .map_err(|_| bad("n is not a whole number"))?;
    if n == 0 || !start.is_finite() || !stop.is_finite() {
        return Err(bad("needs n ≥ 1 and finite ends"));
    }
    if log && !(start > 0.0 && stop > 0.0) {
        return Err(bad("--log needs start > 0 and stop > 0"));
    }
    Ok((0..n)
        .map(|k| {
            let t = if n == 1 {
                0.0
            } else {
                k as f64 / (n - 1) as f64
            };
            if log {
                tidy((start.ln() + t * (stop.ln() - start.ln())).exp())
            } else {
                tidy(start + t * (stop - start))
            }
        })
        .collect())
}

/// `x` rounded to 12 significant digits: the round-off of `start + t·(stop − start)` and of
/// `exp(ln …)` (a few units in the 16th digit) goes, every digit a user types stays.
pub fn tidy(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    format!("{x:.11e}").parse().unwrap_or(x)
}

/// One point of a sweep: which parameter, its value, the other coordinates of a grid
/// point, the complete scenario to evaluate, its place in the sweep and the threads of
/// its solves.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Job {
    pub param: Param,
    /// Value of `param`, in [`Param::unit`].
    pub value: f64,
    /// The other parameters of a grid point and their values, in the order the grid
    /// names them (empty for a sweep of one parameter).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub grid: Vec<(Param, f64)>,
    /// Position of the point in sweep order: `--merge` restores this order, whatever the
    /// values and however the jobs were split.
    #[serde(default)]
    pub point: usize,
    /// Threads of each solve of this job. Pinned in the job, never taken from the machine:
    /// the sums of a solve follow its thread count in the last bits, so a job run alone
    /// and the same job run beside others give the same bits only if they use the same
    /// count.
    #[serde(default = "one_thread")]
    pub threads: usize,
    /// The PCG preconditioner of each solve (`None`: the engine's automatic choice).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub precond: Option<crate::solver::Preconditioner>,
    pub scenario: Scenario,
}

fn one_thread() -> usize {
    1
}

impl Job {
    /// Every coordinate of the point: `param` first, then the rest of the grid.
    pub fn coordinates(&self) -> Vec<(Param, f64)> {
        let mut c = vec![(self.param, self.value)];
        c.extend(self.grid.iter().copied());
        c
    }
}

/// The jobs of sweeping `param` over `values` from `base`; an invalid value is an error
/// naming it (nothing is run).
pub fn jobs(base: &Scenario, param: Param, values: &[f64]) -> Result<Vec<Job>> {
    grid(base, &[(param, values.to_vec())])
}

/// The jobs of a grid: every combination of the `axes`' values (the first axis varies
/// slowest), each point numbered in that order, one solve thread each. A parameter named
/// twice, an empty axis or an invalid point is an error naming it (nothing is run).
pub fn grid(base: &Scenario, axes: &[(Param, Vec<f64>)]) -> Result<Vec<Job>> {
    let Some(((first, _), _)) = axes.split_first() else {
        return Err(Error::param("param", "", "names no parameter"));
    };
    for (k, (p, values)) in axes.iter().enumerate() {
        if axes[..k].iter().any(|(q, _)| q == p) {
            return Err(Error::param("param", p.id(), "is named twice"));
        }
        if values.is_empty() {
            return Err(Error::param(p.id(), "", "has no values"));
        }
    }
    let mut points: Vec<Vec<(Param, f64)>> = vec![Vec::new()];
    for (p, values) in axes {
        points = points
            .into_iter()
            .flat_map(|pt| {
                values.iter().map(move |&v| {
                    let mut pt = pt.clone();
                    pt.push((*p, v));
                    pt
                })
            })
            .collect();
    }
    points
        .into_iter()
        .enumerate()
        .map(|(k, pt)| {
            let mut scenario = base.clone();
            for &(p, v) in &pt {
                p.set(&mut scenario, v)?;
            }
            scenario.validate()?;
            Ok(Job {
                param: *first,
                value: pt[0].1,
                grid: pt[1..].to_vec(),
                point: k,
                threads: 1,
                precond: None,
                scenario,
            })
        })
        .collect()
}

/// An evaluator: scenario → its typed report.
pub type Evaluator = dyn Fn(&Scenario) -> Result<Report> + Sync;

/// Evaluate every job in parallel (rayon), results in job order. `done(k)` is called after
/// each job finishes (from worker threads; `k` is the job index).
pub fn run(
    jobs: &[Job],
    evaluate: &Evaluator,
    done: &(dyn Fn(usize) + Sync),
) -> Vec<Result<Report>> {
    jobs.par_iter()
        .enumerate()
        .map(|(k, j)| {
            let r = evaluate(&j.scenario);
            done(k);
            r
        })
        .collect()
}

/// Evaluate every job in parallel as [`run`] does, each with its own pinned solver
/// settings ([`Job::threads`], [`Job::precond`]), so a row does not depend on how many
/// jobs ran beside it.
pub fn run_jobs(jobs: &[Job], done: &(dyn Fn(usize) + Sync)) -> Vec<Result<Report>> {
    jobs.par_iter()
        .enumerate()
        .map(|(k, j)| {
            let r = eval::evaluate_job(j);
            done(k);
            r
        })
        .collect()
}
