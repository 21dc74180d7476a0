//! The evaluator sweeps and figures use: the engine's [`scenario::evaluate`] at the fidelity
//! `cempack solve` picks for the same scenario (all samples when the scenario asks for
//! them, else one sample at the scenario's tolerance), as a typed [`Report`].
//!
//! [`scenario::evaluate`]: crate::scenario::evaluate

use crate::error::{Error, Result};
use crate::scenario::{self, Fidelity, Report, Samples, Scenario};
use std::sync::atomic::{AtomicBool, Ordering};

/// The fidelity `cempack solve` uses for `s`.
pub fn fidelity(s: &Scenario) -> Fidelity {
    Fidelity::of(s)
}

/// Evaluate `s`: the report of `cempack solve` (moduli in Pa).
pub fn evaluate(s: &Scenario) -> Result<Report> {
    evaluate_cancellable(s, None)
}

/// [`evaluate`] that stops with [`Error::Cancelled`] soon after `cancel` is raised (it is
/// polled between batches of bonds and between solver iterations).
pub fn evaluate_cancellable(s: &Scenario, cancel: Option<&AtomicBool>) -> Result<Report> {
    if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
        return Err(Error::Cancelled);
    }
    scenario::evaluate(s, fidelity(s), cancel)
}

/// Evaluate one sample of `s` (figures: one point per sample, error bars from their spread).
pub fn evaluate_sample(s: &Scenario, sample: usize) -> Result<Report> {
    let s = Scenario {
        samples: Samples::One(sample),
        ..s.clone()
    };
    evaluate(&s)
}

/// Evaluate a sweep job's scenario with the solver settings the job pins (its thread
/// count and preconditioner) on an engine of its own: the report of `cempack solve` with
/// the same `--threads` and `--precond`, bit for bit.
pub fn evaluate_job(job: &super::Job) -> Result<Report> {
    crate::solver::check_threads(job.threads)?;
    let mut engine = scenario::Engine::new();
    engine.set_threads(job.threads);
    if let Some(p) = job.precond {
        engine.set_preconditioner(p);
    }
    engine.evaluate(&job.scenario, fidelity(&job.scenario), None)
}
