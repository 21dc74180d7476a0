//! The union of overlapping bridges (saturation counted once) against a brute-force Monte
//! Carlo written here: points drawn uniformly in a box, kept when inside some bridge and
//! outside every grain.

use cempack_engine::network::saturation::{Bridge, UnionVolume, bridge_volume, union_volume};
use rand::{RngExt, SeedableRng};

type V = [f64; 3];

fn sub(a: V, b: V) -> V {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: V, b: V) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Inside the cylinder of radius `a` on the segment from `s` to `e`, outside both spheres.
fn in_cylinder(p: V, s: V, e: V, a: f64) -> bool {
    let (d, q) = (sub(e, s), sub(p, s));
    let t = dot(q, d) / dot(d, d);
    let perp2 = dot(q, q) - t * t * dot(d, d);
    (0.0..=1.0).contains(&t) && perp2 < a * a
}

/// (volume, standard error) of the union of the bridges (pairs of grain indices) of radius
/// `a` between unit spheres at `centres`, minus whatever lies inside any grain.
fn brute_force(centres: &[V], pairs: &[(usize, usize)], a: f64, n: usize) -> (f64, f64) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for &(i, j) in pairs {
        for c in [centres[i], centres[j]] {
            for k in 0..3 {
                lo[k] = lo[k].min(c[k] - a);
                hi[k] = hi[k].max(c[k] + a);
            }
        }
    }
    let boxv: f64 = (0..3).map(|k| hi[k] - lo[k]).product();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let mut hit = 0usize;
    for _ in 0..n {
        let p: V = std::array::from_fn(|k| lo[k] + (hi[k] - lo[k]) * rng.random::<f64>());
        if centres.iter().any(|&c| dot(sub(p, c), sub(p, c)) < 1.0) {
            continue;
        }
        if pairs
            .iter()
            .any(|&(i, j)| in_cylinder(p, centres[i], centres[j], a))
        {
            hit += 1;
        }
    }
    let f = hit as f64 / n as f64;
    (boxv * f, boxv * (f * (1.0 - f) / n as f64).sqrt())
}

fn bridges(centres: &[V], pairs: &[(usize, usize)], a: f64) -> Vec<Bridge> {
    pairs
        .iter()
        .map(|&(i, j)| {
            let branch = sub(centres[j], centres[i]);
            Bridge {
                i: i as u32,
                j: j as u32,
                branch,
                volume: bridge_volume(a, dot(branch, branch).sqrt()),
            }
        })
        .collect()
}

fn check(centres: &[V], pairs: &[(usize, usize)], a: f64) -> UnionVolume {
    let u = union_volume(centres.len(), &bridges(centres, pairs, a), a);
    let (v, e) = brute_force(centres, pairs, a, 1_500_000);
    let sum: f64 = bridges(centres, pairs, a).iter().map(|b| b.volume).sum();
    let tol = 4.0 * (e * e + u.std_error * u.std_error).sqrt();
    assert!(
        (u.volume - v).abs() < tol,
        "union {u:?} vs brute force {v} ± {e} (sum {sum})"
    );
    // The configuration overlaps for certain (the brute force sees it), and so does the union.
    assert!(
        sum - v > tol && u.volume < sum,
        "sum {sum}, union {u:?}, brute force {v} ± {e}"
    );
    u
}

#[test]
fn bridges_meeting_on_one_grain_are_counted_once() {
    // Grain 0 touched by grains 1 and 2, 60° apart (1 and 2 touch too), α = 0.8.
    let s = 3f64.sqrt();
    let c = [[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [1.0, s, 0.0]];
    let u = check(&c, &[(0, 1), (0, 2)], 0.8);
    assert_eq!(u.n_sampled, 2);
}

#[test]
fn bridges_meeting_on_their_second_grain_are_counted_once() {
    // The shared grain is the second grain (j) of bridge 0-1 and the first of bridge 1-2.
    let s = 3f64.sqrt();
    let c = [[2.0, 0.0, 0.0], [0.0, 0.0, 0.0], [1.0, s, 0.0]];
    let u = check(&c, &[(0, 1), (1, 2)], 0.8);
    assert_eq!(u.n_sampled, 2);
}

#[test]
fn bridges_across_gaps_meeting_at_an_angle() {
    // Gaps of 0.15 R, bridges 50° apart in three dimensions, plus one bridge far away.
    let (r, t) = (2.15f64, 50f64.to_radians());
    let c = [
        [0.0, 0.0, 0.0],
        [r, 0.0, 0.0],
        [r * t.cos(), r * t.sin() * 0.6, r * t.sin() * 0.8],
        [-r, 0.0, 0.0],
    ];
    let u = check(&c, &[(0, 1), (0, 2), (0, 3)], 0.7);
    assert_eq!(u.n_sampled, 2);
}

#[test]
fn bridges_that_cannot_meet_are_summed_exactly() {
    // 90° apart with α = 0.5 < sin 45°: no point is shared; the sum, with no error.
    let c = [
        [0.0, 0.0, 0.0],
        [2.0, 0.0, 0.0],
        [0.0, 2.0, 0.0],
        [0.0, 0.0, 2.05],
    ];
    let b = bridges(&c, &[(0, 1), (0, 2), (0, 3)], 0.5);
    let u = union_volume(4, &b, 0.5);
    let sum: f64 = b.iter().map(|b| b.volume).sum();
    assert_eq!((u.volume, u.std_error, u.n_sampled), (sum, 0.0, 0));
    let (v, e) = brute_force(&c, &[(0, 1), (0, 2), (0, 3)], 0.5, 400_000);
    assert!((v - sum).abs() < 4.0 * e, "{v} ± {e} vs {sum}");
    // The same network always gives the same value (seeded).
    let c = [[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [1.0, 3f64.sqrt(), 0.0]];
    let b = bridges(&c, &[(0, 1), (0, 2)], 0.6);
    assert_eq!(union_volume(3, &b, 0.6), union_volume(3, &b, 0.6));
}
