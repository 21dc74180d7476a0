//! Checkpoints of a [`Run`]: the complete state (positions, velocities, spins, forces, the
//! Verlet list with tangential histories, stage machine, saved levels) as JSON with exact
//! float round-trip, written atomically (temporary file, then rename). Resuming from a
//! checkpoint continues bit for bit as the uninterrupted run would have.

use super::run::Run;
use crate::error::{Error, Result};
use std::path::Path;

/// Checkpoint format version.
pub const VERSION: u32 = 1;

#[derive(serde::Serialize, serde::Deserialize)]
struct File {
    version: u32,
    run: Run,
}

/// Write `run` to `path` atomically.
pub fn save(run: &Run, path: &Path) -> Result<()> {
    let tmp = path.with_extension("tmp");
    let f = std::fs::File::create(&tmp).map_err(|e| Error::io(tmp.display(), e))?;
    let mut w = std::io::BufWriter::new(f);
    serde_json::to_writer(
        &mut w,
        &File {
            version: VERSION,
            run: run.clone(),
        },
    )
    .map_err(|e| Error::io(tmp.display(), e))?;
    use std::io::Write;
    w.flush().map_err(|e| Error::io(tmp.display(), e))?;
    drop(w);
    std::fs::rename(&tmp, path).map_err(|e| Error::io(path.display(), e))
}

/// Read a checkpoint written by [`save`].
pub fn load(path: &Path) -> Result<Run> {
    let f = std::fs::File::open(path).map_err(|e| Error::io(path.display(), e))?;
    let file: File = serde_json::from_reader(std::io::BufReader::new(f))
        .map_err(|e| Error::format(path.display(), e))?;
    if file.version != VERSION {
        return Err(Error::format(
            path.display(),
            format!("checkpoint version {} (expected {VERSION})", file.version),
        ));
    }
    Ok(file.run)
}
