//! The two-level preconditioner (block-Jacobi + rigid-body modes of grain aggregates,
//! `solver::coarse`): its pieces against independent references, and the moduli it gives
//! against block-Jacobi's, with floppy modes, pinning and two threads (issue 4).

mod solver_support;

use cempack::solver::assembly::{Block, System};
use cempack::solver::coarse::Coarse;
use cempack::solver::operator::Operator;
use cempack::solver::{Preconditioner, SolveOptions, Translations, solve};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use solver_support::*;

fn random_vectors(n: usize, seed: u64) -> Vec<Block> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n)
        .map(|_| std::array::from_fn(|_| rng.random::<f64>() - 0.5))
        .collect()
}

fn dot(a: &[Block], b: &[Block]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| x.iter().zip(y).map(|(u, v)| u * v).sum::<f64>())
        .sum()
}

fn with(p: Preconditioner) -> SolveOptions {
    SolveOptions {
        preconditioner: p,
        tol: 1e-10,
        ..SolveOptions::default()
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Restriction and prolongation are adjoint: (P y)·r = y·(Pᵀ r) for random r, y.
#[test]
fn restriction_and_prolongation_are_adjoint() {
    let net = random_network(3, 0.5, 0.8, 1.0, 7);
    let sys = System::loads(&net);
    let op = Operator::new(sys.n(), &sys.elements, 0.0);
    let c = Coarse::new(&op, sys.volume.cbrt(), Some(2)).expect("8 aggregates");
    assert_eq!(c.n_aggregates(), 8);
    let r = random_vectors(sys.n(), 1);
    let y = random_vectors(c.n_aggregates(), 2);
    let mut py = vec![[0.0; 36]; sys.n()];
    c.prolong_add(&y, &mut py);
    let lhs = dot(&py, &r);
    let rhs = dot(&y, &c.restrict(&r));
    assert!(rel(lhs, rhs) < 1e-12, "{lhs} vs {rhs}");
}

/// The factored coarse matrix is Pᵀ K P: for a coarse vector y, solving with the right-hand
/// side Pᵀ K (P y) (K applied by the matrix-free operator, independent of the coarse
/// assembly) returns y up to a K-null part (the global translations) and the relative
/// shift: the energy of P (y' − y) is below 1e-6 of that of P y. (The coarse assembly skips
/// the bonds inside an aggregate, which a rigid motion does not deform; were that wrong,
/// the operator's Pᵀ K P would differ.)
#[test]
fn coarse_matrix_is_the_galerkin_product_of_the_operator() {
    for (c0, boxes) in [(1.0, 2), (0.3, 3)] {
        let net = random_network(4, 0.5, 0.8, c0, 11);
        let sys = System::loads(&net);
        let op = Operator::new(sys.n(), &sys.elements, 0.0);
        let c = Coarse::new(&op, sys.volume.cbrt(), Some(boxes)).unwrap();
        let y = random_vectors(c.n_aggregates(), 3);
        let mut py = vec![[0.0; 36]; sys.n()];
        c.prolong_add(&y, &mut py);
        let mut kpy = vec![[0.0; 36]; sys.n()];
        op.apply(&py, &mut kpy);
        let mut y2 = c.restrict(&kpy);
        c.solve(&mut y2);
        let diff: Vec<Block> = y2
            .iter()
            .zip(&y)
            .map(|(a, b)| std::array::from_fn(|k| a[k] - b[k]))
            .collect();
        let mut pd = vec![[0.0; 36]; sys.n()];
        c.prolong_add(&diff, &mut pd);
        let mut kpd = vec![[0.0; 36]; sys.n()];
        op.apply(&pd, &mut kpd);
        let e = dot(&pd, &kpd) / dot(&py, &kpy);
        assert!(e < 1e-6, "c0 {c0}, {boxes}³: relative energy error {e:e}");
    }
}

/// Two-level and block-Jacobi PCG give the same moduli (1e-10 residual: agreement to 1e-8)
/// on disordered networks with and without angular stiffness (c0 = 0: spinning 2-bond
/// grains, floppy modes), with the translations projected or pinned; the report names the
/// preconditioner used.
#[test]
fn two_level_and_block_jacobi_give_the_same_moduli() {
    for (seed, c0, keep) in [(1, 1.0, 0.8), (2, 0.0, 0.8), (3, 0.0, 0.6)] {
        let net = random_network(4, 0.5, keep, c0, seed);
        let bj = solve(&net, &with(Preconditioner::BlockJacobi), None, None).unwrap();
        assert_eq!(bj.report.method, "pcg-block-jacobi");
        for how in [Translations::Project, Translations::Pin] {
            let o = SolveOptions {
                translations: how,
                ..with(Preconditioner::TwoLevel)
            };
            let tl = solve(&net, &o, None, None).unwrap();
            assert_eq!(tl.report.method, "pcg-two-level");
            assert!(tl.report.converged && tl.report.rel_residual <= 1e-10);
            assert_eq!(tl.report.floppy_modes, bj.report.floppy_modes);
            let (kb, gb) = (bj.iso.bulk, bj.iso.shear);
            assert!(
                rel(tl.iso.bulk, kb) < 1e-8 && rel(tl.iso.shear, gb) < 1e-8,
                "seed {seed}, c0 {c0}, {how:?}: K {} vs {kb}, G {} vs {gb}",
                tl.iso.bulk,
                tl.iso.shear
            );
        }
    }
}

/// The automatic choice: two-level when the bonds carry angular stiffness, block-Jacobi when
/// they carry none (c0 = 0), as measured in benches/solver.rs `-- --precond`.
#[test]
fn auto_picks_two_level_only_with_angular_stiffness() {
    let auto = SolveOptions::default();
    assert_eq!(auto.preconditioner, Preconditioner::Auto);
    let s1 = solve(&random_network(3, 0.5, 0.8, 1.0, 5), &auto, None, None).unwrap();
    assert_eq!(s1.report.method, "pcg-two-level");
    let s0 = solve(&random_network(3, 0.5, 0.8, 0.0, 5), &auto, None, None).unwrap();
    assert_eq!(s0.report.method, "pcg-block-jacobi");
}

/// On the embedded pack (N = 4000, default scenario) the coarse level cuts the iterations
/// (measured: 116 block-Jacobi, 71 two-level on the state 2 sample); checked here as at
/// least a quarter fewer, with the same moduli to 1e-6 at tol 1e-8. Two threads give the
/// same moduli and iteration count as one.
#[test]
fn two_level_needs_fewer_iterations_on_the_embedded_pack() {
    use cempack::network::NetworkBuilder;
    use cempack::pack::{NeighborList, neighbors::DEFAULT_CAP};
    let s = cempack::scenario::Scenario::default();
    let pack = cempack::assets::default_pack();
    let nl = NeighborList::build(&pack, DEFAULT_CAP).unwrap();
    let mut b = NetworkBuilder::new(&pack, &nl).unwrap();
    let model = s.model.build();
    let (net, _) = b
        .build(s.morphology, &s.materials, model.as_ref(), s.c0)
        .unwrap();
    let o = |p| SolveOptions {
        preconditioner: p,
        ..SolveOptions::default()
    };
    let bj = solve(&net, &o(Preconditioner::BlockJacobi), None, None).unwrap();
    let tl = solve(&net, &o(Preconditioner::TwoLevel), None, None).unwrap();
    let (ib, it) = (bj.report.iterations, tl.report.iterations);
    assert!(4 * it <= 3 * ib, "two-level {it} it. vs block-Jacobi {ib}");
    assert!(rel(tl.iso.bulk, bj.iso.bulk) < 1e-6);
    assert!(rel(tl.iso.shear, bj.iso.shear) < 1e-6);
    let t2 = SolveOptions {
        threads: 2,
        ..o(Preconditioner::TwoLevel)
    };
    let tl2 = solve(&net, &t2, None, None).unwrap();
    assert!(tl2.report.iterations.abs_diff(it) <= 1);
    assert!(rel(tl2.iso.bulk, tl.iso.bulk) < 1e-9);
    assert!(rel(tl2.iso.shear, tl.iso.shear) < 1e-9);
}

/// `cempack solve --precond` chooses the preconditioner, `solver.method` in `--json` names
/// the one used, and an unknown name is a one-line error with exit status 2.
#[test]
fn solve_command_reports_the_preconditioner() {
    let run = |p: &str| {
        std::process::Command::new(env!("CARGO_BIN_EXE_cempack"))
            .args([
                "solve",
                "--json",
                "--no-uncemented",
                "--tol",
                "1e-4",
                "--precond",
                p,
            ])
            .output()
            .unwrap()
    };
    for (p, method) in [
        ("block-jacobi", "pcg-block-jacobi"),
        ("two-level", "pcg-two-level"),
        ("auto", "pcg-two-level"),
    ] {
        let out = run(p);
        assert!(
            out.status.success(),
            "{p}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(v["solver"]["method"], method, "--precond {p}");
    }
    let bad = run("ilu");
    assert_eq!(bad.status.code(), Some(2));
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(
        err.contains("precond") && err.trim().lines().count() == 1,
        "{err}"
    );
}

/// The topology cache: a solve that reuses the topology of a network with other bond
/// stiffnesses (same bonds) gives exactly the result of a solve without reuse; a network
/// with one bond less is detected and gets its own topology (again the uncached result).
#[test]
fn reused_topology_gives_the_uncached_result() {
    use cempack::solver::solve_reusing;
    use cempack::solver::topology::Topology;
    let a = random_network(4, 0.5, 0.8, 1.0, 21);
    let mut b = a.clone();
    for (k, bd) in b.bonds.iter_mut().enumerate() {
        let f = 0.7 + 0.05 * (k % 7) as f64;
        (bd.kn, bd.kt, bd.kr, bd.kp) = (f * bd.kn, f * bd.kt, 0.5 * bd.kr, 0.4 * bd.kp);
    }
    let mut c = b.clone();
    c.bonds.remove(3);
    let o = SolveOptions::default();
    let mut topo = Some(Topology::of(&a));
    assert!(topo.as_ref().unwrap().matches(&b));
    assert!(!topo.as_ref().unwrap().matches(&c));
    for net in [&a, &b, &c] {
        let reused = solve_reusing(net, &o, None, &mut topo, None).unwrap();
        let fresh = solve(net, &o, None, None).unwrap();
        assert_eq!(reused.tensor, fresh.tensor);
        assert_eq!(reused.report.iterations, fresh.report.iterations);
        assert_eq!(reused.grain_of, fresh.grain_of);
        assert!(topo.as_ref().unwrap().matches(net));
    }
}

/// Through the engine: after a solve at the default scenario, a G_c move (same bonds, cached
/// topology) solved cold gives exactly what a fresh engine gives for that scenario.
#[test]
fn engine_topology_cache_matches_a_fresh_engine() {
    use cempack::scenario::{Engine, Fidelity, Scenario};
    let level = Fidelity::OneSample { tol: 1e-6 };
    let base = Scenario::default();
    let mut moved = base.clone();
    moved.materials.cement.shear_pa *= 1.05;
    moved.c0 = 0.8;
    let mut e = Engine::new();
    e.evaluate(&base, level, None).unwrap();
    e.forget_solutions();
    let cached = e.evaluate(&moved, level, None).unwrap();
    let fresh = Engine::new().evaluate(&moved, level, None).unwrap();
    assert_eq!(
        cached.values.elastic_tensor_pa,
        fresh.values.elastic_tensor_pa
    );
    assert_eq!(
        cached.solver.as_ref().map(|s| s.iterations),
        fresh.solver.as_ref().map(|s| s.iterations)
    );
}
