//! `cempack catalogue`: the quantities and parameters of [`crate::catalogue`], as a table or
//! as the Markdown of `docs/quantities.md`.

use crate::catalogue::entries;
use crate::error::Result;
use clap::Args;

/// Print the catalogue of reported quantities and scenario parameters.
#[derive(Debug, Args)]
pub struct CatalogueArgs {
    /// Print the Markdown of docs/quantities.md
    /// (`cempack catalogue --markdown > docs/quantities.md`).
    #[arg(long)]
    pub markdown: bool,
}

/// Run `cempack catalogue`.
pub fn run(a: CatalogueArgs) -> Result<()> {
    if a.markdown {
        print!("{}", crate::catalogue::markdown());
        return Ok(());
    }
    for e in entries().filter(|e| !e.unit.is_empty()) {
        let range = e.range.map_or(String::new(), |r| format!(" {r}"));
        println!(
            "{:<30} {:<18} [{}]{range}  {}",
            e.id, e.symbol, e.unit, e.definition
        );
    }
    Ok(())
}
