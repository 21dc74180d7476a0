//! Presets: a [`Scenario`] saved as RON, with a format `version`.
//!
//! ```ron
//! (
//!     version: 1,
//!     description: "hydrate bridging, α = 0.2",
//!     scenario: (
//!         morphology: Bridging(alpha: 0.2, h0_d: 0.01),
//!         c0: 1.0,
//!     ),
//! )
//! ```
//!
//! Rules: unknown fields are errors (`deny_unknown_fields`), every field except `version` may
//! be omitted and takes its default ([`Scenario::default`]), errors name `file:line:col`,
//! and [`save`] is atomic: it writes a temporary file in the same directory and renames it
//! over the target, so an interrupted save never loses the previous preset.

use crate::error::{Error, Result};
use crate::scenario::{SCENARIO_VERSION, Scenario};
use serde::{Deserialize, Serialize};
use std::io::Write;
use std::path::Path;

/// A preset file: a scenario with its format version and a free description.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Preset {
    /// Format version; must equal [`SCENARIO_VERSION`] (older versions are migrated here when
    /// the format changes).
    pub version: u32,
    /// One line shown in the TUI's preset list (may be empty).
    #[serde(default)]
    pub description: String,
    /// The computation.
    #[serde(default)]
    pub scenario: Scenario,
}

impl Preset {
    /// A preset of the current version.
    pub fn new(scenario: Scenario, description: &str) -> Preset {
        Preset {
            version: SCENARIO_VERSION,
            description: description.to_string(),
            scenario,
        }
    }
}

/// Parse preset text; `origin` names the source in errors (a path, or e.g. "<embedded>").
pub fn parse(text: &str, origin: &str) -> Result<Preset> {
    let p: Preset = ron::from_str(text).map_err(|e| {
        Error::format(
            format!("{origin}:{}:{}", e.span.start.line, e.span.start.col),
            e.code,
        )
    })?;
    if p.version != SCENARIO_VERSION {
        return Err(Error::format(
            format!("{origin}: version"),
            format!(
                "preset format version {} is not supported (this cempack reads version {SCENARIO_VERSION})",
                p.version
            ),
        ));
    }
    p.scenario
        .validate()
        .map_err(|e| Error::format(origin, e))?;
    Ok(p)
}

/// Read and parse a preset file.
pub fn load(path: &Path) -> Result<Preset> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path.display(), e))?;
    parse(&text, &path.display().to_string())
}

/// The preset as pretty RON text.
pub fn to_text(preset: &Preset) -> Result<String> {
    let cfg = ron::ser::PrettyConfig::new().struct_names(false);
    ron::ser::to_string_pretty(preset, cfg)
        .map_err(|e| Error::Numerical(format!("cannot serialise the preset: {e}")))
}

/// Save atomically: write `path`'s sibling temporary file, flush and sync it, then rename it
/// over `path`. On any error the previous file is untouched.
pub fn save(preset: &Preset, path: &Path) -> Result<()> {
    let text = to_text(preset)?;
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let mut tmp = tempfile::NamedTempFile::new_in(dir).map_err(|e| Error::io(dir.display(), e))?;
    tmp.write_all(text.as_bytes())
        .and_then(|_| tmp.as_file().sync_all())
        .map_err(|e| Error::io(tmp.path().display(), e))?;
    tmp.persist(path)
        .map_err(|e| Error::io(path.display(), e.error))?;
    Ok(())
}
