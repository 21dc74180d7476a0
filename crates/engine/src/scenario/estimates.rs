//! Voigt, Reuss and Dvorkin-Nur estimates of a network, written into a report's values.

use super::{SampleValues, Scenario};
use crate::estimates;
use crate::estimates::dvorkin_nur::{DnScheme, dn_alpha, dn_coating_alpha, dvorkin_nur_at_alpha};
use crate::network::{BondNetwork, Morphology, NetworkStats};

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
    let porosity = 1.0 - stats.phi;
    let sat = stats.saturation.min(1.0);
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
