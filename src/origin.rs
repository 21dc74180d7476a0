//! The provenance of this program's outputs ([`crate::provenance`]): version, the commit it
//! was built from, the command line, the scenarios and the packs read. The command line,
//! the terminal application's exports and the figures all take it from here, so that
//! every output carries the same block.

use crate::provenance::{PackDigest, Provenance};
use crate::scenario::Scenario;

/// The git commit the program was built from, or `unknown` (set by `build.rs`).
pub const COMMIT: &str = env!("CEMPACK_COMMIT");

/// What `cempack --version` prints after the program name: the version and the commit.
pub const VERSION: &str = concat!(
    env!("CARGO_PKG_VERSION"),
    " (commit ",
    env!("CEMPACK_COMMIT"),
    ")"
);

/// The provenance of an output of this run: `scenarios` computed, `packs` read.
pub fn of(scenarios: Vec<Scenario>, packs: &[PackDigest]) -> Provenance {
    let mut p = Provenance {
        program: "cempack".into(),
        version: env!("CARGO_PKG_VERSION").into(),
        commit: COMMIT.into(),
        command: std::env::args_os()
            .map(|a| a.to_string_lossy().into_owned())
            .collect(),
        scenarios,
        packs: Vec::new(),
    };
    p.add_packs(packs);
    p
}

/// `value` serialised with a `provenance` key after its own keys (which keep their order).
#[derive(serde::Serialize)]
pub struct With<'a, T: serde::Serialize> {
    #[serde(flatten)]
    pub value: &'a T,
    pub provenance: &'a Provenance,
}
