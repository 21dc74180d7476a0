//! The pack files of the `--pack` values: files, folders and glob patterns, in name order.

use crate::error::{Error, Result};
use std::path::PathBuf;

/// The pack files of the `--pack` values: a file as given, a folder as its pack files
/// (`.cpk`, `.dump`) in name order, a pattern (`dir/*.cpk`, one the shell did not expand,
/// or typed in the application) as the files it matches in name order. A folder without a
/// pack file and a pattern matching no file are refused, as is a file named twice (it would
/// count as two samples).
pub fn pack_files(given: &[PathBuf]) -> Result<Vec<PathBuf>> {
    let mut out: Vec<PathBuf> = Vec::new();
    for p in given {
        if p.is_dir() {
            let place = p.display().to_string();
            let mut found: Vec<PathBuf> = std::fs::read_dir(p)
                .map_err(|e| Error::io(&place, e))?
                .filter_map(|d| d.ok().map(|d| d.path()))
                .filter(|f| f.is_file() && f.extension().is_some_and(|x| x == "cpk" || x == "dump"))
                .collect();
            if found.is_empty() {
                return Err(Error::param(
                    "pack",
                    &place,
                    "is a directory without a .cpk or .dump pack file",
                ));
            }
            found.sort();
            out.extend(found);
        } else if !p.exists() && is_pattern(p) {
            out.extend(expand(p)?);
        } else {
            out.push(p.clone());
        }
    }
    for (k, p) in out.iter().enumerate() {
        if out[..k].contains(p) {
            return Err(Error::param(
                "pack",
                p.display(),
                "is named twice in the sample set",
            ));
        }
    }
    Ok(out)
}

/// Whether `p` is a glob pattern (`*`, `?` or `[`) rather than a file's name.
pub fn is_pattern(p: &std::path::Path) -> bool {
    p.to_string_lossy().contains(['*', '?', '['])
}

/// The files `pattern` matches, in name order; none, an unreadable match or a malformed
/// pattern is refused naming the pattern.
fn expand(pattern: &std::path::Path) -> Result<Vec<PathBuf>> {
    let text = pattern.to_string_lossy();
    let bad = |why: &str| Error::param("pack", &text, why);
    let matches = glob::glob(&text).map_err(|e| bad(&format!("is not a valid pattern: {e}")))?;
    let mut files = Vec::new();
    for m in matches {
        let f = m.map_err(|e| bad(&format!("cannot be read: {e}")))?;
        if f.is_file() {
            files.push(f);
        }
    }
    if files.is_empty() {
        return Err(bad("is a pattern that matches no file"));
    }
    files.sort();
    Ok(files)
}
