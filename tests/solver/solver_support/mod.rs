//! Hand-built bond networks for the solver tests (lattices and seeded random networks).
#![allow(dead_code)]

use cempack::bond::BondGeometry;
use cempack::network::{Bond, BondNetwork};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Stiffnesses of one hand-built bond: (k_n, k_t, k_r, k_p).
pub type K4 = (f64, f64, f64, f64);

pub fn bond(i: usize, j: usize, r: [f64; 3], k: K4) -> Bond {
    Bond {
        i: i as u32,
        j: j as u32,
        branch: r,
        geometry: BondGeometry::Gap { h_m: 0.0 },
        a: 0.1,
        kn: k.0,
        kt: k.1,
        kr: k.2,
        kp: k.3,
        f_n: 0.0,
        f_t: [0.0; 3],
        extrapolated: false,
    }
}

pub fn network(n: usize, cell: f64, bonds: Vec<Bond>) -> BondNetwork {
    let mut kept = vec![false; n];
    for b in &bonds {
        kept[b.i as usize] = true;
        kept[b.j as usize] = true;
    }
    BondNetwork {
        n_grains: n,
        cell,
        kept,
        bonds,
    }
}

/// Simple cubic lattice, m×m×m grains of spacing `s`, nearest-neighbour bonds.
pub fn simple_cubic(m: usize, s: f64, k: K4) -> BondNetwork {
    let id = |x: usize, y: usize, z: usize| (x % m) + m * ((y % m) + m * (z % m));
    let mut bonds = Vec::new();
    for x in 0..m {
        for y in 0..m {
            for z in 0..m {
                let i = id(x, y, z);
                bonds.push(bond(i, id(x + 1, y, z), [s, 0.0, 0.0], k));
                bonds.push(bond(i, id(x, y + 1, z), [0.0, s, 0.0], k));
                bonds.push(bond(i, id(x, y, z + 1), [0.0, 0.0, s], k));
            }
        }
    }
    network(m * m * m, m as f64 * s, bonds)
}

/// FCC grain centres: m×m×m cubic cells of side `a` (4 grains each).
pub fn fcc_positions(m: usize, a: f64) -> Vec<[f64; 3]> {
    let basis = [
        [0.0, 0.0, 0.0],
        [0.5, 0.5, 0.0],
        [0.5, 0.0, 0.5],
        [0.0, 0.5, 0.5],
    ];
    let mut p = Vec::new();
    for x in 0..m {
        for y in 0..m {
            for z in 0..m {
                for b in basis {
                    p.push([
                        (x as f64 + b[0]) * a,
                        (y as f64 + b[1]) * a,
                        (z as f64 + b[2]) * a,
                    ]);
                }
            }
        }
    }
    p
}

pub fn min_image(p: [f64; 3], q: [f64; 3], cell: f64) -> [f64; 3] {
    [0, 1, 2].map(|k| {
        let d = q[k] - p[k];
        d - cell * (d / cell).round()
    })
}

/// Bonds between all pairs closer than `cutoff` (brute force), stiffness from `k(i, j, r)`.
pub fn pairs_within(
    pos: &[[f64; 3]],
    cell: f64,
    cutoff: f64,
    mut k: impl FnMut(usize, usize, [f64; 3]) -> Option<K4>,
) -> BondNetwork {
    let mut bonds = Vec::new();
    for i in 0..pos.len() {
        for j in i + 1..pos.len() {
            let r = min_image(pos[i], pos[j], cell);
            let d2: f64 = r.iter().map(|x| x * x).sum();
            if d2 < cutoff * cutoff
                && let Some(kk) = k(i, j, r)
            {
                bonds.push(bond(i, j, r, kk));
            }
        }
    }
    network(pos.len(), cell, bonds)
}

/// FCC of touching spheres of radius 1 (m³·4 grains), each centre moved by up to
/// ±`jitter`/2 per axis and wrapped into the cell; also the cell's side.
fn jittered_fcc(m: usize, jitter: f64, rng: &mut ChaCha8Rng) -> (Vec<[f64; 3]>, f64) {
    let a_lat = 2.0 * 2f64.sqrt();
    let cell = m as f64 * a_lat;
    let pos = fcc_positions(m, a_lat)
        .into_iter()
        .map(|p| p.map(|x| (x + jitter * (rng.random::<f64>() - 0.5)).rem_euclid(cell)))
        .collect();
    (pos, cell)
}

/// A disordered network: FCC (m³·4 grains, touching spheres of radius 1) jittered by
/// `jitter` R, bonds within 2.3 R kept with probability `keep`, random stiffnesses around
/// a bond of radius a = 0.2 with angular coefficient `c0`. Seeded.
pub fn random_network(m: usize, jitter: f64, keep: f64, c0: f64, seed: u64) -> BondNetwork {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (pos, cell) = jittered_fcc(m, jitter, &mut rng);
    let mut net = pairs_within(&pos, cell, 2.3, |_, _, _| {
        if rng.random::<f64>() > keep {
            return None;
        }
        let a = 0.2 * (0.5 + rng.random::<f64>());
        let kn = a * (0.6 + 0.4 * rng.random::<f64>());
        let kt = 0.8 * kn * (0.5 + 0.5 * rng.random::<f64>());
        Some((kn, kt, c0 * a * a * kn, c0 * a * a * kt))
    });
    prune(&mut net);
    net
}

/// Remove grains with fewer than 2 bonds, repeatedly (the network rule of section 3.2).
pub fn prune(net: &mut BondNetwork) {
    loop {
        let mut deg = vec![0usize; net.n_grains];
        for b in &net.bonds {
            deg[b.i as usize] += 1;
            deg[b.j as usize] += 1;
        }
        let before = net.bonds.len();
        net.bonds
            .retain(|b| deg[b.i as usize] >= 2 && deg[b.j as usize] >= 2);
        for (g, k) in net.kept.iter_mut().enumerate() {
            *k = deg[g] >= 2;
        }
        if net.bonds.len() == before {
            break;
        }
    }
}

/// The affine (Voigt) tensor Σ a_mᵀ D a_n / V computed independently of the solver:
/// central part k_n (n·ε_m r)(n·ε_n r), tangential k_t (t_m · t_n) with t = (I − nnᵀ) ε r.
pub fn affine_tensor(net: &BondNetwork) -> [[f64; 6]; 6] {
    let strains = [
        [[1.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]],
        [[0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0]],
        [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
        [[0.0, 0.0, 0.0], [0.0, 0.0, 0.5], [0.0, 0.5, 0.0]],
        [[0.0, 0.0, 0.5], [0.0, 0.0, 0.0], [0.5, 0.0, 0.0]],
        [[0.0, 0.5, 0.0], [0.5, 0.0, 0.0], [0.0, 0.0, 0.0]],
    ];
    let mut c = [[0.0; 6]; 6];
    for b in &net.bonds {
        let r = b.branch;
        let len = r.iter().map(|x| x * x).sum::<f64>().sqrt();
        let n = r.map(|x| x / len);
        let er: Vec<[f64; 3]> = strains
            .iter()
            .map(|e| [0, 1, 2].map(|a| (0..3).map(|k| e[a][k] * r[k]).sum()))
            .collect();
        for m in 0..6 {
            for q in 0..6 {
                let un: f64 = (0..3).map(|k| er[m][k] * n[k]).sum();
                let vn: f64 = (0..3).map(|k| er[q][k] * n[k]).sum();
                let uv: f64 = (0..3).map(|k| er[m][k] * er[q][k]).sum();
                c[m][q] += b.kn * un * vn + b.kt * (uv - un * vn);
            }
        }
    }
    let v = net.cell.powi(3);
    c.map(|row| row.map(|x| x / v))
}

/// [`random_network`] with a cell-list neighbour search (for large m).
pub fn random_network_fast(m: usize, jitter: f64, keep: f64, c0: f64, seed: u64) -> BondNetwork {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (pos, cell) = jittered_fcc(m, jitter, &mut rng);
    let cutoff = 2.3;
    let mut bonds = Vec::new();
    for_pairs_within(&pos, cell, cutoff, |i, j, r| {
        if rng.random::<f64>() > keep {
            return;
        }
        let a = 0.2 * (0.5 + rng.random::<f64>());
        let kn = a * (0.6 + 0.4 * rng.random::<f64>());
        let kt = 0.8 * kn * (0.5 + 0.5 * rng.random::<f64>());
        bonds.push(bond(i, j, r, (kn, kt, c0 * a * a * kn, c0 * a * a * kt)));
    });
    let mut net = network(pos.len(), cell, bonds);
    prune(&mut net);
    net
}

/// The LAMMPS pack of `tests/data/`, read by the library's reader
/// ([`cempack::pack::load`]): positions in R in [0, cell), and the cubic cell side in R.
pub fn lammps_positions() -> (Vec<[f64; 3]>, f64) {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/lammps-direct-4000-seed12345.dump"
    );
    let pack = cempack::pack::load(std::path::Path::new(path)).expect("LAMMPS pack of tests/data");
    (pack.positions, pack.cell)
}

/// Bridging network on the LAMMPS pack: every pair with surface gap < h0 (in R) bonded with
/// radius `alpha` through the Appendix A fits, hydrate cement, angular coefficient `c0`;
/// pruned of grains with fewer than 2 bonds.
pub fn lammps_bridging(alpha: f64, h0: f64, c0: f64) -> BondNetwork {
    use cempack::bond::{bond_stiffness, fit::FitModel, hertz_radius_from_overlap};
    use cempack::material::Materials;
    let (pos, cell) = lammps_positions();
    let m = Materials::HYDRATE;
    let cutoff = 2.0 + h0;
    let mut bonds = Vec::new();
    for_pairs_within(&pos, cell, cutoff, |i, j, r| {
        let gap = r.iter().map(|x| x * x).sum::<f64>().sqrt() - 2.0;
        if gap >= h0 {
            return;
        }
        let geom = if gap <= 0.0 {
            BondGeometry::Contact {
                b: hertz_radius_from_overlap(-gap),
            }
        } else {
            BondGeometry::Gap { h_m: gap }
        };
        let s = bond_stiffness(&FitModel, &m, alpha, geom, c0);
        let mut bd = bond(i, j, r, (s.kn, s.kt, s.kr, s.kp));
        bd.geometry = geom;
        bd.a = s.a;
        bonds.push(bd);
    });
    let mut net = network(pos.len(), cell, bonds);
    prune(&mut net);
    net
}

/// Visit every pair i < j of `pos` (periodic cubic cell of side `cell`) whose minimum-image
/// centre distance is below `cutoff`, with a cell-list search, calling `f(i, j, r_ij)`.
/// Pairs come in a fixed order (by i, then by bin), so seeded callers stay reproducible.
pub fn for_pairs_within(
    pos: &[[f64; 3]],
    cell: f64,
    cutoff: f64,
    mut f: impl FnMut(usize, usize, [f64; 3]),
) {
    let nb = ((cell / cutoff).floor() as usize).max(1);
    let side = cell / nb as f64;
    let bin = |p: &[f64; 3]| p.map(|x| ((x / side) as usize).min(nb - 1));
    let mut bins: Vec<Vec<usize>> = vec![Vec::new(); nb * nb * nb];
    for (g, p) in pos.iter().enumerate() {
        let b = bin(p);
        bins[b[0] + nb * (b[1] + nb * b[2])].push(g);
    }
    for (i, p) in pos.iter().enumerate() {
        let b = bin(p);
        let mut seen = Vec::new();
        for dx in [nb - 1, 0, 1] {
            for dy in [nb - 1, 0, 1] {
                for dz in [nb - 1, 0, 1] {
                    let k = (b[0] + dx) % nb + nb * ((b[1] + dy) % nb + nb * ((b[2] + dz) % nb));
                    if seen.contains(&k) {
                        continue;
                    }
                    seen.push(k);
                    for &j in &bins[k] {
                        if j <= i {
                            continue;
                        }
                        let r = min_image(*p, pos[j], cell);
                        if r.iter().map(|x| x * x).sum::<f64>() < cutoff * cutoff {
                            f(i, j, r);
                        }
                    }
                }
            }
        }
    }
}

/// Keep only `keep(bond)` bonds, then prune with the network rule (section 3.2).
pub fn thin(
    net: &BondNetwork,
    mut keep: impl FnMut(&cempack::network::Bond) -> bool,
) -> BondNetwork {
    let bonds: Vec<_> = net.bonds.iter().filter(|b| keep(b)).cloned().collect();
    let edges: Vec<(u32, u32)> = bonds.iter().map(|b| (b.i, b.j)).collect();
    let kept = cempack::network::prune::prune(net.n_grains, &edges);
    let bonds = bonds
        .into_iter()
        .filter(|b| kept[b.i as usize] && kept[b.j as usize])
        .collect();
    BondNetwork {
        n_grains: net.n_grains,
        cell: net.cell,
        kept,
        bonds,
    }
}

/// `net` with the smallest seeded fraction of its bonds removed (steps of 2 %, seed 4) that
/// brings z* below `z_max`, re-pruned: the near-isostatic networks of the hard cases.
pub fn thinned_below(net: &BondNetwork, z_max: f64) -> BondNetwork {
    (1..20)
        .map(|step| {
            let mut rng = ChaCha8Rng::seed_from_u64(4);
            let f = 0.02 * step as f64;
            thin(net, |_| rng.random::<f64>() > f)
        })
        .find(|n| n.z_star() < z_max)
        .expect("some removal fraction brings z* below the limit")
}

/// `cempack solve --json --no-uncemented --tol 1e-4` with `args`: the report's solver
/// method, or the exit code and the error output.
pub fn solve_method(args: &[&str]) -> Result<String, (Option<i32>, String)> {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_cempack"))
        .args(["solve", "--json", "--no-uncemented", "--tol", "1e-4"])
        .args(args)
        .output()
        .expect("run cempack");
    if !out.status.success() {
        return Err((
            out.status.code(),
            String::from_utf8_lossy(&out.stderr).into(),
        ));
    }
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON report");
    Ok(v["solver"]["method"].as_str().expect("method").to_string())
}
