//! Picture data from the engine: z(h) and the traction under a bond as the engine computes
//! them, sampled for the screen; the k_n histogram of the network statistics and a slice of
//! the pack as the canvas draws them.

use crate::bond::report::{BondQuery, report};
use crate::bond::{BondModelKind, coating_radius_contact};
use crate::network::Morphology;
use crate::network::{BondNetwork, NetworkStats};
use crate::pack::Pack;
use crate::scenario::{BondTraction, ForceView, NetworkView, Scenario};
use crate::tui::worker::compute::{BondPane, ForceBond, ForceSlice, Histogram, Slice};

/// Points of the z(h) curve, h/d from 0 to 0.2 (the h0 slider's range).
const Z_POINTS: usize = 41;
/// Rings of the slab solve behind the pressure picture (a picture, not a stiffness:
/// 40 rings resolve the profile to well under a pixel).
pub const PRESSURE_RINGS: usize = 40;

/// z(h): coordination number against bonding range h/d (Fig. 5a), all grains, at
/// 41 ranges over the h0 slider's.
pub fn z_of_h(view: &NetworkView) -> Vec<(f64, f64)> {
    let hs: Vec<f64> = (0..Z_POINTS)
        .map(|i| 0.2 * i as f64 / (Z_POINTS - 1) as f64)
        .collect();
    view.z_of_h(&hs)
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

/// The force slice of `view`: the cemented bonds between two grains whose centres lie
/// within one radius of the plane z = L/2 (the grains the slice picture cuts), each with
/// its f_n over ⟨|f_n|⟩ of the whole network.
pub fn force_slice(view: &ForceView) -> ForceSlice {
    let pack = &view.pack;
    let set = &view.cemented;
    let z0 = 0.5 * pack.cell;
    let near = |g: u32| {
        let mut d = pack.positions[g as usize][2] - z0;
        d -= pack.cell * (d / pack.cell).round();
        d.abs() < 1.0
    };
    let n = set.forces.len().max(1) as f64;
    let mean = set.forces.iter().map(|f| f.f_n.abs()).sum::<f64>() / n;
    let bonds = set
        .network
        .bonds
        .iter()
        .zip(&set.forces)
        .filter(|(b, _)| near(b.i) && near(b.j))
        .map(|(b, f)| {
            let p = pack.positions[b.i as usize];
            ForceBond {
                segment: [p[0], p[1], p[0] + b.branch[0], p[1] + b.branch[1]],
                f: if mean > 0.0 { f.f_n / mean } else { 0.0 },
            }
        })
        .collect();
    ForceSlice {
        cell: pack.cell,
        z: z0,
        grains: (0..pack.n() as u32).filter(|&g| near(g)).count(),
        bonds,
    }
}

/// The bond pane of `s` with bond model `model`: α = a/R (a₀ of eq. 15 for a coating), the
/// material numbers and the model's stiffness ratios at a point contact (γ = 0), read from
/// the engine's bond report ([`crate::bond::report::report`], the numbers of `cempack
/// bond`); `None` when that report refuses the inputs.
pub fn bond_pane(s: &Scenario, model: BondModelKind) -> Option<BondPane> {
    let alpha = match s.morphology {
        Morphology::Bridging { alpha, .. } => alpha,
        Morphology::Coating { delta } => coating_radius_contact(delta),
    };
    let q = BondQuery {
        alpha,
        gamma: Some(0.0),
        b_over_a: None,
        c0: s.c0,
        materials: s.materials,
    };
    let r = report(model, model.build().as_ref(), &q).ok()?;
    Some(BondPane {
        model: r.model,
        alpha: r.alpha,
        lambda_n: r.lambda_n,
        lambda_t_eff: r.lambda_t_eff,
        beta_n: r.beta_n,
        beta_t: r.beta_t,
        kn_over_knr: r.kn_over_knr,
        kt_over_ktr: r.kt_over_ktr,
        extrapolated: r.extrapolated,
    })
}

/// Normal traction p(ρ) under a bond of the scenario's radius at a point contact (γ = 0),
/// on the engine's slab solver of [`PRESSURE_RINGS`] rings, made on first use.
pub fn pressure(cache: &mut Option<BondTraction>, s: &Scenario) -> Vec<(f64, f64)> {
    cache
        .get_or_insert_with(|| BondTraction::new(PRESSURE_RINGS))
        .at_contact(s)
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
