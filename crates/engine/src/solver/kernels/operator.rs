//! Matrix-free application of the stiffness matrix, bond by bond (the PCG hot loop).
//!
//! y = K x is Σ_bonds Bᵀ D B x evaluated directly from the bond data (ℓ, n, k_n, k_t, k_r,
//! k_p) rather than from the four assembled 6×6 blocks per bond: about 80 flops per bond
//! and strain instead of 290, and 11 numbers per bond in memory instead of 144. The
//! assembled matrix of [`crate::solver::assembly`] stays the reference (tests compare the two) and
//! feeds the direct solver. The bond kernel and its SIMD dispatch are in [`crate::solver::kernels`].
//!
//! # Threads
//! With `threads = 2` the rows are cut into two contiguous halves (the rows are in
//! breadth-first order within the sweep parts of `solver::split`, so each half is made of
//! compact regions of the pack). Each half owns its
//! rows of y: bonds inside a half are applied by that half's thread, a bond that crosses
//! is evaluated by both threads and each writes only its own end. Every entry of y is
//! therefore summed by one thread in a fixed order: the result does not depend on thread
//! timing, and it is identical to the one-thread result up to the order of additions.

// Index loops over the 6 strain columns and 6 dofs mirror the formulas.
#![allow(clippy::needless_range_loop)]

use crate::solver::assembly::{Block, Element};
pub use crate::solver::kernels::BondOp;
use crate::solver::kernels::{Ends, Isa, add_bond_forces};
use std::ops::Range;

/// The bonds one thread applies: rows `lo..hi`.
#[derive(Clone, Debug)]
struct Part {
    lo: usize,
    hi: usize,
    inner: List,
    /// Crossing bonds whose i (resp. j) end lies in this part.
    as_i: List,
    as_j: List,
}

/// Where a part's bonds are: a range of [`Operator::bonds`] or of the operator's `split`.
#[derive(Clone, Debug)]
enum List {
    Bonds(Range<usize>),
    Split(Range<usize>),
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
    /// On two threads, the first half's bonds in the order of its lists: those inside
    /// it, then those that cross to the second half. The other lists are ranges of
    /// `bonds` (on one thread all of it), not copies.
    split: Vec<BondOp>,
    parts: Vec<Part>,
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
    /// Operator of `elements` on `n` grains, one thread, best instruction set.
    pub fn new(n: usize, elements: &[Element], shift: f64) -> Operator {
        Operator::with(n, elements, shift, Isa::detect(), 1)
    }

    /// Operator with an explicit instruction set and thread count (1 or 2; more is
    /// treated as 2, and small systems use 1).
    pub fn with(n: usize, elements: &[Element], shift: f64, isa: Isa, threads: usize) -> Operator {
        let bonds = sorted_bonds(n, elements);
        let nb = bonds.len();
        let (split, parts) = if threads >= 2 && n >= 512 {
            // Bonds have i ≤ j and are sorted by i: those from the first half (i < m) come
            // first, and every later one lies inside the second half, which applies them
            // from `bonds` itself. No bond goes from the second half to the first.
            let m = n / 2;
            let k = bonds.partition_point(|b| (b.i as usize) < m);
            let first = &bonds[..k];
            let inside = |b: &&BondOp| (b.j as usize) < m;
            let mut split = Vec::with_capacity(k);
            split.extend(first.iter().filter(inside));
            let c = split.len();
            split.extend(first.iter().filter(|b| !inside(b)));
            let parts = vec![
                Part {
                    lo: 0,
                    hi: m,
                    inner: List::Split(0..c),
                    as_i: List::Split(c..k),
                    as_j: List::Bonds(0..0),
                },
                Part {
                    lo: m,
                    hi: n,
                    inner: List::Bonds(k..nb),
                    as_i: List::Bonds(0..0),
                    as_j: List::Split(c..k),
                },
            ];
            (split, parts)
        } else {
            let whole = Part {
                lo: 0,
                hi: n,
                inner: List::Bonds(0..nb),
                as_i: List::Bonds(0..0),
                as_j: List::Bonds(0..0),
            };
            (Vec::new(), vec![whole])
        };
        Operator {
            n,
            bonds,
            shift,
            isa,
            split,
            parts,
        }
    }

    /// The bonds of `list`.
    fn list(&self, list: &List) -> &[BondOp] {
        match list {
            List::Bonds(r) => &self.bonds[r.clone()],
            List::Split(r) => &self.split[r.clone()],
        }
    }

    /// Number of threads `apply` uses.
    pub fn threads(&self) -> usize {
        self.parts.len()
    }

    /// The first row of the second part when the rows are in two (the PCG vector passes
    /// split there too); `None` on one thread.
    pub fn split_row(&self) -> Option<usize> {
        (self.parts.len() == 2).then(|| self.parts[1].lo)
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
            for (list, ends) in [
                (self.list(&p.inner), Ends::Both),
                (self.list(&p.as_i), Ends::OnlyI),
                (self.list(&p.as_j), Ends::OnlyJ),
            ] {
                let s = add_bond_forces(self.isa, energy, list, ends, x, yp, p.lo);
                for q in 0..6 {
                    e[q] += s[q];
                }
            }
            e
        };
        match self.parts.as_slice() {
            [p] => part(p, y),
            [p0, p1] => {
                let (y0, y1) = y.split_at_mut(p1.lo);
                let (e0, e1) = crate::solver::duo::join(|| part(p0, y0), || part(p1, y1));
                std::array::from_fn(|q| e0[q] + e1[q])
            }
            _ => unreachable!("one or two parts"),
        }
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
