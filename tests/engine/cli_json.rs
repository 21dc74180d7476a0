//! Running the `cempack` binary of this build and reading its `--json` output.

use std::process::Command;

/// `cempack ARGS` parsed as JSON; fails the test with the arguments and stderr if it fails.
pub fn cempack(args: &[&str]) -> serde_json::Value {
    let o = Command::new(env!("CARGO_BIN_EXE_cempack"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_slice(&o.stdout).unwrap()
}

/// The number under `key`; fails the test when it is missing or null.
pub fn num(v: &serde_json::Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} missing or null"))
}
