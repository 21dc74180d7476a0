//! Block-Jacobi preconditioner: the (pseudo-)inverse of each grain's 6×6 diagonal block.
//!
//! A zero eigenvalue of a diagonal block is a zero-energy motion of that grain alone (K is
//! positive semi-definite, so vᵀK_gg v = 0 implies K v = 0): a 2-bond grain spinning about
//! the line through its two contact points when c0 = 0. The pseudo-inverse drops it, which
//! keeps such modes out of the iterates; the right-hand sides never excite them
//! (b = −BᵀDa is orthogonal to every null vector).
//!
//! # Set-up cost
//! The pseudo-inverse is defined by an eigen-decomposition, eigenvalues below
//! [`FLOPPY_EIG_REL`] λ_max dropped. Most blocks are far from singular, and for those a
//! Cholesky factorisation gives the same inverse (nothing would be dropped) at a tenth of
//! the cost. The test: every Cholesky pivot d_k ≥ [`CHOLESKY_PIVOT_REL`] · tr(K_gg). Since
//! λ_min ≥ det/λ_max⁵ = Π d_k / λ_max⁵ ≥ (CHOLESKY_PIVOT_REL)⁶ λ_max (as d_k ≥ that
//! fraction of tr ≥ λ_max), such a block has λ_min ≥ 1e-12 λ_max. Other blocks take the
//! eigen path.

// Index loops over the 6 strain columns and 6 dofs mirror the formulas.
#![allow(clippy::needless_range_loop)]

pub(crate) mod couplings;
pub(crate) mod deflation;
pub(crate) mod sgs;
pub(crate) mod split;

use crate::solver::assembly::{Block, BlockMatrix};
use nalgebra::{Matrix6, SymmetricEigen};

/// Relative eigenvalue threshold below which a diagonal-block mode counts as floppy.
pub const FLOPPY_EIG_REL: f64 = 1e-12;

/// Smallest Cholesky pivot, relative to the block's trace, accepted without an
/// eigen-decomposition (see the module docs: 1e-2 ⇒ λ_min ≥ 1e-12 λ_max).
pub const CHOLESKY_PIVOT_REL: f64 = 1e-2;

/// Block-Jacobi preconditioner: one 6×6 (pseudo-)inverse per grain.
#[derive(Clone, Debug)]
pub struct BlockJacobi {
    pub inv: Vec<Block>,
    /// Number of dropped (floppy) single-grain modes.
    pub floppy_modes: usize,
    /// Blocks that needed the eigen-decomposition.
    pub eigen_blocks: usize,
    /// The largest tr(K_gg) · tr(K_gg⁺) over the blocks: at least the largest condition
    /// number λ_max/λ_min (kept modes) of a block and at most 36 times it, dimensionless.
    pub condition: f64,
}

impl BlockJacobi {
    /// Pseudo-invert every diagonal block of the assembled matrix `a`.
    pub fn new(a: &BlockMatrix) -> BlockJacobi {
        BlockJacobi::inverting(a.diag.iter().map(|&p| a.val[p]).collect())
    }

    /// Pseudo-invert the given diagonal blocks.
    pub fn from_blocks(blocks: &[Block]) -> BlockJacobi {
        BlockJacobi::inverting(blocks.to_vec())
    }

    /// Pseudo-invert the diagonal blocks in place: the inverses take over the blocks'
    /// storage, so the set-up allocates (and the first touch zeroes) no second vector.
    pub fn inverting(mut blocks: Vec<Block>) -> BlockJacobi {
        let mut floppy = 0;
        let mut eigen_blocks = 0;
        let mut condition: f64 = 0.0;
        for m in blocks.iter_mut() {
            let i = cholesky_inverse(m).unwrap_or_else(|| {
                eigen_blocks += 1;
                let (i, f) = pseudo_inverse(m);
                floppy += f;
                i
            });
            condition = condition.max(trace(m) * trace(&i));
            *m = i;
        }
        BlockJacobi {
            inv: blocks,
            floppy_modes: floppy,
            eigen_blocks,
            condition,
        }
    }

    /// z = M⁺ r for all 6 columns.
    pub fn apply(&self, r: &[Block], z: &mut [Block]) {
        for ((zg, rg), m) in z.iter_mut().zip(r).zip(&self.inv) {
            *zg = apply_block(m, rg);
        }
    }
}

/// m · r for one grain (6×6 times 6 columns).
#[inline(always)]
pub fn apply_block(m: &Block, rg: &Block) -> Block {
    let mut acc = [0.0; 36];
    for d in 0..6 {
        for e in 0..6 {
            let s = m[d * 6 + e];
            for q in 0..6 {
                acc[d * 6 + q] += s * rg[e * 6 + q];
            }
        }
    }
    acc
}

/// The trace of a 6×6 block.
fn trace(m: &Block) -> f64 {
    (0..6).map(|k| m[k * 7]).sum()
}

/// Inverse through Cholesky, or `None` when a pivot is below the acceptance threshold.
fn cholesky_inverse(m: &Block) -> Option<Block> {
    let tr = trace(m);
    if !(tr > 0.0 && tr.is_finite()) {
        return None;
    }
    let floor = CHOLESKY_PIVOT_REL * tr;
    // L Lᵀ = sym(m), lower triangle.
    let mut l = [[0.0f64; 6]; 6];
    for c in 0..6 {
        let mut d = 0.5 * (m[c * 6 + c] + m[c * 6 + c]);
        for k in 0..c {
            d -= l[c][k] * l[c][k];
        }
        if d.is_nan() || d < floor {
            return None;
        }
        let dc = d.sqrt();
        l[c][c] = dc;
        for r in c + 1..6 {
            let mut v = 0.5 * (m[r * 6 + c] + m[c * 6 + r]);
            for k in 0..c {
                v -= l[r][k] * l[c][k];
            }
            l[r][c] = v / dc;
        }
    }
    // L⁻¹ (lower), then M⁻¹ = L⁻ᵀ L⁻¹.
    let mut li = [[0.0f64; 6]; 6];
    for c in 0..6 {
        li[c][c] = 1.0 / l[c][c];
        for r in c + 1..6 {
            let mut v = 0.0;
            for k in c..r {
                v -= l[r][k] * li[k][c];
            }
            li[r][c] = v / l[r][r];
        }
    }
    let mut out = [0.0; 36];
    for r in 0..6 {
        for c in 0..6 {
            out[r * 6 + c] = (r.max(c)..6).map(|k| li[k][r] * li[k][c]).sum();
        }
    }
    Some(out)
}

/// Eigen pseudo-inverse and the number of dropped modes.
fn pseudo_inverse(m: &Block) -> (Block, usize) {
    let m = Matrix6::from_row_slice(m);
    let m = 0.5 * (m + m.transpose());
    let eig = SymmetricEigen::new(m);
    let lmax = eig.eigenvalues.iter().cloned().fold(0.0, f64::max);
    let mut out = [0.0; 36];
    let mut floppy = 0;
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
    (out, floppy)
}
