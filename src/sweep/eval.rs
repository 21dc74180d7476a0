//! The evaluator sweeps and figures use: scenario → report object with the keys of
//! `cempack solve --json` (moduli in Pa, ratios dimensionless, network keys of
//! `cempack network --json`).
//!
//! This is a thin composition of the engine (network builder, bond model, moduli solver,
//! Voigt and Reuss estimates) written for the sweep while the engine's own
//! `scenario::evaluate` was not yet on main; its key names follow the solver's report
//! (`bulk_pa`, `shear_pa`, `bulk_voigt_pa`, `bulk_uncemented_pa`, …, `*_std` over samples).

use crate::error::Result;
use crate::network::{self, NetworkBuilder};
use crate::pack::{NeighborList, neighbors::DEFAULT_CAP};
use crate::scenario::{PackSource, Samples, Scenario};
use crate::solver::{self, SolveOptions};
use crate::{assets, estimates};
use serde_json::{Map, Value};

/// Sample indices of `s` ([`Samples::All`] → every shipped sample of a state; one for a
/// file or the embedded pack).
pub fn sample_indices(s: &Scenario) -> Vec<usize> {
    match (s.samples, &s.source) {
        (Samples::One(k), _) => vec![k],
        (Samples::All, PackSource::State(st)) => {
            let v = assets::available_samples(*st);
            if v.is_empty() { vec![0] } else { v }
        }
        (Samples::All, _) => vec![0],
    }
}

/// Evaluate one sample: the flat report object of that sample.
pub fn evaluate_sample(s: &Scenario, sample: usize) -> Result<Map<String, Value>> {
    s.validate()?;
    let pack = assets::source_pack(&s.source, sample)?;
    let neighbors = NeighborList::build(&pack, DEFAULT_CAP)?;
    let model = s.model.build();
    let mut builder = NetworkBuilder::new(&pack, &neighbors)?;
    let (net, stats) = builder.build(s.morphology, &s.materials, model.as_ref(), s.c0)?;
    let mut m = match serde_json::to_value(&stats) {
        Ok(Value::Object(m)) => m,
        _ => Map::new(),
    };
    let egt = s.materials.grain.e_tilde_pa();
    let opts = SolveOptions {
        tol: s.tol,
        ..SolveOptions::default()
    };
    let sol = solver::solve(&net, &opts, None, None)?;
    let (k, g) = (sol.iso.bulk * egt, sol.iso.shear * egt);
    let put = |m: &mut Map<String, Value>, key: &str, v: f64| {
        m.insert(key.into(), num(v));
    };
    put(&mut m, "bulk_pa", k);
    put(&mut m, "shear_pa", g);
    put(&mut m, "poisson", sol.iso.poisson);
    put(&mut m, "anisotropy", sol.iso.anisotropy);
    let v = estimates::voigt_network(&net, pack.solid_fraction());
    put(&mut m, "bulk_voigt_pa", v.bulk * egt);
    put(&mut m, "shear_voigt_pa", v.shear * egt);
    put(
        &mut m,
        "bulk_reuss_pa",
        estimates::reuss_network(&net) * egt,
    );
    if s.references.uncemented {
        let c = network::contact_network(&pack, &s.materials);
        let s0 = solver::solve(&c, &opts, None, None)?;
        put(&mut m, "bulk_uncemented_pa", s0.iso.bulk * egt);
        put(&mut m, "shear_uncemented_pa", s0.iso.shear * egt);
    }
    let ratio = |a: Option<&Value>, b: Option<&Value>| match (
        a.and_then(Value::as_f64),
        b.and_then(Value::as_f64),
    ) {
        (Some(a), Some(b)) if b > 0.0 => num(a / b),
        _ => Value::Null,
    };
    for (out, a, b) in [
        ("k_over_k0", "bulk_pa", "bulk_uncemented_pa"),
        ("g_over_g0", "shear_pa", "shear_uncemented_pa"),
        ("k_over_kv", "bulk_pa", "bulk_voigt_pa"),
        ("g_over_gv", "shear_pa", "shear_voigt_pa"),
        ("kr_over_k", "bulk_reuss_pa", "bulk_pa"),
        ("g_over_k", "shear_pa", "bulk_pa"),
    ] {
        let r = ratio(m.get(a), m.get(b));
        m.insert(out.into(), r);
    }
    m.insert("solver_iterations".into(), sol.report.iterations.into());
    put(&mut m, "solver_rel_residual", sol.report.rel_residual);
    m.insert("solver_converged".into(), sol.report.converged.into());
    put(&mut m, "solver_time_ms", sol.report.time_ms);
    Ok(m)
}

/// Evaluate `s` on every sample it names: one sample's object, or means of every numeric
/// key with `<key>_std` (n − 1 denominator) and `n_samples`.
pub fn evaluate(s: &Scenario) -> Result<Value> {
    let idx = sample_indices(s);
    let per: Vec<Map<String, Value>> = idx
        .iter()
        .map(|&k| evaluate_sample(s, k))
        .collect::<Result<_>>()?;
    let mut out = Map::new();
    let first = per[0].clone();
    for (key, v0) in &first {
        if v0.is_number() && per.len() > 1 {
            let xs: Option<Vec<f64>> = per
                .iter()
                .map(|m| m.get(key).and_then(Value::as_f64))
                .collect();
            match xs {
                Some(xs) => {
                    let n = xs.len() as f64;
                    let mean = xs.iter().sum::<f64>() / n;
                    let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
                    out.insert(key.clone(), num(mean));
                    out.insert(format!("{key}_std"), num(var.sqrt()));
                }
                None => {
                    out.insert(key.clone(), Value::Null);
                }
            }
        } else {
            out.insert(key.clone(), v0.clone());
        }
    }
    out.insert("n_samples".into(), per.len().into());
    out.insert("samples".into(), idx.into());
    Ok(Value::Object(out))
}

fn num(x: f64) -> Value {
    serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number)
}
