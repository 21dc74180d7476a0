//! Cement volumes and saturations (section 3.2, Appendix B; docs/saturation.md): each
//! volume against a numerical integral of its definition, the Appendix B formulas
//! restated, and the (B.3) power-law fit.

use cempack_engine::network::saturation::{
    appendix_b_bridging, appendix_b_bridging_direct, appendix_b_coating, bridge_volume,
    coating_double_count, contact_bridge_volume, fit_power_law, lens_volume, pore_volume,
    shell_volume,
};
use std::f64::consts::PI;

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

/// ∫_{lo}^{hi} f by composite Simpson with n (even) intervals.
fn simpson(f: impl Fn(f64) -> f64, lo: f64, hi: f64, n: usize) -> f64 {
    let h = (hi - lo) / n as f64;
    let mut s = f(lo) + f(hi);
    for k in 1..n {
        s += f(lo + k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

/// The cylinder of radius a between unit spheres r apart, outside both: ∫ 2πρ (r − 2√(1 − ρ²)) dρ
/// over the radii where that length is positive.
fn bridge_by_quadrature(a: f64, r: f64) -> f64 {
    let rho0 = (1.0 - r * r / 4.0).max(0.0).sqrt();
    if a <= rho0 {
        return 0.0;
    }
    simpson(
        |rho| 2.0 * PI * rho * (r - 2.0 * (1.0 - rho * rho).sqrt()),
        rho0,
        a,
        20_000,
    )
}

#[test]
fn bridge_volume_is_the_integral_of_its_length() {
    for &(a, r) in &[
        (0.2, 2.0),
        (0.6, 2.0),
        (0.06, 2.0),
        (0.3, 2.1),
        (0.5, 2.4),
        (0.2, 1.995),
        (0.45, 1.96),
    ] {
        let v = bridge_volume(a, r);
        let q = bridge_by_quadrature(a, r);
        assert!(close(v, q, 1e-7), "a {a} r {r}: {v} vs {q}");
    }
    // Inside the overlap lens: nothing; at r = 2 the series π(α⁴/2 + α⁶/12 + …) from below.
    assert_eq!(bridge_volume(0.09, 1.99), 0.0);
    assert_eq!(bridge_volume(0.0, 2.0), 0.0);
    let a: f64 = 0.06;
    assert!(close(
        bridge_volume(a, 2.0),
        PI * (a.powi(4) / 2.0 + a.powi(6) / 12.0),
        1e-4
    ));
    // A gap adds the cylinder π a² h.
    assert!(close(
        bridge_volume(0.3, 2.05) - bridge_volume(0.3, 2.0),
        PI * 0.09 * 0.05,
        1e-12
    ));
}

/// The same bridge around a Hertz contact of radius b: the deformed gap r − 2√(1 − ρ²) + 2u(ρ)
/// for b < ρ < a, u(ρ) = (h/2π)[(2 − x²) asin(1/x) + √(x² − 1)], x = ρ/b, h = 2b².
fn contact_bridge_by_quadrature(a: f64, r: f64, b: f64) -> f64 {
    let h = 2.0 * b * b;
    let u = |rho: f64| {
        let x = rho / b;
        h / (2.0 * PI) * ((2.0 - x * x) * (1.0 / x).asin() + (x * x - 1.0).max(0.0).sqrt())
    };
    simpson(
        |rho| 2.0 * PI * rho * (r - 2.0 * (1.0 - rho * rho).sqrt() + 2.0 * u(rho)),
        b,
        a,
        200_000,
    )
}

#[test]
fn contact_bridge_volume_is_the_integral_of_the_deformed_gap() {
    for &(a, b) in &[(0.2, 0.02), (0.5, 0.05), (0.3, 0.2), (0.12, 0.1)] {
        let r = 2.0 - 2.0 * b * b;
        let v = contact_bridge_volume(a, r, b);
        let q = contact_bridge_by_quadrature(a, r, b);
        assert!(close(v, q, 1e-6), "a {a} b {b}: {v} vs {q}");
    }
    // b = 0 is the rigid bridge; a ≤ b leaves no room for cement.
    assert_eq!(
        contact_bridge_volume(0.3, 2.0, 0.0),
        bridge_volume(0.3, 2.0)
    );
    assert_eq!(
        contact_bridge_volume(0.3, 1.99, -0.1),
        bridge_volume(0.3, 1.99)
    );
    assert_eq!(contact_bridge_volume(0.1, 2.0, 0.1), 0.0);
    assert_eq!(contact_bridge_volume(0.1, 2.0, 0.2), 0.0);
}

#[test]
fn lens_shell_and_double_count() {
    // Lens of two spheres of radius s, centres r apart: π(4s + r)(2s − r)²/12.
    let (s, r) = (1.05f64, 2.0f64);
    assert!(close(
        lens_volume(s, r),
        PI * (4.0 * s + r) * (2.0 * s - r).powi(2) / 12.0,
        1e-15
    ));
    // Its quadrature: two caps of height s − r/2.
    let hcap = s - r / 2.0;
    let cap = PI * hcap * hcap * (3.0 * s - hcap) / 3.0;
    assert!(close(lens_volume(s, r), 2.0 * cap, 1e-13));
    assert_eq!(lens_volume(1.0, 2.0), 0.0);
    assert_eq!(lens_volume(1.0, 2.5), 0.0);
    // Shell of thickness Δ: (4π/3)((1 + Δ)³ − 1).
    for d in [1e-3f64, 0.05, 0.15] {
        assert!(close(
            shell_volume(d),
            4.0 * PI / 3.0 * ((1.0 + d).powi(3) - 1.0),
            1e-12
        ));
    }
    // Coated lens minus bare lens.
    let (d, r) = (0.05, 1.99);
    assert!(close(
        coating_double_count(d, r),
        lens_volume(1.0 + d, r) - lens_volume(1.0, r),
        1e-15
    ));
    assert!(coating_double_count(d, 2.05) > 0.0 && coating_double_count(d, 2.1) == 0.0);
    // Pore volume L³ − N (4π/3).
    assert!(close(pore_volume(10, 6.0), 216.0 - 40.0 * PI / 3.0, 1e-15));
    assert_eq!(pore_volume(0, 3.0), 27.0);
}

#[test]
fn appendix_b_saturations() {
    let (phi, z, z_c, alpha, h0, m) = (0.63f64, 7.1f64, 5.9f64, 0.2f64, 0.02f64, 0.45f64);
    let a2 = alpha * alpha;
    let want = 3.0 * phi / (8.0 * (1.0 - phi))
        * (z * (a2 * a2 / 2.0 + a2 * a2 * a2 / 12.0) + (z - z_c) * m / (m + 1.0) * a2 * h0);
    assert!(close(
        appendix_b_bridging(phi, z, z_c, alpha, h0, m),
        want,
        1e-14
    ));
    // (B.1) + (B.2) with the gap integral 2 Σh / N.
    let (sum_gaps, n) = (3.7, 400);
    let want = 3.0 * phi / (8.0 * (1.0 - phi))
        * (z * (a2 * a2 / 2.0 + a2 * a2 * a2 / 12.0) + a2 * 2.0 * sum_gaps / n as f64);
    assert!(close(
        appendix_b_bridging_direct(phi, z, alpha, sum_gaps, n),
        want,
        1e-14
    ));
    // (B.6): S₀ = Φ/(1 − Φ)(3Δ + 3Δ² + Δ³).
    let d = 0.03f64;
    let want = phi / (1.0 - phi) * (3.0 * d + 3.0 * d * d + d.powi(3));
    assert!(close(appendix_b_coating(phi, d), want, 1e-14));
    // S₀ is the shell volume over the pore volume of a pack at Φ.
    assert!(close(
        appendix_b_coating(phi, d),
        shell_volume(d) * phi / (4.0 * PI / 3.0) / (1.0 - phi),
        1e-12
    ));
}

#[test]
fn power_law_fit_recovers_prefactor_exponent_and_range() {
    let mut s: Vec<(f64, f64)> = (1..=12)
        .map(|k| {
            let h = 2e-3 * k as f64;
            (h, 2.5 * h.powf(0.55))
        })
        .collect();
    // Unusable points are ignored (h ≤ 0 or z(h) − z_c ≤ 0), in the fit and in its range.
    s.push((0.0, 1.0));
    s.push((0.5, 0.0));
    s.push((0.7, -1.0));
    s.push((-0.1, 3.0));
    let p = fit_power_law(&s).unwrap();
    assert!(
        (p.m - 0.55).abs() < 1e-12 && close(p.a, 2.5, 1e-11),
        "{p:?}"
    );
    assert!(
        close(p.h_min, 2e-3, 1e-15) && close(p.h_max, 0.024, 1e-15),
        "{p:?}"
    );
    // A noisy cloud: the least-squares slope of the logs.
    let pts = [(0.01, 1.0), (0.02, 1.5), (0.04, 1.9), (0.08, 3.1)];
    let p = fit_power_law(&pts).unwrap();
    let lx: Vec<f64> = pts.iter().map(|p| p.0.ln()).collect();
    let ly: Vec<f64> = pts.iter().map(|p| p.1.ln()).collect();
    let (mx, my) = (lx.iter().sum::<f64>() / 4.0, ly.iter().sum::<f64>() / 4.0);
    let sxy: f64 = (0..4).map(|k| (lx[k] - mx) * (ly[k] - my)).sum();
    let sxx: f64 = (0..4).map(|k| (lx[k] - mx).powi(2)).sum();
    assert!(close(p.m, sxy / sxx, 1e-13));
    assert!(close(p.a, (my - sxy / sxx * mx).exp(), 1e-13));
    // Fewer than three usable points: no fit.
    assert!(fit_power_law(&[(0.01, 1.0), (0.02, 2.0), (0.0, 3.0)]).is_none());
    assert!(fit_power_law(&[]).is_none());
    assert!(fit_power_law(&[(0.01, 1.0), (0.02, 2.0), (0.03, 3.0)]).is_some());
}

/// The fit takes the means out before it multiplies (Σ (x − x̄)(y − ȳ) / Σ (x − x̄)²): on
/// sizes h that differ by far less than h itself (here by parts per million), the one-pass
/// forms Σ x (y − ȳ) or Σ (x + x̄)(x − x̄), equal in exact arithmetic, lose the exponent to
/// cancellation (by 10⁻⁵ and more); the centred sums keep it to round-off.
#[test]
fn power_law_fit_keeps_its_exponent_on_a_narrow_range_of_h() {
    let s: Vec<(f64, f64)> = (1..=12)
        .map(|k| {
            let h = 0.01 * (1.0 + 1e-6 * k as f64);
            (h, 2.5 * h.powf(0.55))
        })
        .collect();
    let p = fit_power_law(&s).unwrap();
    assert!((p.m - 0.55).abs() < 1e-9, "{p:?}");
    assert!(close(p.a, 2.5, 1e-8), "{p:?}");
}
