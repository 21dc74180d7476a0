//! The threads of one solve: the caller and `threads − 1` workers for the length of a
//! [`scope`], which run the parts of each pass ([`map`], [`join`]).
//!
//! A PCG iteration hands out work several times (the operator, the sweeps' two phases, the
//! vector passes), each a fraction of a millisecond. A thread-pool worker that went to sleep
//! between two of them takes longer to wake than some of them take to run, and a thread
//! that waits by spinning for the whole solve takes a core that a preempted partner, or
//! another process, needs. So every wait here spins for at most [`SPIN`], then parks the
//! thread (the kernel can then run whoever needs the core, the late partner included):
//!
//! - a worker between two batches spins, then parks until the next batch is posted;
//! - the caller, done with its share, spins, then parks until the workers are done.
//!
//! The parts of a batch are claimed from one counter, the caller included, so a worker
//! that is late (descheduled, or parked and still waking) leaves its part to the caller:
//! a host that takes a core away costs no more than one thread. Which thread runs a part
//! never changes what it computes, so a solve's result does not depend on the thread
//! count, only on the number of parts its kernels cut the work into. Outside a scope (and
//! inside a part) [`map`] and [`join`] run their parts one after the other on the caller.

use std::any::Any;
use std::cell::{Cell, UnsafeCell};
use std::panic::{AssertUnwindSafe, catch_unwind, resume_unwind};
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering::SeqCst};
use std::thread::Thread;
use std::time::{Duration, Instant};

/// How long a waiting thread spins before it parks: longer than the serial steps between
/// two batches of one iteration (the step lengths, a coarse solve), far shorter than a
/// scheduler's time slice.
pub const SPIN: Duration = Duration::from_micros(200);

/// One batch of parts, type-erased: `run(t)` runs part t of `len`.
type Job = dyn Fn(usize) + Sync;

/// What the caller and the workers of a scope share.
struct State {
    /// Bumped when a batch is posted; workers wait for it to move.
    generation: AtomicUsize,
    /// A batch is posted and not yet closed.
    active: AtomicBool,
    /// The posted batch (written by the caller while no worker is `busy` and `active` is
    /// false; read by workers that are `busy` and saw `active`).
    job: UnsafeCell<(*const Job, usize)>,
    /// The next unclaimed part, and the parts done.
    next: AtomicUsize,
    done: AtomicUsize,
    /// Workers inside the batch (they may touch `job`).
    busy: AtomicUsize,
    quit: AtomicBool,
    caller: Thread,
    panic: Mutex<Option<Box<dyn Any + Send>>>,
}

// SAFETY: `job` is written only by the caller when no worker can read it (see the field),
// and read only through the protocol of `State::serve`; everything else is atomic or
// locked.
unsafe impl Sync for State {}

impl State {
    /// Spin for at most [`SPIN`], then park, until `ready()`.
    fn wait(ready: impl Fn() -> bool) {
        let t0 = Instant::now();
        let mut spins = 0u32;
        while !ready() {
            if spins < u32::MAX {
                std::hint::spin_loop();
                spins += 1;
                if spins.is_multiple_of(64) && t0.elapsed() > SPIN {
                    spins = u32::MAX;
                }
            } else {
                // Every store that can make `ready` true is followed by an unpark of this
                // thread; an unpark before the park makes it return at once.
                std::thread::park();
            }
        }
    }

    /// A worker's loop: wait for a batch, claim and run its parts, leave; until quit.
    fn serve(&self) {
        let mut seen = 0;
        loop {
            State::wait(|| self.generation.load(SeqCst) != seen || self.quit.load(SeqCst));
            if self.quit.load(SeqCst) {
                return;
            }
            seen = self.generation.load(SeqCst);
            self.busy.fetch_add(1, SeqCst);
            if self.active.load(SeqCst) {
                // SAFETY: `active` was seen while `busy`: the caller keeps the batch alive
                // and `job` unchanged until `busy` falls to 0.
                let (job, len) = unsafe { *self.job.get() };
                self.claim(unsafe { &*job }, len);
            }
            self.busy.fetch_sub(1, SeqCst);
            self.caller.unpark();
        }
    }

    /// Claim and run parts of `job` until none is left.
    fn claim(&self, job: &(dyn Fn(usize) + Sync + '_), len: usize) {
        loop {
            let t = self.next.fetch_add(1, SeqCst);
            if t >= len {
                return;
            }
            if let Err(p) = catch_unwind(AssertUnwindSafe(|| job(t))) {
                self.panic.lock().expect("panic slot").get_or_insert(p);
            }
            if self.done.fetch_add(1, SeqCst) + 1 == len {
                self.caller.unpark();
            }
        }
    }
}

/// The scope a thread is the caller of, with its workers' handles.
struct Team<'a> {
    state: &'a State,
    workers: Vec<Thread>,
}

thread_local! {
    /// The team of the innermost scope this thread is the caller of (null: none, or
    /// inside a part).
    static CURRENT: Cell<*const Team<'static>> = const { Cell::new(std::ptr::null()) };
}

/// Run `f` with `threads − 1` worker threads serving its `map`s and `join`s (no worker
/// for `threads` ≤ 1).
pub fn scope<R>(threads: usize, f: impl FnOnce() -> R) -> R {
    if threads <= 1 {
        return f();
    }
    let state = State {
        generation: AtomicUsize::new(0),
        active: AtomicBool::new(false),
        job: UnsafeCell::new((std::ptr::null::<fn(usize)>() as *const Job, 0)),
        next: AtomicUsize::new(0),
        done: AtomicUsize::new(0),
        busy: AtomicUsize::new(0),
        quit: AtomicBool::new(false),
        caller: std::thread::current(),
        panic: Mutex::new(None),
    };
    std::thread::scope(|s| {
        let state = &state;
        let workers = (1..threads)
            .map(|_| s.spawn(move || state.serve()).thread().clone())
            .collect();
        let team = Team { state, workers };
        struct Quit<'a, 'b>(&'a Team<'b>, *const Team<'static>);
        impl Drop for Quit<'_, '_> {
            fn drop(&mut self) {
                CURRENT.set(self.1);
                self.0.state.quit.store(true, SeqCst);
                for h in &self.0.workers {
                    h.unpark();
                }
            }
        }
        let me = std::ptr::from_ref(&team).cast::<Team<'static>>();
        let _quit = Quit(&team, CURRENT.replace(me));
        f()
    })
}

/// Run `task(t)` for t in 0..len on the current team (one after the other without one),
/// returning when all have run.
fn run(len: usize, task: &(dyn Fn(usize) + Sync)) {
    let cur = CURRENT.get();
    if cur.is_null() || len <= 1 {
        (0..len).for_each(task);
        return;
    }
    // SAFETY: CURRENT points to the team of a scope on this thread's stack, live until
    // the scope's guard resets it; it is reset to null below while a part runs here.
    let team = unsafe { &*cur };
    let st = team.state;
    // SAFETY (lifetime): the batch is closed below (no worker busy) before `task` can go
    // out of scope, also when a part panics here (the guard).
    let job: *const Job = unsafe { std::mem::transmute::<&(dyn Fn(usize) + Sync), &Job>(task) };
    // SAFETY: no worker is busy and `active` is false: nothing reads `job` now.
    unsafe { *st.job.get() = (job, len) };
    st.next.store(0, SeqCst);
    st.done.store(0, SeqCst);
    st.active.store(true, SeqCst);
    st.generation.fetch_add(1, SeqCst);
    for h in team.workers.iter().take(len - 1) {
        h.unpark();
    }
    struct Close<'a>(&'a State, *const Team<'static>);
    impl Drop for Close<'_> {
        fn drop(&mut self) {
            let st = self.0;
            // Normally every part is done; after a panic here, no new part starts.
            st.next.store(usize::MAX / 2, SeqCst);
            st.active.store(false, SeqCst);
            State::wait(|| st.busy.load(SeqCst) == 0);
            CURRENT.set(self.1);
        }
    }
    let close = Close(st, CURRENT.replace(std::ptr::null()));
    st.claim(task, len);
    State::wait(|| st.done.load(SeqCst) >= len);
    drop(close);
    let panic = st.panic.lock().expect("panic slot").take();
    if let Some(p) = panic {
        resume_unwind(p);
    }
}

/// `f` of each item, the items shared out over the current team's threads; the results in
/// the items' order.
pub fn map<I: Send, R: Send>(items: Vec<I>, f: impl Fn(I) -> R + Sync) -> Vec<R> {
    if items.len() <= 1 || CURRENT.get().is_null() {
        return items.into_iter().map(f).collect();
    }
    let slots: Vec<Mutex<Option<I>>> = items.into_iter().map(|i| Mutex::new(Some(i))).collect();
    let out: Vec<Mutex<Option<R>>> = slots.iter().map(|_| Mutex::new(None)).collect();
    run(slots.len(), &|t| {
        let item = slots[t]
            .lock()
            .expect("item slot")
            .take()
            .expect("each part once");
        let r = f(item);
        *out[t].lock().expect("result slot") = Some(r);
    });
    out.into_iter()
        .map(|m| m.into_inner().expect("result slot").expect("each part ran"))
        .collect()
}

/// `a` and `b`, on two of the current team's threads when there is a team.
pub fn join<A: Send, B: Send>(
    a: impl FnOnce() -> A + Send,
    b: impl FnOnce() -> B + Send,
) -> (A, B) {
    if CURRENT.get().is_null() {
        return (a(), b());
    }
    let (fa, fb) = (Mutex::new(Some(a)), Mutex::new(Some(b)));
    let (ra, rb) = (Mutex::new(None), Mutex::new(None));
    run(2, &|t| {
        if t == 0 {
            let a = fa.lock().expect("slot").take().expect("once");
            *ra.lock().expect("slot") = Some(a());
        } else {
            let b = fb.lock().expect("slot").take().expect("once");
            *rb.lock().expect("slot") = Some(b());
        }
    });
    fn got<T>(m: Mutex<Option<T>>) -> T {
        m.into_inner().expect("slot").expect("ran")
    }
    (got(ra), got(rb))
}

/// `v` cut at `ends` (the end of each piece; the last is `v.len()`).
pub fn pieces<'a, T>(mut v: &'a [T], ends: &[usize]) -> Vec<&'a [T]> {
    let mut out = Vec::with_capacity(ends.len());
    let mut at = 0;
    for &e in ends {
        let (a, b) = v.split_at(e - at);
        out.push(a);
        v = b;
        at = e;
    }
    out
}

/// [`pieces`] of a mutable slice.
pub fn pieces_mut<'a, T>(mut v: &'a mut [T], ends: &[usize]) -> Vec<&'a mut [T]> {
    let mut out = Vec::with_capacity(ends.len());
    let mut at = 0;
    for &e in ends {
        let (a, b) = std::mem::take(&mut v).split_at_mut(e - at);
        out.push(a);
        v = b;
        at = e;
    }
    out
}

/// Whether the calling thread is the caller of a scope with workers (outside a part).
pub fn active() -> bool {
    !CURRENT.get().is_null()
}

#[cfg(test)]
mod tests {
    use super::{join, map, scope};
    use std::sync::atomic::{AtomicUsize, Ordering};

    #[test]
    fn map_and_join_give_the_same_results_on_any_number_of_threads() {
        let sum = |v: &[u64]| v.iter().sum::<u64>();
        let data: Vec<u64> = (0..10_000).collect();
        let want: Vec<u64> = data.chunks(1000).map(sum).collect();
        for threads in [1, 2, 3, 8] {
            let got = scope(threads, || {
                (0..50)
                    .map(|_| map(data.chunks(1000).collect(), sum))
                    .collect::<Vec<_>>()
            });
            assert!(got.iter().all(|g| *g == want), "{threads} threads");
            let j = scope(threads, || join(|| sum(&data[..10]), || sum(&data[10..])));
            assert_eq!(j, (45, sum(&data) - 45));
        }
        assert_eq!(map(vec![1, 2, 3], |x| 2 * x), vec![2, 4, 6]);
    }

    #[test]
    fn each_part_runs_exactly_once() {
        let count = AtomicUsize::new(0);
        scope(4, || {
            for _ in 0..1000 {
                map((0..7).collect(), |_: usize| {
                    count.fetch_add(1, Ordering::Relaxed)
                });
                join(
                    || count.fetch_add(1, Ordering::Relaxed),
                    || count.fetch_add(1, Ordering::Relaxed),
                );
            }
        });
        assert_eq!(count.load(Ordering::Relaxed), 9000);
    }

    #[test]
    fn a_nested_map_runs_on_the_thread_of_its_part() {
        let got = scope(3, || map(vec![1, 2], |x| map(vec![x, 10 * x], |y| y + 1)));
        assert_eq!(got, vec![vec![2, 11], vec![3, 21]]);
    }

    #[test]
    fn a_panic_in_a_part_reaches_the_caller_and_the_team_still_works() {
        let r = std::panic::catch_unwind(|| {
            scope(2, || {
                map(vec![0, 1, 2, 3], |t| {
                    if t == 3 {
                        panic!("part three");
                    }
                    std::thread::sleep(std::time::Duration::from_millis(5));
                })
            })
        });
        let msg = r.expect_err("the panic propagates");
        assert_eq!(msg.downcast_ref::<&str>(), Some(&"part three"));
        let ok = scope(2, || {
            let _ = std::panic::catch_unwind(|| map(vec![0, 1], |t| assert_eq!(t, 0)));
            map(vec![1, 2], |x| x * 3)
        });
        assert_eq!(ok, vec![3, 6]);
    }

    /// Workers that wait past the spin park: the scope's threads use no CPU while the
    /// caller works alone. The CPU time is the process's, so the measurement runs in a
    /// child process that runs this test alone (other tests beside it would add theirs).
    #[test]
    #[cfg(target_os = "linux")]
    fn waiting_workers_park_instead_of_spinning() {
        const CHILD: &str = "CEMPACK_TEAM_PARK_CHILD";
        if std::env::var_os(CHILD).is_none() {
            let out = std::process::Command::new(std::env::current_exe().unwrap())
                .args([
                    "solver::team::tests::waiting_workers_park_instead_of_spinning",
                    "--exact",
                    "--test-threads=1",
                    "--nocapture",
                ])
                .env(CHILD, "1")
                .output()
                .unwrap();
            let text = String::from_utf8_lossy(&out.stdout);
            assert!(
                out.status.success(),
                "{text}{}",
                String::from_utf8_lossy(&out.stderr)
            );
            assert!(text.contains("1 passed"), "the child ran no test: {text}");
            return;
        }
        scope(2, || {
            map(vec![0, 1], |_| ());
            let t0 = std::time::Instant::now();
            let before = process_cpu().unwrap();
            while t0.elapsed() < std::time::Duration::from_millis(50) {}
            let used = process_cpu().unwrap() - before;
            // The caller spun 50 ms; a spinning worker would add about as much again.
            assert!(
                used < 0.080,
                "{used} s of CPU in 50 ms with a parked worker"
            );
        });
    }

    /// CPU time of this process, s (Linux: utime + stime of /proc/self/stat, in clock
    /// ticks of 10 ms).
    #[cfg(target_os = "linux")]
    fn process_cpu() -> Option<f64> {
        let s = std::fs::read_to_string("/proc/self/stat").ok()?;
        let f: Vec<&str> = s.rsplit(')').next()?.split_whitespace().collect();
        let ticks = |k: usize| f.get(k).and_then(|v| v.parse::<f64>().ok());
        Some((ticks(11)? + ticks(12)?) / 100.0)
    }
}
