//! Elastic moduli of a bond network (paper section 3.4): assembly of the periodic stiffness
//! matrix, iterative and direct solvers for the 6 macroscopic strains, the 6×6 tensor and its
//! isotropic reading.
//!
//! Entry point: [`solve`]. The crate-private modules, by concern ([`parts`] re-exports what
//! tests and benches use):
//!
//! - `assembly/`: mechanics and conventions, the right-hand sides, the assembled matrix;
//! - `kernels/`: the bond kernel with run-time SIMD dispatch, the matrix-free operator and
//!   the vector passes of one iteration;
//! - `precond/`: block-Jacobi, block symmetric Gauss–Seidel (its couplings and multi-thread
//!   row order) and the deflation of aggregate rigid-body modes;
//! - `coarse/`: the coarse level of the two-level preconditioner and its aggregates;
//! - `pcg/`: the conjugate-gradient loops (per column, with SGS, block CG), their shared
//!   pieces and the warm starts;
//! - `direct` (sparse Cholesky), `tensor` (the 6×6 tensor and its isotropic reading),
//!   `floppy` (floppy modes, percolation), `topology` (what a solve reuses), `team` (the
//!   threads of one solve), `tuner` (the thread count an engine learns from its solves),
//!   `options`, `solution`, `export`.

pub(crate) mod assembly;
pub(crate) mod coarse;
pub(crate) mod direct;
pub(crate) mod export;
pub(crate) mod floppy;
pub(crate) mod kernels;
mod options;
pub(crate) mod pcg;
pub(crate) mod precond;
mod solution;
pub(crate) mod team;
pub(crate) mod tensor;
pub(crate) mod topology;
mod tuner;

pub use export::{ExportInfo, export};
pub use tensor::{Isotropic, Voigt};
pub use topology::Topology;

/// The solver's building blocks, public only for the integration tests (`tests/solver/`)
/// and the benchmarks (`benches/solver.rs`, `benches/solver_parts/`), which check and time
/// the kernels one by one against independent references. Clients call [`solve`] (or
/// [`solve_reusing`]); nothing here is a stable API.
pub mod parts {
    pub use super::assembly::{Block, Element, System, unit_strain};
    pub use super::coarse::Coarse;
    pub use super::kernels::Isa;
    pub use super::kernels::operator::Operator;
    pub use super::pcg::block::{Gram, solve as pcg_block, solve_scaled};
    pub use super::pcg::sgs::solve as pcg_sgs;
    pub use super::pcg::warm::{converged_start, galerkin_start};
    pub use super::pcg::{PcgOutcome, solve as pcg, solve_with as pcg_with};
    pub use super::precond::deflation::Deflation;
    pub use super::precond::sgs::Sgs;
    pub use super::precond::split::Parts;
    pub use super::precond::{BlockJacobi, apply_block};
    pub use super::team::scope as in_team;
    pub use super::tensor::{isotropic, permute};
}

use crate::error::Result;
use crate::network::BondNetwork;
use assembly::{Block, System};
use options::validate;
pub use options::{
    GRAINS_PER_THREAD, Krylov, MAX_THREADS, MAX_WARM_HISTORY, MIN_TOL, Method, Preconditioner,
    SolveOptions, Translations, WARM_HISTORY, check_threads, check_tol, default_threads,
    threads_for,
};
use solution::zero_solution;
pub use solution::{Solution, SolverReport};
use std::sync::atomic::AtomicBool;
use std::time::Instant;
pub use tuner::ThreadTuner;

/// `f` of each item of `items()`, in a vector allocated once at their count: `items` is
/// walked twice, to count (without `f`) and to fill, rather than the vector grown by
/// doubling (each step a fresh, larger block whose pages the first touch zeroes).
pub(crate) fn counted<I: Iterator, T>(
    items: impl Fn() -> I,
    f: impl FnMut(I::Item) -> T,
) -> Vec<T> {
    let mut v = Vec::with_capacity(items().count());
    v.extend(items().map(f));
    v
}

/// Solve the 6 strain problems on `net` and read the elastic tensor.
///
/// `warm`: a previous solution on the same pack (any parameters) to start PCG from.
/// `cancel`: polled between PCG iterations → `Error::Cancelled`.
/// An empty or non-percolating network gives C = 0 with the reason in `report.note`.
pub fn solve(
    net: &BondNetwork,
    opts: &SolveOptions,
    warm: Option<&Solution>,
    cancel: Option<&AtomicBool>,
) -> Result<Solution> {
    solve_reusing(net, opts, warm, &mut None, cancel)
}

/// [`solve`], reusing `topo` (row order, percolation, coarse aggregates) when it was made
/// for a network of the same topology and geometry as `net` (only the bond stiffnesses
/// differ: a G_c, ν_c, c0 or bond-model move), and leaving the topology of `net` in it.
/// The result is the same as without reuse (tests/solver/solver_two_level.rs).
pub fn solve_reusing(
    net: &BondNetwork,
    opts: &SolveOptions,
    warm: Option<&Solution>,
    topo: &mut Option<Topology>,
    cancel: Option<&AtomicBool>,
) -> Result<Solution> {
    let t0 = Instant::now();
    validate(opts)?;
    let threads = match opts.method {
        Method::Pcg => opts.threads,
        Method::Direct => 1,
    };
    let mut sol = team::scope(threads, || solve_in_team(net, opts, warm, topo, cancel, t0))?;
    sol.report.threads = threads;
    // The wall time again, now that the team's workers have ended: on a loaded machine a
    // worker can take a while to be scheduled and see that the solve is over.
    sol.report.time_ms = t0.elapsed().as_secs_f64() * 1e3;
    Ok(sol)
}

/// [`solve_reusing`] on the threads of the current [`team`] (started at `t0`).
fn solve_in_team(
    net: &BondNetwork,
    opts: &SolveOptions,
    warm: Option<&Solution>,
    topo: &mut Option<Topology>,
    cancel: Option<&AtomicBool>,
    t0: Instant,
) -> Result<Solution> {
    if !topo.as_ref().is_some_and(|t| t.matches(net)) {
        *topo = Some(Topology::on(net, opts.threads));
    }
    let topo = topo.as_mut().expect("just set");
    let dims = topo.dims;
    let mut sys = match opts.method {
        Method::Pcg => System::loads_with_rows(net, topo.grain_of.clone()),
        Method::Direct => System::assemble(net),
    };
    let n = sys.n();
    if sys.elements.is_empty() || dims == 0 {
        let note = if sys.elements.is_empty() {
            "no bonds between kept grains: K = G = 0".to_string()
        } else {
            "the bond network does not percolate (no bond path wraps the periodic cell): K = G = 0"
                .to_string()
        };
        return Ok(zero_solution(&sys, n, Some(note), t0));
    }
    let starts = match (warm, opts.method) {
        (Some(w), Method::Pcg) => w.warm_starts_in(&sys, net.n_grains, opts.warm_history),
        _ => Vec::new(),
    };
    let mut x = match starts.first() {
        Some(s) => s.to_vec(),
        None => vec![[0.0; 36]; n],
    };
    let (outcome, used) = match opts.method {
        Method::Pcg => pcg_path(&sys, topo, opts, &starts, &mut x, cancel)?,
        Method::Direct => {
            let (o, xd) = direct_path(&mut sys, opts)?;
            x = xd;
            (o, Preconditioner::BlockJacobi)
        }
    };
    let history = starts
        .into_iter()
        .take(opts.warm_history.saturating_sub(1))
        .map(std::borrow::Cow::into_owned)
        .collect();
    Ok(finish(sys, opts, dims, x, history, outcome, used, t0))
}

/// The PCG solve of `sys` from `x` (warm starts `starts`): the operator, the Galerkin warm
/// start, the preconditioner [`SolveOptions::preconditioner`] resolved and built, then PCG
/// with restarts. Returns the outcome and the preconditioner used.
fn pcg_path(
    sys: &System,
    topo: &mut Topology,
    opts: &SolveOptions,
    starts: &[std::borrow::Cow<'_, [Block]>],
    x: &mut [Block],
    cancel: Option<&AtomicBool>,
) -> Result<(pcg::PcgOutcome, Preconditioner)> {
    let (op, diag) = operator_of(sys, opts);
    let kind = opts.preconditioner.resolve(&sys.elements);
    let coarse_of = |topo: &mut Topology| match kind {
        Preconditioner::TwoLevel | Preconditioner::DeflatedSgs => {
            let boxes = (opts.coarse_boxes > 0).then_some(opts.coarse_boxes);
            let layout = topo.layout(&op, sys.volume.cbrt(), boxes);
            layout.and_then(|l| coarse::Coarse::with_layout(&op, l))
        }
        _ => None,
    };
    // Without a warm start nothing can skip the preconditioner's set-up (below), so the
    // coarse level is built on another thread while this one inverts the diagonal blocks.
    let (pre, early) = if starts.is_empty() && team::active() {
        let (pre, c) = team::join(|| precond::BlockJacobi::inverting(diag), || coarse_of(topo));
        (pre, Some(c))
    } else {
        (precond::BlockJacobi::inverting(diag), None)
    };
    // The Galerkin start returns K x; at an already solved point it meets the tolerance by
    // itself and PCG (and its preconditioner's set-up) is skipped.
    let kx = match opts.warm_history {
        0 => None,
        _ => pcg::warm::galerkin_start(&op, &sys.rhs, starts, x),
    };
    let (rhs, ls) = (&sys.rhs, &sys.load_scale);
    if let Some(done) = kx
        .as_deref()
        .and_then(|kx| pcg::warm::converged_start(&op, rhs, ls, x, kx, opts, pre.floppy_modes))
    {
        return Ok((done, kind));
    }
    // PCG's first residual product, supplied (same operator, no shift, projection).
    let kx0 = kx
        .as_deref()
        .filter(|_| op.shift == 0.0 && opts.translations == Translations::Project);
    let coarse = early.unwrap_or_else(|| coarse_of(topo));
    if matches!(kind, Preconditioner::Sgs | Preconditioner::DeflatedSgs) {
        return sgs_path(sys, &op, pre, coarse, topo, opts, kx0, x, cancel);
    }
    let used = match coarse {
        Some(_) => Preconditioner::TwoLevel,
        None => Preconditioner::BlockJacobi,
    };
    let c = coarse.as_ref();
    let o = restarted(
        opts,
        kx0,
        |o, x, kx0| pcg::solve_with(&op, &pre, c, rhs, ls, x, kx0, o, cancel),
        x,
    )?;
    Ok((o, used))
}

/// The SGS branch of [`pcg_path`]: the sweeps of `op` (deflated by the coarse level, when
/// there is one and the translations are projected), then PCG per column or block CG.
#[allow(clippy::too_many_arguments)]
fn sgs_path(
    sys: &System,
    op: &kernels::operator::Operator,
    pre: precond::BlockJacobi,
    coarse: Option<coarse::Coarse>,
    topo: &Topology,
    opts: &SolveOptions,
    kx0: Option<&[Block]>,
    x: &mut [Block],
    cancel: Option<&AtomicBool>,
) -> Result<(pcg::PcgOutcome, Preconditioner)> {
    let (rhs, ls) = (&sys.rhs, &sys.load_scale);
    let defl = coarse
        .filter(|_| opts.translations == Translations::Project)
        .map(|c| precond::deflation::Deflation::new(op, c));
    let used = match defl {
        Some(_) => Preconditioner::DeflatedSgs,
        None => Preconditioner::Sgs,
    };
    let s = precond::sgs::Sgs::with_parts(op, &pre, &topo.parts);
    // The sweeps have their own (single-precision) copy of the inverses: the double
    // ones are freed before the loop allocates its vectors, which then reuse their
    // pages instead of touching fresh ones.
    drop(pre);
    let d = defl.as_ref();
    let block = opts.block_krylov(used);
    let o = restarted(
        opts,
        kx0,
        |o, x, kx0| {
            if block {
                pcg::block::solve(op, &s, d, rhs, ls, x, kx0, o, cancel)
            } else {
                pcg::sgs::solve(op, &s, d, rhs, ls, x, kx0, o, cancel)
            }
        },
        x,
    )?;
    Ok((o, used))
}

/// The matrix-free operator of `sys` (with the Tikhonov shift of `opts`, if any) and its
/// (shifted) diagonal blocks.
fn operator_of(sys: &System, opts: &SolveOptions) -> (kernels::operator::Operator, Vec<Block>) {
    let mut op = kernels::operator::Operator::with(
        sys.n(),
        &sys.elements,
        0.0,
        kernels::Isa::detect(),
        opts.threads,
    );
    let mut diag = op.diagonal_blocks();
    if opts.shift > 0.0 {
        op.shift = opts.shift * floppy::mean_diagonal(&diag);
        for d in diag.iter_mut() {
            for k in 0..6 {
                d[k * 7] += op.shift;
            }
        }
    }
    (op, diag)
}

/// The sparse Cholesky solve of the assembled `sys` and its solution (shift of `opts`, else
/// [`direct::DEFAULT_SHIFT`]).
fn direct_path(sys: &mut System, opts: &SolveOptions) -> Result<(pcg::PcgOutcome, Vec<Block>)> {
    let m = sys
        .assembled
        .as_mut()
        .expect("assembled for the direct path");
    let s = if opts.shift > 0.0 {
        floppy::add_shift(m, opts.shift);
        0.0
    } else {
        direct::DEFAULT_SHIFT
    };
    let x = direct::solve(m, &sys.rhs, s)?;
    let o = pcg::PcgOutcome {
        iterations: 1,
        rel_residual: floppy::relative_residual(sys, &x),
        converged: true,
        floppy_modes: precond::BlockJacobi::new(sys.matrix()).floppy_modes,
    };
    Ok((o, x))
}

/// The [`Solution`] of the solved `sys`: tensor, isotropic reading and report.
#[allow(clippy::too_many_arguments)]
fn finish(
    sys: System,
    opts: &SolveOptions,
    dims: usize,
    x: Vec<Block>,
    history: Vec<Vec<Block>>,
    o: pcg::PcgOutcome,
    used: Preconditioner,
    t0: Instant,
) -> Solution {
    let c = tensor::symmetrise(&sys.tensor_on(&x, opts.threads));
    let note = (dims < 3).then(|| {
        format!(
            "the bond network wraps the cell in {dims} direction(s) only: the tensor is degenerate"
        )
    });
    Solution {
        iso: tensor::isotropic(&c),
        tensor: c,
        report: SolverReport {
            method: match opts.method {
                Method::Pcg if opts.block_krylov(used) => {
                    format!("block-pcg-{}", used.name())
                }
                Method::Pcg => format!("pcg-{}", used.name()),
                Method::Direct => opts.method.name().to_string(),
            },
            iterations: o.iterations,
            rel_residual: o.rel_residual,
            time_ms: t0.elapsed().as_secs_f64() * 1e3,
            threads: 1, // the team's count, set by `solve_reusing`
            converged: o.converged,
            floppy_modes: o.floppy_modes,
            n_grains: sys.n(),
            n_bonds: sys.elements.len(),
            note,
        },
        percolation_dims: dims,
        grain_of: sys.grain_of,
        x,
        history,
    }
}

/// PCG restarts from its own iterate allowed when the recursively updated residual met the
/// tolerance but the true one, recomputed at the end, does not (round-off drift).
pub const MAX_RESTARTS: usize = 2;

/// Run `pcg` from `x`, then restart it from its iterate (true residual, no supplied K x)
/// while the recomputed residual misses `opts.tol` and iterations are left, at most
/// [`MAX_RESTARTS`] times. The outcome counts every iteration and is `converged` only if
/// the true residual meets the tolerance.
fn restarted(
    opts: &SolveOptions,
    kx0: Option<&[Block]>,
    mut pcg: impl FnMut(&SolveOptions, &mut [Block], Option<&[Block]>) -> Result<pcg::PcgOutcome>,
    x: &mut [Block],
) -> Result<pcg::PcgOutcome> {
    let mut out = pcg(opts, x, kx0)?;
    let mut restarts = 0;
    while (out.rel_residual.is_nan() || out.rel_residual > opts.tol)
        && out.iterations < opts.max_iter
        && restarts < MAX_RESTARTS
    {
        let left = SolveOptions {
            max_iter: opts.max_iter - out.iterations,
            ..*opts
        };
        let more = pcg(&left, x, None)?;
        out = pcg::PcgOutcome {
            iterations: out.iterations + more.iterations,
            ..more
        };
        restarts += 1;
    }
    out.converged = out.rel_residual <= opts.tol;
    Ok(out)
}
