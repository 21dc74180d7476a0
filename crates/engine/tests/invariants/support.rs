//! Small random packs (jittered lattices in a cubic periodic cell), their networks and
//! solves, the 6×6 tensor transformed by an orthogonal matrix, and the seeded proptest
//! configuration.

use cempack_engine::bond::BondModel;
use cempack_engine::material::Materials;
use cempack_engine::network::{BondNetwork, Morphology, NetworkBuilder, NetworkStats};
use cempack_engine::pack::lattice::{Lattice, lattice_pack};
use cempack_engine::pack::{NeighborList, Pack, hertz_contacts};
use cempack_engine::solver::{Solution, SolveOptions, Voigt, solve};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use rand::{RngExt, SeedableRng};

/// The proptest configuration of this binary: `cases` cases from a fixed seed, so every run
/// checks the same inputs and a failure replays as it is; `PROPTEST_RNG_SEED=<n>` explores
/// other inputs and `PROPTEST_CASES=<n>` runs more (or fewer) of them. No regression files
/// are written into the source tree.
pub fn config(cases: u32) -> Config {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(cases);
    let seed = std::env::var("PROPTEST_RNG_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0x0c3e_7e47);
    Config {
        cases,
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        ..Config::default()
    }
}

/// A pack to generate: a lattice of `cells`³ unit cells, neighbours `spacing` R apart, every
/// grain moved by up to `jitter` R in each direction (seeded), contacts from the overlaps.
#[derive(Clone, Debug)]
pub struct PackSpec {
    pub lattice: Lattice,
    pub cells: usize,
    pub spacing: f64,
    pub jitter: f64,
    pub seed: u64,
}

impl PackSpec {
    pub fn pack(&self) -> Pack {
        let mut p = lattice_pack(self.lattice, self.cells, self.spacing, [0.0; 3]).unwrap();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(self.seed);
        let l = p.cell;
        for x in &mut p.positions {
            for c in x.iter_mut() {
                *c = (*c + self.jitter * (2.0 * rng.random::<f64>() - 1.0)).rem_euclid(l);
                if *c >= l {
                    *c = 0.0;
                }
            }
        }
        p.contacts = hertz_contacts(&p).unwrap();
        p
    }
}

/// Packs of 16 to 108 grains: FCC and BCC (2 or 3 cells a side), touching to 2 % apart,
/// jittered by up to 4 % of a radius. The cell stays wider than the neighbour search needs.
pub fn pack_spec() -> impl Strategy<Value = PackSpec> {
    (
        prop_oneof![Just(Lattice::Fcc), Just(Lattice::Bcc)],
        2usize..=3,
        1.995f64..2.04,
        0.0f64..0.04,
        any::<u64>(),
    )
        .prop_filter(
            "cell wide enough for the neighbour search",
            |(l, c, s, _, _)| {
                let side = match l {
                    Lattice::Fcc => s * 2f64.sqrt(),
                    Lattice::Bcc => 2.0 * s / 3f64.sqrt(),
                    Lattice::Sc => *s,
                } * *c as f64;
                side > 5.0
            },
        )
        .prop_map(|(lattice, cells, spacing, jitter, seed)| PackSpec {
            lattice,
            cells,
            spacing,
            jitter,
            seed,
        })
}

/// The network of `morphology` on `pack` (neighbour cap 0.4 R).
pub fn network(
    pack: &Pack,
    morphology: Morphology,
    materials: &Materials,
    model: &dyn BondModel,
    c0: f64,
) -> (BondNetwork, NetworkStats) {
    let nl = NeighborList::build(pack, 0.4).unwrap();
    NetworkBuilder::new(pack, &nl)
        .unwrap()
        .build(morphology, materials, model, c0)
        .unwrap()
}

/// Solve to the smallest tolerance the solver accepts.
pub fn solved(net: &BondNetwork) -> Solution {
    let opts = SolveOptions {
        tol: 1e-10,
        ..SolveOptions::default()
    };
    solve(net, &opts, None, None).unwrap()
}

/// Voigt index pairs (xx, yy, zz, yz, xz, xy).
const PAIRS: [(usize, usize); 6] = [(0, 0), (1, 1), (2, 2), (1, 2), (0, 2), (0, 1)];

fn voigt_index(i: usize, j: usize) -> usize {
    PAIRS
        .iter()
        .position(|&(a, b)| (a, b) == (i.min(j), i.max(j)))
        .unwrap()
}

/// C′_ijkl = Q_ia Q_jb Q_kc Q_ld C_abcd for an orthogonal `q`, through the full 4th-order
/// tensor (engineering shear: the Voigt entries are the tensor's own components).
pub fn transform(c: &Voigt, q: &[[f64; 3]; 3]) -> Voigt {
    let full = |a: usize, b: usize, cc: usize, d: usize| c[voigt_index(a, b)][voigt_index(cc, d)];
    let mut out = [[0.0; 6]; 6];
    for (m, &(i, j)) in PAIRS.iter().enumerate() {
        for (n, &(k, l)) in PAIRS.iter().enumerate() {
            let mut s = 0.0;
            for a in 0..3 {
                for b in 0..3 {
                    for cc in 0..3 {
                        for d in 0..3 {
                            s += q[i][a] * q[j][b] * q[k][cc] * q[l][d] * full(a, b, cc, d);
                        }
                    }
                }
            }
            out[m][n] = s;
        }
    }
    out
}

/// The 48 symmetries of the cube: signed permutation matrices.
pub fn cube_symmetry(k: usize) -> [[f64; 3]; 3] {
    const PERMS: [[usize; 3]; 6] = [
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ];
    let (p, s) = (PERMS[k % 6], k / 6);
    let mut q = [[0.0; 3]; 3];
    for r in 0..3 {
        q[r][p[r]] = if s >> r & 1 == 1 { -1.0 } else { 1.0 };
    }
    q
}

/// `pack` mapped by the cube symmetry `q` (x′ = Q x, wrapped into the cell), forces with it.
pub fn mapped(pack: &Pack, q: &[[f64; 3]; 3]) -> Pack {
    let apply =
        |v: [f64; 3]| -> [f64; 3] { std::array::from_fn(|r| (0..3).map(|c| q[r][c] * v[c]).sum()) };
    let mut p = pack.clone();
    let l = p.cell;
    for x in &mut p.positions {
        *x = apply(*x).map(|c| {
            let w = c.rem_euclid(l);
            if w >= l { 0.0 } else { w }
        });
    }
    for c in &mut p.contacts {
        c.f_t = apply(c.f_t);
    }
    p
}

/// Largest entry of `c` in absolute value.
pub fn max_abs(c: &Voigt) -> f64 {
    c.iter().flatten().fold(0.0, |m, v| m.max(v.abs()))
}

/// Largest |a − b| over the entries.
pub fn max_diff(a: &Voigt, b: &Voigt) -> f64 {
    let mut m = 0.0f64;
    for i in 0..6 {
        for j in 0..6 {
            m = m.max((a[i][j] - b[i][j]).abs());
        }
    }
    m
}

/// Eigenvalues (ascending) of the tensor in Mandel form (shear rows and columns × √2), the
/// orthonormal representation in which PSD and its eigenvalues are read.
pub fn mandel_eigenvalues(c: &Voigt) -> Vec<f64> {
    let w = |i: usize| if i < 3 { 1.0 } else { 2f64.sqrt() };
    let m = nalgebra::Matrix6::from_fn(|i, j| c[i][j] * w(i) * w(j));
    let sym = (m + m.transpose()) * 0.5;
    let mut e: Vec<f64> = sym.symmetric_eigenvalues().iter().copied().collect();
    e.sort_by(f64::total_cmp);
    e
}
