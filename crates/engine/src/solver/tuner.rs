//! The thread count of an engine that solves again and again, chosen by timing its own
//! solves ([`ThreadTuner`]).
//!
//! [`threads_for`] is the rule for a solve on its own: one thread below
//! 2 × [`GRAINS_PER_THREAD`](super::GRAINS_PER_THREAD) kept grains, because on a shared
//! machine a second thread whose core is taken by another process gains nothing, and there
//! is no second solve to learn from. An engine that solves once per slider move (the
//! application's worker) has that second solve. On a quiet machine its solves of a
//! 4 000-grain network run faster on two threads than on one; on a loaded one they do not.
//! Which holds is measured, not assumed: the tuner runs solves on the rule's count `a`
//! and on `b` = min(cores, 2a), keeps the faster per unit of work (seconds per kept grain
//! and per iteration plus one for the set-up, compared between solves to the same
//! tolerance), and runs the other
//! again after [`ThreadTuner::RECHECK`] solves, the interval doubling while the choice
//! stays, up to [`ThreadTuner::MAX_RECHECK`]: a machine that becomes loaded is followed
//! within two solves, one that becomes quiet within `MAX_RECHECK`. The choice never
//! changes a result beyond round-off: the kernels cut the work into parts by the network,
//! not by the threads.

use super::options::{default_threads, threads_for};

/// The two counts compared for a network of `kept` grains: [`threads_for`]'s, and up to
/// twice as many (at most [`default_threads`]).
fn counts_for(kept: usize) -> [usize; 2] {
    let a = threads_for(kept);
    [a, default_threads().min(2 * a)]
}

/// Kinds of solve the tuner remembers at most (least recently added forgotten first).
const KINDS: usize = 16;

/// Timings of the solves of an engine, by kind of solve; see the module.
#[derive(Clone, Debug, Default)]
pub struct ThreadTuner {
    kinds: Vec<Kind>,
}

/// The two thread counts tried for one kind of solve, and what they cost.
#[derive(Clone, Debug)]
struct Kind {
    /// The tolerance of the solves (`f64::to_bits`): their iteration counts, and so the
    /// part of a solve's time that does not scale with iterations, differ with it.
    tol: u64,
    /// The thread counts compared: the rule's, and the larger one.
    counts: [usize; 2],
    /// Seconds per kept grain and iteration (plus one) of the last two solves on each count, newest
    /// first (infinite: not timed yet). A count's cost is the lower of its two: a solve
    /// slowed once (a preemption) does not move the choice, a load that stays does within
    /// two solves, and one fast recheck brings a count back.
    last: [[f64; 2]; 2],
    /// Solves of this kind since the slower count last ran, the interval to the next
    /// recheck, and the index of the faster count when it was last picked.
    since: u32,
    interval: u32,
    best: usize,
    /// A solve of this kind has finished (the next ones reuse what it made).
    warm: bool,
}

impl ThreadTuner {
    /// Solves of one kind between two runs of the count that is not the faster one, so that
    /// its cost follows the machine's load: at first, and again whenever the faster count
    /// changes. Each recheck that leaves the choice as it was doubles the interval, up to
    /// [`Self::MAX_RECHECK`]: a recheck costs a slower solve, and on a machine whose load
    /// does not change it learns nothing. Short at first because a change of choice may
    /// come from two solves slowed by something passing (the other count's cost is then
    /// older than the running one's): the next recheck then soon undoes it.
    pub const RECHECK: u32 = 2;

    /// Longest interval between two rechecks ([`Self::RECHECK`]).
    pub const MAX_RECHECK: u32 = 64;

    pub fn new() -> ThreadTuner {
        ThreadTuner::default()
    }

    /// Threads for the next solve of a network of `kept` grains to relative residual `tol`:
    /// [`ThreadTuner::pick`] between [`threads_for`] and up to twice as many (at most
    /// [`default_threads`]).
    pub fn choose(&mut self, kept: usize, tol: f64) -> usize {
        self.pick(counts_for(kept), tol)
    }

    /// Threads for the next solve of the kind (`counts`, `tol`): the first count until it
    /// is timed, then the second, then the one of lower cost, except for a recheck of the
    /// other after [`Self::RECHECK`] solves (then 2×, 4×, … while the choice stays, at most
    /// [`Self::MAX_RECHECK`]).
    pub fn pick(&mut self, counts: [usize; 2], tol: f64) -> usize {
        if counts[1] <= counts[0] {
            return counts[0];
        }
        let k = self.kind(counts, tol);
        let [c0, c1] = k.last.map(|[a, b]| a.min(b));
        if c0.is_infinite() {
            return counts[0];
        }
        if c1.is_infinite() {
            return counts[1];
        }
        let best = usize::from(c1 < c0);
        if best != k.best {
            k.best = best;
            k.interval = Self::RECHECK;
            k.since = 0;
        }
        k.since += 1;
        if k.since >= k.interval {
            k.since = 0;
            k.interval = (2 * k.interval).min(Self::MAX_RECHECK);
            counts[1 - best]
        } else {
            counts[best]
        }
    }

    /// Record a finished solve of `kept` grains to `tol` on `threads` threads: `iterations`
    /// in `seconds`. Its cost is counted per iteration plus one, the set-up (the
    /// preconditioner, the warm start) weighing about one iteration: a solve that a warm
    /// start ends in 0 or 1 iteration costs mostly its set-up, which the threads share too.
    /// The first solve of a kind is left out (it makes what the later ones reuse: the row
    /// order, the coarse aggregates), as is a count the tuner did not pick for this kind.
    pub fn record(
        &mut self,
        threads: usize,
        kept: usize,
        tol: f64,
        iterations: usize,
        seconds: f64,
    ) {
        self.record_kind(counts_for(kept), threads, kept, tol, iterations, seconds);
    }

    /// [`ThreadTuner::record`] for the kind (`counts`, `tol`).
    pub fn record_kind(
        &mut self,
        counts: [usize; 2],
        threads: usize,
        kept: usize,
        tol: f64,
        iterations: usize,
        seconds: f64,
    ) {
        if counts[1] <= counts[0] || kept == 0 || !seconds.is_finite() {
            return;
        }
        let Some(i) = counts.iter().position(|&c| c == threads) else {
            return;
        };
        let cost = seconds / ((iterations + 1) as f64 * kept as f64);
        let k = self.kind(counts, tol);
        if !k.warm {
            k.warm = true;
            return;
        }
        k.last[i] = [cost, k.last[i][0]];
    }

    /// The entry of the kind (`counts`, `tol`), added if new.
    fn kind(&mut self, counts: [usize; 2], tol: f64) -> &mut Kind {
        let tol = tol.to_bits();
        let i = match self
            .kinds
            .iter()
            .position(|k| k.tol == tol && k.counts == counts)
        {
            Some(i) => i,
            None => {
                if self.kinds.len() == KINDS {
                    self.kinds.remove(0);
                }
                self.kinds.push(Kind {
                    tol,
                    counts,
                    last: [[f64::INFINITY; 2]; 2],
                    since: 0,
                    interval: Self::RECHECK,
                    best: 0,
                    warm: false,
                });
                self.kinds.len() - 1
            }
        };
        &mut self.kinds[i]
    }
}
