//! Parameter sweeps: one scenario parameter over a list or range of values →
//! a list of independent [`Job`]s, evaluated in parallel (rayon), each result flattened
//! into one row of `key → value` (CSV with a units header, or JSON lines).
//!
//! A job is self-contained (parameter, value, full scenario), so a sweep can be cut into
//! lines for a batch scheduler (`--emit-jobs`), run anywhere, and joined again
//! ([`rows::merge`]). The engine side knows nothing of the terminal: progress is a
//! callback.

pub mod eval;
pub mod rows;
pub mod sensitivity;

use crate::error::{Error, Result};
use crate::material::Materials;
use crate::network::Morphology;
use crate::scenario::{PackSource, Scenario};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

/// A sweepable scenario parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Param {
    /// Bond radius α = a/R (bridging), dimensionless.
    A,
    /// Bonding range h0 (bridging), in units of the diameter d.
    H0,
    /// Coating thickness Δ/R (coating), dimensionless.
    Delta,
    /// Cement shear modulus G_c, Pa.
    Gc,
    /// Cement Poisson ratio ν_c, dimensionless.
    Nuc,
    /// Angular stiffness coefficient c0 (eq. 13), dimensionless.
    C0,
    /// The paper's initial state 1–8 (Tables 1, 2).
    State,
}

impl Param {
    /// Every parameter, in CLI order.
    pub const ALL: [Param; 7] = [
        Param::A,
        Param::H0,
        Param::Delta,
        Param::Gc,
        Param::Nuc,
        Param::C0,
        Param::State,
    ];

    /// CLI name.
    pub fn name(self) -> &'static str {
        match self {
            Param::A => "a",
            Param::H0 => "h0",
            Param::Delta => "delta",
            Param::Gc => "gc",
            Param::Nuc => "nuc",
            Param::C0 => "c0",
            Param::State => "state",
        }
    }

    /// Unit of the parameter's values, as written in CSV headers.
    pub fn unit(self) -> &'static str {
        match self {
            Param::A => "R",
            Param::H0 => "d",
            Param::Delta => "R",
            Param::Gc => "Pa",
            Param::Nuc | Param::C0 | Param::State => "1",
        }
    }

    /// Parse a CLI name.
    pub fn parse(name: &str) -> Result<Param> {
        Param::ALL
            .into_iter()
            .find(|p| p.name() == name)
            .ok_or_else(|| {
                let names: Vec<&str> = Param::ALL.iter().map(|p| p.name()).collect();
                Error::param(
                    "param",
                    name,
                    &format!("must be one of {}", names.join(", ")),
                )
            })
    }

    /// `base` with this parameter set to `v` (validated). α and h0 belong to a bridging
    /// scenario and Δ to a coating one: a parameter that does not belong to the base's
    /// morphology is refused (sweeping it would silently run the other morphology).
    pub fn apply(self, base: &Scenario, v: f64) -> Result<Scenario> {
        let mut s = base.clone();
        let wrong = |needs: &str, has: &str| {
            Error::param(
                "param",
                self.name(),
                &format!(
                    "belongs to {needs}, but the scenario is {has}: add --{needs} (or sweep a \
                     parameter of {has})"
                ),
            )
        };
        match (self, &mut s.morphology) {
            (Param::A, Morphology::Bridging { alpha, .. }) => *alpha = v,
            (Param::H0, Morphology::Bridging { h0_d, .. }) => *h0_d = v,
            (Param::Delta, Morphology::Coating { delta }) => *delta = v,
            (Param::A | Param::H0, Morphology::Coating { .. }) => {
                return Err(wrong("bridging", "coating"));
            }
            (Param::Delta, Morphology::Bridging { .. }) => {
                return Err(wrong("coating", "bridging"));
            }
            (Param::Gc, _) => s.materials.cement.shear_pa = v,
            (Param::Nuc, _) => s.materials.cement.poisson = v,
            (Param::C0, _) => s.c0 = v,
            (Param::State, _) => {
                crate::catalogue::check("state", v)?;
                if v.fract() != 0.0 {
                    return Err(Error::param("state", v, "must be a whole number"));
                }
                s.source = PackSource::State(v as u8);
            }
        }
        s.validate()?;
        Ok(s)
    }

    /// Whether this parameter belongs to the morphology `m` (α and h0 to bridging, Δ to
    /// coating; the others to both).
    pub fn fits(self, m: Morphology) -> bool {
        match self {
            Param::A | Param::H0 => matches!(m, Morphology::Bridging { .. }),
            Param::Delta => matches!(m, Morphology::Coating { .. }),
            _ => true,
        }
    }
}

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
/// log if `log`, which needs start, stop > 0).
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
                (start.ln() + t * (stop.ln() - start.ln())).exp()
            } else {
                start + t * (stop - start)
            }
        })
        .collect())
}

/// One point of a sweep: which parameter, its value, and the complete scenario to evaluate.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Job {
    pub param: Param,
    /// Value of `param`, in [`Param::unit`].
    pub value: f64,
    pub scenario: Scenario,
}

/// The jobs of sweeping `param` over `values` from `base`; an invalid value is an error
/// naming it (nothing is run).
pub fn jobs(base: &Scenario, param: Param, values: &[f64]) -> Result<Vec<Job>> {
    values
        .iter()
        .map(|&v| {
            Ok(Job {
                param,
                value: v,
                scenario: param.apply(base, v)?,
            })
        })
        .collect()
}

/// An evaluator: scenario → the `cempack solve --json` object.
pub type Evaluator = dyn Fn(&Scenario) -> Result<Value> + Sync;

/// Evaluate every job in parallel (rayon), results in job order. `done(k)` is called after
/// each job finishes (from worker threads; `k` is the job index).
pub fn run(
    jobs: &[Job],
    evaluate: &Evaluator,
    done: &(dyn Fn(usize) + Sync),
) -> Vec<Result<Value>> {
    jobs.par_iter()
        .enumerate()
        .map(|(k, j)| {
            let r = evaluate(&j.scenario);
            done(k);
            r
        })
        .collect()
}

/// One output row: the sweep columns (`param`, `value`, the scenario's morphology and
/// materials) followed by the flattened report (`rows::flatten`).
pub fn row(job: &Job, report: &Value) -> Map<String, Value> {
    let mut m = Map::new();
    m.insert("sweep_param".into(), Value::from(job.param.name()));
    m.insert("sweep_value".into(), Value::from(job.value));
    let (alpha, h0, delta) = match job.scenario.morphology {
        Morphology::Bridging { alpha, h0_d } => (Some(alpha), Some(h0_d), None),
        Morphology::Coating { delta } => (None, None, Some(delta)),
    };
    m.insert("in_alpha".into(), alpha.into());
    m.insert("in_h0_d".into(), h0.into());
    m.insert("in_delta".into(), delta.into());
    let Materials { cement, .. } = job.scenario.materials;
    m.insert("in_gc_pa".into(), cement.shear_pa.into());
    m.insert("in_nuc".into(), cement.poisson.into());
    m.insert("in_c0".into(), job.scenario.c0.into());
    m.insert("in_model".into(), job.scenario.model.name().into());
    let state = match &job.scenario.source {
        PackSource::State(s) => Value::from(*s),
        PackSource::Embedded => Value::from("embedded"),
        PackSource::File(p) => Value::from(p.display().to_string()),
    };
    m.insert("in_source".into(), state);
    rows::flatten_into("", report, &mut m);
    m
}
