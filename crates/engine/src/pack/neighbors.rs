//! Neighbour search in a periodic cubic cell: cell lists plus the minimum-image convention.
//!
//! A [`NeighborList`] holds every pair of grains whose surface gap h = |r_ij| − 2R is below a
//! cap (in R; the default [`DEFAULT_CAP`] = 0.4 R = 0.2 d), sorted by gap. Contacts are the
//! pairs with h ≤ 0. Because the list is sorted, the coordination number as a function of
//! the bonding range, z(h) (paper Fig. 5a), is a binary search for any h ≤ cap, and a network
//! rebuilt for a new h0 or Δ only takes a prefix of the list: the search is done once per pack.

use super::Pack;
use crate::error::{Error, Result};

/// Default gap cap, in R: 0.4 R = 0.2 d, twice the paper's largest bonding range h0 = 0.1 d,
/// and above 2Δ for every Δ ≤ 0.2 R.
pub const DEFAULT_CAP: f64 = 0.4;

/// One pair of neighbouring grains.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NeighborPair {
    /// Grain indices, `i < j`.
    pub i: u32,
    pub j: u32,
    /// Surface gap h = |r| − 2R, in R; negative for an overlap (a contact).
    pub gap: f64,
    /// Minimum-image branch vector from the centre of i to the centre of j, in R.
    pub branch: [f64; 3],
}

/// All pairs with surface gap below `cap`, sorted by increasing gap (ties by (i, j)).
#[derive(Clone, Debug, PartialEq)]
pub struct NeighborList {
    /// Gap cap used for the search, in R.
    pub cap: f64,
    /// Number of grains of the pack, N.
    pub n_grains: usize,
    /// The pairs, sorted by gap.
    pub pairs: Vec<NeighborPair>,
}

/// Whether a pair at surface gap `gap` lies within bonding range `h` (both in R): contacts
/// (gap ≤ 0) always do, other pairs when gap < h (docs/dem.md, "Cementation range").
pub fn within_range(gap: f64, h: f64) -> bool {
    gap <= 0.0 || gap < h
}

impl NeighborList {
    /// Search `pack` for every pair with surface gap below `cap` (in R, ≥ 0).
    ///
    /// Cell lists with cells at least 2R + cap wide; the minimum image requires the cell side
    /// L > 2(2R + cap), otherwise a pair could interact through two images.
    pub fn build(pack: &Pack, cap: f64) -> Result<NeighborList> {
        if !(cap.is_finite() && cap >= 0.0) {
            return Err(Error::param(
                "neighbour cap",
                cap,
                "must be finite and ≥ 0 (in R)",
            ));
        }
        let l = pack.cell;
        let rc = 2.0 + cap;
        if l.is_nan() || l <= 2.0 * rc {
            return Err(Error::param(
                "cell",
                l,
                &format!(
                    "the cell side must exceed 2(2R + cap) = {} R for the minimum image",
                    2.0 * rc
                ),
            ));
        }
        let n = pack.n();
        // At most ~2 cells per grain (and ≥ 3 per side when possible): a sparse pack in a
        // huge cell must not allocate and sweep (L/rc)³ empty cells. Wider cells stay correct.
        let max_nc = ((2 * n).max(27) as f64).cbrt().floor() as usize;
        let nc = ((l / rc).floor() as usize).clamp(1, max_nc.min(1 << 10));
        let mut pairs = Vec::with_capacity(4 * n);
        if nc < 3 {
            for i in 0..n {
                for j in i + 1..n {
                    push_if_near(pack, i, j, rc, &mut pairs);
                }
            }
        } else {
            search_cells(pack, nc, rc, &mut pairs);
        }
        pairs.sort_unstable_by(|p, q| {
            p.gap
                .total_cmp(&q.gap)
                .then(p.i.cmp(&q.i))
                .then(p.j.cmp(&q.j))
        });
        Ok(NeighborList {
            cap,
            n_grains: n,
            pairs,
        })
    }

    /// Number of pairs within bonding range `h` (in R, see [`within_range`]); `h` above the
    /// cap is clamped to it.
    pub fn count_within(&self, h: f64) -> usize {
        let h = h.min(self.cap);
        self.pairs.partition_point(|p| within_range(p.gap, h))
    }

    /// Number of contacts (pairs with gap ≤ 0).
    pub fn n_contacts(&self) -> usize {
        self.pairs.partition_point(|p| p.gap <= 0.0)
    }

    /// Coordination number z(h) = 2 #{pairs within range h} / N over all grains (no
    /// pruning), h in R (paper Fig. 5a plots it against h0 in d).
    pub fn z_at(&self, h: f64) -> f64 {
        if self.n_grains == 0 {
            0.0
        } else {
            2.0 * self.count_within(h) as f64 / self.n_grains as f64
        }
    }

    /// z(h) sampled at each of `hs` (in R).
    pub fn z_curve(&self, hs: &[f64]) -> Vec<f64> {
        hs.iter().map(|&h| self.z_at(h)).collect()
    }

    /// Largest overlap −min(gap) over all pairs, in R (0 if no pair overlaps).
    pub fn max_overlap(&self) -> f64 {
        self.pairs.first().map_or(0.0, |p| (-p.gap).max(0.0))
    }
}

/// Half-stencil offsets: the cell itself and 13 of its 26 neighbours, so that every
/// unordered pair of cells is visited once (requires ≥ 3 cells per side).
const HALF_STENCIL: [[usize; 3]; 13] = {
    let mut out = [[0usize; 3]; 13];
    let mut k = 0;
    let mut dx = 0;
    while dx < 3 {
        let mut dy = 0;
        while dy < 3 {
            let mut dz = 0;
            while dz < 3 {
                // Offsets −1, 0, +1 encoded as 0, 1, 2; keep those lexicographically > (0,0,0).
                let code = (dx * 3 + dy) * 3 + dz;
                if code > 13 {
                    out[k] = [dx, dy, dz];
                    k += 1;
                }
                dz += 1;
            }
            dy += 1;
        }
        dx += 1;
    }
    out
};

/// Cell-list search with `nc` ≥ 3 cells per side: grains sorted by cell (counting sort) so
/// that each cell's grains are contiguous, then each cell against itself and its half stencil.
fn search_cells(pack: &Pack, nc: usize, rc: f64, pairs: &mut Vec<NeighborPair>) {
    let n = pack.n();
    let s = nc as f64 / pack.cell;
    let cell_of = |p: &[f64; 3]| p.map(|x| ((x * s) as usize).min(nc - 1));
    let index = |c: [usize; 3]| (c[0] * nc + c[1]) * nc + c[2];
    let mut start = vec![0u32; nc * nc * nc + 1];
    let cells: Vec<[usize; 3]> = pack.positions.iter().map(cell_of).collect();
    for c in &cells {
        start[index(*c) + 1] += 1;
    }
    for k in 1..start.len() {
        start[k] += start[k - 1];
    }
    let mut fill = start.clone();
    let mut order = vec![0u32; n];
    for (g, c) in cells.iter().enumerate() {
        let k = index(*c);
        order[fill[k] as usize] = g as u32;
        fill[k] += 1;
    }
    let members = |k: usize| &order[start[k] as usize..start[k + 1] as usize];
    for cx in 0..nc {
        for cy in 0..nc {
            for cz in 0..nc {
                let own = members(index([cx, cy, cz]));
                for (a, &i) in own.iter().enumerate() {
                    for &j in &own[a + 1..] {
                        push_if_near(pack, i as usize, j as usize, rc, pairs);
                    }
                }
                for o in HALF_STENCIL {
                    let nb = [
                        (cx + o[0] + nc - 1) % nc,
                        (cy + o[1] + nc - 1) % nc,
                        (cz + o[2] + nc - 1) % nc,
                    ];
                    for &i in own {
                        for &j in members(index(nb)) {
                            push_if_near(pack, i as usize, j as usize, rc, pairs);
                        }
                    }
                }
            }
        }
    }
}

fn push_if_near(pack: &Pack, i: usize, j: usize, rc: f64, out: &mut Vec<NeighborPair>) {
    let (i, j) = if i < j { (i, j) } else { (j, i) };
    let b = pack.branch(i, j);
    let r2 = b[0] * b[0] + b[1] * b[1] + b[2] * b[2];
    if r2 < rc * rc {
        out.push(NeighborPair {
            i: i as u32,
            j: j as u32,
            gap: r2.sqrt() - 2.0,
            branch: b,
        });
    }
}
