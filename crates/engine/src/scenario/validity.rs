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
//! - [`Rule::PaperRange`]: a parameter outside the range the paper explores (Tables 1–3,
//!   section 3): the engine computes there, but the paper's fits and conclusions were not
//!   checked there.
//! - [`Rule::OverlappingBridges`]: bridging whose pairwise saturation S (the sum of the
//!   lens volumes, Appendix B) counts cement twice where bridges overlap (α > 0.45); the
//!   union saturation S_∪ counts it once. S > 1 cannot be physical.
//! - [`Rule::SofterThanUncemented`]: the cemented pack is softer than the same pack
//!   uncemented (K < K_u or G < G_u): the model replaces every Hertz contact by its bond,
//!   so a cement much softer than the grains removes stiffness a real contact keeps.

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
    /// A parameter outside the range the paper explores.
    PaperRange,
    /// Overlapping bridges counted twice by the pairwise saturation.
    OverlappingBridges,
    /// The cemented pack softer than the uncemented one.
    SofterThanUncemented,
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
    let h0 = match s.morphology {
        Morphology::Bridging { h0_d, .. } => Some(h0_d),
        Morphology::Coating { .. } => None,
    };
    dvorkin_nur_inputs(&s.materials, h0, saturation)
}

/// Why Dvorkin-Nur is outside its validity for cement `materials` at saturation S
/// (dimensionless) on a bridging network of range `bridging_h0` (in d; `None`: coating,
/// or inputs given as numbers), or `None` when it applies: h0 > 0 (the scheme is
/// calibrated for cement at contacts, h0 = 0), S counting overlapping bridges twice,
/// S = 0 (no cement), S ≥ 1 (the pore space filled), Λ_n (eq. 5) below the fit's range.
pub fn dvorkin_nur_inputs(
    materials: &crate::material::Materials,
    bridging_h0: Option<f64>,
    saturation: f64,
) -> Option<String> {
    if let Some(h0_d) = bridging_h0 {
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
    if saturation <= 0.0 {
        return Some(
            "Dvorkin-Nur is outside its validity: S = 0, no cement (α = 0), while the scheme \
             is for cemented contacts"
                .into(),
        );
    }
    if saturation >= 1.0 {
        return Some(
            "Dvorkin-Nur is outside its validity: S = 1, the pore space is full of cement, \
             far beyond the thin cement of the scheme"
                .into(),
        );
    }
    let l = materials.lambda_n();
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
    for (quantities, reason) in paper_range(s) {
        out.push(Warning {
            rule: Rule::PaperRange,
            quantities,
            reason,
        });
    }
    if let Some(reason) = overlapping_bridges(s, values.network.saturation, values.saturation_union)
    {
        out.push(Warning {
            rule: Rule::OverlappingBridges,
            quantities: &["saturation", "saturation_union"],
            reason,
        });
    }
    if let Some((quantities, reason)) = softer_than_uncemented(s, values) {
        out.push(Warning {
            rule: Rule::SofterThanUncemented,
            quantities,
            reason,
        });
    }
    out
}

/// Bridging bonds of radius α ≤ this cannot meet outside their grains (touching grains'
/// neighbours are ≥ 60° apart, `crate::network::union_volume`): the pairwise saturation
/// is exact below it, and the engine computes the union saturation above it.
pub const OVERLAP_ALPHA: f64 = 0.45;

/// The union saturation differs from the pairwise one by more than this (relative) before
/// the overlap is worth a warning (the union's Monte Carlo error is ~1e-3 relative).
const OVERLAP_REL: f64 = 0.01;

/// The parameters of `s` outside the paper's range, one sentence each with the report key
/// of the parameter. Parameters the paper holds at one value (the grain) are not
/// flagged: changing them leaves the paper's study, which the user chose.
pub fn paper_range(s: &Scenario) -> Vec<(&'static [&'static str], String)> {
    use crate::catalogue::params::PARAMETERS;
    let mut out = Vec::new();
    for p in PARAMETERS {
        let (Some((lo, hi)), Some(v)) = (p.paper, p.param.get(s)) else {
            continue;
        };
        if lo >= hi || (lo..=hi).contains(&v) {
            continue;
        }
        let scale = p.screen.scale;
        let unit = match p.screen.unit {
            "" | "1" => String::new(),
            u => format!(" {u}"),
        };
        let num = |x: f64| short(x / scale);
        out.push((
            std::slice::from_ref(&p.entry.id),
            format!(
                "{} = {}{unit} lies outside the paper's range {}–{}{unit}: computed, but \
                 the paper's fits and conclusions were not checked there",
                p.entry.symbol,
                num(v),
                num(lo),
                num(hi)
            ),
        ));
    }
    out
}

/// Why the pairwise saturation `pairwise` of scenario `s` overcounts, given the union
/// saturation `union` (`None` when it was not computed or the two agree).
pub fn overlapping_bridges(s: &Scenario, pairwise: f64, union: Option<f64>) -> Option<String> {
    let Morphology::Bridging { alpha, .. } = s.morphology else {
        return None;
    };
    let u = union?;
    // NaN in either saturation: nothing to compare, no warning.
    let overcount = pairwise - u > OVERLAP_REL * u.abs();
    if alpha <= OVERLAP_ALPHA || !overcount {
        return None;
    }
    let head = if pairwise > 1.0 {
        format!("S = {pairwise:.3} > 1 cannot be physical")
    } else {
        format!("S = {pairwise:.3} overcounts")
    };
    Some(format!(
        "{head}: bridges of a/R = {alpha} overlap and the pairwise sum counts their common \
         cement twice; counted once, the union saturation is S∪ = {u:.3}"
    ))
}

/// Why the cemented moduli of `values` lie below the uncemented ones, with the keys
/// concerned (`None` when both are at least the uncemented ones, or either is missing).
pub fn softer_than_uncemented(
    s: &Scenario,
    values: &SampleValues,
) -> Option<(&'static [&'static str], String)> {
    let below = |a: Option<f64>, b: Option<f64>| match (a, b) {
        (Some(a), Some(b)) if a.is_finite() && b.is_finite() && b > 0.0 && a < b => Some(a / b),
        _ => None,
    };
    let k = below(values.bulk_pa, values.bulk_uncemented_pa);
    let g = below(values.shear_pa, values.shear_uncemented_pa);
    let (keys, ratio): (&'static [&'static str], String) = match (k, g) {
        (Some(k), Some(g)) => (
            &["bulk_pa", "shear_pa", "k_over_k0", "g_over_g0"],
            format!("K/K_u = {k:.3}, G/G_u = {g:.3}"),
        ),
        (Some(k), None) => (&["bulk_pa", "k_over_k0"], format!("K/K_u = {k:.3}")),
        (None, Some(g)) => (&["shear_pa", "g_over_g0"], format!("G/G_u = {g:.3}")),
        (None, None) => return None,
    };
    Some((
        keys,
        format!(
            "cement softer than the uncemented pack ({ratio} < 1): the model replaces each \
             Hertz contact by its bond, and a cement this soft (G_c = {} GPa) carries less \
             than the contact it replaces",
            short(s.materials.cement.shear_pa / 1e9)
        ),
    ))
}

/// `x` to three significant digits in the shortest form (0.06, 26.9, 1e-7).
fn short(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let p = 10f64.powi(2 - x.abs().log10().floor() as i32);
    format!("{}", (x * p).round() / p)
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
    use crate::network::NetworkStats;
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

    #[test]
    fn a_parameter_outside_the_papers_range_is_named_with_its_range() {
        assert!(paper_range(&bridging(0.01)).is_empty());
        let s = Scenario {
            morphology: Morphology::Bridging {
                alpha: 0.9,
                h0_d: 0.01,
            },
            ..Scenario::default()
        };
        let w = paper_range(&s);
        assert_eq!(w.len(), 1, "{w:?}");
        assert_eq!(w[0].0, ["alpha"]);
        assert!(
            w[0].1.contains("α = 0.9") && w[0].1.contains("0.06–0.6"),
            "{}",
            w[0].1
        );
        let mut soft = bridging(0.01);
        soft.materials.cement.shear_pa = 1e6;
        let w = paper_range(&soft);
        assert_eq!(w[0].0, ["cement-g"]);
        assert!(
            w[0].1.contains("0.001 GPa") && w[0].1.contains("3.55–26.9 GPa"),
            "{}",
            w[0].1
        );
    }

    #[test]
    fn overlapping_bridges_give_the_union_saturation_and_s_over_one_is_impossible() {
        let wide = Scenario {
            morphology: Morphology::Bridging {
                alpha: 0.9,
                h0_d: 0.01,
            },
            ..Scenario::default()
        };
        let r = overlapping_bridges(&wide, 1.63, Some(0.83)).unwrap();
        assert!(r.contains("S = 1.630 > 1 cannot be physical"), "{r}");
        assert!(r.contains("S∪ = 0.830"), "{r}");
        let r = overlapping_bridges(&wide, 0.9, Some(0.7)).unwrap();
        assert!(r.contains("overcounts") && !r.contains("> 1"), "{r}");
        // Agreeing values, no union, narrow bridges, coating: nothing to say.
        assert_eq!(overlapping_bridges(&wide, 0.5, Some(0.499)), None);
        assert_eq!(overlapping_bridges(&wide, 1.63, None), None);
        assert_eq!(overlapping_bridges(&bridging(0.01), 0.3, Some(0.2)), None);
        let v = SampleValues {
            saturation_union: Some(0.83),
            network: NetworkStats {
                saturation: 1.63,
                ..Default::default()
            },
            ..SampleValues::default()
        };
        let w = warnings(&wide, &v, &[]);
        let o = w
            .iter()
            .find(|w| w.rule == Rule::OverlappingBridges)
            .unwrap();
        assert!(o.quantities.contains(&"saturation"));
    }

    #[test]
    fn cement_softer_than_the_uncemented_pack_marks_the_moduli_it_lowers() {
        let s = bridging(0.01);
        let mut v = SampleValues {
            bulk_pa: Some(0.23e9),
            bulk_uncemented_pa: Some(1e9),
            shear_pa: Some(2e9),
            shear_uncemented_pa: Some(1e9),
            ..SampleValues::default()
        };
        let (keys, reason) = softer_than_uncemented(&s, &v).unwrap();
        assert_eq!(keys, ["bulk_pa", "k_over_k0"]);
        assert!(reason.contains("K/K_u = 0.230 < 1"), "{reason}");
        v.shear_pa = Some(0.5e9);
        assert_eq!(softer_than_uncemented(&s, &v).unwrap().0.len(), 4);
        v.bulk_pa = Some(3e9);
        v.shear_pa = Some(3e9);
        assert_eq!(softer_than_uncemented(&s, &v), None);
        v.bulk_uncemented_pa = None;
        v.shear_uncemented_pa = None;
        assert_eq!(softer_than_uncemented(&s, &v), None);
    }
}
