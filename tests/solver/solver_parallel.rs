//! Both cores in one solve: the row order of `solver::split` (parts A', B, S₁, S₂) lets the
//! SGS sweeps run two parts at a time. The split sweep must be the one-part sweep on the
//! same rows, the parts must really be uncoupled and balanced, and a solve must give the
//! same numbers on one thread or two.

use crate::solver_support;

use cempack::solver::parts::{Block, BlockJacobi, Isa, Operator, Sgs, System};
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
    let [a, b, s] = topo.parts;
    assert!(
        0 < a && a < b && b < s && s < n,
        "parts {:?} of {n}",
        topo.parts
    );
    let part = |r: usize| match r {
        r if r < a => 0,
        r if r < b => 1,
        r if r < s => 2,
        _ => 3,
    };
    for e in &sys.elements {
        let (p, q) = (part(e.i).min(part(e.j)), part(e.i).max(part(e.j)));
        assert!(
            (p, q) != (0, 1) && (p, q) != (2, 3),
            "bond {}–{} couples parts {p} and {q}",
            e.i,
            e.j
        );
    }
    let (na, nb, ns) = (a as f64, (b - a) as f64, (n - b) as f64);
    assert!((na - nb).abs() < 0.1 * (na + nb), "A' {na} rows, B {nb}");
    assert!(ns < 0.2 * n as f64, "separator {ns} of {n} rows");
    let (n1, n2) = ((s - b) as f64, (n - s) as f64);
    assert!(n1.min(n2) > 0.25 * ns, "separator layers {n1} and {n2}");
}

/// The split sweep updates the same rows in the same order with the same couplings as the
/// one-part sweep, so z is the same bit for bit, on one thread and on two.
#[test]
fn the_split_sweep_is_the_one_part_sweep_bit_for_bit() {
    let (topo, sys) = pack_system(1.0);
    let op = Operator::new(sys.n(), &sys.elements, 0.0);
    let pre = BlockJacobi::from_blocks(&op.diagonal_blocks());
    let whole = Sgs::new(&op, &pre);
    let split = Sgs::with_parts(&op, &pre, topo.parts);
    assert!(split.is_split() && !whole.is_split());
    let r = random_vectors(sys.n(), 7);
    let mut z0 = vec![[0.0; 36]; sys.n()];
    whole.apply(Isa::detect(), &r, &mut z0);
    for threads in [1, 2] {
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
    let s = Sgs::with_parts(&op, &pre, [n / 3, 2 * n / 3, 5 * n / 6]);
    assert!(!s.is_split());
}

/// A whole solve on one thread and on two: the same iterations and the same tensor up to
/// round-off (the operator and the vector passes add their two halves' sums in another
/// order), with the deflated sweep (c0 = 1) and the plain one (c0 = 0).
#[test]
fn a_solve_gives_the_same_numbers_on_one_thread_and_two() {
    for c0 in [1.0, 0.0] {
        let net = lammps_bridging(0.2, 0.02, c0);
        let run = |threads| {
            let o = SolveOptions {
                threads,
                ..SolveOptions::default()
            };
            solve(&net, &o, None, None).unwrap()
        };
        let (one, two) = (run(1), run(2));
        let want = if c0 > 0.0 {
            "pcg-deflated-sgs"
        } else {
            "block-pcg-sgs"
        };
        assert_eq!(one.report.method, want);
        assert!(one.report.converged && two.report.converged);
        assert_eq!(one.report.iterations, two.report.iterations, "c0 {c0}");
        let scale = one
            .tensor
            .iter()
            .flatten()
            .fold(0.0f64, |m, v| m.max(v.abs()));
        let diff = (0..36)
            .map(|k| (one.tensor[k / 6][k % 6] - two.tensor[k / 6][k % 6]).abs())
            .fold(0.0f64, f64::max);
        assert!(
            diff <= 1e-12 * scale,
            "c0 {c0}: tensors differ by {diff:e} of {scale:e}"
        );
    }
}
