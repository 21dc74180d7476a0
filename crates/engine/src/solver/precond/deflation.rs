//! Deflation of the rigid-body modes of grain aggregates around the SGS smoother: the
//! "A-DEF2" two-level preconditioner of Tang, Nabben, Vuik & Erlangga (J. Sci. Comput. 39,
//! 340–370, 2009),
//!
//! $$M^{-1} r = (I - Q K)\, S r + Q r,\qquad Q = P_0 K_c^{-1} P_0^\top,$$
//!
//! with S the block symmetric Gauss–Seidel sweep ([`crate::solver::precond::sgs`]), P₀ the (unsmoothed)
//! rigid-body modes of the aggregates and K_c = P₀ᵀ K P₀ ([`crate::solver::coarse`]). PCG starts
//! from x₀ + Q (b − K x₀), after which every residual satisfies P₀ᵀ r = 0 (in exact
//! arithmetic) and M acts as the symmetric balancing preconditioner (Tang et al., section
//! 3): the iteration is CG. With y = S r the coarse right-hand side is P₀ᵀ r − P₀ᵀ K y. A
//! rigid motion of an aggregate deforms no bond inside it, so P₀ᵀ K y = Σ over the bonds
//! that cross an aggregate boundary of the work of their end forces on the rigid modes:
//! those bonds' forces from y ([`crate::solver::kernels::add_bond_pair`]), restricted at both ends
//! ([`crate::solver::coarse::restrict_row`]). The backward sweep forms it as it finishes each row.
//! One coarse solve per iteration, as the additive two-level preconditioner.
//!
//! Iterations to 1e-8 on the default pack (4³ aggregates; benches/solver.rs `-- --precond`):
//! block-Jacobi 113, additive two-level 73, SGS 49, deflated SGS 31 (c0 = 1); 263, 241,
//! 122, 101 (c0 = 0).

// Index loops over the 6 strain columns and 6 dofs mirror the formulas.
#![allow(clippy::needless_range_loop)]

use crate::solver::assembly::Block;
use crate::solver::coarse::{Coarse, CoarseVec, inside, prolong_row_add, restrict_row};
use crate::solver::kernels::operator::Operator;
use crate::solver::kernels::{BondOp, add_bond_pair};
use crate::solver::precond::sgs::RowsOf;

/// The coarse level and the bonds that cross an aggregate boundary.
#[derive(Clone, Debug)]
pub struct Deflation {
    pub coarse: Coarse,
    /// Crossing bonds (i ≤ j) sorted by i: row g's are `cross[ptr[g]..ptr[g + 1]]`.
    cross: Vec<BondOp>,
    ptr: Vec<usize>,
    /// The operator's diagonal shift (K = Σ bonds + s I).
    shift: f64,
}

impl Deflation {
    /// The deflation of operator `a` on the aggregates of `coarse` (made for `a`).
    pub fn new(a: &Operator, coarse: Coarse) -> Deflation {
        let rows = coarse.rows();
        // a.bonds is sorted by (i, j): the filtered list keeps that order.
        let crossing = || a.bonds.iter().filter(|b| !inside(b, rows.agg, rows.offset));
        let cross = crate::solver::counted(crossing, |b| *b);
        let mut ptr = vec![0usize; a.n + 1];
        for b in &cross {
            ptr[b.i as usize + 1] += 1;
        }
        for g in 0..a.n {
            ptr[g + 1] += ptr[g];
        }
        Deflation {
            coarse,
            cross,
            ptr,
            shift: a.shift,
        }
    }

    /// Number of bonds that cross an aggregate boundary.
    pub fn crossing_bonds(&self) -> usize {
        self.cross.len()
    }

    /// vy += (P₀ᵀ K y) share of row `g`: its crossing bonds to rows ≥ g (whose y must be
    /// final) and the shift term. Summed over all rows: vy += P₀ᵀ K y.
    #[inline(always)]
    pub fn add_row<const F: bool, Y: RowsOf + ?Sized>(&self, g: usize, y: &Y, vy: &mut [Block]) {
        let rows = self.coarse.rows();
        for b in &self.cross[self.ptr[g]..self.ptr[g + 1]] {
            let (i, j) = (b.i as usize, b.j as usize);
            let (mut fi, mut fj) = ([0.0; 36], [0.0; 36]);
            add_bond_pair::<F>(b, y.row(i), y.row(j), &mut fi, &mut fj);
            restrict_row(&mut vy[rows.agg[i] as usize], &rows.offset[i], &fi);
            restrict_row(&mut vy[rows.agg[j] as usize], &rows.offset[j], &fj);
        }
        if self.shift != 0.0 {
            let sy = y.row(g).map(|v| self.shift * v);
            restrict_row(&mut vy[rows.agg[g] as usize], &rows.offset[g], &sy);
        }
    }

    /// r −= K P₀ e: the forces of the crossing bonds (and the shift) under the rigid
    /// motions e of the aggregates.
    pub fn sub_k_prolonged(&self, e: &CoarseVec, r: &mut [Block]) {
        let rows = self.coarse.rows();
        let (agg, off) = (rows.agg, rows.offset);
        let rigid = |g: usize| {
            let mut u = [0.0; 36];
            prolong_row_add(&mut u, &off[g], &e[agg[g] as usize]);
            u
        };
        for b in &self.cross {
            let (i, j) = (b.i as usize, b.j as usize);
            let (mut fi, mut fj) = ([0.0; 36], [0.0; 36]);
            add_bond_pair::<false>(b, &rigid(i), &rigid(j), &mut fi, &mut fj);
            for k in 0..36 {
                r[i][k] -= fi[k];
                r[j][k] -= fj[k];
            }
        }
        if self.shift != 0.0 {
            for g in 0..r.len() {
                let u = rigid(g);
                for k in 0..36 {
                    r[g][k] -= self.shift * u[k];
                }
            }
        }
    }

    /// P₀ᵀ K y (for tests).
    pub fn coarse_of_k(&self, y: &[Block]) -> CoarseVec {
        let mut out = self.coarse.zeros();
        for g in 0..y.len() {
            self.add_row::<false, _>(g, y, &mut out);
        }
        out
    }
}
