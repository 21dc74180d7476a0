//! Block CG over the 6 strain columns (`solver::pcg::block`): the same moduli as the
//! per-column loop, fewer iterations where the spectrum has many small eigenvalues (c0 = 0),
//! a guarded 6×6 solve, and the fall-back to per-column CG when the block loses rank.

use crate::solver_support::*;
use cempack::solver::parts::{self, Block, BlockJacobi, Gram, Operator, Sgs, System, solve_scaled};
use cempack::solver::{Krylov, SolveOptions, solve};
use std::sync::atomic::AtomicBool;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn with(krylov: Krylov, tol: f64) -> SolveOptions {
    SolveOptions {
        krylov,
        tol,
        ..SolveOptions::default()
    }
}

/// The scaled 6×6 solve returns M⁻¹ B on the masked columns (zero elsewhere) and refuses a
/// singular or indefinite M.
#[test]
fn the_guarded_gram_solve_solves_and_refuses_singular_matrices() {
    // An SPD matrix with entries of very different scales (the scaling makes it benign).
    let scale: [f64; 6] = [1.0, 1e6, 1e-4, 3.0, 1e3, 0.5];
    let m: Gram = std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let base = if i == j {
                4.0
            } else {
                1.0 / (1.0 + (i + j) as f64)
            };
            base * (scale[i] * scale[j]).sqrt()
        })
    });
    let b: Gram = std::array::from_fn(|i| std::array::from_fn(|j| (i * 6 + j) as f64 - 17.0));
    let all = [true; 6];
    let x = solve_scaled(&m, &b, &all).expect("SPD");
    for i in 0..6 {
        for j in 0..6 {
            let mx: f64 = (0..6).map(|k| m[i][k] * x[k][j]).sum();
            assert!(
                (mx - b[i][j]).abs() <= 1e-9 * b[i][j].abs().max(1.0),
                "({i},{j})"
            );
        }
    }
    // Column 2 out of the block: its row and column of the result are zero and the rest
    // solves the 5×5 system.
    let mut mask = all;
    mask[2] = false;
    let x5 = solve_scaled(&m, &b, &mask).expect("SPD");
    assert!(x5[2].iter().all(|&v| v == 0.0));
    assert!(x5.iter().all(|row| row[2] == 0.0));
    for i in (0..6).filter(|&i| i != 2) {
        for j in (0..6).filter(|&j| j != 2) {
            let mx: f64 = (0..6).filter(|&k| k != 2).map(|k| m[i][k] * x5[k][j]).sum();
            assert!((mx - b[i][j]).abs() <= 1e-9 * b[i][j].abs().max(1.0));
        }
    }
    // Two equal rows and columns: singular.
    let mut sing = m;
    for k in 0..6 {
        sing[1][k] = m[0][k] * (scale[1] / scale[0]).sqrt();
        sing[k][1] = sing[1][k];
    }
    sing[1][1] = m[0][0] * scale[1] / scale[0];
    assert!(solve_scaled(&sing, &b, &all).is_none());
    // Not positive, or not finite.
    let mut neg = m;
    neg[3][3] = -1.0;
    assert!(solve_scaled(&neg, &b, &all).is_none());
    let mut nan = m;
    nan[0][5] = f64::NAN;
    nan[5][0] = f64::NAN;
    assert!(solve_scaled(&nan, &b, &all).is_none());
}

/// Block and per-column CG give the same moduli on the embedded pack with and without
/// angular stiffness; with c0 = 0 (SGS alone, the automatic block case) block CG needs far
/// fewer iterations (measured 65 against 122).
#[test]
fn block_cg_gives_the_moduli_of_the_column_loop_in_fewer_iterations_without_c0() {
    for c0 in [0.0, 1.0] {
        let net = lammps_bridging(0.2, 0.01, c0);
        let cols = solve(&net, &with(Krylov::Columns, 1e-10), None, None).unwrap();
        let block = solve(&net, &with(Krylov::Block, 1e-10), None, None).unwrap();
        assert!(block.report.method.starts_with("block-pcg-"));
        assert!(!cols.report.method.starts_with("block-"));
        assert!(block.report.converged && block.report.rel_residual <= 1e-10);
        assert!(
            rel(block.iso.bulk, cols.iso.bulk) < 1e-8
                && rel(block.iso.shear, cols.iso.shear) < 1e-8,
            "c0 {c0}: K {} vs {}, G {} vs {}",
            block.iso.bulk,
            cols.iso.bulk,
            block.iso.shear,
            cols.iso.shear
        );
        let (ib, ic) = (block.report.iterations, cols.report.iterations);
        if c0 == 0.0 {
            assert!(
                (ib as f64) < 0.75 * ic as f64,
                "c0 0: block {ib} vs columns {ic} iterations"
            );
            let auto = solve(&net, &with(Krylov::Auto, 1e-10), None, None).unwrap();
            assert_eq!(auto.report.method, "block-pcg-sgs");
            assert_eq!(auto.report.iterations, ib);
        } else {
            assert!(ib <= ic, "c0 1: block {ib} vs columns {ic} iterations");
        }
    }
}

/// Two equal right-hand sides make the block directions rank-deficient at the first step:
/// the solve falls back to per-column CG and converges; a cancelled solve stops with
/// `Cancelled`.
#[test]
fn a_rank_deficient_block_falls_back_to_the_column_loop() {
    let net = random_network(4, 0.5, 0.8, 0.0, 61);
    let sys = System::loads(&net);
    let op = Operator::new(sys.n(), &sys.elements, 0.0);
    let pre = BlockJacobi::from_blocks(&op.diagonal_blocks());
    let s = Sgs::new(&op, &pre);
    let mut b: Vec<Block> = sys.rhs.clone();
    for g in b.iter_mut() {
        for d in 0..6 {
            g[d * 6 + 1] = g[d * 6];
        }
    }
    let mut ls = sys.load_scale;
    ls[1] = ls[0];
    let o = with(Krylov::Block, 1e-10);
    let mut xb = vec![[0.0; 36]; sys.n()];
    let ob = parts::pcg_block(&op, &s, None, &b, &ls, &mut xb, None, &o, None).unwrap();
    assert!(ob.converged && ob.rel_residual <= 1e-10, "{ob:?}");
    // The breakdown came before the first block step: the rest is the column loop from the
    // same start, bit for bit.
    let mut xc = vec![[0.0; 36]; sys.n()];
    let oc = parts::pcg_sgs(&op, &s, None, &b, &ls, &mut xc, None, &o, None).unwrap();
    assert_eq!(ob.iterations, oc.iterations);
    assert_eq!(xb, xc);
    let stop = AtomicBool::new(true);
    let mut x = vec![[0.0; 36]; sys.n()];
    let r = parts::pcg_block(
        &op,
        &s,
        None,
        &sys.rhs,
        &sys.load_scale,
        &mut x,
        None,
        &o,
        Some(&stop),
    );
    assert!(matches!(r, Err(cempack::error::Error::Cancelled)));
}

/// `--krylov` picks the loop and the report names it; an unknown name is a one-line error.
#[test]
fn solve_command_reports_the_krylov_choice() {
    for (k, method) in [
        ("auto", "block-pcg-sgs"),
        ("columns", "pcg-sgs"),
        ("block", "block-pcg-sgs"),
    ] {
        let m = solve_method(&["--c0", "0", "--krylov", k]).unwrap();
        assert_eq!(m, method, "--krylov {k}");
    }
    let (code, err) = solve_method(&["--krylov", "gmres"]).unwrap_err();
    assert_eq!(code, Some(2));
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains("krylov") && err.contains("columns"), "{err}");
}

/// A Tikhonov shift of 1e-12 turns the floppy modes of spinning 2-bond grains into
/// 1e12-conditioned diagonal blocks: the sweeps then keep their inverses in double
/// precision (single-precision rounding would make them indefinite), and block and
/// per-column CG converge to the unshifted moduli.
#[test]
fn a_tiny_shift_keeps_the_sweeps_inverses_in_double_precision() {
    let net = random_network(3, 0.6, 0.55, 0.0, 5);
    let sys = System::loads(&net);
    let op = Operator::new(sys.n(), &sys.elements, 0.0);
    let diag = op.diagonal_blocks();
    let plain = BlockJacobi::from_blocks(&diag);
    assert!(
        plain.floppy_modes > 0,
        "this network has spinning 2-bond grains"
    );
    assert!(Sgs::new(&op, &plain).is_single());
    let mean = diag
        .iter()
        .map(|d| (0..6).map(|k| d[k * 7]).sum::<f64>())
        .sum::<f64>()
        / (6 * diag.len()) as f64;
    let shifted: Vec<Block> = diag
        .iter()
        .map(|d| {
            let mut d = *d;
            for k in 0..6 {
                d[k * 7] += 1e-12 * mean;
            }
            d
        })
        .collect();
    let pre = BlockJacobi::from_blocks(&shifted);
    assert_eq!(pre.floppy_modes, 0);
    assert!(
        !Sgs::new(&op, &pre).is_single(),
        "condition {:e}",
        pre.condition
    );
    let reference = solve(&net, &with(Krylov::Columns, 1e-10), None, None).unwrap();
    for k in [Krylov::Columns, Krylov::Block] {
        let o = SolveOptions {
            shift: 1e-12,
            ..with(k, 1e-10)
        };
        let s = solve(&net, &o, None, None).unwrap();
        assert!(s.report.converged, "{k:?}: {:?}", s.report);
        assert!(
            s.report.iterations < 100,
            "{k:?}: {} iterations",
            s.report.iterations
        );
        assert!(rel(s.iso.bulk, reference.iso.bulk) < 1e-8, "{k:?}: K");
        assert!(rel(s.iso.shear, reference.iso.shear) < 1e-8, "{k:?}: G");
    }
}
