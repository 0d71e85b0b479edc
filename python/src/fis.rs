//! `Fis`, `readfis`, `writefis`, `evalfis`: the MATLAB-compatible Sugeno engine.

use fuzzymap_fis::{
    read_fis, write_fis, BatchEvaluator, Evaluator, Fis, MembershipFn, NoFirePolicy, BATCH_ROWS,
};
use numpy::ndarray::{s, Array2, ArrayView2, Axis, Ix1};
use numpy::{IntoPyArray, PyArray2, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use rayon::prelude::*;

use crate::errors::{fis_build_error, fis_error, os_error, value_error};

/// A Takagi–Sugeno fuzzy inference system (MATLAB: a ``sugfis`` object), validated and
/// compiled for evaluation. Build one with ``readfis``, ``Fis.from_str``, ``genfis1`` or
/// ``anfis``. Immutable: safe to share between threads. ``fis(X)`` is ``evalfis(fis, X)``;
/// ``str(fis)`` is its ``.fis`` text.
#[pyclass(name = "Fis", module = "fuzzymap", frozen)]
#[derive(Debug)]
pub(crate) struct PyFis {
    pub(crate) evaluator: Evaluator<f64>,
    /// The column-batched evaluator, for systems of bell and Gaussian MFs only (the trimf
    /// grids' compiled kernels are faster row by row).
    batch: Option<BatchEvaluator<f64>>,
}

/// Whether `fis` is evaluated in column batches: every MF a bell or a Gaussian.
fn batched(fis: &Fis<f64>) -> bool {
    fis.inputs
        .iter()
        .flat_map(|v| &v.terms)
        .all(|t| matches!(t.mf, MembershipFn::Gbellmf(_) | MembershipFn::Gaussmf(_)))
}

impl PyFis {
    /// Validates and compiles `fis`.
    pub(crate) fn build(py: Python<'_>, fis: Fis<f64>) -> PyResult<Self> {
        let evaluator = Evaluator::new(fis).map_err(|e| fis_build_error(py, &e))?;
        let batch = batched(evaluator.fis())
            .then(|| BatchEvaluator::new(evaluator.fis()))
            .flatten();
        Ok(Self { evaluator, batch })
    }

    fn fis(&self) -> &Fis<f64> {
        self.evaluator.fis()
    }
}

fn ranges<'py>(py: Python<'py>, it: impl Iterator<Item = [f64; 2]>) -> Bound<'py, PyArray2<f64>> {
    let flat: Vec<f64> = it.flat_map(|r| r.into_iter()).collect();
    let n = flat.len() / 2;
    // `flat` holds exactly n rows of 2.
    Array2::from_shape_vec((n, 2), flat)
        .unwrap_or_else(|_| Array2::zeros((0, 2)))
        .into_pyarray_bound(py)
}

#[pymethods]
impl PyFis {
    /// A system from MATLAB ``.fis`` text (MATLAB: ``readfis`` of a file with that text).
    /// Raises ``FisError`` with ``line`` and ``column``.
    #[staticmethod]
    fn from_str(py: Python<'_>, text: &str) -> PyResult<Self> {
        let (fis, _warnings) = read_fis(text).map_err(|e| fis_error(py, &e, None))?;
        Self::build(py, fis)
    }

    /// The system as MATLAB ``.fis`` text, what ``writefis`` writes (MATLAB: the file
    /// ``writefis`` writes).
    fn to_fis(&self) -> String {
        write_fis(self.fis())
    }

    fn __str__(&self) -> String {
        self.to_fis()
    }

    fn __repr__(&self) -> String {
        format!(
            "<fuzzymap.Fis '{}': {} input(s), {} output(s), {} rule(s), {} evaluator>",
            self.fis().name,
            self.num_inputs(),
            self.num_outputs(),
            self.num_rules(),
            self.evaluator.path()
        )
    }

    /// `Name`.
    #[getter]
    fn name(&self) -> String {
        self.fis().name.clone()
    }

    /// Number of input variables.
    #[getter]
    fn num_inputs(&self) -> usize {
        self.evaluator.num_inputs()
    }

    /// Number of output variables.
    #[getter]
    fn num_outputs(&self) -> usize {
        self.evaluator.num_outputs()
    }

    /// Number of rules.
    #[getter]
    fn num_rules(&self) -> usize {
        self.fis().rules.len()
    }

    /// `Range` of each input, shape (num_inputs, 2).
    #[getter]
    fn input_ranges<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        ranges(py, self.fis().inputs.iter().map(|v| v.range))
    }

    /// `Range` of each output, shape (num_outputs, 2).
    #[getter]
    fn output_ranges<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        ranges(py, self.fis().outputs.iter().map(|v| v.range))
    }

    /// `"batch"` (column batches: bell and Gaussian MFs), `"compiled"` (grid fast path) or
    /// `"general"`: how ``evalfis`` evaluates arrays of rows.
    #[getter]
    fn evaluator(&self) -> &'static str {
        match self.batch {
            Some(_) => "batch",
            None => self.evaluator.path().as_str(),
        }
    }

    /// ``evalfis(self, X, no_fire)`` (MATLAB: ``evalfis(fis, X)``).
    #[pyo3(signature = (x, no_fire = "midpoint"))]
    fn eval<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        no_fire: &str,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        eval_array(py, self, x, no_fire)
    }

    /// ``evalfis(self, X, no_fire)`` (MATLAB: ``evalfis(fis, X)``).
    #[pyo3(signature = (x, no_fire = "midpoint"))]
    fn __call__<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        no_fire: &str,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        eval_array(py, self, x, no_fire)
    }

    /// Pickling (and `copy`) go through the `.fis` text, which round-trips bit for bit.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        let from_str = slf.get_type().getattr("from_str")?;
        Ok((from_str, (slf.get().to_fis(),)))
    }

    fn __eq__(&self, other: &Self) -> bool {
        self.fis() == other.fis()
    }
}

/// Reads a MATLAB ``.fis`` file (MATLAB: ``readfis(filename)``).
///
/// Raises ``FisError`` (with ``line``, ``column`` and ``path``) for a malformed or invalid
/// system, ``OSError`` (``FileNotFoundError``, ...) when the file cannot be read.
#[pyfunction]
pub(crate) fn readfis(py: Python<'_>, path: std::path::PathBuf) -> PyResult<PyFis> {
    let shown = path.display().to_string();
    let bytes = std::fs::read(&path).map_err(|e| os_error(e, &shown))?;
    let text = String::from_utf8(bytes).map_err(|e| {
        let upto = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        let line = upto.iter().filter(|&&b| b == b'\n').count() + 1;
        let err = fuzzymap_fis::FisError::Unsupported {
            line,
            what: "not UTF-8 text (a binary file?)".to_owned(),
        };
        fis_error(py, &err, Some(&shown))
    })?;
    let (fis, _warnings) = read_fis(&text).map_err(|e| fis_error(py, &e, Some(&shown)))?;
    PyFis::build(py, fis)
}

/// Writes ``fis`` as a MATLAB ``.fis`` file (MATLAB: ``writefis(fis, filename)``): MATLAB's
/// key order, shortest round-trip numbers, so ``readfis`` gives back a system that evaluates
/// bit for bit the same. Raises ``OSError`` when the file cannot be written.
#[pyfunction]
pub(crate) fn writefis(fis: &PyFis, path: std::path::PathBuf) -> PyResult<()> {
    let shown = path.display().to_string();
    std::fs::write(&path, write_fis(fis.fis())).map_err(|e| os_error(e, &shown))
}

fn policy(no_fire: &str) -> PyResult<NoFirePolicy> {
    match no_fire {
        "midpoint" => Ok(NoFirePolicy::Midpoint),
        "nan" => Ok(NoFirePolicy::Nan),
        "error" => Ok(NoFirePolicy::Error),
        other => Err(value_error(format!(
            "no_fire={other:?}: expected \"midpoint\", \"nan\" or \"error\""
        ))),
    }
}

/// Evaluates every row of `x` into `out` (n × num_outputs, row-major) in blocks of
/// [`BATCH_ROWS`] rows gathered column by column.
fn eval_batches(
    b: &BatchEvaluator<f64>,
    x: ArrayView2<'_, f64>,
    out: &mut [f64],
    policy: NoFirePolicy,
    first_row: usize,
) -> Result<(), String> {
    let m = b.num_outputs();
    let mut cols = vec![0.0; x.ncols() * BATCH_ROWS];
    for (c, (block, y)) in x
        .axis_chunks_iter(Axis(0), BATCH_ROWS)
        .zip(out.chunks_mut(BATCH_ROWS * m.max(1)))
        .enumerate()
    {
        for (i, col) in block.axis_iter(Axis(1)).enumerate() {
            for (dst, v) in cols[i * BATCH_ROWS..].iter_mut().zip(col.iter()) {
                *dst = *v;
            }
        }
        b.evaluate_block(&cols, block.nrows(), y, policy)
            .map_err(|(r, e)| format!("row {}: {e}", first_row + c * BATCH_ROWS + r))?;
    }
    Ok(())
}

/// Evaluates every row of `x` into `out` (n × num_outputs, row-major). The row is read in
/// place when the array's rows are contiguous, else gathered into one reused buffer.
fn eval_rows(
    fis: &PyFis,
    x: ArrayView2<'_, f64>,
    out: &mut [f64],
    policy: NoFirePolicy,
    first_row: usize,
) -> Result<(), String> {
    if let Some(b) = &fis.batch {
        return eval_batches(b, x, out, policy, first_row);
    }
    let ev = &fis.evaluator;
    let m = ev.num_outputs();
    let mut buf = vec![0.0; x.ncols()];
    for (k, (row, y)) in x
        .axis_iter(Axis(0))
        .zip(out.chunks_exact_mut(m))
        .enumerate()
    {
        let input: &[f64] = match row.as_slice() {
            Some(s) => s,
            None => {
                for (b, v) in buf.iter_mut().zip(row.iter()) {
                    *b = *v;
                }
                &buf
            }
        };
        ev.evaluate(input, y, policy)
            .map_err(|e| format!("row {}: {e}", first_row + k))?;
    }
    Ok(())
}

/// Rows per parallel task: below two of these the call stays on the calling thread.
const CHUNK_ROWS: usize = 8192;

/// [`eval_rows`] over blocks of [`CHUNK_ROWS`] rows on rayon's pool; the error reported is
/// that of the first failing row.
fn eval_rows_parallel(
    ev: &PyFis,
    x: ArrayView2<'_, f64>,
    out: &mut [f64],
    policy: NoFirePolicy,
) -> Result<(), String> {
    let n = x.nrows();
    let m = ev.evaluator.num_outputs();
    if n < 2 * CHUNK_ROWS || m == 0 {
        return eval_rows(ev, x, out, policy, 0);
    }
    let mut errors: Vec<(usize, String)> = out
        .par_chunks_mut(CHUNK_ROWS * m)
        .enumerate()
        .filter_map(|(c, block)| {
            let start = c * CHUNK_ROWS;
            let end = (start + CHUNK_ROWS).min(n);
            eval_rows(ev, x.slice(s![start..end, ..]), block, policy, start)
                .err()
                .map(|e| (start, e))
        })
        .collect();
    errors.sort_by_key(|(start, _)| *start);
    match errors.into_iter().next() {
        Some((_, e)) => Err(e),
        None => Ok(()),
    }
}

/// `x` as a float64 array view: numpy float64 arrays (any order, any strides) are read in
/// place; anything else goes through `numpy.asarray(x, dtype=float64)` once.
pub(crate) fn as_f64<'py>(x: &Bound<'py, PyAny>) -> PyResult<PyReadonlyArrayDyn<'py, f64>> {
    if let Ok(a) = x.extract::<PyReadonlyArrayDyn<'py, f64>>() {
        return Ok(a);
    }
    let np = x.py().import_bound("numpy")?;
    let kwargs = pyo3::types::PyDict::new_bound(x.py());
    kwargs.set_item("dtype", "float64")?;
    let a = np.call_method("asarray", (x,), Some(&kwargs))?;
    a.extract()
}

/// Evaluates `fis` at the rows of `x` (see `evalfis`).
fn eval_array<'py>(
    py: Python<'py>,
    fis: &PyFis,
    x: &Bound<'py, PyAny>,
    no_fire: &str,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let policy = policy(no_fire)?;
    let x = as_f64(x)?;
    let n_in = fis.num_inputs();
    let view = x.as_array();
    let view2 = match view.ndim() {
        1 => view
            .into_dimensionality::<Ix1>()
            .map_err(|e| value_error(e.to_string()))?
            .insert_axis(Axis(0)),
        2 => view
            .into_dimensionality()
            .map_err(|e| value_error(e.to_string()))?,
        d => {
            return Err(value_error(format!(
                "X has {d} dimensions: expected a 2-D array (n, {n_in}) or a 1-D row ({n_in},)"
            )))
        }
    };
    if view2.ncols() != n_in {
        return Err(value_error(format!(
            "X has shape {:?}: expected (n, {n_in}) (one column per input of '{}')",
            x.shape(),
            fis.fis().name
        )));
    }
    let m = fis.num_outputs();
    let n = view2.nrows();
    // The rows are read while other Python threads run: the GIL is released.
    let result = py.allow_threads(move || {
        let mut out = vec![0.0; n * m];
        eval_rows_parallel(fis, view2, &mut out, policy).map(|()| out)
    });
    let out = result.map_err(value_error)?;
    Array2::from_shape_vec((n, m), out)
        .map(|a| a.into_pyarray_bound(py))
        .map_err(|e| value_error(e.to_string()))
}

/// Evaluates a Sugeno system at every row of X (MATLAB: ``evalfis(fis, X)``).
///
/// X is array-like of shape ``(n, num_inputs)`` (a 1-D X is one row); float64 arrays in C or
/// Fortran order are read in place, other inputs are converted once with ``numpy.asarray``.
/// Returns a float64 array of shape ``(n, num_outputs)``, as MATLAB does. The loop runs in
/// Rust with the GIL released (from 16,384 rows on, in blocks on all cores); systems whose MFs are
/// all bells or Gaussians are evaluated in column batches of 128 rows (fuzzymap-fis's
/// ``BatchEvaluator``: MATLAB's formulas in MATLAB's order, as ``Fis::evaluate``). Inputs are not
/// clamped to the ranges (MATLAB semantics).
///
/// ``no_fire`` chooses the output when no rule fires: ``"midpoint"`` (MATLAB: the middle of
/// each output's range), ``"nan"`` (fuzzylite), or ``"error"`` (raises ``ValueError`` naming
/// the row).
#[pyfunction]
#[pyo3(signature = (fis, x, no_fire = "midpoint"))]
pub(crate) fn evalfis<'py>(
    py: Python<'py>,
    fis: &PyFis,
    x: &Bound<'py, PyAny>,
    no_fire: &str,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    eval_array(py, fis, x, no_fire)
}
