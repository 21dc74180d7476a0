//! `cempack solve --export-matrix DIR`: the scenario's stiffness matrix, right-hand sides and
//! rigid-body near-nullspace written for other solvers ([`crate::solver::export`]).

use crate::error::{Error, Result};
use crate::pack::{NeighborList, neighbors::DEFAULT_CAP};
use crate::scenario::{PackSource, Samples, Scenario};
use std::path::Path;

/// Build the network of `s` (its sample, or the first shipped one for `--samples all`) and
/// write its moduli problem into `dir`. Returns the summary written to `meta.json`.
pub fn export_matrix(s: &Scenario, dir: &Path) -> Result<crate::solver::export::ExportInfo> {
    let sample = match (s.samples, &s.source) {
        (Samples::One(k), _) => k,
        (Samples::All, PackSource::State(st)) => crate::assets::available_samples(*st)
            .first()
            .copied()
            .unwrap_or(0),
        (Samples::All, _) => 0,
    };
    let pack = crate::assets::source_pack(&s.source, sample)?;
    let nl = NeighborList::build(&pack, DEFAULT_CAP)?;
    let model = s.model.build();
    let (net, _) =
        crate::network::build(&pack, &nl, s.morphology, &s.materials, model.as_ref(), s.c0)?;
    let mut about =
        serde_json::to_value(s).map_err(|e| Error::Numerical(format!("cannot write JSON: {e}")))?;
    about["sample"] = serde_json::json!(sample);
    crate::solver::export::export(
        &net,
        dir,
        about,
        pack.meta.radius_m,
        s.materials.grain.e_tilde_pa(),
    )
}
