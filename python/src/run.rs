//! `simulate`, `train_maps`, `reproduce`: the experiment's runs, as `fuzzymap simulate`,
//! `fuzzymap train` and `fuzzymap reproduce` do them (the same library functions), with the
//! GIL released while they run.

use std::path::PathBuf;

use fuzzymap_experiment::{self as experiment, ControllerId};
use fuzzymap_sim::{Observer, Sample, LOG_COLUMNS};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::value_error;
use crate::experiment::{load, run_error};
use crate::fis::PyFis;

/// The `log.csv` columns in memory: one row of [`LOG_COLUMNS`] per control sample.
#[derive(Debug, Default)]
struct Columns(Vec<[f64; LOG_COLUMNS.len()]>);

impl Observer for Columns {
    fn on_sample(&mut self, s: &Sample) -> fuzzymap_sim::Result<()> {
        self.0.push(s.log_row());
        Ok(())
    }
}

/// A JSON value as the Python object `json.loads` makes of it.
fn to_python<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    let text = serde_json::to_string(v).map_err(|e| value_error(e.to_string()))?;
    py.import_bound("json")?.call_method1("loads", (text,))
}

/// The keys of the controllers `simulate` runs, in the report's order.
pub(crate) fn simulated_keys() -> Vec<&'static str> {
    experiment::CONTROLLERS
        .iter()
        .filter(|c| c.simulated)
        .map(|c| c.key)
        .collect()
}

/// The simulated controller of key `key`.
fn controller_id(key: &str) -> PyResult<ControllerId> {
    let keys = simulated_keys();
    match key.parse::<ControllerId>() {
        Ok(id) if keys.contains(&id.key()) => Ok(id),
        _ => Err(value_error(format!(
            "controller={key:?}: expected one of {}",
            keys.join(", ")
        ))),
    }
}

/// Simulates one controller on the experiment's trajectory (`fuzzymap simulate`).
///
/// See `fuzzymap.simulate` (the Python wrapper documents the arguments).
#[pyfunction]
#[pyo3(signature = (controller, experiment = None, maps = None))]
pub(crate) fn simulate<'py>(
    py: Python<'py>,
    controller: &str,
    experiment: Option<&Bound<'py, PyAny>>,
    maps: Option<PathBuf>,
) -> PyResult<Bound<'py, PyDict>> {
    let kind = controller_id(controller)?;
    let exp = load(py, experiment)?.experiment;
    if let (false, Some(dir)) = (kind.has_maps(), &maps) {
        let text = format!(
            "maps={} is ignored: {} uses no fuzzy maps",
            dir.display(),
            kind.info().label
        );
        PyErr::warn_bound(
            py,
            &py.get_type_bound::<pyo3::exceptions::PyUserWarning>(),
            &text,
            1,
        )?;
    }
    let run = py.allow_threads(|| -> anyhow::Result<_> {
        let maps = experiment::maps_for(&exp, kind, maps.as_deref(), &())?;
        let mut c = experiment::controller(&exp, kind, &maps)?;
        let mut log = Columns::default();
        let out = exp.sim.run(&mut *c, &*exp.trajectory, &mut log)?;
        Ok((out, log))
    });
    let (out, log) = run.map_err(|e| run_error(py, &e))?;
    let summary =
        experiment::run_summary(kind, &exp, &out).map_err(|e| value_error(e.to_string()))?;
    let columns = PyDict::new_bound(py);
    for (j, name) in LOG_COLUMNS.iter().enumerate() {
        let col: Vec<f64> = log.0.iter().map(|row| row[j]).collect();
        columns.set_item(*name, PyArray1::from_vec_bound(py, col))?;
    }
    let result = PyDict::new_bound(py);
    result.set_item("metrics", to_python(py, &summary)?)?;
    result.set_item("log", columns)?;
    Ok(result)
}

/// Trains the fuzzy maps (`fuzzymap train`).
///
/// See `fuzzymap.train_maps`.
#[pyfunction]
#[pyo3(signature = (experiment = None, out = None))]
pub(crate) fn train_maps<'py>(
    py: Python<'py>,
    experiment: Option<&Bound<'py, PyAny>>,
    out: Option<PathBuf>,
) -> PyResult<Bound<'py, PyDict>> {
    let loaded = load(py, experiment)?;
    let trained = py
        .allow_threads(|| {
            fuzzymap::train(
                &loaded.experiment,
                loaded.file.as_deref(),
                out.as_deref(),
                &(),
            )
        })
        .map_err(|e| run_error(py, &e))?;
    let maps = PyDict::new_bound(py);
    for setup in &trained.maps.setups {
        let elements = PyDict::new_bound(py);
        for m in &setup.maps {
            let fis = PyFis::build(py, m.fis().clone())?;
            elements.set_item(m.element.name(), Py::new(py, fis)?)?;
        }
        maps.set_item(&setup.name, elements)?;
    }
    let result = PyDict::new_bound(py);
    result.set_item("maps", maps)?;
    result.set_item("mapping", to_python(py, &trained.mapping)?)?;
    result.set_item("details", to_python(py, &trained.details)?)?;
    result.set_item("holds", trained.holds)?;
    result.set_item("tables", trained.tables)?;
    Ok(result)
}

/// Reproduces the paper's section 6 (`fuzzymap reproduce`).
///
/// See `fuzzymap.reproduce`.
#[pyfunction]
#[pyo3(signature = (out = PathBuf::from("out"), experiment = None, embedded = None))]
pub(crate) fn reproduce<'py>(
    py: Python<'py>,
    out: PathBuf,
    experiment: Option<&Bound<'py, PyAny>>,
    embedded: Option<PathBuf>,
) -> PyResult<Bound<'py, PyAny>> {
    let loaded = load(py, experiment)?;
    let summary = py
        .allow_threads(|| {
            fuzzymap::reproduce(
                &loaded.experiment,
                loaded.file.as_deref(),
                &out,
                embedded.as_deref(),
            )
        })
        .map_err(|e| run_error(py, &e))?;
    to_python(py, &summary)
}
