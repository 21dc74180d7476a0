//! The two-level preconditioner (block-Jacobi + rigid-body modes of grain aggregates,
//! `solver::coarse`): its pieces against independent references, and the moduli it gives
//! against block-Jacobi's, with floppy modes, pinning and two threads.

use crate::solver_support;

use cempack::solver::parts::Coarse;
use cempack::solver::parts::Operator;
use cempack::solver::parts::{Block, System};
use cempack::solver::{Krylov, Preconditioner, SolveOptions, Translations, solve};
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

/// The matrix-free SGS sweeps are (D + Lᵀ)⁻¹ D (D + L)⁻¹ r of the assembled matrix: the
/// reference below sweeps the assembled blocks (System::assemble, an independent code path
/// from the bond data) with the same block inverses, in double precision. The sweeps store
/// their couplings and inverses in single precision, so they agree to a few units of its
/// round-off (2⁻²⁴ ≈ 6e-8). Also symmetric to double round-off: (S r₁)·r₂ = r₁·(S r₂).
#[test]
fn sgs_sweeps_match_the_assembled_matrix() {
    use cempack::solver::parts::BlockJacobi;
    use cempack::solver::parts::Isa;
    use cempack::solver::parts::Sgs;
    use cempack::solver::parts::apply_block;
    for (c0, keep, seed) in [(1.0, 0.8, 31), (0.0, 0.6, 32)] {
        let net = random_network(3, 0.5, keep, c0, seed);
        let sys = System::assemble(&net);
        let m = sys.matrix();
        let op = Operator::new(sys.n(), &sys.elements, 0.0);
        let pre = BlockJacobi::from_blocks(&op.diagonal_blocks());
        let s = Sgs::new(&op, &pre);
        let r = random_vectors(sys.n(), seed);
        let n = sys.n();
        // Reference sweeps on the assembled blocks.
        let mut w = vec![[0.0; 36]; n];
        for g in 0..n {
            let mut t = r[g];
            for k in m.row_ptr[g]..m.row_ptr[g + 1] {
                let h = m.col[k] as usize;
                if h < g {
                    let a = apply_block(&m.val[k], &w[h]);
                    for e in 0..36 {
                        t[e] -= a[e];
                    }
                }
            }
            w[g] = apply_block(&pre.inv[g], &t);
        }
        for g in (0..n).rev() {
            let mut t = [0.0; 36];
            for k in m.row_ptr[g]..m.row_ptr[g + 1] {
                let h = m.col[k] as usize;
                if h > g {
                    let a = apply_block(&m.val[k], &w[h]);
                    for e in 0..36 {
                        t[e] += a[e];
                    }
                }
            }
            let c = apply_block(&pre.inv[g], &t);
            for e in 0..36 {
                w[g][e] -= c[e];
            }
        }
        for isa in [Isa::Portable, Isa::detect()] {
            let mut z = vec![[0.0; 36]; n];
            s.apply(isa, &r, &mut z);
            let diff: Vec<Block> = z
                .iter()
                .zip(&w)
                .map(|(a, b)| std::array::from_fn(|k| a[k] - b[k]))
                .collect();
            let e = (dot(&diff, &diff) / dot(&w, &w)).sqrt();
            assert!(
                e < 1e-6,
                "c0 {c0}, {}: relative difference {e:e}",
                isa.name()
            );
        }
        let r2 = random_vectors(n, seed + 100);
        let (mut z1, mut z2) = (vec![[0.0; 36]; n], vec![[0.0; 36]; n]);
        s.apply(Isa::detect(), &r, &mut z1);
        s.apply(Isa::detect(), &r2, &mut z2);
        let (a, b) = (dot(&z1, &r2), dot(&r, &z2));
        assert!(rel(a, b) < 1e-10, "c0 {c0}: SGS not symmetric, {a} vs {b}");
    }
}

/// The deflation's P₀ᵀ K y, formed from the bonds that cross an aggregate boundary only, is
/// the restriction of the full matrix-free product K y (every bond), also with a diagonal
/// shift in K; were a crossing bond missed or a rigid mode wrong, the two would differ.
#[test]
fn deflation_coarse_product_is_the_restricted_operator() {
    use cempack::solver::parts::Deflation;
    for (c0, boxes, shift) in [(1.0, 2, 0.0), (0.3, 3, 0.0), (1.0, 3, 1e-3)] {
        let net = random_network(4, 0.5, 0.8, c0, 41);
        let sys = System::loads(&net);
        let mut op = Operator::new(sys.n(), &sys.elements, 0.0);
        op.shift = shift;
        let c = Coarse::new(&op, sys.volume.cbrt(), Some(boxes)).unwrap();
        let d = Deflation::new(&op, c.clone());
        assert!(d.crossing_bonds() > 0 && d.crossing_bonds() < op.bonds.len());
        let y = random_vectors(sys.n(), 5);
        let mut ky = vec![[0.0; 36]; sys.n()];
        op.apply(&y, &mut ky);
        let want = c.restrict(&ky);
        let got = d.coarse_of_k(&y);
        let diff: Vec<Block> = got
            .iter()
            .zip(&want)
            .map(|(a, b)| std::array::from_fn(|k| a[k] - b[k]))
            .collect();
        let e = (dot(&diff, &diff) / dot(&want, &want)).sqrt();
        assert!(
            e < 1e-12,
            "c0 {c0}, {boxes}³, shift {shift}: relative error {e:e}"
        );
    }
}

/// A two-grain cell of side 2 (tiny: every grain is also bonded to its own periodic images
/// along y and z, and the pair is bonded twice, once across the cell): the couplings a
/// self-bond leaves out of the sweeps, and the rotations that deform it inside its aggregate,
/// must not change the result. Every preconditioner gives the direct solver's tensor.
#[test]
fn tiny_cell_with_self_bonds_gives_the_direct_tensor() {
    use cempack::solver::Method;
    let k = |f: f64| (0.3 * f, 0.2 * f, 0.01 * f, 0.02 * f);
    let bonds = vec![
        bond(0, 1, [1.0, 0.2, 0.1], k(1.0)),
        bond(1, 0, [1.0, -0.2, -0.1], k(0.6)),
        bond(0, 0, [0.0, 2.0, 0.0], k(0.8)),
        bond(0, 0, [0.0, 0.0, 2.0], k(1.3)),
        bond(1, 1, [0.0, 2.0, 0.0], k(0.7)),
        bond(1, 1, [0.0, 0.0, 2.0], k(1.1)),
        bond(0, 1, [1.0, 0.2 - 2.0, 0.1], k(0.9)),
    ];
    let net = network(2, 2.0, bonds);
    let direct = solve(
        &net,
        &SolveOptions {
            method: Method::Direct,
            ..with(Preconditioner::Auto)
        },
        None,
        None,
    )
    .unwrap();
    let scale = direct
        .tensor
        .iter()
        .flatten()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    // The fluctuations matter here: the tensor is well below the affine (Voigt) one.
    let affine = affine_tensor(&net);
    let gap = (0..6)
        .map(|i| affine[i][i] - direct.tensor[i][i])
        .fold(0.0, f64::max);
    assert!(gap > 1e-2 * scale, "affine gap {gap} of {scale}");
    for p in Preconditioner::ALL {
        let o = SolveOptions {
            coarse_boxes: 2,
            ..with(p)
        };
        let sol = solve(&net, &o, None, None).unwrap();
        assert!(
            sol.report.converged && sol.report.iterations > 0,
            "{}",
            p.name()
        );
        for (a, b) in sol
            .tensor
            .iter()
            .flatten()
            .zip(direct.tensor.iter().flatten())
        {
            assert!((a - b).abs() <= 1e-8 * scale, "{}: {a} vs {b}", p.name());
        }
    }
}

/// A caller-supplied K x0 (the `kx0` argument, e.g. from the warm start) replaces the first
/// product: with the true K x0 the solve is the same bit for bit (same product, same
/// order), with a wrong one it is not (the argument is used), for both PCG loops.
#[test]
fn supplied_initial_product_replaces_the_first_one() {
    use cempack::solver::parts::Deflation;
    use cempack::solver::parts::Sgs;
    use cempack::solver::parts::{self, BlockJacobi};
    let net = random_network(4, 0.5, 0.8, 1.0, 51);
    let sys = System::loads(&net);
    let op = Operator::new(sys.n(), &sys.elements, 0.0);
    let pre = BlockJacobi::from_blocks(&op.diagonal_blocks());
    let s = Sgs::new(&op, &pre);
    let d = Deflation::new(&op, Coarse::new(&op, sys.volume.cbrt(), Some(2)).unwrap());
    let x0 = random_vectors(sys.n(), 52);
    let mut kx0 = vec![[0.0; 36]; sys.n()];
    op.apply(&x0, &mut kx0);
    let wrong = vec![[0.0; 36]; sys.n()];
    let o = with(Preconditioner::Auto);
    let (b, ls) = (&sys.rhs, &sys.load_scale);
    let run = |k: Option<&[Block]>, deflated: bool| {
        let mut x = x0.clone();
        let out = if deflated {
            parts::pcg_sgs(&op, &s, Some(&d), b, ls, &mut x, k, &o, None)
        } else {
            parts::pcg_with(&op, &pre, None, b, ls, &mut x, k, &o, None)
        };
        (x, out.unwrap().iterations)
    };
    for deflated in [false, true] {
        let (x_none, it_none) = run(None, deflated);
        let (x_some, it_some) = run(Some(&kx0), deflated);
        assert_eq!(it_none, it_some);
        assert_eq!(x_none, x_some, "deflated {deflated}");
        let (x_wrong, _) = run(Some(&wrong), deflated);
        assert_ne!(x_none, x_wrong, "deflated {deflated}: kx0 ignored");
    }
}

/// Two-level, SGS, deflated SGS and block-Jacobi PCG give the same moduli (1e-10 residual:
/// agreement to 1e-8) on disordered networks with and without angular stiffness (c0 = 0:
/// spinning 2-bond grains, floppy modes), with the translations projected or pinned; the
/// report names the preconditioner used; block CG (automatic with SGS alone, or forced)
/// gives the same moduli too.
#[test]
fn two_level_and_block_jacobi_give_the_same_moduli() {
    for (seed, c0, keep) in [(1, 1.0, 0.8), (2, 0.0, 0.8), (3, 0.0, 0.6)] {
        let net = random_network(4, 0.5, keep, c0, seed);
        let bj = solve(&net, &with(Preconditioner::BlockJacobi), None, None).unwrap();
        assert_eq!(bj.report.method, "pcg-block-jacobi");
        let cases = [
            (
                Preconditioner::TwoLevel,
                Translations::Project,
                "pcg-two-level",
            ),
            (Preconditioner::TwoLevel, Translations::Pin, "pcg-two-level"),
            // SGS alone runs block CG by default, with projected translations.
            (Preconditioner::Sgs, Translations::Project, "block-pcg-sgs"),
            (Preconditioner::Sgs, Translations::Pin, "pcg-sgs"),
            (
                Preconditioner::DeflatedSgs,
                Translations::Project,
                "pcg-deflated-sgs",
            ),
            // The deflation needs the projected translations: SGS alone when pinned.
            (Preconditioner::DeflatedSgs, Translations::Pin, "pcg-sgs"),
        ];
        let forced = [
            (Krylov::Columns, Translations::Project, "pcg-sgs"),
            (Krylov::Columns, Translations::Pin, "pcg-sgs"),
            (
                Krylov::Block,
                Translations::Project,
                "block-pcg-deflated-sgs",
            ),
            (Krylov::Block, Translations::Pin, "block-pcg-sgs"),
        ];
        let cases = cases
            .into_iter()
            .map(|(p, how, m)| (p, Krylov::Auto, how, m));
        let forced = forced.into_iter().map(|(k, how, m)| {
            let p = match k {
                Krylov::Columns => Preconditioner::Sgs,
                _ => Preconditioner::DeflatedSgs,
            };
            (p, k, how, m)
        });
        for (p, krylov, how, method) in cases.chain(forced) {
            let o = SolveOptions {
                translations: how,
                krylov,
                ..with(p)
            };
            let tl = solve(&net, &o, None, None).unwrap();
            assert_eq!(tl.report.method, method);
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

/// The automatic choice: deflated SGS when the bonds carry angular stiffness, SGS alone when
/// they carry none (c0 = 0), as measured in benches/solver.rs `-- --precond`; with SGS alone
/// the 6 strains run block CG.
#[test]
fn auto_deflates_only_with_angular_stiffness() {
    let auto = SolveOptions::default();
    assert_eq!(auto.preconditioner, Preconditioner::Auto);
    let s1 = solve(&random_network(3, 0.5, 0.8, 1.0, 5), &auto, None, None).unwrap();
    assert_eq!(s1.report.method, "pcg-deflated-sgs");
    let s0 = solve(&random_network(3, 0.5, 0.8, 0.0, 5), &auto, None, None).unwrap();
    assert_eq!(s0.report.method, "block-pcg-sgs");
}

/// Every preconditioner's name parses back to it (the CLI uses the same list).
#[test]
fn preconditioner_names_round_trip() {
    for p in Preconditioner::ALL {
        assert_eq!(Preconditioner::from_name(p.name()), Some(p));
    }
    assert_eq!(Preconditioner::from_name("ilu"), None);
}

/// On the embedded pack (N = 4000, default scenario) each step cuts the iterations
/// (measured: block-Jacobi 113, two-level 72, SGS 48, deflated SGS 30); checked here as at
/// least a quarter fewer at each step (block-Jacobi → two-level, block-Jacobi → SGS →
/// deflated SGS), with the same moduli to 1e-6 at tol 1e-8. Two threads give the same
/// moduli and iteration count as one.
/// Long (several seconds of solves or DEM steps), not in the default run:
/// `cargo test --test solver solver_two_level::two_level_needs_fewer_iterations_on_the_embedded_pack -- --ignored`.
#[test]
#[ignore]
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
    let sgs = solve(&net, &o(Preconditioner::Sgs), None, None).unwrap();
    let ds = solve(&net, &o(Preconditioner::DeflatedSgs), None, None).unwrap();
    let (is, id) = (sgs.report.iterations, ds.report.iterations);
    assert!(4 * is <= 3 * ib, "SGS {is} it. vs block-Jacobi {ib}");
    assert!(4 * id <= 3 * is, "deflated SGS {id} it. vs SGS {is}");
    for x in [&sgs, &ds] {
        assert!(rel(x.iso.bulk, bj.iso.bulk) < 1e-6, "{}", x.report.method);
        assert!(rel(x.iso.shear, bj.iso.shear) < 1e-6, "{}", x.report.method);
    }
    let d2 = SolveOptions {
        threads: 2,
        ..o(Preconditioner::DeflatedSgs)
    };
    let ds2 = solve(&net, &d2, None, None).unwrap();
    assert!(ds2.report.iterations.abs_diff(id) <= 1);
    assert!(rel(ds2.iso.bulk, ds.iso.bulk) < 1e-9);
    assert!(rel(ds2.iso.shear, ds.iso.shear) < 1e-9);
}

/// `cempack solve --precond` chooses the preconditioner, `solver.method` in `--json` names
/// the one used, and an unknown name is a one-line error with exit status 2.
#[test]
fn solve_command_reports_the_preconditioner() {
    for (p, method) in [
        ("block-jacobi", "pcg-block-jacobi"),
        ("two-level", "pcg-two-level"),
        ("sgs", "block-pcg-sgs"),
        ("deflated-sgs", "pcg-deflated-sgs"),
        ("auto", "pcg-deflated-sgs"),
    ] {
        assert_eq!(
            solve_method(&["--precond", p]).unwrap(),
            method,
            "--precond {p}"
        );
    }
    let (code, err) = solve_method(&["--precond", "ilu"]).unwrap_err();
    assert_eq!(code, Some(2));
    assert!(
        err.contains("precond") && err.trim().lines().count() == 1,
        "{err}"
    );
    for p in Preconditioner::ALL {
        assert!(
            err.contains(p.name()),
            "the error lists {}: {err}",
            p.name()
        );
    }
}

/// The topology cache: a solve that reuses the topology of a network with other bond
/// stiffnesses (same bonds) gives exactly the result of a solve without reuse; a network
/// with one bond less is detected and gets its own topology (again the uncached result).
#[test]
fn reused_topology_gives_the_uncached_result() {
    use cempack::solver::Topology;
    use cempack::solver::solve_reusing;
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
/// Long (several seconds of solves or DEM steps), not in the default run:
/// `cargo test --test solver solver_two_level::engine_topology_cache_matches_a_fresh_engine -- --ignored`.
#[test]
#[ignore]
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
