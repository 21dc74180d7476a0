//! The background worker: latest wins, stale solves are cancelled, results carry their
//! generation, a panic in the engine becomes an error message and the worker lives on.
//! The engines here are test doubles that record what they were asked.

use crate::tui_support;

use cempack::Error;
use cempack::scenario::Scenario;
use cempack::tui::worker::compute::{Compute, Level, Outcome};
use cempack::tui::worker::{Job, Msg, Reply, Worker};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// Takes `iters` × 1 ms per evaluation, checking the cancel flag between "iterations";
/// panics when c0 is negative (a test trigger).
struct Slow {
    iters: usize,
    seen: Arc<Mutex<Vec<(f64, Level)>>>,
    cancelled: Arc<AtomicUsize>,
    /// Evaluations started (lets a test wait until a job is running).
    started: Arc<AtomicUsize>,
}

impl Compute for Slow {
    fn evaluate(
        &mut self,
        s: &Scenario,
        level: Level,
        cancel: &AtomicBool,
    ) -> cempack::Result<Outcome> {
        assert!(s.c0 >= 0.0, "injected test panic");
        self.started.fetch_add(1, Ordering::SeqCst);
        for _ in 0..self.iters {
            if cancel.load(Ordering::Relaxed) {
                self.cancelled.fetch_add(1, Ordering::Relaxed);
                return Err(Error::Cancelled);
            }
            std::thread::sleep(Duration::from_millis(1));
        }
        self.seen.lock().unwrap().push((s.c0, level));
        Ok(tui_support::outcome(level))
    }
}

fn job(generation: u64, c0: f64) -> Job {
    Job {
        generation,
        scenario: Scenario {
            c0,
            ..Scenario::default()
        },
        levels: Level::ALL.to_vec(),
        curve: vec![],
        sensitivity: vec![],
    }
}

thread_local! {
    /// The started-evaluations counter of the worker made by `start` on this thread.
    static STARTED: Arc<AtomicUsize> = Arc::new(AtomicUsize::new(0));
}

type Seen = Arc<Mutex<Vec<(f64, Level)>>>;

fn start(iters: usize) -> (Worker, mpsc::Receiver<Msg>, Seen, Arc<AtomicUsize>) {
    let seen = Arc::new(Mutex::new(vec![]));
    let cancelled = Arc::new(AtomicUsize::new(0));
    let (tx, rx) = mpsc::channel();
    let w = Worker::start(
        Box::new(Slow {
            iters,
            seen: seen.clone(),
            cancelled: cancelled.clone(),
            started: STARTED.with(|s| s.clone()),
        }),
        tx,
        |m| m,
    );
    (w, rx, seen, cancelled)
}

/// Receive until the Done of `generation` (bounded wait: 10 s is far above the ~0.1 s
/// these jobs take, so only a hang trips it).
fn until_done(rx: &mpsc::Receiver<Msg>, generation: u64) -> Vec<Msg> {
    let t = Instant::now();
    let mut out = vec![];
    loop {
        let m = rx
            .recv_timeout(Duration::from_secs(10))
            .expect("worker answered");
        let done = m.generation == generation && matches!(m.reply, Reply::Done);
        out.push(m);
        if done {
            return out;
        }
        assert!(t.elapsed() < Duration::from_secs(10));
    }
}

#[test]
fn levels_arrive_in_order_with_their_generation() {
    let (w, rx, _, _) = start(2);
    w.submit(job(1, 1.0));
    let msgs = until_done(&rx, 1);
    let levels: Vec<Level> = msgs
        .iter()
        .filter_map(|m| match &m.reply {
            Reply::Level(l, _) => Some(*l),
            _ => None,
        })
        .collect();
    assert_eq!(levels, Level::ALL.to_vec());
    assert!(msgs.iter().all(|m| m.generation == 1));
    // Pending is cleared after Done was sent.
    let t = Instant::now();
    while w.is_pending() {
        assert!(t.elapsed() < Duration::from_secs(5));
        std::thread::yield_now();
    }
}

#[test]
fn latest_wins_and_a_running_stale_solve_is_cancelled() {
    let (w, rx, seen, cancelled) = start(50);
    w.submit(job(1, 0.1));
    // Wait (bounded) until job 1 is inside its instant level.
    let t = Instant::now();
    while STARTED.with(|s| s.load(Ordering::SeqCst)) == 0 {
        assert!(
            t.elapsed() < Duration::from_secs(10),
            "worker never started"
        );
        std::thread::yield_now();
    }
    for g in 2..=10 {
        w.submit(job(g, 0.1 * g as f64)); // 2..9 only ever sit in the queue
    }
    until_done(&rx, 10);
    let seen = seen.lock().unwrap().clone();
    assert!(
        cancelled.load(Ordering::Relaxed) >= 1,
        "job 1 must be cancelled mid-solve"
    );
    let c0s: Vec<f64> = seen.iter().map(|(c, _)| *c).collect();
    assert!(
        c0s.iter().all(|&c| c == 1.0),
        "only the latest job is solved: {seen:?}"
    );
    assert_eq!(seen.len(), 3, "three levels of job 10: {seen:?}");
}

#[test]
fn a_panic_in_the_engine_is_reported_and_the_worker_keeps_working() {
    let (w, rx, _, _) = start(1);
    // Silence the default hook's message for this deliberate panic.
    w.submit(job(1, -1.0));
    let msgs = until_done(&rx, 1);
    let failed: Vec<&String> = msgs
        .iter()
        .filter_map(|m| match &m.reply {
            Reply::Failed(_, s) => Some(s),
            _ => None,
        })
        .collect();
    assert_eq!(failed.len(), 1, "one failure, higher levels skipped");
    assert!(
        failed[0].contains("panicked") && failed[0].contains("injected test panic"),
        "{failed:?}"
    );
    w.submit(job(2, 1.0));
    let msgs = until_done(&rx, 2);
    assert_eq!(
        msgs.iter()
            .filter(|m| matches!(m.reply, Reply::Level(..)))
            .count(),
        3
    );
}

#[test]
fn curve_points_follow_the_levels_and_stop_when_superseded() {
    let (w, rx, seen, _) = start(1);
    let mut j = job(1, 1.0);
    j.curve = (0..5)
        .map(|i| {
            (
                i,
                Scenario {
                    c0: 0.5 + i as f64,
                    ..Scenario::default()
                },
            )
        })
        .collect();
    w.submit(j);
    let msgs = until_done(&rx, 1);
    let idx: Vec<usize> = msgs
        .iter()
        .filter_map(|m| match &m.reply {
            Reply::CurvePoint(i, _) => Some(*i),
            _ => None,
        })
        .collect();
    assert_eq!(idx, vec![0, 1, 2, 3, 4]);
    let seen = seen.lock().unwrap();
    assert!(
        seen[3..].iter().all(|(_, l)| *l == Level::OneSample),
        "curve at one-sample level"
    );
}

#[test]
fn sensitivity_points_come_last_at_the_full_level_with_k_and_g() {
    let (w, rx, seen, _) = start(1);
    let mut j = job(1, 1.0);
    let point = |c0: f64| Scenario {
        c0,
        ..Scenario::default()
    };
    j.curve = vec![(0, point(0.5))];
    j.sensitivity = vec![(0, point(0.95)), (1, point(1.05))];
    w.submit(j);
    let msgs = until_done(&rx, 1);
    let order: Vec<&str> = msgs
        .iter()
        .filter_map(|m| match &m.reply {
            Reply::Level(..) => Some("level"),
            Reply::CurvePoint(..) => Some("curve"),
            Reply::SensitivityPoint(..) => Some("sensitivity"),
            _ => None,
        })
        .collect();
    assert_eq!(
        order,
        [
            "level",
            "level",
            "level",
            "curve",
            "sensitivity",
            "sensitivity"
        ]
    );
    let o = tui_support::outcome(Level::Full);
    let kg = (
        o.report.values.bulk_pa.unwrap(),
        o.report.values.shear_pa.unwrap(),
    );
    for m in &msgs {
        if let Reply::SensitivityPoint(_, r) = &m.reply {
            assert_eq!(r, &Ok(kg));
        }
    }
    let seen = seen.lock().unwrap();
    assert_eq!(
        seen[seen.len() - 2..],
        [(0.95, Level::Full), (1.05, Level::Full)]
    );
}
