//! The cement volume of bridging counted once where bridges overlap (Monte Carlo), against
//! the pairwise sum of the default saturation.

use std::f64::consts::PI;

/// One bridge of a bridging network for [`union_volume`]: grains `i`, `j` (unit spheres),
/// `branch` = centre of j − centre of i (R), `volume` = its pairwise volume (R³, as counted
/// by the default saturation: [`super::bridge_volume`] or [`super::contact_bridge_volume`]).
#[derive(Clone, Copy, Debug)]
pub struct Bridge {
    pub i: u32,
    pub j: u32,
    pub branch: [f64; 3],
    pub volume: f64,
}

/// The union of the bridges' cement volumes, R³, and its Monte Carlo standard error.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct UnionVolume {
    /// Cement volume with every point counted once, R³.
    pub volume: f64,
    /// Standard error of `volume` (0 when no two bridges can meet), R³.
    pub std_error: f64,
    /// Bridges that may overlap another bridge or a third grain (the sampled ones).
    pub n_sampled: usize,
}

/// Monte Carlo samples per bridge that may overlap another.
pub const UNION_SAMPLES: usize = 256;

/// Seed of the union's Monte Carlo (bridge k uses `UNION_SEED + k`), so a network always
/// gives the same value.
pub const UNION_SEED: u64 = 0x5a7u64 << 32;

/// Cement volume of bridges of radius `alpha` (R) counted once where they overlap: the
/// true cement volume inside the pore space, where the default saturation adds the
/// bridges pairwise (as the paper's Appendix B does).
///
/// Two bridges on one grain with axes θ apart meet outside the grain only if
/// sin(θ/2) < α (neighbours of touching grains are ≥ 60° apart: no overlap for α ≤ 0.5);
/// every other bridge is counted whole. For a bridge that may meet others (sharing one of
/// its grains) the estimator is Σ_k V_k ⟨1/c⟩_k, c = number of bridges holding a point drawn
/// uniformly in bridge k (0 weight inside a third grain), with [`UNION_SAMPLES`] seeded
/// points. Bridges that share no grain are not compared (their axes are ≳ 1.4 R apart in
/// a pack of non-overlapping grains: they can meet only for α ≳ 0.7). Sampled bridges are
/// the rigid ones (undeformed spheres); V_k stays the pairwise volume.
pub fn union_volume(n_grains: usize, bridges: &[Bridge], alpha: f64) -> UnionVolume {
    use rand::SeedableRng;
    let mut adj: Vec<Vec<(usize, [f64; 3])>> = vec![Vec::new(); n_grains];
    for (k, b) in bridges.iter().enumerate() {
        adj[b.i as usize].push((k, b.branch));
        adj[b.j as usize].push((k, b.branch.map(|x| -x)));
    }
    let cos_max = 1.0 - 2.0 * alpha.min(1.0).powi(2); // cos θ at sin(θ/2) = α
    let (mut volume, mut var, mut n_sampled) = (0.0, 0.0, 0usize);
    for (k, b) in bridges.iter().enumerate() {
        let d = b.branch;
        let r = norm(d);
        // Other bridges as segments (start, end) in the frame of grain i, and third grains.
        let mut segs: Vec<([f64; 3], [f64; 3])> = Vec::new();
        for (start, own, grain) in [([0.0; 3], d, b.i), (d, d.map(|x| -x), b.j)] {
            for &(m, w) in &adj[grain as usize] {
                if m != k && dot(w, own) > cos_max * norm(w) * r {
                    segs.push((start, add(start, w)));
                }
            }
        }
        if segs.is_empty() {
            volume += b.volume;
            continue;
        }
        n_sampled += 1;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(UNION_SEED + k as u64);
        let frame = orthonormal(d, r);
        let (mut sw, mut sw2) = (0.0, 0.0);
        for _ in 0..UNION_SAMPLES {
            let p = sample_in_bridge(&mut rng, &frame, r, alpha);
            let c = 1 + segs
                .iter()
                .filter(|(a, e)| in_bridge(p, *a, *e, alpha))
                .count();
            let inside_third = segs.iter().any(|&(_, e)| dist2(p, e) < 1.0);
            let w = if inside_third { 0.0 } else { 1.0 / c as f64 };
            sw += w;
            sw2 += w * w;
        }
        let n = UNION_SAMPLES as f64;
        let mean = sw / n;
        let v = (sw2 / n - mean * mean).max(0.0) / (n - 1.0);
        volume += b.volume * mean;
        var += b.volume * b.volume * v;
    }
    UnionVolume {
        volume,
        std_error: var.sqrt(),
        n_sampled,
    }
}

/// Unit vectors (u along `d`, e1, e2) of `d` (length `r`).
fn orthonormal(d: [f64; 3], r: f64) -> [[f64; 3]; 3] {
    let u = d.map(|x| x / r);
    let t = if u[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let e1 = cross(u, t);
    let n1 = norm(e1);
    let e1 = e1.map(|x| x / n1);
    [u, e1, cross(u, e1)]
}

/// A point uniform in the rigid bridge of radius `a` between a unit sphere at the origin and
/// one at r·frame[0]: ρ² uniform, accepted with the bridge's length at ρ over its largest.
fn sample_in_bridge(
    rng: &mut rand_chacha::ChaCha8Rng,
    frame: &[[f64; 3]; 3],
    r: f64,
    a: f64,
) -> [f64; 3] {
    use rand::RngExt;
    let rho0_sq = (1.0 - 0.25 * r * r).max(0.0);
    let len = |rho_sq: f64| r - 2.0 * (1.0 - rho_sq.min(1.0)).sqrt();
    let l_max = len(a * a);
    loop {
        let rho_sq = rho0_sq + (a * a - rho0_sq) * rng.random::<f64>();
        let l = len(rho_sq);
        if l <= 0.0 || rng.random::<f64>() * l_max > l {
            continue;
        }
        let x = (1.0 - rho_sq.min(1.0)).sqrt() + l * rng.random::<f64>();
        let phi = 2.0 * PI * rng.random::<f64>();
        let (rho, (s, c)) = (rho_sq.sqrt(), phi.sin_cos());
        let [u, e1, e2] = frame;
        return std::array::from_fn(|q| x * u[q] + rho * (c * e1[q] + s * e2[q]));
    }
}

/// Whether `p` lies in the rigid bridge of radius `a` between unit spheres at `s` and `e`.
fn in_bridge(p: [f64; 3], s: [f64; 3], e: [f64; 3], a: f64) -> bool {
    let d = sub(e, s);
    let q = sub(p, s);
    let l2 = dot(d, d);
    let t = dot(q, d);
    if t < 0.0 || t > l2 {
        return false;
    }
    let perp2 = dot(q, q) - t * t / l2;
    perp2 < a * a && dot(q, q) >= 1.0 && dist2(p, e) >= 1.0
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}
fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dist2(a: [f64; 3], b: [f64; 3]) -> f64 {
    let d = sub(a, b);
    dot(d, d)
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::network::saturation::bridge_volume;

    fn touching(i: u32, j: u32, dir: [f64; 3]) -> Bridge {
        let n = norm(dir);
        Bridge {
            i,
            j,
            branch: dir.map(|x| 2.0 * x / n),
            volume: 0.0,
        }
    }

    #[test]
    fn sampler_is_uniform_in_the_bridge() {
        // The fraction of samples with ρ < a/2 is the volume of the inner bridge over the
        // whole one, for touching grains and for a gap.
        use rand::SeedableRng;
        for (a, r) in [(0.6, 2.0), (0.3, 2.2)] {
            let frame = orthonormal([0.0, 0.0, r], r);
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
            let n = 40_000;
            let inner = (0..n)
                .filter(|_| {
                    let p = sample_in_bridge(&mut rng, &frame, r, a);
                    p[0] * p[0] + p[1] * p[1] < a * a / 4.0
                })
                .count() as f64
                / n as f64;
            let want = bridge_volume(a / 2.0, r) / bridge_volume(a, r);
            assert!((inner - want).abs() < 0.01, "a {a}: {inner} vs {want}");
        }
    }

    #[test]
    fn separate_bridges_are_counted_whole_and_overlapping_ones_once() {
        // Grain 0 with neighbours 60° apart (a touching triangle) and one opposite.
        let (s, c) = (PI / 3.0).sin_cos();
        let mut b = vec![
            touching(0, 1, [1.0, 0.0, 0.0]),
            touching(0, 2, [c, s, 0.0]),
            touching(0, 3, [-1.0, 0.0, 0.0]),
        ];
        // α = 0.45: sin 30° = 0.5 > α, nothing overlaps: the sum, exactly.
        for x in &mut b {
            x.volume = bridge_volume(0.45, 2.0);
        }
        let u = union_volume(4, &b, 0.45);
        assert_eq!(
            (u.volume, u.std_error, u.n_sampled),
            (3.0 * b[0].volume, 0.0, 0)
        );
        // α = 0.6: bridges 0-1 and 0-2 meet; the union is smaller by a few per cent of a
        // bridge each, with a stated error that covers it.
        for x in &mut b {
            x.volume = bridge_volume(0.6, 2.0);
        }
        let u = union_volume(4, &b, 0.6);
        let lost = 1.0 - u.volume / (3.0 * b[0].volume);
        assert_eq!(u.n_sampled, 2);
        assert!(lost > 0.005 && lost < 0.1, "{lost}");
        assert!(u.std_error > 0.0 && u.std_error < 0.5 * (3.0 * b[0].volume - u.volume));
    }
}
