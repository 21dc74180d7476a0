//! The real engine behind [`Compute`]: the app's adapter to [`crate::scenario`].
//!
//! Every level maps onto the engine's evaluation of a scenario at a fidelity; the
//! engine's report is turned into the app's [`Outcome`] here and nowhere else. Pieces the
//! engine does not provide stay `None` and the app shows them as not available.

use super::compute::{Compute, Level, Outcome};
use crate::scenario::Scenario;
use crate::{Error, Result};
use std::sync::atomic::AtomicBool;

/// The engine adapter owned by the worker thread.
#[derive(Default)]
pub struct EngineCompute {}

impl EngineCompute {
    pub fn new() -> EngineCompute {
        EngineCompute::default()
    }
}

impl Compute for EngineCompute {
    fn evaluate(&mut self, _s: &Scenario, _level: Level, _cancel: &AtomicBool) -> Result<Outcome> {
        Err(Error::NotYet(
            "the moduli engine (scenario::evaluate, issue 4) has not landed".into(),
        ))
    }
}

/// The paper's states (1–8) shipped with the engine.
pub fn shipped_states() -> Vec<u8> {
    Vec::new()
}
