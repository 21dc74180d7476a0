//! Benchmark of the application without a terminal, against its response-time targets,
//! printing a table:
//!
//! - key press → redraw: keymap + `update` + `view` into an 80×24 TestBackend (≤ 16 ms);
//! - instant level after a slider move: submit → the worker's instant result (≤ 20 ms);
//! - one-sample update after a slider move: submit → the one-sample result (p50 ≤ 40 ms,
//!   N = 4000), with fit, table (≤ 1.3 × fit) and slab bonds (the one-sample level on the
//!   slab's table, ≤ 1.3 × fit; the slab at the full level, ≤ 3 s);
//! - sensitivity column complete after a slider move: levels, curve, then every slider's
//!   two points (≤ 1.5 s);
//! - a state switch between two shipped states → one-sample level (≤ 150 ms);
//! - all 5 samples of a state → full level after a slider move (≤ 600 ms);
//! - a near-isostatic network without angular stiffness (state 6, h0 0, c0 0, ≤ 500 ms);
//! - idle CPU of the real binary under tmux, from /proc (< 1 %).
//!
//! Run: `cargo bench --bench tui` (add `-- --quick` for fewer repetitions).

use cempack::bond::BondModelKind;
use cempack::scenario::{PackSource, Samples, Scenario};
use cempack::tui::state::app::App;
use cempack::tui::state::controls::Control;
use cempack::tui::state::keymap::{Context, action_for};
use cempack::tui::update::{Effect, resubmit, update};
use cempack::tui::view;
use cempack::tui::worker::compute::{Compute, Level};
use cempack::tui::worker::engine::EngineCompute;
use cempack::tui::worker::{Job, Msg, Reply, Worker};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use std::sync::mpsc;
use std::time::{Duration, Instant};

fn stats(mut v: Vec<f64>) -> (f64, f64, f64) {
    v.sort_by(f64::total_cmp);
    let q = |p: f64| v[((v.len() - 1) as f64 * p).round() as usize];
    (q(0.5), q(0.05), q(0.95))
}

fn row(name: &str, v: Vec<f64>, target: &str) {
    let n = v.len();
    let (p50, p5, p95) = stats(v);
    println!("| {name} | {p50:.3} ms | {p5:.3}–{p95:.3} ms | {n} | {target} |");
}

fn key_to_redraw(reps: usize) -> Vec<f64> {
    let mut app = App::new(Scenario::default(), vec![], "presets".into());
    let _ = resubmit(&mut app);
    app.view.selected = app
        .controls()
        .iter()
        .position(|c| *c == Control::Alpha)
        .unwrap();
    let mut term = Terminal::new(TestBackend::new(80, 24)).unwrap();
    let mut out = Vec::with_capacity(reps);
    for i in 0..reps {
        let code = if i % 2 == 0 {
            KeyCode::Right
        } else {
            KeyCode::Left
        };
        let t = Instant::now();
        let a = action_for(Context::Main, &KeyEvent::new(code, KeyModifiers::NONE)).unwrap();
        let effects = update(&mut app, a);
        term.draw(|f| view(&app, f)).unwrap();
        out.push(t.elapsed().as_secs_f64() * 1e3);
        assert!(effects.iter().any(|e| matches!(e, Effect::Solve(_))));
    }
    out
}

/// Submit `reps` jobs made by `make(generation)` to a worker running the real engine, each
/// asking for `levels`; the time from each submission to each level's result.
fn levels_of(
    reps: usize,
    make: impl Fn(u64) -> Scenario,
    levels: &[Level],
) -> Result<Vec<(Level, Vec<f64>)>, String> {
    // Probe first: an engine that cannot evaluate has nothing to time.
    let mut probe = EngineCompute::new();
    probe
        .evaluate(&make(1), Level::Instant, &Default::default())
        .map_err(|e| e.to_string())?;
    let (tx, rx) = mpsc::channel::<Msg>();
    let w = Worker::start(Box::new(EngineCompute::new()), tx, |m| m);
    let mut out: Vec<(Level, Vec<f64>)> = levels.iter().map(|&l| (l, vec![])).collect();
    for g in 1..=reps as u64 {
        let t = Instant::now();
        w.submit(Job {
            generation: g,
            scenario: make(g),
            levels: levels.to_vec(),
            curve: vec![],
            sensitivity: vec![],
            // The forces picture is not shown: no force request.
            forces: None,
        });
        loop {
            let m = rx
                .recv_timeout(Duration::from_secs(120))
                .map_err(|e| e.to_string())?;
            match m.reply {
                Reply::Level(l, _) => {
                    if let Some((_, v)) = out.iter_mut().find(|(k, _)| *k == l) {
                        v.push(t.elapsed().as_secs_f64() * 1e3);
                    }
                }
                Reply::Failed(l, e) => return Err(format!("{}: {e}", l.tag())),
                Reply::Done => break,
                _ => {}
            }
        }
    }
    Ok(out)
}

/// The application's own path after a slider move: `update` on a fine α step builds the
/// job (levels, the curve points it lacks, the sensitivity points), the worker runs it on
/// the real engine and every reply goes back through `update`; the time from the
/// submission until every slider's sensitivity is solved. The first job (which also solves
/// the whole curve) is left out.
fn sensitivity_after_stop(reps: usize) -> Result<Vec<f64>, String> {
    use cempack::tui::state::action::{Action, Step};
    let mut app = App::new(Scenario::default(), vec![], "presets".into());
    app.view.selected = app
        .controls()
        .iter()
        .position(|c| *c == Control::Alpha)
        .unwrap();
    let (tx, rx) = mpsc::channel::<Msg>();
    let w = Worker::start(Box::new(EngineCompute::new()), tx, |m| m);
    let mut effects = vec![resubmit(&mut app)];
    let mut out = Vec::new();
    for rep in 0..=reps {
        let t = Instant::now();
        for e in effects.drain(..) {
            if let Effect::Solve(job) = e {
                w.submit(*job);
            }
        }
        let complete = |app: &App| {
            app.results.sensitivity.as_ref().is_some_and(|s| {
                let (done, n) = s.progress();
                done == n
            })
        };
        let mut took = None;
        loop {
            let m = rx
                .recv_timeout(Duration::from_secs(120))
                .map_err(|e| e.to_string())?;
            let done = m.generation == app.results.generation && matches!(m.reply, Reply::Done);
            update(&mut app, Action::Worker(m));
            if took.is_none() && complete(&app) {
                took = Some(t.elapsed().as_secs_f64() * 1e3);
            }
            if done {
                break;
            }
        }
        let took = took.ok_or("the sensitivities did not complete")?;
        if rep > 0 {
            out.push(took);
        }
        // Always up: no job repeats an earlier scenario.
        effects = update(&mut app, Action::Adjust(Step::Fine(1)));
    }
    Ok(out)
}

/// The scenario of a slider moving α up one small step per job: warm starts from the
/// previous solve help, but no job repeats an earlier scenario (which the engine would
/// answer from what it kept).
fn alpha_move(base: Scenario, g: u64) -> Scenario {
    let mut s = base;
    if let cempack::network::Morphology::Bridging { alpha, .. } = &mut s.morphology {
        *alpha = 0.2 + 0.002 * g as f64;
    }
    s
}

/// Print one row per level of `measured`, or a "not available" row per level.
fn rows_of(measured: Result<Vec<(Level, Vec<f64>)>, String>, names: &[(Level, &str, &str)]) {
    match measured {
        Ok(v) => {
            for (l, times) in v {
                if let Some((_, name, target)) = names.iter().find(|(k, _, _)| *k == l) {
                    row(name, times, target);
                }
            }
        }
        Err(e) => {
            for (_, name, target) in names {
                println!("| {name} | not available: {e} | | | {target} |");
            }
        }
    }
}

/// CPU seconds used by the real binary sitting idle in tmux for `secs` seconds.
fn idle_cpu(secs: u64) -> Result<(f64, f64), String> {
    let bin = env!("CARGO_BIN_EXE_cempack");
    let sock = format!("cempack-bench-{}", std::process::id());
    // A returning user (the first-start overlay seen) on the default scenario (`--fresh`),
    // in a state folder of its own: the user's saved session does not decide what is idle.
    let state = tempfile::tempdir().map_err(|e| e.to_string())?;
    cempack::tui::io::welcome::remember(&state.path().join("cempack/welcomed"))
        .map_err(|e| e.to_string())?;
    let cmd = format!(
        "exec env XDG_STATE_HOME='{}' '{bin}' --fresh",
        state.path().display()
    );
    let tmux = |args: &[&str]| {
        std::process::Command::new("tmux")
            .args(["-L", &sock])
            .args(args)
            .output()
            .map_err(|e| e.to_string())
    };
    tmux(&[
        "-f",
        "/dev/null",
        "new-session",
        "-d",
        "-x",
        "80",
        "-y",
        "24",
        &cmd,
    ])?;
    let pid = (|| {
        let t = Instant::now();
        // Idle means: every level final and the whole curve solved (nothing refining): the
        // picture's title counts the solved points as "9/9".
        while t.elapsed() < Duration::from_secs(300) {
            let screen =
                String::from_utf8_lossy(&tmux(&["capture-pane", "-p"])?.stdout).into_owned();
            if screen.contains(" final") && screen.contains("9/9") {
                let out = tmux(&["list-panes", "-F", "#{pane_pid}"])?;
                return Ok(String::from_utf8_lossy(&out.stdout).trim().to_string());
            }
            std::thread::sleep(Duration::from_millis(100));
        }
        Err("the app did not become idle within 300 s".to_string())
    })();
    let result = pid.and_then(|pid| {
        let cpu = || -> Result<f64, String> {
            let s =
                std::fs::read_to_string(format!("/proc/{pid}/stat")).map_err(|e| e.to_string())?;
            let f: Vec<&str> = s
                .rsplit_once(')')
                .ok_or("stat")?
                .1
                .split_whitespace()
                .collect();
            let ticks: f64 = f[11].parse::<f64>().unwrap() + f[12].parse::<f64>().unwrap();
            Ok(ticks / 100.0) // USER_HZ = 100 on Linux
        };
        let c0 = cpu()?;
        std::thread::sleep(Duration::from_secs(secs));
        let c1 = cpu()?;
        Ok((c1 - c0, secs as f64))
    });
    let _ = tmux(&["kill-server"]);
    result
}

// The binary's allocator, so the latencies are the application's.
#[global_allocator]
static ALLOC: cempack::alloc::ProgramAllocator = cempack::alloc::ProgramAllocator;

/// The default scenario's rows: the instant and one-sample levels after a slider move, the
/// sensitivity column, a state switch and all 5 samples of a state.
fn default_rows(quick: bool, n: usize) {
    let (one, inst) = (Level::OneSample, Level::Instant);
    rows_of(
        levels_of(n, |g| alpha_move(Scenario::default(), g), &[inst, one]),
        &[
            (inst, "instant level after a slider move", "≤ 20 ms"),
            (one, "one-sample update after a slider move", "p50 ≤ 40 ms"),
        ],
    );
    match sensitivity_after_stop(if quick { 3 } else { 20 }) {
        Ok(v) => row(
            "sensitivity column complete after a slider move (levels, then 5 sliders × 2 points)",
            v,
            "≤ 1.5 s",
        ),
        Err(e) => println!("| sensitivity column | not available: {e} | | | ≤ 1.5 s |"),
    }
    // A state switch between two shipped states (packs cached after the first visit).
    let state = |g: u64| {
        let s = Scenario {
            source: PackSource::State(if g.is_multiple_of(2) { 1 } else { 4 }),
            ..Scenario::default()
        };
        alpha_move(s, g)
    };
    rows_of(
        levels_of(n, state, &[one]),
        &[(one, "state switch (1 ↔ 4) → one-sample level", "≤ 150 ms")],
    );
    let all = Scenario {
        source: PackSource::State(4),
        samples: Samples::All,
        ..Scenario::default()
    };
    rows_of(
        levels_of(n, |g| alpha_move(all.clone(), g), &Level::ALL),
        &[(
            Level::Full,
            "all 5 samples of state 4 → full level after a slider move",
            "≤ 600 ms",
        )],
    );
}

/// The bond models' rows (fit, table, slab) and the near-isostatic network's.
fn model_rows(n: usize) {
    let (one, inst, full) = (Level::OneSample, Level::Instant, Level::Full);
    for (model, name, target) in [
        (
            BondModelKind::Fit,
            "fit bonds: one-sample update",
            "reference",
        ),
        (
            BondModelKind::Table,
            "table bonds: one-sample update",
            "≤ 1.3 × fit",
        ),
    ] {
        let base = Scenario {
            model,
            ..Scenario::default()
        };
        rows_of(
            levels_of(n, |g| alpha_move(base.clone(), g), &[one]),
            &[(one, name, target)],
        );
    }
    let slab = Scenario {
        model: BondModelKind::Slab,
        ..Scenario::default()
    };
    rows_of(
        levels_of(
            n.min(5),
            |g| alpha_move(slab.clone(), g),
            &[inst, one, full],
        ),
        &[
            (
                one,
                "slab bonds: one-sample level (table bonds)",
                "≤ 1.3 × fit",
            ),
            (full, "slab bonds: one sample's result at 1e-8", "≤ 3 s"),
        ],
    );
    // Near-isostatic network without angular stiffness: state 6, h0 = 0, c0 = 0.
    let mut iso = Scenario {
        source: PackSource::State(6),
        c0: 0.0,
        ..Scenario::default()
    };
    if let cempack::network::Morphology::Bridging { h0_d, .. } = &mut iso.morphology {
        *h0_d = 0.0;
    }
    let iso = |g: u64| alpha_move(iso.clone(), g);
    rows_of(
        levels_of(n.min(10), iso, &[one, full]),
        &[
            (one, "state 6, h0 0, c0 0: one-sample level", "—"),
            (full, "state 6, h0 0, c0 0: result at 1e-8", "≤ 500 ms"),
        ],
    );
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let reps = if quick { 50 } else { 500 };
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    let load: Vec<&str> = load.split_whitespace().take(3).collect();
    println!(
        "cempack TUI benchmark (2 cores shared with other jobs, load average {}): medians, 5–95 % spread\n",
        load.join(" ")
    );
    println!("| measure | p50 | p5–p95 | n | target |");
    println!("|---|---|---|---|---|");
    row(
        "key press → redraw (update + view, 80×24)",
        key_to_redraw(reps),
        "≤ 16 ms",
    );
    let n = if quick { 5 } else { 30 };
    default_rows(quick, n);
    model_rows(n);
    match idle_cpu(if quick { 3 } else { 10 }) {
        Ok((cpu, secs)) => println!(
            "| idle CPU of `cempack` in tmux | {:.2} % | {cpu:.2} s CPU over {secs:.0} s | 1 | < 1 % |",
            100.0 * cpu / secs
        ),
        Err(e) => println!("| idle CPU | not measured: {e} | | | < 1 % |"),
    }
}
