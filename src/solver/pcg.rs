//! Block-Jacobi preconditioned conjugate gradients for the 6 strain right-hand sides at once.
//!
//! The 6 systems K x_m = b_m share one matrix: each iteration does one block sparse
//! product on all 6 vectors (the 6×6 blocks are reused 6 times from cache), while every
//! column keeps its own CG coefficients and stops on its own.
//!
//! # Preconditioner
//! The inverse of each grain's 6×6 diagonal block, taken as a **pseudo-inverse**
//! (eigen-decomposition, eigenvalues below `1e-12 λ_max` dropped). A zero eigenvalue of a
//! diagonal block is a zero-energy motion of that grain alone (K is positive semi-definite, so
//! vᵀK_gg v = 0 implies K v = 0): a 2-bond grain spinning about the line through its two
//! contact points when c0 = 0. Dropping it keeps such modes out of the iterates, and the
//! right-hand sides never excite them (b = −BᵀDa is orthogonal to every null vector).
//!
//! # Global translations
//! Either projected out of every preconditioned residual ([`Translations::Project`]) or
//! removed by pinning the translations of the first kept grain ([`Translations::Pin`]).
//! Neither changes the bond deformations, hence neither changes the stresses.

use super::assembly::{Block, BlockMatrix};
use super::operator::Operator;
use super::{SolveOptions, Translations};
use crate::error::{Error, Result};
use nalgebra::{Matrix6, SymmetricEigen};
use std::sync::atomic::{AtomicBool, Ordering};

/// Relative eigenvalue threshold below which a diagonal-block mode counts as floppy.
pub const FLOPPY_EIG_REL: f64 = 1e-12;

/// Right-hand sides below this fraction of their uncancelled load scale are round-off.
pub const RHS_ROUNDOFF: f64 = 1e-12;

/// Block-Jacobi preconditioner: one 6×6 (pseudo-)inverse per grain.
pub struct BlockJacobi {
    inv: Vec<Block>,
    /// Number of dropped (floppy) single-grain modes.
    pub floppy_modes: usize,
}

impl BlockJacobi {
    /// Pseudo-invert every diagonal block of `a`.
    pub fn new(a: &BlockMatrix) -> BlockJacobi {
        let mut floppy = 0;
        let inv = a
            .diag
            .iter()
            .map(|&p| {
                let m = Matrix6::from_row_slice(&a.val[p]);
                let m = 0.5 * (m + m.transpose());
                let eig = SymmetricEigen::new(m);
                let lmax = eig.eigenvalues.iter().cloned().fold(0.0, f64::max);
                let mut out = [0.0; 36];
                for (k, &lam) in eig.eigenvalues.iter().enumerate() {
                    if lam <= FLOPPY_EIG_REL * lmax || lam <= 0.0 {
                        floppy += 1;
                        continue;
                    }
                    let v = eig.eigenvectors.column(k);
                    for r in 0..6 {
                        for c in 0..6 {
                            out[r * 6 + c] += v[r] * v[c] / lam;
                        }
                    }
                }
                out
            })
            .collect();
        BlockJacobi {
            inv,
            floppy_modes: floppy,
        }
    }

    /// z = M⁺ r for all 6 columns.
    pub fn apply(&self, r: &[Block], z: &mut [Block]) {
        for ((zg, rg), m) in z.iter_mut().zip(r).zip(&self.inv) {
            let mut acc = [0.0; 36];
            for d in 0..6 {
                for e in 0..6 {
                    let s = m[d * 6 + e];
                    for q in 0..6 {
                        acc[d * 6 + q] += s * rg[e * 6 + q];
                    }
                }
            }
            *zg = acc;
        }
    }
}

/// Outcome of one PCG run.
#[derive(Clone, Debug)]
pub struct PcgOutcome {
    pub iterations: usize,
    /// Largest relative residual ‖b − Kx‖/‖b‖ over the 6 columns (recomputed at the end;
    /// ‖b‖ floored at [`RHS_ROUNDOFF`] × load scale / tol).
    pub rel_residual: f64,
    pub converged: bool,
    pub floppy_modes: usize,
}

fn dots(a: &[Block], b: &[Block]) -> [f64; 6] {
    let mut s = [0.0; 6];
    for (x, y) in a.iter().zip(b) {
        for d in 0..6 {
            for q in 0..6 {
                s[q] += x[d * 6 + q] * y[d * 6 + q];
            }
        }
    }
    s
}

/// Remove the handled global translations from `v` (see [`Translations`]).
fn constrain(v: &mut [Block], how: Translations) {
    if v.is_empty() {
        return;
    }
    match how {
        Translations::Project => {
            let mut mean = [0.0; 18];
            for g in v.iter() {
                for (k, m) in mean.iter_mut().enumerate() {
                    *m += g[k];
                }
            }
            let inv_n = 1.0 / v.len() as f64;
            for g in v.iter_mut() {
                for (k, m) in mean.iter().enumerate() {
                    g[k] -= m * inv_n;
                }
            }
        }
        Translations::Pin => {
            for x in v[0][..18].iter_mut() {
                *x = 0.0;
            }
        }
    }
}

/// Solve K X = B for the 6 columns of `b` by PCG with operator `a` and preconditioner `pre`, starting from `x` (warm start;
/// zeros for a cold one). `cancel` is polled between iterations.
#[allow(clippy::needless_range_loop)]
pub fn solve(
    a: &Operator,
    pre: &BlockJacobi,
    b: &[Block],
    load_scale: &[f64; 6],
    x: &mut [Block],
    opts: &SolveOptions,
    cancel: Option<&AtomicBool>,
) -> Result<PcgOutcome> {
    let n = a.n;
    let how = opts.translations;
    // Start from the handled subspace: translations are null modes, so this changes nothing.
    if how == Translations::Pin && n > 0 {
        let t0: Vec<f64> = x[0][..18].to_vec();
        for g in x.iter_mut() {
            for (k, t) in t0.iter().enumerate() {
                g[k] -= t;
            }
        }
    }
    let mut bm = b.to_vec();
    if how == Translations::Pin {
        constrain(&mut bm, how);
    }
    // Reference norm of each column: ‖b‖, floored so that a residual below the round-off
    // level of the right-hand side (RHS_ROUNDOFF × load scale) counts as converged: a load
    // that cancels at every grain, as in an affine lattice, is zero, not noise to chase.
    let mut bnorm = dots(&bm, &bm).map(f64::sqrt);
    for (bn, s) in bnorm.iter_mut().zip(load_scale) {
        *bn = bn.max(RHS_ROUNDOFF * s / opts.tol);
    }
    let mut r = vec![[0.0; 36]; n];
    a.apply(x, &mut r);
    for (rg, bg) in r.iter_mut().zip(&bm) {
        for k in 0..36 {
            rg[k] = bg[k] - rg[k];
        }
    }
    if how == Translations::Pin {
        constrain(&mut r, how);
    }
    let mut z = vec![[0.0; 36]; n];
    pre.apply(&r, &mut z);
    constrain(&mut z, how);
    let mut p = z.clone();
    let mut rz = dots(&r, &z);
    let mut ap = vec![[0.0; 36]; n];
    let rel = |r: &[Block]| -> [f64; 6] {
        let rr = dots(r, r);
        let mut out = [0.0; 6];
        for q in 0..6 {
            out[q] = if bnorm[q] > 0.0 {
                rr[q].sqrt() / bnorm[q]
            } else {
                0.0
            };
        }
        out
    };
    let mut active: [bool; 6] = rel(&r).map(|e| e > opts.tol);
    let mut it = 0;
    while active.iter().any(|&a| a) && it < opts.max_iter {
        if let Some(c) = cancel
            && c.load(Ordering::Relaxed)
        {
            return Err(Error::Cancelled);
        }
        it += 1;
        a.apply(&p, &mut ap);
        if how == Translations::Pin {
            constrain(&mut ap, how);
        }
        let pap = dots(&p, &ap);
        let mut alpha = [0.0; 6];
        for q in 0..6 {
            if active[q] && pap[q] > 0.0 {
                alpha[q] = rz[q] / pap[q];
            } else {
                active[q] = false;
            }
        }
        for g in 0..n {
            for d in 0..6 {
                for q in 0..6 {
                    let k = d * 6 + q;
                    x[g][k] += alpha[q] * p[g][k];
                    r[g][k] -= alpha[q] * ap[g][k];
                }
            }
        }
        let e = rel(&r);
        for q in 0..6 {
            if e[q] <= opts.tol {
                active[q] = false;
            }
        }
        pre.apply(&r, &mut z);
        constrain(&mut z, how);
        let rz_new = dots(&r, &z);
        let mut beta = [0.0; 6];
        for q in 0..6 {
            if active[q] && rz[q] != 0.0 {
                beta[q] = rz_new[q] / rz[q];
            }
        }
        for (pg, zg) in p.iter_mut().zip(&z) {
            for d in 0..6 {
                for q in 0..6 {
                    let k = d * 6 + q;
                    pg[k] = zg[k] + beta[q] * pg[k];
                }
            }
        }
        rz = rz_new;
    }
    // True residual of the final iterate.
    a.apply(x, &mut r);
    for (rg, bg) in r.iter_mut().zip(&bm) {
        for k in 0..36 {
            rg[k] = bg[k] - rg[k];
        }
    }
    if how == Translations::Pin {
        constrain(&mut r, how);
    }
    let e = rel(&r);
    let worst = e.iter().cloned().fold(0.0, f64::max);
    Ok(PcgOutcome {
        iterations: it,
        rel_residual: worst,
        converged: it < opts.max_iter || worst <= opts.tol,
        floppy_modes: pre.floppy_modes,
    })
}
