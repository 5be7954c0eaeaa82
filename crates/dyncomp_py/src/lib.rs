//! Python bindings of the dyncomp reference federate (module `dyncomp._core`).
//!
//! Thin by design: the simulation takes a resolved scenario as JSON and returns the log
//! columns; kernels are exposed one module file per physics area so that Python tests can
//! check them against independent libraries (pyerfa, jplephem, mpmath).

use pyo3::prelude::*;

mod atmos;
mod ephem;
mod frames;
mod gravity;
mod sim;

pyo3::create_exception!(_core, DyncompError, pyo3::exceptions::PyException);
// The engine failed on a valid scenario (e.g. the integration failed); a subclass of DyncompError.
pyo3::create_exception!(_core, DyncompRunError, DyncompError);

/// Map any crate error to the Python exception `dyncomp.DyncompError` with its message.
pub(crate) fn to_py_err<E: std::fmt::Display>(e: E) -> PyErr {
    DyncompError::new_err(e.to_string())
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("DyncompError", m.py().get_type::<DyncompError>())?;
    m.add("DyncompRunError", m.py().get_type::<DyncompRunError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    sim::register(m)?;
    frames::register(m)?;
    gravity::register(m)?;
    ephem::register(m)?;
    atmos::register(m)?;
    Ok(())
}
