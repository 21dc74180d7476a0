//! The z(h0), x₁(h0) curves of Fig. 5, from the cached candidate list (topology only).

use super::NetworkBuilder;
use crate::network::prune::{prune, removed_fraction};

/// One point of the z(h0), x₁(h0) curves of Fig. 5.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct CurvePoint {
    /// Bonding range h0, in d (for coating, 2Δ in d).
    pub h0_d: f64,
    /// 2 N_pairs(h < h0) / N, all grains.
    pub z_unpruned: f64,
    /// 2 N_bonds / N after pruning.
    pub z: f64,
    /// Fraction of grains removed by pruning.
    pub x1: f64,
    /// z / (1 − x₁).
    pub z_star: f64,
}

impl NetworkBuilder {
    /// Fig. 5: for each bonding range h0 (in d; 2Δ for coating), the coordination before
    /// pruning z(h0), and after pruning z, x₁ and z* (topology only, no stiffness).
    pub fn z_x1_curve(&self, h0_d: &[f64]) -> Vec<CurvePoint> {
        h0_d.iter()
            .map(|&h| {
                let count = self
                    .cands
                    .partition_point(|c| c.b.is_some() || c.gap < 2.0 * h);
                let edges: Vec<(u32, u32)> =
                    self.cands[..count].iter().map(|c| (c.i, c.j)).collect();
                let kept = prune(self.n_grains, &edges);
                let kept_bonds = edges
                    .iter()
                    .filter(|(i, j)| kept[*i as usize] && kept[*j as usize])
                    .count();
                let n = self.n_grains.max(1) as f64;
                let n_kept = kept.iter().filter(|&&k| k).count();
                CurvePoint {
                    h0_d: h,
                    z_unpruned: 2.0 * count as f64 / n,
                    z: 2.0 * kept_bonds as f64 / n,
                    x1: removed_fraction(&kept),
                    z_star: if n_kept > 0 {
                        2.0 * kept_bonds as f64 / n_kept as f64
                    } else {
                        0.0
                    },
                }
            })
            .collect()
    }
}
