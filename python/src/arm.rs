//! `Arm`: the two-link SCARA model of the paper (Eq. 1–7, Table 1), fuzzymap-arm.

use fuzzymap_arm::{Arm, ArmError, ArmParams, Elbow, Mat2, RotorModel, Vec2};
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;

use crate::errors::value_error;
use crate::fis::as_f64;

fn arm_error(e: &ArmError) -> PyErr {
    value_error(e.to_string())
}

/// A 2-vector from a 1-D array of length 2.
fn vec2(what: &str, a: &Bound<'_, PyAny>) -> PyResult<Vec2<f64>> {
    let a = as_f64(a)?;
    let v = a.as_array();
    if v.ndim() != 1 || v.len() != 2 {
        return Err(value_error(format!(
            "{what} has shape {:?}: expected (2,)",
            a.shape()
        )));
    }
    Ok([v[0], v[1]])
}

fn out_vec<'py>(py: Python<'py>, v: Vec2<f64>) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice_bound(py, &v)
}

fn out_mat<'py>(py: Python<'py>, m: Mat2<f64>) -> Bound<'py, PyArray2<f64>> {
    let rows = m.0;
    let flat = PyArray1::from_slice_bound(py, &[rows[0][0], rows[0][1], rows[1][0], rows[1][1]]);
    // A 4-element array always reshapes to 2 × 2.
    match flat.reshape([2, 2]) {
        Ok(a) => a,
        Err(_) => PyArray2::zeros_bound(py, [2, 2], false),
    }
}

/// The planar two-link SCARA arm of the paper (Eq. 1–7) with the parameters of Table 1
/// (those of ``experiments/paper.toml``); keywords replace single parameters (l1, l2, lc1,
/// lc2, m1–m4, i1–i4, j1, j2, mu1, mu2, kr in SI units; rotor = "reflected" or "complete"). Vectors are arrays of shape (2,),
/// matrices of shape (2, 2). MATLAB's Robotics System Toolbox equivalents: ``getTransform``
/// (fk), ``inverseKinematics`` (ik), ``geometricJacobian`` (jacobian), ``massMatrix``,
/// ``velocityProduct`` (coriolis @ qd), ``forwardDynamics``. ``experiment`` is a path or a
/// TOML string (its ``[arm]`` table, read by fuzzymap-experiment); keywords then override it.
#[pyclass(name = "Arm", module = "fuzzymap", frozen)]
#[derive(Debug)]
pub(crate) struct PyArm {
    arm: Arm<f64>,
}

#[pymethods]
impl PyArm {
    #[new]
    #[pyo3(signature = (experiment = None, **params))]
    fn new(
        experiment: Option<&Bound<'_, PyAny>>,
        params: Option<&Bound<'_, pyo3::types::PyDict>>,
    ) -> PyResult<Self> {
        let mut p = match experiment {
            None => ArmParams::table1(),
            Some(e) => crate::experiment::load(e.py(), Some(e))?.experiment.arm,
        };
        if let Some(d) = params {
            for (k, v) in d.iter() {
                let key: String = k.extract()?;
                if key == "rotor" {
                    let rotor: String = v.extract()?;
                    p.rotor = match rotor.as_str() {
                        "reflected" => RotorModel::Reflected,
                        "complete" => RotorModel::Complete,
                        other => {
                            return Err(value_error(format!(
                                "rotor={other:?}: expected \"reflected\" or \"complete\""
                            )))
                        }
                    };
                    continue;
                }
                let value: f64 = v.extract().map_err(|_| {
                    value_error(format!("arm parameter {key} = {v}: expected a number"))
                })?;
                let slot = match key.as_str() {
                    "l1" => &mut p.l1,
                    "l2" => &mut p.l2,
                    "lc1" => &mut p.lc1,
                    "lc2" => &mut p.lc2,
                    "m1" => &mut p.m1,
                    "m2" => &mut p.m2,
                    "m3" => &mut p.m3,
                    "m4" => &mut p.m4,
                    "i1" => &mut p.i1,
                    "i2" => &mut p.i2,
                    "i3" => &mut p.i3,
                    "i4" => &mut p.i4,
                    "j1" => &mut p.j1,
                    "j2" => &mut p.j2,
                    "mu1" => &mut p.mu1,
                    "mu2" => &mut p.mu2,
                    "kr" => &mut p.kr,
                    other => {
                        return Err(value_error(format!(
                            "unknown arm parameter {other:?}: expected one of l1, l2, lc1, lc2, \
                             m1, m2, m3, m4, i1, i2, i3, i4, j1, j2, mu1, mu2, kr"
                        )))
                    }
                };
                *slot = value;
            }
        }
        let arm = Arm::new(p).map_err(|e| arm_error(&e))?;
        Ok(Self { arm })
    }

    /// The parameters, as a dict (SI units; ``rotor`` is ``"reflected"`` or ``"complete"``).
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
        let p = self.arm.params();
        let d = pyo3::types::PyDict::new_bound(py);
        let values = [
            ("l1", p.l1),
            ("l2", p.l2),
            ("lc1", p.lc1),
            ("lc2", p.lc2),
            ("m1", p.m1),
            ("m2", p.m2),
            ("m3", p.m3),
            ("m4", p.m4),
            ("i1", p.i1),
            ("i2", p.i2),
            ("i3", p.i3),
            ("i4", p.i4),
            ("j1", p.j1),
            ("j2", p.j2),
            ("mu1", p.mu1),
            ("mu2", p.mu2),
            ("kr", p.kr),
        ];
        for (k, v) in values {
            d.set_item(k, v)?;
        }
        let rotor = match p.rotor {
            RotorModel::Reflected => "reflected",
            RotorModel::Complete => "complete",
        };
        d.set_item("rotor", rotor)?;
        Ok(d)
    }

    /// Forward kinematics p = k(q) (Eq. 2), m.
    fn fk<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        Ok(out_vec(py, self.arm.forward_kinematics(vec2("q", q)?)))
    }

    /// Inverse kinematics q = k⁻¹(p), rad.
    #[pyo3(signature = (p, elbow = "positive"))]
    fn ik<'py>(
        &self,
        py: Python<'py>,
        p: &Bound<'py, PyAny>,
        elbow: &str,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let elbow = match elbow {
            "positive" => Elbow::Positive,
            "negative" => Elbow::Negative,
            other => {
                return Err(value_error(format!(
                    "elbow={other:?}: expected \"positive\" or \"negative\""
                )))
            }
        };
        let q = self
            .arm
            .inverse_kinematics(vec2("p", p)?, elbow)
            .map_err(|e| arm_error(&e))?;
        Ok(out_vec(py, q))
    }

    /// The Jacobian J(q) (Eq. 3), m/rad.
    fn jacobian<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        Ok(out_mat(py, self.arm.jacobian(vec2("q", q)?)))
    }

    /// dJ/dt (q, q̇), m/(rad s).
    fn jacobian_dot<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        Ok(out_mat(
            py,
            self.arm.jacobian_dot(vec2("q", q)?, vec2("qd", qd)?),
        ))
    }

    /// The mass matrix B(q) (Eq. 4), kg m².
    fn mass_matrix<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        Ok(out_mat(py, self.arm.mass_matrix(vec2("q", q)?)))
    }

    /// The Coriolis and centrifugal matrix C(q, q̇) (Eq. 5), kg m²/s.
    fn coriolis<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        Ok(out_mat(
            py,
            self.arm.coriolis(vec2("q", q)?, vec2("qd", qd)?),
        ))
    }

    /// Viscous friction (Eq. 7): the matrix F = diag(μ1, μ2) (N m s/rad) without `qd`, the
    /// torque F q̇ (N m) with it.
    #[pyo3(signature = (qd = None))]
    fn friction<'py>(&self, py: Python<'py>, qd: Option<&Bound<'py, PyAny>>) -> PyResult<PyObject> {
        let f = self.arm.friction();
        Ok(match qd {
            None => out_mat(py, f).into_any().unbind(),
            Some(qd) => out_vec(py, f.mul_vec(vec2("qd", qd)?)).into_any().unbind(),
        })
    }

    /// Forward dynamics q̈ = B⁻¹(τ − C q̇ − F q̇) (Eq. 1, g = 0), rad/s².
    fn forward_dynamics<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let qdd = self
            .arm
            .forward_dynamics(vec2("q", q)?, vec2("qd", qd)?, vec2("tau", tau)?)
            .map_err(|e| arm_error(&e))?;
        Ok(out_vec(py, qdd))
    }
}
