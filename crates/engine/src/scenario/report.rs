//! The result of evaluating a scenario: the `cempack solve --json` object.
//!
//! Moduli are in Pa, velocities in m/s, ratios dimensionless. A value that was not computed
//! at the requested fidelity (or is undefined, e.g. K/K0 when K0 = 0) is `null`, never NaN.

use super::validity::Warning;
use crate::network::NetworkStats;
use crate::solver::SolverReport;
use serde::{Serialize, Serializer};

/// A count in a report: exact for one sample, the mean over several samples.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Count {
    Exact(usize),
    Mean(f64),
}

impl Default for Count {
    fn default() -> Self {
        Count::Exact(0)
    }
}

impl Count {
    /// The count as a number.
    pub fn value(self) -> f64 {
        match self {
            Count::Exact(n) => n as f64,
            Count::Mean(m) => m,
        }
    }
}

/// Everything computed for one sample (or, in [`Report`], the mean over samples).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct SampleValues {
    /// This sample's network statistics: the `cempack network --json` keys (z, z*, x1, …).
    #[serde(flatten)]
    pub network: NetworkStats<Count>,
    /// Bulk modulus K of the isotropic projection of the computed tensor, Pa.
    pub bulk_pa: Option<f64>,
    /// Shear modulus G of the isotropic projection, Pa.
    pub shear_pa: Option<f64>,
    /// Voigt estimates K^V, G^V of the network (eq. 19), Pa.
    pub bulk_voigt_pa: Option<f64>,
    pub shear_voigt_pa: Option<f64>,
    /// Reuss estimate K^R from the pre-cementation contact forces (eq. 20, corrected), Pa.
    pub bulk_reuss_pa: Option<f64>,
    /// Dvorkin-Nur K, G with the network's coordination z (docs/saturation.md), Pa; the
    /// saturation it used is named by `dn_saturation`.
    pub bulk_dn_pa: Option<f64>,
    pub shear_dn_pa: Option<f64>,
    /// Dvorkin-Nur K, G with the pack's contact coordination z_c instead, Pa.
    pub bulk_dn_zc_pa: Option<f64>,
    pub shear_dn_zc_pa: Option<f64>,
    /// Which saturation the Dvorkin-Nur values above used: "S0" for coating (the paper's
    /// choice, Appendix B: S ≈ S₀ of eq. B.6, bond radius a₀ from eq. 15), "S" for bridging
    /// (the exact pairwise `saturation`, scheme 1).
    pub dn_saturation: Option<String>,
    /// Bond radius α = a/R the Dvorkin-Nur values above used, dimensionless.
    pub dn_alpha: Option<f64>,
    /// Coating only, the labelled variant: Dvorkin-Nur K, G fed the exact `saturation`
    /// (scheme 2's α from S) instead of S₀, with z and with z_c, Pa.
    pub bulk_dn_exact_s_pa: Option<f64>,
    pub shear_dn_exact_s_pa: Option<f64>,
    pub bulk_dn_zc_exact_s_pa: Option<f64>,
    pub shear_dn_zc_exact_s_pa: Option<f64>,
    /// Coating only: α = a/R of the exact-S variant, dimensionless.
    pub dn_alpha_exact_s: Option<f64>,
    /// True cement saturation: the union of the bridges inside the pore space (overlapping
    /// bridges counted once), dimensionless; on request (docs/saturation.md).
    pub saturation_union: Option<f64>,
    /// Standard error of `saturation_union` (seeded Monte Carlo on overlapping bridges;
    /// 0 where no two bridges can meet), dimensionless.
    pub saturation_union_error: Option<f64>,
    /// Uncemented reference K0, G0 (Hertz-Mindlin contact network, same solver), Pa.
    pub bulk_uncemented_pa: Option<f64>,
    pub shear_uncemented_pa: Option<f64>,
    /// Stiff-cement reference K^rigid, G^rigid of Fig. 14 (the bond model with G_c = G_g,
    /// ν_c = 0.125), Pa; on request (`--rigid`).
    pub bulk_stiff_cement_pa: Option<f64>,
    pub shear_stiff_cement_pa: Option<f64>,
    /// Rigid-punch reference (k_n = Ẽ_g a, k_t = E*_g a, eqs. 7, 11), Pa; on request
    /// (`--rigid-punch`).
    pub bulk_rigid_punch_pa: Option<f64>,
    pub shear_rigid_punch_pa: Option<f64>,
    /// Deprecated aliases of `bulk_rigid_punch_pa`, `shear_rigid_punch_pa` (their values),
    /// kept for one release; Pa.
    pub bulk_rigid_pa: Option<f64>,
    pub shear_rigid_pa: Option<f64>,
    /// c0 sensitivity K1/K0c and G1/G0c (c0 = 1 vs c0 = 0, section 3.4.1); on request.
    pub k1_over_k0c: Option<f64>,
    pub g1_over_g0c: Option<f64>,
    /// Macroscopic Poisson ratio ν* = (3K − 2G)/(2(3K + G)).
    pub poisson: Option<f64>,
    /// G/K.
    pub g_over_k: Option<f64>,
    /// Distance of the tensor to its isotropic projection (Kelvin norm), dimensionless.
    pub anisotropy: Option<f64>,
    /// Full elastic tensor, Voigt order xx yy zz yz xz xy, engineering shear strains, Pa.
    pub elastic_tensor_pa: Option<[[f64; 6]; 6]>,
    /// K/K0, G/G0 (ratios to the uncemented reference).
    pub k_over_k0: Option<f64>,
    pub g_over_g0: Option<f64>,
    /// K/K^V, G/G^V (ratios to the Voigt estimates), K^R/K.
    pub k_over_kv: Option<f64>,
    pub g_over_gv: Option<f64>,
    pub kr_over_k: Option<f64>,
    /// P- and S-wave velocities from K, G and the dry density (docs/quantities.md), m/s.
    pub vp_m_s: Option<f64>,
    pub vs_m_s: Option<f64>,
}

/// Fill the ratio and velocity fields from the moduli (`density` in kg/m³).
pub fn derive(v: &mut SampleValues, density: f64) {
    let ratio = |a: Option<f64>, b: Option<f64>| match (a, b) {
        (Some(a), Some(b)) if b > 0.0 && a.is_finite() && b.is_finite() => Some(a / b),
        _ => None,
    };
    v.k_over_k0 = ratio(v.bulk_pa, v.bulk_uncemented_pa);
    v.g_over_g0 = ratio(v.shear_pa, v.shear_uncemented_pa);
    v.k_over_kv = ratio(v.bulk_pa, v.bulk_voigt_pa);
    v.g_over_gv = ratio(v.shear_pa, v.shear_voigt_pa);
    v.kr_over_k = ratio(v.bulk_reuss_pa, v.bulk_pa);
    v.g_over_k = ratio(v.shear_pa, v.bulk_pa);
    if let (Some(k), Some(g)) = (v.bulk_pa, v.shear_pa)
        && density > 0.0
    {
        v.vp_m_s = Some(((k + 4.0 * g / 3.0).max(0.0) / density).sqrt());
        v.vs_m_s = Some((g.max(0.0) / density).sqrt());
    }
}

impl SampleValues {
    /// Every optional scalar with its JSON key, in field order (the tensor aside): what a
    /// report averages over samples. A field added to [`SampleValues`] is added here too
    /// (a test compares this list with the serialised keys).
    pub fn scalars_mut(&mut self) -> [(&'static str, &mut Option<f64>); 37] {
        [
            ("bulk_pa", &mut self.bulk_pa),
            ("shear_pa", &mut self.shear_pa),
            ("bulk_voigt_pa", &mut self.bulk_voigt_pa),
            ("shear_voigt_pa", &mut self.shear_voigt_pa),
            ("bulk_reuss_pa", &mut self.bulk_reuss_pa),
            ("bulk_dn_pa", &mut self.bulk_dn_pa),
            ("shear_dn_pa", &mut self.shear_dn_pa),
            ("bulk_dn_zc_pa", &mut self.bulk_dn_zc_pa),
            ("shear_dn_zc_pa", &mut self.shear_dn_zc_pa),
            ("dn_alpha", &mut self.dn_alpha),
            ("bulk_dn_exact_s_pa", &mut self.bulk_dn_exact_s_pa),
            ("shear_dn_exact_s_pa", &mut self.shear_dn_exact_s_pa),
            ("bulk_dn_zc_exact_s_pa", &mut self.bulk_dn_zc_exact_s_pa),
            ("shear_dn_zc_exact_s_pa", &mut self.shear_dn_zc_exact_s_pa),
            ("dn_alpha_exact_s", &mut self.dn_alpha_exact_s),
            ("saturation_union", &mut self.saturation_union),
            ("saturation_union_error", &mut self.saturation_union_error),
            ("bulk_uncemented_pa", &mut self.bulk_uncemented_pa),
            ("shear_uncemented_pa", &mut self.shear_uncemented_pa),
            ("bulk_stiff_cement_pa", &mut self.bulk_stiff_cement_pa),
            ("shear_stiff_cement_pa", &mut self.shear_stiff_cement_pa),
            ("bulk_rigid_punch_pa", &mut self.bulk_rigid_punch_pa),
            ("shear_rigid_punch_pa", &mut self.shear_rigid_punch_pa),
            ("bulk_rigid_pa", &mut self.bulk_rigid_pa),
            ("shear_rigid_pa", &mut self.shear_rigid_pa),
            ("k1_over_k0c", &mut self.k1_over_k0c),
            ("g1_over_g0c", &mut self.g1_over_g0c),
            ("poisson", &mut self.poisson),
            ("g_over_k", &mut self.g_over_k),
            ("anisotropy", &mut self.anisotropy),
            ("k_over_k0", &mut self.k_over_k0),
            ("g_over_g0", &mut self.g_over_g0),
            ("k_over_kv", &mut self.k_over_kv),
            ("g_over_gv", &mut self.g_over_gv),
            ("kr_over_k", &mut self.kr_over_k),
            ("vp_m_s", &mut self.vp_m_s),
            ("vs_m_s", &mut self.vs_m_s),
        ]
    }

    /// The values of [`SampleValues::scalars_mut`], same keys and order.
    pub fn scalars(&self) -> Vec<(&'static str, Option<f64>)> {
        let mut v = self.clone();
        v.scalars_mut().into_iter().map(|(k, x)| (k, *x)).collect()
    }
}

/// Mean, standard deviation and count of one value over samples.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stat {
    pub mean: f64,
    /// Sample standard deviation (n − 1 denominator; 0 for one value).
    pub std: f64,
    pub n: usize,
}

impl Stat {
    /// Statistics of `x` (`None` when empty).
    pub fn of(x: &[f64]) -> Option<Stat> {
        if x.is_empty() {
            return None;
        }
        let n = x.len() as f64;
        let mean = x.iter().sum::<f64>() / n;
        let std = if x.len() > 1 {
            (x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / (n - 1.0)).sqrt()
        } else {
            0.0
        };
        Some(Stat {
            mean,
            std,
            n: x.len(),
        })
    }

    /// Statistics of values that may be undefined: `None` if any is (or none is given).
    pub fn of_all(x: impl IntoIterator<Item = Option<f64>>) -> Option<Stat> {
        let x: Option<Vec<f64>> = x.into_iter().collect();
        Stat::of(&x?)
    }
}

/// The statistics over samples of every averaged value, by JSON key; serialised as the
/// standard deviations `<key>_std` (the means are the report's values).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Spread(pub Vec<(&'static str, Stat)>);

impl Spread {
    /// The statistics of the value with JSON key `key`, if it was averaged.
    pub fn get(&self, key: &str) -> Option<Stat> {
        self.0.iter().find(|(k, _)| *k == key).map(|(_, s)| *s)
    }
}

impl Serialize for Spread {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = s.serialize_map(Some(self.0.len()))?;
        for (k, st) in &self.0 {
            m.serialize_entry(&format!("{k}_std"), &st.std)?;
        }
        m.end()
    }
}

/// The report of one evaluation.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Report {
    /// One sample's values, or the means over the samples.
    #[serde(flatten)]
    pub values: SampleValues,
    /// Statistics over the samples (empty for one sample); the `<key>_std` keys.
    #[serde(flatten)]
    pub std: Spread,
    /// "instant", "one-sample" or "all-samples".
    pub fidelity: String,
    /// Number of samples averaged.
    pub n_samples: usize,
    /// Sample indices used.
    pub samples: Vec<usize>,
    /// The cemented solve (summed times and worst residual over samples); absent at the
    /// instant fidelity.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub solver: Option<SolverReport>,
    /// Per-sample values when several samples were averaged.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub per_sample: Vec<SampleValues>,
    /// Explanations (zero moduli, non-convergence, …).
    pub notes: Vec<String>,
    /// Statistics of the bond forces under one load, when asked for
    /// ([`super::Engine::set_bond_forces`]): per unit strain of the load, in N.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bond_forces: Option<crate::mechanics::ForceReport>,
    /// Values outside the range their model holds in, each with its rule, the keys it
    /// concerns and the reason ([`super::validity`]).
    pub warnings: Vec<Warning>,
    /// Over several samples, how each value was combined where it is not a plain mean (a
    /// sum, a maximum, the first sample's) and the estimator of the `<key>_std` spreads;
    /// absent for one sample ([`super::Aggregation`]).
    #[serde(skip_serializing_if = "super::Aggregation::is_empty")]
    pub aggregation: super::Aggregation,
    /// The SHA-256 of each pack evaluated, in `samples` order. Not a key of the report
    /// itself: clients print it in their provenance.
    #[serde(skip)]
    pub packs: Vec<crate::pack::PackDigest>,
}

impl Report {
    /// The statistics over the averaged samples of the value `get` reads from one sample's
    /// values: a spread found by its field, not by its JSON key (the same numbers as the
    /// `<key>_std` entries of [`Report::std`]). `None` for one sample, or when a sample
    /// lacks the value.
    pub fn stat(&self, get: impl Fn(&SampleValues) -> Option<f64>) -> Option<Stat> {
        if self.per_sample.len() < 2 {
            return None;
        }
        Stat::of_all(self.per_sample.iter().map(get))
    }
}

/// Mean and statistics of every numeric value over `samples` (a value undefined in any
/// sample is undefined in the mean, with no statistics); the tensor is averaged entry by
/// entry; the stiffness distributions are the first sample's.
pub fn aggregate(samples: &[SampleValues]) -> (SampleValues, Spread) {
    let Some(first) = samples.first() else {
        return (SampleValues::default(), Spread::default());
    };
    let nets: Vec<&NetworkStats<Count>> = samples.iter().map(|s| &s.network).collect();
    let mut spread = network_spread(&nets);
    let mut mean = SampleValues {
        network: mean_network(&nets),
        ..first.clone()
    };
    let all: Vec<Vec<(&'static str, Option<f64>)>> =
        samples.iter().map(SampleValues::scalars).collect();
    for (k, (key, slot)) in mean.scalars_mut().into_iter().enumerate() {
        let st = Stat::of_all(all.iter().map(|s| s[k].1));
        *slot = st.map(|s| s.mean);
        if let Some(st) = st {
            spread.push((key, st));
        }
    }
    mean.elastic_tensor_pa = mean_tensor(samples);
    (mean, Spread(spread))
}

/// Mean and sample standard deviation (n − 1) of every network statistic over `nets`
/// (`cempack network --samples all`); counts become [`Count::Mean`], the stiffness
/// distributions are the first network's. One network: itself, with no spread.
pub fn aggregate_networks(nets: &[NetworkStats<Count>]) -> (NetworkStats<Count>, Spread) {
    match nets {
        [] => (NetworkStats::default(), Spread::default()),
        [one] => (one.clone(), Spread::default()),
        _ => {
            let refs: Vec<&NetworkStats<Count>> = nets.iter().collect();
            (mean_network(&refs), Spread(network_spread(&refs)))
        }
    }
}

/// The statistics over `nets` of each network scalar defined in all of them, by JSON key.
fn network_spread(nets: &[&NetworkStats<Count>]) -> Vec<(&'static str, Stat)> {
    let per_key: Vec<Vec<(&'static str, Option<f64>)>> =
        nets.iter().map(|n| n.scalars(Count::value)).collect();
    let mut spread = Vec::new();
    for (k, (key, _)) in per_key[0].iter().enumerate() {
        if let Some(st) = Stat::of_all(per_key.iter().map(|s| s[k].1)) {
            spread.push((*key, st));
        }
    }
    spread
}

/// Entry-by-entry mean of the tensors (`None` if a sample has none).
fn mean_tensor(samples: &[SampleValues]) -> Option<[[f64; 6]; 6]> {
    let ts: Vec<[[f64; 6]; 6]> = samples
        .iter()
        .map(|s| s.elastic_tensor_pa)
        .collect::<Option<_>>()?;
    let mut out = [[0.0; 6]; 6];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            let v: Vec<f64> = ts.iter().map(|t| t[i][j]).collect();
            *x = Stat::of(&v)?.mean;
        }
    }
    Some(out)
}

/// Means of the network statistics (counts become [`Count::Mean`]); the stiffness
/// distributions are the first network's.
fn mean_network(n: &[&NetworkStats<Count>]) -> NetworkStats<Count> {
    let m = |x: Vec<f64>| Stat::of(&x).map_or(f64::NAN, |s| s.mean);
    let f = |g: fn(&NetworkStats<Count>) -> f64| m(n.iter().map(|x| g(x)).collect());
    let c = |g: fn(&NetworkStats<Count>) -> Count| {
        Count::Mean(m(n.iter().map(|x| g(x).value()).collect()))
    };
    let o = |g: fn(&NetworkStats<Count>) -> Option<f64>| {
        Stat::of_all(n.iter().map(|x| g(x))).map(|s| s.mean)
    };
    NetworkStats {
        n_grains: c(|x| x.n_grains),
        n_kept: c(|x| x.n_kept),
        x0: f(|x| x.x0),
        x1: f(|x| x.x1),
        z: f(|x| x.z),
        z_star: f(|x| x.z_star),
        z_c: f(|x| x.z_c),
        z_unpruned: f(|x| x.z_unpruned),
        n_bonds: c(|x| x.n_bonds),
        n_contact_bonds: c(|x| x.n_contact_bonds),
        n_gap_bonds: c(|x| x.n_gap_bonds),
        n_b_exceeds_a: c(|x| x.n_b_exceeds_a),
        n_extrapolated: c(|x| x.n_extrapolated),
        saturation: f(|x| x.saturation),
        saturation_appendix_b: f(|x| x.saturation_appendix_b),
        saturation_appendix_b_direct: o(|x| x.saturation_appendix_b_direct),
        power_law_m: o(|x| x.power_law_m),
        kn_mean_egr: f(|x| x.kn_mean_egr),
        kt_mean_egr: f(|x| x.kt_mean_egr),
        kt_over_kn: f(|x| x.kt_over_kn),
        kn_r2_ratio: f(|x| x.kn_r2_ratio),
        kt_r2_ratio: f(|x| x.kt_r2_ratio),
        kn: n[0].kn.clone(),
        kt: n[0].kt.clone(),
        a_mean: f(|x| x.a_mean),
        phi: f(|x| x.phi),
        time_ms: f(|x| x.time_ms),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn aggregate_gives_means_stds_and_tensor_means() {
        let mut a = SampleValues {
            bulk_pa: Some(1.0),
            shear_pa: Some(2.0),
            elastic_tensor_pa: Some([[1.0; 6]; 6]),
            ..SampleValues::default()
        };
        a.network.z = 4.0;
        a.network.n_bonds = Count::Exact(3);
        let mut b = a.clone();
        b.bulk_pa = Some(3.0);
        b.shear_pa = None;
        b.elastic_tensor_pa = Some([[3.0; 6]; 6]);
        b.network.z = 6.0;
        b.network.n_bonds = Count::Exact(4);
        let (m, s) = aggregate(&[a, b]);
        assert_eq!(m.bulk_pa, Some(2.0));
        assert_eq!(m.shear_pa, None, "null in one sample is null in the mean");
        assert!(
            s.get("shear_pa").is_none(),
            "no statistics for an undefined value"
        );
        assert_eq!(m.elastic_tensor_pa.unwrap()[2][3], 2.0);
        assert_eq!(m.network.z, 5.0);
        assert_eq!(m.network.n_bonds, Count::Mean(3.5));
        let sd = s.get("bulk_pa").unwrap().std;
        assert!((sd - 2f64.sqrt()).abs() < 1e-12, "{sd}");
        assert_eq!(s.get("z").unwrap().n, 2);
    }

    #[test]
    fn a_spread_found_by_its_field_is_the_one_of_its_key() {
        let samples: Vec<SampleValues> = (0..4)
            .map(|i| {
                let x = f64::from(i);
                let mut v = SampleValues {
                    bulk_pa: Some(1.0e9 + 3.0e7 * x * x),
                    poisson: Some(0.1 + 0.01 * x),
                    ..SampleValues::default()
                };
                v.network.z = 5.0 + 0.1 * x;
                v.network.n_extrapolated = Count::Exact(i as usize);
                v
            })
            .collect();
        let (values, std) = aggregate(&samples);
        let r = Report {
            values,
            std,
            n_samples: samples.len(),
            per_sample: samples,
            ..Report::default()
        };
        for (k, (key, _)) in SampleValues::default().scalars().iter().enumerate() {
            assert_eq!(r.stat(|v| v.scalars()[k].1), r.std.get(key), "{key}");
        }
        let net = |v: &SampleValues| v.network.scalars(Count::value);
        for (k, (key, _)) in net(&r.values).iter().enumerate() {
            assert_eq!(r.stat(|v| net(v)[k].1), r.std.get(key), "{key}");
        }
        assert!(r.stat(|v| v.bulk_pa).unwrap().std > 0.0);
        let one = Report {
            per_sample: Vec::new(),
            ..r.clone()
        };
        assert_eq!(one.stat(|v| v.bulk_pa), None, "no spread for one sample");
    }

    #[test]
    fn derived_ratios_are_null_not_nan_when_undefined() {
        let mut v = SampleValues {
            bulk_pa: Some(0.0),
            shear_pa: Some(0.0),
            bulk_uncemented_pa: Some(0.0),
            bulk_voigt_pa: Some(2.0),
            ..SampleValues::default()
        };
        derive(&mut v, 2000.0);
        assert_eq!(v.k_over_k0, None);
        assert_eq!(v.g_over_k, None);
        assert_eq!(v.k_over_kv, Some(0.0));
        assert_eq!(v.vs_m_s, Some(0.0));
    }
}
