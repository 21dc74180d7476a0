//! The first-start overlay's memory: a small file beside the last run's scenario
//! (`$XDG_STATE_HOME/cempack/welcomed`, else `~/.local/state/cempack/welcomed`), written
//! (atomically) when the overlay is dismissed, so that it is shown on the very first
//! start only. `--fresh` is about the scenario (the default instead of the last run's)
//! and leaves this flag alone: the overlay's keys are in `?` too.

use crate::Result;
use std::path::{Path, PathBuf};

/// The file's name, in the folder of [`crate::tui::io::last`]'s file.
pub const FILE: &str = "welcomed";

/// The flag file beside the last run's scenario kept at `last`.
pub fn beside(last: &Path) -> PathBuf {
    last.with_file_name(FILE)
}

/// The flag file to write when the overlay is dismissed, if this start shows it: on the
/// first start only (no flag at `flag`).
pub fn shown_at_start(flag: &Path) -> Option<PathBuf> {
    (!flag.exists()).then(|| flag.to_path_buf())
}

/// Remember that the overlay was seen (the folder is made if needed; one atomic write).
pub fn remember(flag: &Path) -> Result<()> {
    if let Some(dir) = flag.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| crate::Error::io(dir.display(), e))?;
    }
    crate::atomic::write(
        flag,
        b"the first-start overlay of cempack was dismissed; remove this file to see it again\n",
    )
}
