//! The vector passes of one PCG iteration ([`crate::solver::pcg`]), on one row range, compiled
//! three times (portable, AVX2 + FMA and AVX-512, chosen at run time like
//! [`crate::solver::kernels`]).
//!
//! Pass 2: x += α p, r −= α a, z = D⁺ r and the sums r·r, r·z, Σ z, Σ r; with the two-level
//! preconditioner also the restriction rc += P_gᵀ r_g ([`crate::solver::coarse`]).
//! Pass 3: p = (z + P y − shift) + β p (the prolongation P y of the coarse solution fused
//! in, when there is one).

// Index loops over the 6 strain columns and 6 dofs mirror the formulas.
#![allow(clippy::needless_range_loop)]

use crate::solver::assembly::Block;
use crate::solver::coarse::{Rows, prolong_row_add, restrict_row};
use crate::solver::kernels::Isa;
use crate::solver::precond::apply_block;

/// Sums of one row range in pass 2.
#[derive(Clone, Copy, Default)]
pub struct Sums {
    pub rr: [f64; 6],
    pub rz: [f64; 6],
    /// Σ z and Σ r over the translation entries (dof 0..3 × 6 columns).
    pub zsum: [f64; 18],
    pub rsum: [f64; 18],
}

impl Sums {
    /// Add one row's share of r·z, Σ z and Σ r.
    #[inline(always)]
    pub fn add_row(&mut self, rg: &Block, zg: &Block) {
        for d in 0..6 {
            for q in 0..6 {
                self.rz[q] += rg[d * 6 + q] * zg[d * 6 + q];
            }
        }
        for k in 0..18 {
            self.zsum[k] += zg[k];
            self.rsum[k] += rg[k];
        }
    }

    pub fn plus(mut self, o: Sums) -> Sums {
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

/// The vectors of pass 2 on one row range (`inv`: the block-Jacobi inverses of the rows).
pub struct Update<'a> {
    pub x: &'a mut [Block],
    pub r: &'a mut [Block],
    pub z: &'a mut [Block],
    pub p: &'a [Block],
    pub ap: &'a [Block],
    pub inv: &'a [Block],
    /// The rows' aggregates and the coarse right-hand side they add to.
    pub coarse: Option<(Rows<'a>, &'a mut [Block])>,
}

#[inline(always)]
fn update_impl(alpha: &[f64; 6], u: Update<'_>) -> Sums {
    let mut s = Sums::default();
    let Update {
        x,
        r,
        z,
        p,
        ap,
        inv,
        mut coarse,
    } = u;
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
        s.add_row(rg, &zg);
        if let Some((rows, rc)) = coarse.as_mut() {
            restrict_row(&mut rc[rows.agg[g] as usize], &rows.offset[g], rg);
        }
        z[g] = zg;
    }
    s
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn update_avx2(alpha: &[f64; 6], u: Update<'_>) -> Sums {
    update_impl(alpha, u)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512vl,avx512dq,avx2,fma")]
fn update_avx512(alpha: &[f64; 6], u: Update<'_>) -> Sums {
    update_impl(alpha, u)
}

/// Pass 2 with the instruction set `isa`.
pub fn update(isa: Isa, alpha: &[f64; 6], u: Update<'_>) -> Sums {
    #[cfg(target_arch = "x86_64")]
    if isa.is_avx512() {
        // SAFETY: `is_avx512` checked the CPU features at run time.
        return unsafe { update_avx512(alpha, u) };
    }
    #[cfg(target_arch = "x86_64")]
    if isa.is_avx2_fma() {
        // SAFETY: `is_avx2_fma` checked the CPU features at run time.
        return unsafe { update_avx2(alpha, u) };
    }
    let _ = isa;
    update_impl(alpha, u)
}

/// The rows' aggregates and the coarse solution to prolong in pass 3.
pub type Prolong<'a> = Option<(Rows<'a>, &'a [Block])>;

/// The iteration's step lengths α and the iterate x, for x += α p in pass 3 (before p is
/// overwritten), when the earlier passes did not take the step.
pub type XStep<'a> = Option<(&'a [f64; 6], &'a mut [Block])>;

#[inline(always)]
fn direction_impl(
    beta: &[f64; 6],
    shift: &[f64; 18],
    p: &mut [Block],
    z: &[Block],
    coarse: Prolong<'_>,
    mut xs: XStep<'_>,
) {
    for (g, (pg, zg)) in p.iter_mut().zip(z).enumerate() {
        if let Some((alpha, x)) = xs.as_mut() {
            let xg = &mut x[g];
            for d in 0..6 {
                for q in 0..6 {
                    xg[d * 6 + q] += alpha[q] * pg[d * 6 + q];
                }
            }
        }
        let mut zg = *zg;
        if let Some((rows, y)) = coarse {
            prolong_row_add(&mut zg, &rows.offset[g], &y[rows.agg[g] as usize]);
        }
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
fn direction_avx2(
    beta: &[f64; 6],
    shift: &[f64; 18],
    p: &mut [Block],
    z: &[Block],
    coarse: Prolong<'_>,
    xs: XStep<'_>,
) {
    direction_impl(beta, shift, p, z, coarse, xs)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512vl,avx512dq,avx2,fma")]
fn direction_avx512(
    beta: &[f64; 6],
    shift: &[f64; 18],
    p: &mut [Block],
    z: &[Block],
    coarse: Prolong<'_>,
    xs: XStep<'_>,
) {
    direction_impl(beta, shift, p, z, coarse, xs)
}

/// Pass 3 with the instruction set `isa`: x += α p first when `xs` is given.
pub fn direction(
    isa: Isa,
    beta: &[f64; 6],
    shift: &[f64; 18],
    p: &mut [Block],
    z: &[Block],
    coarse: Prolong<'_>,
    xs: XStep<'_>,
) {
    #[cfg(target_arch = "x86_64")]
    if isa.is_avx512() {
        // SAFETY: `is_avx512` checked the CPU features at run time.
        return unsafe { direction_avx512(beta, shift, p, z, coarse, xs) };
    }
    #[cfg(target_arch = "x86_64")]
    if isa.is_avx2_fma() {
        // SAFETY: `is_avx2_fma` checked the CPU features at run time.
        return unsafe { direction_avx2(beta, shift, p, z, coarse, xs) };
    }
    let _ = isa;
    direction_impl(beta, shift, p, z, coarse, xs)
}
