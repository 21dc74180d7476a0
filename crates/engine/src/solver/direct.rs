//! Direct sparse Cholesky path (faer) for validation and small networks.
//!
//! K is only positive semi-definite: the 3 global translations are always free, and with
//! c0 = 0 so are 2-bond grains spinning about the line through their contacts. Here the
//! translations of the first kept grain are pinned (their rows and columns replaced by the
//! identity, right-hand side 0) and a relative Tikhonov shift `s · mean(diag K)` is added to
//! every diagonal entry so that the factorisation exists. The shift changes the response of
//! modes with stiffness below about `s` only; [`super::SolveOptions::shift`] sets it and the
//! tests show K and G do not depend on it.

use crate::error::{Error, Result};
use crate::solver::assembly::{Block, BlockMatrix};
use faer::Mat;
use faer::Side;
use faer::linalg::solvers::Solve;
use faer::sparse::{SparseColMat, Triplet};

/// Default relative shift of the direct path (see the module docs).
pub const DEFAULT_SHIFT: f64 = 1e-11;

/// Solve K X = B (6 columns) by sparse Cholesky (faer's default fill-reducing ordering).
pub fn solve(a: &BlockMatrix, b: &[Block], shift: f64) -> Result<Vec<Block>> {
    let n = a.n;
    let dim = 6 * n;
    if n == 0 {
        return Ok(Vec::new());
    }
    let mean_diag: f64 = a
        .diag
        .iter()
        .map(|&p| (0..6).map(|d| a.val[p][d * 7]).sum::<f64>())
        .sum::<f64>()
        / dim as f64;
    let s = shift * mean_diag.max(f64::MIN_POSITIVE);
    let pinned = |k: usize| k < 3;
    let mut trip = Vec::with_capacity(a.val.len() * 21);
    for r in 0..n {
        for p in a.row_ptr[r]..a.row_ptr[r + 1] {
            let c = a.col[p] as usize;
            if c > r {
                continue;
            }
            let blk = &a.val[p];
            for d in 0..6 {
                for e in 0..6 {
                    let (gi, gj) = (6 * r + d, 6 * c + e);
                    if gj > gi || pinned(gi) || pinned(gj) {
                        continue;
                    }
                    let mut v = blk[d * 6 + e];
                    if gi == gj {
                        v += s;
                    }
                    if v != 0.0 || gi == gj {
                        trip.push(Triplet::new(gi, gj, v));
                    }
                }
            }
        }
    }
    for k in 0..3 {
        trip.push(Triplet::new(k, k, 1.0));
    }
    let m = SparseColMat::<usize, f64>::try_new_from_triplets(dim, dim, &trip)
        .map_err(|e| Error::Numerical(format!("direct solver: cannot build the matrix: {e:?}")))?;
    let llt = m.sp_cholesky(Side::Lower).map_err(|e| {
        Error::Numerical(format!(
            "direct solver: Cholesky failed ({e:?}); the network has unhandled floppy modes, raise the shift"
        ))
    })?;
    let mut rhs = Mat::<f64>::zeros(dim, 6);
    for (g, bg) in b.iter().enumerate() {
        for d in 0..6 {
            for q in 0..6 {
                let k = 6 * g + d;
                rhs[(k, q)] = if pinned(k) { 0.0 } else { bg[d * 6 + q] };
            }
        }
    }
    llt.solve_in_place(rhs.as_mut());
    let mut x = vec![[0.0; 36]; n];
    for (g, xg) in x.iter_mut().enumerate() {
        for d in 0..6 {
            for q in 0..6 {
                xg[d * 6 + q] = rhs[(6 * g + d, q)];
            }
        }
    }
    Ok(x)
}
