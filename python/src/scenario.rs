//! `Scenario`: the engine's scenario, built from flags as `cempack solve` builds it
//! ([`cempack_engine::scenario::flags`]: the catalogue's parameters and the other flags),
//! the Python keyword of a flag being its name with `_` for `-`.

use crate::py_err;
use cempack_engine::preset::{self, Preset};
use cempack_engine::scenario::flags::{self, FlagKind, FlagValue};
use cempack_engine::scenario::{self as engine, Samples};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyList, PyString, PyTuple};
use std::path::PathBuf;

/// A scenario of the engine (validated). The Python class `cempack.Scenario` wraps it.
#[pyclass(frozen, module = "cempack._native", name = "Scenario")]
pub struct Scenario {
    pub(crate) inner: engine::Scenario,
}

/// The flag of Python keyword `key`, or the TypeError Python gives an unknown keyword.
fn flag_of(caller: &str, key: &str) -> PyResult<flags::Flag> {
    flags::find(&key.replace('_', "-")).ok_or_else(|| {
        PyTypeError::new_err(format!(
            "{caller}() got an unexpected keyword argument '{key}'"
        ))
    })
}

/// A Python value as a flag value: bool → switch, str or path → text, a number → number.
fn flag_value(caller: &str, key: &str, v: &Bound<'_, PyAny>) -> PyResult<FlagValue> {
    let f = flag_of(caller, key)?;
    if v.is_instance_of::<PyBool>() {
        return Ok(FlagValue::Switch(v.extract()?));
    }
    if v.is_instance_of::<PyString>() {
        return Ok(FlagValue::Text(v.extract()?));
    }
    if f.kind() == FlagKind::Path
        && let Ok(p) = v.extract::<PathBuf>()
    {
        return Ok(FlagValue::Text(p.display().to_string()));
    }
    match v.extract::<f64>() {
        Ok(x) => Ok(FlagValue::Number(x)),
        Err(_) => Err(PyTypeError::new_err(format!(
            "{caller}(): {key} takes {}, not {}",
            match f.kind() {
                FlagKind::Number | FlagKind::Whole => "a number",
                FlagKind::Switch => "True or False",
                FlagKind::Word => "a string",
                FlagKind::Path => "a path",
            },
            v.get_type().name()?
        ))),
    }
}

/// The flags of Python keywords `kw` (name, value) for [`preset::apply_flags`]. A list or
/// tuple given to a path flag (`pack=["a.cpk", "b.cpk"]`, a sample set) is that flag once
/// per element, in order, as `--pack` repeated on the command line.
fn flag_list(
    caller: &str,
    kw: Vec<(String, Bound<'_, PyAny>)>,
) -> PyResult<Vec<(String, FlagValue)>> {
    let mut out = Vec::new();
    for (k, v) in kw {
        let name = k.replace('_', "-");
        let is_path = flag_of(caller, &k)?.kind() == FlagKind::Path;
        if is_path && (v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>()) {
            for item in v.try_iter()? {
                out.push((name.clone(), flag_value(caller, &k, &item?)?));
            }
        } else {
            out.push((name, flag_value(caller, &k, &v)?));
        }
    }
    Ok(out)
}

/// A flag value as a Python object: whole numbers as int, numbers as float.
fn to_py<'py>(py: Python<'py>, name: &str, v: FlagValue) -> PyResult<Bound<'py, PyAny>> {
    let whole = flags::find(name).is_some_and(|f| f.kind() == FlagKind::Whole);
    Ok(match v {
        FlagValue::Number(x) if whole => (x as u64).into_pyobject(py)?.into_any(),
        FlagValue::Number(x) => x.into_pyobject(py)?.into_any(),
        FlagValue::Switch(b) => PyBool::new(py, b).to_owned().into_any(),
        FlagValue::Text(t) => t.into_pyobject(py)?.into_any(),
    })
}

#[pymethods]
impl Scenario {
    /// The default scenario with `flags` (Python keyword, value) applied.
    #[new]
    fn new(flags: Vec<(String, Bound<'_, PyAny>)>) -> PyResult<Scenario> {
        let given = flag_list("Scenario", flags)?;
        let inner = preset::apply_flags(engine::Scenario::default(), &given).map_err(py_err)?;
        Ok(Scenario { inner })
    }

    /// This scenario with `flags` applied.
    fn replace(&self, flags: Vec<(String, Bound<'_, PyAny>)>) -> PyResult<Scenario> {
        let given = flag_list("replace", flags)?;
        let inner = preset::apply_flags(self.inner.clone(), &given).map_err(py_err)?;
        Ok(Scenario { inner })
    }

    /// The flags that describe this scenario: (Python keyword, value) pairs; the packs of a
    /// sample set as one `pack` list.
    fn flags<'py>(&self, py: Python<'py>) -> PyResult<Vec<(String, Bound<'py, PyAny>)>> {
        let all = flags::of(&self.inner);
        let packs: Vec<Bound<'py, PyAny>> = all
            .iter()
            .filter(|(n, _)| *n == "pack")
            .map(|(n, v)| to_py(py, n, v.clone()))
            .collect::<PyResult<_>>()?;
        let mut out = Vec::new();
        let mut packs_done = false;
        for (n, v) in all {
            if n == "pack" && packs.len() > 1 {
                if !packs_done {
                    out.push(("pack".to_string(), PyList::new(py, &packs)?.into_any()));
                    packs_done = true;
                }
                continue;
            }
            out.push((n.replace('-', "_"), to_py(py, n, v)?));
        }
        Ok(out)
    }

    /// Write this scenario as a preset file (RON), atomically.
    #[pyo3(signature = (path, description = ""))]
    fn to_preset(&self, py: Python<'_>, path: PathBuf, description: &str) -> PyResult<()> {
        let p = Preset::new(self.inner.clone(), description);
        py.detach(|| preset::save(&p, &path)).map_err(py_err)
    }

    /// The sample a one-sample evaluation or a network uses.
    fn first_sample(&self) -> usize {
        self.inner.first_sample()
    }

    /// Whether every shipped sample is asked for.
    fn all_samples(&self) -> bool {
        self.inner.samples == Samples::All
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<Scenario>()
            .is_ok_and(|o| o.get().inner == self.inner)
    }
}
