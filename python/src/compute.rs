//! Solves, sweeps, sensitivities and networks: the engine's evaluations, each on a worker
//! thread without the interpreter's lock ([`crate::interruptible`]), with a fresh engine per
//! call as `cempack solve` and `cempack sweep` have (no warm start carried between calls,
//! so a result does not depend on what was computed before).

use crate::scenario::Scenario;
use crate::{interruptible, py_err};
use cempack_engine::Error;
use cempack_engine::bond::BondGeometry;
use cempack_engine::mechanics::{self, Load};
use cempack_engine::scenario::{Engine, Fidelity, Report};
use cempack_engine::sweep::{self as jobs, Param, eval, rows, sensitivity as sens};
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use pythonize::pythonize;
use serde_json::Value;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

/// A JSON value as Python objects (dicts, lists, floats, ints, strings, None).
fn to_py<'py>(py: Python<'py>, v: &Value) -> PyResult<Bound<'py, PyAny>> {
    pythonize(py, v).map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))
}

/// The JSON form of a typed report, `cempack solve --json`'s object: the edge where the
/// report becomes Python dicts.
fn json(r: &Report) -> PyResult<Value> {
    serde_json::to_value(r)
        .map_err(|e| py_err(Error::Numerical(format!("cannot serialise a report: {e}"))))
}

/// A report and its flat row (`rows::flatten_into`; a sweep's row has its sweep columns).
type Pair<'py> = (Bound<'py, PyAny>, Bound<'py, PyAny>);

fn pair<'py>(py: Python<'py>, report: &Report, row: &rows::Row) -> PyResult<Pair<'py>> {
    Ok((
        to_py(py, &json(report)?)?,
        to_py(py, &Value::Object(row.clone()))?,
    ))
}

/// `cempack solve --json` of `scenario`: at `fidelity` (default: every sample when the
/// scenario asks for them, else its sample) and `tol` (default: the scenario's), with the
/// statistics of the bond forces under `bond_forces` (a load name) as `--bond-forces` adds.
#[pyfunction]
#[pyo3(signature = (scenario, fidelity = None, tol = None, bond_forces = None))]
pub fn solve<'py>(
    py: Python<'py>,
    scenario: &Scenario,
    fidelity: Option<&str>,
    tol: Option<f64>,
    bond_forces: Option<&str>,
) -> PyResult<Pair<'py>> {
    let mut s = scenario.inner.clone();
    if let Some(t) = tol {
        s = Param::Tol.apply(&s, t).map_err(py_err)?;
    }
    let level = match fidelity {
        None => Fidelity::of(&s),
        Some(name) => Fidelity::from_name(name, s.tol).map_err(py_err)?,
    };
    let load = bond_forces.map(self::load).transpose()?;
    let report = interruptible(py, |cancel| {
        let mut engine = Engine::new();
        engine.set_bond_forces(load);
        engine.evaluate(&s, level, Some(cancel.as_ref()))
    })?;
    let mut row = rows::Row::new();
    rows::flatten_into("", &json(&report)?, &mut row);
    pair(py, &report, &row)
}

/// The sweepable parameter named `name` (`_` read as `-`).
fn param(name: &str) -> PyResult<Param> {
    Param::parse(&name.replace('_', "-")).map_err(py_err)
}

/// Evaluate `jobs` in parallel (rayon; `workers` threads, default rayon's), each
/// cancellable, results in job order.
fn run_jobs(
    jobs: &[jobs::Job],
    workers: Option<usize>,
    cancel: &Arc<AtomicBool>,
) -> cempack_engine::Result<Vec<cempack_engine::Result<Report>>> {
    let cancel = Arc::clone(cancel);
    let evaluate =
        move |s: &cempack_engine::scenario::Scenario| eval::evaluate_cancellable(s, Some(&cancel));
    let run = || jobs::run(jobs, &evaluate, &|_| {});
    match workers {
        None => Ok(run()),
        Some(n) => {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .map_err(|e| Error::Numerical(format!("cannot start {n} workers: {e}")))?;
            Ok(pool.install(run))
        }
    }
}

fn check_workers(workers: Option<usize>) -> PyResult<()> {
    match workers {
        Some(0) => Err(py_err(Error::param("workers", 0, "must be ≥ 1"))),
        _ => Ok(()),
    }
}

/// `cempack sweep --param PARAM --values …`: one (report, row) per value, in order.
#[pyfunction]
#[pyo3(signature = (scenario, param, values, workers = None))]
pub fn sweep<'py>(
    py: Python<'py>,
    scenario: &Scenario,
    param: &str,
    values: Vec<f64>,
    workers: Option<usize>,
) -> PyResult<Vec<Pair<'py>>> {
    check_workers(workers)?;
    if values.is_empty() {
        return Err(py_err(Error::param("values", "[]", "is empty")));
    }
    let p = self::param(param)?;
    let jobs = jobs::jobs(&scenario.inner, p, &values).map_err(py_err)?;
    let results = interruptible(py, |cancel| {
        let results = run_jobs(&jobs, workers, cancel)?;
        jobs.iter()
            .zip(results)
            .map(|(j, r)| match r {
                Ok(r) => Ok((rows::row(j, &r), r)),
                Err(Error::Numerical(e)) => Err(Error::Numerical(format!(
                    "sweep {} = {}: {e}",
                    j.param.name(),
                    j.value
                ))),
                Err(e) => Err(e),
            })
            .collect::<cempack_engine::Result<Vec<_>>>()
    })?;
    results.iter().map(|(row, r)| pair(py, r, row)).collect()
}

/// `cempack sweep --param all --sensitivity PCT --jsonl` (or of the parameters named):
/// one dict per slope, `{param, error}` for a parameter without one.
#[pyfunction]
#[pyo3(signature = (scenario, params, pct, workers = None))]
pub fn sensitivity<'py>(
    py: Python<'py>,
    scenario: &Scenario,
    params: Vec<String>,
    pct: f64,
    workers: Option<usize>,
) -> PyResult<Vec<Bound<'py, PyAny>>> {
    check_workers(workers)?;
    sens::values(1.0, pct).map_err(py_err)?;
    let s = &scenario.inner;
    let ps = if params.len() == 1 && params[0] == "all" {
        sens::params_of(s)
    } else {
        params.iter().map(|n| param(n)).collect::<PyResult<_>>()?
    };
    let plan = sens::plan(s, &ps, pct);
    let rows = interruptible(py, |cancel| {
        let results = run_jobs(&plan.jobs, workers, cancel)?;
        Ok(sens::json_rows(&plan.ranked(&results)))
    })?;
    rows.iter().map(|r| to_py(py, r)).collect()
}

fn array<'py, T: numpy::Element>(py: Python<'py>, v: Vec<T>) -> Bound<'py, PyAny> {
    PyArray1::from_vec(py, v).into_any()
}

fn matrix<'py, T: numpy::Element, const N: usize>(
    py: Python<'py>,
    rows: Vec<[T; N]>,
) -> PyResult<Bound<'py, PyAny>> {
    let n = rows.len();
    let flat: Vec<T> = rows.into_iter().flatten().collect();
    Ok(PyArray1::from_vec(py, flat).reshape([n, N])?.into_any())
}

/// The network of `scenario` on `sample` (default: the scenario's) as arrays: what
/// `cempack network` describes, with its statistics under `stats`.
#[pyfunction]
#[pyo3(signature = (scenario, sample = None))]
pub fn network<'py>(
    py: Python<'py>,
    scenario: &Scenario,
    sample: Option<usize>,
) -> PyResult<Bound<'py, PyDict>> {
    let s = scenario.inner.clone();
    let sample = sample.unwrap_or_else(|| s.first_sample());
    let view = interruptible(py, |_| Engine::new().network(&s, sample))?;
    let (pack, net) = (&view.pack, &view.network);
    let d = PyDict::new(py);
    d.set_item("sample", sample)?;
    d.set_item("cell", pack.cell)?;
    d.set_item("radius_m", pack.meta.radius_m)?;
    d.set_item("positions", matrix(py, pack.positions.clone())?)?;
    d.set_item("radii", array(py, vec![1.0f64; pack.n()]))?;
    d.set_item("kept", array(py, net.kept.clone()))?;
    let b = &net.bonds;
    let pairs: Vec<[i64; 2]> = b.iter().map(|b| [i64::from(b.i), i64::from(b.j)]).collect();
    d.set_item("bonds", matrix(py, pairs)?)?;
    d.set_item("branch", matrix(py, b.iter().map(|b| b.branch).collect())?)?;
    let contact = |b: &cempack_engine::network::Bond| match b.geometry {
        BondGeometry::Contact { b } => (true, 0.0, b),
        BondGeometry::Gap { h_m } => (false, h_m, 0.0),
    };
    d.set_item(
        "contact",
        array(py, b.iter().map(|x| contact(x).0).collect()),
    )?;
    d.set_item("gaps", array(py, b.iter().map(|x| contact(x).1).collect()))?;
    d.set_item(
        "contact_radius",
        array(py, b.iter().map(|x| contact(x).2).collect()),
    )?;
    let col = |f: fn(&cempack_engine::network::Bond) -> f64| b.iter().map(f).collect::<Vec<f64>>();
    d.set_item("a", array(py, col(|b| b.a)))?;
    d.set_item("k_n", array(py, col(|b| b.kn)))?;
    d.set_item("k_t", array(py, col(|b| b.kt)))?;
    d.set_item("k_r", array(py, col(|b| b.kr)))?;
    d.set_item("k_p", array(py, col(|b| b.kp)))?;
    d.set_item("f_n", array(py, col(|b| b.f_n)))?;
    d.set_item(
        "extrapolated",
        array(py, b.iter().map(|b| b.extrapolated).collect()),
    )?;
    let stats = serde_json::to_value(&view.stats).map_err(|e| {
        py_err(Error::Numerical(format!(
            "cannot serialise statistics: {e}"
        )))
    })?;
    d.set_item("stats", to_py(py, &stats)?)?;
    Ok(d)
}

/// The load named `name`, as `cempack solve --bond-forces LOAD` reads it.
fn load(name: &str) -> PyResult<Load> {
    Load::parse("bond-forces", name).map_err(py_err)
}

/// The force and moment of every bond of `scenario`'s network on `sample` under `load`,
/// per unit strain of the load, in SI: the rows of `cempack solve --bond-forces LOAD
/// --bond-forces-out FILE` as arrays (`of`: the cemented bonds, or the uncemented pack's
/// contacts as `--bond-forces-of` chooses), with their statistics and the stress they carry.
#[pyfunction]
#[pyo3(signature = (scenario, load, sample = None, of = "cemented", tol = None))]
pub fn bond_forces<'py>(
    py: Python<'py>,
    scenario: &Scenario,
    load: &str,
    sample: Option<usize>,
    of: &str,
    tol: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut s = scenario.inner.clone();
    if let Some(t) = tol {
        s = Param::Tol.apply(&s, t).map_err(py_err)?;
    }
    let load = self::load(load)?;
    let uncemented = match of {
        "cemented" => false,
        "uncemented" => true,
        _ => {
            return Err(py_err(Error::param(
                "bond-forces-of",
                of,
                "must be cemented or uncemented",
            )));
        }
    };
    let no_reference = || {
        py_err(Error::param(
            "bond-forces-of",
            "uncemented",
            "needs the uncemented reference (no_uncemented=False)",
        ))
    };
    if uncemented && !s.references.uncemented {
        return Err(no_reference());
    }
    let sample = sample.unwrap_or_else(|| s.first_sample());
    let view = interruptible(py, |cancel| {
        Engine::new().bond_forces(&s, sample, load, Some(cancel.as_ref()))
    })?;
    let set = if uncemented {
        view.uncemented.as_ref().ok_or_else(no_reference)?
    } else {
        &view.cemented
    };
    let (sc, net, f) = (view.scales, &set.network, &set.forces);
    let d = PyDict::new(py);
    d.set_item("load", load.name())?;
    d.set_item("strain", load.description())?;
    d.set_item("force_unit", "N per unit strain")?;
    d.set_item("sample", sample)?;
    d.set_item("of", of)?;
    d.set_item("radius_m", sc.radius_m)?;
    d.set_item("volume_m3", sc.length_m(net.cell).powi(3))?;
    let b = &net.bonds;
    let pairs: Vec<[i64; 2]> = b.iter().map(|b| [i64::from(b.i), i64::from(b.j)]).collect();
    d.set_item("bonds", matrix(py, pairs)?)?;
    let branch = b.iter().map(|b| b.branch.map(|x| sc.length_m(x))).collect();
    d.set_item("branch_m", matrix(py, branch)?)?;
    let col = |g: &dyn Fn(&cempack_engine::network::Bond) -> f64| b.iter().map(g).collect();
    d.set_item(
        "kn_n_m",
        array::<f64>(py, col(&|b| sc.stiffness_n_per_m(b.kn))),
    )?;
    d.set_item(
        "kt_n_m",
        array::<f64>(py, col(&|b| sc.stiffness_n_per_m(b.kt))),
    )?;
    d.set_item(
        "kr_nm_rad",
        array::<f64>(py, col(&|b| sc.angular_stiffness_nm(b.kr))),
    )?;
    d.set_item(
        "kp_nm_rad",
        array::<f64>(py, col(&|b| sc.angular_stiffness_nm(b.kp))),
    )?;
    d.set_item(
        "f_n_n",
        array(py, f.iter().map(|f| sc.force_n(f.f_n)).collect()),
    )?;
    let f_t = f.iter().map(|f| f.f_t.map(|x| sc.force_n(x))).collect();
    d.set_item("f_t_n", matrix(py, f_t)?)?;
    d.set_item(
        "m_twist_nm",
        array(py, f.iter().map(|f| sc.moment_nm(f.twist)).collect()),
    )?;
    let roll = f.iter().map(|f| f.roll.map(|x| sc.moment_nm(x))).collect();
    d.set_item("m_roll_nm", matrix(py, roll)?)?;
    d.set_item(
        "tension",
        array(py, f.iter().map(|f| f.tension()).collect()),
    )?;
    let (sigma, skew) = mechanics::stress(net, f);
    d.set_item(
        "stress_pa",
        array(py, sigma.map(|x| sc.modulus_pa(x)).to_vec()),
    )?;
    d.set_item("stress_skew", skew)?;
    let stats = serde_json::to_value(&set.stats).map_err(|e| {
        py_err(Error::Numerical(format!(
            "cannot serialise statistics: {e}"
        )))
    })?;
    d.set_item("stats", to_py(py, &stats)?)?;
    Ok(d)
}
