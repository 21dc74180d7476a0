//! `bond` and `dn` over arrays: the engine's `cempack bond` and `cempack dn` reports
//! ([`cempack_engine::bond::report`], [`cempack_engine::scenario::estimates::dn_given`])
//! element by element. The Python side broadcasts the inputs to one shape and passes them
//! flat; the results come back as one array per report field (a field equal in every
//! element and not a float, such as the scheme or the model, as one value).

use crate::{interruptible, py_err};
use cempack_engine::Error;
use cempack_engine::bond::report::{self as bond_report, BondQuery};
use cempack_engine::estimates::dvorkin_nur;
use cempack_engine::material::{Cement, Grain, Materials};
use cempack_engine::scenario::Scenario;
use cempack_engine::scenario::estimates::dn_given;
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use serde::Serialize;
use serde_json::Value;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// Elements computed between two looks at the cancel flag.
const CANCEL_EVERY: usize = 1024;

type Arr<'py> = PyReadonlyArray1<'py, f64>;

fn vec(a: &Arr<'_>) -> PyResult<Vec<f64>> {
    Ok(a.as_slice()?.to_vec())
}

/// The materials of element `k`, in the order of the material keywords: grain E, ν,
/// density, cement G, ν, density.
fn materials(m: &[Vec<f64>; 6], k: usize) -> Materials {
    Materials {
        grain: Grain {
            young_pa: m[0][k],
            poisson: m[1][k],
            density_kg_m3: m[2][k],
        },
        cement: Cement {
            shear_pa: m[3][k],
            poisson: m[4][k],
            density_kg_m3: m[5][k],
        },
    }
}

/// The error of element `k`: a bad value names its element, `alpha[17]`.
fn at(k: usize, e: Error) -> Error {
    match e {
        Error::Param { name, value, why } => Error::Param {
            name: format!("{name}[{k}]"),
            value,
            why,
        },
        e => e,
    }
}

/// `f(k)` for every element `k < n`, as JSON objects; stops at the first error or when
/// `cancel` is raised.
fn each<R: Serialize>(
    n: usize,
    cancel: &Arc<AtomicBool>,
    f: impl Fn(usize) -> cempack_engine::Result<R>,
) -> cempack_engine::Result<Vec<Value>> {
    let mut out = Vec::with_capacity(n);
    for k in 0..n {
        if k % CANCEL_EVERY == 0 && cancel.load(Ordering::Relaxed) {
            return Err(Error::Cancelled);
        }
        let r = f(k).map_err(|e| at(k, e))?;
        out.push(serde_json::to_value(r).map_err(|e| Error::Numerical(e.to_string()))?);
    }
    Ok(out)
}

/// One column of the results: float arrays for numbers (NaN where absent), bool arrays for
/// switches, one value for text or whole numbers equal in every element, None when absent
/// everywhere.
fn column<'py>(py: Python<'py>, key: &str, rows: &[Value]) -> PyResult<Bound<'py, PyAny>> {
    let vals: Vec<&Value> = rows.iter().map(|r| &r[key]).collect();
    let first = vals.first().copied().unwrap_or(&Value::Null);
    let same = vals.iter().all(|v| *v == first);
    if vals.iter().all(|v| v.is_null()) {
        return Ok(py.None().into_bound(py));
    }
    if same && (first.is_string() || first.is_u64() || first.is_i64()) {
        return pythonize::pythonize(py, first)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()));
    }
    if vals.iter().all(|v| v.is_string() || v.is_null()) {
        // Texts that differ between elements (a reason for some, none for others): a list,
        // shaped like the inputs on the Python side.
        let list: Vec<Value> = vals.iter().map(|v| (*v).clone()).collect();
        return pythonize::pythonize(py, &list)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()));
    }
    if vals.iter().all(|v| v.is_boolean()) {
        let b: Vec<bool> = vals.iter().map(|v| v.as_bool().unwrap_or(false)).collect();
        return Ok(PyArray1::from_vec(py, b).into_any());
    }
    let x: Vec<f64> = vals
        .iter()
        .map(|v| v.as_f64().unwrap_or(f64::NAN))
        .collect();
    Ok(PyArray1::from_vec(py, x).into_any())
}

fn columns<'py>(py: Python<'py>, rows: &[Value], keys: &[String]) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for k in keys {
        d.set_item(k, column(py, k, rows)?)?;
    }
    Ok(d)
}

/// The keys of the reports `rows`, in field order: the first one's, or those of the
/// report `probe` makes when there is none (empty inputs).
fn keys<R: Serialize>(
    rows: &[Value],
    probe: impl FnOnce() -> cempack_engine::Result<R>,
) -> PyResult<Vec<String>> {
    let v = match rows.first() {
        Some(v) => v.clone(),
        None => serde_json::to_value(probe().map_err(py_err)?)
            .map_err(|e| py_err(Error::Numerical(e.to_string())))?,
    };
    match v {
        Value::Object(m) => Ok(m.keys().cloned().collect()),
        _ => Err(py_err(Error::Numerical("a report is not an object".into()))),
    }
}

/// The six material inputs as vectors.
fn material_vecs(m: &[Arr<'_>; 6]) -> PyResult<[Vec<f64>; 6]> {
    Ok([
        vec(&m[0])?,
        vec(&m[1])?,
        vec(&m[2])?,
        vec(&m[3])?,
        vec(&m[4])?,
        vec(&m[5])?,
    ])
}

/// The same length for every input, as the Python side's broadcasting guarantees.
fn length(inputs: &[&[f64]]) -> PyResult<usize> {
    let n = inputs.first().map_or(0, |v| v.len());
    if inputs.iter().any(|v| v.len() != n) {
        return Err(pyo3::exceptions::PyValueError::new_err(
            "inputs of different lengths (broadcast them first)",
        ));
    }
    Ok(n)
}

/// `cempack bond` at every element of the flat, equally long inputs; `gamma`, `b_over_a`
/// and `c0` may be absent (`c0`: the scenario's default, as on the command line).
#[pyfunction]
#[pyo3(signature = (model, alpha, gamma, b_over_a, c0, materials))]
pub fn bond<'py>(
    py: Python<'py>,
    model: &str,
    alpha: Arr<'py>,
    gamma: Option<Arr<'py>>,
    b_over_a: Option<Arr<'py>>,
    c0: Option<Arr<'py>>,
    materials: [Arr<'py>; 6],
) -> PyResult<Bound<'py, PyDict>> {
    let kind = bond_report::model_kind(model).map_err(py_err)?;
    let alpha = vec(&alpha)?;
    let opt = |a: &Option<Arr<'py>>| a.as_ref().map(vec).transpose();
    let (gamma, b_over_a, c0) = (opt(&gamma)?, opt(&b_over_a)?, opt(&c0)?);
    let c0_default = Scenario::default().c0;
    let m = material_vecs(&materials)?;
    let mut all: Vec<&[f64]> = vec![&alpha];
    all.extend(m.iter().map(|v| v.as_slice()));
    all.extend(
        [&gamma, &b_over_a, &c0]
            .into_iter()
            .flatten()
            .map(|v| v.as_slice()),
    );
    let n = length(&all)?;
    let rows = interruptible(py, |cancel| {
        let model = kind.build();
        each(n, cancel, |k| {
            let q = BondQuery {
                alpha: alpha[k],
                gamma: gamma.as_ref().map(|g| g[k]),
                b_over_a: b_over_a.as_ref().map(|d| d[k]),
                c0: c0.as_ref().map_or(c0_default, |c| c[k]),
                materials: self::materials(&m, k),
            };
            bond_report::report(kind, model.as_ref(), &q)
        })
    })?;
    let keys = keys(&rows, || {
        let q = BondQuery {
            alpha: 0.2,
            gamma: Some(0.0),
            b_over_a: None,
            c0: c0_default,
            materials: Materials::HYDRATE,
        };
        bond_report::report(kind, kind.build().as_ref(), &q)
    })?;
    columns(py, &rows, &keys)
}

/// `cempack dn` at every element of the flat, equally long inputs.
#[pyfunction]
#[pyo3(signature = (scheme, eq15, porosity, coordination, saturation, materials))]
pub fn dn<'py>(
    py: Python<'py>,
    scheme: u32,
    eq15: bool,
    porosity: Arr<'py>,
    coordination: Arr<'py>,
    saturation: Arr<'py>,
    materials: [Arr<'py>; 6],
) -> PyResult<Bound<'py, PyDict>> {
    dvorkin_nur::DnScheme::from_number(scheme).map_err(py_err)?;
    let (phi, c, s) = (vec(&porosity)?, vec(&coordination)?, vec(&saturation)?);
    let m = material_vecs(&materials)?;
    let mut all: Vec<&[f64]> = vec![&phi, &c, &s];
    all.extend(m.iter().map(|v| v.as_slice()));
    let n = length(&all)?;
    let rows = interruptible(py, |cancel| {
        each(n, cancel, |k| {
            dn_given(&self::materials(&m, k), scheme, (phi[k], c[k], s[k]), eq15)
        })
    })?;
    let keys = keys(&rows, || {
        dn_given(&Materials::HYDRATE, scheme, (0.4, 6.0, 0.1), eq15)
    })?;
    columns(py, &rows, &keys)
}
