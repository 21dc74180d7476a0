//! Preset files for the application: the shipped presets (embedded, read-only), the user's
//! preset directory, load, and an atomic save that keeps the file's comment header (a new
//! file gets the mode the umask allows, 0644 under the usual 022).
//!
//! The format belongs to the engine ([`crate::preset`]); this module is the app's only
//! door to it.

use crate::preset::{self, Preset};
use crate::scenario::Scenario;
use crate::{Error, Result};
use std::path::{Path, PathBuf};

/// The presets shipped with cempack (`presets/*.ron`), embedded in the binary so that they
/// are offered from any working directory and can never be overwritten: (file name, text).
pub const SHIPPED: &[(&str, &str)] = &[
    ("default.ron", include_str!("../../../presets/default.ron")),
    (
        "c0-zero-state4.ron",
        include_str!("../../../presets/c0-zero-state4.ron"),
    ),
    (
        "coating-state3.ron",
        include_str!("../../../presets/coating-state3.ron"),
    ),
    (
        "coating-state4.ron",
        include_str!("../../../presets/coating-state4.ron"),
    ),
    (
        "hydrate-bridging-state1.ron",
        include_str!("../../../presets/hydrate-bridging-state1.ron"),
    ),
    (
        "hydrate-bridging-state2.ron",
        include_str!("../../../presets/hydrate-bridging-state2.ron"),
    ),
    (
        "hydrate-bridging-state3.ron",
        include_str!("../../../presets/hydrate-bridging-state3.ron"),
    ),
    (
        "hydrate-bridging-state4.ron",
        include_str!("../../../presets/hydrate-bridging-state4.ron"),
    ),
    (
        "hydrate-bridging-state5.ron",
        include_str!("../../../presets/hydrate-bridging-state5.ron"),
    ),
    (
        "hydrate-bridging-state6.ron",
        include_str!("../../../presets/hydrate-bridging-state6.ron"),
    ),
    (
        "hydrate-bridging-state7.ron",
        include_str!("../../../presets/hydrate-bridging-state7.ron"),
    ),
    (
        "hydrate-bridging-state8.ron",
        include_str!("../../../presets/hydrate-bridging-state8.ron"),
    ),
    (
        "stiff-cement-state4.ron",
        include_str!("../../../presets/stiff-cement-state4.ron"),
    ),
];

/// One entry of the open list.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Item {
    /// File name (`name.ron`).
    pub name: String,
    /// True for a shipped (embedded, read-only) preset.
    pub shipped: bool,
}

/// Where a preset to open comes from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Origin {
    /// A shipped preset (its file name in [`SHIPPED`]).
    Shipped(String),
    /// A file of the user's preset directory.
    File(PathBuf),
}

/// Read a preset ([`crate::preset::load`]: errors name `file:line:col`).
pub fn load(path: &Path) -> Result<Scenario> {
    Ok(preset::load(path)?.scenario)
}

/// Parse preset text; `place` names the source in errors.
pub fn parse(text: &str, place: &str) -> Result<Scenario> {
    Ok(preset::parse(text, place)?.scenario)
}

/// Open a preset from its origin.
pub fn open(origin: &Origin) -> Result<Scenario> {
    match origin {
        Origin::File(p) => load(p),
        Origin::Shipped(name) => {
            let text = shipped_text(name)
                .ok_or_else(|| Error::io(name, "no shipped preset of this name"))?;
            parse(text, &format!("{name} (shipped)"))
        }
    }
}

/// The text of the shipped preset `name` (with or without `.ron`).
pub fn shipped_text(name: &str) -> Option<&'static str> {
    let want = name.trim_end_matches(".ron");
    SHIPPED
        .iter()
        .find(|(n, _)| n.trim_end_matches(".ron") == want)
        .map(|(_, t)| *t)
}

/// True if `name` (with or without `.ron`) is a shipped preset's name.
pub fn is_shipped(name: &str) -> bool {
    shipped_text(name).is_some()
}

/// Save `scenario` as a preset at `path` atomically ([`crate::atomic::write`]: temporary
/// file + rename, the previous preset survives any failure), creating the directory. The
/// leading `//` comment lines of a file being replaced are kept; a new file gets mode 0666
/// minus the umask, a replaced one keeps its mode.
pub fn save(path: &Path, scenario: &Scenario, description: &str) -> Result<()> {
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir.display(), e))?;
    let header = std::fs::read_to_string(path)
        .map(|t| comment_header(&t))
        .unwrap_or_default();
    let body = preset::to_text(&Preset::new(scenario.clone(), description))?;
    let text = if header.is_empty() {
        body
    } else {
        format!("{header}{body}\n")
    };
    crate::atomic::write(path, text.as_bytes())
}

/// The leading comment lines (`//…`) of a preset text, each with its newline.
pub fn comment_header(text: &str) -> String {
    text.lines()
        .take_while(|l| l.trim_start().starts_with("//"))
        .map(|l| format!("{l}\n"))
        .collect()
}

/// The open list: the `*.ron` files of `dir`, sorted, then the shipped presets (marked);
/// a missing `dir` lists only the shipped ones.
pub fn list(dir: &Path) -> Result<Vec<Item>> {
    let mut v: Vec<Item> = list_dir(dir)?
        .into_iter()
        .map(|name| Item {
            name,
            shipped: false,
        })
        .collect();
    v.extend(SHIPPED.iter().map(|(n, _)| Item {
        name: n.to_string(),
        shipped: true,
    }));
    Ok(v)
}

/// File names of the presets (`*.ron`) in `dir`, sorted; empty if `dir` does not exist.
pub fn list_dir(dir: &Path) -> Result<Vec<String>> {
    let rd = match std::fs::read_dir(dir) {
        Ok(rd) => rd,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(vec![]),
        Err(e) => return Err(Error::io(dir.display(), e)),
    };
    let mut v: Vec<String> = rd
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".ron") && !n.starts_with('.'))
        .collect();
    v.sort();
    Ok(v)
}

/// The user's preset directory: `$XDG_DATA_HOME/cempack/presets`, else
/// `~/.local/share/cempack/presets`, else `cempack-presets` in the working directory.
pub fn default_dir() -> PathBuf {
    dir_from(std::env::var_os("XDG_DATA_HOME"), std::env::var_os("HOME"))
}

/// [`default_dir`] from the values of `XDG_DATA_HOME` and `HOME` (empty = unset).
pub fn dir_from(xdg: Option<std::ffi::OsString>, home: Option<std::ffi::OsString>) -> PathBuf {
    let nonempty = |v: Option<std::ffi::OsString>| v.filter(|v| !v.is_empty());
    if let Some(x) = nonempty(xdg) {
        return PathBuf::from(x).join("cempack/presets");
    }
    match nonempty(home) {
        Some(h) => PathBuf::from(h).join(".local/share/cempack/presets"),
        None => PathBuf::from("cempack-presets"),
    }
}

/// Why `name` cannot be a preset file name, or `None` if it can: letters, digits, `-`,
/// `_` and `.` (not first), at most 40 characters.
pub fn name_problem(name: &str) -> Option<String> {
    if name.is_empty() {
        return Some("preset name: type a name (letters, digits, - _ .)".into());
    }
    if name.starts_with('.') {
        return Some("preset name: must not start with '.'".into());
    }
    if let Some(c) = name
        .chars()
        .find(|c| !(c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.')))
    {
        return Some(format!(
            "preset name: {c:?} not allowed (letters, digits, - _ .)"
        ));
    }
    None
}
