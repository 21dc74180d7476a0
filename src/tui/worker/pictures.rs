//! Picture data from the engine's objects: z(h) from the neighbour list, the k_n histogram
//! from the network statistics, a slice of the pack, and the slab traction under a bond.

use crate::bond::slab::SlabSolver;
use crate::bond::{Shape, coating_radius_contact};
use crate::network::stats::z_curve_d;
use crate::network::{BondNetwork, Morphology, NetworkStats};
use crate::pack::{NeighborList, Pack};
use crate::scenario::Scenario;
use crate::tui::worker::compute::{Histogram, Slice};

/// Points of the z(h) curve, h/d from 0 to 0.2 (the h0 slider's range).
const Z_POINTS: usize = 41;
/// Rings of the slab solve behind the pressure picture (a picture, not a stiffness:
/// 40 rings resolve the profile to well under a pixel).
pub const PRESSURE_RINGS: usize = 40;

/// z(h): coordination number against bonding range h/d (Fig. 5a), all grains.
pub fn z_of_h(neighbors: &NeighborList) -> Vec<(f64, f64)> {
    let hs: Vec<f64> = (0..Z_POINTS)
        .map(|i| 0.2 * i as f64 / (Z_POINTS - 1) as f64)
        .collect();
    z_curve_d(neighbors, &hs)
}

/// The network's k_n histogram (in Ẽ_g R) as bin edges and counts.
pub fn kn_histogram(st: &NetworkStats) -> Histogram {
    let h = &st.kn.histogram;
    let n = h.counts.len().max(1);
    Histogram {
        edges: (0..=n)
            .map(|i| h.lo + (h.hi - h.lo) * i as f64 / n as f64)
            .collect(),
        counts: h.counts.iter().map(|&c| c as u64).collect(),
    }
}

/// The slice z = L/2: grains cut by the plane (circle of radius √(R² − dz²)) and the bonds
/// whose two grains are cut, drawn from grain i along the branch vector (minimum image).
pub fn slice(pack: &Pack, net: &BondNetwork) -> Slice {
    let z0 = 0.5 * pack.cell;
    let dz = |p: &[f64; 3]| {
        let mut d = p[2] - z0;
        d -= pack.cell * (d / pack.cell).round();
        d
    };
    let grains = pack
        .positions
        .iter()
        .filter_map(|p| {
            let d = dz(p);
            (d.abs() < 1.0).then(|| [p[0], p[1], (1.0 - d * d).sqrt()])
        })
        .collect();
    let cut = |g: u32| dz(&pack.positions[g as usize]).abs() < 1.0;
    let bonds = net
        .bonds
        .iter()
        .filter(|b| cut(b.i) && cut(b.j))
        .map(|b| {
            let p = pack.positions[b.i as usize];
            [p[0], p[1], p[0] + b.branch[0], p[1] + b.branch[1]]
        })
        .collect();
    Slice {
        cell: pack.cell,
        grains,
        bonds,
        z: z0,
    }
}

/// Normal traction p(ρ) under a bond of the scenario's radius at a point contact (γ = 0),
/// slab model of section 4, on a cached solver.
pub fn pressure(cache: &mut Option<SlabSolver>, s: &Scenario) -> Vec<(f64, f64)> {
    let alpha = match s.morphology {
        Morphology::Bridging { alpha, .. } => alpha,
        Morphology::Coating { delta } => coating_radius_contact(delta),
    };
    let beta = s.materials.beta_n(alpha);
    let solver = cache.get_or_insert_with(|| SlabSolver::new(PRESSURE_RINGS));
    let p = solver.traction(beta, Shape::Gamma(0.0));
    solver.mesh().nodes.iter().copied().zip(p).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pressure_profile_is_the_slab_traction_under_a_bond() {
        let p = pressure(&mut None, &Scenario::default());
        assert_eq!(p.len(), PRESSURE_RINGS);
        // ρ increases inside (0, 1) and the traction is compressive everywhere.
        assert!(p.windows(2).all(|w| w[0].0 < w[1].0) && p[0].0 > 0.0 && p[p.len() - 1].0 < 1.0);
        assert!(p.iter().all(|&(_, v)| v > 0.0));
    }
}
