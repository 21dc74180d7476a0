//! Analytic estimates of the moduli from network statistics (paper section 4;
//! docs/bond-model.md, docs/saturation.md): the Voigt upper bounds K^V, G^V (eq. 19), the
//! Reuss-type lower bound K^R (eqs. 20–21, corrected), the Dvorkin-Nur cemented-sand scheme
//! ([`dvorkin_nur`]) and wave velocities.
//!
//! Units: internal ([`crate::units`]: lengths in R, stiffnesses in Ẽ_g R, forces in Ẽ_g R²,
//! moduli in Ẽ_g) unless a name ends in `_pa` (Pa) or `_m_s` (m/s).

pub mod dvorkin_nur;

use crate::network::BondNetwork;
use std::f64::consts::PI;

/// Voigt bulk modulus from ⟨k_n r²⟩ (exact form of eq. 19), in Ẽ_g:
/// K^V = z Φ ⟨k_n r²⟩ / (24 π R³), with z = 2 N_bonds / N the coordination number over all N
/// grains, Φ the solid fraction (so that z Φ / ((4/3)π R³) = 2 N_bonds / V), ⟨k_n r²⟩ in
/// Ẽ_g R³ (r the centre distance).
pub fn voigt_bulk(z: f64, phi: f64, mean_kn_r2: f64) -> f64 {
    z * phi * mean_kn_r2 / (24.0 * PI)
}

/// Voigt shear modulus from ⟨k_n r²⟩, ⟨k_t r²⟩ (exact form of eq. 19), in Ẽ_g:
/// G^V = z Φ/(8π R³) [⟨k_n r²⟩/5 + 3⟨k_t r²⟩/10].
pub fn voigt_shear(z: f64, phi: f64, mean_kn_r2: f64, mean_kt_r2: f64) -> f64 {
    z * phi / (8.0 * PI) * (0.2 * mean_kn_r2 + 0.3 * mean_kt_r2)
}

/// Voigt bulk modulus with ⟨k_n r²⟩ ≈ 4R²⟨k_n⟩ (right side of eq. 19), in Ẽ_g:
/// K^V ≈ z Φ ⟨k_n⟩/(6π R); ⟨k_n⟩ in Ẽ_g R.
pub fn voigt_bulk_4r2(z: f64, phi: f64, mean_kn: f64) -> f64 {
    voigt_bulk(z, phi, 4.0 * mean_kn)
}

/// Voigt shear modulus with ⟨k r²⟩ ≈ 4R²⟨k⟩ (right side of eq. 19), in Ẽ_g:
/// G^V ≈ z Φ/(2π R) [⟨k_n⟩/5 + 3⟨k_t⟩/10].
pub fn voigt_shear_4r2(z: f64, phi: f64, mean_kn: f64, mean_kt: f64) -> f64 {
    voigt_shear(z, phi, 4.0 * mean_kn, 4.0 * mean_kt)
}

/// Voigt bounds of a network: (K^V, G^V) in Ẽ_g.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Voigt {
    /// K^V, exact ⟨k_n r²⟩ form (eq. 19).
    pub bulk: f64,
    /// G^V, exact ⟨k r²⟩ form (eq. 19).
    pub shear: f64,
    /// K^V with ⟨k_n r²⟩ ≈ 4R²⟨k_n⟩.
    pub bulk_4r2: f64,
    /// G^V with ⟨k r²⟩ ≈ 4R²⟨k⟩.
    pub shear_4r2: f64,
}

/// Voigt estimates (eq. 19) of `net` at solid fraction `phi` (dimensionless), using
/// z = 2 N_bonds / N over all N grains of the pack ([`BondNetwork::z`]) and the bond
/// averages over the network's bonds. Zero for a network without bonds.
pub fn voigt_network(net: &BondNetwork, phi: f64) -> Voigt {
    let n = net.bonds.len();
    if n == 0 {
        return Voigt {
            bulk: 0.0,
            shear: 0.0,
            bulk_4r2: 0.0,
            shear_4r2: 0.0,
        };
    }
    let (mut kn, mut kt, mut knr2, mut ktr2) = (0.0, 0.0, 0.0, 0.0);
    for b in &net.bonds {
        let r2: f64 = b.branch.iter().map(|x| x * x).sum();
        kn += b.kn;
        kt += b.kt;
        knr2 += b.kn * r2;
        ktr2 += b.kt * r2;
    }
    let inv = 1.0 / n as f64;
    let z = net.z();
    Voigt {
        bulk: voigt_bulk(z, phi, knr2 * inv),
        shear: voigt_shear(z, phi, knr2 * inv, ktr2 * inv),
        bulk_4r2: voigt_bulk_4r2(z, phi, kn * inv),
        shear_4r2: voigt_shear_4r2(z, phi, kn * inv, kt * inv),
    }
}

/// One pre-cementation contact as seen by the Reuss bound: its forces before cementation and
/// the stiffnesses of the bond that cements it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReussContact {
    /// Normal force F_N > 0 before cementation, Ẽ_g R².
    pub f_n: f64,
    /// Squared tangential force |F_T|², (Ẽ_g R²)².
    pub f_t2: f64,
    /// Centre distance r, R.
    pub r: f64,
    /// Normal bond stiffness k_n after cementation, Ẽ_g R.
    pub kn: f64,
    /// Tangential bond stiffness k_t after cementation, Ẽ_g R.
    pub kt: f64,
}

/// Reuss-type lower bound on the bulk modulus, in Ẽ_g, from the contacts of a cell of volume
/// `volume` (R³) that carried force before cementation.
///
/// # Derivation (minimum complementary energy; corrects eq. 20)
/// Before cementation the contact forces F⁰ balance every grain under the isotropic pressure
/// P = (1/3V) Σ_c F_N r (the contact-force stress, trace/3). After cementation, λF⁰ on the
/// same contacts (zero elsewhere, no moments) is still statically admissible with the
/// macroscopic stress σ = λP·1. Among admissible fields the true one minimises the
/// complementary energy, so for σ = λP·1
///
/// $$ \frac{(\lambda P)^2 V}{2K} \le \frac{\lambda^2}{2}\sum_c\Big(\frac{F_N^2}{k_n} +
/// \frac{|F_T|^2}{k_t}\Big) \quad\Rightarrow\quad
/// K \ge K^R = \frac{V P^2}{\sum_c (F_N^2/k_n + |F_T|^2/k_t)} . $$
///
/// With N_c contacts, r ≈ 2R and N_c/V = z_c Φ·3/(8π R³) this is eq. (21),
/// K^R = z_c Φ ⟨k_n⟩_c/(6π R Z̃), with Z̃ = (⟨k_n⟩_c/⟨F_N⟩²) ⟨(F_N²/k_n)[1 + (k_n/k_t)
/// F_T²/F_N²]⟩ — the bracket of eq. (20) reads k_t/k_n in the transcription, which is not
/// the complementary energy (docs/bond-model.md, "Reading the paper"). Returns 0 if no contact carries force.
pub fn reuss_bulk(volume: f64, contacts: &[ReussContact]) -> f64 {
    let (mut p3v, mut energy) = (0.0, 0.0);
    for c in contacts.iter().filter(|c| c.f_n > 0.0) {
        p3v += c.f_n * c.r;
        energy += c.f_n * c.f_n / c.kn + if c.f_t2 > 0.0 { c.f_t2 / c.kt } else { 0.0 };
    }
    if energy <= 0.0 || volume <= 0.0 {
        return 0.0;
    }
    let p = p3v / (3.0 * volume);
    volume * p * p / energy
}

/// Z̃ of eq. (20) with the corrected bracket [1 + (k_n/k_t) F_T²/F_N²], dimensionless.
pub fn z_tilde(contacts: &[ReussContact]) -> f64 {
    let c: Vec<&ReussContact> = contacts.iter().filter(|c| c.f_n > 0.0).collect();
    if c.is_empty() {
        return 0.0;
    }
    let n = c.len() as f64;
    let kn = c.iter().map(|c| c.kn).sum::<f64>() / n;
    let fnm = c.iter().map(|c| c.f_n).sum::<f64>() / n;
    let e = c
        .iter()
        .map(|c| c.f_n * c.f_n / c.kn * (1.0 + c.kn / c.kt * c.f_t2 / (c.f_n * c.f_n)))
        .sum::<f64>()
        / n;
    kn * e / (fnm * fnm)
}

/// Eq. (21): K^R = z_c Φ ⟨k_n⟩_c / (6π R Z̃), in Ẽ_g (the r ≈ 2R form of [`reuss_bulk`]).
pub fn reuss_bulk_eq21(z_c: f64, phi: f64, mean_kn_c: f64, z_tilde: f64) -> f64 {
    z_c * phi * mean_kn_c / (6.0 * PI * z_tilde)
}

/// The Reuss contacts of a network: its bonds with a pre-cementation normal force.
pub fn reuss_contacts(net: &BondNetwork) -> Vec<ReussContact> {
    net.bonds
        .iter()
        .filter(|b| b.f_n > 0.0)
        .map(|b| ReussContact {
            f_n: b.f_n,
            f_t2: b.f_t.iter().map(|x| x * x).sum(),
            r: b.branch.iter().map(|x| x * x).sum::<f64>().sqrt(),
            kn: b.kn,
            kt: b.kt,
        })
        .collect()
}

/// K^R of a network ([`reuss_bulk`] over [`reuss_contacts`], V = L³), in Ẽ_g.
pub fn reuss_network(net: &BondNetwork) -> f64 {
    reuss_bulk(net.volume(), &reuss_contacts(net))
}

/// P- and S-wave velocities (m/s) of a medium with bulk and shear moduli (Pa) and density
/// (kg/m³): Vp = √((K + 4G/3)/ρ), Vs = √(G/ρ) (docs/saturation.md).
pub fn velocities_m_s(bulk_pa: f64, shear_pa: f64, density_kg_m3: f64) -> (f64, f64) {
    (
        ((bulk_pa + 4.0 * shear_pa / 3.0) / density_kg_m3).sqrt(),
        (shear_pa / density_kg_m3).sqrt(),
    )
}

/// Dry density of the cemented pack, kg/m³: ρ = (1-φ₀) ρ_grain + S φ₀ ρ_cement
/// (porosity φ₀ before cementation, saturation S; docs/saturation.md).
pub fn dry_density(porosity: f64, saturation: f64, grain_kg_m3: f64, cement_kg_m3: f64) -> f64 {
    (1.0 - porosity) * grain_kg_m3 + saturation * porosity * cement_kg_m3
}
