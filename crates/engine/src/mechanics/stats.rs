//! Statistics of the bond forces of one load: the distribution P(f/⟨f⟩) of the normal
//! forces, the fraction in tension, the share of the load the strongest bonds carry, and
//! the checks that the forces are those of the solve (stress, balance).

use super::{BondForce, Load, grain_balance, stress};
use crate::network::BondNetwork;
use crate::network::stats::Histogram;
use crate::units::Scales;
use serde::Serialize;

/// Width of the bins of [`ForceStats::f_n_histogram`], in units of ⟨|f_n|⟩: every histogram
/// has its edges on multiples of it, so that histograms of different networks overlay.
pub const BIN_WIDTH: f64 = 0.25;

/// Fraction of the bonds counted as "the strongest" in [`ForceStats::top10_share`].
const TOP: f64 = 0.1;

/// Statistics of the bond forces of one network under one load. Forces in N and moments
/// in N·m, per unit strain of the load; ratios dimensionless.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct ForceStats {
    /// Bonds (or contacts) counted.
    pub n_bonds: usize,
    /// Mean magnitude of the normal force ⟨|f_n|⟩, N per unit strain.
    pub mean_abs_f_n_n: f64,
    /// Largest |f_n| over ⟨|f_n|⟩, dimensionless.
    pub max_f_n_over_mean: f64,
    /// Fraction of bonds with f_n < 0 (tension in the cement; for uncemented contacts, an
    /// unloading increment), dimensionless.
    pub tension_fraction: f64,
    /// Share of Σ|f_n| carried by the 10 % of bonds with the largest |f_n|, dimensionless
    /// (0.1 if every bond carried the same force).
    pub top10_share: f64,
    /// Mean tangential force ⟨|f_t|⟩ over ⟨|f_n|⟩, dimensionless.
    pub f_t_over_f_n: f64,
    /// Mean twisting and rolling moments ⟨|M·n|⟩, ⟨|M_roll|⟩, N·m per unit strain (0
    /// without angular stiffness, c0 = 0 or uncemented contacts).
    pub mean_twist_nm: f64,
    pub mean_roll_nm: f64,
    /// The load's conjugate stress carried by the forces (p, τ or σ_m; [`Load::conjugate`]),
    /// Pa per unit strain: the load's modulus.
    pub load_stress_pa: f64,
    /// Largest net force on a grain over ⟨|f_n|⟩: the equilibrium residual, dimensionless.
    pub max_imbalance: f64,
    /// Counts of f_n/⟨|f_n|⟩ in bins of width [`BIN_WIDTH`] from `lo` to `hi` (signed:
    /// tension below 0): P(f/⟨f⟩) is count / (n_bonds × BIN_WIDTH).
    pub f_n_histogram: Histogram,
}

impl ForceStats {
    /// The statistics of `forces`, the bond forces of `net` under `load`, in SI with
    /// `scales`.
    pub fn of(net: &BondNetwork, forces: &[BondForce], load: Load, scales: &Scales) -> ForceStats {
        let n = forces.len();
        if n == 0 {
            return ForceStats::default();
        }
        let nf = n as f64;
        let mut abs: Vec<f64> = forces.iter().map(|f| f.f_n.abs()).collect();
        let sum: f64 = abs.iter().sum();
        let mean = sum / nf;
        abs.sort_by(|a, b| b.total_cmp(a));
        let top = ((TOP * nf).round() as usize).max(1);
        let top_sum: f64 = abs[..top].iter().sum();
        let ratio = |x: f64| if mean > 0.0 { x / mean } else { 0.0 };
        let sigma = stress(net, forces).0;
        let imbalance = grain_balance(net, forces)
            .iter()
            .map(|g| (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt())
            .fold(0.0, f64::max);
        let mean_of = |f: &dyn Fn(&BondForce) -> f64| forces.iter().map(f).sum::<f64>() / nf;
        let moment_nm = |m: f64| scales.force_n(m) * scales.radius_m;
        ForceStats {
            n_bonds: n,
            mean_abs_f_n_n: scales.force_n(mean),
            max_f_n_over_mean: ratio(abs[0]),
            tension_fraction: forces.iter().filter(|f| f.tension()).count() as f64 / nf,
            top10_share: if sum > 0.0 { top_sum / sum } else { 0.0 },
            f_t_over_f_n: ratio(mean_of(&|f| f.f_t_norm())),
            mean_twist_nm: moment_nm(mean_of(&|f| f.twist.abs())),
            mean_roll_nm: moment_nm(mean_of(&|f| f.roll_norm())),
            load_stress_pa: scales.modulus_pa(load.conjugate(&sigma)),
            max_imbalance: ratio(imbalance),
            f_n_histogram: normalised_histogram(forces.iter().map(|f| ratio(f.f_n))),
        }
    }

    /// P(f/⟨f⟩) at the centre of each bin: (centre, density) for the bins with a count.
    pub fn density(&self) -> Vec<(f64, f64)> {
        let n = self.n_bonds.max(1) as f64;
        self.f_n_histogram
            .counts
            .iter()
            .enumerate()
            .filter(|(_, c)| **c > 0)
            .map(|(k, &c)| {
                let centre = self.f_n_histogram.lo + (k as f64 + 0.5) * BIN_WIDTH;
                (centre, c as f64 / (n * BIN_WIDTH))
            })
            .collect()
    }
}

/// Counts of `x` in bins of width [`BIN_WIDTH`] whose edges are multiples of it.
fn normalised_histogram(x: impl Iterator<Item = f64> + Clone) -> Histogram {
    let (lo, hi) = x
        .clone()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return Histogram::default();
    }
    let first = (lo / BIN_WIDTH).floor() as i64;
    let last = ((hi / BIN_WIDTH).floor() as i64).max(first);
    let mut counts = vec![0; (last - first + 1) as usize];
    for v in x {
        let k = (v / BIN_WIDTH).floor() as i64 - first;
        counts[k.clamp(0, last - first) as usize] += 1;
    }
    Histogram {
        lo: first as f64 * BIN_WIDTH,
        hi: (last + 1) as f64 * BIN_WIDTH,
        counts,
    }
}

/// The `bond_forces` object of a report: the load, the force unit, and the statistics of
/// the cemented bonds and of the uncemented pack's contacts under the same strain.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ForceReport {
    /// The load's name ([`Load::name`]).
    pub load: String,
    /// The load's strain and normalisation, in words.
    pub strain: String,
    /// "N per unit strain": every force and moment is per unit strain of the load.
    pub force_unit: String,
    /// The sample whose forces these are.
    pub sample: usize,
    /// The cemented network's bonds.
    pub cemented: ForceStats,
    /// The uncemented pack's force-carrying contacts (Hertz-Mindlin, the K0, G0 network);
    /// absent when the uncemented reference was not computed.
    pub uncemented: Option<ForceStats>,
}

impl ForceReport {
    /// The report of `load` on `sample` from the two sets of statistics.
    pub fn new(
        load: Load,
        sample: usize,
        cemented: ForceStats,
        uncemented: Option<ForceStats>,
    ) -> ForceReport {
        ForceReport {
            load: load.name().into(),
            strain: load.description(),
            force_unit: "N per unit strain".into(),
            sample,
            cemented,
            uncemented,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bins_sit_on_multiples_of_the_width_and_count_everything() {
        let h = normalised_histogram([-0.3, 0.0, 0.1, 2.49, 2.5].into_iter());
        assert_eq!((h.lo, h.hi), (-0.5, 2.75));
        assert_eq!(h.counts.iter().sum::<usize>(), 5);
        assert_eq!(h.counts[0], 1, "-0.3 in [-0.5, -0.25)");
        assert_eq!(h.counts[2], 2, "0 and 0.1 in [0, 0.25)");
        assert_eq!(*h.counts.last().unwrap(), 1, "2.5 in [2.5, 2.75)");
    }
}
