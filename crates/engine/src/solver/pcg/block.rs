//! Block PCG over the 6 strain columns (O'Leary's block conjugate gradients), with the SGS
//! preconditioner of [`crate::solver::pcg::sgs`].
//!
//! [`crate::solver::pcg::sgs`] runs 6 independent CG recurrences that share the products. Here the
//! 6 columns share one Krylov space: each iteration minimises the energy error of every
//! column over all 6 search directions, so a slow mode that one column has found is
//! removed from the others too. The scalars α, β become 6×6 matrices:
//!
//! $$Q = K P,\quad A = (P^T Q)^{-1} (R^T Z),\quad X \mathrel{+}= P A,\quad
//!   R \mathrel{-}= Q A,\quad Z = M^{-1} R,\quad B = (R^T Z)_{old}^{-1} (R^T Z),\quad
//!   P = Z + P B.$$
//!
//! It pays where the spectrum of M⁻¹K has many small eigenvalues: the near-isostatic
//! networks without angular stiffness (c0 = 0), whose soft rolling mechanisms SGS leaves
//! (state 6 sample 0, h0 0, c0 0: 276 → 177 iterations; the default pack with c0 = 0:
//! 122 → 65). With the deflated SGS of the default network it saves 2 of 31 iterations
//! while each costs 6×6 products per row more, so the automatic choice (`Krylov::Auto`)
//! takes it only with SGS alone (measured with alternating `cempack solve --krylov block`
//! and `--krylov columns` runs: 1.3× the time with deflated SGS, 0.72× with SGS alone).
//!
//! # Passes per iteration
//! 1. Q = K P (the operator), then PᵀQ;
//! 2. R −= Q A with r·r per column;
//! 3. Z = M⁻¹ R (the sweeps and the coarse solve of [`crate::solver::pcg::sgs`]);
//! 4. the translations of Z handled, with RᵀZ;
//! 5. X += P A and P = Z + P B, reading the old P once.
//!
//! Each pass cuts its rows at the operator's row parts, run on the team's threads, the sums
//! added in the parts' order.
//!
//! # Breakdown
//! When the directions lose rank (two columns' residuals nearly parallel, or a column
//! converged far below the others), PᵀQ or RᵀZ becomes singular. Both are solved after
//! scaling to unit diagonal; a Cholesky pivot below [`BREAKDOWN_PIVOT`] ends the block
//! recurrence and the solve continues per column ([`crate::solver::pcg::sgs::solve`]) from the
//! current iterate. Columns already converged at the start stay out of the block.

// Index loops over the 6 strain columns and 6 dofs mirror the formulas.
#![allow(clippy::needless_range_loop)]

use crate::error::Result;
use crate::solver::assembly::Block;
use crate::solver::kernels::Isa;
use crate::solver::kernels::operator::Operator;
use crate::solver::pcg::sgs::{self as pcg_sgs, precondition, start};
use crate::solver::pcg::shared::{
    PcgOutcome, constrain, dots, finish, mean_translation, poll, prepare, relative,
};
use crate::solver::precond::deflation::Deflation;
use crate::solver::precond::sgs::Sgs;
use crate::solver::team::{self, pieces, pieces_mut};
use crate::solver::{SolveOptions, Translations};
use nalgebra::Matrix6;
use std::sync::atomic::AtomicBool;

/// Smallest accepted Cholesky pivot of a 6×6 Gram matrix scaled to unit diagonal (the
/// reciprocal of about its condition number): below it the block directions are taken
/// as having lost rank.
pub const BREAKDOWN_PIVOT: f64 = 1e-14;

/// A 6×6 matrix over the strain columns, row-major: `m[i][j]`.
pub type Gram = [[f64; 6]; 6];

/// Which columns take part in the block recurrence.
type Mask = [bool; 6];

/// `$name(isa, args…)`: the body compiled three times, portable, with AVX2 + FMA (4-wide
/// vectors, fused multiply-adds) and with AVX-512 (8-wide), chosen at run time like
/// [`crate::solver::kernels`].
macro_rules! dispatched {
    ($(#[$doc:meta])* fn $name:ident($($arg:ident: $ty:ty),*) $(-> $ret:ty)? $body:block) => {
        $(#[$doc])*
        fn $name(isa: Isa, $($arg: $ty),*) $(-> $ret)? {
            #[inline(always)]
            fn portable($($arg: $ty),*) $(-> $ret)? $body
            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx2,fma")]
            fn avx2($($arg: $ty),*) $(-> $ret)? {
                portable($($arg),*)
            }
            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx512f,avx512vl,avx512dq,avx2,fma")]
            fn avx512($($arg: $ty),*) $(-> $ret)? {
                portable($($arg),*)
            }
            #[cfg(target_arch = "x86_64")]
            if isa.is_avx512() {
                // SAFETY: `is_avx512` checked the CPU features at run time.
                return unsafe { avx512($($arg),*) };
            }
            #[cfg(target_arch = "x86_64")]
            if isa.is_avx2_fma() {
                // SAFETY: `is_avx2_fma` checked the CPU features at run time.
                return unsafe { avx2($($arg),*) };
            }
            let _ = isa;
            portable($($arg),*)
        }
    };
}

/// u[d, ·] times the 6×6 matrix `m`, for the 6 dofs of one row.
#[inline(always)]
fn times(u: &Block, m: &Gram) -> Block {
    let mut out = [0.0; 36];
    for d in 0..6 {
        for i in 0..6 {
            let ui = u[d * 6 + i];
            for j in 0..6 {
                out[d * 6 + j] += ui * m[i][j];
            }
        }
    }
    out
}

/// The row's share of Uᵀ V added to `m`.
#[inline(always)]
fn add_gram(m: &mut Gram, ug: &Block, vg: &Block) {
    for d in 0..6 {
        for i in 0..6 {
            let ui = ug[d * 6 + i];
            for j in 0..6 {
                m[i][j] += ui * vg[d * 6 + j];
            }
        }
    }
}

dispatched! {
    /// Uᵀ V over the rows and dofs: `m[i][j]` = Σ u_i v_j.
    fn gram(u: &[Block], v: &[Block]) -> Gram {
        let mut m = [[0.0; 6]; 6];
        for (ug, vg) in u.iter().zip(v) {
            add_gram(&mut m, ug, vg);
        }
        m
    }
}

dispatched! {
    /// R −= Q A; returns r·r per column.
    fn step_r(a: &Gram, r: &mut [Block], q: &[Block]) -> [f64; 6] {
        let mut rr = [0.0; 6];
        for (rg, qg) in r.iter_mut().zip(q) {
            let dr = times(qg, a);
            for d in 0..6 {
                for j in 0..6 {
                    let k = d * 6 + j;
                    rg[k] -= dr[k];
                    rr[j] += rg[k] * rg[k];
                }
            }
        }
        rr
    }
}

dispatched! {
    /// X += P A, then P = Z + P B (both from the old P, read once), when `b` is given;
    /// X += P A alone otherwise.
    fn direction(a: &Gram, b: Option<&Gram>, x: &mut [Block], p: &mut [Block], z: &[Block]) {
        for ((xg, pg), zg) in x.iter_mut().zip(p.iter_mut()).zip(z) {
            let dx = times(pg, a);
            for k in 0..36 {
                xg[k] += dx[k];
            }
            if let Some(b) = b {
                let pb = times(pg, b);
                for k in 0..36 {
                    pg[k] = zg[k] + pb[k];
                }
            }
        }
    }
}

dispatched! {
    /// z −= `shift` on the translation entries, the columns outside `mask` zeroed, and
    /// Zᵀ R of the result.
    fn close_gram(shift: &[f64; 18], mask: &Mask, z: &mut [Block], r: &[Block]) -> Gram {
        let mut m = [[0.0; 6]; 6];
        for (zg, rg) in z.iter_mut().zip(r) {
            for k in 0..18 {
                zg[k] -= shift[k];
            }
            for d in 0..6 {
                for q in 0..6 {
                    if !mask[q] {
                        zg[d * 6 + q] = 0.0;
                    }
                }
            }
            add_gram(&mut m, zg, rg);
        }
        m
    }
}

/// The sum of two Gram matrices, `u` first (a fixed order: the same result every run).
fn plus(u: Gram, v: Gram) -> Gram {
    std::array::from_fn(|i| std::array::from_fn(|j| u[i][j] + v[i][j]))
}

/// [`gram`] over the operator's row parts on the team's threads.
fn gram_on(a: &Operator, u: &[Block], v: &[Block]) -> Gram {
    let ends = a.row_ends();
    let items: Vec<_> = pieces(u, ends).into_iter().zip(pieces(v, ends)).collect();
    let gs = team::map(items, |(u, v)| gram(a.isa, u, v));
    gs.into_iter().reduce(plus).expect("one part at least")
}

/// [`step_r`] over the operator's row parts.
fn step_on(a: &Operator, al: &Gram, r: &mut [Block], q: &[Block]) -> [f64; 6] {
    let ends = a.row_ends();
    let items: Vec<_> = pieces_mut(r, ends)
        .into_iter()
        .zip(pieces(q, ends))
        .collect();
    let ss = team::map(items, |(r, q)| step_r(a.isa, al, r, q));
    ss.into_iter()
        .reduce(|s0, s1| std::array::from_fn(|j| s0[j] + s1[j]))
        .expect("one part at least")
}

/// [`direction`] over the operator's row parts.
fn direction_on(
    a: &Operator,
    al: &Gram,
    b: Option<&Gram>,
    x: &mut [Block],
    p: &mut [Block],
    z: &[Block],
) {
    let ends = a.row_ends();
    let items: Vec<_> = (pieces_mut(x, ends).into_iter().zip(pieces_mut(p, ends)))
        .zip(pieces(z, ends))
        .collect();
    team::map(items, |((x, p), z)| direction(a.isa, al, b, x, p, z));
}

/// [`close_gram`] over the operator's row parts, with the translations of z handled as
/// `how` says: projection subtracts the mean z̄ of each translation entry (`zsum`: Σ z,
/// the coarse share P₀ e included); pinning zeroes the first row's.
fn close_on(
    a: &Operator,
    zsum: &[f64; 18],
    how: Translations,
    mask: &Mask,
    z: &mut [Block],
    r: &[Block],
) -> Gram {
    let shift = match how {
        Translations::Project => mean_translation(zsum, z.len()),
        Translations::Pin => {
            constrain(z, how);
            [0.0; 18]
        }
    };
    let ends = a.row_ends();
    let items: Vec<_> = pieces_mut(z, ends)
        .into_iter()
        .zip(pieces(r, ends))
        .collect();
    let gs = team::map(items, |(z, r)| close_gram(a.isa, &shift, mask, z, r));
    gs.into_iter().reduce(plus).expect("one part at least")
}

/// M⁻¹ `rhs` for the symmetric positive definite `m`, on the columns of `mask` (the
/// others 0), after scaling `m` to unit diagonal; `None` when a pivot of the scaled
/// Cholesky factor falls below `BREAKDOWN_PIVOT` (1e-14; or m is not finite).
pub fn solve_scaled(m: &Gram, rhs: &Gram, mask: &Mask) -> Option<Gram> {
    let mut s = [0.0; 6];
    for i in 0..6 {
        if mask[i] {
            let d = m[i][i];
            if !(d.is_finite() && d > 0.0) {
                return None;
            }
            s[i] = 1.0 / d.sqrt();
        }
    }
    let scaled = Matrix6::from_fn(|i, j| match (mask[i], mask[j]) {
        (true, true) => 0.5 * (m[i][j] + m[j][i]) * s[i] * s[j],
        _ if i == j => 1.0,
        _ => 0.0,
    });
    let chol = scaled.cholesky()?;
    let l = chol.l_dirty();
    if (0..6).any(|i| {
        let pivot = l[(i, i)] * l[(i, i)];
        pivot.is_nan() || pivot < BREAKDOWN_PIVOT
    }) {
        return None;
    }
    let b = Matrix6::from_fn(|i, j| {
        if mask[i] && mask[j] {
            rhs[i][j] * s[i]
        } else {
            0.0
        }
    });
    let y = chol.solve(&b);
    Some(std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            if mask[i] && mask[j] {
                y[(i, j)] * s[i]
            } else {
                0.0
            }
        })
    }))
}

/// Solve K X = B for the 6 columns of `b` by block PCG with the SGS preconditioner of `s`
/// (deflated by `defl` when given), starting from `x` (`kx0`: K x for it, when the
/// caller has it); `cancel` is polled between iterations. On a breakdown the remaining
/// iterations run per column. The outcome as [`crate::solver::pcg::solve`].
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
    let how = opts.translations;
    let defl = defl.filter(|_| how == Translations::Project);
    let (bm, bnorm, kx0) = prepare(a, b, load_scale, x, kx0, opts);
    // After a breakdown: the rest per column from the current iterate, the iterations
    // adding up.
    let per_column = |x: &mut [Block], done: usize| {
        let left = SolveOptions {
            max_iter: opts.max_iter.saturating_sub(done),
            ..*opts
        };
        let mut out = pcg_sgs::solve(a, s, defl, b, load_scale, x, None, &left, cancel)?;
        out.iterations += done;
        Ok(out)
    };
    let (mut r, mut z) = start(a, s, defl, &bm, x, kx0, how);
    let mask: Mask = relative(&bnorm, &dots(&r, &r)).map(|e| e > opts.tol);
    // z is already constrained: no shift.
    let mut rz = close_gram(a.isa, &[0.0; 18], &mask, &mut z, &r);
    let mut p = z.clone();
    let mut ap = vec![[0.0; 36]; a.n];
    let mut it = 0;
    let mut done = !mask.iter().any(|&m| m);
    while !done && it < opts.max_iter {
        poll(cancel)?;
        it += 1;
        a.apply(&p, &mut ap);
        let pq = gram_on(a, &p, &ap);
        let Some(alpha) = solve_scaled(&pq, &rz, &mask) else {
            return per_column(x, it - 1);
        };
        let e = relative(&bnorm, &step_on(a, &alpha, &mut r, &ap));
        done = (0..6).all(|q| !mask[q] || e[q] <= opts.tol);
        if done || it == opts.max_iter {
            direction_on(a, &alpha, None, x, &mut p, &z);
            break;
        }
        let (sums, ec) = precondition(a, s, defl, None, &mut r, &mut z);
        if let (Some(d), Some(ec)) = (defl, ec) {
            d.coarse.prolong_add(&ec, &mut z);
        }
        let rz_new = close_on(a, &sums.zsum, how, &mask, &mut z, &r);
        let Some(beta) = solve_scaled(&rz, &rz_new, &mask) else {
            direction_on(a, &alpha, None, x, &mut p, &z);
            return per_column(x, it);
        };
        direction_on(a, &alpha, Some(&beta), x, &mut p, &z);
        rz = rz_new;
    }
    Ok(finish(a, &bm, &bnorm, x, it, opts, s.floppy_modes, &mut ap))
}
