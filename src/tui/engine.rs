//! The real engine behind [`Compute`]: the app is a thin client of
//! [`crate::scenario::Engine`] (packs, neighbour lists and network topology cached, warm
//! starts, the uncemented reference, cancellation between solver iterations). Each level
//! is one engine evaluation at a [`Fidelity`]; its typed report becomes the app's outcome
//! ([`super::engine_json`]), so the numbers on screen are the CLI's numbers.
//!
//! The pictures come from the same engine: [`Engine::network`] returns the network the
//! instant evaluation just built (cached with its pack), with its pack and neighbour list
//! ([`super::engine_pictures`]), at the instant level only.

use super::compute::{Compute, Level, Outcome};
use super::engine_json::outcome_of;
use super::engine_pictures as pictures;
use crate::Result;
use crate::assets;
use crate::network::NetworkStats;
use crate::pack::Pack;
use crate::scenario::{Engine, Fidelity, Samples, Scenario};
use std::sync::atomic::AtomicBool;

/// Relative residual of the one-sample level (loose: K, G to about 1e-4 relative).
pub const LOOSE_TOL: f64 = 1e-4;

/// The engine adapter owned by the worker thread.
#[derive(Default)]
pub struct EngineCompute {
    engine: Engine,
    slab: Option<crate::bond::slab::SlabSolver>,
}

impl EngineCompute {
    pub fn new() -> EngineCompute {
        EngineCompute::default()
    }

    /// The scenario and fidelity of one level: the first two levels use the first sample
    /// only, the full level every requested sample.
    fn plan(s: &Scenario, level: Level) -> (Scenario, Fidelity) {
        let one = Scenario {
            samples: Samples::One(s.first_sample()),
            ..s.clone()
        };
        match level {
            Level::Instant => (one, Fidelity::Instant),
            Level::OneSample => (
                one,
                Fidelity::OneSample {
                    tol: LOOSE_TOL.max(s.tol),
                },
            ),
            Level::Full => match s.samples {
                Samples::All => (s.clone(), Fidelity::AllSamples { tol: s.tol }),
                Samples::One(_) => (one, Fidelity::OneSample { tol: s.tol }),
            },
        }
    }

    /// Fill the pictures (and the pack line) of `out` for the first sample of `s`.
    fn pictures(&mut self, s: &Scenario, out: &mut Outcome) -> Result<()> {
        let Samples::One(sample) = s.samples else {
            return Ok(());
        };
        let view = self.engine.network(s, sample)?;
        out.pack = Some(describe(&view.pack, &view.stats));
        out.pictures.z_of_h = Some(pictures::z_of_h(&view.neighbors));
        out.pictures.kn_hist = Some(pictures::kn_histogram(&view.stats));
        out.pictures.slice = Some(pictures::slice(&view.pack, &view.network));
        out.pictures.pressure = Some(self.pressure_profile(s));
        if out.note.is_empty() {
            out.note = format!("network built in {:.1} ms", view.stats.time_ms);
        }
        Ok(())
    }

    /// Normal traction p(ρ) under a bond of the scenario's radius between two grains
    /// touching at one point (γ = 0: a bridging bond at a contact, or a coating bond with
    /// a_0 of eq. 15), from the slab model of section 4: points (ρ = r/a, p), p in the
    /// normalisation of the slab equation (unit relative approach).
    pub fn pressure_profile(&mut self, s: &Scenario) -> Vec<(f64, f64)> {
        pictures::pressure(&mut self.slab, s)
    }
}

fn describe(p: &Pack, st: &NetworkStats) -> String {
    format!(
        "{} N={} Φ {:.3} P {} kPa x0 {:.1}%",
        p.meta.protocol,
        p.n(),
        p.solid_fraction(),
        super::panels::sig(p.meta.pressure_pa / 1e3),
        100.0 * st.x0
    )
}

impl Compute for EngineCompute {
    fn evaluate(&mut self, s: &Scenario, level: Level, cancel: &AtomicBool) -> Result<Outcome> {
        let (sc, fidelity) = Self::plan(s, level);
        let report = self.engine.evaluate(&sc, fidelity, Some(cancel))?;
        let mut out = outcome_of(&report);
        if level == Level::Instant {
            self.pictures(&sc, &mut out)?;
        }
        Ok(out)
    }

    fn reset(&mut self) {
        *self = EngineCompute::default();
    }
}

/// The paper's states (1–8) with at least one shipped sample.
pub fn shipped_states() -> Vec<u8> {
    (1..=crate::catalogue::N_STATES)
        .filter(|&n| !assets::available_samples(n).is_empty())
        .collect()
}
