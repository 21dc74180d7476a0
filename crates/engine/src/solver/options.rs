//! The solver's settings ([`SolveOptions`]: method, preconditioner, tolerance, warm start)
//! and their validation.

use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};

/// Most threads one solve accepts.
pub const MAX_THREADS: usize = 256;

/// Threads for a solve started on the calling thread: the machine's cores (at most
/// [`MAX_THREADS`]) when the caller is not itself one of several parallel jobs (a rayon
/// worker: sweeps and figure grids already keep every core busy), else 1.
pub fn default_threads() -> usize {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    if rayon::current_thread_index().is_some() {
        1
    } else {
        cores.min(MAX_THREADS)
    }
}

/// Kept grains each thread of a solve needs before [`threads_for`] gives it one. A PCG
/// iteration hands out several batches (the operator, the sweep phases, the vector passes),
/// each ending when the last thread is done with its part; with a few thousand grains the
/// parts are short, and a worker preempted inside one (another process on its core) stalls
/// the caller for longer than the part saves. Measured on 2 cores
/// (`scripts/bench-threads.sh --sizes`): no gain from 2 threads up to 4 000 grains, 2
/// threads 0.77× one thread at 31 664 grains, with or without a CPU-bound process beside.
pub const GRAINS_PER_THREAD: usize = 8_000;

/// Threads for a solve of a network of `kept` grains when the caller asked for no count:
/// [`default_threads`], but no more than one per [`GRAINS_PER_THREAD`] kept grains (at
/// least 1). The thread count never changes the result beyond round-off (the sweeps' row
/// order comes from the network, not from it).
pub fn threads_for(kept: usize) -> usize {
    default_threads().min((kept / GRAINS_PER_THREAD).max(1))
}

/// Check a thread count for [`SolveOptions::threads`]: 1 to [`MAX_THREADS`].
pub fn check_threads(threads: usize) -> Result<()> {
    if (1..=MAX_THREADS).contains(&threads) {
        Ok(())
    } else {
        Err(Error::param(
            "threads",
            threads,
            &format!("must lie in [1, {MAX_THREADS}]"),
        ))
    }
}

/// Which linear solver to use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// Preconditioned conjugate gradients (`crate::solver::pcg`; preconditioner
    /// [`SolveOptions::preconditioner`]).
    #[default]
    Pcg,
    /// Sparse Cholesky (faer) with pinning and a tiny shift (`crate::solver::direct`).
    Direct,
}

impl Method {
    /// Lowercase name, as in reports.
    pub fn name(self) -> &'static str {
        match self {
            Method::Pcg => "pcg",
            Method::Direct => "direct-cholesky",
        }
    }
}

/// Preconditioner of the PCG path.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Preconditioner {
    /// [`Preconditioner::DeflatedSgs`] when the bonds carry angular stiffness (c0 > 0),
    /// [`Preconditioner::Sgs`] otherwise: with k_r = k_p = 0 the slow modes are the grains'
    /// soft rolling mechanisms, which rigid aggregates hardly represent (near-isostatic
    /// pack: 346 → 343 iterations), so the coarse level does not pay for itself (measured
    /// in benches/solver.rs `-- --precond`).
    #[default]
    Auto,
    /// The (pseudo-)inverse of each grain's 6×6 diagonal block (`crate::solver::precond`).
    BlockJacobi,
    /// Block-Jacobi plus a coarse correction with the rigid-body modes of grain aggregates
    /// (`crate::solver::coarse`).
    TwoLevel,
    /// Block symmetric Gauss–Seidel (`crate::solver::precond::sgs`).
    Sgs,
    /// Block symmetric Gauss–Seidel deflated by the rigid-body modes of grain aggregates
    /// (`crate::solver::precond::deflation`); SGS alone with [`Translations::Pin`].
    DeflatedSgs,
}

impl Preconditioner {
    /// Every preconditioner, in the order of [`Preconditioner::name`]'s list.
    pub const ALL: [Preconditioner; 5] = [
        Preconditioner::Auto,
        Preconditioner::BlockJacobi,
        Preconditioner::TwoLevel,
        Preconditioner::Sgs,
        Preconditioner::DeflatedSgs,
    ];

    /// Name in reports and on the command line: "auto", "block-jacobi", "two-level", "sgs"
    /// or "deflated-sgs".
    pub fn name(self) -> &'static str {
        match self {
            Preconditioner::Auto => "auto",
            Preconditioner::BlockJacobi => "block-jacobi",
            Preconditioner::TwoLevel => "two-level",
            Preconditioner::Sgs => "sgs",
            Preconditioner::DeflatedSgs => "deflated-sgs",
        }
    }

    /// The preconditioner called `name` ([`Preconditioner::name`]).
    pub fn from_name(name: &str) -> Option<Preconditioner> {
        Preconditioner::ALL.into_iter().find(|p| p.name() == name)
    }

    /// The preconditioner [`Preconditioner::Auto`] stands for on `elements`.
    pub fn resolve(self, elements: &[crate::solver::assembly::Element]) -> Preconditioner {
        match self {
            Preconditioner::Auto => {
                if elements.iter().any(|e| e.kr > 0.0 || e.kp > 0.0) {
                    Preconditioner::DeflatedSgs
                } else {
                    Preconditioner::Sgs
                }
            }
            p => p,
        }
    }
}

/// How the PCG iterations treat the 6 strain columns.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Krylov {
    /// [`Krylov::Block`] with SGS alone (no coarse level: the bonds have no angular
    /// stiffness) and projected translations, where it cuts the iterations most (default
    /// pack with c0 = 0: 122 → 65; near-isostatic state 6: 276 → 177);
    /// [`Krylov::Columns`] otherwise (deflated SGS on the default network: 31 → 29
    /// iterations, but each costs the 6×6 products more; pinned translations on the
    /// re-pruned near-isostatic pack: 494 → 520).
    #[default]
    Auto,
    /// Six CG recurrences sharing each product, each column stopping on its own
    /// (`crate::solver::pcg`, `crate::solver::pcg::sgs`).
    Columns,
    /// Block CG, one Krylov space for the 6 columns (`crate::solver::pcg::block`), with the SGS
    /// preconditioners; block-Jacobi and two-level always run per column.
    Block,
}

impl Krylov {
    /// Every choice, in the order of [`Krylov::name`]'s list.
    pub const ALL: [Krylov; 3] = [Krylov::Auto, Krylov::Columns, Krylov::Block];

    /// Name on the command line: "auto", "columns" or "block".
    pub fn name(self) -> &'static str {
        match self {
            Krylov::Auto => "auto",
            Krylov::Columns => "columns",
            Krylov::Block => "block",
        }
    }

    /// The choice called `name` ([`Krylov::name`]).
    pub fn from_name(name: &str) -> Option<Krylov> {
        Krylov::ALL.into_iter().find(|k| k.name() == name)
    }
}

impl SolveOptions {
    /// Whether a PCG solve with the preconditioner `used` (resolved) runs block CG.
    pub fn block_krylov(&self, used: Preconditioner) -> bool {
        match self.krylov {
            Krylov::Auto => {
                used == Preconditioner::Sgs && self.translations == Translations::Project
            }
            Krylov::Columns => false,
            Krylov::Block => matches!(used, Preconditioner::Sgs | Preconditioner::DeflatedSgs),
        }
    }
}

/// How the 3 free global translations are removed (PCG; the direct path always pins).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Translations {
    /// Subtract the mean translation from every preconditioned residual.
    #[default]
    Project,
    /// Fix the translations of the first kept grain.
    Pin,
}

/// Solver settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SolveOptions {
    pub method: Method,
    /// Relative residual ‖b − Kx‖/‖b‖ to reach on every strain column, dimensionless.
    pub tol: f64,
    /// Iteration cap of PCG.
    pub max_iter: usize,
    pub translations: Translations,
    /// Relative Tikhonov shift s: s·mean(diag K) is added to the diagonal (dimensionless).
    /// PCG needs none (0 by default); the direct path uses `crate::solver::direct::DEFAULT_SHIFT` if 0.
    pub shift: f64,
    /// Threads of the PCG loop (1 to [`MAX_THREADS`]): the row parts of
    /// `crate::solver::kernels::operator` and of the vector passes, and the threads that run
    /// them and the sweep parts of `crate::solver::precond::split` (deterministic: the same
    /// partial sums in the same order every run; any two thread counts agree up to the
    /// order of additions in the operator and the passes).
    #[serde(default = "one")]
    pub threads: usize,
    /// Warm start (PCG, when a previous solution is given): 0 starts from the previous
    /// solution as it is ("plain"); m ≥ 1 starts from the best combination of the last m
    /// solutions ([`crate::solver::pcg::warm::galerkin_start`]). At most [`MAX_WARM_HISTORY`].
    #[serde(default = "default_history")]
    pub warm_history: usize,
    /// Preconditioner of PCG.
    #[serde(default)]
    pub preconditioner: Preconditioner,
    /// Aggregate grid of the two-level preconditioner: boxes a side (0 = from N, see
    /// `crate::solver::coarse::aggregates::default_boxes`).
    #[serde(default)]
    pub coarse_boxes: usize,
    /// Per-column or block CG over the 6 strains.
    #[serde(default)]
    pub krylov: Krylov,
}

/// Previous solutions the default warm start combines.
pub const WARM_HISTORY: usize = 3;
/// Largest accepted [`SolveOptions::warm_history`].
pub const MAX_WARM_HISTORY: usize = 8;

fn one() -> usize {
    1
}

fn default_history() -> usize {
    WARM_HISTORY
}

impl Default for SolveOptions {
    fn default() -> Self {
        SolveOptions {
            method: Method::Pcg,
            tol: 1e-8,
            max_iter: 5_000,
            translations: Translations::Project,
            shift: 0.0,
            threads: 1,
            warm_history: WARM_HISTORY,
            preconditioner: Preconditioner::default(),
            coarse_boxes: 0,
            krylov: Krylov::Auto,
        }
    }
}

/// Smallest accepted relative residual tolerance, dimensionless. A column's residual is
/// measured against ‖b‖ floored at `crate::solver::pcg::shared::RHS_ROUNDOFF` × load scale / tol (so
/// that a load cancelling to round-off counts as zero); from tol = 1e-10 down that floor is
/// at most 1 % of the load scale, below it the floor could exceed ‖b‖ and the reported
/// "relative" residual would understate ‖b − Kx‖/‖b‖ (at tol 1e-16 it printed 1e-17 for a
/// solve that stopped at round-off).
pub const MIN_TOL: f64 = 1e-10;

/// Check a relative residual tolerance: [`MIN_TOL`] ≤ tol < 1.
pub fn check_tol(tol: f64) -> Result<()> {
    if (MIN_TOL..1.0).contains(&tol) {
        Ok(())
    } else {
        Err(Error::param(
            "tol",
            tol,
            "must lie in [1e-10, 1) (below 1e-10 the residual reaches the round-off floor)",
        ))
    }
}

pub(super) fn validate(opts: &SolveOptions) -> Result<()> {
    check_tol(opts.tol)?;
    if !(opts.shift >= 0.0 && opts.shift < 1.0) {
        return Err(Error::param("shift", opts.shift, "must lie in [0, 1)"));
    }
    check_threads(opts.threads)?;
    if opts.warm_history > MAX_WARM_HISTORY {
        return Err(Error::param(
            "warm-history",
            opts.warm_history,
            "must be at most 8",
        ));
    }
    if opts.max_iter == 0 {
        return Err(Error::param("max-iter", 0, "must be ≥ 1"));
    }
    Ok(())
}
