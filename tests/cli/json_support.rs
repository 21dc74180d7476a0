//! Shared by the tests that read the binary's `--json`: run it (no `CEMPACK_ASSETS`, so the
//! shipped states are read), parse its output, read a number.

use serde_json::Value;
use std::process::{Command, Output};

/// The binary with `args`, without `CEMPACK_ASSETS`.
pub fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cempack"))
        .args(args)
        .env_remove("CEMPACK_ASSETS")
        .output()
        .unwrap()
}

/// The JSON the binary prints with `args`, after checking that it succeeded.
pub fn json(args: &[&str]) -> Value {
    let o = run(args);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_slice(&o.stdout).unwrap()
}

/// The number under `key`.
pub fn f(v: &Value, key: &str) -> f64 {
    v[key].as_f64().unwrap_or_else(|| panic!("{key} in {v}"))
}
