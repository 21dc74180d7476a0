//! The fast paths of the PCG solver against their references: SIMD kernel vs
//! portable, two threads vs one, diagonal blocks from the bond data vs the assembled
//! matrix, Cholesky inverses vs the eigen pseudo-inverse, and run-to-run determinism.

use crate::solver_support;

use cempack::solver::parts::BlockJacobi;
use cempack::solver::parts::Isa;
use cempack::solver::parts::Operator;
use cempack::solver::parts::System;
use cempack::solver::{SolveOptions, solve};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use solver_support::*;

fn random_vectors(n: usize, seed: u64) -> Vec<[f64; 36]> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n)
        .map(|_| [0; 36].map(|_| rng.random::<f64>() - 0.5))
        .collect()
}

fn max_abs(v: &[[f64; 36]]) -> f64 {
    v.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// 864 grains (enough for the two-part split), all four stiffnesses non-zero.
fn net() -> cempack::network::BondNetwork {
    random_network_fast(6, 0.4, 0.8, 1.0, 11)
}

/// Every kernel variant (portable/SIMD × 1/2 threads, with and without the energy) gives
/// the assembled product to round-off (1e-13 of the largest entry: a few ulps of sums of
/// ~20 terms), and xᵀKx equals the dot product of x with Kx.
#[test]
fn kernel_variants_equal_the_assembled_product() {
    let sys = System::assemble(&net());
    let n = sys.n();
    let x = random_vectors(n, 3);
    let mut want = vec![[0.0; 36]; n];
    sys.matrix().mul(&x, &mut want);
    let scale = max_abs(&want);
    for isa in [Isa::Portable, Isa::detect()] {
        for threads in [1, 2] {
            let op = Operator::with(n, &sys.elements, 0.0, isa, threads);
            assert_eq!(op.threads(), threads);
            let mut y = vec![[0.0; 36]; n];
            op.apply(&x, &mut y);
            for (a, b) in want.iter().flatten().zip(y.iter().flatten()) {
                assert!(
                    (a - b).abs() <= 1e-13 * scale,
                    "{isa:?} {threads}: {a} vs {b}"
                );
            }
            let e = op.apply_energy(&x, &mut y);
            for q in 0..6 {
                let d: f64 = x
                    .iter()
                    .zip(&want)
                    .map(|(a, b)| (0..6).map(|k| a[k * 6 + q] * b[k * 6 + q]).sum::<f64>())
                    .sum();
                assert!(
                    (e[q] - d).abs() <= 1e-12 * d.abs(),
                    "{isa:?} {threads} xᵀKx: {} vs {d}",
                    e[q]
                );
            }
        }
    }
}

/// The diagonal blocks built from the bond data equal the assembled ones, and the
/// Cholesky inverses used for well-conditioned blocks equal the eigen pseudo-inverse.
#[test]
fn diagonal_blocks_and_their_inverses_match_the_references() {
    let sys = System::assemble(&net());
    let m = sys.matrix();
    let op = Operator::new(sys.n(), &sys.elements, 0.0);
    let diag = op.diagonal_blocks();
    for (r, d) in diag.iter().enumerate() {
        let a = &m.val[m.diag[r]];
        let s = a.iter().fold(0.0f64, |x, v| x.max(v.abs()));
        for (u, v) in a.iter().zip(d) {
            assert!((u - v).abs() <= 1e-13 * s, "row {r}: {u} vs {v}");
        }
    }
    let fast = BlockJacobi::from_blocks(&diag);
    assert!(
        fast.eigen_blocks < diag.len() / 10,
        "most blocks take the Cholesky path"
    );
    // No block of this network is singular, so the pseudo-inverse is the inverse: check
    // M⁻¹ M = I (1e-9: 6×6 blocks with condition numbers far below 1e6).
    for (inv, d) in fast.inv.iter().zip(&diag) {
        for r in 0..6 {
            for c in 0..6 {
                let v: f64 = (0..6).map(|k| inv[r * 6 + k] * d[k * 6 + c]).sum();
                let want = if r == c { 1.0 } else { 0.0 };
                assert!((v - want).abs() < 1e-9, "M⁺M ≠ I: {v}");
            }
        }
    }
}

/// Two threads give the one-thread moduli (to 1e-10: both converge to 1e-10), and two runs
/// with two threads give bit-identical tensors (fixed partial-sum order).
#[test]
fn two_threads_are_deterministic_and_agree_with_one() {
    let net = net();
    let o1 = SolveOptions {
        tol: 1e-10,
        ..SolveOptions::default()
    };
    let o2 = SolveOptions { threads: 2, ..o1 };
    let s1 = solve(&net, &o1, None, None).unwrap();
    let a = solve(&net, &o2, None, None).unwrap();
    let b = solve(&net, &o2, None, None).unwrap();
    assert_eq!(a.tensor, b.tensor, "two-thread runs must be bit-identical");
    assert_eq!(a.report.iterations, b.report.iterations);
    for (x, y) in [(s1.iso.bulk, a.iso.bulk), (s1.iso.shear, a.iso.shear)] {
        assert!((x - y).abs() <= 1e-10 * x.abs(), "{x} vs {y}");
    }
}
