//! Phase timings of the moduli solver on the default scenario (embedded pack, N = 4000,
//! α 0.2, h0 0.01 d, fit bonds, c0 1), printed as a table of medians with p5–p95 spread.
//!
//! Then slider updates through `scenario::Engine` (cold, plain and Galerkin warm starts).
//! With `-- --memory`: peak heap bytes of `solver::solve` and of a whole engine evaluation
//! against N (500 … 32 000), counted by a global allocator (exact and repeatable).
//!
//! With `-- --precond`: block-Jacobi against the two-level preconditioner ([`precond`]).
//!
//! Run: `cargo bench --bench solver` (add `-- --quick` for fewer repetitions).

use cempack::alloc::ProgramAllocator;
use cempack::network::{BondNetwork, NetworkBuilder};
use cempack::pack::{NeighborList, neighbors::DEFAULT_CAP};
use cempack::scenario::Scenario;
use cempack::solver::parts::Isa;
use cempack::solver::parts::Operator;
use cempack::solver::parts::System;
use cempack::solver::parts::{self, BlockJacobi};
use cempack::solver::{SolveOptions, solve};
use std::alloc::{GlobalAlloc, Layout};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

#[path = "solver_parts/precond.rs"]
mod precond;
#[path = "solver_parts/slider.rs"]
mod slider;
#[path = "../tests/solver/solver_support/mod.rs"]
mod solver_support;

/// Heap bytes in use and their peak (for the memory rows).
struct Counting;
static CURRENT: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

fn grew(by: usize) {
    let now = CURRENT.fetch_add(by, Ordering::Relaxed) + by;
    PEAK.fetch_max(now, Ordering::Relaxed);
}

// SAFETY: every call is forwarded to the program's allocator unchanged; only counters move.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        let p = unsafe { ProgramAllocator.alloc(l) };
        if !p.is_null() {
            grew(l.size());
        }
        p
    }
    unsafe fn alloc_zeroed(&self, l: Layout) -> *mut u8 {
        let p = unsafe { ProgramAllocator.alloc_zeroed(l) };
        if !p.is_null() {
            grew(l.size());
        }
        p
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        unsafe { ProgramAllocator.dealloc(p, l) };
        CURRENT.fetch_sub(l.size(), Ordering::Relaxed);
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, new: usize) -> *mut u8 {
        let q = unsafe { ProgramAllocator.realloc(p, l, new) };
        if !q.is_null() {
            CURRENT.fetch_sub(l.size(), Ordering::Relaxed);
            grew(new);
        }
        q
    }
}

#[global_allocator]
static ALLOC: Counting = Counting;

/// Peak heap bytes above the current level while `f` runs.
fn peak_bytes<T>(f: impl FnOnce() -> T) -> (usize, T) {
    let base = CURRENT.load(Ordering::Relaxed);
    PEAK.store(base, Ordering::Relaxed);
    let out = f();
    (PEAK.load(Ordering::Relaxed) - base, out)
}

fn stats(mut v: Vec<f64>) -> (f64, f64, f64) {
    v.sort_by(f64::total_cmp);
    let q = |p: f64| v[((v.len() - 1) as f64 * p).round() as usize];
    (q(0.5), q(0.05), q(0.95))
}

fn time(reps: usize, mut f: impl FnMut()) -> Vec<f64> {
    (0..reps)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64() * 1e3
        })
        .collect()
}

fn row(name: &str, v: Vec<f64>) {
    let n = v.len();
    let (p50, p5, p95) = stats(v);
    println!("| {name} | {p50:.3} | {p5:.3}–{p95:.3} | {n} |");
}

fn default_network(c0: f64) -> BondNetwork {
    let s = Scenario::default();
    let pack = cempack::assets::default_pack();
    let nl = NeighborList::build(&pack, DEFAULT_CAP).unwrap();
    let mut b = NetworkBuilder::new(&pack, &nl).unwrap();
    let model = s.model.build();
    b.build(s.morphology, &s.materials, model.as_ref(), c0)
        .unwrap()
        .0
}

/// One cold block-Jacobi PCG solve to 1e-8 on `sys` with the given kernel and thread count
/// (the steps of `solver::solve` with `Preconditioner::BlockJacobi`); returns the iterations.
fn pcg(sys: &System, isa: Isa, threads: usize) -> usize {
    let op = Operator::with(sys.n(), &sys.elements, 0.0, isa, threads);
    let pre = BlockJacobi::from_blocks(&op.diagonal_blocks());
    let mut x = vec![[0.0; 36]; sys.n()];
    let o = SolveOptions::default();
    parts::in_team(threads, || {
        parts::pcg(&op, &pre, &sys.rhs, &sys.load_scale, &mut x, &o, None)
            .unwrap()
            .iterations
    })
}

/// The kernel variants timed side by side: every instruction set this CPU has on one
/// thread, and the best one on two.
fn kernel_variants() -> Vec<(Isa, usize)> {
    let mut v: Vec<(Isa, usize)> = Isa::ALL
        .into_iter()
        .filter(|i| i.available())
        .map(|i| (i, 1))
        .collect();
    v.push((Isa::detect(), 2));
    v
}

fn main() {
    if std::env::args().any(|a| a == "--memory") {
        memory_rows();
        return;
    }
    if std::env::args().any(|a| a == "--precond") {
        precond::precond_rows(std::env::args().any(|a| a == "--quick"));
        return;
    }
    if std::env::args().any(|a| a == "--update-loop") {
        update_loop();
        return;
    }
    if std::env::args().any(|a| a == "--update-loop-c0") {
        update_loop_c0();
        return;
    }
    if std::env::args().any(|a| a == "--first-move-loop") {
        first_move_loop();
        return;
    }
    let quick = std::env::args().any(|a| a == "--quick");
    let reps = if quick { 5 } else { 21 };
    let net = default_network(1.0);
    let load = || std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    println!("load average before: {}", load().trim());
    println!("best kernel on this CPU: {}", Isa::detect().name());
    for isa in Isa::ALL.into_iter().filter(|i| !i.available()) {
        println!("{} kernel: not available on this CPU (no row)", isa.name());
    }
    println!("| phase (default scenario, N = 4000) | median ms | p5–p95 ms | runs |");
    println!("|---|---|---|---|");
    row(
        "System::loads (PCG path)",
        time(reps, || {
            std::hint::black_box(System::loads(&net));
        }),
    );
    row(
        "System::assemble (direct path)",
        time(reps, || {
            std::hint::black_box(System::assemble(&net));
        }),
    );
    let sys = System::loads(&net);
    row(
        "operator + diagonal blocks + BlockJacobi",
        time(reps, || {
            let op = Operator::new(sys.n(), &sys.elements, 0.0);
            std::hint::black_box(BlockJacobi::from_blocks(&op.diagonal_blocks()));
        }),
    );
    let x = sys.rhs.clone();
    let mut y = x.clone();
    let mut kx: Vec<(String, Operator)> = Vec::new();
    for (isa, threads) in kernel_variants() {
        kx.push((
            format!("K x ×10, {} kernel, {threads} thread(s)", isa.name()),
            Operator::with(sys.n(), &sys.elements, 0.0, isa, threads),
        ));
    }
    for (name, op) in &kx {
        row(
            name,
            time(reps, || {
                parts::in_team(op.threads(), || {
                    for _ in 0..10 {
                        op.apply(&x, &mut y);
                    }
                })
            }),
        );
    }
    let sgs = parts::Sgs::new(
        &kx[0].1,
        &BlockJacobi::from_blocks(&kx[0].1.diagonal_blocks()),
    );
    for isa in Isa::ALL.into_iter().filter(|i| i.available()) {
        row(
            &format!("SGS application ×10, {} kernel, 1 thread", isa.name()),
            time(reps, || {
                for _ in 0..10 {
                    sgs.apply(isa, &x, &mut y);
                }
            }),
        );
    }
    let pre = BlockJacobi::from_blocks(&kx[0].1.diagonal_blocks());
    row(
        "M⁺ r ×10 (portable)",
        time(reps, || {
            for _ in 0..10 {
                pre.apply(&x, &mut y);
            }
        }),
    );
    // Whole cold solves, interleaved so that load changes hit every variant alike.
    let variants = kernel_variants();
    let mut times = vec![Vec::new(); variants.len()];
    let mut its = vec![0; variants.len()];
    for _ in 0..reps {
        for (k, &(isa, th)) in variants.iter().enumerate() {
            let t = Instant::now();
            its[k] = pcg(&sys, isa, th);
            times[k].push(t.elapsed().as_secs_f64() * 1e3);
        }
    }
    for (k, &(isa, th)) in variants.iter().enumerate() {
        row(
            &format!(
                "block-Jacobi PCG 1e-8 cold ({} it.), {} kernel, {th} thread(s)",
                its[k],
                isa.name()
            ),
            times[k].clone(),
        );
    }
    // Whole cold solves on one thread and on two, interleaved.
    let opts = [1, 2].map(|threads| SolveOptions {
        threads,
        ..SolveOptions::default()
    });
    let first = solve(&net, &opts[0], None, None).unwrap();
    let mut times = [Vec::new(), Vec::new()];
    for _ in 0..reps {
        for (o, t) in opts.iter().zip(times.iter_mut()) {
            let t0 = Instant::now();
            std::hint::black_box(solve(&net, o, None, None).unwrap());
            t.push(t0.elapsed().as_secs_f64() * 1e3);
        }
    }
    let medians = times.clone().map(|t| stats(t).0);
    for (o, t) in opts.iter().zip(times) {
        row(
            &format!(
                "solver::solve, cold, 1e-8 (everything; default {}, {} it.), {} thread(s)",
                first.report.method, first.report.iterations, o.threads
            ),
            t,
        );
    }
    println!(
        "| solver::solve, cold: 2 threads / 1 thread (medians of the interleaved runs) | {:.3} | | {reps} |",
        medians[1] / medians[0]
    );
    slider::slider_updates(reps);
    println!("load average after: {}", load().trim());
}

/// Peak heap bytes against N: the DEM bench packs (500, 1000, 2000), the embedded pack
/// (4000) and 2×2×2 replicas (8000, 16000, 32000); fit bonds, default scenario, cold
/// PCG to 1e-8. "solve" counts `solver::solve` alone on a built network; "evaluate" a whole
/// `Engine` evaluation on a fresh engine (pack load, neighbour list, network, estimates,
/// the solve and the uncemented reference).
fn memory_rows() {
    use cempack::cli::bench::bench_pack_path;
    use cempack::pack::replicate;
    use cempack::scenario::{Engine, Fidelity, PackSource};
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    println!("load average: {}", load.trim());
    println!(
        "| N | bonds | solve peak MB | bytes / grain | evaluate peak MB | bytes / grain | solve ms |"
    );
    println!("|---|---|---|---|---|---|---|");
    let dir = tempfile::tempdir().unwrap();
    let mut packs = Vec::new();
    for n in [500, 1000, 2000] {
        match bench_pack_path(n, 1) {
            Some(p) => packs.push((cempack::pack::load(&p).unwrap(), false)),
            None => println!("| {n} | bench pack missing (assets/bench/README.md) | | | | | |"),
        }
    }
    packs.push((cempack::assets::default_pack(), false));
    let bases: Vec<_> = packs.iter().skip(1).map(|(p, _)| p.clone()).collect();
    for p in bases {
        packs.push((replicate(&p, 2), true));
    }
    packs.sort_by_key(|(p, _)| p.n());
    let s = Scenario::default();
    let model = s.model.build();
    for (k, (pack, _)) in packs.iter().enumerate() {
        let nl = NeighborList::build(pack, DEFAULT_CAP).unwrap();
        let mut b = NetworkBuilder::new(pack, &nl).unwrap();
        let (net, _) = b
            .build(s.morphology, &s.materials, model.as_ref(), s.c0)
            .unwrap();
        let o = SolveOptions::default();
        let (solve_b, sol) = peak_bytes(|| solve(&net, &o, None, None).unwrap());
        let path = dir.path().join(format!("m{k}.cpk"));
        cempack::pack::save(pack, &path).unwrap();
        let sc = Scenario {
            source: PackSource::File(path),
            ..Scenario::default()
        };
        let (eval_b, _) = peak_bytes(|| {
            Engine::new()
                .evaluate(&sc, Fidelity::OneSample { tol: 1e-8 }, None)
                .unwrap()
        });
        let n = pack.n();
        println!(
            "| {n} | {} | {:.2} | {:.0} | {:.2} | {:.0} | {:.0} |",
            net.bonds.len(),
            solve_b as f64 / 1e6,
            solve_b as f64 / n as f64,
            eval_b as f64 / 1e6,
            eval_b as f64 / n as f64,
            sol.report.time_ms
        );
    }
}

/// 200 one-sample (1e-4) updates α 0.20 ↔ 0.21 on one engine, for a profiler
/// (`perf record … -- --update-loop`); prints the median.
fn update_loop() {
    use cempack::network::Morphology;
    use cempack::scenario::{Engine, Fidelity};
    let mut e = Engine::new();
    let level = Fidelity::OneSample { tol: 1e-4 };
    let mut t = Vec::new();
    for k in 0..200 {
        let s = Scenario {
            morphology: Morphology::Bridging {
                alpha: 0.2 + 0.01 * (k % 2) as f64,
                h0_d: 0.01,
            },
            ..Scenario::default()
        };
        let t0 = Instant::now();
        e.evaluate(&s, level, None).unwrap();
        t.push(t0.elapsed().as_secs_f64() * 1e3);
    }
    row("update loop α 0.20 ↔ 0.21, 1e-4", t);
}

/// 200 Engine updates c0 1 ↔ 0.9 at 1e-8 (a stiffness-only move; after the first two the
/// Galerkin start over the last solutions is exact, so this times the fixed cost of an
/// update outside PCG: `perf record … -- --update-loop-c0`); prints the median.
fn update_loop_c0() {
    use cempack::scenario::{Engine, Fidelity};
    let mut e = Engine::new();
    let level = Fidelity::OneSample { tol: 1e-8 };
    let mut t = Vec::new();
    let mut its = 0;
    for k in 0..200 {
        let s = Scenario {
            c0: if k % 2 == 0 { 1.0 } else { 0.9 },
            ..Scenario::default()
        };
        let t0 = Instant::now();
        let r = e.evaluate(&s, level, None).unwrap();
        t.push(t0.elapsed().as_secs_f64() * 1e3);
        if k >= 2 {
            its += r.solver.map_or(0, |s| s.iterations);
        }
    }
    row(
        &format!("update loop c0 1 ↔ 0.9, 1e-8 ({its} PCG it. after the first 2)"),
        t.split_off(2),
    );
}

/// 40 first moves G_c +5 % at 1e-8, each after a cold solve of the default scenario (one
/// earlier solution): `perf record … -- --first-move-loop` profiles the update of a first
/// move, PCG iterations included; prints the median of the timed moves.
fn first_move_loop() {
    use cempack::scenario::{Engine, Fidelity};
    let mut e = Engine::new();
    let level = Fidelity::OneSample { tol: 1e-8 };
    let base = Scenario::default();
    let mut moved = base.clone();
    moved.materials.cement.shear_pa *= 1.05;
    let mut t = Vec::new();
    let mut its = 0;
    for _ in 0..40 {
        e.forget_solutions();
        e.evaluate(&base, level, None).unwrap();
        let t0 = Instant::now();
        let r = e.evaluate(&moved, level, None).unwrap();
        t.push(t0.elapsed().as_secs_f64() * 1e3);
        its = r.solver.map_or(0, |s| s.iterations);
    }
    row(&format!("first move G_c +5 %, 1e-8 ({its} it.)"), t);
}
