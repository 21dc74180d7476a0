//! The real engine behind [`Compute`]: the app is a thin client of
//! [`crate::scenario::Engine`] (packs, neighbour lists and network topology cached, warm
//! starts, the uncemented reference, cancellation between batches of bonds and between
//! solver iterations). Each level is one engine evaluation at a [`Fidelity`] whose typed
//! report the app's outcome carries as it is, so the numbers on screen are the CLI's
//! numbers.
//!
//! Slab bonds: the slab problem is solved per bond (seconds per network), so a slab
//! scenario's instant and one-sample levels and its curve points use the shipped table of
//! the slab ([`bond_model_at`]); only the full level solves the slab, and the note says
//! which model produced each level.
//!
//! The pictures come from the same engine: [`Engine::network`] returns the network the
//! instant evaluation just built (cached with its pack), with its pack and neighbour list
//! ([`crate::tui::worker::pictures`]), at the instant level only.

use crate::Result;
use crate::assets;
use crate::bond::BondModelKind;
use crate::network::NetworkStats;
use crate::pack::Pack;
use crate::scenario::{Engine, Fidelity, Report, Rule, Samples, Scenario};
use crate::tui::worker::compute::{Compute, ForcePictures, Level, Outcome};
use crate::tui::worker::pictures;
use std::sync::atomic::AtomicBool;

/// Relative residual of the one-sample level (loose: K, G to about 1e-4 relative).
pub const LOOSE_TOL: f64 = 1e-4;

/// The engine adapter owned by the worker thread.
pub struct EngineCompute {
    engine: Engine,
    traction: Option<crate::scenario::BondTraction>,
}

impl Default for EngineCompute {
    /// The worker's engine chooses its threads by timing its solves: one solve per slider
    /// move gives it the measurements a single `cempack solve` lacks.
    fn default() -> EngineCompute {
        let mut engine = Engine::new();
        engine.tune_threads();
        EngineCompute {
            engine,
            traction: None,
        }
    }
}

impl EngineCompute {
    pub fn new() -> EngineCompute {
        EngineCompute::default()
    }

    /// Solve on `threads` threads instead of the tuned count (for measurements).
    pub fn set_threads(&mut self, threads: usize) {
        self.engine.set_threads(threads);
    }

    /// The scenario and fidelity of one level: the first two levels use the first sample
    /// only, the full level every requested sample; the bond model is
    /// [`bond_model_at`] the level.
    fn plan(s: &Scenario, level: Level) -> (Scenario, Fidelity) {
        let s = &Scenario {
            model: bond_model_at(s.model, level),
            ..s.clone()
        };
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
        out.pictures.z_of_h = Some(pictures::z_of_h(&view));
        out.pictures.kn_hist = Some(pictures::kn_histogram(&view.stats));
        out.pictures.slice = Some(pictures::slice(&view.pack, &view.network));
        out.pictures.pressure = Some(self.pressure_profile(s));
        out.pictures.bond = pictures::bond_pane(s, s.model);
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
        pictures::pressure(&mut self.traction, s)
    }
}

/// The bond model that computes `level` of a scenario with bond model `model`: the slab
/// at the full level only; below it (and for the curve points, solved at
/// [`Level::OneSample`]) the slab's shipped table ([`BondModelKind::Table`]), whose
/// k_n, k_t lie within 5e-4 relative of the slab's (largest error 4.6e-4 over 4000
/// random (β, γ or δ) points, mean 6e-6; `tests/engine/bond_table.rs` checks ≤ 1e-3).
/// Fit and table scenarios use their model at every level.
pub fn bond_model_at(model: BondModelKind, level: Level) -> BondModelKind {
    match (model, level) {
        (BondModelKind::Slab, Level::Instant | Level::OneSample) => BondModelKind::Table,
        (m, _) => m,
    }
}

/// The first words of a slab scenario's note at `level`: which model produced it.
fn model_note(model: BondModelKind, level: Level) -> Option<&'static str> {
    match (model, bond_model_at(model, level)) {
        (BondModelKind::Slab, BondModelKind::Slab) => Some("slab bonds"),
        (BondModelKind::Slab, _) => Some("table bonds (slab at the final level)"),
        _ => None,
    }
}

/// The status line of a report: the solver's method, iterations, residual and time, then
/// the first note, else the first warning about the bonds (the results panel marks the
/// estimates outside their validity on their rows).
pub fn note_of(r: &Report) -> String {
    let solver = r.solver.as_ref().map(|s| {
        format!(
            "{} · {} it · residual {:.1e} · {:.0} ms",
            s.method, s.iterations, s.rel_residual, s.time_ms
        )
    });
    let bonds = r
        .warnings
        .iter()
        .filter(|w| w.rule == Rule::BondModelRange)
        .map(|w| &w.reason);
    match (solver, r.notes.iter().chain(bonds).next()) {
        (None, Some(n)) => n.clone(),
        (Some(s), Some(n)) => format!("{s} · {n}"),
        (Some(s), None) => s,
        (None, None) => String::new(),
    }
}

fn describe(p: &Pack, st: &NetworkStats) -> String {
    format!(
        "{} N={} Φ {:.3} P {} kPa x0 {:.1}%",
        p.meta.protocol,
        p.n(),
        p.solid_fraction(),
        crate::tui::format::sig(p.meta.pressure_pa / 1e3),
        100.0 * st.x0
    )
}

impl Compute for EngineCompute {
    fn evaluate(&mut self, s: &Scenario, level: Level, cancel: &AtomicBool) -> Result<Outcome> {
        let (sc, fidelity) = Self::plan(s, level);
        let report = self.engine.evaluate(&sc, fidelity, Some(cancel))?;
        let mut out = Outcome {
            note: note_of(&report),
            report,
            ..Outcome::default()
        };
        if level == Level::Instant {
            self.pictures(&sc, &mut out)?;
        }
        if let Some(m) = model_note(s.model, level) {
            out.note = if out.note.is_empty() {
                m.to_string()
            } else {
                format!("{m} · {}", out.note)
            };
            // An export of this level says so too.
            out.report.notes.push(m.to_string());
        }
        Ok(out)
    }

    fn forces(
        &mut self,
        s: &Scenario,
        load: crate::mechanics::Load,
        cancel: &AtomicBool,
    ) -> Result<ForcePictures> {
        // The scenario of the full level on one sample: its solve is reused when current.
        let (sc, _) = Self::plan(s, Level::Full);
        let view = self
            .engine
            .bond_forces(&sc, sc.first_sample(), load, Some(cancel))?;
        Ok(ForcePictures {
            load,
            report: view.report(),
            slice: pictures::force_slice(&view),
        })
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::SolverReport;

    #[test]
    fn the_note_names_the_solver_then_the_first_note() {
        let mut r = Report {
            notes: vec!["3 bonds extrapolated".into()],
            ..Report::default()
        };
        assert_eq!(note_of(&r), "3 bonds extrapolated");
        r.solver = Some(SolverReport {
            method: "pcg".into(),
            iterations: 42,
            rel_residual: 1e-8,
            time_ms: 55.0,
            threads: 1,
            converged: true,
            floppy_modes: 0,
            n_grains: 10,
            n_bonds: 20,
            note: None,
        });
        assert_eq!(
            note_of(&r),
            "pcg · 42 it · residual 1.0e-8 · 55 ms · 3 bonds extrapolated"
        );
        r.notes.clear();
        assert_eq!(note_of(&r), "pcg · 42 it · residual 1.0e-8 · 55 ms");
        // Without a note, a warning about the bonds; an estimate's warning stays on its row.
        let mut values = crate::scenario::SampleValues {
            bulk_dn_pa: Some(1e9),
            ..Default::default()
        };
        values.network.n_extrapolated = crate::scenario::Count::Exact(1);
        r.warnings = crate::scenario::validity::warnings(&Scenario::default(), &values, &[]);
        assert_eq!(r.warnings.len(), 2);
        assert_eq!(
            note_of(&r),
            "pcg · 42 it · residual 1.0e-8 · 55 ms · 1 bond lies outside the bond model's \
             validity range (extrapolated)"
        );
    }
}
