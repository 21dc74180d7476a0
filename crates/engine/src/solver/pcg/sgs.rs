//! PCG with the block symmetric Gauss–Seidel preconditioner ([`crate::solver::precond::sgs`]), optionally
//! deflated by the rigid-body modes of grain aggregates ([`crate::solver::precond::deflation`], A-DEF2).
//!
//! # Passes per iteration
//! 1. a = K p with pᵀ K p (the operator, its row parts on the team's threads);
//! 2. forward sweep: r −= α a, r·r, P₀ᵀ r and w = (D + L)⁻¹ r row by row;
//! 3. backward sweep: y = (D + Lᵀ)⁻¹ D w in place, r·y, Σ y, Σ r and P₀ᵀ K y;
//! 4. coarse solve e = K_c⁻¹ (P₀ᵀ r − P₀ᵀ K y), with r·(P₀ e) = (P₀ᵀ r)·e;
//! 5. x += α p, then p = (y + P₀ e − z̄) + β p ([`crate::solver::kernels::passes::direction`]), the rows
//!    the operator's row parts on the team's threads.
//!
//! The global translations are handled as in [`crate::solver::pcg`]. With pinned translations the
//! deflation is not used (its coarse matrix would have to be that of the pinned operator):
//! SGS alone, and the report says so.

// Index loops over the 6 strain columns and 6 dofs mirror the formulas.
#![allow(clippy::needless_range_loop)]

use crate::error::Result;
use crate::solver::assembly::Block;
use crate::solver::coarse::{CoarseVec, coarse_dots};
use crate::solver::kernels::operator::Operator;
use crate::solver::kernels::passes::Sums;
use crate::solver::pcg::direction_pass;
use crate::solver::pcg::shared::{
    PcgOutcome, close, constrain, dots, finish, prepare, product_and_steps, relative,
    start_residual,
};
use crate::solver::precond::deflation::Deflation;
use crate::solver::precond::sgs::{self, Forward, Sgs, Step};
use crate::solver::{SolveOptions, Translations};
use std::sync::atomic::AtomicBool;

/// z = M⁻¹ r (after the fused step, when given): the sweeps, then the coarse solve of the
/// deflation. Returns the sums (with the coarse shares of r·z and Σ z added) and the coarse
/// solution e, whose prolongation P₀ e the caller adds.
pub(super) fn precondition(
    a: &Operator,
    s: &Sgs,
    defl: Option<&Deflation>,
    step: Option<Step<'_>>,
    r: &mut [Block],
    z: &mut [Block],
) -> (Sums, Option<CoarseVec>) {
    let mut rc = defl.map(|d| d.coarse.zeros());
    let mut vy = defl.map(|d| d.coarse.zeros());
    let fw = Forward {
        step,
        r,
        coarse: defl.map(|d| d.coarse.rows()).zip(rc.as_deref_mut()),
    };
    let rr = sgs::forward(a.isa, s, fw, z);
    let mut sums = sgs::backward(a.isa, s, r, defl.zip(vy.as_deref_mut()), z);
    sums.rr = rr;
    let e = match (defl, rc, vy) {
        (Some(d), Some(rc), Some(vy)) => {
            let mut e: CoarseVec = rc
                .iter()
                .zip(&vy)
                .map(|(u, v)| std::array::from_fn(|k| u[k] - v[k]))
                .collect();
            d.coarse.solve(&mut e);
            let add = coarse_dots(&rc, &e);
            for q in 0..6 {
                sums.rz[q] += add[q];
            }
            let ts = d.coarse.translation_sum(&e);
            for k in 0..18 {
                sums.zsum[k] += ts[k];
            }
            Some(e)
        }
        _ => None,
    };
    (sums, e)
}

/// The first residual r = b − K x and z = M⁻¹ r (translations handled as `how` says), from
/// `x` (`kx0`: K x for it, when the caller has it). With the deflation, the A-DEF2 start
/// first moves x by Q (b − K x), so that P₀ᵀ r = 0.
pub(super) fn start(
    a: &Operator,
    s: &Sgs,
    defl: Option<&Deflation>,
    b: &[Block],
    x: &mut [Block],
    kx0: Option<&[Block]>,
    how: Translations,
) -> (Vec<Block>, Vec<Block>) {
    let mut r = start_residual(a, b, x, kx0, how);
    if let Some(d) = defl {
        // r −= K P₀ e from the bonds that cross an aggregate boundary (the only ones P₀ e
        // deforms).
        let mut e = d.coarse.restrict(&r);
        d.coarse.solve(&mut e);
        d.coarse.prolong_add(&e, x);
        d.sub_k_prolonged(&e, &mut r);
    }
    let mut z = vec![[0.0; 36]; a.n];
    let (_, e) = precondition(a, s, defl, None, &mut r, &mut z);
    if let (Some(d), Some(e)) = (defl, e) {
        d.coarse.prolong_add(&e, &mut z);
    }
    constrain(&mut z, how);
    (r, z)
}

/// Solve K X = B for the 6 columns of `b` by PCG with the SGS preconditioner `s`,
/// deflated by `defl` when given, starting from `x` (`kx0`: K x for it, when the caller
/// has it); `cancel` is polled between iterations. The outcome as [`crate::solver::pcg::solve`].
#[allow(clippy::too_many_arguments)]
pub fn solve(
    a: &Operator,
    s: &Sgs,
    defl: Option<&Deflation>,
    b: &[Block],
    load_scale: &[f64; 6],
    x: &mut [Block],
    kx0: Option<&[Block]>,
    opts: &SolveOptions,
    cancel: Option<&AtomicBool>,
) -> Result<PcgOutcome> {
    let n = a.n;
    let how = opts.translations;
    let floppy = s.floppy_modes;
    let defl = defl.filter(|_| how == Translations::Project);
    let (bm, bnorm, kx0) = prepare(a, b, load_scale, x, kx0, opts);
    let rel = |rr: &[f64; 6]| relative(&bnorm, rr);
    let (mut r, mut z) = start(a, s, defl, &bm, x, kx0, how);
    let mut p = z.clone();
    let mut rz = dots(&r, &z);
    let mut ap = vec![[0.0; 36]; n];
    let mut active: [bool; 6] = rel(&dots(&r, &r)).map(|e| e > opts.tol);
    let rows = defl.map(|d| d.coarse.rows());
    let mut it = 0;
    while active.iter().any(|&a| a) && it < opts.max_iter {
        it += 1;
        // The forward sweep of the previous iteration zeroed ap (a fresh vector at first).
        let alpha = product_and_steps(a, &p, &mut ap, true, how, &rz, &mut active, cancel)?;
        let step = Step {
            alpha: &alpha,
            ap: &mut ap,
        };
        let (mut s, e) = precondition(a, s, defl, Some(step), &mut r, &mut z);
        let (shift, beta) = close(&mut s, how, &r, &mut z, &bnorm, &rz, &mut active, opts.tol);
        let pro = rows.zip(e.as_deref());
        direction_pass(a, &beta, &shift, &mut p, &z, pro, Some((&alpha, &mut *x)));
        rz = s.rz;
    }
    Ok(finish(a, &bm, &bnorm, x, it, opts, floppy, &mut ap))
}
