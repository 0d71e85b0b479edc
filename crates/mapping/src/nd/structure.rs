//! The structure of an arm whose first joint turns about a fixed axis: the generalised
//! structured maps of issue 14.
//!
//! Turning joint 1 by q1 turns the whole arm rigidly about its axis a (through o): the tool
//! position is p(q) = o + S(q1) (p(0, q') − o) and every joint axis and lever turns with it, so
//! the task Jacobian is J(q) = S(q1) J(0, q'), q' = (q2, …, qN). S is the rotation by q1 about a
//! for the position task (Rodrigues), and blockdiag(Rz(±q1), 1) for the planar task (x, y, φ)
//! about a = ±z. B(q) does not depend on q1 (the kinetic energy is invariant under a rigid
//! turn of the whole arm), so
//!
//!   Jᵀ(q) = K(q')ᵀ S(q1)ᵀ,  B J⁻¹(q) = B(q') K(q')⁻¹ S(q1)ᵀ,  K(q') = J(0, q'),
//!
//! and only the elements of Kᵀ and B K⁻¹, functions of N − 1 joints, need maps; S(q1)ᵀ is
//! applied exactly (one sin/cos of the measured q1). g(q) = g(0, q') when gravity is parallel
//! to a. [`factorisation_residual`] checks all of it numerically on a model.

use fuzzymap_real::Real;

use crate::error::{MappingError, Result};
use crate::nd::config::NdMapConfig;
use crate::nd::inputs::{input_name, sees_first_joint, MapInput};
use crate::nd::model::{NdModel, NdTask};

/// States of the domain's checking grid on which [`check_structured_inputs`] compares.
const INVARIANCE_SAMPLES: usize = 64;

/// Relative change (of the input's largest |value|) under which a task input counts as not
/// turning with joint 1.
const INVARIANCE_TOLERANCE: f64 = 1e-9;

/// Axes closer to ±z than this (in sin of the angle) are treated as ±z.
const Z_AXIS_TOLERANCE: f64 = 1e-12;

/// The rotation S(q1) of the task coordinates (see the module docs):
/// `fuzzymap_control::NdRotation`, applied by the n-joint PD+FMT.
pub use fuzzymap_control::nd::NdRotation as BaseRotation;

/// The rotation of `model`'s task by its first joint: about ±z when its axis is within 1e-12
/// of ±z, else (position task) about the axis itself.
///
/// # Errors
/// [`MappingError::Structure`] when joint 1 is not revolute, or (planar task) its axis is
/// not ±z.
pub fn base_rotation(model: &dyn NdModel) -> Result<BaseRotation> {
    let a = model.base_axis().ok_or_else(|| MappingError::Structure {
        reason: "joint 1 is not revolute: there is no rotation to factor out".into(),
    })?;
    let [x, y, z] = a.axis;
    let off_z = (x * x + y * y).sqrt();
    if off_z <= Z_AXIS_TOLERANCE {
        return Ok(BaseRotation::AboutZ { sign: z.signum() });
    }
    match model.task() {
        NdTask::Position | NdTask::Pose => Ok(BaseRotation::Axis { axis: a.axis }),
        NdTask::Planar => Err(MappingError::Structure {
            reason: format!(
                "joint 1's axis is ({x}, {y}, {z}) in the base frame; the planar task \
                 (x, y, phi) factors only about ±z"
            ),
        }),
    }
}

/// Checks that a structured set's inputs do not turn with joint 1: structured maps are
/// trained at q1 = 0 and evaluated at the measured q and p(q), so an input must have the same
/// value at q and at (0, q2, …). Joints q2 … qN and their sums always do; x, y, phi, theta
/// and the orientation never do (refused by name); z does for a vertical first axis and rho
/// when that axis is the base's z axis, which is checked on the model at up to 64 states of
/// the whole domain's checking grid (change ≤ 1e-9 of the input's largest |value|).
///
/// # Errors
/// [`MappingError::Config`] (key `inputs`) for an input that sees joint 1;
/// [`MappingError::Structure`] naming the input and the change found; the model's errors.
pub fn check_structured_inputs(model: &dyn NdModel, config: &NdMapConfig) -> Result<()> {
    let task = model.task();
    if let Some(&i) = config.inputs.iter().find(|&&i| sees_first_joint(i, task)) {
        return Err(MappingError::Config {
            key: "inputs".into(),
            value: input_name(i, task),
            expected: "for structured maps (q1 applied exactly as a rotation) only inputs that \
                       do not turn with joint 1: q2 … qN, their sums, z, rho; add q1 (or \
                       theta) to the inputs for plain maps instead",
        });
    }
    let tasky: Vec<MapInput> = config
        .inputs
        .iter()
        .copied()
        .filter(|i| matches!(i, MapInput::Task(_) | MapInput::Radius))
        .collect();
    if tasky.is_empty() {
        return Ok(());
    }
    let check = config.domain.check_grid();
    let every = check.len().div_ceil(INVARIANCE_SAMPLES).max(1);
    for q in check.iter().step_by(every) {
        let at = model.exact(q)?;
        let mut q0 = q.clone();
        q0[0] = 0.0;
        let at0 = model.exact(&q0)?;
        for &i in &tasky {
            let (v, v0) = (i.value(&at.q, &at.p), i.value(&at0.q, &at0.p));
            if (v - v0).abs() > INVARIANCE_TOLERANCE * v.abs().max(v0.abs()).max(1e-300) {
                return Err(MappingError::Structure {
                    reason: format!(
                        "input {} turns with joint 1 on this arm ({v} at q = {q:?}, {v0} with \
                         q1 = 0): structured maps cannot take it; add q1 (or theta) to the \
                         inputs for plain maps, or drop it",
                        input_name(i, task)
                    ),
                });
            }
        }
    }
    Ok(())
}

/// A ← A S(q1)ᵀ for N × M row-major matrices, M = 3 or 6 (each 3-block v of a row becomes
/// (S v)ᵀ: the pose's linear and angular parts turn alike), one `sin_cos`.
pub(crate) fn rotate_rows<R: Real>(rot: &BaseRotation, q1: R, matrices: [&mut [R]; 2]) {
    let sc = rot.sin_cos(q1);
    for a in matrices {
        for block in a.chunks_exact_mut(3) {
            rot.rotate_row(sc, block);
        }
    }
}

/// The largest deviation at `q` from the factorisation: max over the elements of
/// |Jᵀ(q) − Kᵀ(q') S(q1)ᵀ|, |B J⁻¹(q) − B K⁻¹(q') S(q1)ᵀ| and, when `gravity` is true,
/// |g(q) − g(0, q')|, each relative to the largest element of its matrix (≥ 1e-300).
///
/// # Errors
/// [`base_rotation`]'s and the model's errors.
pub fn factorisation_residual(model: &dyn NdModel, q: &[f64], gravity: bool) -> Result<f64> {
    let rot = base_rotation(model)?;
    let full = model.exact(q)?;
    let mut q0 = q.to_vec();
    q0[0] = 0.0;
    let at0 = model.exact(&q0)?;
    let rel = |a: &[f64], b: &[f64]| {
        let scale = a.iter().fold(1e-300_f64, |m, v| m.max(v.abs()));
        a.iter()
            .zip(b)
            .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs() / scale))
    };
    let mut worst = 0.0_f64;
    let rows = |m: &nalgebra::DMatrix<f64>| m.transpose().as_slice().to_vec();
    let (mut jt, mut bk) = (rows(&at0.jt), rows(&at0.bjinv));
    rotate_rows(&rot, q[0], [&mut jt, &mut bk]);
    worst = worst.max(rel(&rows(&full.jt), &jt));
    worst = worst.max(rel(&rows(&full.bjinv), &bk));
    if gravity {
        worst = worst.max(rel(full.g.as_slice(), at0.g.as_slice()));
    }
    Ok(worst)
}

/// max |g(q) − g(0, q')| at `q` relative to max |g(q)|: zero to rounding when gravity is
/// parallel to joint 1's axis (the UR5), small for the SO-100, whose first axis is 2.7e-6 rad
/// off the vertical in its URDF.
///
/// # Errors
/// The model's errors.
pub fn gravity_q1_residual(model: &dyn NdModel, q: &[f64]) -> Result<f64> {
    let full = model.exact(q)?;
    let mut q0 = q.to_vec();
    if let Some(q1) = q0.first_mut() {
        *q1 = 0.0;
    }
    let at0 = model.exact(&q0)?;
    let scale = full.g.iter().fold(1e-300_f64, |m, v| m.max(v.abs()));
    Ok(full
        .g
        .iter()
        .zip(at0.g.iter())
        .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs() / scale)))
}
