//! `cempack table`: build the slab table shipped as `assets/bond/slab-table.bin` (once, at
//! development time, after a change of the slab model or of the table's axes), or check a
//! table file.

use crate::bond::slab::SlabModel;
use crate::bond::table::TableModel;
use crate::error::{Error, Result};
use clap::{Args, Subcommand};
use std::path::PathBuf;
use std::time::Instant;

/// Build or check the table of the slab bond model.
#[derive(Debug, Args)]
pub struct TableArgs {
    #[command(subcommand)]
    pub action: TableAction,
}

/// What to do with the table.
#[derive(Debug, Subcommand)]
pub enum TableAction {
    /// Tabulate the default slab model and write the table file (atomically).
    Build {
        /// Output file (the shipped one is assets/bond/slab-table.bin).
        #[arg(long, value_name = "FILE")]
        out: PathBuf,
    },
    /// Decode and check a table file (magic, checksum, version, axes, slab settings).
    Check {
        /// The table file.
        file: PathBuf,
    },
}

/// Run `cempack table`.
pub fn run(a: TableArgs) -> Result<()> {
    match a.action {
        TableAction::Build { out } => {
            let t0 = Instant::now();
            let bytes = TableModel::build(SlabModel::default()).to_bytes();
            let built = t0.elapsed().as_secs_f64();
            let tmp = out.with_extension("tmp");
            std::fs::write(&tmp, &bytes).map_err(|e| Error::io(tmp.display(), e))?;
            std::fs::rename(&tmp, &out).map_err(|e| Error::io(out.display(), e))?;
            println!(
                "{}: {} bytes, format version {}, built in {built:.1} s",
                out.display(),
                bytes.len(),
                crate::bond::table::TABLE_FORMAT_VERSION
            );
        }
        TableAction::Check { file } => {
            let t0 = Instant::now();
            TableModel::load(&file)?;
            println!(
                "{}: valid slab table (format version {}), loaded in {:.2} ms",
                file.display(),
                crate::bond::table::TABLE_FORMAT_VERSION,
                t0.elapsed().as_secs_f64() * 1e3
            );
        }
    }
    Ok(())
}
