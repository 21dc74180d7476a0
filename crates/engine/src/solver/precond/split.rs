//! The row order that lets the symmetric Gauss–Seidel sweeps ([`crate::solver::precond::sgs`]) run
//! on several threads while staying one exact SGS sweep.
//!
//! The kept grains are cut into p slabs along x (p equal shares of the rows, between
//! planes of the periodic cell). A bond that crosses a plane has one grain below it; that
//! grain goes to the separator S_s of its slab s, and the rest of the slab is its interior
//! I_s. Two interiors then share no bond (a crossing bond always has a separator end), and
//! neither do two separators as long as the slabs are thicker than about two bond lengths
//! (checked on the bonds; otherwise fewer slabs are tried). Rows are ordered I_0, …,
//! I_{p−1}, S_0, …, S_{p−1} (each in the breadth-first order of
//! [`crate::solver::assembly::breadth_first_rows`], which keeps neighbours close in memory).
//! In that order the forward sweep of each interior depends only on rows of its own part,
//! so the p interiors run side by side, then the p separators side by side; the backward
//! sweep does the separators first, then the interiors. The sweep is the same sequence of
//! block updates on any number of threads: the result does not depend on the thread count.
//!
//! p is the largest power of two up to [`MAX_PARTS`] with at least [`MIN_PART_ROWS`] rows a
//! slab whose separators are uncoupled; it depends on the network, not on the threads of a
//! solve, so that one and k threads sweep the same rows in the same order. Any partition
//! gives a valid order: the parts are built from the bonds, not from the geometry, and the
//! sweep checks that they are uncoupled ([`crate::solver::precond::sgs::Sgs::with_parts`]).

use crate::network::BondNetwork;
use crate::solver::assembly::normal_and_lever;
use crate::solver::coarse::aggregates::tree_positions;
use crate::solver::kernels::BondOp;

/// Fewest rows for which the sweeps are split (below, a thread's share is too small to
/// pay for the hand-over; the operator uses the same bound).
pub const MIN_SPLIT_ROWS: usize = 512;

/// Fewest rows of one slab.
pub const MIN_PART_ROWS: usize = 512;

/// Most slabs of one row order (each doubles as a separator part: 2 · 16 parts).
pub const MAX_PARTS: usize = 16;

/// The sweep parts of a row order: part k is rows `ends[k − 1]..ends[k]` (from 0 for k =
/// 0); the first half of the parts are the interiors I_s, the second half the separators
/// S_s. One part (`ends` = `[n]`) when the rows are not split.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Parts {
    pub ends: Vec<usize>,
}

impl Parts {
    /// All `n` rows one part.
    pub fn whole(n: usize) -> Parts {
        Parts { ends: vec![n] }
    }

    /// The number of slabs p (1 when not split).
    pub fn slabs(&self) -> usize {
        (self.ends.len() / 2).max(1)
    }

    /// Whether the rows are in 2p parts.
    pub fn is_split(&self) -> bool {
        self.ends.len() >= 4
    }

    /// The rows of part `k`.
    pub fn range(&self, k: usize) -> std::ops::Range<usize> {
        let lo = if k == 0 { 0 } else { self.ends[k - 1] };
        lo..self.ends[k]
    }

    /// The end of the interiors (the first row of S_0).
    pub fn interiors_end(&self) -> usize {
        self.ends[self.slabs() - 1]
    }

    /// The part of each of the `n` rows.
    pub fn of_rows(&self, n: usize) -> Vec<u32> {
        let mut part = vec![0u32; n];
        for k in 0..self.ends.len() {
            for r in self.range(k) {
                part[r] = k as u32;
            }
        }
        part
    }
}

/// The rows `bfs` (pack grain of each row, breadth-first) reordered as I_0…I_{p−1},
/// S_0…S_{p−1}, with their parts. Networks under [`MIN_SPLIT_ROWS`] rows, or whose slabs
/// are all too thin, keep `bfs` as one part.
pub fn sweep_order(net: &BondNetwork, bfs: Vec<usize>) -> (Vec<usize>, Parts) {
    let n = bfs.len();
    if n < MIN_SPLIT_ROWS {
        return (bfs, Parts::whole(n));
    }
    let mut row_of = vec![u32::MAX; net.n_grains];
    for (row, &g) in bfs.iter().enumerate() {
        row_of[g] = row as u32;
    }
    let kept = || {
        net.bonds
            .iter()
            .filter(|b| row_of[b.i as usize] != u32::MAX && row_of[b.j as usize] != u32::MAX)
    };
    let bonds = crate::solver::counted(kept, |b| {
        let (n, l) = normal_and_lever(b.branch);
        BondOp {
            i: row_of[b.i as usize],
            j: row_of[b.j as usize],
            n,
            l,
            kn: 0.0,
            kt: 0.0,
            kr: 0.0,
            kp: 0.0,
        }
    });
    let x: Vec<f64> = tree_positions(n, &bonds)
        .iter()
        .map(|p| p[0].rem_euclid(net.cell))
        .collect();
    let mut p = MAX_PARTS.min(n / MIN_PART_ROWS).max(1);
    p = 1 << p.ilog2();
    while p >= 2 {
        if let Some(part) = slab_parts(&x, &bonds, p) {
            let mut order = Vec::with_capacity(n);
            let mut ends = Vec::with_capacity(2 * p);
            for k in 0..2 * p as u32 {
                order.extend((0..n).filter(|&r| part[r] == k).map(|r| bfs[r]));
                ends.push(order.len());
            }
            return (order, Parts { ends });
        }
        p /= 2;
    }
    (bfs, Parts::whole(n))
}

/// The part of each row (slab s: interior s, separator p + s) for `p` slabs of equal row
/// counts, or `None` when a bond spans more than one plane or couples two separators.
fn slab_parts(x: &[f64], bonds: &[BondOp], p: usize) -> Option<Vec<u32>> {
    let n = x.len();
    let mut sorted = x.to_vec();
    sorted.sort_by(f64::total_cmp);
    let cuts: Vec<f64> = (1..p).map(|s| sorted[s * n / p]).collect();
    let slab = |v: f64| cuts.partition_point(|&c| c <= v) as u32;
    let mut part: Vec<u32> = x.iter().map(|&v| slab(v)).collect();
    let p32 = p as u32;
    for b in bonds {
        let (i, j) = (b.i as usize, b.j as usize);
        let (si, sj) = (slab(x[i]), slab(x[j]));
        if i == j || si == sj {
            continue;
        }
        // The grain below the crossed plane (the branch vector points from i to j).
        let (lo, s_lo, s_hi) = if b.n[0] > 0.0 {
            (i, si, sj)
        } else {
            (j, sj, si)
        };
        if (s_lo + 1) % p32 != s_hi {
            return None;
        }
        part[lo] = p32 + s_lo;
    }
    let coupled = bonds.iter().any(|b| {
        let (a, c) = (part[b.i as usize], part[b.j as usize]);
        a != c && a >= p32 && c >= p32
    });
    let mut count = vec![0usize; p];
    for &k in &part {
        if k < p32 {
            count[k as usize] += 1;
        }
    }
    (!coupled && count.iter().all(|&c| c > 0)).then_some(part)
}
