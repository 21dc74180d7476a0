//! Voigt, Reuss and Dvorkin-Nur estimates of a network, written into a report's values.

use super::{SampleValues, Scenario};
use crate::estimates;
use crate::estimates::dvorkin_nur::{
    DnReport, DnScheme, dn_alpha, dn_coating_alpha, dvorkin_nur_at_alpha,
};
use crate::material::Materials;
use crate::network::{BondNetwork, Morphology, NetworkStats};
use serde::Serialize;

/// The inputs Dvorkin-Nur takes from a network: porosity φ₀ = 1 − Φ, coordination C = z
/// (the bond network's, after pruning) and saturation S (the network's pairwise S, at most
/// 1), all dimensionless. The estimates of a report and `cempack dn --state/--pack` both
/// read them here.
pub fn dn_inputs(stats: &NetworkStats) -> (f64, f64, f64) {
    (1.0 - stats.phi, stats.z, stats.saturation.min(1.0))
}

/// A Dvorkin-Nur result with the inputs it used and whether they lie within the scheme's
/// validity: what `cempack dn` prints.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DnRecord {
    #[serde(flatten)]
    pub report: DnReport,
    /// Porosity φ₀ used, dimensionless.
    pub porosity: f64,
    /// Coordination number C used, dimensionless.
    pub coordination: f64,
    /// Saturation S used (cement volume / pore volume), dimensionless.
    pub saturation: f64,
    /// Where the inputs come from: "given" (numbers on the command line) or "network".
    pub inputs: String,
    /// Whether the inputs lie within the scheme's validity.
    pub valid: bool,
    /// Why not ([`super::validity::dvorkin_nur_inputs`]); `None` when valid.
    pub invalid_reason: Option<String>,
}

/// Dvorkin-Nur for inputs given as numbers (porosity φ₀, coordination C, saturation S) with
/// `scheme` 1 or 2 ([`crate::estimates::dvorkin_nur::report`]), with the validity of S and
/// of the cement.
pub fn dn_given(
    materials: &Materials,
    scheme: u32,
    (porosity, coordination, saturation): (f64, f64, f64),
    eq15: bool,
) -> crate::Result<DnRecord> {
    let report = crate::estimates::dvorkin_nur::report(
        materials,
        scheme,
        porosity,
        coordination,
        saturation,
        eq15,
    )?;
    let why = super::validity::dvorkin_nur_inputs(materials, None, saturation);
    Ok(record(
        report,
        (porosity, coordination, saturation),
        "given",
        why,
    ))
}

/// Dvorkin-Nur on the network of `sc` with statistics `stats`: its porosity, coordination
/// and saturation ([`dn_inputs`]), the scheme following the morphology unless `scheme`
/// names one (bridging: 1, cement at contacts; coating: 2), and the validity of the
/// scenario ([`super::validity::dvorkin_nur`]: h0 > 0, S = 0, S = 1, …). Scheme 1 on a
/// bridging network is the report's `bulk_dn_pa`, scheme 2 on a coating network its
/// `bulk_dn_exact_s_pa`.
pub fn dn_of_network(
    sc: &Scenario,
    stats: &NetworkStats,
    scheme: Option<u32>,
    eq15: bool,
) -> crate::Result<DnRecord> {
    let scheme = scheme.unwrap_or(match sc.morphology {
        Morphology::Bridging { .. } => 1,
        Morphology::Coating { .. } => 2,
    });
    let (porosity, z, sat) = dn_inputs(stats);
    let report =
        crate::estimates::dvorkin_nur::report(&sc.materials, scheme, porosity, z, sat, eq15)?;
    let why = super::validity::dvorkin_nur(sc, stats.saturation);
    Ok(record(report, (porosity, z, sat), "network", why))
}

fn record(
    report: DnReport,
    (porosity, coordination, saturation): (f64, f64, f64),
    inputs: &str,
    why: Option<String>,
) -> DnRecord {
    DnRecord {
        report,
        porosity,
        coordination,
        saturation,
        inputs: inputs.into(),
        valid: why.is_none(),
        invalid_reason: why,
    }
}

/// Voigt, Reuss and Dvorkin-Nur estimates of the network into `v` (Pa through `pa`).
pub(super) fn estimates_into(
    v: &mut SampleValues,
    net: &BondNetwork,
    stats: &NetworkStats,
    sc: &Scenario,
    notes: &mut Vec<String>,
    pa: impl Fn(f64) -> f64,
) {
    let voigt = estimates::voigt_network(net, stats.phi);
    v.bulk_voigt_pa = Some(pa(voigt.bulk));
    v.shear_voigt_pa = Some(pa(voigt.shear));
    let kr = estimates::reuss_network(net);
    v.bulk_reuss_pa = (kr > 0.0).then(|| pa(kr));
    let (porosity, _, sat) = dn_inputs(stats);
    // Coating follows the paper (Appendix B, end): S ≈ S₀ and a₀ from eq. (15); the exact
    // saturation through scheme 2's α is kept as the `_exact_s` variant. Bridging: scheme 1
    // with the exact pairwise saturation.
    let (label, alpha, variant) = match sc.morphology {
        Morphology::Bridging { .. } => (
            "S",
            dn_alpha(DnScheme::Contact, porosity, stats.z, sat),
            false,
        ),
        Morphology::Coating { delta } => ("S0", dn_coating_alpha(stats.phi, delta).1, true),
    };
    v.dn_saturation = Some(label.to_string());
    v.dn_alpha = Some(alpha);
    let alpha_exact = dn_alpha(DnScheme::Coating, porosity, stats.z, sat);
    if variant {
        v.dn_alpha_exact_s = Some(alpha_exact);
    }
    for (z, bulk, shear, bulk_x, shear_x) in [
        (
            stats.z,
            &mut v.bulk_dn_pa,
            &mut v.shear_dn_pa,
            &mut v.bulk_dn_exact_s_pa,
            &mut v.shear_dn_exact_s_pa,
        ),
        (
            stats.z_c,
            &mut v.bulk_dn_zc_pa,
            &mut v.shear_dn_zc_pa,
            &mut v.bulk_dn_zc_exact_s_pa,
            &mut v.shear_dn_zc_exact_s_pa,
        ),
    ] {
        // Scheme 1's α depends on the coordination.
        let a = if variant {
            alpha
        } else {
            dn_alpha(DnScheme::Contact, porosity, z, sat)
        };
        match dvorkin_nur_at_alpha(&sc.materials, porosity, z, a) {
            Ok(d) => {
                *bulk = Some(d.bulk_pa);
                *shear = Some(d.shear_pa);
            }
            Err(e) => notes.push(format!("Dvorkin-Nur estimate not available: {e}")),
        }
        if variant && let Ok(d) = dvorkin_nur_at_alpha(&sc.materials, porosity, z, alpha_exact) {
            *bulk_x = Some(d.bulk_pa);
            *shear_x = Some(d.shear_pa);
        }
    }
}
