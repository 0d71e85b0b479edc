//! `fuzzymap._fuzzymap`: the PyO3 extension behind the `fuzzymap` Python package.
//!
//! The binding is thin: every number comes from the fuzzymap crates (`fuzzymap-fis`,
//! `fuzzymap-anfis`, `fuzzymap-arm`, `fuzzymap-experiment`, and the `fuzzymap` command's
//! library for `train_maps` and `reproduce`). Long calls (`evalfis` over many rows, ANFIS training)
//! run with the GIL released. The Python layer (`fuzzymap/__init__.py`) adds argument
//! conversion (`numpy.asarray`), docstrings and the `AnfisResult` record.

mod anfis;
mod arm;
mod errors;
mod experiment;
mod fis;
mod run;

use pyo3::prelude::*;

/// The extension module.
#[pymodule]
fn _fuzzymap(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("FisError", py.get_type_bound::<errors::FisError>())?;
    m.add_class::<fis::PyFis>()?;
    m.add_function(wrap_pyfunction!(fis::readfis, m)?)?;
    m.add_function(wrap_pyfunction!(fis::writefis, m)?)?;
    m.add_function(wrap_pyfunction!(fis::evalfis, m)?)?;
    m.add_function(wrap_pyfunction!(anfis::genfis1, m)?)?;
    m.add_function(wrap_pyfunction!(anfis::anfis, m)?)?;
    m.add_class::<arm::PyArm>()?;
    m.add(
        "ExperimentError",
        py.get_type_bound::<experiment::ExperimentError>(),
    )?;
    m.add(
        "LOG_COLUMNS",
        pyo3::types::PyTuple::new_bound(py, fuzzymap_sim::LOG_COLUMNS),
    )?;
    m.add(
        "CONTROLLERS",
        pyo3::types::PyTuple::new_bound(py, run::simulated_keys()),
    )?;
    m.add_function(wrap_pyfunction!(run::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(run::train_maps, m)?)?;
    m.add_function(wrap_pyfunction!(run::reproduce, m)?)?;
    Ok(())
}
