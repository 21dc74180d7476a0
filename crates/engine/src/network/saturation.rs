//! Cement saturation S = cement volume / pore volume (paper section 3.2, Appendix B), computed
//! two ways: exactly from the geometry of every bond, and from the Appendix B formulas.
//! Lengths in R. See `docs/saturation.md` for why the two differ.
//!
//! Pore volume: (1 − Φ) L³ with the nominal Φ = N (4/3)π R³ / L³, as in the paper (the
//! contact overlaps, ~10⁻⁹ of the grain volume at 100 kPa, are not subtracted).

use std::f64::consts::PI;

mod union;
pub use union::{Bridge, UNION_SAMPLES, UNION_SEED, UnionVolume, union_volume};

/// Volume of a cement cylinder of radius `a` on the axis of two rigid unit spheres whose
/// centres are `r` apart, outside both spheres (bridging bond, Fig. 1a), in R³:
///
/// V = ∫_{ρ₀}^{a} 2πρ [r − 2√(1 − ρ²)] dρ = π r (a² − ρ₀²) − (4π/3)[(1 − ρ₀²)^{3/2} − (1 − a²)^{3/2}],
///
/// where ρ₀ = √(1 − r²/4) is the radius of the circle where the spheres intersect (ρ₀ = 0 for
/// r ≥ 2). For a precompressed contact use [`contact_bridge_volume`], which accounts for the
/// Hertz flattening. Returns 0 when a ≤ ρ₀.
pub fn bridge_volume(a: f64, r: f64) -> f64 {
    let rho0_sq = (1.0 - 0.25 * r * r).max(0.0);
    let a_sq = a * a;
    if a_sq <= rho0_sq {
        return 0.0;
    }
    // (1 − ρ₀²)^{3/2} − (1 − a²)^{3/2}, without cancellation for small radii.
    let caps = pow32_1m(rho0_sq) - pow32_1m(a_sq);
    (PI * r * (a_sq - rho0_sq) - 4.0 * PI / 3.0 * caps).max(0.0)
}

/// Volume of a cement cylinder of radius `a` around a Hertz contact of radius `b` between
/// unit spheres with centres `r` apart, R³: the space between the *deformed* surfaces for
/// b < ρ < a (zero if a ≤ b).
///
/// Each surface outside the contact is displaced by (Johnson, *Contact Mechanics*, eq. 3.42)
/// u(ρ) = (h/2π) [(2 − x²) asin(1/x) + √(x² − 1)], x = ρ/b, with the Hertz approach
/// h = 2b²/R; the gap is the rigid one, r − 2√(1 − ρ²), plus 2u(ρ). Integrating,
/// V = π r (a² − b²) − (4π/3)[(1 − b²)^{3/2} − (1 − a²)^{3/2}] + 2 h b² [G(a/b) − 3π/8],
/// G(x) = (x² − x⁴/4) asin(1/x) + (3/4)√(x²−1) + (1/4)(x²−1)^{3/2}. For a ≫ b the last term is
/// (8/3) h a b: the deformation gives back a fraction ≈ 0.85 b/a of the volume π a² h that
/// the centres' approach removes. With b = 0 this is [`bridge_volume`] at r.
pub fn contact_bridge_volume(a: f64, r: f64, b: f64) -> f64 {
    if b <= 0.0 {
        return bridge_volume(a, r);
    }
    if a <= b {
        return 0.0;
    }
    let (a_sq, b_sq) = (a * a, b * b);
    let rigid = PI * r * (a_sq - b_sq) - 4.0 * PI / 3.0 * (pow32_1m(b_sq) - pow32_1m(a_sq));
    let x = a / b;
    let s = (x * x - 1.0).sqrt();
    let g = (x * x - 0.25 * x.powi(4)) * (1.0 / x).asin() + 0.75 * s + 0.25 * s.powi(3);
    let h = 2.0 * b_sq;
    (rigid + 2.0 * h * b_sq * (g - 3.0 * PI / 8.0)).max(0.0)
}

/// (1 − x)^{3/2} for x ∈ [0, 1].
fn pow32_1m(x: f64) -> f64 {
    (1.5 * (-x.min(1.0)).ln_1p()).exp()
}

/// Volume of the lens where two spheres of radius `s` with centres `r` apart intersect, R³:
/// π (4s + r)(2s − r)² / 12, zero for r ≥ 2s.
pub fn lens_volume(s: f64, r: f64) -> f64 {
    if r >= 2.0 * s {
        0.0
    } else {
        PI * (4.0 * s + r) * (2.0 * s - r).powi(2) / 12.0
    }
}

/// Volume of a coating layer of thickness `delta` on one unit sphere, (4π/3)[(1+Δ)³ − 1], R³.
pub fn shell_volume(delta: f64) -> f64 {
    4.0 * PI / 3.0 * (3.0 * delta + 3.0 * delta * delta + delta.powi(3))
}

/// Cement counted twice when the layers of two grains with centres `r` apart intersect
/// (coating, Fig. 1b), R³: lens of the coated spheres minus lens of the bare grains.
///
/// With pairwise inclusion–exclusion, cement = N·shell − Σ_pairs this (exact as long as no
/// three coated spheres share a point; three mutually touching unit spheres have a common
/// point only if 1 + Δ > 2/√3, i.e. Δ > 0.155 R; the engine accepts Δ ≤ 0.15 R).
pub fn coating_double_count(delta: f64, r: f64) -> f64 {
    lens_volume(1.0 + delta, r) - lens_volume(1.0, r)
}

/// Pore volume (1 − Φ) L³ of a cell of side `cell` with `n` unit spheres, R³.
pub fn pore_volume(n: usize, cell: f64) -> f64 {
    cell.powi(3) - n as f64 * 4.0 * PI / 3.0
}

/// Power law z(h) = z_c + A h^m (eq. B.3), h in R.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct PowerLaw {
    /// Prefactor A, in R^{−m}.
    pub a: f64,
    /// Exponent m, dimensionless (paper: 0.4–0.6).
    pub m: f64,
    /// Fit range, in R.
    pub h_min: f64,
    pub h_max: f64,
}

/// Least-squares fit of log(z(h) − z_c) = log A + m log h (the power law of eq. B.3) over
/// `samples` pairs (h, z(h) − z_c) with positive values; None if fewer than 3 usable points.
/// The sums are centred on the means, which keeps the exponent on a narrow range of h.
pub fn fit_power_law(samples: &[(f64, f64)]) -> Option<PowerLaw> {
    let pts: Vec<(f64, f64)> = samples
        .iter()
        .filter(|(h, dz)| *h > 0.0 && *dz > 0.0)
        .map(|(h, dz)| (h.ln(), dz.ln()))
        .collect();
    if pts.len() < 3 {
        return None;
    }
    let n = pts.len() as f64;
    let (sx, sy) = pts.iter().fold((0.0, 0.0), |(a, b), (x, y)| (a + x, b + y));
    let (mx, my) = (sx / n, sy / n);
    let (sxy, sxx) = pts.iter().fold((0.0, 0.0), |(a, b), (x, y)| {
        (a + (x - mx) * (y - my), b + (x - mx) * (x - mx))
    });
    let m = sxy / sxx;
    let hs = samples.iter().filter(|(h, dz)| *h > 0.0 && *dz > 0.0);
    let (h_min, h_max) = hs.fold((f64::INFINITY, 0.0f64), |(a, b), (h, _)| {
        (a.min(*h), b.max(*h))
    });
    Some(PowerLaw {
        a: (my - m * mx).exp(),
        m,
        h_min,
        h_max,
    })
}

/// Bridging saturation of eq. (B.4), with a = α R and h0 in R:
/// S = 3Φ/(8(1−Φ)) { z (α⁴/2 + α⁶/12) + z_d m/(m+1) α² h0 }, z_d = z − z_c.
pub fn appendix_b_bridging(phi: f64, z: f64, z_c: f64, alpha: f64, h0: f64, m: f64) -> f64 {
    let a2 = alpha * alpha;
    let con = z * (a2 * a2 / 2.0 + a2 * a2 * a2 / 12.0);
    let dis = (z - z_c) * m / (m + 1.0) * a2 * h0;
    3.0 * phi / (8.0 * (1.0 - phi)) * (con + dis)
}

/// Bridging saturation of eqs. (B.1) + (B.2) with the integral ∫₀^{h0} h z'(h) dh taken from
/// the actual gaps (`sum_gaps` = Σ h over gap bonds, in R, so the integral is 2 Σh / N):
/// the same small-α, no-deformation approximations as (B.4) but no power law.
pub fn appendix_b_bridging_direct(phi: f64, z: f64, alpha: f64, sum_gaps: f64, n: usize) -> f64 {
    let a2 = alpha * alpha;
    let integral = 2.0 * sum_gaps / n as f64;
    3.0 * phi / (8.0 * (1.0 - phi)) * (z * (a2 * a2 / 2.0 + a2 * a2 * a2 / 12.0) + a2 * integral)
}

/// Coating saturation S₀ of eq. (B.6): Φ/(1−Φ) [3Δ + 3Δ² + Δ³] (Δ in R), the layer volume
/// without the intersection correction S₁ (the paper: S₁/S < 3 % for its Δ).
pub fn appendix_b_coating(phi: f64, delta: f64) -> f64 {
    phi / (1.0 - phi) * (3.0 * delta + 3.0 * delta * delta + delta.powi(3))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn touching_bridge_volume_matches_the_series_of_b1() {
        // r = 2: V = π (α⁴/2 + α⁶/12 + α⁸/32 + …); the series to α⁶ is B.1's bracket.
        for a in [0.06, 0.2, 0.6] {
            let v = bridge_volume(a, 2.0);
            let s = PI * (a.powi(4) / 2.0 + a.powi(6) / 12.0);
            assert!(
                (v - s).abs() <= 0.05 * s * a * a + 1e-15,
                "a = {a}: {v} vs {s}"
            );
            assert!(v > s, "higher-order terms are positive");
        }
    }

    #[test]
    fn gap_bridge_adds_the_cylinder_length() {
        let (a, h) = (0.2, 0.05);
        let dv = bridge_volume(a, 2.0 + h) - bridge_volume(a, 2.0);
        assert!((dv - PI * a * a * h).abs() < 1e-14);
    }

    #[test]
    fn bridge_inside_the_overlap_lens_has_no_volume() {
        // Overlap h = 0.01: lens radius ρ₀ = √(1 − 0.995²) ≈ 0.0999.
        assert_eq!(bridge_volume(0.09, 1.99), 0.0);
        assert!(bridge_volume(0.11, 1.99) > 0.0);
    }

    #[test]
    fn hertz_correction_tends_to_8_3_h_a_b() {
        // a ≫ b: the deformation term → (8/3) h a b; check against the rigid volume at the
        // same centre distance (which lacks it) with h = 2b².
        let (a, b) = (0.5, 0.005);
        let h = 2.0 * b * b;
        let with = contact_bridge_volume(a, 2.0 - h, b);
        let rigid_from_b = PI * (2.0 - h) * (a * a - b * b)
            - 4.0 * PI / 3.0 * ((1.0 - b * b).powf(1.5) - (1.0 - a * a).powf(1.5));
        let extra = with - rigid_from_b;
        assert!(
            (extra / (8.0 / 3.0 * h * a * b) - 1.0).abs() < 0.02,
            "{extra}"
        );
    }

    #[test]
    fn lens_of_touching_spheres_vanishes() {
        assert_eq!(lens_volume(1.0, 2.0), 0.0);
        // Coincident spheres: the whole sphere.
        assert!((lens_volume(1.0, 0.0) - 4.0 * PI / 3.0).abs() < 1e-14);
    }

    #[test]
    fn power_law_is_recovered() {
        let s: Vec<(f64, f64)> = (1..20)
            .map(|k| {
                let h = 1e-3 * k as f64;
                (h, 3.0 * h.powf(0.5))
            })
            .collect();
        let p = fit_power_law(&s).unwrap();
        assert!((p.m - 0.5).abs() < 1e-12 && (p.a - 3.0).abs() < 1e-10);
    }
}
