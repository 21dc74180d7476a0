//! `c`: the results table as plain text, written to a new file `cempack-results-<n>.txt`
//! in the export folder (never over an existing one) and put on the clipboard with the
//! terminal's OSC 52 sequence, which works over ssh and in tmux (`set-clipboard on`)
//! where no clipboard program can be reached.

use crate::{Error, Result};
use base64::Engine;
use std::path::{Path, PathBuf};

/// Prefix of the copied tables' files.
pub const FILE_PREFIX: &str = "cempack-results-";

/// The OSC 52 sequence that sets the clipboard to `text`: ESC ] 52 ; c ; base64 BEL.
pub fn osc52(text: &str) -> String {
    let b64 = base64::engine::general_purpose::STANDARD.encode(text.as_bytes());
    format!("\x1b]52;c;{b64}\x07")
}

/// The text an OSC 52 sequence carries, if `seq` is one (the inverse of [`osc52`]).
pub fn osc52_text(seq: &str) -> Option<String> {
    let b64 = seq.strip_prefix("\x1b]52;c;")?.strip_suffix('\x07')?;
    let bytes = base64::engine::general_purpose::STANDARD.decode(b64).ok()?;
    String::from_utf8(bytes).ok()
}

/// Write `text` to `dir/cempack-results-<n>.txt`, the first free n from 1 (created new,
/// so nothing is overwritten); `dir` must be an existing folder.
pub fn write(dir: &Path, text: &str) -> Result<PathBuf> {
    if !dir.is_dir() {
        return Err(Error::io(
            dir.display(),
            "no such folder: choose an existing export folder (x) to copy into",
        ));
    }
    for n in 1..10_000 {
        let p = dir.join(format!("{FILE_PREFIX}{n}.txt"));
        if p.exists() {
            continue;
        }
        crate::atomic::write(&p, text.as_bytes())?;
        return Ok(p);
    }
    Err(Error::io(
        dir.display(),
        "no free cempack-results-<n>.txt name",
    ))
}
