//! Complete elliptic integrals and the disk influence (Johnson §3.4) against values from an
//! independent implementation (mpmath 1.3 at 30 digits: `ellipk(k²)`, `ellipe(k²)`, and the
//! closed forms 4c E(r/c), 4r [E(c/r) − (1 − c²/r²) K(c/r)] evaluated there).

use cempack_engine::bond::elliptic::{disk_influence, ellip_ke};
use std::f64::consts::PI;

/// (k, K(k), E(k)) from mpmath.
const KE: [(f64, f64, f64); 7] = [
    (0.0, PI / 2.0, PI / 2.0),
    (0.1, 1.574_745_561_517_356, 1.566_861_942_021_668_3),
    (0.3, 1.608_048_619_930_512_8, 1.534_833_464_923_249),
    (0.6, 1.750_753_802_915_752_6, 1.418_083_394_448_724),
    (0.9, 2.280_549_138_422_770_3, 1.171_697_052_781_614_1),
    (0.99, 3.356_600_523_361_191_7, 1.028_475_809_028_804),
    (0.999, 4.495_596_395_842_151, 1.003_994_409_965_507_8),
];

#[test]
fn k_and_e_match_reference_values_to_full_precision() {
    for &(k, kk, e) in &KE {
        let (a, b) = ellip_ke(k);
        assert!((a - kk).abs() <= 4e-15 * kk, "K({k}) = {a}, want {kk}");
        assert!((b - e).abs() <= 4e-15 * e, "E({k}) = {b}, want {e}");
    }
}

/// (k, K(k), E(k)) from mpmath near the unit modulus, where k' = √(1 − k²) is tiny and
/// 1 − k² loses digits to cancellation when it is formed from k².
const NEAR_ONE: [(f64, f64, f64); 3] = [
    (0.999_999, 7.947_479_773_547_967, 1.000_007_447_477_724_3),
    (
        0.999_999_999,
        11.401_353_708_904_766,
        1.000_000_010_901_353_4,
    ),
    (
        0.999_999_999_999,
        14.855_242_389_793_775,
        1.000_000_000_014_355,
    ),
];

#[test]
fn k_keeps_full_precision_as_the_modulus_nears_one() {
    // √(1 − k²) from k² is off by ~1e-16/k'² relative (K by 2e-11 at k = 1 − 1e-9);
    // √((1 − k)(1 + k)) is exact to round-off there.
    for &(k, kk, e) in &NEAR_ONE {
        let (a, b) = ellip_ke(k);
        assert!((a - kk).abs() <= 4e-15 * kk, "K({k}) = {a}, want {kk}");
        assert!((b - e).abs() <= 8e-15 * e, "E({k}) = {b}, want {e}");
    }
}

#[test]
fn k_is_infinite_at_the_unit_modulus() {
    assert_eq!(ellip_ke(1.0), (f64::INFINITY, 1.0));
    assert_eq!(ellip_ke(1.5).0, f64::INFINITY);
    // Just below 1: large but finite, E → 1.
    let (k, e) = ellip_ke(1.0 - 1e-12);
    assert!(k.is_finite() && k > 14.0, "{k}");
    assert!((e - 1.0).abs() < 1e-9, "{e}");
}

#[test]
fn negative_modulus_is_the_positive_one() {
    // K and E depend on k² only.
    for &(k, _, _) in &KE[1..] {
        assert_eq!(ellip_ke(-k), ellip_ke(k));
    }
}

/// (r, c, ∫_disk dA/|x − σ|) from mpmath (closed forms above).
const DISK: [(f64, f64, f64); 6] = [
    (0.3, 1.0, 6.139_333_859_692_996),
    (0.7, 1.3, 7.539_238_068_070_122),
    (2.0, 1.0, 1.625_195_545_839_841),
    (1.5, 0.4, 0.338_164_420_054_903_6),
    (0.0, 0.5, PI),
    (1.0, 1.0, 4.0),
];

#[test]
fn disk_influence_matches_the_closed_forms() {
    for &(r, c, want) in &DISK {
        let got = disk_influence(r, c);
        assert!(
            (got - want).abs() <= 1e-14 * want,
            "({r}, {c}): {got} vs {want}"
        );
    }
}

#[test]
fn disk_influence_of_an_empty_disk_is_zero() {
    assert_eq!(disk_influence(0.5, 0.0), 0.0);
    assert_eq!(disk_influence(0.0, -1.0), 0.0);
}

#[test]
fn disk_influence_far_field_is_the_total_load_over_distance() {
    // ∫ dA/|x − σ| → π c²/r for r ≫ c, with the next term π c⁴/(8 r³) (multipole).
    for (r, c) in [(40.0, 1.0), (25.0, 2.0)] {
        let got = disk_influence(r, c);
        let want = PI * c * c / r * (1.0 + c * c / (8.0 * r * r));
        assert!((got - want).abs() < 1e-5 * want, "{got} vs {want}");
    }
}

#[test]
fn disk_influence_is_continuous_across_the_rim() {
    // The inside and outside formulas meet at r = c (value 4c), for several radii.
    for c in [0.3, 1.0, 2.5] {
        let inside = disk_influence(c * (1.0 - 1e-9), c);
        let outside = disk_influence(c * (1.0 + 1e-9), c);
        assert!((inside - 4.0 * c).abs() < 1e-6 * c, "{inside}");
        assert!((outside - 4.0 * c).abs() < 1e-6 * c, "{outside}");
    }
}
