//! `cempack._native`: the engine of cempack for the Python package (`python/cempack`).
//!
//! A thin shell: every function hands its inputs to the engine crate and its results back
//! as Python objects (reports as the dicts of `cempack solve --json`, arrays as numpy
//! arrays). Long computations run on a worker thread without the interpreter's lock while
//! the calling thread polls for signals, so Ctrl-C raises the engine's cancel flag
//! (`interruptible`). Errors become `ValueError` (a bad value or file content), `OSError`
//! (a file that cannot be read or written), `RuntimeError` (a computation that could not
//! produce a result) or `NotImplementedError`, with the engine's one-line message.

mod arrays;
mod compute;
mod scenario;
mod tables;

use cempack_engine::Error;
use pyo3::exceptions::{PyNotImplementedError, PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex};
use std::time::Duration;

/// How often the calling thread looks for a pending signal (Ctrl-C) while the engine
/// works: a cancel reaches the engine within this, and the engine polls its flag between
/// batches of bonds and between solver iterations.
const SIGNAL_POLL: Duration = Duration::from_millis(20);

/// Stack of the worker thread (the main thread's usual size).
const WORKER_STACK: usize = 8 << 20;

/// The Python exception of an engine error, with its message.
pub(crate) fn py_err(e: Error) -> PyErr {
    let msg = e.to_string();
    match e {
        Error::Param { .. } | Error::Format { .. } => PyValueError::new_err(msg),
        Error::Io { .. } => PyOSError::new_err(msg),
        Error::NotYet(_) => PyNotImplementedError::new_err(msg),
        Error::Numerical(_) | Error::Cancelled => PyRuntimeError::new_err(msg),
    }
}

/// Run `work` on a worker thread, detached from the interpreter, and wait for it while
/// checking for signals: when a signal handler raises (KeyboardInterrupt on Ctrl-C) the
/// cancel flag given to `work` is raised, the worker is joined (the engine returns soon
/// after) and the handler's exception is returned. Called from a thread other than the
/// main one, no signal is seen and the wait simply ends with the work.
pub(crate) fn interruptible<T, F>(py: Python<'_>, work: F) -> PyResult<T>
where
    T: Send,
    F: FnOnce(&Arc<AtomicBool>) -> cempack_engine::Result<T> + Send,
{
    let cancel = Arc::new(AtomicBool::new(false));
    let done = (Mutex::new(false), Condvar::new());
    std::thread::scope(|scope| {
        let (flag, done) = (&cancel, &done);
        let worker = std::thread::Builder::new()
            .name("cempack-engine".into())
            .stack_size(WORKER_STACK)
            .spawn_scoped(scope, move || {
                let r = work(flag);
                *done.0.lock().unwrap_or_else(|e| e.into_inner()) = true;
                done.1.notify_all();
                r
            })
            .map_err(|e| PyRuntimeError::new_err(format!("cannot start a thread: {e}")))?;
        let mut interrupted = None;
        loop {
            let finished = py.detach(|| {
                let g = done.0.lock().unwrap_or_else(|e| e.into_inner());
                let (g, _) = done
                    .1
                    .wait_timeout_while(g, SIGNAL_POLL, |d| !*d)
                    .unwrap_or_else(|e| e.into_inner());
                *g
            });
            if finished {
                break;
            }
            if let Err(e) = py.check_signals() {
                cancel.store(true, Ordering::Relaxed);
                interrupted = Some(e);
                break;
            }
        }
        let result = py.detach(|| worker.join());
        if let Some(e) = interrupted {
            return Err(e);
        }
        match result {
            Ok(r) => r.map_err(py_err),
            Err(_) => Err(PyRuntimeError::new_err(
                "internal error: the engine panicked (a bug: please report it)",
            )),
        }
    })
}

/// The native module.
#[pymodule]
#[pyo3(name = "_native")]
fn native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<scenario::Scenario>()?;
    m.add_function(wrap_pyfunction!(compute::solve, m)?)?;
    m.add_function(wrap_pyfunction!(compute::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(compute::sensitivity, m)?)?;
    m.add_function(wrap_pyfunction!(compute::network, m)?)?;
    m.add_function(wrap_pyfunction!(compute::bond_forces, m)?)?;
    m.add_function(wrap_pyfunction!(arrays::bond, m)?)?;
    m.add_function(wrap_pyfunction!(arrays::dn, m)?)?;
    m.add_function(wrap_pyfunction!(tables::flags, m)?)?;
    m.add_function(wrap_pyfunction!(tables::catalogue, m)?)?;
    m.add_function(wrap_pyfunction!(tables::states, m)?)?;
    m.add_function(wrap_pyfunction!(tables::sweep_params, m)?)?;
    m.add_function(wrap_pyfunction!(tables::materials, m)?)?;
    m.add_function(wrap_pyfunction!(tables::loads, m)?)?;
    Ok(())
}
