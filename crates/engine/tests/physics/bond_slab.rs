//! The slab bond model (docs/bond-model.md): the slab thickness, the ring meshes, the ring
//! system's solution (its residual checked with influence coefficients built here from
//! the mesh), the rigid-punch and thin-layer limits, Richardson extrapolation and the
//! validity flags. Small meshes keep it fast.

use cempack_engine::bond::elliptic::disk_influence;
use cempack_engine::bond::slab::{
    Mesh, P0, Q, SLAB_BETA_MAX, SLAB_GAMMA_MAX, SlabModel, SlabSolver, hertz_gap,
    rings_for_tolerance, slab_extrapolates, thickness,
};
use cempack_engine::bond::{BondModel, BondModelKind, Shape};
use std::f64::consts::PI;

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

#[test]
fn hertz_gap_is_the_deformed_gap_outside_the_contact() {
    // c(ρ) = (2/π)[(ρ² − 2δ²) acos(δ/ρ) + δ √(ρ² − δ²)] for ρ > δ, 0 inside.
    for &(rho, d) in &[(0.5f64, 0.2f64), (0.9, 0.6), (1.0, 0.3), (0.31, 0.3)] {
        let want = 2.0 / PI
            * ((rho * rho - 2.0 * d * d) * (d / rho).acos() + d * (rho * rho - d * d).sqrt());
        assert!(close(hertz_gap(rho, d), want, 1e-14), "ρ {rho} δ {d}");
    }
    assert_eq!(hertz_gap(0.2, 0.2), 0.0);
    assert_eq!(hertz_gap(0.1, 0.5), 0.0);
    // δ = 0: the undeformed touching gap ρ²; far away ρ² − 2δ² is approached.
    assert_eq!(hertz_gap(0.7, 0.0), 0.7 * 0.7);
    assert_eq!(hertz_gap(0.7, -0.1), 0.7 * 0.7);
    let (rho, d) = (1.0, 0.01);
    assert!((hertz_gap(rho, d) - (rho * rho - 2.0 * d * d)).abs() < 1e-6);
}

#[test]
fn thickness_is_gamma_plus_rho_squared_or_the_hertz_gap() {
    assert_eq!(thickness(0.5, Shape::Gamma(0.3)), 0.3 + 0.25);
    assert_eq!(thickness(0.0, Shape::Gamma(2.0)), 2.0);
    assert_eq!(thickness(0.8, Shape::Delta(0.4)), hertz_gap(0.8, 0.4));
    assert_eq!(thickness(0.8, Shape::Delta(0.0)), 0.8 * 0.8);
}

fn check_mesh(m: &Mesh) {
    assert_eq!(m.edges.len(), m.len() + 1);
    assert_eq!(m.edges[0], 0.0);
    assert!((m.edges[m.len()] - 1.0).abs() < 1e-15);
    for (j, w) in m.edges.windows(2).enumerate() {
        assert!(w[1] > w[0], "edges not increasing at {j}: {w:?}");
        assert_eq!(m.nodes[j], 0.5 * (w[0] + w[1]));
        assert!(close(m.areas[j], PI * (w[1] * w[1] - w[0] * w[0]), 1e-15));
    }
    assert!(close(m.areas.iter().sum::<f64>(), PI, 1e-13));
    assert!(!m.is_empty());
}

#[test]
fn a_mesh_without_rings_is_empty_and_every_built_mesh_has_rings() {
    let none = Mesh {
        edges: vec![0.0],
        nodes: Vec::new(),
        areas: Vec::new(),
    };
    assert!(none.is_empty());
    assert_eq!(none.len(), 0);
    for n in [0, 1, 5] {
        assert!(
            !Mesh::graded(n, P0, Q).is_empty(),
            "graded, {n} rings asked"
        );
        assert!(
            !Mesh::contact(n, 0.5, Q).is_empty(),
            "contact, {n} rings asked"
        );
    }
}

#[test]
fn graded_mesh_has_the_stated_edges() {
    // ρ_j = (1 − (1 − t)^q)^p0, t = j/N.
    for &(n, p0, q) in &[(10, 3.0, 3.0), (7, 1.0, 2.0), (16, 2.0, 1.5)] {
        let m = Mesh::graded(n, p0, q);
        assert_eq!(m.len(), n);
        for (j, &e) in m.edges.iter().enumerate() {
            let t = j as f64 / n as f64;
            assert!((e - (1.0 - (1.0 - t).powf(q)).powf(p0)).abs() < 1e-15);
        }
        check_mesh(&m);
    }
    assert_eq!(Mesh::graded(0, P0, Q).len(), 1);
}

#[test]
fn contact_mesh_breaks_at_delta() {
    // [0, δ] graded towards δ with n_in rings, [δ, 1] graded towards both ends with
    // n_out = round(N max(1 − δ, 0.4)) rings, clamped to [2, N − 2].
    for &(n, d) in &[(20, 0.3), (20, 0.8), (12, 0.05), (9, 0.5), (4, 0.5)] {
        let m = Mesh::contact(n, d, Q);
        let n = n.max(4);
        let n_out = ((n as f64 * (1.0f64 - d).max(0.4)).round() as usize).clamp(2, n - 2);
        let n_in = n - n_out;
        assert_eq!(m.len(), n, "n {n} δ {d}");
        assert!(
            (m.edges[n_in] - d).abs() < 1e-15,
            "breakpoint: {:?}",
            m.edges
        );
        for j in 0..=n_in {
            let t = j as f64 / n_in as f64;
            assert!((m.edges[j] - d * (1.0 - (1.0 - t).powf(Q))).abs() < 1e-15);
        }
        for j in 1..=n_out {
            let t = j as f64 / n_out as f64;
            let (a, b) = (t.powf(Q), (1.0 - t).powf(Q));
            assert!((m.edges[n_in + j] - (d + (1.0 - d) * a / (a + b))).abs() < 1e-15);
        }
        check_mesh(&m);
    }
    // δ ≥ 1: the contact covers the bond; δ ≤ 0: the graded gap mesh.
    let m = Mesh::contact(10, 1.0, Q);
    assert_eq!(m.len(), 10);
    assert!((m.edges[10] - 1.0).abs() < 1e-15);
    let g = Mesh::contact(10, 0.0, Q);
    assert_eq!(g.edges, Mesh::graded(10, P0, Q).edges);
}

/// The ring system A p = 1 with A_ij = D(ρ_i, ρ_{j+1}) − D(ρ_i, ρ_j) + β c(ρ_i) δ_ij.
fn residual(mesh: &Mesh, beta: f64, shape: Shape, p: &[f64]) -> f64 {
    let n = mesh.len();
    (0..n)
        .map(|i| {
            let r = mesh.nodes[i];
            let mut s = beta * thickness(r, shape) * p[i];
            for j in 0..n {
                s += (disk_influence(r, mesh.edges[j + 1]) - disk_influence(r, mesh.edges[j]))
                    * p[j];
            }
            (s - 1.0).abs()
        })
        .fold(0.0, f64::max)
}

#[test]
fn traction_solves_the_ring_system() {
    let solver = SlabSolver::new(14);
    for &(beta, shape) in &[
        (0.0, Shape::Gamma(0.0)),
        (3.0, Shape::Gamma(0.0)),
        (20.0, Shape::Gamma(0.4)),
        (7.0, Shape::Delta(0.0)),
    ] {
        let p = solver.traction(beta, shape);
        assert_eq!(p.len(), 14);
        assert!(residual(solver.mesh(), beta, shape, &p) < 1e-12, "β {beta}");
        // k/k^R = (π/2) Σ p_j |ring j|.
        let k: f64 = 0.5
            * PI
            * p.iter()
                .zip(&solver.mesh().areas)
                .map(|(p, a)| p * a)
                .sum::<f64>();
        assert!(close(solver.ratio(beta, shape), k, 1e-14));
    }
    let mesh = Mesh::contact(14, 0.4, Q);
    let solver = SlabSolver::with_mesh(mesh.clone());
    let p = solver.traction(5.0, Shape::Delta(0.4));
    assert!(residual(&mesh, 5.0, Shape::Delta(0.4), &p) < 1e-12);
}

#[test]
fn rigid_punch_limit_and_thin_layer_limit() {
    // β = 0: the rigid punch, k/k^R → 1 (within the mesh error, smaller with Richardson).
    let plain = SlabModel::plain(24).ratio(0.0, Shape::Gamma(0.0));
    let rich = SlabModel::with_rings(24).ratio(0.0, Shape::Gamma(0.0));
    assert!((plain - 1.0).abs() < 0.02, "{plain}");
    assert!(
        (rich - 1.0).abs() < (plain - 1.0).abs() && (rich - 1.0).abs() < 2e-3,
        "{rich}"
    );
    // β → ∞ with a gap: the slab alone, p = 1/(β c), k/k^R → (π²/(2β)) ln(1 + 1/γ).
    let (beta, gamma) = (1e5, 1.0);
    let k = SlabModel::with_rings(24).ratio(beta, Shape::Gamma(gamma));
    let want = PI * PI / (2.0 * beta) * (1.0 + 1.0 / gamma).ln();
    assert!(close(k, want, 0.01), "{k} vs {want}");
    // A full contact (δ = 1) is a rigid punch whatever β.
    assert_eq!(SlabModel::with_rings(8).ratio(50.0, Shape::Delta(1.0)), 1.0);
}

#[test]
fn ratio_falls_with_beta_and_with_the_gap() {
    let m = SlabModel::with_rings(16);
    let betas = [0.0, 0.5, 2.0, 10.0, 40.0];
    for shape in [Shape::Gamma(0.0), Shape::Gamma(2.0), Shape::Delta(0.5)] {
        let k: Vec<f64> = betas.iter().map(|&b| m.ratio(b, shape)).collect();
        assert!(k.windows(2).all(|w| w[1] < w[0]), "{shape:?}: {k:?}");
    }
    let k0 = m.ratio(5.0, Shape::Gamma(0.0));
    let k1 = m.ratio(5.0, Shape::Gamma(0.5));
    assert!(k1 < k0);
    // A wider contact leaves less cement to deform: stiffer.
    assert!(m.ratio(5.0, Shape::Delta(0.6)) > m.ratio(5.0, Shape::Delta(0.2)));
}

#[test]
fn a_contact_of_zero_width_is_the_touching_gap_bond_on_the_gap_mesh() {
    // δ = 0 and γ = 0 are the same touching grains: the gap mesh of N rings, even in a model
    // whose contact mesh has another ring count.
    let m = [1e-2, 3e-3, 1e-3]
        .into_iter()
        .map(SlabModel::with_tolerance)
        .find(|m| m.contact_rings != m.rings)
        .expect("a tolerance whose gap and contact meshes differ");
    for beta in [0.0, 2.0, 30.0] {
        let (touch, gap) = (
            m.ratio(beta, Shape::Delta(0.0)),
            m.ratio(beta, Shape::Gamma(0.0)),
        );
        assert_eq!(touch.to_bits(), gap.to_bits(), "β {beta}: {touch} vs {gap}");
    }
}

#[test]
fn richardson_combines_n_and_n_over_2_rings() {
    for shape in [Shape::Gamma(0.3), Shape::Delta(0.0)] {
        let (f, c) = (SlabSolver::new(12), SlabSolver::new(6));
        let want = (4.0 * f.ratio(3.0, shape) - c.ratio(3.0, shape)) / 3.0;
        assert!(close(
            SlabModel::with_rings(12).ratio(3.0, shape),
            want,
            1e-14
        ));
        assert!(close(
            SlabModel::plain(12).ratio(3.0, shape),
            f.ratio(3.0, shape),
            1e-14
        ));
    }
    let d = 0.35;
    let f = SlabSolver::with_mesh(Mesh::contact(12, d, Q));
    let c = SlabSolver::with_mesh(Mesh::contact(6, d, Q));
    let want = (4.0 * f.ratio(3.0, Shape::Delta(d)) - c.ratio(3.0, Shape::Delta(d))) / 3.0;
    assert!(close(
        SlabModel::with_rings(12).ratio(3.0, Shape::Delta(d)),
        want,
        1e-14
    ));
    let plain = SlabModel::plain(12).ratio(3.0, Shape::Delta(d));
    assert!(close(plain, f.ratio(3.0, Shape::Delta(d)), 1e-14));
    // A negative β is the rigid punch.
    let m = SlabModel::with_rings(8);
    assert_eq!(
        m.ratio(-2.0, Shape::Gamma(0.1)),
        m.ratio(0.0, Shape::Gamma(0.1))
    );
}

#[test]
fn ring_counts_follow_the_convergence_sweeps() {
    // gaps N = max(24, √(0.2/tol)), contacts N = max(28, √(0.4/tol)), rounded up to even,
    // tol clamped to [1e-8, 0.1].
    assert_eq!(rings_for_tolerance(1e-4), (46, 64));
    assert_eq!(rings_for_tolerance(0.1), (24, 28));
    assert_eq!(rings_for_tolerance(1.0), (24, 28));
    assert_eq!(rings_for_tolerance(1e-6), (448, 634));
    assert_eq!(rings_for_tolerance(1e-12), rings_for_tolerance(1e-8));
    assert_eq!(rings_for_tolerance(1e-8), (4474, 6326));
}

#[test]
fn model_constructors_set_their_ring_counts() {
    let m = SlabModel::with_rings(10);
    assert_eq!((m.rings, m.contact_rings, m.richardson), (10, 10, true));
    assert_eq!(SlabModel::with_rings(1).rings, 4);
    let m = SlabModel::with_tolerance(1e-3);
    let (g, c) = rings_for_tolerance(1e-3);
    assert_eq!((m.rings, m.contact_rings, m.richardson), (g, c, true));
    let m = SlabModel::plain(6);
    assert_eq!((m.rings, m.contact_rings, m.richardson), (6, 6, false));
    let d = SlabModel::default();
    assert_eq!((d.rings, d.contact_rings), rings_for_tolerance(1e-4));
    // The contact rings are the ones a contact bond uses.
    let mut m = SlabModel::with_rings(8);
    let coarse = m.ratio(4.0, Shape::Delta(0.3));
    m.contact_rings = 16;
    let fine = m.ratio(4.0, Shape::Delta(0.3));
    let f = SlabSolver::with_mesh(Mesh::contact(16, 0.3, Q)).ratio(4.0, Shape::Delta(0.3));
    let c = SlabSolver::with_mesh(Mesh::contact(8, 0.3, Q)).ratio(4.0, Shape::Delta(0.3));
    assert!(close(fine, (4.0 * f - c) / 3.0, 1e-14) && fine != coarse);
}

#[test]
fn column_equals_the_ratio_of_each_beta() {
    let m = SlabModel::with_rings(10);
    let betas = [0.0, 1.0, 8.0];
    for d in [0.0, 0.4, 1.0] {
        let col = m.column(d, betas.into_iter());
        let each: Vec<f64> = betas.iter().map(|&b| m.ratio(b, Shape::Delta(d))).collect();
        assert_eq!(col, each, "δ {d}");
    }
}

#[test]
fn slab_validity_covers_the_checked_range() {
    assert_eq!((SLAB_BETA_MAX, SLAB_GAMMA_MAX), (100.0, 1.0e4));
    assert!(!slab_extrapolates(0.0, Shape::Gamma(0.0)));
    assert!(!slab_extrapolates(100.0, Shape::Gamma(1e4)));
    assert!(!slab_extrapolates(50.0, Shape::Delta(1.0)));
    assert!(slab_extrapolates(100.5, Shape::Gamma(1.0)));
    assert!(slab_extrapolates(-0.1, Shape::Gamma(1.0)));
    assert!(slab_extrapolates(1.0, Shape::Gamma(1.1e4)));
    assert!(slab_extrapolates(1.0, Shape::Gamma(-1.0)));
    assert!(slab_extrapolates(100.5, Shape::Delta(0.5)));
    assert!(slab_extrapolates(1.0, Shape::Delta(1.5)));
    assert!(slab_extrapolates(1.0, Shape::Delta(-0.5)));
    assert!(slab_extrapolates(f64::NAN, Shape::Delta(0.5)));
}

#[test]
fn slab_model_answers_both_problems_with_one_solver() {
    let m = SlabModel::with_rings(10);
    assert_eq!(m.kind(), BondModelKind::Slab);
    for shape in [Shape::Gamma(0.2), Shape::Delta(0.5)] {
        let n = m.normal_ratio(2.0, shape);
        let t = m.tangential_ratio(150.0, shape);
        assert_eq!(n.value, m.ratio(2.0, shape));
        assert_eq!(t.value, m.ratio(150.0, shape));
        assert!(!n.extrapolated && t.extrapolated);
        assert_eq!(m.ratios(2.0, 150.0, shape), (n, t));
        assert_eq!(m.ratios(150.0, 2.0, shape), (t, n));
    }
}
