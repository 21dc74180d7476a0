//! The evaluator behind every client: [`Engine`] caches packs, neighbour lists, network
//! topology, the uncemented reference and previous solutions (warm starts), and turns a
//! [`Scenario`] into a [`Report`] at a [`Fidelity`].

use super::cache::{Lru, PACK_CACHE_CAPACITY};
use super::estimates::estimates_into;
use super::report::{self, Count, Spread};
use super::{PackSource, Report, SampleValues, Samples, Scenario};
use crate::bond::BondModelKind;
use crate::estimates;
use crate::material::Materials;
use crate::network::{BondNetwork, CurvePoint, Morphology, NetworkBuilder, NetworkStats};
use crate::pack::{NeighborList, Pack, neighbors::DEFAULT_CAP};
use crate::solver::{self, Solution, SolveOptions, SolverReport};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

mod forces;
mod references;
mod sets;
pub use sets::check_packs;

pub use forces::{ForceSet, ForceView};

/// How much to compute.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Fidelity {
    /// Network statistics and the Voigt, Reuss and Dvorkin-Nur estimates only (no solve).
    Instant,
    /// The moduli of the scenario's sample, PCG to relative residual `tol`.
    OneSample { tol: f64 },
    /// The moduli of every available sample (means and standard deviations).
    AllSamples { tol: f64 },
}

impl Fidelity {
    /// The fidelity of a complete evaluation of `s` (`cempack solve`, sweeps, figures):
    /// every sample when the scenario asks for them, else its sample, at its tolerance.
    pub fn of(s: &Scenario) -> Fidelity {
        if s.samples == Samples::All {
            Fidelity::AllSamples { tol: s.tol }
        } else {
            Fidelity::OneSample { tol: s.tol }
        }
    }

    /// The fidelity named `name` ([`Fidelity::name`]) at tolerance `tol` (unused by
    /// "instant"; checked by the evaluation).
    pub fn from_name(name: &str, tol: f64) -> crate::Result<Fidelity> {
        match name {
            "instant" => Ok(Fidelity::Instant),
            "one-sample" => Ok(Fidelity::OneSample { tol }),
            "all-samples" => Ok(Fidelity::AllSamples { tol }),
            _ => Err(crate::Error::param(
                "fidelity",
                name,
                "must be instant, one-sample or all-samples",
            )),
        }
    }

    /// "instant", "one-sample" or "all-samples".
    pub fn name(self) -> &'static str {
        match self {
            Fidelity::Instant => "instant",
            Fidelity::OneSample { .. } => "one-sample",
            Fidelity::AllSamples { .. } => "all-samples",
        }
    }
}

/// Evaluate `scenario` once (no caches kept). See [`Engine::evaluate`].
pub fn evaluate(
    scenario: &Scenario,
    level: Fidelity,
    cancel: Option<&AtomicBool>,
) -> crate::Result<Report> {
    Engine::new().evaluate(scenario, level, cancel)
}

/// The samples `scenario` is evaluated on at `level`: its one sample, or every sample of its
/// source when it (or the level) asks for all. Every sample needs at least two: a mean over
/// one pack labelled as a mean over samples is refused, with what the source holds.
fn samples_of(scenario: &Scenario, level: Fidelity) -> crate::Result<Vec<usize>> {
    let want_all = matches!(level, Fidelity::AllSamples { .. }) || scenario.samples == Samples::All;
    if !want_all {
        return Ok(vec![scenario.first_sample()]);
    }
    let all = scenario.source.available_samples();
    if all.len() >= 2 {
        return Ok(all);
    }
    let why = match &scenario.source {
        PackSource::Embedded => "the embedded pack is one sample: choose a state".to_string(),
        PackSource::File(p) => format!(
            "{} is one pack: a mean over samples needs a state or several --pack files",
            p.display()
        ),
        PackSource::Files(v) => format!(
            "the sample set has {} pack(s): a mean needs two or more",
            v.len()
        ),
        PackSource::State(s) => match crate::assets::state_path(*s, 0) {
            Some(p) => format!(
                "state {s} has {} sample(s) in {} (CEMPACK_ASSETS): a mean needs two or more",
                all.len(),
                p.parent().map_or(p.clone(), |d| d.to_path_buf()).display()
            ),
            None => format!("state {s} has {} shipped sample(s)", all.len()),
        },
    };
    Err(crate::Error::param("samples", "all", &why))
}

/// The networks of a scenario's samples ([`Engine::networks`]).
pub struct NetworkSummary {
    /// Means over the samples (the one sample's statistics for one sample; counts become
    /// [`Count::Mean`] over several); the stiffness distributions are the first sample's.
    pub mean: NetworkStats<Count>,
    /// Sample standard deviations (n − 1) over the samples; empty for one sample.
    pub std: Spread,
    /// The sample indices, in order.
    pub samples: Vec<usize>,
    /// Each sample's network, in the order of `samples`.
    pub views: Vec<NetworkView>,
}

/// The last network built on a pack and what it was built for.
struct CachedNetwork {
    morphology: Morphology,
    materials: Materials,
    model: BondModelKind,
    c0: f64,
    net: Arc<BondNetwork>,
    stats: NetworkStats,
}

/// A built network and what its pictures need: [`Engine::network`].
#[derive(Clone, Debug)]
pub struct NetworkView {
    /// The pack before cementation.
    pub pack: Arc<Pack>,
    /// Its neighbour list (gaps up to the default cap), for z(h) curves (Fig. 5a).
    pub neighbors: Arc<NeighborList>,
    /// The pruned bond network of the scenario.
    pub network: Arc<BondNetwork>,
    /// Its statistics (the `cempack network --json` keys).
    pub stats: NetworkStats,
}

/// The key of a cached pack: its source and sample.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
struct PackKey {
    source: PackSource,
    sample: usize,
}

/// Everything cached for one pack (one sample of one source).
struct PackEntry {
    /// The SHA-256 of the bytes `pack` was decoded from.
    digest: crate::pack::PackDigest,
    pack: Arc<Pack>,
    neighbors: Arc<NeighborList>,
    builder: NetworkBuilder,
    /// The last network: a move of c0 alone only rescales its angular stiffnesses
    /// ([`BondNetwork::set_c0`]); any other move rebuilds it (the builder keeps the
    /// geometry).
    network: Option<CachedNetwork>,
    /// Previous cemented solution, for warm starts.
    warm: Option<Solution>,
    /// Topology of the previous cemented network (reused when only stiffnesses moved).
    topology: Option<solver::topology::Topology>,
    /// Uncemented K0, G0 (Ẽ_g) keyed by the grain material (they depend on nothing else).
    uncemented: HashMap<(u64, u64), (f64, f64)>,
    /// The network `warm` is the solution of, and the tolerance it was solved to: the bond
    /// forces read that solution only while it is current (`forces`).
    solved: Option<(Arc<BondNetwork>, f64)>,
    /// The last uncemented solve, for the forces of the uncemented contacts.
    uncemented_solution: Option<forces::UncementedSolve>,
}

impl PackEntry {
    /// The network of `sc` on this pack: the cached one when only c0 moved (its angular
    /// stiffnesses rescaled, eq. 13) or nothing did, else a new build, which `cancel`
    /// stops between batches of bonds ([`NetworkBuilder::build_cancellable`]).
    fn network_for(
        &mut self,
        sc: &Scenario,
        cancel: Option<&AtomicBool>,
    ) -> crate::Result<&CachedNetwork> {
        let t_net = std::time::Instant::now();
        match self.network.as_mut() {
            Some(c)
                if c.morphology == sc.morphology
                    && c.materials == sc.materials
                    && c.model == sc.model =>
            {
                if c.c0.to_bits() != sc.c0.to_bits() {
                    Arc::make_mut(&mut c.net).set_c0(sc.c0);
                    c.c0 = sc.c0;
                }
                c.stats.time_ms = t_net.elapsed().as_secs_f64() * 1e3;
            }
            _ => {
                let model = sc.model.build();
                let (net, stats) = self.builder.build_cancellable(
                    sc.morphology,
                    &sc.materials,
                    model.as_ref(),
                    sc.c0,
                    cancel,
                )?;
                self.network = Some(CachedNetwork {
                    morphology: sc.morphology,
                    materials: sc.materials,
                    model: sc.model,
                    c0: sc.c0,
                    net: Arc::new(net),
                    stats,
                });
            }
        }
        Ok(self.network.as_ref().expect("just set"))
    }
}

/// How an [`Engine`] picks the threads of a PCG solve.
enum Threads {
    /// The count of [`Engine::set_threads`].
    Fixed(usize),
    /// [`solver::threads_for`] each network (the default: the rule for solves on their own).
    PerNetwork,
    /// Learned from the engine's own solves ([`Engine::tune_threads`]).
    Tuned(solver::ThreadTuner),
}

/// A reusable evaluator: caches loaded packs, their neighbour lists and network topology,
/// the uncemented reference and the previous solution (warm start). The TUI's worker thread
/// owns one; a CLI call uses [`evaluate`].
pub struct Engine {
    /// The last [`PACK_CACHE_CAPACITY`] packs used, least recently used evicted first.
    packs: Lru<PackKey, PackEntry>,
    /// Previous solutions combined by the warm start ([`SolveOptions::warm_history`]).
    warm_history: usize,
    /// PCG preconditioner of every solve ([`SolveOptions::preconditioner`]).
    preconditioner: solver::Preconditioner,
    /// Per-column or block CG of every solve ([`SolveOptions::krylov`]).
    krylov: solver::Krylov,
    /// Threads of every PCG solve ([`SolveOptions::threads`]).
    threads: Threads,
    /// The load whose bond-force statistics every evaluation adds to its report
    /// ([`Engine::set_bond_forces`]); none by default.
    bond_forces: Option<crate::mechanics::Load>,
}

impl Default for Engine {
    fn default() -> Self {
        Engine {
            packs: Lru::new(PACK_CACHE_CAPACITY),
            warm_history: solver::WARM_HISTORY,
            preconditioner: solver::Preconditioner::default(),
            krylov: solver::Krylov::default(),
            threads: Threads::PerNetwork,
            bond_forces: None,
        }
    }
}

impl Engine {
    pub fn new() -> Engine {
        Engine::default()
    }

    /// Choose the warm start of later solves: 0 = the previous solution as it is, m ≥ 1 =
    /// the best combination of the last m solutions (default [`solver::WARM_HISTORY`]).
    /// For measurements; out-of-range values are rejected by the next solve.
    pub fn set_warm_history(&mut self, m: usize) {
        self.warm_history = m;
    }

    /// Choose the PCG preconditioner of later solves (default [`solver::Preconditioner::Auto`]).
    pub fn set_preconditioner(&mut self, p: solver::Preconditioner) {
        self.preconditioner = p;
    }

    /// Choose per-column or block CG for later solves (default [`solver::Krylov::Auto`]).
    pub fn set_krylov(&mut self, k: solver::Krylov) {
        self.krylov = k;
    }

    /// Threads of later PCG solves (default: [`solver::threads_for`] the network's kept
    /// grains, at most the machine's cores, 1 inside a parallel job; results agree to
    /// round-off). Out-of-range values are rejected by the next solve.
    pub fn set_threads(&mut self, threads: usize) {
        self.threads = Threads::Fixed(threads);
    }

    /// Choose the threads of later PCG solves by timing them ([`solver::ThreadTuner`]):
    /// for an engine that solves many times, such as the application's worker. Results
    /// agree with every other count to round-off; each report says the count used.
    pub fn tune_threads(&mut self) {
        self.threads = Threads::Tuned(solver::ThreadTuner::new());
    }

    /// Forget every cache.
    pub fn clear(&mut self) {
        self.packs.clear();
    }

    /// Drop the previous solutions (the next solves start cold); packs stay cached.
    pub fn forget_solutions(&mut self) {
        for e in self.packs.values_mut() {
            e.warm = None;
        }
    }

    /// Evaluate `scenario` at `level`; `cancel` is polled between batches of bond
    /// stiffnesses and between solver iterations, and a raised flag returns
    /// [`crate::Error::Cancelled`].
    pub fn evaluate(
        &mut self,
        scenario: &Scenario,
        level: Fidelity,
        cancel: Option<&AtomicBool>,
    ) -> crate::Result<Report> {
        scenario.validate()?;
        let samples = samples_of(scenario, level)?;
        let tol = match level {
            Fidelity::Instant => None,
            Fidelity::OneSample { tol } | Fidelity::AllSamples { tol } => Some(tol),
        };
        if let Some(t) = tol {
            crate::catalogue::check("tol", t)?;
        }
        let request = match self.bond_forces {
            Some(_) => Some(forces::force_request(&samples, tol)?),
            None => None,
        };
        let mut values = Vec::new();
        let mut notes = Vec::new();
        let mut solver_total: Option<SolverReport> = None;
        for &s in &samples {
            let (v, rep, mut n) = self.one_sample(scenario, s, tol, cancel)?;
            values.push(v);
            notes.append(&mut n);
            if let Some(r) = rep {
                solver_total = Some(match solver_total {
                    None => r,
                    Some(mut t) => {
                        t.iterations += r.iterations;
                        t.time_ms += r.time_ms;
                        t.rel_residual = t.rel_residual.max(r.rel_residual);
                        t.threads = t.threads.max(r.threads);
                        t.converged &= r.converged;
                        t
                    }
                });
            }
        }
        notes.sort();
        notes.dedup();
        let (mean, std) = if values.len() == 1 {
            (values[0].clone(), Spread::default())
        } else {
            report::aggregate(&values)
        };
        let bond_forces = match (self.bond_forces, request) {
            (Some(load), Some(at)) => Some(self.force_report(scenario, at, load, cancel)?),
            _ => None,
        };
        let mut packs = Vec::with_capacity(samples.len());
        for &s in &samples {
            packs.push(self.pack_digest(&scenario.source, s)?);
        }
        let per_sample = if values.len() > 1 { values } else { Vec::new() };
        let warnings = super::validity::warnings(scenario, &mean, &per_sample);
        let aggregation = super::Aggregation::over(&samples, solver_total.is_some());
        Ok(Report {
            bond_forces,
            values: mean,
            std,
            fidelity: level.name().to_string(),
            n_samples: samples.len(),
            samples,
            solver: solver_total,
            per_sample,
            notes,
            warnings,
            aggregation,
            packs,
        })
    }

    /// The SHA-256 of sample `sample` of `source` as the engine read it (loading the pack
    /// if it is not cached): the pack behind [`Engine::network`] and every report.
    pub fn pack_digest(
        &mut self,
        source: &PackSource,
        sample: usize,
    ) -> crate::Result<crate::pack::PackDigest> {
        Ok(self.entry(source, sample)?.digest.clone())
    }

    /// The cached pack of sample `sample` of `sc`'s source, checked against the scenario:
    /// its grain is the scenario's, and a sample set's pack is of the first pack's material
    /// and state ([`sets`]).
    fn checked_entry(&mut self, sc: &Scenario, sample: usize) -> crate::Result<&mut PackEntry> {
        if let PackSource::Files(files) = &sc.source
            && sample > 0
            && let Some(first) = files.first()
        {
            let m0 = self.entry(&sc.source, 0)?.pack.meta.clone();
            let m1 = &self.entry(&sc.source, sample)?.pack.meta;
            let here = files.get(sample).map_or(first.as_path(), |p| p.as_path());
            sets::check_same_state((first, &m0), (here, m1))?;
        }
        let e = self.entry(&sc.source, sample)?;
        sets::check_grain(sc, sample, &e.pack)?;
        Ok(e)
    }

    fn entry(&mut self, source: &PackSource, sample: usize) -> crate::Result<&mut PackEntry> {
        let key = PackKey {
            source: source.clone(),
            sample,
        };
        self.packs.get_or_try_insert(key, || {
            let (pack, digest) = source.read(sample)?;
            let nl = NeighborList::build(&pack, DEFAULT_CAP)?;
            let builder = NetworkBuilder::new(&pack, &nl)?;
            Ok(PackEntry {
                digest,
                pack: Arc::new(pack),
                neighbors: Arc::new(nl),
                builder,
                network: None,
                warm: None,
                topology: None,
                uncemented: HashMap::new(),
                solved: None,
                uncemented_solution: None,
            })
        })
    }

    /// Fig. 5's points on sample `sample` of `source`: for each bonding range h0 (in d; 2Δ
    /// for coating) the coordination before pruning, and z, x₁, z* after it (topology
    /// only), from the cached pack ([`NetworkBuilder::z_x1_curve`]).
    pub fn z_x1_curve(
        &mut self,
        source: &PackSource,
        sample: usize,
        h0_d: &[f64],
    ) -> crate::Result<Vec<CurvePoint>> {
        Ok(self.entry(source, sample)?.builder.z_x1_curve(h0_d))
    }

    /// The network of `scenario` on sample `sample` of its source, with its pack, neighbour
    /// list and statistics: what `cempack network`, the figures of the network (Figs. 5, 7,
    /// 8) and the terminal application's pictures show. Built once and cached with the
    /// pack: evaluating the same scenario afterwards (or before) does not rebuild it.
    pub fn network(&mut self, scenario: &Scenario, sample: usize) -> crate::Result<NetworkView> {
        scenario.validate()?;
        let e = self.checked_entry(scenario, sample)?;
        let (pack, neighbors) = (e.pack.clone(), e.neighbors.clone());
        let c = e.network_for(scenario, None)?;
        Ok(NetworkView {
            pack,
            neighbors,
            network: c.net.clone(),
            stats: c.stats.clone(),
        })
    }

    /// The networks of every sample `scenario` asks for (its one sample, or with
    /// [`Samples::All`] each sample of its source, at least two), in sample order, with
    /// their means and sample standard deviations over the samples
    /// ([`report::aggregate_networks`]).
    pub fn networks(&mut self, scenario: &Scenario) -> crate::Result<NetworkSummary> {
        scenario.validate()?;
        let samples = samples_of(scenario, Fidelity::Instant)?;
        let mut views = Vec::with_capacity(samples.len());
        for &k in &samples {
            views.push(self.network(scenario, k)?);
        }
        let counted: Vec<NetworkStats<Count>> = views
            .iter()
            .map(|v| v.stats.clone().map_counts(Count::Exact))
            .collect();
        let (mean, std) = report::aggregate_networks(&counted);
        Ok(NetworkSummary {
            mean,
            std,
            samples,
            views,
        })
    }

    /// The options of every solve of this engine at tolerance `tol` on a network of
    /// `kept` grains.
    fn solve_options(&mut self, tol: f64, kept: usize) -> SolveOptions {
        SolveOptions {
            tol,
            warm_history: self.warm_history,
            preconditioner: self.preconditioner,
            krylov: self.krylov,
            threads: match &mut self.threads {
                Threads::Fixed(n) => *n,
                Threads::PerNetwork => solver::threads_for(kept),
                Threads::Tuned(t) => t.choose(kept, tol),
            },
            ..SolveOptions::default()
        }
    }

    /// The values of `sc` on one sample: network statistics and estimates, and with `tol`
    /// the moduli and the references asked for; the solver's report and the notes.
    fn one_sample(
        &mut self,
        sc: &Scenario,
        sample: usize,
        tol: Option<f64>,
        cancel: Option<&AtomicBool>,
    ) -> crate::Result<(SampleValues, Option<SolverReport>, Vec<String>)> {
        let cached = self.checked_entry(sc, sample)?.network_for(sc, cancel)?;
        let (net, stats) = (cached.net.clone(), cached.stats.clone());
        // The thread count depends on the network; the entry is looked up again after.
        let opts = tol.map(|t| self.solve_options(t, net.n_kept()));
        let e = self.entry(&sc.source, sample)?;
        let scales = e.scales(sc);
        let pa = |m: f64| scales.modulus_pa(m);
        let mut notes = Vec::new();
        let mut v = SampleValues {
            network: stats.clone().map_counts(Count::Exact),
            ..SampleValues::default()
        };
        estimates_into(&mut v, &net, &stats, sc, &mut notes, pa);
        let mut rep = None;
        if let Some(opts) = &opts {
            let sol = e.solve_cemented(&net, opts, cancel, &mut notes)?;
            v.bulk_pa = Some(pa(sol.iso.bulk));
            v.shear_pa = Some(pa(sol.iso.shear));
            v.poisson = Some(sol.iso.poisson);
            v.anisotropy = Some(sol.iso.anisotropy);
            v.elastic_tensor_pa = Some(sol.tensor.map(|r| r.map(pa)));
            rep = Some(sol.report.clone());
            e.warm = Some(sol);
            e.solved = Some((net.clone(), opts.tol));
            e.references(sc, &net, opts, cancel, &mut v, &mut notes)?;
        }
        // Where bridges can overlap, the union saturation is computed unasked: the
        // pairwise S counts their common cement twice (`validity::overlapping_bridges`).
        let may_overlap = matches!(sc.morphology, crate::network::Morphology::Bridging { alpha, .. }
            if alpha > super::validity::OVERLAP_ALPHA);
        if (sc.references.saturation_union || may_overlap)
            && let Some(u) = e.builder.saturation_union()
        {
            v.saturation_union = Some(u.saturation);
            v.saturation_union_error = Some(u.std_error);
        }
        let density = estimates::dry_density(
            1.0 - stats.phi,
            stats.saturation.clamp(0.0, 1.0),
            sc.materials.grain.density_kg_m3,
            sc.materials.cement.density_kg_m3,
        );
        report::derive(&mut v, density);
        if let (Threads::Tuned(t), Some(o), Some(r)) = (&mut self.threads, &opts, &rep) {
            t.record(
                r.threads,
                net.n_kept(),
                o.tol,
                r.iterations,
                r.time_ms * 1e-3,
            );
        }
        Ok((v, rep, notes))
    }
}
