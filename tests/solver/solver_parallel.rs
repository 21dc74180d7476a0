//! The cores in one solve: the row order of `solver::split` (slab interiors, then
//! separators) lets the SGS sweeps run the interiors side by side, then the separators. The
//! split sweep must be the one-part sweep on the same rows, the parts must really be
//! uncoupled and balanced, and a solve must give the same numbers on 1, 2, 4 or 8 threads.

use crate::solver_support;

use cempack::solver::parts::{Block, BlockJacobi, Isa, Operator, Parts, Sgs, System};
use cempack::solver::{SolveOptions, Topology, solve};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use solver_support::*;

fn random_vectors(n: usize, seed: u64) -> Vec<Block> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n)
        .map(|_| std::array::from_fn(|_| rng.random::<f64>() - 0.5))
        .collect()
}

/// The LAMMPS pack bonded at α 0.2, h0 0.02 R: about 4000 rows, enough to split.
fn pack_system(c0: f64) -> (Topology, System) {
    let net = lammps_bridging(0.2, 0.02, c0);
    let topo = Topology::of(&net);
    let sys = System::loads_with_rows(&net, topo.grain_of.clone());
    (topo, sys)
}

#[test]
fn the_parts_are_uncoupled_balanced_and_the_separator_is_small() {
    let (topo, sys) = pack_system(1.0);
    let n = sys.n();
    let parts = &topo.parts;
    let p = parts.slabs();
    assert!(parts.is_split() && p >= 2, "parts {:?} of {n}", parts.ends);
    assert_eq!(parts.ends.len(), 2 * p);
    assert_eq!(parts.ends.last(), Some(&n));
    let part = parts.of_rows(n);
    for e in &sys.elements {
        let (a, b) = (part[e.i] as usize, part[e.j] as usize);
        assert!(
            a == b || (a < p) != (b < p),
            "bond {}–{} couples parts {a} and {b} of one phase",
            e.i,
            e.j
        );
    }
    let len = |k: usize| parts.range(k).len() as f64;
    let inner: Vec<f64> = (0..p).map(len).collect();
    let mean = inner.iter().sum::<f64>() / p as f64;
    assert!(
        inner.iter().all(|&c| (c - mean).abs() < 0.1 * mean),
        "interiors {inner:?}"
    );
    let sep: f64 = (p..2 * p).map(len).sum();
    assert!(
        sep < 0.1 * p as f64 * n as f64,
        "separators {sep} of {n} rows"
    );
    for k in p..2 * p {
        assert!(
            len(k) > 0.25 * sep / p as f64,
            "separator {k}: {} rows",
            len(k)
        );
    }
}

/// The split sweep updates the same rows in the same order with the same couplings as the
/// one-part sweep, so z is the same bit for bit, on any number of threads.
#[test]
fn the_split_sweep_is_the_one_part_sweep_bit_for_bit() {
    let (topo, sys) = pack_system(1.0);
    let op = Operator::new(sys.n(), &sys.elements, 0.0);
    let pre = BlockJacobi::from_blocks(&op.diagonal_blocks());
    let whole = Sgs::new(&op, &pre);
    let split = Sgs::with_parts(&op, &pre, &topo.parts);
    assert!(split.is_split() && !whole.is_split());
    let r = random_vectors(sys.n(), 7);
    let mut z0 = vec![[0.0; 36]; sys.n()];
    whole.apply(Isa::detect(), &r, &mut z0);
    for threads in [1, 2, 3, 4, 8] {
        let mut z = vec![[f64::NAN; 36]; sys.n()];
        split.apply_with(Isa::detect(), threads, &r, &mut z);
        assert!(
            z.iter()
                .flatten()
                .zip(z0.iter().flatten())
                .all(|(a, b)| a.to_bits() == b.to_bits()),
            "{threads} thread(s): the split sweep differs from the one-part sweep"
        );
    }
}

/// Parts that do not match the rows (here the breadth-first rows of `System::loads`, cut
/// at arbitrary places) are coupled: the sweep refuses to split them.
#[test]
fn parts_that_are_coupled_are_swept_as_one() {
    let net = lammps_bridging(0.2, 0.02, 1.0);
    let sys = System::loads(&net);
    let op = Operator::new(sys.n(), &sys.elements, 0.0);
    let n = sys.n();
    let pre = BlockJacobi::from_blocks(&op.diagonal_blocks());
    let ends = vec![n / 4, n / 2, 3 * n / 4, 7 * n / 8, n];
    let s = Sgs::with_parts(&op, &pre, &Parts { ends });
    assert!(!s.is_split());
    let ends = vec![n / 4, n / 2, 5 * n / 8, 3 * n / 4, 7 * n / 8, n];
    assert!(!Sgs::with_parts(&op, &pre, &Parts { ends }).is_split());
}

/// A whole solve on 1, 2, 4 and 8 threads (4 and 8 more than this machine's cores: the
/// parts then take turns): the same iterations and the same tensor up to round-off (the
/// operator and the vector passes add their parts' sums in another order), with the
/// deflated sweep (c0 = 1) and the plain one in block CG (c0 = 0).
#[test]
fn a_solve_gives_the_same_numbers_on_one_two_four_and_eight_threads() {
    for c0 in [1.0, 0.0] {
        let net = lammps_bridging(0.2, 0.02, c0);
        let run = |threads| {
            let o = SolveOptions {
                threads,
                ..SolveOptions::default()
            };
            solve(&net, &o, None, None).unwrap()
        };
        let one = run(1);
        let want = if c0 > 0.0 {
            "pcg-deflated-sgs"
        } else {
            "block-pcg-sgs"
        };
        assert_eq!(one.report.method, want);
        assert!(one.report.converged);
        let scale = one
            .tensor
            .iter()
            .flatten()
            .fold(0.0f64, |m, v| m.max(v.abs()));
        for threads in [2, 4, 8] {
            let k = run(threads);
            assert!(k.report.converged, "c0 {c0}, {threads} threads");
            assert_eq!(
                one.report.iterations, k.report.iterations,
                "c0 {c0}, {threads} threads"
            );
            let diff = (0..36)
                .map(|m| (one.tensor[m / 6][m % 6] - k.tensor[m / 6][m % 6]).abs())
                .fold(0.0f64, f64::max);
            assert!(
                diff <= 1e-12 * scale,
                "c0 {c0}, {threads} threads: tensors differ by {diff:e} of {scale:e}"
            );
        }
    }
}

/// The default thread count grows with the network: one thread below
/// `GRAINS_PER_THREAD` kept grains per thread (the paper's 4 000-grain packs solve on one),
/// never more than the machine's cores, never 0.
#[test]
fn the_default_thread_count_is_one_per_grains_per_thread_up_to_the_cores() {
    use cempack::solver::{GRAINS_PER_THREAD, default_threads, threads_for};
    assert_eq!(threads_for(0), 1);
    assert_eq!(threads_for(4000), 1);
    assert_eq!(threads_for(2 * GRAINS_PER_THREAD - 1), 1);
    assert_eq!(threads_for(2 * GRAINS_PER_THREAD), default_threads().min(2));
    assert_eq!(threads_for(1000 * GRAINS_PER_THREAD), default_threads());
}
