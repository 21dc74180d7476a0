//! The fast paths of the PCG solver against their references: SIMD kernel vs
//! portable, two threads vs one, diagonal blocks from the bond data vs the assembled
//! matrix, Cholesky inverses vs the eigen pseudo-inverse, and run-to-run determinism.

use crate::solver_support;

use cempack::solver::parts::BlockJacobi;
use cempack::solver::parts::Operator;
use cempack::solver::parts::System;
use cempack::solver::parts::{Isa, Sgs, in_team, pcg, pcg_sgs};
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

/// Every kernel variant (portable/AVX2/AVX-512 × 1–4 parts, with and without the energy,
/// on a team of as many threads) gives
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
    for isa in Isa::ALL.into_iter().filter(|i| i.available()) {
        for threads in [1, 2, 3, 4] {
            let op = Operator::with(n, &sys.elements, 0.0, isa, threads);
            // 864 rows: at most 3 parts of 256 rows.
            assert_eq!(op.threads(), threads.min(3));
            let mut y = vec![[0.0; 36]; n];
            in_team(threads, || op.apply(&x, &mut y));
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

/// The AVX-512 kernels compute the AVX2 path's fused operations in the same order, so the
/// product, an SGS application and whole PCG solves (block-Jacobi, SGS) agree with the
/// AVX2 ones bit for bit, with the same iteration counts.
#[test]
fn the_avx512_kernels_equal_the_avx2_ones() {
    if !Isa::Avx512.available() {
        println!("skipped: this CPU has no AVX-512 (F, VL, DQ); the AVX2 path runs instead");
        return;
    }
    let sys = System::assemble(&net());
    let n = sys.n();
    let x = random_vectors(n, 5);
    let bits = |v: &[[f64; 36]]| -> Vec<u64> { v.iter().flatten().map(|a| a.to_bits()).collect() };
    let mut runs = Vec::new();
    for isa in [Isa::Avx2Fma, Isa::Avx512] {
        let op = Operator::with(n, &sys.elements, 0.0, isa, 1);
        let mut y = vec![[0.0; 36]; n];
        let e = op.apply_energy(&x, &mut y);
        let pre = BlockJacobi::from_blocks(&op.diagonal_blocks());
        let sgs = Sgs::new(&op, &pre);
        let mut z = vec![[0.0; 36]; n];
        sgs.apply(isa, &x, &mut z);
        let o = SolveOptions::default();
        let mut xj = vec![[0.0; 36]; n];
        let bj = pcg(&op, &pre, &sys.rhs, &sys.load_scale, &mut xj, &o, None).unwrap();
        let mut xs = vec![[0.0; 36]; n];
        let sg = pcg_sgs(
            &op,
            &sgs,
            None,
            &sys.rhs,
            &sys.load_scale,
            &mut xs,
            None,
            &o,
            None,
        )
        .unwrap();
        runs.push((
            bits(&y),
            e.map(f64::to_bits),
            bits(&z),
            (bj.iterations, bits(&xj)),
            (sg.iterations, bits(&xs)),
        ));
    }
    let (a, b) = (&runs[0], &runs[1]);
    assert!(
        a.0 == b.0 && a.1 == b.1,
        "K x differs between AVX2 and AVX-512"
    );
    assert!(a.2 == b.2, "the SGS application differs");
    assert_eq!(a.3.0, b.3.0, "block-Jacobi PCG iterations");
    assert!(a.3.1 == b.3.1, "block-Jacobi PCG solution differs");
    assert_eq!(a.4.0, b.4.0, "SGS PCG iterations");
    assert!(a.4.1 == b.4.1, "SGS PCG solution differs");
}
