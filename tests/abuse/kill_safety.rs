//! Kill safety: the real binary killed (SIGKILL) at random instants while it writes a
//! preset, or the bond-force CSV and the 3D export files; every time each file is the old
//! one or the new one, byte for byte, never a mix or a truncated one, and no temporary file
//! is left once the next run has started.

use crate::tmux::BIN;
use rand::{RngExt, SeedableRng};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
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

/// The binary with `args`, in `dir`, silent.
fn spawn(dir: &Path, args: &[String]) -> Child {
    Command::new(BIN)
        .args(args)
        .current_dir(dir)
        .env_remove("CEMPACK_TEST_FAULT")
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("the binary runs")
}

/// The temporary files of interrupted writes of `file` (in its folder).
pub fn temporaries(file: &Path) -> Vec<PathBuf> {
    let dir = file.parent().unwrap();
    let prefix = format!(".{}.", file.file_name().unwrap().to_string_lossy());
    std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.path())
        .filter(|p| {
            p.file_name().is_some_and(|n| {
                n.to_string_lossy().starts_with(&prefix) && n.to_string_lossy().ends_with(".tmp")
            })
        })
        .collect()
}

/// Two runs of the binary (k = 0, 1) that write different bytes to the same files.
pub trait Runs {
    /// Run `k` to its end; returns how long it took from the instant its writes may start.
    fn complete(&self, k: usize) -> Duration;
    /// Run `k`, killed (SIGKILL) `at` after the instant its writes may start; returns once
    /// the process is gone.
    fn killed(&self, k: usize, at: Duration);
}

/// A command line whose whole run may write: `run(k)` is its arguments.
struct CommandLine<F> {
    dir: PathBuf,
    run: F,
}

impl<F: Fn(usize) -> Vec<String>> Runs for CommandLine<F> {
    fn complete(&self, k: usize) -> Duration {
        let t = Instant::now();
        let st = spawn(&self.dir, &(self.run)(k)).wait().unwrap();
        assert!(st.success(), "run {k} fails: {:?}", (self.run)(k));
        t.elapsed()
    }

    fn killed(&self, k: usize, at: Duration) {
        let mut child = spawn(&self.dir, &(self.run)(k));
        std::thread::sleep(at);
        let _ = child.kill();
        let _ = child.wait();
    }
}

/// Kill `runs` (k = 0, 1 alternately) `kills` times at instants spread from the start of its
/// writes to twice a run's length; after each kill every one of `files` must be what it was
/// or what a complete run `k` writes. Then one more complete run must remove the orphaned
/// temporary files.
pub fn kill_while_writing(runs: &impl Runs, files: &[PathBuf], kills: usize) {
    let read = |f: &Path| std::fs::read(f).unwrap_or_default();
    // What a complete run of each kind writes.
    let mut complete = Vec::new();
    for k in 0..2 {
        runs.complete(k);
        complete.push(files.iter().map(|f| read(f)).collect::<Vec<_>>());
    }
    for (f, (a, b)) in files.iter().zip(complete[0].iter().zip(&complete[1])) {
        assert!(a != b, "{}: the two runs write the same bytes", f.display());
    }
    // How long a warm run takes: the median of several, since the first runs of a fresh
    // binary are slower by far, and kill instants scaled to those would all fall after it.
    let mut took: Vec<Duration> = (0..5).map(|r| runs.complete(r % 2)).collect();
    took.sort();
    let took = took[took.len() / 2];
    runs.complete(0);
    let mut now = complete[0].clone();
    let seed = std::env::var("CEMPACK_KILL_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(5);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let (mut old, mut new, mut orphaned) = (0, 0, 0);
    for i in 0..kills {
        let k = (i + 1) % 2;
        // One random instant in each of `kills` equal slices of [0, 2 × took], so that both
        // ends are covered.
        let at = (i as f64 + rng.random::<f64>()) / kills as f64;
        runs.killed(k, took.mul_f64(2.0 * at));
        for (n, f) in files.iter().enumerate() {
            let after = read(f);
            if after == now[n] {
                old += 1;
            } else {
                assert!(
                    after == complete[k][n],
                    "kill {i}: {} is neither the old file nor the new one ({} bytes)",
                    f.display(),
                    after.len()
                );
                new += 1;
                now[n] = after;
            }
            orphaned = orphaned.max(temporaries(f).len());
        }
    }
    eprintln!(
        "{kills} kills × {} files (a run {took:?}): {old} left the old file, {new} the new \
         one; up to {orphaned} temporary files",
        files.len()
    );
    assert!(
        old > 0 && new > 0,
        "the kills never fell before or after the renames: {old} / {new}"
    );
    // The next run, once the temporaries are older than a running write's could be, removes
    // them (a write takes milliseconds; the age guards a write running in parallel).
    for f in files {
        for t in temporaries(f) {
            let h = std::fs::File::options().write(true).open(&t).unwrap();
            h.set_modified(SystemTime::now() - Duration::from_secs(120))
                .unwrap();
        }
    }
    runs.complete(0);
    for (n, f) in files.iter().enumerate() {
        assert_eq!(temporaries(f), Vec::<PathBuf>::new(), "{}", f.display());
        assert!(
            read(f) == complete[0][n],
            "{} is not the complete file",
            f.display()
        );
    }
}

#[test]
fn a_preset_save_killed_at_any_instant_leaves_the_old_file_or_the_new_one() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let sources = [source(dir, "a.ron", "0.3"), source(dir, "b.ron", "0.45")];
    let run = |k: usize| {
        let from = sources[k].to_string_lossy().into_owned();
        ["preset", "save", "p.ron", "--from", &from]
            .map(String::from)
            .to_vec()
    };
    let runs = CommandLine {
        dir: dir.to_path_buf(),
        run,
    };
    kill_while_writing(&runs, &[dir.join("p.ron")], 60);
}

#[test]
fn an_export_killed_at_any_instant_leaves_each_file_old_or_new() {
    let d = tempfile::tempdir().unwrap();
    let run = |k: usize| {
        // Different bond sets (h0), so that every file differs between the two.
        let (alpha, h0) = [("0.2", "0.01"), ("0.3", "0.02")][k];
        [
            "solve",
            "--alpha",
            alpha,
            "--h0",
            h0,
            "--bond-forces",
            "shear",
            "--bond-forces-out",
            "f.csv",
            "--export-3d",
            "f.vtp",
            "--export-3d",
            "f.data",
        ]
        .map(String::from)
        .to_vec()
    };
    let runs = CommandLine {
        dir: d.path().to_path_buf(),
        run,
    };
    let files = ["f.csv", "f.vtp", "f.data", "f.bonds"].map(|f| d.path().join(f));
    kill_while_writing(&runs, &files, 20);
}
