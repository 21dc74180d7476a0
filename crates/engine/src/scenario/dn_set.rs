//! Dvorkin-Nur over every sample of a scenario: each sample's network gives its own
//! porosity, coordination and saturation ([`super::estimates::dn_of_network`]), and the
//! result is the mean of each number with its sample standard deviation, as the
//! all-samples values of a report ([`super::Stat`], [`super::aggregation::STD_ESTIMATOR`]).

use super::aggregation::{Aggregation, STD_ESTIMATOR};
use super::estimates::{DnRecord, dn_of_network};
use super::{NetworkSummary, Scenario, Spread, Stat};
use serde::Serialize;

/// `cempack dn --samples all`: the means over the samples (in the keys of one sample's
/// [`DnRecord`]), their spreads as `<key>_std`, and every sample's record.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DnSet {
    /// The means over the samples of every number of a [`DnRecord`]; `valid` is true when
    /// every sample is valid, `invalid_reason` lists the reasons of the others by sample.
    #[serde(flatten)]
    pub mean: DnRecord,
    /// The sample standard deviation (n − 1) of every averaged number, as `<key>_std`.
    #[serde(flatten)]
    pub std: Spread,
    /// Number of samples averaged.
    pub n_samples: usize,
    /// Sample indices used, in order.
    pub samples: Vec<usize>,
    /// Each sample's record, in the order of `samples`.
    pub per_sample: Vec<DnRecord>,
    /// How the values were combined and the estimator of the spreads.
    pub aggregation: Aggregation,
}

/// A number of a [`DnRecord`] that is averaged over samples: its JSON key and its place.
type Field = (&'static str, fn(&mut DnRecord) -> &mut f64);

/// Every averaged number of a [`DnRecord`] but the layer Δ/R (defined with `eq15` only).
const FIELDS: [Field; 13] = [
    ("porosity", |r| &mut r.porosity),
    ("coordination", |r| &mut r.coordination),
    ("saturation", |r| &mut r.saturation),
    ("alpha", |r| &mut r.report.alpha),
    ("bulk_pa", |r| &mut r.report.bulk_pa),
    ("shear_pa", |r| &mut r.report.shear_pa),
    ("lambda_n", |r| &mut r.report.lambda_n),
    ("lambda_tau", |r| &mut r.report.lambda_tau),
    ("s_n", |r| &mut r.report.s_n),
    ("s_tau", |r| &mut r.report.s_tau),
    ("density_kg_m3", |r| &mut r.report.density_kg_m3),
    ("vp_m_s", |r| &mut r.report.vp_m_s),
    ("vs_m_s", |r| &mut r.report.vs_m_s),
];

/// Dvorkin-Nur on each network of `nets` (the samples of `sc`, [`super::Engine::networks`])
/// with the scheme and reading of [`dn_of_network`], and their means and spreads.
pub fn dn_over_samples(
    sc: &Scenario,
    nets: &NetworkSummary,
    scheme: Option<u32>,
    eq15: bool,
) -> crate::Result<DnSet> {
    let per_sample = nets
        .views
        .iter()
        .map(|v| dn_of_network(sc, &v.stats, scheme, eq15))
        .collect::<crate::Result<Vec<_>>>()?;
    let Some(first) = per_sample.first() else {
        return Err(crate::Error::param(
            "samples",
            "all",
            "no sample to average",
        ));
    };
    let mut mean = first.clone();
    let mut each = per_sample.clone();
    let mut spread = Vec::new();
    for (key, get) in FIELDS {
        if let Some(st) = Stat::of(&each.iter_mut().map(|r| *get(r)).collect::<Vec<_>>()) {
            *get(&mut mean) = st.mean;
            spread.push((key, st));
        }
    }
    if let Some(st) = Stat::of_all(per_sample.iter().map(|r| r.report.delta)) {
        mean.report.delta = Some(st.mean);
        spread.push(("delta", st));
    }
    let reasons: Vec<String> = nets
        .samples
        .iter()
        .zip(&per_sample)
        .filter_map(|(k, r)| {
            r.invalid_reason
                .as_ref()
                .map(|why| format!("sample {k}: {why}"))
        })
        .collect();
    mean.valid = reasons.is_empty();
    mean.invalid_reason = (!reasons.is_empty()).then(|| reasons.join("; "));
    Ok(DnSet {
        mean,
        std: Spread(spread),
        n_samples: per_sample.len(),
        samples: nets.samples.clone(),
        per_sample,
        aggregation: Aggregation(vec![
            ("values", "mean over the samples".into()),
            ("<key>_std", STD_ESTIMATOR.into()),
            ("valid", "true if every sample is valid".into()),
        ]),
    })
}
