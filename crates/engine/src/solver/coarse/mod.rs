//! Coarse level of the two-level preconditioner: rigid-body modes of grain aggregates.
//!
//! Block-Jacobi ([`crate::solver::precond`]) damps the short-wavelength error well but the long
//! waves (errors that vary smoothly over the cell) only slowly: its iteration count grows
//! with the cell size in grains. A coarse space that represents those waves removes that
//! growth. Here the coarse space is that of aggregation multigrid for elasticity (Vaněk,
//! Mandel & Brezina, Computing 56, 1996, unsmoothed): the kept grains are grouped into
//! compact aggregates A (the grains whose centres lie in one box of an m × m × m grid
//! of the periodic cell, [`crate::solver::coarse::aggregates`]), and each aggregate carries its 6 rigid-body
//! motions,
//!
//! $$u_g = t_A + \omega_A \times d_g,\qquad \theta_g = \omega_A,\qquad d_g = x_g - c_A ,$$
//!
//! with c_A the centroid of the aggregate's grains. A rigid motion deforms no bond inside
//! the aggregate (δu = ω × r + ℓ n × 2ω = 0 with ℓ = |r|/2), so only bonds between two
//! aggregates enter the coarse matrix K_c = Pᵀ K P (6 n_A × 6 n_A, dense).
//!
//! The preconditioner is additive: M⁻¹ r = D⁺ r + P K_c⁻¹ Pᵀ r, symmetric and positive
//! semi-definite, so PCG stays CG. K_c is singular along the global translations (and along
//! any free rigid motion of an aggregate, e.g. one hanging on a single bond with c0 = 0):
//! it is factored after diagonal scaling with a relative shift [`COARSE_SHIFT`]. A null
//! mode of K_c is a null mode of K, which the loads never excite, so the shift only bounds
//! the round-off the coarse solve may put into such modes (the global translations are
//! projected out afterwards anyway).
//!
//! # Cost
//! Set-up: grain positions from the bond branch vectors (a spanning tree), the aggregate
//! grid, K_c from the inter-aggregate bonds, and one dense Cholesky factorisation
//! ((6 n_A)³/3 flops). Per iteration: Pᵀ r and P y (about 100 flops per grain and strain
//! column each) and two triangular solves with 6 columns.

// Index loops over the 6 strain columns and 6 dofs mirror the formulas.
#![allow(clippy::needless_range_loop)]

pub(crate) mod aggregates;

use crate::solver::assembly::Block;
pub use crate::solver::coarse::aggregates::Layout;
use crate::solver::kernels::BondOp;
use crate::solver::kernels::operator::Operator;
use faer::linalg::cholesky::llt::factor::{LltRegularization, cholesky_in_place};
use faer::linalg::triangular_solve::{
    solve_lower_triangular_in_place, solve_upper_triangular_in_place,
};
use faer::{Mat, Par};

/// Relative shift of the diagonally scaled coarse matrix (see the module docs).
pub const COARSE_SHIFT: f64 = 1e-8;

/// The coarse level: aggregates, offsets and the factored coarse matrix.
#[derive(Clone, Debug)]
pub struct Coarse {
    /// Aggregate of each row.
    agg: Vec<u32>,
    /// d_g = x_g − c_A of each row, in R.
    offset: Vec<[f64; 3]>,
    /// Grains per aggregate.
    count: Vec<f64>,
    /// Diagonal scaling of the coarse unknowns (1/√(K_c)_kk, 0 for an unloaded unknown).
    scale: Vec<f64>,
    /// Lower Cholesky factor of S K_c S + ε I.
    l: Mat<f64>,
}

/// Coarse right-hand side or solution: one 6×6 block per aggregate, `[dof * 6 + strain]`
/// with dofs (t, ω).
pub type CoarseVec = Vec<Block>;

impl Coarse {
    /// Build the coarse level of operator `a` (see `Layout::new` for the arguments).
    pub fn new(a: &Operator, cell: f64, boxes: Option<usize>) -> Option<Coarse> {
        Coarse::with_layout(a, &Layout::new(a, cell, boxes)?)
    }

    /// Build the coarse level of operator `a` on the aggregates `layout` (made for a network
    /// of the same topology and geometry). `None` if the factorisation fails.
    pub fn with_layout(a: &Operator, layout: &Layout) -> Option<Coarse> {
        assert_eq!(layout.agg.len(), a.n, "coarse layout of another network");
        let Layout { agg, offset, count } = layout.clone();
        let kc = coarse_matrix(a, &agg, &offset, count.len());
        let (scale, l) = factor_scaled(&kc)?;
        Some(Coarse {
            agg,
            offset,
            count,
            scale,
            l,
        })
    }

    /// Number of aggregates.
    pub fn n_aggregates(&self) -> usize {
        self.count.len()
    }

    /// The aggregate and offset of every row (for the passes of `crate::solver::pcg` that fuse
    /// the restriction and the prolongation into their loops).
    pub fn rows(&self) -> Rows<'_> {
        Rows {
            agg: &self.agg,
            offset: &self.offset,
        }
    }

    /// A zero coarse vector.
    pub fn zeros(&self) -> CoarseVec {
        vec![[0.0; 36]; self.count.len()]
    }

    /// rc = Pᵀ r: per aggregate, the net force Σ r_u and the net moment Σ (d × r_u + r_θ).
    pub fn restrict(&self, r: &[Block]) -> CoarseVec {
        let mut rc = self.zeros();
        for ((rg, &a), d) in r.iter().zip(&self.agg).zip(&self.offset) {
            restrict_row(&mut rc[a as usize], d, rg);
        }
        rc
    }

    /// y = (S K_c S + ε I)⁻¹-scaled solve of K_c y = rc, in place.
    pub fn solve(&self, rc: &mut CoarseVec) {
        let nc = self.scale.len();
        let mut m = Mat::<f64>::from_fn(nc, 6, |k, q| rc[k / 6][(k % 6) * 6 + q] * self.scale[k]);
        solve_lower_triangular_in_place(self.l.as_ref(), m.as_mut(), Par::Seq);
        solve_upper_triangular_in_place(self.l.transpose(), m.as_mut(), Par::Seq);
        for k in 0..nc {
            for q in 0..6 {
                rc[k / 6][(k % 6) * 6 + q] = m[(k, q)] * self.scale[k];
            }
        }
    }

    /// z += P y: u_g += t + ω × d_g, θ_g += ω.
    pub fn prolong_add(&self, y: &CoarseVec, z: &mut [Block]) {
        for ((zg, &a), d) in z.iter_mut().zip(&self.agg).zip(&self.offset) {
            prolong_row_add(zg, d, &y[a as usize]);
        }
    }

    /// Σ_g of the translation entries of P y (dof 0..3 × 6 columns): Σ_A n_A t_A, since
    /// the offsets of an aggregate sum to zero.
    pub fn translation_sum(&self, y: &CoarseVec) -> [f64; 18] {
        let mut s = [0.0; 18];
        for (c, &w) in y.iter().zip(&self.count) {
            for k in 0..18 {
                s[k] += w * c[k];
            }
        }
        s
    }
}

/// Aggregate and offset d_g of each row of a range (see [`Coarse::rows`]).
#[derive(Clone, Copy, Debug)]
pub struct Rows<'a> {
    pub agg: &'a [u32],
    pub offset: &'a [[f64; 3]],
}

impl<'a> Rows<'a> {
    /// The rows cut at `ends` (see [`crate::solver::team::pieces`]).
    pub fn pieces(self, ends: &[usize]) -> Vec<Rows<'a>> {
        let agg = crate::solver::team::pieces(self.agg, ends);
        let offset = crate::solver::team::pieces(self.offset, ends);
        agg.into_iter()
            .zip(offset)
            .map(|(agg, offset)| Rows { agg, offset })
            .collect()
    }
}

/// c += P_gᵀ r_g for one grain with offset `d`.
#[inline(always)]
pub fn restrict_row(c: &mut Block, d: &[f64; 3], rg: &Block) {
    for q in 0..6 {
        let (fx, fy, fz) = (rg[q], rg[6 + q], rg[12 + q]);
        c[q] += fx;
        c[6 + q] += fy;
        c[12 + q] += fz;
        c[18 + q] += d[1] * fz - d[2] * fy + rg[18 + q];
        c[24 + q] += d[2] * fx - d[0] * fz + rg[24 + q];
        c[30 + q] += d[0] * fy - d[1] * fx + rg[30 + q];
    }
}

/// zg += P_g c for one grain with offset `d` (u += t + ω × d, θ += ω).
#[inline(always)]
pub fn prolong_row_add(zg: &mut Block, d: &[f64; 3], c: &Block) {
    for q in 0..6 {
        let (wx, wy, wz) = (c[18 + q], c[24 + q], c[30 + q]);
        zg[q] += c[q] + wy * d[2] - wz * d[1];
        zg[6 + q] += c[6 + q] + wz * d[0] - wx * d[2];
        zg[12 + q] += c[12 + q] + wx * d[1] - wy * d[0];
        zg[18 + q] += wx;
        zg[24 + q] += wy;
        zg[30 + q] += wz;
    }
}

/// Whether bond `b` lies inside one aggregate with consistent offsets (d_j − d_i = r, the
/// branch vector), so that no rigid motion of the aggregate deforms it. A bond between two
/// grains of one box whose offsets differ by a cell vector (tiny cells), or from a grain to
/// its own periodic image, is deformed by the rotations and counts as crossing.
pub fn inside(b: &BondOp, agg: &[u32], offset: &[[f64; 3]]) -> bool {
    let (i, j) = (b.i as usize, b.j as usize);
    if i == j || agg[i] != agg[j] {
        return false;
    }
    let (di, dj) = (&offset[i], &offset[j]);
    (0..3).all(|k| (dj[k] - di[k] - 2.0 * b.l * b.n[k]).abs() <= 1e-9 * (1.0 + b.l))
}

/// u += v, aggregate by aggregate: the two halves' shares of one coarse vector, added in
/// a fixed order.
pub fn add_coarse(u: &mut [Block], v: &[Block]) {
    for (u, v) in u.iter_mut().zip(v) {
        for k in 0..36 {
            u[k] += v[k];
        }
    }
}

/// Per-column dot products of two coarse vectors (rcᵀ y = rᵀ P y).
pub fn coarse_dots(a: &CoarseVec, b: &CoarseVec) -> [f64; 6] {
    let mut s = [0.0; 6];
    for (x, y) in a.iter().zip(b) {
        for k in 0..36 {
            s[k % 6] += x[k] * y[k];
        }
    }
    s
}

/// Add the coarse blocks of one inter-aggregate bond: with C_i = B_i P_i = [[−I, X_i], [0, −I]],
/// X_i = [d_i + ℓn]×, and C_j = B_j P_j = [[I, X_j], [0, I]], X_j = [ℓn − d_j]×,
/// K_c[a, b] += C_aᵀ D C_b = [[s_a s_b D_u, s_a D_u X_b], [s_b X_aᵀ D_u, X_aᵀ D_u X_b +
/// s_a s_b D_θ]] (s_i = −1, s_j = 1; D_u, D_θ of eqs. 1–3).
fn add_bond(kc: &mut Mat<f64>, b: &BondOp, gi: usize, gj: usize, di: &[f64; 3], dj: &[f64; 3]) {
    let n = b.n;
    let cross = |v: [f64; 3]| [[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]];
    let xs = [
        cross(std::array::from_fn(|k| di[k] + b.l * n[k])),
        cross(std::array::from_fn(|k| b.l * n[k] - dj[k])),
    ];
    let mut du = [[0.0; 3]; 3];
    let mut dt = [[0.0; 3]; 3];
    for r in 0..3 {
        for c in 0..3 {
            let nn = n[r] * n[c];
            let id = if r == c { 1.0 } else { 0.0 };
            du[r][c] = b.kn * nn + b.kt * (id - nn);
            dt[r][c] = b.kp * nn + b.kr * (id - nn);
        }
    }
    // Y_b = D_u X_b.
    let ys: [[[f64; 3]; 3]; 2] = std::array::from_fn(|e| {
        std::array::from_fn(|r| {
            std::array::from_fn(|c| (0..3).map(|k| du[r][k] * xs[e][k][c]).sum())
        })
    });
    let sign = [-1.0, 1.0];
    let agg = [gi, gj];
    for ea in 0..2 {
        for eb in 0..2 {
            let (oa, ob) = (6 * agg[ea], 6 * agg[eb]);
            let ss = sign[ea] * sign[eb];
            for r in 0..3 {
                for c in 0..3 {
                    let xty: f64 = (0..3).map(|k| xs[ea][k][r] * ys[eb][k][c]).sum();
                    kc[(oa + r, ob + c)] += ss * du[r][c];
                    kc[(oa + r, ob + 3 + c)] += sign[ea] * ys[eb][r][c];
                    // (X_aᵀ D_u)[r][c] = (D_u X_a)[c][r] (D_u symmetric).
                    kc[(oa + 3 + r, ob + c)] += sign[eb] * ys[ea][c][r];
                    kc[(oa + 3 + r, ob + 3 + c)] += xty + ss * dt[r][c];
                }
            }
        }
    }
}

/// The coarse matrix K_c = Pᵀ K P (6 dofs (t, ω) per aggregate) of operator `a` on the
/// aggregates `agg` with the grains' offsets from their aggregate's centre.
fn coarse_matrix(a: &Operator, agg: &[u32], offset: &[[f64; 3]], n_agg: usize) -> Mat<f64> {
    let nc = 6 * n_agg;
    let mut kc = Mat::<f64>::zeros(nc, nc);
    for b in &a.bonds {
        let (gi, gj) = (agg[b.i as usize] as usize, agg[b.j as usize] as usize);
        if inside(b, agg, offset) {
            continue;
        }
        add_bond(
            &mut kc,
            b,
            gi,
            gj,
            &offset[b.i as usize],
            &offset[b.j as usize],
        );
    }
    if a.shift != 0.0 {
        // Pᵀ (s I) P = s Σ_g [[I, 0], [0, I + |d|² I − d dᵀ]] (Σ d_g = 0 per aggregate).
        for (g, d) in agg.iter().zip(offset) {
            let o = 6 * *g as usize;
            let d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
            for r in 0..3 {
                kc[(o + r, o + r)] += a.shift;
                for c in 0..3 {
                    let id = if r == c { 1.0 + d2 } else { 0.0 };
                    kc[(o + 3 + r, o + 3 + c)] += a.shift * (id - d[r] * d[c]);
                }
            }
        }
    }
    kc
}

/// The Cholesky factor of K_c scaled to unit diagonal, with the diagonal scaling: the
/// smallest shift from [`COARSE_SHIFT`] (×100 per failure, at most 1e-2) that factors.
fn factor_scaled(kc: &Mat<f64>) -> Option<(Vec<f64>, Mat<f64>)> {
    let nc = kc.nrows();
    let scale: Vec<f64> = (0..nc)
        .map(|k| {
            let d = kc[(k, k)];
            if d > 0.0 && d.is_finite() {
                1.0 / d.sqrt()
            } else {
                0.0
            }
        })
        .collect();
    let mut shift = COARSE_SHIFT;
    loop {
        let mut l = Mat::<f64>::from_fn(nc, nc, |r, c| {
            let v = if r >= c {
                kc[(r, c)] * scale[r] * scale[c]
            } else {
                0.0
            };
            if r == c { v + shift } else { v }
        });
        let mut mem = faer::dyn_stack::MemBuffer::new(
            faer::linalg::cholesky::llt::factor::cholesky_in_place_scratch::<f64>(
                nc,
                Par::Seq,
                Default::default(),
            ),
        );
        let stack = faer::dyn_stack::MemStack::new(&mut mem);
        let reg = LltRegularization {
            dynamic_regularization_delta: 0.0,
            dynamic_regularization_epsilon: 0.0,
        };
        if cholesky_in_place(l.as_mut(), reg, Par::Seq, stack, Default::default()).is_ok() {
            for c in 0..nc {
                for r in 0..c {
                    l[(r, c)] = 0.0;
                }
            }
            return Some((scale, l));
        }
        // Round-off made a pivot non-positive: a larger shift (still a valid
        // preconditioner, only a weaker coarse correction of near-null modes).
        shift *= 100.0;
        if shift > 1e-2 {
            return None;
        }
    }
}
