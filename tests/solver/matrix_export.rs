//! `cempack solve --export-matrix`: the Matrix Market files read back agree with the solver's
//! matrix-free operator, its right-hand sides and its solution; the near-nullspace is what
//! its doc says (translations exact, rotations exact away from the bonds closing periodic loops).

// Index loops over strains and dofs mirror the formulas.
#![allow(clippy::needless_range_loop)]

use crate::solver_support::{fcc_positions, min_image};
use cempack::bond::BondGeometry;
use cempack::network::{Bond, BondNetwork};
use cempack::solver::parts::Operator;
use cempack::solver::parts::{Block, System};
use cempack::solver::{self, SolveOptions};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::path::Path;

/// A disordered FCC network (m³ cells of side 2.2 R, centres jittered by ±0.1 R, bonds to
/// the 12 nearest neighbours) with random stiffnesses, c0-like angular terms included.
fn network(m: usize, jitter: f64, cell_scale: f64, seed: u64) -> BondNetwork {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let a = 2.0 * 2f64.sqrt() * 1.05;
    let cell = m as f64 * a * cell_scale;
    // Jitter drawn in the lattice's order, before any stiffness.
    let pos: Vec<[f64; 3]> = fcc_positions(m, a)
        .into_iter()
        .map(|p| p.map(|v| v + jitter * (rng.random::<f64>() - 0.5)))
        .collect();
    let n = pos.len();
    let mut bonds = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            let r = min_image(pos[i], pos[j], cell);
            let len = r.iter().map(|v| v * v).sum::<f64>().sqrt();
            if len < 0.8 * a {
                let kn = 0.5 + rng.random::<f64>();
                bonds.push(Bond {
                    i: i as u32,
                    j: j as u32,
                    branch: r,
                    geometry: BondGeometry::Gap { h_m: 0.0 },
                    a: 0.2,
                    kn,
                    kt: kn * (0.3 + 0.5 * rng.random::<f64>()),
                    kr: 0.01 * kn * rng.random::<f64>(),
                    kp: 0.01 * kn * rng.random::<f64>(),
                    f_n: 0.0,
                    f_t: [0.0; 3],
                    extrapolated: false,
                });
            }
        }
    }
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

/// Data lines of a Matrix Market file (comments and the size line split off).
fn mm_lines(path: &Path) -> (String, Vec<usize>, Vec<String>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().to_string();
    let mut rest = lines.filter(|l| !l.starts_with('%'));
    let size = rest
        .next()
        .unwrap()
        .split_whitespace()
        .map(|v| v.parse().unwrap())
        .collect();
    (header, size, rest.map(str::to_string).collect())
}

/// A symmetric coordinate file as a dense matrix (both triangles filled).
fn read_symmetric(path: &Path) -> Vec<Vec<f64>> {
    let (header, size, data) = mm_lines(path);
    assert_eq!(header, "%%MatrixMarket matrix coordinate real symmetric");
    assert_eq!(size[0], size[1]);
    assert_eq!(data.len(), size[2]);
    let mut k = vec![vec![0.0; size[0]]; size[0]];
    for l in &data {
        let f: Vec<&str> = l.split_whitespace().collect();
        let (i, j): (usize, usize) = (f[0].parse().unwrap(), f[1].parse().unwrap());
        assert!(j <= i, "entry ({i}, {j}) above the diagonal");
        let v: f64 = f[2].parse().unwrap();
        k[i - 1][j - 1] = v;
        k[j - 1][i - 1] = v;
    }
    k
}

/// An array file as columns.
fn read_array(path: &Path) -> Vec<Vec<f64>> {
    let (header, size, data) = mm_lines(path);
    assert_eq!(header, "%%MatrixMarket matrix array real general");
    assert_eq!(data.len(), size[0] * size[1]);
    let v: Vec<f64> = data.iter().map(|l| l.trim().parse().unwrap()).collect();
    v.chunks(size[0]).map(<[f64]>::to_vec).collect()
}

/// Column `c` of block vectors as a flat 6n vector.
fn flat(x: &[Block], c: usize) -> Vec<f64> {
    x.iter()
        .flat_map(|b| (0..6).map(move |d| b[d * 6 + c]))
        .collect()
}

fn mul(k: &[Vec<f64>], x: &[f64]) -> Vec<f64> {
    k.iter()
        .map(|row| row.iter().zip(x).map(|(a, b)| a * b).sum())
        .collect()
}

fn norm(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum::<f64>().sqrt()
}

fn export(net: &BondNetwork) -> (tempfile::TempDir, serde_json::Value) {
    let dir = tempfile::tempdir().unwrap();
    let about = serde_json::json!({"what": "test network"});
    solver::export(net, dir.path(), about, 1e-3, 7e10).unwrap();
    let meta = std::fs::read_to_string(dir.path().join("meta.json")).unwrap();
    (dir, serde_json::from_str(&meta).unwrap())
}

#[test]
fn exported_matrix_is_the_solver_operator_and_its_solution_gives_the_tensor() {
    let net = network(3, 0.2, 1.0, 7);
    let (dir, meta) = export(&net);
    let sys = System::loads(&net);
    let n = sys.n();
    assert_eq!(meta["n_dofs"], 6 * n);
    assert_eq!(meta["scenario"]["what"], "test network");
    let k = read_symmetric(&dir.path().join("K.mtx"));
    assert_eq!(k.len(), 6 * n);
    // K x from the file against the matrix-free operator, on 6 random vectors.
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let x: Vec<Block> = (0..n)
        .map(|_| std::array::from_fn(|_| rng.random::<f64>() - 0.5))
        .collect();
    let mut y = vec![[0.0; 36]; n];
    Operator::new(n, &sys.elements, 0.0).apply(&x, &mut y);
    for c in 0..6 {
        let (kx, opx) = (mul(&k, &flat(&x, c)), flat(&y, c));
        let diff: Vec<f64> = kx.iter().zip(&opx).map(|(a, b)| a - b).collect();
        assert!(
            norm(&diff) <= 1e-12 * norm(&opx),
            "column {c}: {}",
            norm(&diff)
        );
    }
    // Right-hand sides as the solver's; the solver's solution solves the file's system and
    // gives its tensor through the formula of meta.json.
    let b = read_array(&dir.path().join("rhs.mtx"));
    let sol = solver::solve(&net, &SolveOptions::default(), None, None).unwrap();
    assert!(sol.report.converged);
    assert_eq!(sol.grain_of, sys.grain_of);
    let pack_grain: Vec<usize> = std::fs::read_to_string(dir.path().join("pack_grain.txt"))
        .unwrap()
        .lines()
        .map(|l| l.parse().unwrap())
        .collect();
    assert_eq!(pack_grain, sys.grain_of);
    let volume = meta["volume_r3"].as_f64().unwrap();
    for m in 0..6 {
        assert_eq!(b[m], flat(&sys.rhs, m));
        let r: Vec<f64> = mul(&k, &flat(&sol.x, m))
            .iter()
            .zip(&b[m])
            .map(|(kx, b)| b - kx)
            .collect();
        assert!(
            norm(&r) <= 2e-8 * norm(&b[m]),
            "strain {m}: residual {}",
            norm(&r)
        );
        for nn in 0..6 {
            let bx: f64 = b[nn].iter().zip(flat(&sol.x, m)).map(|(p, q)| p * q).sum();
            let c = meta["affine_tensor"][nn][m].as_f64().unwrap() - bx / volume;
            let want = sol.tensor[nn][m];
            assert!(
                (c - want).abs() <= 1e-7 * sol.tensor[0][0],
                "C{nn}{m}: {c} vs {want}"
            );
        }
    }
}

#[test]
fn translations_are_null_vectors_and_rotations_fail_only_at_periodic_loop_bonds() {
    let net = network(3, 0.2, 1.0, 11);
    let (dir, _) = export(&net);
    let k = read_symmetric(&dir.path().join("K.mtx"));
    let rbm = read_array(&dir.path().join("rigid_body_modes.mtx"));
    let pos = read_array(&dir.path().join("coordinates.mtx"));
    let sys = System::loads(&net);
    let scale = k
        .iter()
        .map(|r| r.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    for t in &rbm[..3] {
        let kt = mul(&k, t);
        assert!(norm(&kt) <= 1e-12 * scale * norm(t), "K t = {}", norm(&kt));
    }
    // Rows whose bonds all have r = x_j − x_i (no periodic loop closed) see K rot = 0.
    let mut crossing = vec![false; sys.n()];
    for e in &sys.elements {
        let d: f64 = (0..3)
            .map(|c| (pos[c][e.j] - pos[c][e.i] - e.r[c]).abs())
            .fold(0.0, f64::max);
        if d > 1e-9 {
            crossing[e.i] = true;
            crossing[e.j] = true;
        }
    }
    let inner = crossing.iter().filter(|c| !**c).count();
    assert!(
        inner > 0 && inner < sys.n(),
        "{inner} inner rows of {}",
        sys.n()
    );
    for rot in &rbm[3..] {
        let kr = mul(&k, rot);
        let mut face = 0.0f64;
        for (row, &c) in crossing.iter().enumerate() {
            let v = norm(&kr[6 * row..6 * row + 6]);
            if c {
                face = face.max(v);
            } else {
                assert!(v <= 1e-11 * scale * norm(rot), "row {row}: {v}");
            }
        }
        assert!(
            face > 1e-3 * scale,
            "a loop-closing row must feel the rotation: {face}"
        );
    }
}

#[test]
fn an_isolated_cluster_has_all_six_rigid_modes_as_null_vectors() {
    // The same lattice in a cell twice as wide: no bond crosses a face.
    let net = network(2, 0.2, 2.0, 5);
    let (dir, meta) = export(&net);
    assert!(meta["nnz_lower"].as_u64().unwrap() > 0);
    let k = read_symmetric(&dir.path().join("K.mtx"));
    let rbm = read_array(&dir.path().join("rigid_body_modes.mtx"));
    let scale = k
        .iter()
        .map(|r| r.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    for (m, v) in rbm.iter().enumerate() {
        let kv = mul(&k, v);
        assert!(
            norm(&kv) <= 1e-11 * scale * norm(v),
            "mode {m}: {}",
            norm(&kv)
        );
    }
}
