//! Fault: `cempack generate` killed with SIGKILL, then run again with `--resume`.
//! The resumed run continues from the last checkpoint `<out>.ckpt` and writes a pack equal,
//! byte for byte, to that of an uninterrupted run with the same arguments. Small N so that
//! it runs in seconds (the in-process version of this check is tests/dem/dem_assembly.rs).

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_cempack");

/// A small direct compression (protocol D) at 1 MPa, checkpointing after every chunk of
/// steps (`--checkpoint-every 0`).
fn generate(dir: &Path, out: &str, extra: &[&str]) -> Command {
    let mut c = Command::new(BIN);
    c.args(["generate", "--protocol", "D", "--n", "60", "--seed", "3"])
        .args(["--pressure", "1e6", "--inertial", "3e-3", "--quiet"])
        .args(["--checkpoint-every", "0", "--out", out])
        .args(extra)
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped());
    c
}

#[test]
fn sigkilled_generate_resumes_to_the_same_pack() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path();
    let full = generate(dir, "full.cpk", &[]).output().unwrap();
    assert!(full.status.success(), "{full:?}");
    assert!(
        !dir.join("full.cpk.ckpt").exists(),
        "checkpoint left after success"
    );

    // Kill as soon as the first checkpoint exists (SIGKILL: no cleanup of any kind).
    let mut child = generate(dir, "part.cpk", &[]).spawn().unwrap();
    let ck = dir.join("part.cpk.ckpt");
    let t = Instant::now();
    while !ck.exists() {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the run ended before its first checkpoint"
        );
        assert!(t.elapsed() < Duration::from_secs(120), "no checkpoint");
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().unwrap(); // SIGKILL on unix
    let st = child.wait().unwrap();
    assert!(!st.success(), "the run finished before the kill: {st:?}");
    assert!(
        !dir.join("part.cpk").exists(),
        "the kill came too late: the pack was already written"
    );

    let resumed = generate(dir, "part.cpk", &["--resume"]).output().unwrap();
    let err = String::from_utf8_lossy(&resumed.stderr);
    assert!(resumed.status.success(), "{resumed:?}");
    let step: u64 = err
        .split("at step ")
        .nth(1)
        .and_then(|s| s.split_whitespace().next())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("no 'resuming … at step N' line: {err}"));
    assert!(step > 0, "resumed from step 0: {err}");
    assert_eq!(
        std::fs::read(dir.join("part.cpk")).unwrap(),
        std::fs::read(dir.join("full.cpk")).unwrap(),
        "the resumed pack differs from the uninterrupted one"
    );
    assert!(!ck.exists(), "checkpoint left after the resumed run");
}
