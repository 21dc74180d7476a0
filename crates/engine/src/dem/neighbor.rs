//! Verlet pair list with skin, built from cell lists, in a periodic cubic cell that may be
//! strained affinely (all lengths in R).
//!
//! The list holds every pair closer than `range + skin` at build time. It stays valid while
//! 2 max_i |u_i| + (range + skin)(1 − λ) < skin, where u_i is grain i's non-affine
//! displacement since the build and λ = L/L_build the affine stretch (λ < 1 in compression).

use super::contact::History;
use rayon::prelude::*;

/// One candidate pair of the Verlet list and its contact history.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Pair {
    /// Grain indices, i < j.
    pub i: u32,
    pub j: u32,
    /// Tangential history (see [`History`]).
    pub hist: History,
    /// Capillary bridge present (protocol L only).
    pub bridge: bool,
}

/// Minimum-image component for |x| < 1.5 L.
#[inline]
pub fn min_image(mut x: f64, l: f64) -> f64 {
    let half = 0.5 * l;
    if x > half {
        x -= l;
    } else if x < -half {
        x += l;
    }
    x
}

/// Build the sorted pair list (i < j, ordered by i then j) of pairs with centre distance
/// < `cutoff` in a periodic cube of side `l`. Positions must lie in [0, l).
pub fn build_pairs(pos: &[[f64; 3]], l: f64, cutoff: f64) -> Vec<(u32, u32)> {
    let n = pos.len();
    let nb = (l / cutoff).floor() as usize;
    let c2 = cutoff * cutoff;
    if nb < 3 {
        let mut out = Vec::with_capacity(n * 8);
        // Small cell: all pairs, minimum image.
        for i in 0..n {
            for j in i + 1..n {
                if dist2(pos[i], pos[j], l) < c2 {
                    out.push((i as u32, j as u32));
                }
            }
        }
        return out;
    }
    let bs = l / nb as f64;
    let cell_of = |p: [f64; 3]| -> [usize; 3] {
        let mut c = [0usize; 3];
        for k in 0..3 {
            c[k] = ((p[k] / bs) as usize).min(nb - 1);
        }
        c
    };
    // Counting sort of grains into bins.
    let idx = |c: [usize; 3]| (c[0] * nb + c[1]) * nb + c[2];
    let mut start = vec![0usize; nb * nb * nb + 1];
    let bins: Vec<usize> = pos.iter().map(|&p| idx(cell_of(p))).collect();
    for &b in &bins {
        start[b + 1] += 1;
    }
    for k in 0..nb * nb * nb {
        start[k + 1] += start[k];
    }
    let mut fill = start.clone();
    let mut members = vec![0u32; n];
    for (i, &b) in bins.iter().enumerate() {
        members[fill[b]] = i as u32;
        fill[b] += 1;
    }
    // The grains in consecutive ranges on the rayon pool's threads; each range's pairs in
    // (i, j) order, the ranges concatenated in order: the same list for any thread count.
    let range_pairs = |range: std::ops::Range<usize>| {
        let mut out = Vec::with_capacity(range.len() * 8);
        let mut js: Vec<u32> = Vec::with_capacity(64);
        for i in range {
            let c = cell_of(pos[i]);
            js.clear();
            for dx in [nb - 1, 0, 1] {
                for dy in [nb - 1, 0, 1] {
                    for dz in [nb - 1, 0, 1] {
                        let b = idx([(c[0] + dx) % nb, (c[1] + dy) % nb, (c[2] + dz) % nb]);
                        for &j in &members[start[b]..start[b + 1]] {
                            if (j as usize) > i && dist2(pos[i], pos[j as usize], l) < c2 {
                                js.push(j);
                            }
                        }
                    }
                }
            }
            js.sort_unstable();
            out.extend(js.iter().map(|&j| (i as u32, j)));
        }
        out
    };
    let k = if n >= 2048 {
        rayon::current_num_threads()
    } else {
        1
    };
    if k <= 1 {
        return range_pairs(0..n);
    }
    let ranges: Vec<std::ops::Range<usize>> = (0..k).map(|t| t * n / k..(t + 1) * n / k).collect();
    let parts: Vec<Vec<(u32, u32)>> = ranges.into_par_iter().map(range_pairs).collect();
    parts.concat()
}

/// Squared minimum-image distance.
#[inline]
pub fn dist2(a: [f64; 3], b: [f64; 3], l: f64) -> f64 {
    let mut s = 0.0;
    for k in 0..3 {
        let d = min_image(b[k] - a[k], l);
        s += d * d;
    }
    s
}

/// Rebuild `pairs` at the current positions, carrying over the history of pairs that were
/// already in the list (both lists are sorted by (i, j)).
pub fn rebuild(pairs: &mut Vec<Pair>, pos: &[[f64; 3]], l: f64, cutoff: f64) {
    let fresh = build_pairs(pos, l, cutoff);
    let mut out = Vec::with_capacity(fresh.len());
    let mut k = 0;
    for (i, j) in fresh {
        while k < pairs.len() && (pairs[k].i, pairs[k].j) < (i, j) {
            k += 1;
        }
        if k < pairs.len() && (pairs[k].i, pairs[k].j) == (i, j) {
            out.push(pairs[k]);
        } else {
            out.push(Pair {
                i,
                j,
                ..Pair::default()
            });
        }
    }
    *pairs = out;
}

/// The grains' order sorted by the cubic bin (side ≥ 2R) they lie in, bins in row-major order
/// (x slowest), stable within a bin. Grains close in space then have close indices, so the
/// pair loop reads the grain arrays nearly in order (LAMMPS sorts atoms for the same reason).
pub fn spatial_order(pos: &[[f64; 3]], l: f64) -> Vec<usize> {
    let nb = ((l / 2.0).floor() as usize).max(1);
    let bs = l / nb as f64;
    let bin = |x: f64| ((x / bs).max(0.0) as usize).min(nb - 1);
    let mut idx: Vec<usize> = (0..pos.len()).collect();
    idx.sort_by_key(|&i| {
        let p = pos[i];
        (bin(p[0]) * nb + bin(p[1])) * nb + bin(p[2])
    });
    idx
}
