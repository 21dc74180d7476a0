//! Preset files for the application: load, atomic save, and listing of `presets/`.
//!
//! The format belongs to the engine ([`crate::preset`]); this module is the app's only
//! door to it.

use crate::preset::{self, Preset};
use crate::scenario::Scenario;
use crate::{Error, Result};
use std::path::{Path, PathBuf};

/// Read a preset ([`crate::preset::load`]: errors name `file:line:col`).
pub fn load(path: &Path) -> Result<Scenario> {
    Ok(preset::load(path)?.scenario)
}

/// Parse preset text; `place` names the source in errors.
pub fn parse(text: &str, place: &str) -> Result<Scenario> {
    Ok(preset::parse(text, place)?.scenario)
}

/// Save `scenario` as a preset at `path` atomically ([`crate::preset::save`]: temporary
/// file + rename, the previous preset survives any failure), creating the directory.
pub fn save(path: &Path, scenario: &Scenario) -> Result<()> {
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir.display(), e))?;
    preset::save(
        &Preset::new(scenario.clone(), "saved from the cempack application"),
        path,
    )
}

/// File names of the presets (`*.ron`) in `dir`, sorted; empty if `dir` does not exist.
pub fn list(dir: &Path) -> Result<Vec<String>> {
    let rd = match std::fs::read_dir(dir) {
        Ok(rd) => rd,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(vec![]),
        Err(e) => return Err(Error::io(dir.display(), e)),
    };
    let mut v: Vec<String> = rd
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".ron"))
        .collect();
    v.sort();
    Ok(v)
}

/// The presets directory the app saves into: `presets/` under the working directory.
pub fn default_dir() -> PathBuf {
    PathBuf::from("presets")
}
