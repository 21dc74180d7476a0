//! Preconditioned conjugate gradients for the 6 strain right-hand sides at once.
//!
//! The 6 systems K x_m = b_m share one matrix: each iteration does one matrix-free product
//! on all 6 vectors ([`Operator`]), while every column keeps its own CG coefficients and
//! stops on its own. The preconditioner is block-Jacobi ([`super::precond`]).
//!
//! # Passes per iteration
//! 1. a = K p, with pᵀ K p accumulated inside the bond kernel (no separate dot product);
//! 2. one pass over the grains: x += α p, r −= α a, z = M⁺ r, and the sums r·r, r·z, Σ z
//!    and Σ r (for the projection of the translations);
//! 3. p = (z − z̄) + β p.
//!
//! Passes 2 and 3 use the operator's row split ([`Operator::cuts`]), so with two threads
//! every sum is formed the same way each run (partial sums in a fixed order).
//!
//! # Global translations
//! Either projected out of every preconditioned residual ([`Translations::Project`]:
//! z − z̄, with r·(z − z̄) = r·z − z̄·Σr) or removed by pinning the translations of the
//! first row ([`Translations::Pin`]). Neither changes the bond deformations, hence neither
//! changes the stresses.

// Index loops over the 6 strain columns and 6 dofs mirror the formulas.
#![allow(clippy::needless_range_loop)]

use super::assembly::Block;
use super::kernel::Isa;
use super::operator::Operator;
use super::precond::apply_block;
use super::{SolveOptions, Translations};
use crate::error::{Error, Result};
use std::sync::atomic::{AtomicBool, Ordering};

pub use super::precond::{BlockJacobi, FLOPPY_EIG_REL};

/// Right-hand sides below this fraction of their uncancelled load scale are round-off.
pub const RHS_ROUNDOFF: f64 = 1e-12;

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

/// Sums of one row range in pass 2.
#[derive(Clone, Copy, Default)]
struct Sums {
    rr: [f64; 6],
    rz: [f64; 6],
    /// Σ z and Σ r over the translation entries (dof 0..3 × 6 columns).
    zsum: [f64; 18],
    rsum: [f64; 18],
}

impl Sums {
    fn add(mut self, o: Sums) -> Sums {
        for q in 0..6 {
            self.rr[q] += o.rr[q];
            self.rz[q] += o.rz[q];
        }
        for k in 0..18 {
            self.zsum[k] += o.zsum[k];
            self.rsum[k] += o.rsum[k];
        }
        self
    }
}

/// Pass 2 on one row range.
#[inline(always)]
fn update_rows_impl(
    alpha: &[f64; 6],
    x: &mut [Block],
    r: &mut [Block],
    z: &mut [Block],
    p: &[Block],
    ap: &[Block],
    inv: &[Block],
) -> Sums {
    let mut s = Sums::default();
    let n = x
        .len()
        .min(r.len())
        .min(z.len())
        .min(p.len())
        .min(ap.len())
        .min(inv.len());
    for g in 0..n {
        let (xg, rg, pg, ag) = (&mut x[g], &mut r[g], &p[g], &ap[g]);
        for d in 0..6 {
            for q in 0..6 {
                let k = d * 6 + q;
                xg[k] += alpha[q] * pg[k];
                rg[k] -= alpha[q] * ag[k];
                s.rr[q] += rg[k] * rg[k];
            }
        }
        let zg = apply_block(&inv[g], rg);
        for d in 0..6 {
            for q in 0..6 {
                s.rz[q] += rg[d * 6 + q] * zg[d * 6 + q];
            }
        }
        for k in 0..18 {
            s.zsum[k] += zg[k];
            s.rsum[k] += rg[k];
        }
        z[g] = zg;
    }
    s
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn update_rows_avx2(
    alpha: &[f64; 6],
    x: &mut [Block],
    r: &mut [Block],
    z: &mut [Block],
    p: &[Block],
    ap: &[Block],
    inv: &[Block],
) -> Sums {
    update_rows_impl(alpha, x, r, z, p, ap, inv)
}

/// Pass 2 with the instruction set `isa`.
#[allow(clippy::too_many_arguments)]
fn update_rows(
    isa: Isa,
    alpha: &[f64; 6],
    x: &mut [Block],
    r: &mut [Block],
    z: &mut [Block],
    p: &[Block],
    ap: &[Block],
    inv: &[Block],
) -> Sums {
    #[cfg(target_arch = "x86_64")]
    if isa.is_avx2_fma() {
        // SAFETY: `is_avx2_fma` checked the CPU features at run time.
        return unsafe { update_rows_avx2(alpha, x, r, z, p, ap, inv) };
    }
    let _ = isa;
    update_rows_impl(alpha, x, r, z, p, ap, inv)
}

/// Pass 3 on one row range: p = (z − shift) + β p.
#[inline(always)]
fn direction_rows_impl(beta: &[f64; 6], shift: &[f64; 18], p: &mut [Block], z: &[Block]) {
    for (pg, zg) in p.iter_mut().zip(z) {
        for d in 0..3 {
            for q in 0..6 {
                let k = d * 6 + q;
                pg[k] = (zg[k] - shift[k]) + beta[q] * pg[k];
            }
        }
        for d in 3..6 {
            for q in 0..6 {
                let k = d * 6 + q;
                pg[k] = zg[k] + beta[q] * pg[k];
            }
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn direction_rows_avx2(beta: &[f64; 6], shift: &[f64; 18], p: &mut [Block], z: &[Block]) {
    direction_rows_impl(beta, shift, p, z)
}

/// Pass 3 with the instruction set `isa`.
fn direction_rows(isa: Isa, beta: &[f64; 6], shift: &[f64; 18], p: &mut [Block], z: &[Block]) {
    #[cfg(target_arch = "x86_64")]
    if isa.is_avx2_fma() {
        // SAFETY: `is_avx2_fma` checked the CPU features at run time.
        return unsafe { direction_rows_avx2(beta, shift, p, z) };
    }
    let _ = isa;
    direction_rows_impl(beta, shift, p, z)
}

fn dots(a: &[Block], b: &[Block]) -> [f64; 6] {
    let mut s = [0.0; 6];
    for (x, y) in a.iter().zip(b) {
        for k in 0..36 {
            s[k % 6] += x[k] * y[k];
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

/// b − K x, constrained.
fn residual(a: &Operator, b: &[Block], x: &[Block], how: Translations) -> Vec<Block> {
    let mut r = vec![[0.0; 36]; a.n];
    a.apply(x, &mut r);
    for (rg, bg) in r.iter_mut().zip(b) {
        for k in 0..36 {
            rg[k] = bg[k] - rg[k];
        }
    }
    if how == Translations::Pin {
        constrain(&mut r, how);
    }
    r
}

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
    let rel = |rr: &[f64; 6]| -> [f64; 6] {
        std::array::from_fn(|q| {
            if bnorm[q] > 0.0 {
                rr[q].sqrt() / bnorm[q]
            } else {
                0.0
            }
        })
    };
    let mut r = residual(a, &bm, x, how);
    let mut z = vec![[0.0; 36]; n];
    pre.apply(&r, &mut z);
    constrain(&mut z, how);
    let mut p = z.clone();
    let mut rz = dots(&r, &z);
    let mut ap = vec![[0.0; 36]; n];
    let mut active: [bool; 6] = rel(&dots(&r, &r)).map(|e| e > opts.tol);
    let cuts = a.cuts();
    let mut it = 0;
    while active.iter().any(|&a| a) && it < opts.max_iter {
        if let Some(c) = cancel
            && c.load(Ordering::Relaxed)
        {
            return Err(Error::Cancelled);
        }
        it += 1;
        // Pass 1. Pinning: p vanishes on the pinned entries, so pᵀ a is unchanged.
        let pap = a.apply_energy(&p, &mut ap);
        if how == Translations::Pin {
            constrain(&mut ap, how);
        }
        let mut alpha = [0.0; 6];
        for q in 0..6 {
            if active[q] && pap[q] > 0.0 {
                alpha[q] = rz[q] / pap[q];
            } else {
                active[q] = false;
            }
        }
        // Pass 2.
        let mut s = if cuts.len() == 2 {
            let m = cuts[1].0;
            let (x0, x1) = x.split_at_mut(m);
            let (r0, r1) = r.split_at_mut(m);
            let (z0, z1) = z.split_at_mut(m);
            let (s0, s1) = rayon::join(
                || update_rows(a.isa, &alpha, x0, r0, z0, &p[..m], &ap[..m], &pre.inv[..m]),
                || update_rows(a.isa, &alpha, x1, r1, z1, &p[m..], &ap[m..], &pre.inv[m..]),
            );
            s0.add(s1)
        } else {
            update_rows(a.isa, &alpha, x, &mut r, &mut z, &p, &ap, &pre.inv)
        };
        let mut shift = [0.0; 18];
        match how {
            Translations::Project => {
                let inv_n = 1.0 / n as f64;
                for k in 0..18 {
                    shift[k] = s.zsum[k] * inv_n;
                    s.rz[k % 6] -= shift[k] * s.rsum[k];
                }
            }
            Translations::Pin => {
                // z₀ := 0 on the translations: remove its share of r·z.
                for k in 0..18 {
                    s.rz[k % 6] -= r[0][k] * z[0][k];
                    z[0][k] = 0.0;
                }
            }
        }
        let e = rel(&s.rr);
        for q in 0..6 {
            if e[q] <= opts.tol {
                active[q] = false;
            }
        }
        let mut beta = [0.0; 6];
        for q in 0..6 {
            if active[q] && rz[q] != 0.0 {
                beta[q] = s.rz[q] / rz[q];
            }
        }
        // Pass 3.
        if cuts.len() == 2 {
            let m = cuts[1].0;
            let (p0, p1) = p.split_at_mut(m);
            rayon::join(
                || direction_rows(a.isa, &beta, &shift, p0, &z[..m]),
                || direction_rows(a.isa, &beta, &shift, p1, &z[m..]),
            );
        } else {
            direction_rows(a.isa, &beta, &shift, &mut p, &z);
        }
        rz = s.rz;
    }
    // True residual of the final iterate.
    let r = residual(a, &bm, x, how);
    let worst = rel(&dots(&r, &r)).iter().cloned().fold(0.0, f64::max);
    Ok(PcgOutcome {
        iterations: it,
        rel_residual: worst,
        converged: it < opts.max_iter || worst <= opts.tol,
        floppy_modes: pre.floppy_modes,
    })
}
