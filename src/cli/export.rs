//! `cempack solve --export-matrix DIR`: the scenario's stiffness matrix, right-hand sides and
//! rigid-body near-nullspace written for other solvers ([`crate::solver::export`]).

use crate::error::{Error, Result};
use crate::scenario::Scenario;
use std::path::Path;

/// Build the network of `s` (its sample, or the first shipped one for `--samples all`) and
/// write its moduli problem into `dir`. Returns the summary written to `meta.json`.
pub fn export_matrix(s: &Scenario, dir: &Path) -> Result<crate::solver::ExportInfo> {
    let sample = s.first_sample();
    let view = crate::scenario::Engine::new().network(s, sample)?;
    let (pack, net) = (&view.pack, &view.network);
    let mut about =
        serde_json::to_value(s).map_err(|e| Error::Numerical(format!("cannot write JSON: {e}")))?;
    about["sample"] = serde_json::json!(sample);
    crate::solver::export(
        net,
        dir,
        about,
        pack.meta.radius_m,
        s.materials.grain.e_tilde_pa(),
    )
}
