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
//! over the target, so an interrupted save never loses the previous preset. The orphan
//! temporary file such a save leaves is removed by the next successful save of the same
//! preset once it is [`STALE_TMP_AGE`] old ([`remove_stale_temps`]).

use crate::error::{Error, Result};
use crate::scenario::{SCENARIO_VERSION, Scenario};
use serde::{Deserialize, Serialize};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Duration;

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

/// `base`, or the scenario of the preset file a `preset` flag names, with the other flags
/// applied ([`crate::scenario::flags::apply`]): `--preset FILE --alpha 0.3` in one call.
pub fn apply_flags(
    base: Scenario,
    flags: &[(String, crate::scenario::flags::FlagValue)],
) -> Result<Scenario> {
    let (preset, rest): (Vec<_>, Vec<_>) = flags.iter().cloned().partition(|(n, _)| n == "preset");
    let base = match preset.last() {
        Some((_, crate::scenario::flags::FlagValue::Text(p))) => load(Path::new(p))?.scenario,
        Some((_, v)) => return Err(Error::param("preset", v, "must be a file name")),
        None => base,
    };
    crate::scenario::flags::apply(base, &rest)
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

/// The RON field path of a parameter named as in [`Scenario::validate`] errors.
fn field_path(param: &str) -> &'static [&'static str] {
    match param {
        "c0" => &["c0"],
        "tol" => &["tol"],
        "alpha" => &["alpha"],
        "h0" => &["h0_d"],
        "delta" => &["delta"],
        "state" => &["State"],
        "grain-e" => &["grain", "young_pa"],
        "grain-nu" => &["grain", "poisson"],
        "grain-density" => &["grain", "density_kg_m3"],
        "cement-g" => &["cement", "shear_pa"],
        "cement-nu" => &["cement", "poisson"],
        "cement-density" => &["cement", "density_kg_m3"],
        _ => &[],
    }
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

/// Save atomically: write `path`'s sibling temporary file, flush and sync it, then rename it
/// over `path`. On any error the previous file is untouched. A process killed during the
/// save leaves the previous file (or, after the rename, the new one) and at most an orphan
/// temporary file `.<name>.<random>.tmp` beside it, which no reader looks at; after the
/// rename, a successful save removes the orphans of earlier saves of the same `path` that
/// are at least [`STALE_TMP_AGE`] old (best effort: a file that cannot be removed is left,
/// the save still succeeds).
pub fn save(preset: &Preset, path: &Path) -> Result<()> {
    let text = to_text(preset)?;
    let dir = parent_dir(path);
    let name = path
        .file_name()
        .map_or("preset".into(), |n| n.to_string_lossy());
    let mut tmp = tempfile::Builder::new()
        .prefix(&format!(".{name}."))
        .rand_bytes(TMP_RAND_LEN)
        .suffix(".tmp")
        .tempfile_in(dir)
        .map_err(|e| Error::io(dir.display(), e))?;
    let bytes = text.as_bytes();
    let half = bytes.len() / 2;
    tmp.write_all(&bytes[..half])
        .and_then(|_| {
            test_fault("save-mid-write", tmp.as_file());
            tmp.write_all(&bytes[half..])
        })
        .and_then(|_| tmp.as_file().sync_all())
        .map_err(|e| Error::io(tmp.path().display(), e))?;
    test_fault("save-before-rename", tmp.as_file());
    tmp.persist(path)
        .map_err(|e| Error::io(path.display(), e.error))?;
    let _ = remove_stale_temps(path, STALE_TMP_AGE);
    Ok(())
}

/// The directory `path` is in ("." for a bare file name), where a save's temporary file goes.
fn parent_dir(path: &Path) -> &Path {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    }
}

/// Random characters in a save's temporary file name `.<name>.<random>.tmp`.
const TMP_RAND_LEN: usize = 6;

/// Age (time since last modification) from which a save's temporary file is taken for the
/// orphan of a killed save. A save writes a few hundred bytes and renames within
/// milliseconds, so a temporary file untouched for a minute belongs to no running save;
/// younger ones are left alone (another process may be saving the same preset right now).
pub const STALE_TMP_AGE: Duration = Duration::from_secs(60);

/// Remove the temporary files `.<name>.<random>.tmp` of interrupted saves of `path` (exactly
/// [`save`]'s naming: `<random>` is 6 ASCII letters or digits; regular files only) that were
/// last modified at least `min_age` ago; other presets' temporaries and younger files are
/// kept. Returns the removed paths, sorted. Errors: the directory cannot be read.
pub fn remove_stale_temps(path: &Path, min_age: Duration) -> Result<Vec<PathBuf>> {
    let dir = parent_dir(path);
    let Some(name) = path.file_name().map(|n| n.to_string_lossy()) else {
        return Ok(vec![]);
    };
    let prefix = format!(".{name}.");
    let is_orphan_name = |f: &str| {
        f.strip_prefix(prefix.as_str())
            .and_then(|r| r.strip_suffix(".tmp"))
            .is_some_and(|r| {
                r.len() == TMP_RAND_LEN && r.bytes().all(|c| c.is_ascii_alphanumeric())
            })
    };
    let mut removed = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(|e| Error::io(dir.display(), e))? {
        let Ok(entry) = entry else { continue };
        let file = entry.path();
        if !is_orphan_name(&entry.file_name().to_string_lossy()) {
            continue;
        }
        let stale = std::fs::symlink_metadata(&file).is_ok_and(|m| {
            m.is_file()
                && m.modified()
                    .ok()
                    .and_then(|t| t.elapsed().ok())
                    .is_some_and(|age| age >= min_age)
        });
        if stale && std::fs::remove_file(&file).is_ok() {
            removed.push(file);
        }
    }
    removed.sort();
    Ok(removed)
}

/// Test-only fault injection (debug builds only; the fault tests): when the variable
/// `CEMPACK_TEST_FAULT` equals `point`, the process aborts there, like a kill at that
/// instant (no destructor runs, so the temporary file stays behind). Release builds ignore
/// the variable.
fn test_fault(point: &str, file: &std::fs::File) {
    if cfg!(debug_assertions) && std::env::var("CEMPACK_TEST_FAULT").as_deref() == Ok(point) {
        let _ = file.sync_all();
        std::process::abort();
    }
}
