//! The real engine behind [`Compute`]: the app is a thin client of
//! [`crate::scenario::Engine`] (packs, neighbour lists and network topology cached, warm
//! starts, the uncemented reference, cancellation between solver iterations). Each level
//! is one engine evaluation at a [`Fidelity`]; its typed report becomes the app's outcome
//! ([`super::engine_json`]), so the numbers on screen are the CLI's numbers.
//!
//! The pictures need the engine's objects rather than its report: the pack, its neighbour
//! list and the network are kept here for them ([`super::engine_pictures`]), at the
//! instant level only.

use super::compute::{Compute, Level, Outcome};
use super::engine_json::outcome_of;
use super::engine_pictures as pictures;
use crate::Result;
use crate::assets;
use crate::bond::{BondModel, BondModelKind};
use crate::network::{NetworkBuilder, NetworkStats};
use crate::pack::{NeighborList, Pack, neighbors::DEFAULT_CAP};
use crate::scenario::{Engine, Fidelity, PackSource, Samples, Scenario};
use std::collections::HashMap;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

/// Relative residual of the one-sample level (loose: K, G to about 1e-4 relative).
pub const LOOSE_TOL: f64 = 1e-4;
/// Packs kept for the pictures (5 samples of one state plus the embedded pack).
const MAX_PACKS: usize = 6;

/// One pack with what the pictures need.
struct Loaded {
    source: PackSource,
    sample: usize,
    pack: Pack,
    neighbors: NeighborList,
    builder: NetworkBuilder,
}

/// The engine adapter owned by the worker thread.
#[derive(Default)]
pub struct EngineCompute {
    engine: Engine,
    packs: Vec<Loaded>,
    models: HashMap<BondModelKind, Arc<dyn BondModel>>,
    slab: Option<crate::bond::slab::SlabSolver>,
}

impl EngineCompute {
    pub fn new() -> EngineCompute {
        EngineCompute::default()
    }

    /// The scenario and fidelity of one level: the first two levels use the first sample
    /// only, the full level every requested sample.
    fn plan(s: &Scenario, level: Level) -> (Scenario, Fidelity) {
        let first = match (&s.source, s.samples) {
            (_, Samples::One(i)) => i,
            (PackSource::State(n), Samples::All) => {
                assets::available_samples(*n).first().copied().unwrap_or(0)
            }
            (_, Samples::All) => 0,
        };
        let one = Scenario {
            samples: Samples::One(first),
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

    fn loaded(&mut self, source: &PackSource, sample: usize) -> Result<usize> {
        if let Some(i) = self
            .packs
            .iter()
            .position(|l| l.source == *source && l.sample == sample)
        {
            return Ok(i);
        }
        let pack = source.load(sample)?;
        let neighbors = NeighborList::build(&pack, DEFAULT_CAP)?;
        let builder = NetworkBuilder::new(&pack, &neighbors)?;
        if self.packs.len() >= MAX_PACKS {
            self.packs.remove(0);
        }
        self.packs.push(Loaded {
            source: source.clone(),
            sample,
            pack,
            neighbors,
            builder,
        });
        Ok(self.packs.len() - 1)
    }

    /// Fill the pictures (and the pack line) of `out` for the first sample of `s`.
    fn pictures(&mut self, s: &Scenario, out: &mut Outcome) -> Result<()> {
        let Samples::One(sample) = s.samples else {
            return Ok(());
        };
        let model = self
            .models
            .entry(s.model)
            .or_insert_with(|| s.model.build())
            .clone();
        let i = self.loaded(&s.source, sample)?;
        let l = &mut self.packs[i];
        let (net, st) = l
            .builder
            .build(s.morphology, &s.materials, model.as_ref(), s.c0)?;
        out.pack = Some(describe(&l.pack, &st));
        out.pictures.z_of_h = Some(pictures::z_of_h(&l.neighbors));
        out.pictures.kn_hist = Some(pictures::kn_histogram(&st));
        out.pictures.slice = Some(pictures::slice(&l.pack, &net));
        out.pictures.pressure = Some(self.pressure_profile(s));
        if out.note.is_empty() {
            out.note = format!("network built in {:.1} ms", st.time_ms);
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
    (1..=8)
        .filter(|&n| !assets::available_samples(n).is_empty())
        .collect()
}
