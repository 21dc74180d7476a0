//! Analytic lattices and finite-difference checks of the stiffness matrix.

#![allow(clippy::needless_range_loop)] // tensor indices read better as C[i][j]

use crate::solver_support;

use cempack::solver::parts::{System, unit_strain};
use cempack::solver::{Method, SolveOptions, solve};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use solver_support::*;

fn opts(method: Method) -> SolveOptions {
    SolveOptions {
        method,
        tol: 1e-10,
        ..SolveOptions::default()
    }
}

/// Simple cubic lattice of spacing s with (k_n, k_t) bonds: by inversion symmetry the
/// fluctuations vanish, and C11 = k_n/s, C12 = 0, C44 = k_t/(2s) (energy per grain of the
/// two bonds sheared by γ/2 each over the volume s³), whatever k_r, k_p.
#[test]
fn simple_cubic_lattice_matches_analytic_c11_c12_c44() {
    let (s, kn, kt) = (2.0, 0.3, 0.17);
    for method in [Method::Pcg, Method::Direct] {
        let net = simple_cubic(3, s, (kn, kt, 0.01, 0.02));
        let sol = solve(&net, &opts(method), None, None).unwrap();
        let c = sol.tensor;
        let tol = 1e-9 * kn;
        for i in 0..3 {
            assert!(
                (c[i][i] - kn / s).abs() < tol,
                "C11 {} vs {}",
                c[i][i],
                kn / s
            );
            assert!(
                (c[i + 3][i + 3] - kt / (2.0 * s)).abs() < tol,
                "C44 {}",
                c[i + 3][i + 3]
            );
            for j in 0..3 {
                if i != j {
                    assert!(c[i][j].abs() < tol, "C12 {}", c[i][j]);
                }
            }
        }
        assert_eq!(sol.percolation_dims, 3);
    }
}

/// FCC with central springs: every grain is a centre of inversion symmetry, so the affine
/// field is the solution and C equals the Voigt (affine) tensor computed independently.
#[test]
fn fcc_central_springs_affine_response_is_exact() {
    let a_lat = 2.0 * 2f64.sqrt();
    let m = 3;
    let pos = fcc_positions(m, a_lat);
    let net = pairs_within(&pos, m as f64 * a_lat, 2.1, |_, _, _| {
        Some((0.25, 0.0, 0.0, 0.0))
    });
    assert_eq!(net.bonds.len(), 6 * pos.len(), "FCC has 12 neighbours");
    let sol = solve(&net, &opts(Method::Pcg), None, None).unwrap();
    assert!(
        sol.report.iterations <= 1,
        "the load is zero up to round-off: {:?}",
        sol.report
    );
    let aff = affine_tensor(&net);
    for i in 0..6 {
        for j in 0..6 {
            assert!(
                (sol.tensor[i][j] - aff[i][j]).abs() < 1e-8 * aff[0][0],
                "C{i}{j}: {} vs affine {}",
                sol.tensor[i][j],
                aff[i][j]
            );
        }
    }
    // Cubic FCC central springs: C11 = 2 C12 = 2 C44 (Cauchy relation holds).
    let c = sol.tensor;
    assert!((c[0][0] - 2.0 * c[0][1]).abs() < 1e-8 * c[0][0]);
    assert!((c[0][1] - c[3][3]).abs() < 1e-8 * c[0][0]);
}

/// K x against the central difference of the energy W(x) = ½ xᵀKx, the right-hand sides
/// against −∂W/∂x at x = 0 under each unit strain, on a disordered network with all four
/// stiffnesses. W is quadratic, so the central difference is exact up to round-off; the
/// tolerance 1e-7 relative covers cancellation at step h = 1e-3.
#[test]
fn stiffness_matrix_matches_finite_differences_of_the_energy() {
    let net = random_network(2, 0.3, 0.8, 1.0, 7);
    let sys = System::assemble(&net);
    let n = sys.n();
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut rand_vec = || -> Vec<[f64; 6]> {
        (0..n)
            .map(|_| [0; 6].map(|_| rng.random::<f64>() - 0.5))
            .collect()
    };
    let x = rand_vec();
    let v = rand_vec();
    let zero = [[0.0; 3]; 3];
    // Kx in the solver's 36-wide layout (column 0 only).
    let x36: Vec<[f64; 36]> = x
        .iter()
        .map(|g| {
            let mut b = [0.0; 36];
            for d in 0..6 {
                b[d * 6] = g[d];
            }
            b
        })
        .collect();
    let mut kx = vec![[0.0; 36]; n];
    sys.matrix().mul(&x36, &mut kx);
    let vkx: f64 = (0..n)
        .map(|g| (0..6).map(|d| v[g][d] * kx[g][d * 6]).sum::<f64>())
        .sum();
    let h = 1e-3;
    let shifted = |s: f64| -> Vec<[f64; 6]> {
        x.iter()
            .zip(&v)
            .map(|(a, b)| [0, 1, 2, 3, 4, 5].map(|d| a[d] + s * b[d]))
            .collect()
    };
    let fd = (sys.energy(&shifted(h), &zero) - sys.energy(&shifted(-h), &zero)) / (2.0 * h);
    assert!(
        (fd - vkx).abs() < 1e-7 * vkx.abs().max(1.0),
        "FD {fd} vs vᵀKx {vkx}"
    );
    // Right-hand sides: vᵀ b_m = −d/ds W(s v, ε_m) at s = 0.
    let zeros = vec![[0.0; 6]; n];
    for m in 0..6 {
        let eps = unit_strain(m);
        let vs = |s: f64| -> Vec<[f64; 6]> { v.iter().map(|b| b.map(|y| s * y)).collect() };
        let fd = (sys.energy(&vs(h), &eps) - sys.energy(&vs(-h), &eps)) / (2.0 * h);
        let vb: f64 = (0..n)
            .map(|g| (0..6).map(|d| v[g][d] * sys.rhs[g][d * 6 + m]).sum::<f64>())
            .sum();
        assert!(
            (fd + vb).abs() < 1e-7 * vb.abs().max(1e-3),
            "strain {m}: {fd} vs {vb}"
        );
        // Affine energy per volume is ½ C^aff_mm.
        let w0 = sys.energy(&zeros, &eps) / sys.volume;
        let aff = affine_tensor(&net);
        assert!(
            (2.0 * w0 - aff[m][m]).abs() < 1e-10 * aff[m][m],
            "affine energy {m}"
        );
    }
}

/// The relaxed energy density is ½ εᵀCε (the tensor read from stresses is the Hessian).
#[test]
fn tensor_from_stresses_equals_relaxed_energy() {
    let net = random_network(2, 0.4, 0.7, 0.5, 3);
    let sol = solve(&net, &opts(Method::Direct), None, None).unwrap();
    let sys = System::assemble(&net);
    for m in 0..6 {
        let x: Vec<[f64; 6]> = sol
            .x
            .iter()
            .map(|g| [0, 1, 2, 3, 4, 5].map(|d| g[d * 6 + m]))
            .collect();
        let w = sys.energy(&x, &unit_strain(m)) / sys.volume;
        let c = sol.tensor[m][m];
        assert!(
            (2.0 * w - c).abs() < 1e-8 * c,
            "strain {m}: 2W/V {} vs C {}",
            2.0 * w,
            c
        );
    }
}

/// The matrix-free operator of the PCG loop equals the assembled matrix (to round-off), with
/// and without shift, on a network with all four stiffnesses and a self-image bond.
#[test]
fn matrix_free_operator_equals_the_assembled_matrix() {
    use cempack::solver::parts::Operator;
    let mut net = random_network(2, 0.4, 0.8, 1.0, 4);
    let cell = net.cell;
    let g = net.bonds[0].i;
    net.bonds.push(bond(
        g as usize,
        g as usize,
        [cell, 0.0, 0.0],
        (0.1, 0.05, 0.01, 0.02),
    ));
    let sys = System::assemble(&net);
    let n = sys.n();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let x: Vec<[f64; 36]> = (0..n)
        .map(|_| [0; 36].map(|_| rng.random::<f64>() - 0.5))
        .collect();
    let mut y1 = vec![[0.0; 36]; n];
    let mut y2 = vec![[0.0; 36]; n];
    sys.matrix().mul(&x, &mut y1);
    Operator::new(n, &sys.elements, 0.0).apply(&x, &mut y2);
    let scale = y1.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    for (a, b) in y1.iter().flatten().zip(y2.iter().flatten()) {
        assert!((a - b).abs() < 1e-13 * scale, "{a} vs {b}");
    }
    Operator::new(n, &sys.elements, 0.5).apply(&x, &mut y2);
    for ((a, b), xv) in y1
        .iter()
        .flatten()
        .zip(y2.iter().flatten())
        .zip(x.iter().flatten())
    {
        assert!((a + 0.5 * xv - b).abs() < 1e-13 * scale);
    }
}
