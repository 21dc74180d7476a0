//! The thread count an engine learns from its own solves (`solver::ThreadTuner`): both
//! counts are timed first, then the cheaper one runs, the other again after `RECHECK`
//! solves, then rarer, so a change of load changes the choice; and an engine that tunes its threads
//! gives the numbers of one thread and says which count it used.

use cempack::scenario::{Engine, Fidelity, Scenario};
use cempack::solver::ThreadTuner;

const RECHECK: u32 = ThreadTuner::RECHECK;
const MAX_RECHECK: u32 = ThreadTuner::MAX_RECHECK;

const TOL: f64 = 1e-8;
const COUNTS: [usize; 2] = [1, 2];

/// Run `n` solves of 4 000 grains, 20 iterations each, whose time per iteration on `t`
/// threads is `ms(t)`; the thread counts picked.
fn run(tuner: &mut ThreadTuner, n: usize, ms: impl Fn(usize) -> f64) -> Vec<usize> {
    (0..n)
        .map(|_| {
            let t = tuner.pick(COUNTS, TOL);
            tuner.record_kind(COUNTS, t, 4000, TOL, 20, 20.0 * ms(t) * 1e-3);
            t
        })
        .collect()
}

#[test]
fn both_counts_are_timed_then_the_faster_runs_and_rechecks_of_the_other_grow_rarer() {
    let mut tuner = ThreadTuner::new();
    let picked = run(&mut tuner, 190, |t| if t == 2 { 1.0 } else { 1.6 });
    // The first solve makes what the others reuse and is not timed: then each count once.
    assert_eq!(
        &picked[..3],
        &[1, 1, 2],
        "first each count once: {picked:?}"
    );
    let rechecks: Vec<usize> = (3..picked.len()).filter(|&i| picked[i] == 1).collect();
    let gaps: Vec<usize> = std::iter::once(2)
        .chain(rechecks.iter().copied())
        .collect::<Vec<_>>()
        .windows(2)
        .map(|w| w[1] - w[0])
        .collect();
    // RECHECK, 2 RECHECK, 4 RECHECK, ... up to MAX_RECHECK, then every MAX_RECHECK.
    let want: Vec<usize> = (0..)
        .map(|i| (RECHECK as usize) << i)
        .take_while(|&g| g <= MAX_RECHECK as usize)
        .collect();
    assert_eq!(gaps, want, "rechecks of 1 thread at {rechecks:?}");
}

#[test]
fn a_load_that_slows_the_second_thread_moves_the_choice_back_to_one() {
    let mut tuner = ThreadTuner::new();
    let m = MAX_RECHECK as usize;
    // Quiet long enough for the rechecks to be rare: two threads 1.4× faster.
    run(&mut tuner, 2 * m, |t| if t == 2 { 1.0 } else { 1.4 });
    // A neighbour takes a core: two threads 2× slower than one. Two slow solves move the
    // choice; after that, rechecks only.
    let loaded = run(&mut tuner, 2 * m, |t| if t == 2 { 2.8 } else { 1.4 });
    let longest = loaded
        .split(|&t| t == 1)
        .map(<[usize]>::len)
        .max()
        .unwrap_or(0);
    assert!(longest <= 2, "{longest} slow solves in a row: {loaded:?}");
    let twos = loaded[2..].iter().filter(|&&t| t == 2).count();
    assert!(twos <= loaded.len() / 16, "still on 2 threads: {loaded:?}");
    // Quiet again: back on two threads within the longest interval, then rechecks only.
    let quiet = run(&mut tuner, 3 * m, |t| if t == 2 { 1.0 } else { 1.4 });
    let first = quiet
        .iter()
        .position(|&t| t == 2)
        .expect("never back on 2 threads");
    assert!(
        first < m,
        "back on 2 threads after {first} solves: {quiet:?}"
    );
    let ones = quiet[first + 1..].iter().filter(|&&t| t == 1).count();
    assert!(ones <= quiet.len() / 16, "still on 1 thread: {quiet:?}");
}

#[test]
fn kinds_of_solve_are_timed_apart_and_the_first_solve_of_a_kind_is_not_timed() {
    let mut tuner = ThreadTuner::new();
    // The first solve of a kind pays for what the later ones reuse: not timed.
    assert_eq!(tuner.pick(COUNTS, TOL), 1);
    tuner.record_kind(COUNTS, 1, 4000, TOL, 20, 50e-3);
    assert_eq!(tuner.pick(COUNTS, TOL), 1, "the first solve timed");
    // A solve that a warm start ends at once counts (its set-up as one iteration).
    tuner.record_kind(COUNTS, 1, 4000, TOL, 0, 2e-3);
    assert_eq!(tuner.pick(COUNTS, TOL), 2);
    tuner.record_kind(COUNTS, 2, 4000, TOL, 0, 1e-3);
    assert_eq!(
        tuner.pick(COUNTS, TOL),
        2,
        "the faster 0-iteration solves not kept"
    );
    // Another tolerance is another kind, timed from the start.
    assert_eq!(tuner.pick(COUNTS, 1e-4), 1);
    // One count to choose from: that count, whatever was timed.
    assert_eq!(tuner.pick([3, 3], TOL), 3);
    assert_eq!(tuner.pick([4, 2], TOL), 4);
}

#[test]
fn an_engine_that_tunes_its_threads_gives_the_numbers_of_one_thread() {
    let sc = Scenario::default();
    let level = Fidelity::OneSample { tol: 1e-6 };
    let mut one = Engine::new();
    one.set_threads(1);
    let want = one.evaluate(&sc, level, None).unwrap();
    let mut tuned = Engine::new();
    tuned.tune_threads();
    let cores = cempack::solver::default_threads().min(2);
    let mut used = Vec::new();
    for _ in 0..3 {
        // Cold each time, so that every solve does the same iterations as the one above.
        tuned.forget_solutions();
        let got = tuned.evaluate(&sc, level, None).unwrap();
        let r = got.solver.as_ref().expect("a solve");
        used.push(r.threads);
        assert_eq!(r.iterations, want.solver.as_ref().unwrap().iterations);
        for (g, w) in [
            (got.values.bulk_pa, want.values.bulk_pa),
            (got.values.shear_pa, want.values.shear_pa),
        ] {
            let (g, w) = (g.unwrap(), w.unwrap());
            assert!(
                (g - w).abs() <= 1e-12 * w,
                "{g} against {w} on {} threads",
                r.threads
            );
        }
    }
    // The first two solves run the rule's count (1 at 4 000 grains; the first is not
    // timed), the third the larger one.
    assert_eq!(used, [1, 1, cores], "threads used: {used:?}");
}

#[test]
fn one_slow_solve_does_not_move_the_choice() {
    let quiet = |t| if t == 2 { 1.0 } else { 1.4 };
    let (mut a, mut b) = (ThreadTuner::new(), ThreadTuner::new());
    run(&mut a, 20, quiet);
    run(&mut b, 20, quiet);
    // One solve on two threads preempted (5× its time) in b only, then quiet again: the
    // choices that follow are those of a.
    let t = b.pick(COUNTS, TOL);
    assert_eq!(t, a.pick(COUNTS, TOL));
    a.record_kind(COUNTS, t, 4000, TOL, 20, 20.0 * quiet(t) * 1e-3);
    b.record_kind(COUNTS, t, 4000, TOL, 20, 20.0 * 5.0 * quiet(t) * 1e-3);
    assert_eq!(
        run(&mut b, 40, quiet),
        run(&mut a, 40, quiet),
        "one slow solve moved the choice"
    );
}
