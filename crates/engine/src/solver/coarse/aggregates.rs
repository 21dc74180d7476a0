//! The aggregates of the two-level preconditioner ([`crate::solver::coarse`]): grain centres rebuilt
//! from the bond branch vectors, grouped by the boxes of an m × m × m grid of the periodic
//! cell; each grain's offset d_g from its aggregate's centroid.

// Index loops over the 3 coordinates mirror the formulas.
#![allow(clippy::needless_range_loop)]

use crate::solver::kernels::BondOp;
use crate::solver::kernels::operator::Operator;

/// Target number of grains per aggregate: the grid has m = round(∛(N / target)) boxes a
/// side, at least 2 and at most [`MAX_BOXES`].
pub const AGGREGATE_TARGET: f64 = 64.0;

/// Largest number of boxes a side (the coarse matrix is dense: 6 m³ unknowns).
pub const MAX_BOXES: usize = 6;

/// The aggregates of a network: they depend on its topology and geometry only (not on the
/// bond stiffnesses), so a solve whose network differs only in stiffnesses reuses them
/// ([`crate::solver::topology`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// Aggregate of each row.
    pub agg: Vec<u32>,
    /// d_g = x_g − c_A of each row, in R.
    pub offset: Vec<[f64; 3]>,
    /// Grains per aggregate.
    pub count: Vec<f64>,
}

impl Layout {
    /// Aggregates of operator `a`'s grains on a periodic cubic cell of side `cell` (R) with
    /// m boxes a side (`None`: from [`AGGREGATE_TARGET`]). `None` if there are fewer than 2
    /// aggregates (no coarse level is useful).
    pub fn new(a: &Operator, cell: f64, boxes: Option<usize>) -> Option<Layout> {
        let n = a.n;
        let m = boxes.unwrap_or_else(|| default_boxes(n));
        if n < 2 || m < 2 || cell.is_nan() || cell <= 0.0 {
            return None;
        }
        let pos = positions(n, &a.bonds, cell);
        let side = cell / m as f64;
        let cell_of = |x: f64| ((x / side) as usize).min(m - 1);
        let mut box_id = vec![u32::MAX; m * m * m];
        let mut agg = Vec::with_capacity(n);
        let mut n_agg = 0usize;
        for p in &pos {
            let b = cell_of(p[0]) + m * (cell_of(p[1]) + m * cell_of(p[2]));
            if box_id[b] == u32::MAX {
                box_id[b] = n_agg as u32;
                n_agg += 1;
            }
            agg.push(box_id[b]);
        }
        if n_agg < 2 {
            return None;
        }
        let mut count = vec![0.0; n_agg];
        let mut centre = vec![[0.0; 3]; n_agg];
        for (p, &g) in pos.iter().zip(&agg) {
            count[g as usize] += 1.0;
            for k in 0..3 {
                centre[g as usize][k] += p[k];
            }
        }
        for (c, &w) in centre.iter_mut().zip(&count) {
            *c = c.map(|v| v / w);
        }
        let offset: Vec<[f64; 3]> = pos
            .iter()
            .zip(&agg)
            .map(|(p, &g)| std::array::from_fn(|k| p[k] - centre[g as usize][k]))
            .collect();
        Some(Layout { agg, offset, count })
    }
}

/// Boxes a side for `n` grains.
pub fn default_boxes(n: usize) -> usize {
    ((n as f64 / AGGREGATE_TARGET).cbrt().round() as usize).clamp(2, MAX_BOXES)
}

/// Grain centres (R, wrapped into [0, cell)³) rebuilt from the branch vectors
/// ([`tree_positions`]).
fn positions(n: usize, bonds: &[BondOp], cell: f64) -> Vec<[f64; 3]> {
    let mut pos = tree_positions(n, bonds);
    for p in pos.iter_mut() {
        *p = p.map(|v| v.rem_euclid(cell).min(cell * (1.0 - f64::EPSILON)));
    }
    pos
}

/// Grain centres (R, not wrapped) rebuilt from the branch vectors: breadth-first over the
/// bonds, x_j = x_i + r_ij (r = 2ℓ n from i to j). Each connected component starts at the
/// origin; the positions are the true ones up to a translation per component, and
/// x_j − x_i = r_ij on every bond of the breadth-first tree.
pub(crate) fn tree_positions(n: usize, bonds: &[BondOp]) -> Vec<[f64; 3]> {
    let mut adj: Vec<Vec<(u32, [f64; 3])>> = vec![Vec::new(); n];
    for b in bonds {
        let r = b.n.map(|v| 2.0 * b.l * v);
        adj[b.i as usize].push((b.j, r));
        adj[b.j as usize].push((b.i, r.map(|v| -v)));
    }
    let mut pos = vec![[0.0; 3]; n];
    let mut seen = vec![false; n];
    let mut queue = Vec::with_capacity(n);
    for start in 0..n {
        if seen[start] {
            continue;
        }
        seen[start] = true;
        queue.clear();
        queue.push(start);
        let mut head = 0;
        while head < queue.len() {
            let g = queue[head];
            head += 1;
            for &(h, r) in &adj[g] {
                let h = h as usize;
                if !seen[h] {
                    seen[h] = true;
                    pos[h] = std::array::from_fn(|k| pos[g][k] + r[k]);
                    queue.push(h);
                }
            }
        }
    }
    pos
}
