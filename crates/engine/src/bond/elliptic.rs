//! Complete elliptic integrals by the arithmetic-geometric mean, and the surface influence of
//! a uniformly loaded disk on an elastic half-space (Johnson, *Contact Mechanics*, §3.4).
//!
//! Both are used by the slab bond model ([`super::slab`]) to build ring (annulus) elements
//! with exact influence coefficients.

use std::f64::consts::FRAC_PI_2;

/// Complete elliptic integrals of the first and second kind, (K(k), E(k)), for modulus
/// `k` ∈ [0, 1) (not the parameter m = k²), by the arithmetic-geometric mean:
/// a₀ = 1, b₀ = √(1-k²), c₀ = k; K = π/(2 a_N), E = K (1 - Σₙ 2ⁿ⁻¹ cₙ²)
/// (Abramowitz & Stegun 17.6). Converges quadratically: 4–6 steps reach 1e-16 for k ≤ 0.999.
/// Returns K = ∞ at k = 1. b₀ is formed as √((1-k)(1+k)): 1 - k² from k² would lose the
/// digits of the small complementary modulus near k = 1 (K off by 2e-11 at k = 1 - 1e-9).
pub fn ellip_ke(k: f64) -> (f64, f64) {
    let k2 = k * k;
    if k2 >= 1.0 {
        return (f64::INFINITY, 1.0);
    }
    let mut a = 1.0;
    let k = k.abs();
    let mut b = ((1.0 - k) * (1.0 + k)).sqrt();
    let mut sum = 0.5 * k2; // 2^{-1} c_0²
    let mut pow = 0.5;
    for _ in 0..40 {
        let c = 0.5 * (a - b);
        let an = 0.5 * (a + b);
        b = (a * b).sqrt();
        a = an;
        pow *= 2.0;
        sum += pow * c * c;
        // c_{n+1} = c_n²/(4 a_{n+1}): once c ≤ 1e-8 a the next step changes a and the sum
        // by < 1e-16 relative, so stopping here is at full double precision.
        if c.abs() <= 1e-8 * a {
            a = 0.5 * (a + b);
            break;
        }
    }
    let kk = FRAC_PI_2 / a;
    (kk, kk * (1.0 - sum))
}

/// ∫_{disk of radius c} dA_σ / |x - σ| at a point x at distance `r` from the disk centre
/// (lengths in any unit; the result has that unit). This is (πE/(1-ν²)) times the normal
/// surface displacement under unit uniform pressure (Johnson eq. 3.39–3.40):
/// inside (r ≤ c): 4c E(r/c); outside (r > c): 4r [E(c/r) - (1 - c²/r²) K(c/r)].
pub fn disk_influence(r: f64, c: f64) -> f64 {
    if c <= 0.0 {
        return 0.0;
    }
    if r <= c {
        let (_, e) = ellip_ke(r / c);
        4.0 * c * e
    } else {
        let k = c / r;
        let (kk, e) = ellip_ke(k);
        4.0 * r * (e - (1.0 - k * k) * kk)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn elliptic_integrals_match_reference_values() {
        // A&S Table 17.1 / DLMF 19.2: K(0) = E(0) = π/2; m = 0.5 (k = 1/√2):
        // K = 1.8540746773013719, E = 1.3506438810476755.
        let (k0, e0) = ellip_ke(0.0);
        assert!((k0 - PI / 2.0).abs() < 1e-15 && (e0 - PI / 2.0).abs() < 1e-15);
        let (k, e) = ellip_ke(0.5f64.sqrt());
        assert!((k - 1.854_074_677_301_372).abs() < 1e-14, "{k}");
        assert!((e - 1.350_643_881_047_675_5).abs() < 1e-14, "{e}");
        // Legendre relation E K' + E' K - K K' = π/2 at k = 0.3 (k' = √(1-k²)).
        let kp = (1.0f64 - 0.09).sqrt();
        let (k1, e1) = ellip_ke(0.3);
        let (k2, e2) = ellip_ke(kp);
        assert!((e1 * k2 + e2 * k1 - k1 * k2 - PI / 2.0).abs() < 1e-13);
    }

    #[test]
    fn disk_influence_is_continuous_at_the_rim_and_right_at_the_centre() {
        // Centre: ∫ dA/s = 2π c. Rim: 4c (E(1) = 1) from both formulas.
        assert!((disk_influence(0.0, 2.0) - 4.0 * PI).abs() < 1e-13);
        let inside = disk_influence(1.0 - 1e-12, 1.0);
        let outside = disk_influence(1.0 + 1e-12, 1.0);
        assert!((inside - 4.0).abs() < 1e-9 && (outside - 4.0).abs() < 1e-6);
        // Far field: total load π c² / r.
        let far = disk_influence(1e3, 1.0);
        assert!((far - PI / 1e3).abs() < 1e-9, "{far}");
    }
}
