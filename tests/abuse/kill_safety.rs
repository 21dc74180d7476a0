//! Kill safety: the real binary killed (SIGKILL) at random instants while it writes a
//! preset; every time the file is the old preset or the new one, byte for byte, never a
//! mix or a truncated one, and no temporary file is left once the next run has started.

use crate::tmux::BIN;
use rand::{RngExt, SeedableRng};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant, SystemTime};

/// A preset that differs from the default one in α, and one byte longer or shorter each
/// time, so that a mix of two would show.
fn source(dir: &Path, name: &str, alpha: &str) -> PathBuf {
    let text = include_str!("../../presets/default.ron");
    assert!(
        text.contains("alpha: 0.2"),
        "default preset changed:\n{text}"
    );
    let p = dir.join(name);
    std::fs::write(&p, text.replace("alpha: 0.2", &format!("alpha: {alpha}"))).unwrap();
    p
}

fn save(dir: &Path, out: &str, from: &Path) -> std::process::Child {
    Command::new(BIN)
        .args(["preset", "save", out, "--from"])
        .arg(from)
        .current_dir(dir)
        .env_remove("CEMPACK_TEST_FAULT")
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("the binary runs")
}

/// The temporary files of interrupted writes of `name` in `dir`.
fn temporaries(dir: &Path, name: &str) -> Vec<PathBuf> {
    let prefix = format!(".{name}.");
    std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| {
            p.file_name().is_some_and(|n| {
                n.to_string_lossy().starts_with(&prefix) && n.to_string_lossy().ends_with(".tmp")
            })
        })
        .collect()
}

#[test]
fn a_preset_save_killed_at_any_instant_leaves_the_old_file_or_the_new_one() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let sources = [source(dir, "a.ron", "0.3"), source(dir, "b.ron", "0.45")];
    // What a complete save of each source writes.
    let mut complete = Vec::new();
    for (k, s) in sources.iter().enumerate() {
        let st = save(dir, &format!("ref{k}.ron"), s).wait().unwrap();
        assert!(st.success());
        complete.push(std::fs::read(dir.join(format!("ref{k}.ron"))).unwrap());
    }
    // How long a warm save takes: the median of several, since the first runs of a fresh
    // binary are slower by far, and kill instants scaled to those would all fall after it.
    let mut runs: Vec<Duration> = (0..7)
        .map(|r| {
            let t = Instant::now();
            let st = save(dir, "warm.ron", &sources[r % 2]).wait().unwrap();
            assert!(st.success());
            t.elapsed()
        })
        .collect();
    runs.sort();
    let took = runs[runs.len() / 2];
    assert_ne!(complete[0], complete[1]);
    assert!(save(dir, "p.ron", &sources[0]).wait().unwrap().success());
    let mut now = complete[0].clone();
    let seed = std::env::var("CEMPACK_KILL_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(5);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let (mut old, mut new, mut orphaned) = (0, 0, 0);
    for i in 0..60 {
        let k = (i + 1) % 2;
        let mut child = save(dir, "p.ron", &sources[k]);
        // From the start of the process to twice a save's usual length, spread evenly
        // over the 60 kills (one random instant in each sixtieth) so both ends are covered.
        let at = (i as f64 + rng.random::<f64>()) / 60.0;
        std::thread::sleep(took.mul_f64(2.0 * at));
        let _ = child.kill();
        let _ = child.wait();
        let after = std::fs::read(dir.join("p.ron")).unwrap();
        if after == now {
            old += 1;
        } else {
            assert_eq!(
                after, complete[k],
                "kill {i}: p.ron is neither the old preset nor the new one"
            );
            new += 1;
            now = after;
        }
        orphaned = orphaned.max(temporaries(dir, "p.ron").len());
    }
    eprintln!(
        "60 kills: {old} left the old preset, {new} the new one; up to {orphaned} temporary files"
    );
    assert!(
        old > 0 && new > 0,
        "the kills never fell before or after the rename: {old} / {new}"
    );
    // The next run, once the temporaries are older than a running save's could be, removes
    // them (a save takes milliseconds; the age guards a save running in parallel).
    for t in temporaries(dir, "p.ron") {
        let f = std::fs::File::options().write(true).open(&t).unwrap();
        f.set_modified(SystemTime::now() - Duration::from_secs(120))
            .unwrap();
    }
    assert!(save(dir, "p.ron", &sources[0]).wait().unwrap().success());
    assert_eq!(temporaries(dir, "p.ron"), Vec::<PathBuf>::new());
    assert_eq!(std::fs::read(dir.join("p.ron")).unwrap(), complete[0]);
}
