//! Two threads for the length of one solve: the caller and a second thread that waits by
//! spinning.
//!
//! A PCG iteration hands work to a second thread four times (the operator, the two sweeps,
//! a vector pass), each a fraction of a millisecond. A thread-pool worker that has gone to
//! sleep between two of them takes longer to wake than some of those pieces take to run,
//! so inside [`scope`] the second thread never sleeps: it spins (yielding now and then)
//! until the scope ends, and [`join`] hands it one closure at a time. A closure the second
//! thread has not started when the caller is done with its own share is taken back and run
//! by the caller (a host that deschedules the second thread costs no more than one thread).
//! Outside a scope, [`join`] is `rayon::join`.

use std::any::Any;
use std::cell::{Cell, UnsafeCell};
use std::panic::{AssertUnwindSafe, catch_unwind, resume_unwind};
use std::sync::atomic::{AtomicU8, Ordering};

const IDLE: u8 = 0;
const POSTED: u8 = 1;
const RUNNING: u8 = 2;
const DONE: u8 = 3;
const QUIT: u8 = 4;

type Task = Box<dyn FnOnce() + Send + 'static>;

struct Shared {
    state: AtomicU8,
    task: UnsafeCell<Option<Task>>,
    panic: UnsafeCell<Option<Box<dyn Any + Send>>>,
}

// SAFETY: `task` is written by the owner only while the state is IDLE, and taken by
// whichever of the two moved the state from POSTED (to RUNNING: the second thread; back
// to IDLE: the owner), acquire/release on `state`; `panic` is written by the second thread
// before it publishes DONE and read by the owner after it saw DONE.
unsafe impl Sync for Shared {}

thread_local! {
    static CURRENT: Cell<*const Shared> = const { Cell::new(std::ptr::null()) };
}

/// Run `f` with a spinning second thread serving its [`join`]s. Both run on the rayon
/// pool (the caller waits): the second thread is the pool's other worker rather than a
/// new one, so no third thread competes for two cores.
pub fn scope<R: Send>(f: impl FnOnce() -> R + Send) -> R {
    let shared = Shared {
        state: AtomicU8::new(IDLE),
        task: UnsafeCell::new(None),
        panic: UnsafeCell::new(None),
    };
    rayon::scope(|s| {
        let shared = &shared;
        s.spawn(move |_| serve(shared));
        struct Quit<'a>(&'a Shared, *const Shared);
        impl Drop for Quit<'_> {
            fn drop(&mut self) {
                CURRENT.set(self.1);
                self.0.state.store(QUIT, Ordering::Release);
            }
        }
        let _quit = Quit(shared, CURRENT.replace(shared));
        f()
    })
}

fn serve(sh: &Shared) {
    let mut spins = 0u32;
    loop {
        match sh.state.load(Ordering::Acquire) {
            POSTED
                if sh
                    .state
                    .compare_exchange(POSTED, RUNNING, Ordering::Acquire, Ordering::Relaxed)
                    .is_ok() =>
            {
                // SAFETY: the owner wrote the task before publishing POSTED, and the
                // exchange made it this thread's.
                let task = unsafe { (*sh.task.get()).take() };
                if let Some(task) = task
                    && let Err(p) = catch_unwind(AssertUnwindSafe(task))
                {
                    // SAFETY: the owner reads `panic` only after DONE.
                    unsafe { *sh.panic.get() = Some(p) };
                }
                sh.state.store(DONE, Ordering::Release);
                spins = 0;
            }
            QUIT => return,
            _ => {
                std::hint::spin_loop();
                spins = spins.wrapping_add(1);
                if spins.is_multiple_of(256) {
                    std::thread::yield_now();
                }
            }
        }
    }
}

/// Run `a` here and `b` on the second thread of the enclosing [`scope`] (both here, one after the
/// other, when that thread is busy), or `rayon::join(a, b)` outside a scope.
pub fn join<A: Send, B: Send>(
    a: impl FnOnce() -> A + Send,
    b: impl FnOnce() -> B + Send,
) -> (A, B) {
    let cur = CURRENT.get();
    if cur.is_null() {
        return rayon::join(a, b);
    }
    // SAFETY: CURRENT points to the `Shared` of a scope on this thread's stack, live
    // until the scope's guard resets it.
    let sh = unsafe { &*cur };
    if sh.state.load(Ordering::Acquire) != IDLE {
        return (a(), b());
    }
    let mut out_b: Option<B> = None;
    let slot = &mut out_b;
    let task: Box<dyn FnOnce() + Send + '_> = Box::new(move || *slot = Some(b()));
    // SAFETY: `Wait` below does not return (nor unwind past this frame) before the task
    // has run or been taken back, so nothing the task borrows is freed while it runs.
    let task: Task = unsafe { std::mem::transmute(task) };
    // SAFETY: the state is IDLE: the second thread does not touch the slot.
    unsafe { *sh.task.get() = Some(task) };
    sh.state.store(POSTED, Ordering::Release);
    struct Wait<'a>(&'a Shared);
    impl Drop for Wait<'_> {
        fn drop(&mut self) {
            let st = &self.0.state;
            if st
                .compare_exchange(POSTED, IDLE, Ordering::Acquire, Ordering::Relaxed)
                .is_ok()
            {
                // Not started: run it here (or, when `a` panicked, just drop it).
                // SAFETY: the exchange made the task this thread's again.
                let task = unsafe { (*self.0.task.get()).take() };
                if let Some(task) = task.filter(|_| !std::thread::panicking()) {
                    task();
                }
                return;
            }
            while st.load(Ordering::Acquire) != DONE {
                std::hint::spin_loop();
            }
            st.store(IDLE, Ordering::Release);
        }
    }
    let wait = Wait(sh);
    let ra = a();
    drop(wait);
    // SAFETY: the second thread wrote `panic` (if at all) before DONE, which `Wait` saw.
    if let Some(p) = unsafe { (*sh.panic.get()).take() } {
        resume_unwind(p);
    }
    (ra, out_b.expect("the second thread ran the task"))
}

#[cfg(test)]
mod tests {
    use super::{join, scope};
    use std::sync::atomic::{AtomicUsize, Ordering};

    #[test]
    fn join_runs_both_closures_inside_and_outside_a_scope() {
        let sum = |v: &[u64]| v.iter().sum::<u64>();
        let (lo, hi): (Vec<u64>, Vec<u64>) = ((0..1000).collect(), (1000..2000).collect());
        let want = (sum(&lo), sum(&hi));
        assert_eq!(join(|| sum(&lo), || sum(&hi)), want);
        let got = scope(|| {
            (0..100)
                .map(|_| join(|| sum(&lo), || sum(&hi)))
                .collect::<Vec<_>>()
        });
        assert!(got.iter().all(|&g| g == want));
    }

    #[test]
    fn each_task_runs_exactly_once() {
        let count = AtomicUsize::new(0);
        scope(|| {
            for _ in 0..1000 {
                join(
                    || count.fetch_add(1, Ordering::Relaxed),
                    || count.fetch_add(1, Ordering::Relaxed),
                );
            }
        });
        assert_eq!(count.load(Ordering::Relaxed), 2000);
    }

    #[test]
    fn a_nested_join_runs_on_the_calling_thread() {
        let got = scope(|| join(|| join(|| 1, || 2), || 3));
        assert_eq!(got, ((1, 2), 3));
    }

    #[test]
    fn a_panic_on_the_second_thread_reaches_the_caller() {
        let r = std::panic::catch_unwind(|| {
            scope(|| {
                join(
                    || std::thread::sleep(std::time::Duration::from_millis(20)),
                    || panic!("second"),
                )
            })
        });
        let msg = r.expect_err("the panic propagates");
        assert_eq!(msg.downcast_ref::<&str>(), Some(&"second"));
    }
}
