//! The engine's tables: the scenario flags, the catalogue, the shipped states, the
//! sweepable parameters and the default materials. The Python package builds its
//! docstrings and keyword lists from them.

use crate::py_err;
use cempack_engine::catalogue::{CHOICES, Entry, PARAMETERS, QUANTITIES, range_text};
use cempack_engine::material::Materials;
use cempack_engine::scenario::flags::{self as engine_flags, FlagKind};
use cempack_engine::sweep::Param;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Every scenario flag as (Python keyword, kind, help line): kind is "number", "whole",
/// "switch", "word" or "path".
#[pyfunction]
pub fn flags() -> Vec<(String, &'static str, String)> {
    engine_flags::all()
        .into_iter()
        .map(|f| {
            let kind = match f.kind() {
                FlagKind::Number => "number",
                FlagKind::Whole => "whole",
                FlagKind::Switch => "switch",
                FlagKind::Word => "word",
                FlagKind::Path => "path",
            };
            (f.name().replace('-', "_"), kind, f.help())
        })
        .collect()
}

fn entry<'py>(py: Python<'py>, kind: &str, e: &Entry) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("id", e.id)?;
    d.set_item("kind", kind)?;
    d.set_item("symbol", e.symbol)?;
    d.set_item("unit", e.unit)?;
    d.set_item("definition", e.definition)?;
    d.set_item("formula", e.formula)?;
    d.set_item("reference", e.reference)?;
    d.set_item("validity", e.validity)?;
    match e.range {
        Some(r) => {
            d.set_item("range", (r.min, r.max, r.min_inclusive, r.max_inclusive))?;
            d.set_item("allowed", range_text(e))?;
        }
        None => {
            d.set_item("range", py.None())?;
            d.set_item("allowed", "")?;
        }
    }
    Ok(d)
}

/// Every entry of the catalogue (parameters, choices, quantities) as a dict.
#[pyfunction]
pub fn catalogue(py: Python<'_>) -> PyResult<Vec<Bound<'_, PyDict>>> {
    let parameters = PARAMETERS.iter().map(|p| ("parameter", &p.entry));
    let choices = CHOICES.iter().map(|e| ("choice", e));
    let quantities = QUANTITIES.iter().map(|e| ("quantity", e));
    parameters
        .chain(choices)
        .chain(quantities)
        .map(|(kind, e)| entry(py, kind, e))
        .collect()
}

/// `cempack states --json`: each paper state beside its shipped samples.
#[pyfunction]
pub fn states(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    let rows = py.detach(cempack_engine::states::summary).map_err(py_err)?;
    pythonize::pythonize(py, &rows)
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))
}

/// The names `sweep` and `sensitivity` take: the catalogue's parameters (`cempack sweep
/// --param`), as keywords (`_` for `-`).
#[pyfunction]
pub fn sweep_params() -> Vec<String> {
    Param::ALL
        .iter()
        .map(|p| p.name().replace('-', "_"))
        .collect()
}

/// The default materials of `bond` and `dn` (glass grains, hydrate cement), by keyword.
#[pyfunction]
pub fn materials() -> Vec<(&'static str, f64)> {
    let m = Materials::HYDRATE;
    vec![
        ("grain_e", m.grain.young_pa),
        ("grain_nu", m.grain.poisson),
        ("grain_density", m.grain.density_kg_m3),
        ("cement_g", m.cement.shear_pa),
        ("cement_nu", m.cement.poisson),
        ("cement_density", m.cement.density_kg_m3),
    ]
}

/// The loads of the bond forces (`cempack solve --bond-forces LOAD`).
#[pyfunction]
pub fn loads() -> Vec<&'static str> {
    cempack_engine::mechanics::Load::ALL
        .iter()
        .map(|l| l.name())
        .collect()
}
