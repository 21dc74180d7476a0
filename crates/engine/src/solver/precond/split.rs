//! The row order that lets the symmetric Gauss–Seidel sweeps ([`crate::solver::precond::sgs`]) run on two
//! threads while staying one exact SGS sweep.
//!
//! The kept grains are cut into a slab A (0 ≤ x < q in the periodic cell) and the rest B.
//! The grains of A with a bond into B form the separator S; A' = A \ S then has no bond
//! to B. A slab of a periodic cell has two faces, so S is two layers of grains, S₁ at
//! x = 0 and S₂ at x = q, far enough apart to share no bond. Rows are ordered A', B, S₁,
//! S₂ (each in the breadth-first order of [`crate::solver::assembly::breadth_first_rows`], which
//! keeps neighbours close in memory). In that order the forward sweep of A' and of B
//! depend only on rows of their own part, so the two run side by side, then S₁ and S₂ side
//! by side; the backward sweep does S₁ ∥ S₂ first, then A' ∥ B. The sweep is the same
//! sequence of block updates on one thread or two: the result does not depend on the
//! thread count.
//!
//! The slab is chosen so that A' and B have about as many rows (S is about 10 % of the
//! rows of a 4000-grain pack). Any partition gives a valid order: S is built from the
//! bonds, not from the geometry, and the sweep checks that the parts are uncoupled
//! ([`crate::solver::precond::sgs::Sgs::with_parts`]).

use crate::network::BondNetwork;
use crate::solver::assembly::normal_and_lever;
use crate::solver::coarse::aggregates::tree_positions;
use crate::solver::kernels::BondOp;

/// Fewest rows for which the sweeps are split (below, a thread's share is too small to
/// pay for the hand-over; the operator uses the same bound).
pub const MIN_SPLIT_ROWS: usize = 512;

/// The rows `bfs` (pack grain of each row, breadth-first) reordered as A', B, S₁, S₂, with
/// the ends of A', B and S₁. Networks under [`MIN_SPLIT_ROWS`] rows keep `bfs` with every
/// end at the last row (one part).
pub fn sweep_order(net: &BondNetwork, bfs: Vec<usize>) -> (Vec<usize>, [usize; 3]) {
    let n = bfs.len();
    if n < MIN_SPLIT_ROWS {
        return (bfs, [n, n, n]);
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
    let part = slab_parts(&x, &bonds);
    let mut order = Vec::with_capacity(n);
    let mut ends = [0; 3];
    for (k, want) in [Part::A, Part::B, Part::S1, Part::S2]
        .into_iter()
        .enumerate()
    {
        order.extend((0..n).filter(|&r| part[r] == want).map(|r| bfs[r]));
        if k < 3 {
            ends[k] = order.len();
        }
    }
    (order, ends)
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Part {
    A,
    B,
    /// The separator's layer at the plane x = 0 (≡ the cell side) and at x = q.
    S1,
    S2,
}

/// The part of each row for a slab x < q: q first at the median, then moved so that A'
/// and B have about as many rows (|A| = (1 + s)/2 n with s the separator's share).
fn slab_parts(x: &[f64], bonds: &[BondOp]) -> Vec<Part> {
    let n = x.len();
    let mut sorted = x.to_vec();
    sorted.sort_by(f64::total_cmp);
    let mut share = 0.5;
    let mut part = Vec::new();
    for _ in 0..2 {
        let q = sorted[((share * n as f64) as usize).min(n - 1)];
        part = x
            .iter()
            .map(|&v| if v < q { Part::A } else { Part::B })
            .collect();
        // A grain of A bonded into B goes to the layer of the nearer plane.
        let layer = |v: f64| if v < 0.5 * q { Part::S1 } else { Part::S2 };
        for b in bonds {
            let (i, j) = (b.i as usize, b.j as usize);
            match (part[i], part[j]) {
                (Part::A, Part::B) => part[i] = layer(x[i]),
                (Part::B, Part::A) => part[j] = layer(x[j]),
                _ => {}
            }
        }
        let s = part
            .iter()
            .filter(|&&p| matches!(p, Part::S1 | Part::S2))
            .count() as f64
            / n as f64;
        share = 0.5 * (1.0 + s);
    }
    part
}
