//! The scenario of the last run, so that quitting loses nothing: written (one atomic
//! write, as a preset) when the application ends, read when it starts without a preset,
//! a pack or `--fresh`. It lives in `$XDG_STATE_HOME/cempack/last.ron`, else
//! `~/.local/state/cempack/last.ron`.

use crate::Result;
use crate::scenario::Scenario;
use std::ffi::OsString;
use std::path::{Path, PathBuf};

/// The file's name in the state folder.
pub const FILE: &str = "last.ron";

/// Where the last scenario is kept, from the environment.
pub fn path() -> PathBuf {
    path_from(std::env::var_os("XDG_STATE_HOME"), std::env::var_os("HOME"))
}

/// [`path`] from the values of `XDG_STATE_HOME` and `HOME` (empty = unset); `None` of
/// both: a file in the working directory's `cempack-state/`.
pub fn path_from(xdg: Option<OsString>, home: Option<OsString>) -> PathBuf {
    let nonempty = |v: Option<OsString>| v.filter(|v| !v.is_empty());
    let dir = match (nonempty(xdg), nonempty(home)) {
        (Some(x), _) => PathBuf::from(x).join("cempack"),
        (None, Some(h)) => PathBuf::from(h).join(".local/state/cempack"),
        (None, None) => PathBuf::from("cempack-state"),
    };
    dir.join(FILE)
}

/// Keep `scenario` at `path` (atomically: a killed write leaves the previous file whole).
pub fn save(path: &Path, scenario: &Scenario) -> Result<()> {
    super::presets::save(path, scenario, "the scenario of the application's last run")
}

/// The scenario kept at `path`: `Ok(None)` when there is none, an error (with the file's
/// place) when it cannot be read or is no longer valid.
pub fn load(path: &Path) -> Result<Option<Scenario>> {
    if !path.exists() {
        return Ok(None);
    }
    super::presets::load(path).map(Some)
}
