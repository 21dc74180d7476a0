//! Whether an estimate shown beside the network's moduli applies to the scenario.
//!
//! Dvorkin-Nur (the contact-cement scheme of `crate::estimates::dvorkin_nur`) models
//! cement deposited at the contacts of touching grains, with a fit of the bond stiffness
//! in Λ_n made for cements not much softer than the grains. The rule, kept simple:
//!
//! - bridging with h0 > 0: bonds also join grains that do not touch, which the scheme
//!   does not describe → outside;
//! - Λ_n = 2M_c/(π Ẽ_g) (eq. 5) below [`DN_MIN_LAMBDA_N`]: the cement is much softer
//!   than the grains, where the scheme's S_n fit gives moduli that do not follow G_c
//!   steadily → outside.
//!
//! Everything else (h0 = 0 bridging, coating) is inside.

use crate::network::Morphology;
use crate::scenario::Scenario;

/// Smallest Λ_n (eq. 5) for which Dvorkin-Nur is shown as valid: 0.05, half the hydrate
/// value (0.103), about G_c = 1.7 GPa against glass grains at ν_c = 0.3.
pub const DN_MIN_LAMBDA_N: f64 = 0.05;

/// Why Dvorkin-Nur is outside its validity for `s`, or `None` when it applies.
pub fn dvorkin_nur(s: &Scenario) -> Option<&'static str> {
    if let Morphology::Bridging { h0_d, .. } = s.morphology
        && h0_d > 0.0
    {
        return Some("h0 > 0: DN is for cement at contacts");
    }
    let l = s.materials.lambda_n();
    if l.is_nan() || l < DN_MIN_LAMBDA_N {
        return Some("cement too soft for DN's fit (Λn < 0.05)");
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bridging(h0_d: f64) -> Scenario {
        Scenario {
            morphology: Morphology::Bridging { alpha: 0.35, h0_d },
            ..Scenario::default()
        }
    }

    #[test]
    fn contact_cement_of_hydrate_is_inside() {
        assert_eq!(dvorkin_nur(&bridging(0.0)), None);
        let coating = Scenario {
            morphology: Morphology::Coating { delta: 0.01 },
            ..Scenario::default()
        };
        assert_eq!(dvorkin_nur(&coating), None);
    }

    #[test]
    fn bonding_range_or_soft_cement_is_outside() {
        assert!(dvorkin_nur(&bridging(0.2)).unwrap().contains("h0"));
        let mut s = bridging(0.0);
        s.materials.cement.shear_pa = 0.1e9;
        assert!(dvorkin_nur(&s).unwrap().contains("soft"));
        s.materials.cement.shear_pa = 3.55e9;
        s.materials.cement.poisson = 0.0;
        // ν_c = 0 lowers M_c = 2G_c(1−ν_c)/(1−2ν_c) from 3.5 G_c to 2 G_c: still inside.
        assert_eq!(dvorkin_nur(&s), None);
        s.materials.cement.shear_pa = 1.0e9;
        assert!(dvorkin_nur(&s).is_some());
    }
}
