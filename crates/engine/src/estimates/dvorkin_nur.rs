//! The Dvorkin-Nur cemented-sand scheme (Geophysics 61(5), 1996), as written in
//! docs/saturation.md, "The Dvorkin-Nur scheme" (the paper's section 4.3 discusses it).
//! SI in and out: moduli in Pa.

use crate::error::{Error, Result};
use crate::material::Materials;
use std::f64::consts::PI;

/// Where the cement goes, which sets α = a/R from the saturation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DnScheme {
    /// Scheme 1, cement at the contacts: α = 2 [S φ₀ / (3 C (1-φ₀))]^(1/4).
    Contact,
    /// Scheme 2, cement coating the grains: α = [2 S φ₀ / (3 (1-φ₀))]^(1/2).
    Coating,
}

impl DnScheme {
    /// Scheme from its number (1 or 2).
    pub fn from_number(n: u32) -> Result<DnScheme> {
        match n {
            1 => Ok(DnScheme::Contact),
            2 => Ok(DnScheme::Coating),
            _ => Err(Error::param(
                "scheme",
                n,
                "must be 1 (contact) or 2 (coating)",
            )),
        }
    }
}

/// Everything the scheme computes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DnResult {
    /// α = a/R from the saturation, dimensionless.
    pub alpha: f64,
    /// Λ_n = 2G_c(1-ν)(1-ν_c)/(π G_g (1-2ν_c)), dimensionless.
    pub lambda_n: f64,
    /// Λ_τ = G_c/(π G_g), dimensionless.
    pub lambda_tau: f64,
    /// S_n = A_n α² + B_n α + C_n, dimensionless.
    pub s_n: f64,
    /// S_τ = A_τ α² + B_τ α + C_τ, dimensionless.
    pub s_tau: f64,
    /// Bulk modulus K = (1/6) C (1-φ₀) M_c S_n, Pa.
    pub bulk_pa: f64,
    /// Shear modulus G = (3/5) K + (3/20) C (1-φ₀) G_c S_τ, Pa.
    pub shear_pa: f64,
}

/// Coefficients (A_n, B_n, C_n) of S_n for Λ_n.
pub fn sn_coefficients(lambda_n: f64) -> (f64, f64, f64) {
    (
        -0.024153 * lambda_n.powf(-1.3646),
        0.20405 * lambda_n.powf(-0.89008),
        0.00024649 * lambda_n.powf(-1.9864),
    )
}

/// Coefficients (A_τ, B_τ, C_τ) of S_τ for Λ_τ and grain Poisson ratio ν.
pub fn stau_coefficients(lambda_tau: f64, nu: f64) -> (f64, f64, f64) {
    let n2 = nu * nu;
    (
        -1e-2 * (2.26 * n2 + 2.07 * nu + 2.3) * lambda_tau.powf(0.079 * n2 + 0.1754 * nu - 1.342),
        (0.0573 * n2 + 0.0937 * nu + 0.202) * lambda_tau.powf(0.0274 * n2 + 0.0529 * nu - 0.8765),
        1e-4 * (9.654 * n2 + 4.945 * nu + 3.1)
            * lambda_tau.powf(0.01867 * n2 + 0.4011 * nu - 1.8186),
    )
}

/// α = a/R of `scheme` for porosity φ₀, coordination C and saturation S.
pub fn dn_alpha(scheme: DnScheme, porosity: f64, coordination: f64, saturation: f64) -> f64 {
    let x = saturation * porosity / (1.0 - porosity);
    match scheme {
        DnScheme::Contact => 2.0 * (x / (3.0 * coordination)).powf(0.25),
        DnScheme::Coating => (2.0 * x / 3.0).sqrt(),
    }
}

/// S_n at α for `materials`.
pub fn dn_sn(materials: &Materials, alpha: f64) -> f64 {
    let (a, b, c) = sn_coefficients(materials.lambda_n());
    (a * alpha + b) * alpha + c
}

/// Dvorkin-Nur equivalent normal bond stiffness k_n^DN = π R M_c S_n, in Ẽ_g R (internal
/// units; from comparing the scheme's K with eq. 19).
pub fn dn_normal_stiffness(materials: &Materials, alpha: f64) -> f64 {
    PI * materials.cement.oedometric_pa() / materials.grain.e_tilde_pa() * dn_sn(materials, alpha)
}

/// The Dvorkin-Nur moduli for porosity φ₀ ∈ (0, 1) before cementation, coordination C > 0
/// and saturation S ∈ [0, 1], α from S by `scheme`. Parameters are checked (names as on the
/// command line).
pub fn dvorkin_nur(
    materials: &Materials,
    scheme: DnScheme,
    porosity: f64,
    coordination: f64,
    saturation: f64,
) -> Result<DnResult> {
    if !(0.0..=1.0).contains(&saturation) {
        return Err(Error::param("saturation", saturation, "must lie in [0, 1]"));
    }
    check_porosity(porosity)?;
    let alpha = dn_alpha(scheme, porosity, coordination, saturation);
    dvorkin_nur_at_alpha(materials, porosity, coordination, alpha)
}

/// The Dvorkin-Nur moduli at a given bond radius α = a/R (dimensionless, > 0) instead of
/// one inverted from the saturation: for coating the paper's choice is α = a₀ of eq. (15)
/// with S ≈ S₀ (Appendix B, end), [`dn_coating_alpha`]. Other parameters as [`dvorkin_nur`].
pub fn dvorkin_nur_at_alpha(
    materials: &Materials,
    porosity: f64,
    coordination: f64,
    alpha: f64,
) -> Result<DnResult> {
    materials.validate()?;
    check_porosity(porosity)?;
    if !(coordination > 0.0 && coordination.is_finite()) {
        return Err(Error::param("coordination", coordination, "must be > 0"));
    }
    if !(alpha.is_finite() && alpha >= 0.0) {
        return Err(Error::param("alpha", alpha, "must be a finite number ≥ 0"));
    }
    let lambda_n = materials.lambda_n();
    let lambda_tau = materials.lambda_t();
    let s_n = dn_sn(materials, alpha);
    let (a, b, c) = stau_coefficients(lambda_tau, materials.grain.poisson);
    let s_tau = (a * alpha + b) * alpha + c;
    let dens = coordination * (1.0 - porosity);
    let bulk_pa = dens * materials.cement.oedometric_pa() * s_n / 6.0;
    let shear_pa = 0.6 * bulk_pa + 0.15 * dens * materials.cement.shear_pa * s_tau;
    Ok(DnResult {
        alpha,
        lambda_n,
        lambda_tau,
        s_n,
        s_tau,
        bulk_pa,
        shear_pa,
    })
}

/// The paper's coating inputs of the Dvorkin-Nur scheme for a layer Δ (in R) on a pack of
/// solid fraction Φ: (S₀ of eq. B.6, α = a₀ = √(2Δ + Δ²) of eq. 15), both dimensionless.
pub fn dn_coating_alpha(phi: f64, delta: f64) -> (f64, f64) {
    (
        crate::network::saturation::appendix_b_coating(phi, delta),
        crate::bond::coating_radius_contact(delta),
    )
}

/// The coating layer Δ (in R) whose S₀ of eq. (B.6) is `s0` on a pack of solid fraction Φ:
/// (1 + Δ)³ = 1 + S₀ (1 − Φ)/Φ. Checks S₀ ∈ [0, 1] and Φ ∈ (0, 1).
pub fn dn_coating_delta(phi: f64, s0: f64) -> Result<f64> {
    check_porosity(1.0 - phi)?;
    if !(0.0..=1.0).contains(&s0) {
        return Err(Error::param("saturation", s0, "must lie in [0, 1]"));
    }
    Ok((1.0 + s0 * (1.0 - phi) / phi).cbrt() - 1.0)
}

/// The result of `cempack dn` (and of the Python package's `dn`, element by element).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct DnReport {
    /// 1 (cement at contacts) or 2 (coating).
    pub scheme: u32,
    /// How the saturation was read: "S" (the scheme's own α from S) or "S0" (`eq15`).
    pub dn_saturation: String,
    /// Coating layer Δ/R from S = S₀ (`eq15` only).
    pub delta: Option<f64>,
    /// α = a/R, dimensionless.
    pub alpha: f64,
    /// Dvorkin-Nur K, G, Pa.
    pub bulk_pa: f64,
    pub shear_pa: f64,
    /// Λ_n, Λ_τ, S_n, S_τ of the scheme, dimensionless.
    pub lambda_n: f64,
    pub lambda_tau: f64,
    pub s_n: f64,
    pub s_tau: f64,
    /// Dry density ρ = (1 − φ₀) ρ_grain + S φ₀ ρ_cement, kg/m³.
    pub density_kg_m3: f64,
    /// P- and S-wave velocities from K, G and the dry density, m/s.
    pub vp_m_s: f64,
    pub vs_m_s: f64,
}

/// The Dvorkin-Nur report for porosity φ₀, coordination C and saturation S with `scheme`
/// 1 or 2; with `eq15` (scheme 2 only) the paper's reading (Appendix B, end): S is S₀ of
/// eq. (B.6), inverted for the layer Δ, and α = a₀ of eq. (15). Every input is checked.
pub fn report(
    materials: &Materials,
    scheme: u32,
    porosity: f64,
    coordination: f64,
    saturation: f64,
    eq15: bool,
) -> Result<DnReport> {
    let kind = DnScheme::from_number(scheme)?;
    materials.validate()?;
    let (r, delta) = if eq15 {
        if kind != DnScheme::Coating {
            return Err(Error::param("eq15", scheme, "needs --scheme 2 (coating)"));
        }
        let d = dn_coating_delta(1.0 - porosity, saturation)?;
        let a0 = crate::bond::coating_radius_contact(d);
        (
            dvorkin_nur_at_alpha(materials, porosity, coordination, a0)?,
            Some(d),
        )
    } else {
        let r = dvorkin_nur(materials, kind, porosity, coordination, saturation)?;
        (r, None)
    };
    let rho = crate::estimates::dry_density(
        porosity,
        saturation,
        materials.grain.density_kg_m3,
        materials.cement.density_kg_m3,
    );
    let (vp, vs) = crate::estimates::velocities_m_s(r.bulk_pa, r.shear_pa, rho);
    Ok(DnReport {
        scheme,
        dn_saturation: if eq15 { "S0" } else { "S" }.into(),
        delta,
        alpha: r.alpha,
        bulk_pa: r.bulk_pa,
        shear_pa: r.shear_pa,
        lambda_n: r.lambda_n,
        lambda_tau: r.lambda_tau,
        s_n: r.s_n,
        s_tau: r.s_tau,
        density_kg_m3: rho,
        vp_m_s: vp,
        vs_m_s: vs,
    })
}

fn check_porosity(porosity: f64) -> Result<()> {
    if porosity > 0.0 && porosity < 1.0 {
        Ok(())
    } else {
        Err(Error::param("porosity", porosity, "must lie in (0, 1)"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scheme_2_alpha_is_eq_15_to_leading_order() {
        // With S = S₀, scheme 2's α² = (2/3)(3Δ + 3Δ² + Δ³) against eq. (15)'s 2Δ + Δ².
        let phi = 0.627;
        for delta in [1e-3, 0.01, 0.055] {
            let (s0, a0) = dn_coating_alpha(phi, delta);
            let a = dn_alpha(DnScheme::Coating, 1.0 - phi, 6.0, s0);
            let want = (2.0 * delta + 2.0 * delta * delta + 2.0 * delta.powi(3) / 3.0).sqrt();
            assert!((a - want).abs() < 1e-12, "{a} {want}");
            assert!(
                a >= a0 && a / a0 - 1.0 < 0.6 * delta,
                "Δ {delta}: {a} vs {a0}"
            );
        }
    }

    #[test]
    fn coating_delta_inverts_s0() {
        let phi = 0.634;
        for delta in [1e-3, 0.02, 0.055] {
            let (s0, _) = dn_coating_alpha(phi, delta);
            assert!((dn_coating_delta(phi, s0).unwrap() - delta).abs() < 1e-12);
        }
        assert!(dn_coating_delta(phi, 1.5).is_err());
    }

    #[test]
    fn given_alpha_matches_the_saturation_route() {
        let m = Materials::HYDRATE;
        let r = dvorkin_nur(&m, DnScheme::Coating, 0.37, 7.8, 0.2).unwrap();
        let q = dvorkin_nur_at_alpha(&m, 0.37, 7.8, r.alpha).unwrap();
        assert_eq!(r, q);
        assert!(dvorkin_nur_at_alpha(&m, 0.37, 7.8, f64::NAN).is_err());
    }
}
