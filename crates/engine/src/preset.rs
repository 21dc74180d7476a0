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
//! and [`save`] is atomic ([`crate::atomic`]): it writes a temporary file in the same
//! directory and renames it over the target, so an interrupted save never loses the previous
//! preset. The orphan temporary file such a save leaves is removed by the next successful
//! write of the same preset once it is [`crate::atomic::STALE_TMP_AGE`] old.

use crate::error::{Error, Result};
use crate::scenario::{SCENARIO_VERSION, Scenario};
use serde::{Deserialize, Serialize};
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

/// Parse preset text; `origin` names the source in errors (a path, or e.g. "`<embedded>`").
///
/// Every error names `origin:line:col`: syntax and type errors where RON found them, an
/// unsupported version at the `version` field, an out-of-range value at its field.
pub fn parse(text: &str, origin: &str) -> Result<Preset> {
    if text.trim().is_empty() {
        return Err(Error::format(
            format!("{origin}:1:1"),
            "empty file (a preset needs at least `(version: 1)`)",
        ));
    }
    let p: Preset = ron::from_str(text).map_err(|e| {
        Error::format(
            format!("{origin}:{}:{}", e.span.start.line, e.span.start.col),
            e.code,
        )
    })?;
    let place = |path: &[&str]| match locate(text, path) {
        Some((line, col)) => format!("{origin}:{line}:{col}"),
        None => origin.to_string(),
    };
    if p.version != SCENARIO_VERSION {
        return Err(Error::format(
            place(&["version"]),
            format!(
                "preset format version {} is not supported (this cempack reads version {SCENARIO_VERSION})",
                p.version
            ),
        ));
    }
    p.scenario.validate().map_err(|e| {
        let path = match &e {
            Error::Param { name, .. } => field_path(name),
            _ => &[],
        };
        Error::format(place(path), e)
    })?;
    Ok(p)
}

/// The RON field path of a parameter named as in [`Scenario::validate`] errors (its
/// catalogue entry's), from the `scenario` key on.
fn field_path(param: &str) -> &'static [&'static str] {
    crate::catalogue::Param::find(param).map_or(&[], |p| p.def().preset)
}

/// 1-based line and column of the last key of `path` in RON `text`: the keys are found in
/// order, each as an identifier followed by `:` (a field) or `(` (a variant), outside
/// strings and comments.
fn locate(text: &str, path: &[&str]) -> Option<(usize, usize)> {
    let b = text.as_bytes();
    let ident = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    let (mut i, mut want, mut found) = (0, 0, None);
    while i < b.len() && want < path.len() {
        match b[i] {
            b'"' => {
                i += 1;
                while i < b.len() && b[i] != b'"' {
                    i += if b[i] == b'\\' { 2 } else { 1 };
                }
                i += 1;
            }
            b'/' if b.get(i + 1) == Some(&b'/') => {
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
            }
            b'/' if b.get(i + 1) == Some(&b'*') => {
                i += 2;
                while i + 1 < b.len() && !(b[i] == b'*' && b[i + 1] == b'/') {
                    i += 1;
                }
                i += 2;
            }
            c if ident(c) => {
                let start = i;
                while i < b.len() && ident(b[i]) {
                    i += 1;
                }
                let next = b[i..].iter().find(|c| !c.is_ascii_whitespace());
                if &text[start..i] == path[want] && matches!(next, Some(b':' | b'(')) {
                    want += 1;
                    found = Some(start);
                }
            }
            _ => i += 1,
        }
    }
    let at = found.filter(|_| want == path.len())?;
    let line = text[..at].matches('\n').count() + 1;
    let col = text[..at]
        .rsplit('\n')
        .next()
        .map_or(0, |l| l.chars().count())
        + 1;
    Some((line, col))
}

/// Read and parse a preset file.
pub fn load(path: &Path) -> Result<Preset> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path.display(), e))?;
    let text = String::from_utf8(bytes).map_err(|e| {
        Error::format(
            path.display(),
            format!(
                "not UTF-8 text (invalid byte at offset {}): a preset is a RON text file",
                e.utf8_error().valid_up_to()
            ),
        )
    })?;
    parse(&text, &path.display().to_string())
}

/// The preset as pretty RON text.
pub fn to_text(preset: &Preset) -> Result<String> {
    let cfg = ron::ser::PrettyConfig::new().struct_names(false);
    ron::ser::to_string_pretty(preset, cfg)
        .map_err(|e| Error::Numerical(format!("cannot serialise the preset: {e}")))
}

/// Save atomically ([`crate::atomic::write`]): the previous file survives any failure, a
/// killed save leaves at most an orphan temporary file `.<name>.<random>.tmp` beside it, and
/// a successful save removes the stale orphans of earlier saves of the same `path`.
pub fn save(preset: &Preset, path: &Path) -> Result<()> {
    crate::atomic::write(path, to_text(preset)?.as_bytes())
}
