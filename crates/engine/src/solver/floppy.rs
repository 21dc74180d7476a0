//! Floppy modes, percolation and regularisation helpers.
//!
//! Zero-energy modes of K: the 3 global translations (always), single grains spinning about
//! the line through their two contacts when angular stiffnesses vanish (c0 = 0), and whole
//! mechanisms of under-coordinated networks. None of them is excited by the strain loads, so
//! the stresses do not depend on how they are handled; see [`crate::solver::pcg`] and
//! [`crate::solver::direct`] for the two handlings, and [`add_shift`] for the optional regularisation.
//!
//! A network that does not wrap the periodic cell (an island) carries no macroscopic stress:
//! its fluctuations can undo any affine strain. [`percolation_dims`] detects that.

use crate::network::BondNetwork;
use crate::solver::assembly::{Block, BlockMatrix, System};

/// Number of independent lattice directions (0–3) in which the bond graph of the kept
/// grains wraps the periodic cell: the rank of the winding vectors of its cycles.
pub fn percolation_dims(net: &BondNetwork) -> usize {
    let n = net.n_grains;
    let l = net.cell;
    let mut adj: Vec<Vec<(usize, [f64; 3])>> = vec![Vec::new(); n];
    for b in &net.bonds {
        let (i, j) = (b.i as usize, b.j as usize);
        if i >= n || j >= n || !net.kept[i] || !net.kept[j] {
            continue;
        }
        adj[i].push((j, b.branch));
        adj[j].push((i, b.branch.map(|x| -x)));
    }
    let mut pos: Vec<Option<[f64; 3]>> = vec![None; n];
    let mut basis: Vec<[f64; 3]> = Vec::new();
    for start in 0..n {
        if pos[start].is_some() || adj[start].is_empty() {
            continue;
        }
        pos[start] = Some([0.0; 3]);
        let mut stack = vec![start];
        while let Some(g) = stack.pop() {
            let pg = pos[g].expect("visited");
            for &(h, r) in &adj[g] {
                let target = [pg[0] + r[0], pg[1] + r[1], pg[2] + r[2]];
                match pos[h] {
                    None => {
                        pos[h] = Some(target);
                        stack.push(h);
                    }
                    Some(ph) => {
                        let w = [0, 1, 2].map(|k| ((target[k] - ph[k]) / l).round());
                        if w.iter().any(|&v| v != 0.0) {
                            add_to_basis(&mut basis, w);
                        }
                    }
                }
            }
        }
        if basis.len() == 3 {
            break;
        }
    }
    basis.len()
}

/// Gram-Schmidt insertion of an integer winding vector.
fn add_to_basis(basis: &mut Vec<[f64; 3]>, w: [f64; 3]) {
    if basis.len() == 3 {
        return;
    }
    let mut v = w;
    for b in basis.iter() {
        let d: f64 = (0..3).map(|k| v[k] * b[k]).sum();
        for k in 0..3 {
            v[k] -= d * b[k];
        }
    }
    let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
    if norm > 1e-6 {
        basis.push(v.map(|x| x / norm));
    }
}

/// Mean diagonal entry of the given 6×6 diagonal blocks (Ẽ_g R or Ẽ_g R³ mixed).
pub fn mean_diagonal(blocks: &[Block]) -> f64 {
    if blocks.is_empty() {
        return 0.0;
    }
    blocks
        .iter()
        .map(|b| (0..6).map(|d| b[d * 7]).sum::<f64>())
        .sum::<f64>()
        / (6 * blocks.len()) as f64
}

/// Add `shift · mean(diag K)` to every diagonal entry (relative Tikhonov regularisation);
/// returns the absolute shift added.
pub fn add_shift(a: &mut BlockMatrix, shift: f64) -> f64 {
    if a.n == 0 {
        return 0.0;
    }
    let mean: f64 = a
        .diag
        .iter()
        .map(|&p| (0..6).map(|d| a.val[p][d * 7]).sum::<f64>())
        .sum::<f64>()
        / (6 * a.n) as f64;
    for &p in &a.diag {
        for d in 0..6 {
            a.val[p][d * 7] += shift * mean;
        }
    }
    shift * mean
}

/// Largest relative residual ‖b − Kx‖/‖b‖ over the 6 strain columns.
pub fn relative_residual(sys: &System, x: &[Block]) -> f64 {
    let mut r = vec![[0.0; 36]; sys.n()];
    sys.matrix().mul(x, &mut r);
    let mut rr = [0.0; 6];
    let mut bb = [0.0; 6];
    for (rg, bg) in r.iter().zip(&sys.rhs) {
        for d in 0..6 {
            for q in 0..6 {
                let e = bg[d * 6 + q] - rg[d * 6 + q];
                rr[q] += e * e;
                bb[q] += bg[d * 6 + q] * bg[d * 6 + q];
            }
        }
    }
    (0..6)
        .map(|q| {
            if bb[q] > 0.0 {
                (rr[q] / bb[q]).sqrt()
            } else {
                0.0
            }
        })
        .fold(0.0, f64::max)
}
