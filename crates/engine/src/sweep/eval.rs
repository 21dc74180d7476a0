//! The evaluator sweeps and figures use: the engine's [`scenario::evaluate`] at the fidelity
//! `cempack solve` picks for the same scenario (all samples when the scenario asks for
//! them, else one sample at the scenario's tolerance), as the `cempack solve --json` object.
//!
//! [`scenario::evaluate`]: crate::scenario::evaluate

use crate::error::{Error, Result};
use crate::scenario::{self, Fidelity, Samples, Scenario};
use serde_json::{Map, Value};
use std::sync::atomic::{AtomicBool, Ordering};

/// The fidelity `cempack solve` uses for `s`.
pub fn fidelity(s: &Scenario) -> Fidelity {
    Fidelity::of(s)
}

/// Evaluate `s`: the `cempack solve --json` object (moduli in Pa).
pub fn evaluate(s: &Scenario) -> Result<Value> {
    evaluate_cancellable(s, None)
}

/// [`evaluate`] that stops with [`Error::Cancelled`] soon after `cancel` is raised (it is
/// polled between batches of bonds and between solver iterations).
pub fn evaluate_cancellable(s: &Scenario, cancel: Option<&AtomicBool>) -> Result<Value> {
    if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
        return Err(Error::Cancelled);
    }
    let r = scenario::evaluate(s, fidelity(s), cancel)?;
    serde_json::to_value(&r)
        .map_err(|e| Error::Numerical(format!("cannot serialise a report: {e}")))
}

/// Evaluate one sample of `s` (figures: one point per sample, error bars from their spread).
pub fn evaluate_sample(s: &Scenario, sample: usize) -> Result<Map<String, Value>> {
    let s = Scenario {
        samples: Samples::One(sample),
        ..s.clone()
    };
    match evaluate(&s)? {
        Value::Object(m) => Ok(m),
        _ => Err(Error::Numerical("a report is not a JSON object".into())),
    }
}
