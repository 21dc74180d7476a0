//! `cargo bench --bench solver -- --precond`: the preconditioners side by side.

use super::{default_network, row, stats, time};
use cempack::network::NetworkBuilder;
use cempack::pack::{NeighborList, neighbors::DEFAULT_CAP};
use cempack::scenario::Scenario;
use cempack::solver::parts::BlockJacobi;
use cempack::solver::parts::Deflation;
use cempack::solver::parts::Operator;
use cempack::solver::parts::Sgs;
use cempack::solver::parts::System;
use cempack::solver::{SolveOptions, solve};
use std::time::Instant;

/// Block-Jacobi against SGS, deflated SGS and the additive two-level preconditioner (several
/// aggregate grids), cold
/// `solver::solve` to 1e-8 (set-up included), interleaved in every repetition, on the default
/// network (c0 = 1), the same with c0 = 0, and the near-isostatic c0 = 0 network of
/// tests/solver/hard_cases_packs.rs (z* < 4.5). `-- --precond`.
pub fn precond_rows(quick: bool) {
    use cempack::solver::Preconditioner;
    let reps = if quick { 3 } else { 7 };
    let load = || std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    println!("load average before: {}", load().trim());
    let sparse = {
        let s = Scenario::default();
        let pack = cempack::assets::default_pack();
        let nl = NeighborList::build(&pack, DEFAULT_CAP).unwrap();
        let mut b = NetworkBuilder::new(&pack, &nl).unwrap();
        let model = cempack::bond::BondModelKind::Fit.build();
        let net = b
            .build(
                cempack::network::Morphology::Bridging {
                    alpha: 0.2,
                    h0_d: 0.0,
                },
                &s.materials,
                model.as_ref(),
                0.0,
            )
            .unwrap()
            .0;
        super::solver_support::thinned_below(&net, 4.5)
    };
    let nets = [
        ("default, c0 1", default_network(1.0)),
        ("default, c0 0", default_network(0.0)),
        ("near-isostatic, c0 0", sparse),
    ];
    let mut variants: Vec<(String, SolveOptions)> = vec![(
        "block-Jacobi".into(),
        SolveOptions {
            preconditioner: Preconditioner::BlockJacobi,
            ..SolveOptions::default()
        },
    )];
    variants.push(("auto (the default)".into(), SolveOptions::default()));
    variants.push((
        "SGS".into(),
        SolveOptions {
            preconditioner: Preconditioner::Sgs,
            ..SolveOptions::default()
        },
    ));
    for m in [0, 3, 5] {
        variants.push((
            if m == 0 {
                "deflated SGS, default grid".into()
            } else {
                format!("deflated SGS, {m}³ aggregates")
            },
            SolveOptions {
                preconditioner: Preconditioner::DeflatedSgs,
                coarse_boxes: m,
                ..SolveOptions::default()
            },
        ));
    }
    for m in [0, 3, 4, 5] {
        variants.push((
            if m == 0 {
                "two-level, default grid".into()
            } else {
                format!("two-level, {m}³ aggregates")
            },
            SolveOptions {
                preconditioner: Preconditioner::TwoLevel,
                coarse_boxes: m,
                ..SolveOptions::default()
            },
        ));
    }
    {
        let sys = System::loads(&nets[0].1);
        let op = Operator::new(sys.n(), &sys.elements, 0.0);
        let cell = sys.volume.cbrt();
        for m in [3, 4, 5] {
            row(
                &format!("Coarse::new, {m}³ aggregates"),
                time(reps * 3, || {
                    std::hint::black_box(cempack::solver::parts::Coarse::new(&op, cell, Some(m)));
                }),
            );
            let c = cempack::solver::parts::Coarse::new(&op, cell, Some(m)).unwrap();
            let mut z = sys.rhs.clone();
            row(
                &format!("restrict + solve + prolong ×10, {m}³"),
                time(reps * 3, || {
                    for _ in 0..10 {
                        let mut y = c.restrict(&sys.rhs);
                        c.solve(&mut y);
                        c.prolong_add(&y, &mut z);
                    }
                }),
            );
            row(
                &format!("coarse solve only ×10, {m}³"),
                time(reps * 3, || {
                    let mut y = c.restrict(&sys.rhs);
                    for _ in 0..10 {
                        c.solve(&mut y);
                    }
                }),
            );
        }
        let mut y = sys.rhs.clone();
        row(
            "K x ×10",
            time(reps * 3, || {
                for _ in 0..10 {
                    op.apply(&sys.rhs, &mut y);
                }
            }),
        );
        let pre = BlockJacobi::from_blocks(&op.diagonal_blocks());
        row(
            "Sgs::new",
            time(reps * 3, || {
                std::hint::black_box(Sgs::new(&op, &pre));
            }),
        );
        let sgs = Sgs::new(&op, &pre);
        row(
            "SGS sweeps ×10 (forward + backward)",
            time(reps * 3, || {
                for _ in 0..10 {
                    sgs.apply(op.isa, &sys.rhs, &mut y);
                }
            }),
        );
        let c = cempack::solver::parts::Coarse::new(&op, cell, None).unwrap();
        row(
            "Deflation::new (default grid, Coarse given)",
            time(reps * 3, || {
                std::hint::black_box(Deflation::new(&op, c.clone()));
            }),
        );
    }
    println!("| network | preconditioner | iterations | median ms | p5–p95 ms | runs | K | G |");
    println!("|---|---|---|---|---|---|---|---|");
    for (name, net) in &nets {
        let mut times = vec![Vec::new(); variants.len()];
        let mut out = vec![None; variants.len()];
        for _ in 0..reps {
            for (k, (_, o)) in variants.iter().enumerate() {
                let t = Instant::now();
                let sol = solve(net, o, None, None).unwrap();
                times[k].push(t.elapsed().as_secs_f64() * 1e3);
                out[k] = Some((sol.report.iterations, sol.iso.bulk, sol.iso.shear));
            }
        }
        for (k, (label, _)) in variants.iter().enumerate() {
            let (it, kb, g) = out[k].unwrap();
            let (p50, p5, p95) = stats(times[k].clone());
            println!(
                "| {name} | {label} | {it} | {p50:.1} | {p5:.1}–{p95:.1} | {} | {kb:.6e} | {g:.6e} |",
                times[k].len()
            );
        }
    }
    println!("load average after: {}", load().trim());
}
