//! The result of evaluating a scenario: the `cempack solve --json` object.
//!
//! Moduli are in Pa, velocities in m/s, ratios dimensionless. A value that was not computed
//! at the requested fidelity (or is undefined, e.g. K/K0 when K0 = 0) is `null`, never NaN.

use super::SolverReport;
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

/// Everything computed for one sample (or, in [`Report`], the mean over samples).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SampleValues {
    /// The `cempack network` keys of this sample's network (z, z*, x1, saturation, …).
    #[serde(flatten)]
    pub network: Map<String, Value>,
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
    /// P- and S-wave velocities from K, G and the dry density (PHYSICS-NOTES §5), m/s.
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

/// The report of one evaluation.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Report {
    /// One sample's values, or the means over the samples.
    #[serde(flatten)]
    pub values: SampleValues,
    /// Standard deviations over the samples, keyed `<key>_std` (only with several samples).
    #[serde(flatten)]
    pub std: Map<String, Value>,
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
    /// Explanations (zero moduli, extrapolated bonds, non-convergence, …).
    pub notes: Vec<String>,
}

/// Mean and standard deviation (n − 1 denominator; 0 for one sample) of every numeric field
/// over `samples`; arrays (the tensor) are averaged entry by entry, other values come from
/// the first sample. A field that is null in any sample is null in the mean.
pub fn aggregate(samples: &[SampleValues]) -> (SampleValues, Map<String, Value>) {
    let maps: Vec<Map<String, Value>> = samples
        .iter()
        .map(|s| match serde_json::to_value(s) {
            Ok(Value::Object(m)) => m,
            _ => Map::new(),
        })
        .collect();
    let mut mean = Map::new();
    let mut std = Map::new();
    let Some(first) = maps.first() else {
        return (SampleValues::default(), std);
    };
    for (key, v0) in first {
        let vals: Vec<&Value> = maps.iter().filter_map(|m| m.get(key)).collect();
        let out = if vals.len() != maps.len() {
            v0.clone()
        } else if v0.is_number() {
            match numbers(&vals) {
                Some(x) => {
                    let (m, s) = mean_std(&x);
                    std.insert(format!("{key}_std"), num(s));
                    num(m)
                }
                None => Value::Null,
            }
        } else if v0.is_array() {
            average_arrays(&vals).unwrap_or(Value::Null)
        } else {
            v0.clone()
        };
        mean.insert(key.clone(), out);
    }
    let values = serde_json::from_value(Value::Object(mean)).unwrap_or_default();
    (values, std)
}

fn num(x: f64) -> Value {
    serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number)
}

fn numbers(vals: &[&Value]) -> Option<Vec<f64>> {
    vals.iter().map(|v| v.as_f64()).collect()
}

fn mean_std(x: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let m = x.iter().sum::<f64>() / n;
    let s = if x.len() > 1 {
        (x.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / (n - 1.0)).sqrt()
    } else {
        0.0
    };
    (m, s)
}

fn average_arrays(vals: &[&Value]) -> Option<Value> {
    let first = vals[0].as_array()?;
    let mut out = Vec::with_capacity(first.len());
    for k in 0..first.len() {
        let items: Vec<&Value> = vals
            .iter()
            .map(|v| v.as_array().and_then(|a| a.get(k)))
            .collect::<Option<_>>()?;
        if items[0].is_array() {
            out.push(average_arrays(&items)?);
        } else {
            out.push(num(mean_std(&numbers(&items)?).0));
        }
    }
    Some(Value::Array(out))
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
        a.network.insert("z".into(), num(4.0));
        let mut b = a.clone();
        b.bulk_pa = Some(3.0);
        b.shear_pa = None;
        b.elastic_tensor_pa = Some([[3.0; 6]; 6]);
        b.network.insert("z".into(), num(6.0));
        let (m, s) = aggregate(&[a, b]);
        assert_eq!(m.bulk_pa, Some(2.0));
        assert_eq!(m.shear_pa, None, "null in one sample is null in the mean");
        assert_eq!(m.elastic_tensor_pa.unwrap()[2][3], 2.0);
        assert_eq!(m.network["z"].as_f64(), Some(5.0));
        let sd = s["bulk_pa_std"].as_f64().unwrap();
        assert!((sd - 2f64.sqrt()).abs() < 1e-12, "{sd}");
        assert!(s.contains_key("z_std"));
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
