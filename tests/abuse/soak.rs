//! Soak: random keys and resizes against the real binary under tmux for 60 s
//! (`CEMPACK_SOAK_SECS` changes it), then the application must go idle (< 1 % of a core),
//! have written nothing outside its preset folder and the export folders, and quit cleanly.
//! Ignored in `cargo test` (it takes over a minute); run it with
//! `cargo test --test abuse -- --ignored --test-threads 1 a_minute_of_random_keys`
//! (`CEMPACK_SOAK_SECS=20` for a shorter soak, `CEMPACK_SOAK_SEED` for another sequence).

use crate::tmux::{self, Session};
use rand::{RngExt, SeedableRng};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Named keys of tmux's send-keys.
const NAMED: &[&str] = &[
    "Up", "Down", "Left", "Right", "Home", "End", "PageUp", "PageDown", "Tab", "BTab", "Enter",
    "Escape", "BSpace", "DC", "IC", "F1", "F5", "F12", "M-a", "M-x", "C-a", "C-e", "C-l", "C-u",
    "C-z", "Space",
];

/// Characters typed literally: every key of the application except the quitting ones and
/// the path separator (an export typed as `/…` would leave the test's folder).
const CHARS: &str = "?iehjklHJKL+-<>[]{}0123456789mMsSoOrRvpPyYfFxXLnNbBtTgGcCwWaAdDuUzZ ,.;:'\"!@#$%^&*()_=|`éα€名\\";

fn files_under(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).into_iter().flatten().flatten() {
        let p = e.path();
        if p.is_dir() {
            files_under(&p, out);
        } else {
            out.push(p);
        }
    }
}

#[test]
#[ignore = "over a minute against the real binary: cargo test --test abuse -- --ignored"]
fn a_minute_of_random_keys_neither_crashes_nor_leaves_it_busy_or_writing_elsewhere() {
    if !tmux::available() {
        return;
    }
    let root = tempfile::tempdir().unwrap();
    let (work, data, home) = (
        root.path().join("work"),
        root.path().join("data"),
        root.path().join("home"),
    );
    for d in [&work, &data, &home] {
        std::fs::create_dir_all(d).unwrap();
    }
    let s = Session::start(
        "soak",
        &work,
        100,
        30,
        &[("XDG_DATA_HOME", &data), ("HOME", &home)],
        "",
    );
    s.wait("the main screen", Duration::from_secs(60), |x| {
        x.contains("controls ──")
    });
    let secs = std::env::var("CEMPACK_SOAK_SECS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(60);
    let seed = std::env::var("CEMPACK_SOAK_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(31);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let chars: Vec<char> = CHARS.chars().collect();
    let (t, mut keys, mut checked) = (Instant::now(), 0usize, Instant::now());
    while t.elapsed() < Duration::from_secs(secs) {
        match rng.random_range(0..20) {
            0..=11 => {
                let n = rng.random_range(1..8);
                let text: String = (0..n)
                    .map(|_| chars[rng.random_range(0..chars.len())])
                    .collect();
                s.text(&text);
                keys += n;
            }
            12..=18 => {
                let n = rng.random_range(1..4);
                let k: Vec<&str> = (0..n)
                    .map(|_| NAMED[rng.random_range(0..NAMED.len())])
                    .collect();
                s.keys(&k);
                keys += n;
            }
            _ => s.resize(rng.random_range(1..=200), rng.random_range(1..=60)),
        }
        std::thread::sleep(Duration::from_millis(rng.random_range(2..40)));
        if checked.elapsed() > Duration::from_secs(1) {
            assert!(
                s.alive(),
                "the application ended after {keys} keys:\n{}",
                s.screen()
            );
            checked = Instant::now();
        }
    }
    assert!(
        s.alive(),
        "the application ended after {keys} keys:\n{}",
        s.screen()
    );
    s.resize(100, 30);
    s.keys(&["Escape", "Escape", "Escape"]);
    // Whatever the keys started finishes; then the application waits for input.
    let used = s.idle(0.01, Duration::from_secs(10), Duration::from_secs(300));
    eprintln!(
        "soak: {keys} keys in {secs} s; idle afterwards at {:.2} % of a core",
        100.0 * used
    );
    // Files: only presets in the preset folder, export folders (wherever typed), the
    // copies of the results table (`c`) in the export folder, by default the working one,
    // and the application's own state: the first-start flag and the kept scenario.
    let presets = data.join("cempack");
    let state = home.join(".local/state/cempack");
    let own_state = |p: &Path| {
        p.parent() == Some(state.as_path())
            && p.file_name().is_some_and(|n| {
                n == cempack::tui::io::welcome::FILE || n == cempack::tui::io::last::FILE
            })
    };
    let results_copy = |p: &Path| {
        p.parent() == Some(work.as_path())
            && p.file_name().is_some_and(|n| {
                n.to_string_lossy()
                    .starts_with(cempack::tui::io::copy::FILE_PREFIX)
            })
    };
    let mut all = Vec::new();
    files_under(root.path(), &mut all);
    let stray: Vec<_> = all
        .iter()
        .filter(|p| {
            !p.starts_with(&presets)
                && !results_copy(p)
                && !own_state(p)
                && !p.ancestors().any(|a| {
                    a.file_name()
                        .is_some_and(|n| n.to_string_lossy().starts_with("cempack-export-"))
                })
        })
        .collect();
    assert!(
        stray.is_empty(),
        "files outside the preset, export and state folders: {stray:?}"
    );
    // `q` asks first when the scenario was changed (it always is by now): `y` quits.
    // The process is watched, not the pane: tmux can be late to reap it.
    s.keys(&["Escape", "Escape", "q", "y"]);
    let (t, limit) = (Instant::now(), crate::busy::bound(Duration::from_secs(20)));
    while !s.ended() && t.elapsed() < limit {
        std::thread::sleep(Duration::from_millis(100));
        if !s.ended() {
            s.keys(&["Escape", "q", "y"]);
        }
    }
    s.wait_ended();
    let status = s.reaped_status(crate::busy::bound(Duration::from_secs(60)));
    assert_eq!(status, Some(0), "{}\n{}", s.end_state(), s.screen());
}
