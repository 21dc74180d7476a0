//! The application's engine work for a sequence of slider moves, without a terminal or a
//! worker thread: each move changes α (or switches between states 1 and 4) and evaluates
//! the levels the application would show. `scripts/bench-moves.sh` runs it under
//! callgrind at several commits and reports the instructions per move, which a loaded
//! machine does not change.
//!
//! Usage: `cargo run --release --example worker_moves -- MODE MOVES [THREADS]`, MODE one of
//! `inst` (the instant level), `one` (instant and one-sample), `full` (the three levels),
//! `state` (instant and one-sample, alternating states 1 and 4), `all` (the three levels on
//! all 5 samples of state 4); THREADS `tuned` (the application's choice, the default) or a
//! fixed count (`scripts/bench-threads.sh --worker` compares them).

use cempack::alloc::ProgramAllocator;
use cempack::scenario::{PackSource, Samples, Scenario};
use cempack::tui::worker::compute::{Compute, Level};
use cempack::tui::worker::engine::EngineCompute;

#[global_allocator]
static ALLOC: ProgramAllocator = ProgramAllocator;

fn main() {
    let mut args = std::env::args().skip(1);
    let mode = args.next().unwrap_or_else(|| "inst".into());
    let moves: u64 = match args.next().map(|s| s.parse()) {
        None => 1,
        Some(Ok(n)) => n,
        Some(Err(e)) => {
            eprintln!("error: worker_moves: MOVES: {e}");
            std::process::exit(2);
        }
    };
    let levels: &[Level] = match mode.as_str() {
        "inst" => &[Level::Instant],
        "one" | "state" => &[Level::Instant, Level::OneSample],
        "full" | "all" => &Level::ALL,
        m => {
            eprintln!("error: worker_moves: MODE '{m}' must be inst, one, full, state or all");
            std::process::exit(2);
        }
    };
    let mut engine = EngineCompute::new();
    match args.next().as_deref() {
        None | Some("tuned") => {}
        Some(t) => match t.parse() {
            Ok(n) => engine.set_threads(n),
            Err(e) => {
                eprintln!("error: worker_moves: THREADS '{t}' must be 'tuned' or a count: {e}");
                std::process::exit(2);
            }
        },
    }
    let cancel = Default::default();
    let mut threads = std::collections::BTreeMap::<usize, usize>::new();
    for g in 0..moves {
        let mut s = Scenario::default();
        if mode == "state" {
            s.source = PackSource::State(if g % 2 == 0 { 1 } else { 4 });
        }
        if mode == "all" {
            s.source = PackSource::State(4);
            s.samples = Samples::All;
        }
        if let cempack::network::Morphology::Bridging { alpha, .. } = &mut s.morphology {
            *alpha = 0.2 + 0.002 * g as f64;
        }
        for &l in levels {
            match engine.evaluate(&s, l, &cancel) {
                Ok(out) => {
                    if let Some(r) = &out.report.solver {
                        *threads.entry(r.threads).or_insert(0) += 1;
                    }
                }
                Err(e) => {
                    eprintln!("error: worker_moves: move {g}, level {}: {e}", l.tag());
                    std::process::exit(1);
                }
            }
        }
    }
    // Which counts the solves used (the most of each evaluation's samples), to stderr.
    let used: Vec<String> = threads
        .iter()
        .map(|(t, n)| format!("{t} thread(s) {n}×"))
        .collect();
    eprintln!(
        "worker_moves: evaluations by solver threads: {}",
        used.join(", ")
    );
}
