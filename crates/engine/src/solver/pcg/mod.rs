//! Preconditioned conjugate gradients for the 6 strain right-hand sides at once.
//!
//! The 6 systems K x_m = b_m share one matrix: each iteration does one matrix-free product
//! on all 6 vectors ([`Operator`]), while every column keeps its own CG coefficients and
//! stops on its own. The preconditioner is block-Jacobi ([`crate::solver::precond`]), optionally
//! with the coarse correction of [`crate::solver::coarse`] (two-level).
//!
//! # Passes per iteration ([`crate::solver::kernels::passes`])
//! 1. a = K p, with pᵀ K p accumulated inside the bond kernel (no separate dot product);
//! 2. one pass over the grains: x += α p, r −= α a, z = D⁺ r, and the sums r·r, r·z, Σ z
//!    and Σ r (for the projection of the translations); two-level: also rc = Pᵀ r, then
//!    the coarse solve y = K_c⁻¹ rc;
//! 3. p = (z + P y − z̄) + β p.
//!
//! Passes 2 and 3 use the operator's row parts ([`Operator::row_ends`]), so on any number of
//! threads every sum is formed the same way each run (partial sums in a fixed order).
//!
//! # Global translations
//! Either projected out of every preconditioned residual ([`Translations::Project`]:
//! z − z̄, with r·(z − z̄) = r·z − z̄·Σr) or removed by pinning the translations of the
//! first row ([`Translations::Pin`]). Neither changes the bond deformations, hence neither
//! changes the stresses.

// Index loops over the 6 strain columns and 6 dofs mirror the formulas.
#![allow(clippy::needless_range_loop)]

pub(crate) mod block;
pub(crate) mod sgs;
pub(crate) mod shared;
pub(crate) mod warm;

use crate::error::Result;
use crate::solver::assembly::Block;
use crate::solver::coarse::{Coarse, CoarseVec, add_coarse, coarse_dots};
use crate::solver::kernels::operator::Operator;
use crate::solver::kernels::passes::{self, Sums, Update};
use crate::solver::team::{self, pieces, pieces_mut};
use crate::solver::{SolveOptions, Translations};
use std::sync::atomic::AtomicBool;

pub use crate::solver::pcg::shared::PcgOutcome;
use crate::solver::pcg::shared::{
    close, constrain, dots, finish, prepare, product_and_steps, relative, start_residual,
};
pub use crate::solver::precond::BlockJacobi;

/// Solve K X = B for the 6 columns of `b` by PCG with operator `a` and preconditioner `pre`,
/// starting from `x` (warm start; zeros for a cold one). `cancel` is polled between
/// iterations.
#[allow(clippy::too_many_arguments)]
pub fn solve(
    a: &Operator,
    pre: &BlockJacobi,
    b: &[Block],
    load_scale: &[f64; 6],
    x: &mut [Block],
    opts: &SolveOptions,
    cancel: Option<&AtomicBool>,
) -> Result<PcgOutcome> {
    solve_with(a, pre, None, b, load_scale, x, None, opts, cancel)
}

/// y = K_c⁻¹ rc (the coarse solve of [`crate::solver::coarse`]), with the share of P y in the sums
/// r·z (= rcᵀ y) and Σ z (translations, Σ_A n_A t_A) added to `rz` and `zsum`.
fn coarse_solve(c: &Coarse, rc: &CoarseVec, rz: &mut [f64; 6], zsum: &mut [f64; 18]) -> CoarseVec {
    let mut y = rc.clone();
    c.solve(&mut y);
    let add = coarse_dots(rc, &y);
    for q in 0..6 {
        rz[q] += add[q];
    }
    let ts = c.translation_sum(&y);
    for k in 0..18 {
        zsum[k] += ts[k];
    }
    y
}

/// [`solve`] with the two-level preconditioner M⁻¹ = D⁺ + P K_c⁻¹ Pᵀ when `coarse` is
/// given (block-Jacobi `pre` alone otherwise). `kx0`: K x for the incoming `x`, when the
/// caller has it (saves the first product; not used when pinning moved x and K has a shift).
#[allow(clippy::too_many_arguments)]
pub fn solve_with(
    a: &Operator,
    pre: &BlockJacobi,
    coarse: Option<&Coarse>,
    b: &[Block],
    load_scale: &[f64; 6],
    x: &mut [Block],
    kx0: Option<&[Block]>,
    opts: &SolveOptions,
    cancel: Option<&AtomicBool>,
) -> Result<PcgOutcome> {
    let n = a.n;
    let how = opts.translations;
    let (bm, bnorm, kx0) = prepare(a, b, load_scale, x, kx0, opts);
    let rel = |rr: &[f64; 6]| relative(&bnorm, rr);
    let mut r = start_residual(a, &bm, x, kx0, how);
    let mut z = vec![[0.0; 36]; n];
    pre.apply(&r, &mut z);
    if let Some(c) = coarse {
        let y = coarse_solve(c, &c.restrict(&r), &mut [0.0; 6], &mut [0.0; 18]);
        c.prolong_add(&y, &mut z);
    }
    constrain(&mut z, how);
    let mut p = z.clone();
    let mut rz = dots(&r, &z);
    let mut ap = vec![[0.0; 36]; n];
    let mut active: [bool; 6] = rel(&dots(&r, &r)).map(|e| e > opts.tol);
    let mut it = 0;
    while active.iter().any(|&a| a) && it < opts.max_iter {
        it += 1;
        // Pass 1.
        let alpha = product_and_steps(a, &p, &mut ap, false, how, &rz, &mut active, cancel)?;
        // Pass 2 (with the restriction rc = Pᵀ r of the two-level preconditioner).
        let rows = coarse.map(|c| c.rows());
        let (mut s, rc) = update_pass(a, pre, coarse, &alpha, x, &mut r, &mut z, &p, &ap);
        // Coarse solve: r·(P y) = rcᵀ y and Σ (P y) on the translations enter the sums now;
        // P y itself is added in pass 3 (or here, when the pinning needs z₀).
        let yc = match (coarse, rc) {
            (Some(c), Some(rc)) => {
                let y = coarse_solve(c, &rc, &mut s.rz, &mut s.zsum);
                if how == Translations::Pin {
                    c.prolong_add(&y, &mut z);
                    None
                } else {
                    Some(y)
                }
            }
            _ => None,
        };
        let (shift, beta) = close(&mut s, how, &r, &mut z, &bnorm, &rz, &mut active, opts.tol);
        // Pass 3.
        direction_pass(a, &beta, &shift, &mut p, &z, rows.zip(yc.as_deref()), None);
        rz = s.rz;
    }
    let floppy = pre.floppy_modes;
    Ok(finish(a, &bm, &bnorm, x, it, opts, floppy, &mut ap))
}

/// Pass 2 of one iteration: x += α p, r −= α a, z = D⁺ r and the sums, over the operator's
/// row parts ([`Operator::row_ends`]) on the team's threads, with the coarse restriction
/// rc = Pᵀ r when `coarse` is given (returned).
#[inline]
#[allow(clippy::too_many_arguments)]
fn update_pass(
    a: &Operator,
    pre: &BlockJacobi,
    coarse: Option<&Coarse>,
    alpha: &[f64; 6],
    x: &mut [Block],
    r: &mut [Block],
    z: &mut [Block],
    p: &[Block],
    ap: &[Block],
) -> (Sums, Option<CoarseVec>) {
    let ends = a.row_ends();
    let mut rcs: Vec<Option<CoarseVec>> = ends.iter().map(|_| coarse.map(|c| c.zeros())).collect();
    let rows: Vec<_> = match coarse {
        Some(c) => c.rows().pieces(ends).into_iter().map(Some).collect(),
        None => ends.iter().map(|_| None).collect(),
    };
    let (xs, rs, zs) = (
        pieces_mut(x, ends),
        pieces_mut(r, ends),
        pieces_mut(z, ends),
    );
    let (ps, aps, invs) = (pieces(p, ends), pieces(ap, ends), pieces(&pre.inv, ends));
    let items: Vec<Update<'_>> = (xs.into_iter().zip(rs).zip(zs))
        .zip(ps.into_iter().zip(aps).zip(invs))
        .zip(rows.into_iter().zip(rcs.iter_mut()))
        .map(|((((x, r), z), ((p, ap), inv)), (rows, rc))| Update {
            x,
            r,
            z,
            p,
            ap,
            inv,
            coarse: rows.zip(rc.as_deref_mut()),
        })
        .collect();
    let sums = team::map(items, |u| passes::update(a.isa, alpha, u));
    let s = sums
        .into_iter()
        .reduce(Sums::plus)
        .expect("one part at least");
    let mut rcs = rcs.into_iter();
    let mut rc = rcs.next().flatten();
    if let Some(c0) = rc.as_mut() {
        for c in rcs.flatten() {
            add_coarse(c0, &c);
        }
    }
    (s, rc)
}

/// Pass 3 of one iteration: (x += α p, when `xs` is given, then) p = (z + P y − z̄) + β p,
/// over the rows as in [`update_pass`].
#[inline]
pub(super) fn direction_pass(
    a: &Operator,
    beta: &[f64; 6],
    shift: &[f64; 18],
    p: &mut [Block],
    z: &[Block],
    pro: passes::Prolong<'_>,
    xs: passes::XStep<'_>,
) {
    let ends = a.row_ends();
    let pros: Vec<passes::Prolong<'_>> = match pro {
        Some((rw, y)) => rw.pieces(ends).into_iter().map(|r| Some((r, y))).collect(),
        None => ends.iter().map(|_| None).collect(),
    };
    let xss: Vec<passes::XStep<'_>> = match xs {
        Some((alpha, x)) => pieces_mut(x, ends)
            .into_iter()
            .map(|x| Some((alpha, x)))
            .collect(),
        None => ends.iter().map(|_| None).collect(),
    };
    let items: Vec<_> = (pieces_mut(p, ends).into_iter().zip(pieces(z, ends)))
        .zip(pros.into_iter().zip(xss))
        .collect();
    team::map(items, |((p, z), (pro, xs))| {
        passes::direction(a.isa, beta, shift, p, z, pro, xs)
    });
}
