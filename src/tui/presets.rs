//! Preset files for the application: load, atomic save, and listing of `presets/`.
//!
//! The format belongs to the engine (`scenario` presets); this module is the app's only
//! door to it, so the app never parses RON itself once the engine's reader exists.

use crate::scenario::{SCENARIO_VERSION, Scenario};
use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use std::io::Write;
use std::path::{Path, PathBuf};

/// A preset file: a versioned scenario.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct PresetFile {
    /// Format version ([`SCENARIO_VERSION`]).
    version: u32,
    scenario: Scenario,
}

/// Read a preset; errors name `file:line:col`.
pub fn load(path: &Path) -> Result<Scenario> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path.display(), e))?;
    parse(&text, &path.display().to_string())
}

/// Parse preset text; `place` names the source in errors.
pub fn parse(text: &str, place: &str) -> Result<Scenario> {
    let p: PresetFile = ron::from_str(text).map_err(|e| {
        Error::format(
            format!("{place}:{}:{}", e.span.start.line, e.span.start.col),
            e.code,
        )
    })?;
    if p.version != SCENARIO_VERSION {
        return Err(Error::format(
            format!("{place}: version"),
            format!(
                "preset version {} is not supported (expected {SCENARIO_VERSION})",
                p.version
            ),
        ));
    }
    Ok(p.scenario)
}

/// Write `scenario` to `path` atomically: a temporary file in the same directory is
/// written, flushed and renamed over the target, so the previous preset survives any
/// failure. Creates the directory if needed.
pub fn save(path: &Path, scenario: &Scenario) -> Result<()> {
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir.display(), e))?;
    let text = ron::ser::to_string_pretty(
        &PresetFile {
            version: SCENARIO_VERSION,
            scenario: scenario.clone(),
        },
        ron::ser::PrettyConfig::default(),
    )
    .map_err(|e| Error::format(path.display(), e))?;
    let mut tmp = tempfile::NamedTempFile::new_in(dir).map_err(|e| Error::io(dir.display(), e))?;
    tmp.write_all(text.as_bytes())
        .and_then(|_| tmp.as_file().sync_all())
        .map_err(|e| Error::io(path.display(), e))?;
    tmp.persist(path)
        .map_err(|e| Error::io(path.display(), e.error))?;
    Ok(())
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
