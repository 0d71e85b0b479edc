//! The experiment (a path or a TOML text) and the errors of what runs it: `simulate`,
//! `train_maps` and `reproduce` raise `fuzzymap.ExperimentError` (a `ValueError`) with the
//! file, key, line and column, `OSError` for files, `FisError` for a bad map.

use std::path::PathBuf;

use fuzzymap_experiment::{Experiment, ExperimentError as RsExperimentError};
use pyo3::exceptions::PyOSError;
use pyo3::prelude::*;

use crate::errors::fis_error;

pyo3::create_exception!(
    fuzzymap,
    ExperimentError,
    pyo3::exceptions::PyValueError,
    "An experiment that cannot be loaded, validated or run (fuzzymap's message). `path` is the \
     experiment file (or source name), `key` the TOML key path (`arm.m1`), `line` and \
     `column` (1-based) locate a TOML error; each is None where unknown."
);

/// The name given to an experiment passed as a TOML string.
pub(crate) const TOML_SOURCE: &str = "<experiment TOML string>";

/// A loaded experiment and the file it came from (None: embedded, or a TOML string).
pub(crate) struct Loaded {
    pub(crate) experiment: Experiment,
    pub(crate) file: Option<PathBuf>,
}

/// Loads `experiment`: None is the paper's (embedded); a `str` containing a newline or an `=`
/// is a TOML text (no file name can hold a newline, and a TOML document with at least one
/// key holds an `=`); any other `str` or `os.PathLike` is a path.
pub(crate) fn load(py: Python<'_>, experiment: Option<&Bound<'_, PyAny>>) -> PyResult<Loaded> {
    let Some(e) = experiment else {
        let experiment = fuzzymap_experiment::load(None).map_err(|e| experiment_error(py, &e))?;
        return Ok(Loaded {
            experiment,
            file: None,
        });
    };
    let text: Option<String> = e
        .extract::<String>()
        .ok()
        .filter(|t| t.contains('\n') || t.contains('='));
    let (loaded, file) = match text {
        Some(t) => (fuzzymap_experiment::parse(&t, TOML_SOURCE, None), None),
        None => {
            let path: PathBuf = e.extract().map_err(|_| {
                crate::errors::value_error(format!(
                    "experiment={e}: expected None, a path (str or os.PathLike) or a TOML string"
                ))
            })?;
            (fuzzymap_experiment::load(Some(&path)), Some(path))
        }
    };
    match loaded {
        Ok(experiment) => Ok(Loaded { experiment, file }),
        Err(err) => Err(experiment_error(py, &err)),
    }
}

/// `OSError` for an unreadable file, else `fuzzymap.ExperimentError` with its location.
pub(crate) fn experiment_error(py: Python<'_>, e: &RsExperimentError) -> PyErr {
    if let Some((path, cause)) = read_error(e) {
        return io_error(
            strerror(cause),
            cause.raw_os_error(),
            Some(path.display().to_string()),
        );
    }
    located(py, e.to_string(), Some(e))
}

/// The system's text of an I/O error without Rust's " (os error N)" suffix.
fn strerror(e: &std::io::Error) -> String {
    let text = e.to_string();
    match text.split(" (os error").next() {
        Some(head) => head.to_owned(),
        None => text,
    }
}

/// The I/O message of a map directory that could not be read, inside `e`.
fn mapping_io(e: &RsExperimentError) -> Option<&str> {
    match e {
        RsExperimentError::Mapping(fuzzymap_mapping::MappingError::Io { message, .. }) => {
            Some(message)
        }
        RsExperimentError::InFile { cause, .. } | RsExperimentError::Context { cause, .. } => {
            mapping_io(cause)
        }
        _ => None,
    }
}

/// The errno of a message that ends in Rust's " (os error N)".
fn os_error_code(message: &str) -> Option<i32> {
    let tail = message.rsplit_once("(os error ")?.1;
    tail.strip_suffix(')')?.parse().ok()
}

/// The unreadable file inside `e`, if that is what it is.
fn read_error(e: &RsExperimentError) -> Option<(&std::path::Path, &std::io::Error)> {
    match e {
        RsExperimentError::Read { path, cause } => Some((path, cause)),
        RsExperimentError::InFile { cause, .. } | RsExperimentError::Context { cause, .. } => {
            read_error(cause)
        }
        _ => None,
    }
}

/// `fuzzymap.ExperimentError(message)` with `path`, `key`, `line` and `column` from `e`.
fn located(py: Python<'_>, message: String, e: Option<&RsExperimentError>) -> PyErr {
    let loc = e.map(RsExperimentError::location).unwrap_or_default();
    let err = ExperimentError::new_err(message);
    let value = err.value_bound(py);
    let set = value
        .setattr("path", loc.file)
        .and_then(|()| value.setattr("key", loc.key))
        .and_then(|()| value.setattr("line", loc.line))
        .and_then(|()| value.setattr("column", loc.column));
    match set {
        Ok(()) => err,
        Err(e) => e,
    }
}

/// The Python exception of a failed `train`/`reproduce`/`simulate`: `OSError` for a file or
/// an output directory (with errno when the system gave one), `FisError` for a bad map,
/// else `fuzzymap.ExperimentError` (located when the cause is an experiment error).
pub(crate) fn run_error(py: Python<'_>, e: &anyhow::Error) -> PyErr {
    let message = fuzzymap::error_text(e);
    for cause in e.chain() {
        if let Some(x) = cause.downcast_ref::<RsExperimentError>() {
            if let Some(m) = mapping_io(x) {
                return io_error(message, os_error_code(m), None);
            }
            if let Some((path, io)) = read_error(x) {
                return io_error(message, io.raw_os_error(), Some(path.display().to_string()));
            }
            return located(py, message, Some(x));
        }
        if let Some(o) = cause.downcast_ref::<fuzzymap_output::OutputError>() {
            let io = match o {
                fuzzymap_output::OutputError::Io { source, .. } => source.raw_os_error(),
                _ => None,
            };
            return io_error(message, io, None);
        }
        if let Some(io) = cause.downcast_ref::<std::io::Error>() {
            return io_error(message, io.raw_os_error(), None);
        }
        if let Some(f) = cause.downcast_ref::<fuzzymap_fis::FisError>() {
            return fis_error(py, f, None);
        }
    }
    located(py, message, None)
}

/// `OSError(errno, message, filename)` (Python picks the subclass from errno:
/// `FileNotFoundError`, `PermissionError`, …), or `OSError(message)` without an errno.
fn io_error(message: String, errno: Option<i32>, filename: Option<String>) -> PyErr {
    match errno {
        Some(code) => PyOSError::new_err((code, message, filename)),
        None => PyOSError::new_err(message),
    }
}
