//! Memory over long use of the real binary (under tmux): the resident set after 10 000
//! slider moves, and after visiting every state and bond model (twice), against its size
//! once the first result is in. Ignored in `cargo test` (minutes); run it with
//! `cargo test --test abuse -- --ignored --test-threads 1 memory_stays_bounded`.
//!
//! The bounds: after the slider moves at most 25 % + 16 MiB above the first result (a move
//! keeps nothing); after the second round of states and models at most 10 % + 16 MiB above
//! the first round (the caches are full and bounded: the engine keeps its last 8 packs).
//! Measured with the debug build: 70.6 MiB after the first result, 72.4 MiB after the
//! slider moves, 179.5 MiB after the first round of states and models, 172.5 MiB after the
//! second (the test prints its numbers with `--nocapture`).

use crate::tmux::{self, Session};
use std::time::Duration;

const MIB: f64 = 1024.0 * 1024.0;

fn idle(s: &Session) {
    s.idle(0.02, Duration::from_secs(4), Duration::from_secs(600));
}

/// Visit every pack source (the embedded pack and states 1–8) and every bond model, a few
/// seconds each, then let the last job finish. The state control is the first row, the
/// model the last: `k`/`j` move there, `l` steps.
fn every_state_and_model(s: &Session) {
    for _ in 0..12 {
        s.keys(&["k"]);
    }
    for _ in 0..9 {
        s.keys(&["l"]);
        std::thread::sleep(Duration::from_secs(3));
    }
    for _ in 0..12 {
        s.keys(&["j"]);
    }
    for _ in 0..3 {
        s.keys(&["l"]);
        std::thread::sleep(Duration::from_secs(3));
    }
    idle(s);
}

#[test]
#[ignore = "minutes against the real binary: cargo test --test abuse -- --ignored"]
fn memory_stays_bounded_over_slider_moves_states_and_models() {
    if !tmux::available() {
        return;
    }
    let root = tempfile::tempdir().unwrap();
    let (work, data) = (root.path().join("work"), root.path().join("data"));
    std::fs::create_dir_all(&work).unwrap();
    let s = Session::start(
        "memory",
        &work,
        100,
        30,
        &[("XDG_DATA_HOME", &data), ("HOME", &data)],
        "",
    );
    s.wait("the main screen", Duration::from_secs(60), |x| {
        x.contains("controls ──")
    });
    idle(&s);
    let first = s.rss() as f64;
    // a/R is the fourth row: 10 000 fine steps up and down.
    s.keys(&["j", "j", "j"]);
    for _ in 0..100 {
        s.keys(&["l", "h"].repeat(50));
        std::thread::sleep(Duration::from_millis(20));
    }
    idle(&s);
    let moved = s.rss() as f64;
    every_state_and_model(&s);
    let round1 = s.rss() as f64;
    every_state_and_model(&s);
    let round2 = s.rss() as f64;
    eprintln!(
        "resident memory: first result {:.1} MiB, after 10 000 slider moves {:.1} MiB, after \
         every state and model {:.1} MiB, after a second round {:.1} MiB",
        first / MIB,
        moved / MIB,
        round1 / MIB,
        round2 / MIB
    );
    assert!(
        moved <= 1.25 * first + 16.0 * MIB,
        "slider moves: {first} → {moved} bytes"
    );
    assert!(
        round2 <= 1.10 * round1 + 16.0 * MIB,
        "second round: {round1} → {round2} bytes"
    );
    assert!(s.alive());
}
