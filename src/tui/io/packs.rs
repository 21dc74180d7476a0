//! The packs typed into the application's `O` prompt: a pack file, a folder of pack files or
//! a pattern, resolved and checked as `--pack` is on the command line.

use crate::scenario::flags::{self, Given};
use crate::scenario::{Samples, Scenario, check_packs};
use std::path::PathBuf;

/// `scenario` on the packs `typed` (one file: that pack; a folder or a pattern matching
/// several: a sample set, averaged over all its packs), with every pack read and checked
/// first ([`check_packs`]), so that a refusal leaves the scenario as it was.
pub fn open(typed: &str, mut scenario: Scenario) -> crate::Result<Scenario> {
    let packs = vec![PathBuf::from(typed)];
    let files = flags::pack_files(&packs)?;
    // A scenario's sample choice belongs to its old source: the new one starts afresh.
    scenario.samples = Samples::One(0);
    let given = Given {
        packs,
        all_samples: files.len() > 1,
        ..Given::default()
    };
    let s = flags::apply(scenario, &given)?;
    check_packs(&s)?;
    Ok(s)
}
