//! Block symmetric Gauss–Seidel (SGS) preconditioner, matrix-free.
//!
//! With K = L + D + Lᵀ split into the strictly lower block triangle L (rows in the
//! breadth-first order of [`super::assembly`]), the 6×6 diagonal blocks D and the upper
//! triangle, one SGS application is a forward and a backward sweep over the grains:
//!
//! $$w_g = D_g^{+}\Big(r_g - \sum_{h<g} K_{gh} w_h\Big),\qquad
//!   z_g = w_g - D_g^{+} \sum_{h>g} K_{gh} z_h \quad (g = n-1, \dots, 0),$$
//!
//! i.e. z = (D + Lᵀ)⁻¹ D (D + L)⁻¹ r, symmetric and positive definite on the range of K
//! (D⁺: the block pseudo-inverses of [`super::precond`]; a floppy single-grain mode v of
//! D_g has K v = 0, so no K_gh couples to it). The couplings K_gh come straight from the
//! bond data ([`super::kernel::add_coupling_ji`], one end moving): each sweep visits every
//! bond once and writes one end, so an application costs about one matrix-free product
//! K x plus two block-Jacobi applications. On the default pack it needs 48 iterations
//! against block-Jacobi's 113 (c0 = 1), 121 against 263 (c0 = 0) and 345 against 728
//! (near-isostatic, c0 = 0): measured with benches/solver.rs `-- --precond`.
//!
//! A bond from a grain to its own periodic image (tiny cells only) is in neither
//! triangle; its cross terms are then missing from D, which only makes D an SPD
//! approximation of the diagonal block (the preconditioner stays symmetric positive
//! definite).
//!
//! The sweeps are sequential in the row order; they run on one thread also when the
//! operator uses two (the result then does not depend on the thread count).

// Index loops over the 6 strain columns and 6 dofs mirror the formulas.
#![allow(clippy::needless_range_loop)]

use super::assembly::Block;
use super::coarse::{Rows, restrict_row};
use super::deflation::Deflation;
use super::kernel::{BondOp, Isa, add_coupling_ij, add_coupling_ji};
use super::operator::Operator;
use super::passes::Sums;
use super::precond::apply_block;

/// The couplings of the two sweeps.
#[derive(Clone, Debug)]
pub struct Sgs {
    /// Bonds with i < j sorted by (j, i): row g's lower couplings are
    /// `lower[lower_ptr[g]..lower_ptr[g + 1]]`.
    lower: Vec<BondOp>,
    lower_ptr: Vec<usize>,
    /// Bonds with i < j sorted by (i, j): row g's upper couplings.
    upper: Vec<BondOp>,
    upper_ptr: Vec<usize>,
}

fn by_row(n: usize, bonds: Vec<BondOp>, row: impl Fn(&BondOp) -> u32) -> (Vec<BondOp>, Vec<usize>) {
    let mut ptr = vec![0usize; n + 1];
    for b in &bonds {
        ptr[row(b) as usize + 1] += 1;
    }
    for g in 0..n {
        ptr[g + 1] += ptr[g];
    }
    let mut next = ptr.clone();
    let mut out = bonds.clone();
    for b in bonds {
        let k = &mut next[row(&b) as usize];
        out[*k] = b;
        *k += 1;
    }
    (out, ptr)
}

impl Sgs {
    /// The sweep couplings of operator `a` (its bonds are sorted by (i, j), i ≤ j).
    pub fn new(a: &Operator) -> Sgs {
        let off: Vec<BondOp> = a.bonds.iter().filter(|b| b.i < b.j).copied().collect();
        // A counting sort by row keeps the (i, j) order inside each row.
        let (lower, lower_ptr) = by_row(a.n, off.clone(), |b| b.j);
        let (upper, upper_ptr) = by_row(a.n, off, |b| b.i);
        Sgs {
            lower,
            lower_ptr,
            upper,
            upper_ptr,
        }
    }

    /// z = SGS(r) with the block inverses `inv` (no fused updates; for tests and the start).
    pub fn apply(&self, isa: Isa, inv: &[Block], r: &[Block], z: &mut [Block]) {
        let mut r = r.to_vec();
        let fw = Forward {
            step: None,
            r: &mut r,
            inv,
            coarse: None,
        };
        forward(isa, self, fw, z);
        backward(isa, self, &r, inv, None, z);
    }
}

/// x += α p, r −= α a, fused into the forward sweep, which then zeroes a (for the next
/// [`Operator::add_energy`]).
pub struct Step<'a> {
    pub alpha: &'a [f64; 6],
    pub x: &'a mut [Block],
    pub p: &'a [Block],
    pub ap: &'a mut [Block],
}

/// The forward sweep's inputs: the residual (updated by `step` first when given) and the
/// rows' aggregates with the coarse vector collecting P₀ᵀ r ([`super::coarse::restrict_row`]).
pub struct Forward<'a> {
    pub step: Option<Step<'a>>,
    pub r: &'a mut [Block],
    pub inv: &'a [Block],
    pub coarse: Option<(Rows<'a>, &'a mut [Block])>,
}

#[inline(always)]
fn forward_impl<const F: bool>(s: &Sgs, f: Forward<'_>, w: &mut [Block]) -> [f64; 6] {
    let Forward {
        mut step,
        r,
        inv,
        mut coarse,
    } = f;
    let mut rr = [0.0; 6];
    for g in 0..r.len() {
        // r·r from the values just updated (not reloaded after the stores).
        if let Some(st) = step.as_mut() {
            let (xg, rg, pg, ag) = (&mut st.x[g], &mut r[g], &st.p[g], &mut st.ap[g]);
            for d in 0..6 {
                for q in 0..6 {
                    let k = d * 6 + q;
                    xg[k] += st.alpha[q] * pg[k];
                    let v = rg[k] - st.alpha[q] * ag[k];
                    rg[k] = v;
                    rr[q] += v * v;
                }
            }
            *ag = [0.0; 36];
        } else {
            let rg = &r[g];
            for d in 0..6 {
                for q in 0..6 {
                    rr[q] += rg[d * 6 + q] * rg[d * 6 + q];
                }
            }
        }
        let rg = &r[g];
        if let Some((rows, rc)) = coarse.as_mut() {
            restrict_row(&mut rc[rows.agg[g] as usize], &rows.offset[g], rg);
        }
        let mut acc = [0.0; 36];
        for b in &s.lower[s.lower_ptr[g]..s.lower_ptr[g + 1]] {
            add_coupling_ji::<F>(b, &w[b.i as usize], &mut acc);
        }
        for k in 0..36 {
            acc[k] = rg[k] - acc[k];
        }
        w[g] = apply_block(&inv[g], &acc);
    }
    rr
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn forward_avx2(s: &Sgs, f: Forward<'_>, w: &mut [Block]) -> [f64; 6] {
    forward_impl::<true>(s, f, w)
}

/// The forward sweep w = (D + L)⁻¹ r (after the fused step), returning r·r per column.
pub fn forward(isa: Isa, s: &Sgs, f: Forward<'_>, w: &mut [Block]) -> [f64; 6] {
    #[cfg(target_arch = "x86_64")]
    if isa.is_avx2_fma() {
        // SAFETY: `is_avx2_fma` checked the CPU features at run time.
        return unsafe { forward_avx2(s, f, w) };
    }
    let _ = isa;
    forward_impl::<false>(s, f, w)
}

/// Deflation term of the backward sweep: vy += P₀ᵀ K z ([`Deflation::add_row`]).
pub type Defl<'a> = Option<(&'a Deflation, &'a mut [Block])>;

#[inline(always)]
fn backward_impl<const F: bool>(
    s: &Sgs,
    r: &[Block],
    inv: &[Block],
    mut defl: Defl<'_>,
    z: &mut [Block],
) -> Sums {
    let mut sums = Sums::default();
    for g in (0..z.len()).rev() {
        let mut acc = [0.0; 36];
        for b in &s.upper[s.upper_ptr[g]..s.upper_ptr[g + 1]] {
            add_coupling_ij::<F>(b, &z[b.j as usize], &mut acc);
        }
        let c = apply_block(&inv[g], &acc);
        let zg = &mut z[g];
        for k in 0..36 {
            zg[k] -= c[k];
        }
        sums.add_row(&r[g], &z[g]);
        if let Some((d, vy)) = defl.as_mut() {
            d.add_row::<F>(g, z, vy);
        }
    }
    sums
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn backward_avx2(s: &Sgs, r: &[Block], inv: &[Block], defl: Defl<'_>, z: &mut [Block]) -> Sums {
    backward_impl::<true>(s, r, inv, defl, z)
}

/// The backward sweep z = (D + Lᵀ)⁻¹ D w in place (`z` holds w on entry), with the sums
/// r·z, Σ z, Σ r (rr left 0) and, when deflating, vy += P₀ᵀ K z.
pub fn backward(
    isa: Isa,
    s: &Sgs,
    r: &[Block],
    inv: &[Block],
    defl: Defl<'_>,
    z: &mut [Block],
) -> Sums {
    #[cfg(target_arch = "x86_64")]
    if isa.is_avx2_fma() {
        // SAFETY: `is_avx2_fma` checked the CPU features at run time.
        return unsafe { backward_avx2(s, r, inv, defl, z) };
    }
    let _ = isa;
    backward_impl::<false>(s, r, inv, defl, z)
}
