//! Statistics of a bond network: what `cempack network --json` prints and what the paper
//! plots (Figs. 5, 7, 8; section 3.2).

use super::{Bond, BondNetwork};
use crate::pack::NeighborList;
use serde::Serialize;

/// Histogram with equal bins over [lo, hi].
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Histogram {
    /// Lower edge of the first bin (same unit as the data).
    pub lo: f64,
    /// Upper edge of the last bin.
    pub hi: f64,
    /// Count in each bin.
    pub counts: Vec<usize>,
}

impl Histogram {
    /// `bins` equal bins from the minimum to the maximum of `values` (one bin if all equal).
    pub fn of(values: impl Iterator<Item = f64> + Clone, bins: usize) -> Histogram {
        let (lo, hi) = values
            .clone()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            });
        if !lo.is_finite() {
            return Histogram {
                lo: 0.0,
                hi: 0.0,
                counts: vec![0; bins],
            };
        }
        let mut counts = vec![0; bins.max(1)];
        let w = (hi - lo) / counts.len() as f64;
        for v in values {
            let k = if w > 0.0 { ((v - lo) / w) as usize } else { 0 };
            counts[k.min(bins.max(1) - 1)] += 1;
        }
        Histogram { lo, hi, counts }
    }
}

/// Mean, standard deviation and histogram of one stiffness, in its internal unit.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Distribution {
    pub mean: f64,
    /// Population standard deviation.
    pub std: f64,
    pub min: f64,
    pub max: f64,
    pub histogram: Histogram,
}

impl Distribution {
    /// Statistics of `values` with a 20-bin histogram.
    pub fn of(values: impl Iterator<Item = f64> + Clone) -> Distribution {
        let n = values.clone().count().max(1) as f64;
        let mean = values.clone().sum::<f64>() / n;
        let var = values.clone().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
        let histogram = Histogram::of(values.clone(), 20);
        Distribution {
            mean,
            std: var.sqrt(),
            min: histogram.lo,
            max: histogram.hi,
            histogram,
        }
    }
}

/// Everything known about a built network. Keys of `cempack network --json`.
///
/// `C` is the type of the counts: `usize` for one network; a report averaged over samples
/// holds their means (see `scenario::Count`).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct NetworkStats<C = usize> {
    /// Grains in the pack, N.
    pub n_grains: C,
    /// Grains on the main cluster after pruning.
    pub n_kept: C,
    /// Rattler fraction of the contact network before cementation (section 3.1).
    pub x0: f64,
    /// Fraction removed by pruning the cemented network (section 3.2).
    pub x1: f64,
    /// z = 2 N_bonds / N after pruning (section 3.2).
    pub z: f64,
    /// z* = z / (1 − x₁).
    pub z_star: f64,
    /// Contact coordination before cementation, 2 N_contacts / N (all contacts, no pruning).
    pub z_c: f64,
    /// Coordination of all bonds before pruning, z(h0) or z(2Δ) (Fig. 5a).
    pub z_unpruned: f64,
    /// Bonds after pruning.
    pub n_bonds: C,
    /// Of which at precompressed contacts …
    pub n_contact_bonds: C,
    /// … and across gaps.
    pub n_gap_bonds: C,
    /// Contact bonds whose Hertz radius b exceeds the cement radius (rigid punch of radius b).
    pub n_b_exceeds_a: C,
    /// Bonds for which the bond model extrapolated.
    pub n_extrapolated: C,
    /// Saturation from the exact geometry of every bond (before pruning), dimensionless.
    pub saturation: f64,
    /// Saturation from Appendix B: (B.4) for bridging, S₀ of (B.6) for coating.
    pub saturation_appendix_b: f64,
    /// Bridging only: (B.1)+(B.2) with the gap integral from the actual gaps (no power law).
    pub saturation_appendix_b_direct: Option<f64>,
    /// Power law z(h) = z_c + A h^m of (B.3), h in R, fitted on this pack.
    pub power_law_m: Option<f64>,
    /// ⟨k_n⟩/(Ẽ_g R).
    pub kn_mean_egr: f64,
    /// ⟨k_t⟩/(Ẽ_g R).
    pub kt_mean_egr: f64,
    /// ⟨k_t⟩/⟨k_n⟩ (Fig. 8).
    pub kt_over_kn: f64,
    /// ⟨k_n r²⟩ / (4R² ⟨k_n⟩), r = branch length: 1 if all bonds were at r = 2R (section 3.4).
    pub kn_r2_ratio: f64,
    /// Same for k_t.
    pub kt_r2_ratio: f64,
    /// Distribution of k_n, Ẽ_g R.
    pub kn: Distribution,
    /// Distribution of k_t, Ẽ_g R.
    pub kt: Distribution,
    /// Mean bond radius ⟨a⟩ after the b ≥ a rule, R.
    pub a_mean: f64,
    /// Solid fraction Φ.
    pub phi: f64,
    /// Wall time of the build, ms.
    pub time_ms: f64,
}

impl<C: Copy> NetworkStats<C> {
    /// The same statistics with every count converted by `f`.
    pub fn map_counts<D>(self, f: impl Fn(C) -> D) -> NetworkStats<D> {
        NetworkStats {
            n_grains: f(self.n_grains),
            n_kept: f(self.n_kept),
            n_bonds: f(self.n_bonds),
            n_contact_bonds: f(self.n_contact_bonds),
            n_gap_bonds: f(self.n_gap_bonds),
            n_b_exceeds_a: f(self.n_b_exceeds_a),
            n_extrapolated: f(self.n_extrapolated),
            x0: self.x0,
            x1: self.x1,
            z: self.z,
            z_star: self.z_star,
            z_c: self.z_c,
            z_unpruned: self.z_unpruned,
            saturation: self.saturation,
            saturation_appendix_b: self.saturation_appendix_b,
            saturation_appendix_b_direct: self.saturation_appendix_b_direct,
            power_law_m: self.power_law_m,
            kn_mean_egr: self.kn_mean_egr,
            kt_mean_egr: self.kt_mean_egr,
            kt_over_kn: self.kt_over_kn,
            kn_r2_ratio: self.kn_r2_ratio,
            kt_r2_ratio: self.kt_r2_ratio,
            kn: self.kn,
            kt: self.kt,
            a_mean: self.a_mean,
            phi: self.phi,
            time_ms: self.time_ms,
        }
    }

    /// Every numeric value with its JSON key, counts through `count` (`None`: not defined
    /// for this network). The key order is the field order; `NetworkStats::map_scalars`
    /// takes the values back in the same order.
    pub fn scalars(&self, count: impl Fn(C) -> f64) -> Vec<(&'static str, Option<f64>)> {
        let c = |x: C| Some(count(x));
        vec![
            ("n_grains", c(self.n_grains)),
            ("n_kept", c(self.n_kept)),
            ("x0", Some(self.x0)),
            ("x1", Some(self.x1)),
            ("z", Some(self.z)),
            ("z_star", Some(self.z_star)),
            ("z_c", Some(self.z_c)),
            ("z_unpruned", Some(self.z_unpruned)),
            ("n_bonds", c(self.n_bonds)),
            ("n_contact_bonds", c(self.n_contact_bonds)),
            ("n_gap_bonds", c(self.n_gap_bonds)),
            ("n_b_exceeds_a", c(self.n_b_exceeds_a)),
            ("n_extrapolated", c(self.n_extrapolated)),
            ("saturation", Some(self.saturation)),
            ("saturation_appendix_b", Some(self.saturation_appendix_b)),
            (
                "saturation_appendix_b_direct",
                self.saturation_appendix_b_direct,
            ),
            ("power_law_m", self.power_law_m),
            ("kn_mean_egr", Some(self.kn_mean_egr)),
            ("kt_mean_egr", Some(self.kt_mean_egr)),
            ("kt_over_kn", Some(self.kt_over_kn)),
            ("kn_r2_ratio", Some(self.kn_r2_ratio)),
            ("kt_r2_ratio", Some(self.kt_r2_ratio)),
            ("a_mean", Some(self.a_mean)),
            ("phi", Some(self.phi)),
            ("time_ms", Some(self.time_ms)),
        ]
    }
}

/// Stiffness summaries of `bonds`: (kn, kt, ⟨k_n r²⟩/(4⟨k_n⟩), same for k_t, ⟨a⟩).
pub(crate) fn stiffness_summary(bonds: &[Bond]) -> (Distribution, Distribution, f64, f64, f64) {
    let kn = Distribution::of(bonds.iter().map(|b| b.kn));
    let kt = Distribution::of(bonds.iter().map(|b| b.kt));
    let r2 = |b: &Bond| b.branch.iter().map(|x| x * x).sum::<f64>();
    let n = bonds.len().max(1) as f64;
    let knr2 = bonds.iter().map(|b| b.kn * r2(b)).sum::<f64>() / n;
    let ktr2 = bonds.iter().map(|b| b.kt * r2(b)).sum::<f64>() / n;
    let a_mean = bonds.iter().map(|b| b.a).sum::<f64>() / n;
    let ratio = |x: f64, m: f64| if m > 0.0 { x / (4.0 * m) } else { 0.0 };
    let (rn, rt) = (ratio(knr2, kn.mean), ratio(ktr2, kt.mean));
    (kn, kt, rn, rt, a_mean)
}

/// z(h) of Fig. 5a sampled at `h0_d` (bonding ranges in units of d), all grains.
pub fn z_curve_d(neighbors: &NeighborList, h0_d: &[f64]) -> Vec<(f64, f64)> {
    h0_d.iter().map(|&h| (h, neighbors.z_at(2.0 * h))).collect()
}

/// Counts of contact and gap bonds in a network.
pub(crate) fn bond_kinds(net: &BondNetwork) -> (usize, usize) {
    let c = net
        .bonds
        .iter()
        .filter(|b| matches!(b.geometry, crate::bond::BondGeometry::Contact { .. }))
        .count();
    (c, net.bonds.len() - c)
}
