//! Shared by the tests/bad_input_*.rs catalogues: run the real binary and check that a bad
//! input gives exactly one stderr line `error: …` naming the problem and the place, exit
//! status 2 and no panic.
#![allow(dead_code)]

use std::path::Path;
use std::process::{Command, Output};

pub const BIN: &str = env!("CARGO_BIN_EXE_cempack");

/// Run the binary in `dir` with `args`, with no terminal and an address-space limit of
/// 2 GiB (through the shell's `ulimit -v`): an allocation bomb then fails the run (abort,
/// not exit 2) instead of passing unnoticed on a machine with memory to spare.
pub fn run_in(dir: &Path, args: &[&str]) -> Output {
    Command::new("sh")
        .arg("-c")
        .arg("ulimit -v 2097152 && exec \"$0\" \"$@\"")
        .arg(BIN)
        .args(args)
        .current_dir(dir)
        .env_remove("CEMPACK_TEST_PANIC")
        .env_remove("CEMPACK_TEST_FAULT")
        .stdin(std::process::Stdio::null())
        .output()
        .expect("the binary runs")
}

/// The stderr line of a refused input, after checking exit 2, one line, no panic, and
/// that it contains each of `needles` (case-sensitive).
pub fn refused(out: &Output, needles: &[&str]) -> String {
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(
        !err.contains("panicked") && !err.contains("RUST_BACKTRACE"),
        "panic: {err}"
    );
    assert_eq!(
        out.status.code(),
        Some(2),
        "exit status {:?}, stderr: {err}",
        out.status
    );
    assert_eq!(err.lines().count(), 1, "not one line: {err:?}");
    assert!(err.starts_with("error: "), "{err}");
    for n in needles {
        assert!(err.contains(n), "{n:?} missing from: {err}");
    }
    err
}

/// Files in `dir` (names), sorted: to show that nothing half-written was left behind.
pub fn names_in(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// Whether this process runs as root (then permission bits do not block it).
pub fn is_root() -> bool {
    Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "0")
}

/// Run the binary as the unprivileged user `nobody` (uid/gid 65534) when the tests run as
/// root, so that permission bits are enforced; as a normal user, run it directly.
pub fn run_unprivileged(dir: &Path, args: &[&str]) -> Output {
    let mut c = if is_root() {
        let mut c = Command::new("setpriv");
        c.args(["--reuid=65534", "--regid=65534", "--clear-groups", "--"])
            .arg(BIN);
        c
    } else {
        Command::new(BIN)
    };
    c.args(args)
        .current_dir(dir)
        .stdin(std::process::Stdio::null())
        .output()
        .expect("the binary runs")
}

/// A temporary directory that the unprivileged user can enter (mode 0755).
pub fn open_tempdir() -> tempfile::TempDir {
    use std::os::unix::fs::PermissionsExt;
    let d = tempfile::tempdir().unwrap();
    std::fs::set_permissions(d.path(), std::fs::Permissions::from_mode(0o755)).unwrap();
    d
}
