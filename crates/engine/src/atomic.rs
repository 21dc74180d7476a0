//! One atomic write for every file cempack writes for its users (presets, the application's
//! export folders, anything it saves later): [`write`](fn@write) puts the bytes in a temporary
//! sibling `.<name>.<random>.tmp`, flushes and syncs it, then renames it over the target.
//! On any error the previous file is untouched, and a reader never sees half a file. A
//! process killed during a write leaves the previous file (or, after the rename, the new
//! one) and at most an orphan temporary file beside it, which no reader looks at; the next
//! successful write of the same file removes the orphans of earlier writes once they are
//! [`STALE_TMP_AGE`] old ([`remove_stale_temps`], which knows the naming because there is
//! only one).
//!
//! The written file gets the mode of the file it replaces, or for a new file 0666 minus the
//! umask (as a file made with `open(2)`), set on the temporary file before the rename: the
//! file never appears with another mode.

use crate::error::{Error, Result};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Duration;

/// Random characters in a temporary file's name `.<name>.<random>.tmp`.
const TMP_RAND_LEN: usize = 6;

/// Age (time since last modification) from which a temporary file is taken for the orphan of
/// a killed write. A write of a user file takes milliseconds, so a temporary file untouched
/// for a minute belongs to no running write; younger ones are left alone (another process
/// may be writing the same file right now).
pub const STALE_TMP_AGE: Duration = Duration::from_secs(60);

/// The directory `path` is in ("." for a bare file name), where its temporary file goes.
fn parent_dir(path: &Path) -> &Path {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    }
}

/// Write `bytes` to `path` atomically (see the module documentation). The directory must
/// exist. Errors name the file (or the directory) and the cause.
pub fn write(path: &Path, bytes: &[u8]) -> Result<()> {
    let dir = parent_dir(path);
    let name = path
        .file_name()
        .ok_or_else(|| Error::io(path.display(), "not a file name"))?
        .to_string_lossy();
    let prefix = format!(".{name}.");
    let mut builder = tempfile::Builder::new();
    builder
        .prefix(&prefix)
        .rand_bytes(TMP_RAND_LEN)
        .suffix(".tmp");
    // Made as `open(2)` makes a new file: 0666 minus the umask.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    let mut tmp = builder
        .tempfile_in(dir)
        .map_err(|e| Error::io(dir.display(), e))?;
    let half = bytes.len() / 2;
    tmp.write_all(&bytes[..half])
        .and_then(|_| {
            test_fault("save-mid-write", tmp.as_file());
            tmp.write_all(&bytes[half..])
        })
        .and_then(|_| tmp.as_file().sync_all())
        .and_then(|_| keep_mode(path, tmp.as_file()))
        .map_err(|e| Error::io(tmp.path().display(), e))?;
    test_fault("save-before-rename", tmp.as_file());
    tmp.persist(path)
        .map_err(|e| Error::io(path.display(), e.error))?;
    let _ = remove_stale_temps(path, STALE_TMP_AGE);
    Ok(())
}

/// Give `tmp` the permissions of the file at `path` it is about to replace, if any.
fn keep_mode(path: &Path, tmp: &std::fs::File) -> std::io::Result<()> {
    match std::fs::metadata(path) {
        Ok(m) if m.is_file() => tmp.set_permissions(m.permissions()),
        _ => Ok(()),
    }
}

/// Remove the temporary files `.<name>.<random>.tmp` of interrupted writes of `path` (exactly
/// [`write`](fn@write)'s naming: `<random>` is 6 ASCII letters or digits; regular files only) that were
/// last modified at least `min_age` ago; other files' temporaries and younger files are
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_write_replaces_the_file_keeps_its_mode_and_leaves_no_temporary() {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("a.txt");
        write(&p, b"one").unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"one");
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let new = std::fs::metadata(&p).unwrap().permissions().mode() & 0o777;
            assert_eq!(
                new & 0o600,
                0o600,
                "readable and writable by its owner: {new:o}"
            );
            std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o640)).unwrap();
        }
        write(&p, b"two").unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"two");
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let kept = std::fs::metadata(&p).unwrap().permissions().mode() & 0o777;
            assert_eq!(kept, 0o640, "the replaced file's mode");
        }
        let names: Vec<_> = std::fs::read_dir(d.path())
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, ["a.txt"]);
    }

    #[test]
    fn a_write_into_a_missing_folder_names_it() {
        let d = tempfile::tempdir().unwrap();
        let e = write(&d.path().join("no/such/a.txt"), b"x").unwrap_err();
        assert!(e.to_string().contains("no/such"), "{e}");
    }
}
