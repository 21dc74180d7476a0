//! `cempack bond`: stiffness of one bond.

use clap::Args;

/// Arguments of `cempack bond` (filled in by issue 2).
#[derive(Debug, Args)]
pub struct BondArgs {}

/// Run `cempack bond`.
pub fn run(_args: BondArgs) -> crate::Result<()> {
    Err(crate::Error::NotYet("`cempack bond` (issue 2)".into()))
}
