//! Grain and cement materials and every derived modulus of the paper (section 2, eqs. 4–10;
//! docs/bond-model.md, "Reading the paper").
//!
//! All moduli here are in Pa (SI, as at the edges); the dimensionless groups Λ_n, Λ_t, β_n,
//! β_t are what the bond model consumes.

use crate::error::Result;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Elastic grain material (isotropic, linear).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Grain {
    /// Young modulus E_g, Pa (glass: 70 GPa).
    pub young_pa: f64,
    /// Poisson ratio ν_g, dimensionless (glass: 0.3).
    pub poisson: f64,
    /// Density, kg/m³ (glass: 2500), used for wave velocities only.
    #[serde(default = "default_grain_density")]
    pub density_kg_m3: f64,
}

/// Elastic cement material (isotropic, linear).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Cement {
    /// Shear modulus G_c, Pa (methane hydrate: 3.55 GPa).
    pub shear_pa: f64,
    /// Poisson ratio ν_c, dimensionless (hydrate: 0.3).
    pub poisson: f64,
    /// Density, kg/m³ (hydrate: 900), used for wave velocities only.
    #[serde(default = "default_cement_density")]
    pub density_kg_m3: f64,
}

fn default_grain_density() -> f64 {
    2500.0
}
fn default_cement_density() -> f64 {
    900.0
}

impl Grain {
    /// Glass beads of the paper: E_g = 70 GPa, ν_g = 0.3, 2500 kg/m³.
    pub const GLASS: Grain = Grain {
        young_pa: 70.0e9,
        poisson: 0.3,
        density_kg_m3: 2500.0,
    };

    /// Quartz: E_g = 94.5 GPa, ν_g = 0.074 (from K = 37 GPa, G = 44 GPa of the
    /// rock-physics handbooks), 2650 kg/m³.
    pub const QUARTZ: Grain = Grain {
        young_pa: 94.5e9,
        poisson: 0.074,
        density_kg_m3: 2650.0,
    };

    /// Steel: E_g = 210 GPa, ν_g = 0.29, 7850 kg/m³.
    pub const STEEL: Grain = Grain {
        young_pa: 210.0e9,
        poisson: 0.29,
        density_kg_m3: 7850.0,
    };

    /// The grain materials by name: the paper's glass, quartz and steel.
    pub const NAMED: [(&'static str, Grain); 3] = [
        ("glass", Grain::GLASS),
        ("quartz", Grain::QUARTZ),
        ("steel", Grain::STEEL),
    ];

    /// The name of this material among [`Grain::NAMED`], if it is one of them.
    pub fn name(&self) -> Option<&'static str> {
        Grain::NAMED
            .iter()
            .find(|(_, g)| g == self)
            .map(|(n, _)| *n)
    }

    /// Shear modulus G_g = E_g / (2(1+ν_g)), Pa.
    pub fn shear_pa(&self) -> f64 {
        self.young_pa / (2.0 * (1.0 + self.poisson))
    }
    /// Normal contact modulus Ẽ_g = E_g/(1-ν_g²), Pa (eq. 4).
    pub fn e_tilde_pa(&self) -> f64 {
        self.young_pa / (1.0 - self.poisson * self.poisson)
    }
    /// Tangential contact modulus E*_g = 2G_g/(1-ν_g/2), Pa (eq. 8).
    pub fn e_star_pa(&self) -> f64 {
        2.0 * self.shear_pa() / (1.0 - self.poisson / 2.0)
    }
    /// Bulk modulus K_g = E_g/(3(1-2ν_g)), Pa.
    pub fn bulk_pa(&self) -> f64 {
        self.young_pa / (3.0 * (1.0 - 2.0 * self.poisson))
    }
    /// Rigid-limit ratio k_t^R/k_n^R = E*_g/Ẽ_g = (2-2ν_g)/(2-ν_g) (eqs. 7, 8, 11); 0.824 for ν_g = 0.3.
    pub fn rigid_kt_over_kn(&self) -> f64 {
        (2.0 - 2.0 * self.poisson) / (2.0 - self.poisson)
    }
    /// Stiffness number κ = (Ẽ_g/P)^(2/3) at pressure `p_pa` (eq. 16), dimensionless.
    pub fn kappa(&self, p_pa: f64) -> f64 {
        (self.e_tilde_pa() / p_pa).powf(2.0 / 3.0)
    }

    /// Check E_g > 0, -1 < ν_g < 0.5, density > 0, all finite: the catalogue's ranges
    /// ([`crate::catalogue::check`], the one validator and its message).
    pub fn validate(&self) -> Result<()> {
        use crate::catalogue::Param;
        Param::GrainE.check(self.young_pa)?;
        Param::GrainNu.check(self.poisson)?;
        Param::GrainDensity.check(self.density_kg_m3)
    }
}

impl Cement {
    /// Methane hydrate of the paper: G_c = 3.55 GPa, ν_c = 0.3 (section 3.3).
    pub const HYDRATE: Cement = Cement {
        shear_pa: 3.55e9,
        poisson: 0.3,
        density_kg_m3: 900.0,
    };

    /// Oedometric modulus M_c = 2(1-ν_c)/(1-2ν_c) G_c, Pa (eq. 4).
    pub fn oedometric_pa(&self) -> f64 {
        2.0 * (1.0 - self.poisson) / (1.0 - 2.0 * self.poisson) * self.shear_pa
    }
    /// Young modulus E_c = 2(1+ν_c) G_c, Pa.
    pub fn young_pa(&self) -> f64 {
        2.0 * (1.0 + self.poisson) * self.shear_pa
    }
    /// Bulk modulus K_c = 2G_c(1+ν_c)/(3(1-2ν_c)), Pa.
    pub fn bulk_pa(&self) -> f64 {
        2.0 * self.shear_pa * (1.0 + self.poisson) / (3.0 * (1.0 - 2.0 * self.poisson))
    }

    /// Check G_c > 0, -1 < ν_c < 0.5, density > 0, all finite: the catalogue's ranges
    /// ([`crate::catalogue::check`]).
    pub fn validate(&self) -> Result<()> {
        use crate::catalogue::Param;
        Param::CementG.check(self.shear_pa)?;
        Param::CementNu.check(self.poisson)?;
        Param::CementDensity.check(self.density_kg_m3)
    }
}

/// Poisson ratio ν_c of the paper's stiff cement, dimensionless.
///
/// Section 3.3 gives G_c = G_g = 26.9 GPa with Λ_n ≈ 0.52 and Λ_t(1−ν_g/2) ≈ 0.27. Eq. (9)
/// gives Λ_t(1−ν_g/2) = (1−ν_g/2)/π = 0.2706 for any ν_c. Eq. (5) with G_c = G_g reads
/// Λ_n = (1−ν_g) · 2(1−ν_c)/(1−2ν_c) / π, which is 0.52 for ν_c = 0.1251 (0.5199 at 0.125)
/// and 0.78 for ν_c = ν_g = 0.3. So the paper's stiff cement has ν_c ≈ 0.125 (its β_n range
/// 0.115–1.15 confirms it); docs/bond-model.md gives the derivation.
pub const STIFF_CEMENT_POISSON: f64 = 0.125;

/// A grain/cement pair: everything the bond model needs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Materials {
    pub grain: Grain,
    pub cement: Cement,
}

impl Default for Materials {
    /// The paper's hydrate case: glass grains, G_c = 3.55 GPa, ν_c = 0.3.
    fn default() -> Self {
        Materials::HYDRATE
    }
}

impl Materials {
    /// Glass beads with methane-hydrate cement (paper's main case): Λ_n ≈ 0.103.
    pub const HYDRATE: Materials = Materials {
        grain: Grain::GLASS,
        cement: Cement::HYDRATE,
    };

    /// Glass beads with the paper's stiff cement (section 3.3, Fig. 14): G_c = G_g and
    /// ν_c = [`STIFF_CEMENT_POISSON`], so that Λ_n ≈ 0.52 and Λ_t(1−ν_g/2) ≈ 0.27 as stated.
    pub fn stiff_cement() -> Materials {
        Materials::HYDRATE.with_stiff_cement()
    }

    /// The same grain with the stiff cement of section 3.3: G_c = G_g of this grain,
    /// ν_c = [`STIFF_CEMENT_POISSON`], the cement density unchanged. This is the cement of
    /// the paper's reference K^rigid, G^rigid (Fig. 14): the bond model is run with it, the
    /// rigid-punch laws (eqs. 7, 11) are not ([`crate::bond::rigid_punch`]).
    pub fn with_stiff_cement(&self) -> Materials {
        let mut m = *self;
        m.cement.shear_pa = self.grain.shear_pa();
        m.cement.poisson = STIFF_CEMENT_POISSON;
        m
    }

    /// The variant G_c = G_g with ν_c = ν_g (Λ_t as the paper's, Λ_n ≈ 0.78 for glass
    /// instead of its 0.52): shows how much the reference depends on ν_c.
    pub fn with_stiff_cement_same_poisson(&self) -> Materials {
        let mut m = self.with_stiff_cement();
        m.cement.poisson = self.grain.poisson;
        m
    }

    /// Validate both materials.
    pub fn validate(&self) -> Result<()> {
        self.grain.validate()?;
        self.cement.validate()
    }

    /// Λ_n = 2M_c/(π Ẽ_g), dimensionless (eq. 5); 0.10283 in the hydrate case.
    pub fn lambda_n(&self) -> f64 {
        2.0 * self.cement.oedometric_pa() / (PI * self.grain.e_tilde_pa())
    }
    /// Λ_t = G_c/(π G_g), dimensionless (eq. 9).
    pub fn lambda_t(&self) -> f64 {
        self.cement.shear_pa / (PI * self.grain.shear_pa())
    }
    /// Λ_t (1-ν_g/2) = 2G_c/(π E*_g), dimensionless (eq. 9); 0.035676 in the hydrate case.
    pub fn lambda_t_eff(&self) -> f64 {
        2.0 * self.cement.shear_pa / (PI * self.grain.e_star_pa())
    }
    /// β_n = α/Λ_n with α = a/R, dimensionless (eq. 6).
    pub fn beta_n(&self, alpha: f64) -> f64 {
        alpha / self.lambda_n()
    }
    /// β_t = α/(Λ_t(1-ν_g/2)), dimensionless (eq. 10).
    pub fn beta_t(&self, alpha: f64) -> f64 {
        alpha / self.lambda_t_eff()
    }
    /// E*_g/Ẽ_g: the tangential rigid-punch stiffness in internal units is this times `a`.
    pub fn e_star_over_e_tilde(&self) -> f64 {
        self.grain.e_star_pa() / self.grain.e_tilde_pa()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hydrate_case_check_values() {
        let m = Materials::HYDRATE;
        // Check values of docs/bond-model.md, given to 5 digits.
        assert!((m.lambda_n() - 0.10283).abs() < 5e-5, "{}", m.lambda_n());
        assert!(
            (m.lambda_t_eff() - 0.035676).abs() < 5e-6,
            "{}",
            m.lambda_t_eff()
        );
        assert!((m.grain.shear_pa() - 26.92e9).abs() < 0.01e9);
        assert!((m.grain.rigid_kt_over_kn() - 0.8235).abs() < 1e-3);
        // κ at 100 kPa: 8395 (Table 1).
        assert!(
            (m.grain.kappa(1e5) - 8395.0).abs() < 2.0,
            "{}",
            m.grain.kappa(1e5)
        );
    }

    #[test]
    fn stiff_cement_against_section_3_3() {
        // Section 3.3: G_c = G_g, Λ_n ≈ 0.52, Λ_t(1-ν_g/2) ≈ 0.27, β_n 0.115–1.15, β_t
        // 0.222–2.22 for α 0.06–0.6. ν_c = 0.125 reproduces all four; ν_c = ν_g does not.
        let m = Materials::stiff_cement();
        assert!((m.cement.shear_pa / m.grain.shear_pa() - 1.0).abs() < 1e-15);
        assert!((m.lambda_n() - 0.52).abs() < 0.002, "{}", m.lambda_n());
        assert!((m.lambda_t_eff() - 0.27).abs() < 0.002);
        assert!((m.beta_n(0.06) - 0.115).abs() < 0.001 && (m.beta_n(0.6) - 1.15).abs() < 0.01);
        assert!((m.beta_t(0.06) - 0.222).abs() < 0.001 && (m.beta_t(0.6) - 2.22).abs() < 0.01);
        let v = Materials::HYDRATE.with_stiff_cement_same_poisson();
        assert!((v.lambda_n() - 0.78).abs() < 0.005, "{}", v.lambda_n());
        assert_eq!(v.lambda_t_eff(), m.lambda_t_eff());
    }

    #[test]
    fn invalid_materials_are_rejected_with_the_parameter_name() {
        let mut m = Materials::HYDRATE;
        m.cement.poisson = 0.5;
        let e = m.validate().unwrap_err().to_string();
        assert!(e.contains("cement-nu"), "{e}");
        let mut m = Materials::HYDRATE;
        m.grain.young_pa = f64::NAN;
        assert!(m.validate().unwrap_err().to_string().contains("grain-e"));
        let mut m = Materials::HYDRATE;
        m.cement.shear_pa = -1.0;
        assert!(m.validate().is_err());
    }
}
