//! Matrix-free application of the stiffness matrix, bond by bond (the PCG hot loop).
//!
//! y = K x is Σ_bonds Bᵀ D B x evaluated directly from the bond data (ℓ, n, k_n, k_t, k_r,
//! k_p) rather than from the four assembled 6×6 blocks per bond: about 80 flops per bond
//! and strain instead of 290, and 11 numbers per bond in memory instead of 144. The
//! assembled matrix of [`crate::solver::assembly`] stays the reference (tests compare the two) and
//! feeds the direct solver. The bond kernel and its SIMD dispatch are in [`crate::solver::kernels`].
//!
//! # Threads
//! With `threads = k` the rows are cut into k contiguous parts (the rows are in
//! breadth-first order within the sweep parts of `solver::split`, so each part is made of
//! compact regions of the pack). Each part owns its rows of y: bonds inside a part are
//! applied by that part's task, a bond that crosses is evaluated by both parts' tasks and
//! each writes only its own end. Every entry of y is therefore summed by one task in a
//! fixed order: the result does not depend on which thread runs a task, and it is identical
//! to the one-part result up to the order of additions.

// Index loops over the 6 strain columns and 6 dofs mirror the formulas.
#![allow(clippy::needless_range_loop)]

use crate::solver::assembly::{Block, Element};
pub use crate::solver::kernels::BondOp;
use crate::solver::kernels::{Ends, Isa, add_bond_forces};
use crate::solver::precond::split::MIN_SPLIT_ROWS;
use crate::solver::team::pieces_mut;
use std::ops::Range;

/// Fewest rows of one part of the operator (and of the vector passes).
pub const ROWS_PER_PART: usize = 256;

/// The bonds one task applies: rows `lo..hi`.
#[derive(Clone, Debug)]
struct Part {
    lo: usize,
    hi: usize,
    /// The bonds of [`Operator::bonds`] whose i end is in the part (those whose j end is
    /// past it are skipped there and applied from `as_i`).
    own: Range<usize>,
    /// Crossing bonds (ranges of [`Operator::cross`]) whose i (resp. j) end lies in this
    /// part.
    as_i: Range<usize>,
    as_j: Range<usize>,
}

/// The matrix-free stiffness operator of a network, plus an optional diagonal shift.
#[derive(Clone, Debug)]
pub struct Operator {
    pub n: usize,
    /// Every bond, sorted by (i, j).
    pub bonds: Vec<BondOp>,
    /// Added to every diagonal entry (absolute, Ẽ_g R or Ẽ_g R³): Tikhonov regularisation.
    pub shift: f64,
    /// Instruction set of the bond kernel.
    pub isa: Isa,
    /// In several parts, the bonds that cross from one part to a later one: each part's
    /// as its i end, then each part's as its j end (every crossing bond twice, in the
    /// order of `bonds`).
    cross: Vec<BondOp>,
    parts: Vec<Part>,
    /// The end row of each part.
    ends: Vec<usize>,
}

/// `make(s)` for each of `items`, grouped by `row(s)` < `n` in a stable counting sort, with
/// the row starts: row g's records are `out[start[g]..start[g + 1]]`, in `items`' order.
pub fn by_row_stable<'a, S: 'a, T: Clone + Default>(
    n: usize,
    items: impl Iterator<Item = &'a S> + Clone,
    row: impl Fn(&S) -> usize,
    make: impl Fn(&S) -> T,
) -> (Vec<T>, Vec<usize>) {
    let mut start = vec![0usize; n + 1];
    for s in items.clone() {
        start[row(s) + 1] += 1;
    }
    for g in 0..n {
        start[g + 1] += start[g];
    }
    let mut next = start.clone();
    let mut out = vec![T::default(); start[n]];
    for s in items {
        let k = &mut next[row(s)];
        out[*k] = make(s);
        *k += 1;
    }
    (out, start)
}

/// The elements as bonds (i ≤ j, n from i to j) in the stable (i, j) order, so that the
/// scatter walks memory mostly forward: a counting sort by i, then each row's few bonds by
/// j (a comparison sort of the 72-byte records was most of the operator's set-up).
fn sorted_bonds(n: usize, elements: &[Element]) -> Vec<BondOp> {
    let bond = |e: &Element| BondOp {
        i: e.i.min(e.j) as u32,
        j: e.i.max(e.j) as u32,
        n: if e.i < e.j { e.n } else { e.n.map(|v| -v) },
        l: e.l,
        kn: e.kn,
        kt: e.kt,
        kr: e.kr,
        kp: e.kp,
    };
    let (mut bonds, start) = by_row_stable(n, elements.iter(), |e| e.i.min(e.j), bond);
    for w in start.windows(2) {
        bonds[w[0]..w[1]].sort_by_key(|b| b.j);
    }
    bonds
}

impl Operator {
    /// Operator of `elements` on `n` grains, one part, best instruction set.
    pub fn new(n: usize, elements: &[Element], shift: f64) -> Operator {
        Operator::with(n, elements, shift, Isa::detect(), 1)
    }

    /// Operator with an explicit instruction set and its rows in `threads` parts (at most
    /// one part per `ROWS_PER_PART` rows; one part under 512 rows, the sweeps' bound).
    pub fn with(n: usize, elements: &[Element], shift: f64, isa: Isa, threads: usize) -> Operator {
        let bonds = sorted_bonds(n, elements);
        let k = if n >= MIN_SPLIT_ROWS {
            threads.min(n / ROWS_PER_PART).max(1)
        } else {
            1
        };
        let ends: Vec<usize> = (1..=k).map(|t| t * n / k).collect();
        let part_of = |r: u32| ends.partition_point(|&e| e <= r as usize);
        // Bonds have i ≤ j and are sorted by i: a part's bonds as i end are one range.
        let mut cross = Vec::new();
        let mut parts = Vec::with_capacity(k);
        for t in 0..k {
            let (lo, hi) = (if t == 0 { 0 } else { ends[t - 1] }, ends[t]);
            let own = bonds.partition_point(|b| (b.i as usize) < lo)
                ..bonds.partition_point(|b| (b.i as usize) < hi);
            let c = cross.len();
            cross.extend(bonds[own.clone()].iter().filter(|b| b.j as usize >= hi));
            parts.push(Part {
                lo,
                hi,
                own,
                as_i: c..cross.len(),
                as_j: 0..0,
            });
        }
        if k > 1 {
            for t in 0..k {
                let c = cross.len();
                let into = |b: &&BondOp| part_of(b.j) == t && part_of(b.i) < t;
                cross.extend(bonds[..parts[t].own.start].iter().filter(into));
                parts[t].as_j = c..cross.len();
            }
        }
        Operator {
            n,
            bonds,
            shift,
            isa,
            cross,
            parts,
            ends,
        }
    }

    /// Number of parts `apply` cuts the rows into (the tasks of the solve's team).
    pub fn threads(&self) -> usize {
        self.parts.len()
    }

    /// The end row of each part (the PCG vector passes cut their rows there too).
    pub fn row_ends(&self) -> &[usize] {
        &self.ends
    }

    /// y = K x for the 6 columns (layout `[dof * 6 + strain]` per grain).
    pub fn apply(&self, x: &[Block], y: &mut [Block]) {
        self.run(false, x, y);
    }

    /// y = K x, returning xᵀ K x per column (twice the energy; the shift included).
    pub fn apply_energy(&self, x: &[Block], y: &mut [Block]) -> [f64; 6] {
        self.run(true, x, y)
    }

    /// y += K x, returning xᵀ K x per column: [`Operator::apply_energy`] into a `y` the
    /// caller has zeroed itself (a pass that reads y last can clear it in the same sweep,
    /// saving the separate fill).
    pub fn add_energy(&self, x: &[Block], y: &mut [Block]) -> [f64; 6] {
        self.run_with(true, false, x, y)
    }

    fn run(&self, energy: bool, x: &[Block], y: &mut [Block]) -> [f64; 6] {
        self.run_with(energy, true, x, y)
    }

    fn run_with(&self, energy: bool, init: bool, x: &[Block], y: &mut [Block]) -> [f64; 6] {
        assert_eq!(x.len(), self.n, "operator: x has the wrong length");
        assert_eq!(y.len(), self.n, "operator: y has the wrong length");
        let whole = self.parts.len() == 1;
        let part = |p: &Part, yp: &mut [Block]| -> [f64; 6] {
            let mut e = [0.0; 6];
            if self.shift == 0.0 {
                if init {
                    yp.fill([0.0; 36]);
                }
            } else {
                for (yg, xg) in yp.iter_mut().zip(&x[p.lo..p.hi]) {
                    for k in 0..36 {
                        yg[k] = if init { 0.0 } else { yg[k] } + self.shift * xg[k];
                    }
                    if energy {
                        for k in 0..36 {
                            e[k % 6] += self.shift * xg[k] * xg[k];
                        }
                    }
                }
            }
            let own = if whole { Ends::Both } else { Ends::Inside };
            for (list, ends) in [
                (&self.bonds[p.own.clone()], own),
                (&self.cross[p.as_i.clone()], Ends::OnlyI),
                (&self.cross[p.as_j.clone()], Ends::OnlyJ),
            ] {
                let s = add_bond_forces(self.isa, energy, list, ends, x, yp, p.lo);
                for q in 0..6 {
                    e[q] += s[q];
                }
            }
            e
        };
        if whole {
            return part(&self.parts[0], y);
        }
        let items: Vec<_> = self.parts.iter().zip(pieces_mut(y, &self.ends)).collect();
        let es = crate::solver::team::map(items, |(p, yp)| part(p, yp));
        es.into_iter()
            .fold([0.0; 6], |a, b| std::array::from_fn(|q| a[q] + b[q]))
    }

    /// The 6×6 diagonal blocks K_gg (shift included), straight from the bond data:
    /// with D_u = k_n nnᵀ + k_t(I − nnᵀ), S θ = n × θ and Sᵀ D_u S = k_t (I − nnᵀ),
    /// a bond adds [[D_u, ∓ℓ k_t S], [±ℓ k_t S, ℓ² k_t (I − nnᵀ) + D_θ]] to each end
    /// (upper signs for grain i).
    pub fn diagonal_blocks(&self) -> Vec<Block> {
        let mut d = vec![[0.0; 36]; self.n];
        for blk in d.iter_mut() {
            for k in 0..6 {
                blk[k * 7] = self.shift;
            }
        }
        for b in &self.bonds {
            let n = b.n;
            let s = [[0.0, -n[2], n[1]], [n[2], 0.0, -n[0]], [-n[1], n[0], 0.0]];
            for (g, sign) in [(b.i as usize, -1.0), (b.j as usize, 1.0)] {
                let blk = &mut d[g];
                for r in 0..3 {
                    for c in 0..3 {
                        let nn = n[r] * n[c];
                        let id = if r == c { 1.0 } else { 0.0 };
                        blk[r * 6 + c] += b.kn * nn + b.kt * (id - nn);
                        blk[(r + 3) * 6 + c + 3] +=
                            b.kp * nn + b.kr * (id - nn) + b.l * b.l * b.kt * (id - nn);
                        // Off-diagonal 3×3 blocks: ±ℓ k_t S (upper right), its transpose.
                        let v = sign * b.l * b.kt * s[r][c];
                        blk[r * 6 + c + 3] += v;
                        blk[(c + 3) * 6 + r] += v;
                    }
                }
            }
        }
        d
    }
}
