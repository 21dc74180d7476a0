//! The background solver: one thread that owns the engine ([`Compute`]) and runs the
//! latest job only (gitui's `AsyncSingleJob`).
//!
//! - [`Worker::submit`] overwrites the queued job (latest wins) and raises the cancel flag
//!   of a running one, which the engine checks between batches of bond stiffnesses and between
//!   solver iterations.
//! - Each job runs the refinement [`Level`]s in order, then the curve points along the
//!   active slider, then the sensitivity points, and sends one [`Msg`] per result,
//!   tagged with the job's generation so that the app drops stale ones.
//! - A job may ask for the bond forces of one load (only while the forces picture is
//!   shown): they are read right after the levels, from the full level's solve. A job of
//!   the generation already queued adds its force request to the queued job instead of
//!   replacing it.
//! - A panic inside the engine is caught and sent as [`Reply::Failed`]; the thread lives on.

pub mod compute;
pub mod engine;
pub mod inject;
pub mod pictures;
pub mod samples;

use crate::mechanics::Load;
use crate::scenario::Scenario;
use crate::tui::worker::compute::{Compute, ForcePictures, Level, Outcome};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::Sender;
use std::sync::{Arc, Condvar, Mutex};
use std::thread::JoinHandle;

/// Name of the worker thread (the panic hook uses it to leave the terminal alone).
pub const WORKER_THREAD: &str = "cempack-worker";

/// One unit of work for the worker.
#[derive(Clone, Debug)]
pub struct Job {
    /// Generation id: strictly increasing; results carry it back.
    pub generation: u64,
    pub scenario: Scenario,
    /// Levels to run, in this order (normally [`Level::ALL`]).
    pub levels: Vec<Level>,
    /// Curve points still to solve along the active slider: (index of the point in the
    /// app's curve, scenario), solved at [`Level::OneSample`] after the main levels.
    pub curve: Vec<(usize, Scenario)>,
    /// Sensitivity points still to solve: (index in the app's sensitivities, scenario of
    /// one sample), solved at [`Level::Full`] (the scenario's tolerance) after the curve.
    pub sensitivity: Vec<(usize, Scenario)>,
    /// The load whose bond forces to compute after the levels (the forces picture), if any.
    pub forces: Option<Load>,
}

/// A stage of a job, reported when it starts (the progress line).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    Level(Level),
    /// Curve point `i` (0-based) of `n` still to solve in this job.
    Curve(usize, usize),
    /// Sensitivity point `i` (0-based) of `n` still to solve in this job.
    Sensitivity(usize, usize),
    /// The bond forces of a load.
    Forces,
}

/// What the worker reports.
#[derive(Debug)]
pub enum Reply {
    /// A stage started.
    Started(Stage),
    /// The result of one refinement level.
    Level(Level, Box<Outcome>),
    /// One point of the curve: its index (as in `Job::curve`) and its outcome.
    CurvePoint(usize, Box<Outcome>),
    /// One sensitivity point: its index (as in `Job::sensitivity`) and (K, G) in Pa, or
    /// why it has none (one line).
    SensitivityPoint(usize, Result<(f64, f64), String>),
    /// The bond forces of the job's load, or why there are none (one line).
    Forces(Result<Box<ForcePictures>, String>),
    /// A level failed (error or panic); `message` is one line.
    Failed(Level, String),
    /// The job finished (all levels and curve points ran or failed).
    Done,
}

/// A reply with the generation of the job that produced it.
#[derive(Debug)]
pub struct Msg {
    pub generation: u64,
    pub reply: Reply,
}

#[derive(Default)]
struct Slot {
    queued: Option<Job>,
    running: Option<(u64, Arc<AtomicBool>)>,
    shutdown: bool,
}

struct Shared {
    slot: Mutex<Slot>,
    wake: Condvar,
}

/// Handle to the worker thread.
pub struct Worker {
    shared: Arc<Shared>,
    handle: Option<JoinHandle<()>>,
}

impl Worker {
    /// Start the worker with `engine`; replies go to `tx` wrapped by `wrap` (so the UI can
    /// merge them with terminal events in one channel).
    pub fn start<E, F>(engine: Box<dyn Compute>, tx: Sender<E>, wrap: F) -> Worker
    where
        E: Send + 'static,
        F: Fn(Msg) -> E + Send + 'static,
    {
        let shared = Arc::new(Shared {
            slot: Mutex::new(Slot::default()),
            wake: Condvar::new(),
        });
        let s2 = Arc::clone(&shared);
        let handle = std::thread::Builder::new()
            .name(WORKER_THREAD.into())
            .spawn(move || run(engine, &s2, &move |m| tx.send(wrap(m)).is_ok()))
            .expect("spawn worker thread");
        Worker {
            shared,
            handle: Some(handle),
        }
    }

    /// Queue `job`, replacing any queued one, and cancel the running job if older.
    pub fn submit(&self, job: Job) {
        let mut slot = lock(&self.shared.slot);
        if let Some((g, flag)) = &slot.running
            && *g < job.generation
        {
            flag.store(true, Ordering::Relaxed);
        }
        match &mut slot.queued {
            // Same generation: the job only adds the force request to the queued one.
            Some(q) if q.generation == job.generation => q.forces = job.forces.or(q.forces),
            _ => slot.queued = Some(job),
        }
        self.shared.wake.notify_one();
    }

    /// True while a job is queued or running (drives the "refining" indicator).
    pub fn is_pending(&self) -> bool {
        let slot = lock(&self.shared.slot);
        slot.queued.is_some() || slot.running.is_some()
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        {
            let mut slot = lock(&self.shared.slot);
            slot.shutdown = true;
            slot.queued = None;
            if let Some((_, f)) = &slot.running {
                f.store(true, Ordering::Relaxed);
            }
            self.shared.wake.notify_one();
        }
        if let Some(h) = self.handle.take() {
            let _ = h.join();
        }
    }
}

fn lock(m: &Mutex<Slot>) -> std::sync::MutexGuard<'_, Slot> {
    // A poisoned slot only means a panic while holding the lock, which never happens
    // inside our short critical sections; recover the data anyway.
    m.lock().unwrap_or_else(|e| e.into_inner())
}

fn run(mut engine: Box<dyn Compute>, shared: &Shared, send: &dyn Fn(Msg) -> bool) {
    loop {
        let (job, cancel) = {
            let mut slot = lock(&shared.slot);
            loop {
                if slot.shutdown {
                    return;
                }
                if let Some(job) = slot.queued.take() {
                    let flag = Arc::new(AtomicBool::new(false));
                    slot.running = Some((job.generation, Arc::clone(&flag)));
                    break (job, flag);
                }
                slot = shared.wake.wait(slot).unwrap_or_else(|e| e.into_inner());
            }
        };
        let alive = run_job(engine.as_mut(), &job, &cancel, send);
        // Done is sent before `running` is cleared, so a UI that sees "not pending" has
        // every message of the job in its channel already.
        lock(&shared.slot).running = None;
        if !alive {
            return;
        }
    }
}

/// Run one job; false if the receiver is gone.
fn run_job(
    engine: &mut dyn Compute,
    job: &Job,
    cancel: &AtomicBool,
    send: &dyn Fn(Msg) -> bool,
) -> bool {
    let g = job.generation;
    let msg = |reply| Msg {
        generation: g,
        reply,
    };
    for &level in &job.levels {
        if cancel.load(Ordering::Relaxed) {
            return send(msg(Reply::Done));
        }
        if !send(msg(Reply::Started(Stage::Level(level)))) {
            return false;
        }
        let reply = match guarded(engine, &job.scenario, level, cancel) {
            Ok(out) => Reply::Level(level, Box::new(out)),
            Err(e) if cancel.load(Ordering::Relaxed) => {
                let _ = e;
                return send(msg(Reply::Done));
            }
            Err(e) => Reply::Failed(level, e),
        };
        let failed = matches!(reply, Reply::Failed(..));
        if !send(msg(reply)) {
            return false;
        }
        if failed {
            // Higher levels would fail the same way; the curve is still worth trying.
            break;
        }
    }
    if let Some(load) = job.forces
        && !cancel.load(Ordering::Relaxed)
    {
        if !send(msg(Reply::Started(Stage::Forces))) {
            return false;
        }
        let r = guarded_forces(engine, &job.scenario, load, cancel);
        if cancel.load(Ordering::Relaxed) {
            return send(msg(Reply::Done));
        }
        if !send(msg(Reply::Forces(r.map(Box::new)))) {
            return false;
        }
    }
    for (k, (i, sc)) in job.curve.iter().enumerate() {
        if cancel.load(Ordering::Relaxed) {
            break;
        }
        if !send(msg(Reply::Started(Stage::Curve(k, job.curve.len())))) {
            return false;
        }
        if let Ok(out) = guarded(engine, sc, Level::OneSample, cancel)
            && !send(msg(Reply::CurvePoint(*i, Box::new(out))))
        {
            return false;
        }
    }
    for (k, (i, sc)) in job.sensitivity.iter().enumerate() {
        if cancel.load(Ordering::Relaxed) {
            break;
        }
        if !send(msg(Reply::Started(Stage::Sensitivity(
            k,
            job.sensitivity.len(),
        )))) {
            return false;
        }
        let r = guarded(engine, sc, Level::Full, cancel).and_then(|o| {
            match (o.report.values.bulk_pa, o.report.values.shear_pa) {
                (Some(k), Some(g)) => Ok((k, g)),
                _ => Err("the engine gave no K, G".to_string()),
            }
        });
        // A cancelled point is no result: the job is superseded.
        if cancel.load(Ordering::Relaxed) {
            break;
        }
        if !send(msg(Reply::SensitivityPoint(*i, r))) {
            return false;
        }
    }
    send(msg(Reply::Done))
}

/// Evaluate with panics caught; errors and panics become one-line messages.
fn guarded(
    engine: &mut dyn Compute,
    s: &Scenario,
    level: Level,
    cancel: &AtomicBool,
) -> std::result::Result<Outcome, String> {
    caught(engine, |e| e.evaluate(s, level, cancel))
}

/// The bond forces with panics caught, as [`guarded`].
fn guarded_forces(
    engine: &mut dyn Compute,
    s: &Scenario,
    load: Load,
    cancel: &AtomicBool,
) -> std::result::Result<ForcePictures, String> {
    caught(engine, |e| e.forces(s, load, cancel))
}

/// Run `f` on the engine with panics caught (the engine is reset after one).
fn caught<T>(
    engine: &mut dyn Compute,
    f: impl FnOnce(&mut dyn Compute) -> crate::Result<T>,
) -> std::result::Result<T, String> {
    match catch_unwind(AssertUnwindSafe(|| f(&mut *engine))) {
        Ok(Ok(o)) => Ok(o),
        Ok(Err(e)) => Err(e.to_string()),
        Err(payload) => {
            engine.reset();
            let what = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            Err(format!("engine panicked: {what}"))
        }
    }
}
