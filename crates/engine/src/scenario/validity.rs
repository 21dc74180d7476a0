//! Where a report's values lie outside the range their model holds in. Each rule looks at
//! the scenario and the values computed for it and gives a [`Warning`]: the rule, the report
//! keys it concerns and the reason in one line. The report carries them
//! ([`Report::warnings`](super::Report::warnings), `warnings` in `cempack solve --json`),
//! `cempack solve` prints them, and the terminal application marks the values they concern.
//!
//! The rules:
//!
//! - [`Rule::DvorkinNur`]: the contact-cement scheme of Dvorkin and Nur
//!   (`crate::estimates::dvorkin_nur`, docs/quantities.md) models cement deposited at the
//!   contacts of touching grains, with a fit of the bond stiffness in Λ_n made for cements
//!   not much softer than the grains. Outside: bridging with h0 > 0 (bonds also join grains
//!   that do not touch); Λ_n = 2M_c/(π Ẽ_g) (eq. 5) below [`DN_MIN_LAMBDA_N`] (the fit's
//!   moduli no longer follow G_c steadily); bridging with a pairwise saturation S > 1
//!   (overlapping bridges counted twice: the scheme took S = 1).
//! - [`Rule::BondModelRange`]: bonds whose geometry lies outside the bond model's validity
//!   range (the fits of Appendix A, the slab's table): their stiffness is extrapolated, and
//!   so is every value computed from the bond stiffnesses.

use super::{SampleValues, Scenario};
use crate::network::Morphology;
use serde::Serialize;

/// Smallest Λ_n (eq. 5) for which Dvorkin-Nur is within its validity: 0.05, half the
/// hydrate value (0.103), about G_c = 1.7 GPa against glass grains at ν_c = 0.3.
pub const DN_MIN_LAMBDA_N: f64 = 0.05;

/// A rule of validity (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Rule {
    /// The Dvorkin-Nur estimates outside the contact-cement scheme's validity.
    DvorkinNur,
    /// Bonds outside the bond model's validity range (stiffness extrapolated).
    BondModelRange,
}

/// A value of the report outside the range its model holds in.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Warning {
    pub rule: Rule,
    /// The report keys (`cempack solve --json`) whose values the warning concerns.
    pub quantities: &'static [&'static str],
    /// Why, in one line.
    pub reason: String,
}

/// The report keys of the Dvorkin-Nur estimates.
pub const DN_QUANTITIES: &[&str] = &[
    "bulk_dn_pa",
    "shear_dn_pa",
    "bulk_dn_zc_pa",
    "shear_dn_zc_pa",
    "bulk_dn_exact_s_pa",
    "shear_dn_exact_s_pa",
    "bulk_dn_zc_exact_s_pa",
    "shear_dn_zc_exact_s_pa",
];

/// The report keys of the values computed from the bond stiffnesses: the network's mean
/// stiffnesses, the moduli and what is derived from them, the Voigt and Reuss estimates.
pub const BOND_QUANTITIES: &[&str] = &[
    "kn_mean_egr",
    "kt_mean_egr",
    "kt_over_kn",
    "bulk_pa",
    "shear_pa",
    "elastic_tensor_pa",
    "poisson",
    "g_over_k",
    "anisotropy",
    "k_over_k0",
    "g_over_g0",
    "k_over_kv",
    "g_over_gv",
    "kr_over_k",
    "vp_m_s",
    "vs_m_s",
    "bulk_voigt_pa",
    "shear_voigt_pa",
    "bulk_reuss_pa",
];

/// Why Dvorkin-Nur is outside its validity for scenario `s` whose network has pairwise
/// saturation `saturation`, or `None` when it applies.
pub fn dvorkin_nur(s: &Scenario, saturation: f64) -> Option<String> {
    if let Morphology::Bridging { h0_d, .. } = s.morphology {
        if h0_d > 0.0 {
            return Some(
                "Dvorkin-Nur is outside its validity: h0 > 0 bonds grains across gaps, the \
                 scheme is for cement at contacts"
                    .into(),
            );
        }
        if saturation > 1.0 {
            return Some(format!(
                "Dvorkin-Nur took S = 1: the pairwise saturation S = {saturation:.3} counts \
                 overlapping bridges twice"
            ));
        }
    }
    let l = s.materials.lambda_n();
    if l.is_nan() || l < DN_MIN_LAMBDA_N {
        return Some(format!(
            "Dvorkin-Nur is outside its validity: the cement is too soft for the scheme's fit \
             (Λn = {l:.3} < {DN_MIN_LAMBDA_N})"
        ));
    }
    None
}

/// How many bonds lie outside the bond model's validity range, as a sentence: "1 bond
/// lies …", "3 bonds lie …", over several samples "1–4 bonds per sample (mean 2.4) lie …";
/// `None` when there are none.
pub fn extrapolated(values: &SampleValues, per_sample: &[SampleValues]) -> Option<String> {
    let tail = "outside the bond model's validity range (extrapolated)";
    let counts: Vec<f64> = if per_sample.is_empty() {
        vec![values.network.n_extrapolated.value()]
    } else {
        per_sample
            .iter()
            .map(|v| v.network.n_extrapolated.value())
            .collect()
    };
    let (lo, hi) = counts
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    if hi.is_nan() || hi <= 0.0 {
        return None;
    }
    let (noun, verb) = if hi == 1.0 {
        ("bond", "lies")
    } else {
        ("bonds", "lie")
    };
    Some(match counts.len() {
        1 => format!("{hi} {noun} {verb} {tail}"),
        _ if lo == hi => format!("{hi} {noun} per sample {verb} {tail}"),
        n => {
            let mean = counts.iter().sum::<f64>() / n as f64;
            format!("{lo}–{hi} bonds per sample (mean {mean:.1}) lie {tail}")
        }
    })
}

/// The warnings of the values `values` of scenario `s` (the means over `per_sample` when
/// several samples were averaged, else one sample's with `per_sample` empty), in the order
/// of [`Rule`].
pub fn warnings(s: &Scenario, values: &SampleValues, per_sample: &[SampleValues]) -> Vec<Warning> {
    let mut out = Vec::new();
    let dn_computed = DN_QUANTITIES_PRESENT
        .iter()
        .any(|get| get(values).is_some());
    if dn_computed && let Some(reason) = dvorkin_nur(s, values.network.saturation) {
        out.push(Warning {
            rule: Rule::DvorkinNur,
            quantities: DN_QUANTITIES,
            reason,
        });
    }
    if let Some(reason) = extrapolated(values, per_sample) {
        out.push(Warning {
            rule: Rule::BondModelRange,
            quantities: BOND_QUANTITIES,
            reason,
        });
    }
    out
}

/// Readers of the Dvorkin-Nur values: a warning about them only when there are some.
const DN_QUANTITIES_PRESENT: [fn(&SampleValues) -> Option<f64>; 4] = [
    |v| v.bulk_dn_pa,
    |v| v.shear_dn_pa,
    |v| v.bulk_dn_zc_pa,
    |v| v.shear_dn_zc_pa,
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Count;

    fn bridging(h0_d: f64) -> Scenario {
        Scenario {
            morphology: Morphology::Bridging { alpha: 0.35, h0_d },
            ..Scenario::default()
        }
    }

    #[test]
    fn contact_cement_of_hydrate_is_inside() {
        assert_eq!(dvorkin_nur(&bridging(0.0), 0.01), None);
        let coating = Scenario {
            morphology: Morphology::Coating { delta: 0.01 },
            ..Scenario::default()
        };
        assert_eq!(dvorkin_nur(&coating, 0.2), None);
    }

    #[test]
    fn bonding_range_soft_cement_or_saturation_over_one_is_outside() {
        assert!(
            dvorkin_nur(&bridging(0.2), 0.01)
                .unwrap()
                .contains("h0 > 0")
        );
        assert!(
            dvorkin_nur(&bridging(0.0), 1.2)
                .unwrap()
                .contains("S = 1.200")
        );
        let mut s = bridging(0.0);
        s.materials.cement.shear_pa = 0.1e9;
        assert!(dvorkin_nur(&s, 0.01).unwrap().contains("too soft"));
        s.materials.cement.shear_pa = 3.55e9;
        s.materials.cement.poisson = 0.0;
        // ν_c = 0 lowers M_c = 2G_c(1−ν_c)/(1−2ν_c) from 3.5 G_c to 2 G_c: still inside.
        assert_eq!(dvorkin_nur(&s, 0.01), None);
        s.materials.cement.shear_pa = 1.0e9;
        assert!(dvorkin_nur(&s, 0.01).is_some());
    }

    fn with_extrapolated(n: Count) -> SampleValues {
        let mut v = SampleValues {
            bulk_dn_pa: Some(1e9),
            ..SampleValues::default()
        };
        v.network.n_extrapolated = n;
        v
    }

    #[test]
    fn one_bond_lies_outside_and_three_bonds_lie() {
        let one = with_extrapolated(Count::Exact(1));
        assert_eq!(
            extrapolated(&one, &[]).unwrap(),
            "1 bond lies outside the bond model's validity range (extrapolated)"
        );
        let three = with_extrapolated(Count::Exact(3));
        assert!(
            extrapolated(&three, &[])
                .unwrap()
                .starts_with("3 bonds lie outside")
        );
        assert_eq!(extrapolated(&with_extrapolated(Count::Exact(0)), &[]), None);
        let samples: Vec<SampleValues> = [1, 2, 3, 4, 2]
            .map(|n| with_extrapolated(Count::Exact(n)))
            .to_vec();
        let mean = with_extrapolated(Count::Mean(2.4));
        assert!(
            extrapolated(&mean, &samples)
                .unwrap()
                .starts_with("1–4 bonds per sample (mean 2.4) lie outside"),
            "{:?}",
            extrapolated(&mean, &samples)
        );
        let same = vec![with_extrapolated(Count::Exact(1)); 3];
        assert!(
            extrapolated(&mean, &same)
                .unwrap()
                .starts_with("1 bond per sample lies")
        );
    }

    #[test]
    fn warnings_name_their_rule_and_quantities() {
        let v = with_extrapolated(Count::Exact(2));
        let w = warnings(&bridging(0.01), &v, &[]);
        assert_eq!(
            w.iter().map(|w| w.rule).collect::<Vec<_>>(),
            [Rule::DvorkinNur, Rule::BondModelRange]
        );
        assert!(w[0].quantities.contains(&"bulk_dn_pa"));
        assert!(w[1].quantities.contains(&"bulk_pa") && !w[1].quantities.contains(&"z"));
        // No Dvorkin-Nur values (not computed): no warning about them.
        let mut none = v.clone();
        none.bulk_dn_pa = None;
        assert_eq!(warnings(&bridging(0.01), &none, &[]).len(), 1);
    }
}
