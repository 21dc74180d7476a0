//! The bond forces of a scenario under one load, read from the solutions an evaluation
//! already has (the cemented solve, the uncemented reference): [`Engine::bond_forces`],
//! and their statistics in the report ([`Engine::set_bond_forces`]).

use super::{Engine, PackEntry};
use crate::mechanics::{self, BondForce, ForceReport, ForceStats, Load};
use crate::network::BondNetwork;
use crate::pack::Pack;
use crate::scenario::Scenario;
use crate::solver::{Solution, SolveOptions};
use crate::units::Scales;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

/// One uncemented solve kept for its forces: the grain material it was made with (the key
/// of the K0, G0 cache), its contact network, the solution and the tolerance.
pub(super) struct UncementedSolve {
    pub(super) key: (u64, u64),
    pub(super) net: Arc<BondNetwork>,
    pub(super) sol: Solution,
    pub(super) tol: f64,
}

/// The forces of one network under one load: per bond of `network` (same order), in
/// Ẽ_g R² (moments Ẽ_g R³) per unit strain, and their statistics in SI.
#[derive(Clone, Debug)]
pub struct ForceSet {
    pub network: Arc<BondNetwork>,
    pub forces: Vec<BondForce>,
    pub stats: ForceStats,
}

/// The bond forces of a scenario on one sample under one load: what the CSV, the 3D
/// export and the terminal application's force slice show.
#[derive(Clone, Debug)]
pub struct ForceView {
    pub load: Load,
    pub sample: usize,
    /// The pack before cementation (grain positions).
    pub pack: Arc<Pack>,
    /// The SI scales of the scenario (R, Ẽ_g of its grain).
    pub scales: Scales,
    /// The cemented network's bonds.
    pub cemented: ForceSet,
    /// The uncemented pack's force-carrying contacts under the same strain, when the
    /// scenario asks for the uncemented reference.
    pub uncemented: Option<ForceSet>,
}

impl ForceView {
    /// The report's `bond_forces` object of this view.
    pub fn report(&self) -> ForceReport {
        ForceReport::new(
            self.load,
            self.sample,
            self.cemented.stats.clone(),
            self.uncemented.as_ref().map(|u| u.stats.clone()),
        )
    }
}

impl Engine {
    /// Add the statistics of the bond forces under `load` to the report of every later
    /// evaluation (`Report::bond_forces`), or stop (`None`). They are read from the
    /// evaluation's own solves; an evaluation that solves nothing (the instant fidelity) or
    /// averages several samples then fails with the reason.
    pub fn set_bond_forces(&mut self, load: Option<Load>) {
        self.bond_forces = load;
    }

    /// The bond forces of `scenario` on sample `sample` under `load`, cemented and (when the
    /// scenario asks for the uncemented reference) uncemented. The solutions of the last
    /// evaluation of this scenario are reused as they are; otherwise the network is solved
    /// at the scenario's tolerance (warm-started) and kept for the next evaluation.
    pub fn bond_forces(
        &mut self,
        scenario: &Scenario,
        sample: usize,
        load: Load,
        cancel: Option<&AtomicBool>,
    ) -> crate::Result<ForceView> {
        scenario.validate()?;
        self.forces_at(scenario, sample, scenario.tol, load, cancel)
    }

    /// [`Engine::bond_forces`] at tolerance `tol`.
    fn forces_at(
        &mut self,
        sc: &Scenario,
        sample: usize,
        tol: f64,
        load: Load,
        cancel: Option<&AtomicBool>,
    ) -> crate::Result<ForceView> {
        load.check()?;
        crate::catalogue::check("tol", tol)?;
        let net = self
            .entry(&sc.source, sample)?
            .network_for(sc, cancel)?
            .net
            .clone();
        let opts = self.solve_options(tol, net.n_kept());
        let e = self.entry(&sc.source, sample)?;
        let scales = e.scales(sc);
        let mut notes = Vec::new();
        let current = e.warm.is_some()
            && e.solved
                .as_ref()
                .is_some_and(|(n, t)| Arc::ptr_eq(n, &net) && *t <= tol);
        if !current {
            let sol = e.solve_cemented(&net, &opts, cancel, &mut notes)?;
            e.warm = Some(sol);
            e.solved = Some((net.clone(), tol));
        }
        let sol = e.warm.as_ref().expect("solved above");
        let cemented = force_set(net, sol, load, &scales)?;
        let uncemented = if sc.references.uncemented {
            let (cn, s0) = e.uncemented_solve(sc, &opts, cancel, &mut notes)?;
            Some(force_set(cn, s0, load, &scales)?)
        } else {
            None
        };
        Ok(ForceView {
            load,
            sample,
            pack: e.pack.clone(),
            scales,
            cemented,
            uncemented,
        })
    }

    /// The `bond_forces` object of an evaluation on `sample` at tolerance `tol`
    /// ([`force_request`]).
    pub(super) fn force_report(
        &mut self,
        sc: &Scenario,
        (sample, tol): (usize, f64),
        load: Load,
        cancel: Option<&AtomicBool>,
    ) -> crate::Result<ForceReport> {
        Ok(self.forces_at(sc, sample, tol, load, cancel)?.report())
    }
}

/// The sample and tolerance of the bond forces of an evaluation over `samples` at tolerance
/// `tol` (`None`: the instant fidelity), refused before anything is solved when there is no
/// solve or more than one pack.
pub(super) fn force_request(samples: &[usize], tol: Option<f64>) -> crate::Result<(usize, f64)> {
    let Some(tol) = tol else {
        return Err(crate::Error::Numerical(
            "bond forces need the moduli solve: the instant fidelity solves nothing".into(),
        ));
    };
    match samples {
        [sample] => Ok((*sample, tol)),
        _ => Err(crate::Error::Numerical(format!(
            "bond forces are those of one pack: choose one sample, not {} (--sample N)",
            samples.len()
        ))),
    }
}

/// The forces of `net` under `load` from its solution `sol`, with their statistics.
fn force_set(
    net: Arc<BondNetwork>,
    sol: &Solution,
    load: Load,
    scales: &Scales,
) -> crate::Result<ForceSet> {
    let forces = mechanics::bond_forces(&net, sol, load)?;
    let stats = ForceStats::of(&net, &forces, load, scales);
    Ok(ForceSet {
        network: net,
        forces,
        stats,
    })
}

impl PackEntry {
    /// The uncemented contact network of `sc`'s grain and its solution: the one the K0, G0
    /// reference kept when it is current (same grain, tolerance at least as tight), else a
    /// new solve (which refreshes the K0, G0 cache too).
    fn uncemented_solve(
        &mut self,
        sc: &Scenario,
        opts: &SolveOptions,
        cancel: Option<&AtomicBool>,
        notes: &mut Vec<String>,
    ) -> crate::Result<(Arc<BondNetwork>, &Solution)> {
        let g = &sc.materials.grain;
        let key = (g.young_pa.to_bits(), g.poisson.to_bits());
        let current = self
            .uncemented_solution
            .as_ref()
            .is_some_and(|u| u.key == key && u.tol <= opts.tol);
        if !current {
            self.uncemented.remove(&key);
            self.uncemented_moduli(&sc.materials, opts, cancel, notes)?;
        }
        let u = self.uncemented_solution.as_ref().expect("solved above");
        Ok((u.net.clone(), &u.sol))
    }
}
