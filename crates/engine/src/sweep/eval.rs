//! The evaluator sweeps and figures use: the engine's [`scenario::evaluate`] at the fidelity
//! `cempack solve` picks for the same scenario (all samples when the scenario asks for
//! them, else one sample at the scenario's tolerance), as a typed [`Report`].
//!
//! [`scenario::evaluate`]: crate::scenario::evaluate

use crate::error::Result;
use crate::scenario::{self, Fidelity, Report, Samples, Scenario};

/// The fidelity `cempack solve` uses for `s`.
pub fn fidelity(s: &Scenario) -> Fidelity {
    Fidelity::of(s)
}

/// Evaluate `s`: the report of `cempack solve` (moduli in Pa).
pub fn evaluate(s: &Scenario) -> Result<Report> {
    scenario::evaluate(s, fidelity(s), None)
}

/// Evaluate one sample of `s` (figures: one point per sample, error bars from their spread).
pub fn evaluate_sample(s: &Scenario, sample: usize) -> Result<Report> {
    let s = Scenario {
        samples: Samples::One(sample),
        ..s.clone()
    };
    evaluate(&s)
}
