//! Where an n-joint run starts, and how well-conditioned the task Jacobian is along the path.

use fuzzymap_control::JointState;
use fuzzymap_manipulator::{mat_vec, Manipulator};
use nalgebra::DMatrix;
use serde::Serialize;

use crate::error::{Result, SimError};
use crate::task::TaskTrajectory;

/// Newton steps at most per inverse-kinematics solve.
const MAX_NEWTON_STEPS: usize = 100;
/// Residual ‖p_d − k(q)‖∞ accepted (task units: m, rad).
const IK_TOLERANCE: f64 = 1e-12;
/// Largest joint step of one Newton iteration, rad (keeps the iteration on its branch).
const MAX_STEP_RAD: f64 = 0.2;

/// q with k(q) = p_target, by Newton's method on the square task Jacobian from `guess`
/// (steps limited to 0.2 rad, at most 100 of them, residual ≤ 1e-12). `t` names the time in
/// errors.
///
/// # Errors
/// [`SimError::InverseKinematics`] when it does not converge (p_target out of reach or at a
/// singularity), [`SimError::Model`] for a singular J on the way.
pub fn inverse_kinematics<A, const N: usize>(
    model: &A,
    p_target: &[f64; N],
    guess: &[f64; N],
    t: f64,
) -> Result<[f64; N]>
where
    A: Manipulator<f64, N, N>,
{
    let mut q = *guess;
    let mut residual = f64::INFINITY;
    for _ in 0..MAX_NEWTON_STEPS {
        let posture = model.posture(&q);
        let p = model.task_position(&posture);
        let r = model.task_error(&posture, p_target, &p);
        residual = r.iter().fold(0.0, |m: f64, v| m.max(v.abs()));
        if residual <= IK_TOLERANCE {
            return Ok(q);
        }
        let j = model.task_jacobian(&posture);
        let dq = model
            .solve_task(&posture, &j, &r)
            .map_err(|source| SimError::Model {
                t,
                source: Box::new(source),
            })?;
        let biggest = dq.iter().fold(0.0, |m: f64, v| m.max(v.abs()));
        let scale = if biggest > MAX_STEP_RAD {
            MAX_STEP_RAD / biggest
        } else {
            1.0
        };
        for (qi, di) in q.iter_mut().zip(dq) {
            *qi += scale * di;
        }
    }
    Err(SimError::InverseKinematics {
        t,
        residual,
        steps: MAX_NEWTON_STEPS,
    })
}

/// The start of a run on the trajectory: q0 = IK(p_d(0)) from `guess`, q̇0 = J(q0)⁻¹ ṗ_d(0).
///
/// # Errors
/// As [`inverse_kinematics`].
pub fn start_on<A, T, const N: usize>(
    model: &A,
    trajectory: &T,
    guess: &[f64; N],
) -> Result<JointState<f64, N>>
where
    A: Manipulator<f64, N, N>,
    T: TaskTrajectory<N> + ?Sized,
{
    let r = trajectory.point(0.0);
    let q = inverse_kinematics(model, &r.p, guess, 0.0)?;
    let posture = model.posture(&q);
    let j = model.task_jacobian(&posture);
    let qd = model
        .solve_task(&posture, &j, &r.v)
        .map_err(|source| SimError::Model {
            t: 0.0,
            source: Box::new(source),
        })?;
    Ok(JointState { q, qd })
}

/// The task Jacobian along a path: its smallest |det J| and largest condition number
/// σ_max / σ_min, with their times, and each joint's range.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PathConditioning {
    /// min over the path of |det J| (units of the product of J's columns).
    pub min_abs_det: f64,
    /// When, s.
    pub t_min_det: f64,
    /// max over the path of σ_max(J) / σ_min(J).
    pub max_condition: f64,
    /// When, s.
    pub t_max_condition: f64,
    /// Smallest and largest eigenvalue of the task inertia Λ = J⁻ᵀ B J⁻¹ along the path (kg
    /// for position rows, kg m² for angle rows): kd / Λ_min is the fastest decay rate of σ
    /// under PD+MBT, and kd Ts / Λ_min must stay well below 2 for the sampled loop.
    pub task_inertia_eig: (f64, f64),
    /// (min, max) of each joint along the path, rad.
    pub joint_range: Vec<(f64, f64)>,
    /// Points checked.
    pub points: usize,
}

/// Follows p_d(t) every `step_s` over [0, duration] by inverse kinematics (each solve from the
/// previous q, starting at `q0`) and measures J there.
///
/// # Errors
/// [`SimError::InverseKinematics`] at the first unreachable point, and
/// [`SimError::Conditioning`] when the condition number exceeds `max_condition`.
pub fn condition_along<A, T, const N: usize>(
    model: &A,
    trajectory: &T,
    q0: &[f64; N],
    step_s: f64,
    duration: f64,
    max_condition: f64,
) -> Result<PathConditioning>
where
    A: Manipulator<f64, N, N>,
    T: TaskTrajectory<N> + ?Sized,
{
    let steps = (duration / step_s).round().max(0.0) as usize;
    let mut out = PathConditioning {
        min_abs_det: f64::INFINITY,
        t_min_det: 0.0,
        max_condition: 0.0,
        t_max_condition: 0.0,
        task_inertia_eig: (f64::INFINITY, 0.0),
        joint_range: q0.iter().map(|&q| (q, q)).collect(),
        points: steps + 1,
    };
    let mut q = *q0;
    for k in 0..=steps {
        let t = (k as f64 * step_s).min(duration);
        q = inverse_kinematics(model, &trajectory.point(t).p, &q, t)?;
        let posture = model.posture(&q);
        let j = model.task_jacobian(&posture);
        let m = DMatrix::from_fn(N, N, |r, c| j[r][c]);
        let b = model.mass_matrix(&posture);
        let b = DMatrix::from_fn(N, N, |r, c| b[r][c]);
        if let Some(j_inv) = m.clone().try_inverse() {
            let lambda = j_inv.transpose() * b * &j_inv;
            let eig = nalgebra::SymmetricEigen::new(0.5 * (&lambda + lambda.transpose()));
            out.task_inertia_eig.0 = out.task_inertia_eig.0.min(eig.eigenvalues.min());
            out.task_inertia_eig.1 = out.task_inertia_eig.1.max(eig.eigenvalues.max());
        }
        let det = m.determinant().abs();
        let sv = m.singular_values();
        let cond = sv.max() / sv.min();
        if det < out.min_abs_det {
            (out.min_abs_det, out.t_min_det) = (det, t);
        }
        if cond.is_nan() || cond > out.max_condition {
            (out.max_condition, out.t_max_condition) = (cond, t);
        }
        for (range, qi) in out.joint_range.iter_mut().zip(q) {
            *range = (range.0.min(qi), range.1.max(qi));
        }
    }
    if out.max_condition.is_nan() || out.max_condition > max_condition {
        return Err(SimError::Conditioning {
            t: out.t_max_condition,
            condition: out.max_condition,
            limit: max_condition,
        });
    }
    Ok(out)
}

/// ṗ = J(q) q̇ at a state (m/s, rad/s).
pub fn task_velocity<A, const N: usize>(model: &A, s: &JointState<f64, N>) -> [f64; N]
where
    A: Manipulator<f64, N, N>,
{
    mat_vec(&model.task_jacobian(&model.posture(&s.q)), &s.qd)
}
