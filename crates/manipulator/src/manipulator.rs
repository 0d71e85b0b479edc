//! The manipulator trait: what the n-joint laws need from a model of the arm.

use fuzzymap_real::Real;

use crate::error::Result;
use crate::linalg::mat_vec;

/// Default joint labels for logs and messages, `q1` … `q12` (joint order base to tool).
pub const JOINT_LABELS: [&str; 12] = [
    "q1", "q2", "q3", "q4", "q5", "q6", "q7", "q8", "q9", "q10", "q11", "q12",
];

/// A manipulator with `N` joints and an `M`-dimensional task (paper Eq. 1 for n joints:
/// B(q) q̈ + C(q, q̇) q̇ + g(q) + F q̇ = τ, and the task map p = k(q), ṗ = J(q) q̇).
///
/// One [`posture`](Manipulator::posture) evaluates what q gives (sines and cosines, joint
/// placements) once per control step; every other term is computed from it, so a law pays for
/// the transcendental functions once. Everything is allocation-free and works for any
/// [`Real`] (f32, f64, the operation-counting `Counted`).
///
/// Units: q in rad (m for prismatic joints), q̇ in rad/s, τ in N·m (N); the task coordinates
/// in m (positions) and rad (angles).
///
/// Conventions (Pinocchio's): C(q, q̇) is the Coriolis matrix of the Christoffel symbols of the
/// first kind, so that Ḃ − 2C is skew-symmetric and C(q, q̇) q̇ is the RNEA's Coriolis and
/// centrifugal torque.
///
/// # Example
/// ```
/// use fuzzymap_arm::{Arm, ArmParams};
/// use fuzzymap_manipulator::{mat_vec, Manipulator};
/// let arm = Arm::new(ArmParams::table1())?;
/// let posture = Manipulator::<f64, 2, 2>::posture(&arm, &[0.3, 1.2]);
/// let j = arm.task_jacobian(&posture);
/// let p_dot = mat_vec(&j, &[0.1, -0.2]); // ṗ = J q̇, m/s
/// assert!((p_dot[0] - arm.task_velocity([0.3, 1.2], [0.1, -0.2])[0]).abs() < 1e-15);
/// # Ok::<(), fuzzymap_arm::ArmError>(())
/// ```
pub trait Manipulator<R: Real, const N: usize, const M: usize> {
    /// What one evaluation of q gives (sines and cosines, placements); cheap to copy.
    type Posture: Copy;
    /// A factorisation of the square task Jacobian that [`solve_factored`] applies (1/det J
    /// for the SCARA, an LU factorisation for a chain); computed once per step, applied to
    /// several vectors.
    ///
    /// [`solve_factored`]: Manipulator::solve_factored
    type TaskFactor: Copy;

    /// The posture at joint positions q.
    fn posture(&self, q: &[R; N]) -> Self::Posture;

    /// The joint positions the posture was evaluated at.
    fn joint_positions(&self, posture: &Self::Posture) -> [R; N];

    /// The task coordinates p = k(q) (m, rad).
    fn task_position(&self, posture: &Self::Posture) -> [R; M];

    /// The task error p̃ = p_d − p at this posture (m, rad). Provided: the difference,
    /// element by element; a task with angles overrides it (wrapped angles, a rotation error).
    fn task_error(&self, posture: &Self::Posture, desired: &[R; M], p: &[R; M]) -> [R; M] {
        let _ = posture;
        core::array::from_fn(|i| desired[i] - p[i])
    }

    /// The task Jacobian J(q) = ∂k/∂q, M × N (row-major), so that ṗ = J q̇.
    fn task_jacobian(&self, posture: &Self::Posture) -> [[R; N]; M];

    /// J̇(q, q̇) v for any joint vector v (m/s² or rad/s² per unit of v·q̇).
    fn task_jacobian_dot_mul(&self, posture: &Self::Posture, qd: &[R; N], v: &[R; N]) -> [R; M];

    /// The joint-space inertia matrix B(q), kg·m², symmetric positive definite.
    fn mass_matrix(&self, posture: &Self::Posture) -> [[R; N]; N];

    /// B(q) v (N·m for v in rad/s²). Provided: B from [`mass_matrix`](Manipulator::mass_matrix)
    /// times v, summed in index order.
    fn mass_matrix_mul(&self, posture: &Self::Posture, v: &[R; N]) -> [R; N] {
        mat_vec(&self.mass_matrix(posture), v)
    }

    /// C(q, q̇) v (N·m), Pinocchio's Coriolis matrix: Ḃ − 2C skew-symmetric, C q̇ the RNEA's
    /// Coriolis and centrifugal torques.
    fn coriolis_mul(&self, posture: &Self::Posture, qd: &[R; N], v: &[R; N]) -> [R; N];

    /// The gravity torques g(q), N·m (zero for an arm in the horizontal plane).
    fn gravity(&self, posture: &Self::Posture) -> [R; N];

    /// Whether gravity acts on the joints (false: g(q) ≡ 0 and laws skip it).
    fn has_gravity(&self) -> bool;

    /// The viscous joint friction F q̇, N·m.
    fn viscous(&self, qd: &[R; N]) -> [R; N];

    /// Factors the square task Jacobian J (from [`task_jacobian`] at the same posture).
    ///
    /// # Errors
    /// [`crate::ManipulatorError::Singular`] (or the SCARA's `ArmError::Singular` carrying
    /// det J) when J is singular or nearly so; for M ≠ N a singular error as well.
    ///
    /// [`task_jacobian`]: Manipulator::task_jacobian
    fn factor_task(&self, posture: &Self::Posture, j: &[[R; N]; M]) -> Result<Self::TaskFactor>;

    /// J⁻¹ v with the factorisation of J (N-vector; rad/s for v in m/s).
    fn solve_factored(&self, factor: &Self::TaskFactor, j: &[[R; N]; M], v: &[R; M]) -> [R; N];

    /// J⁻¹ v: [`factor_task`](Manipulator::factor_task) then
    /// [`solve_factored`](Manipulator::solve_factored).
    ///
    /// # Errors
    /// As [`factor_task`](Manipulator::factor_task).
    fn solve_task(&self, posture: &Self::Posture, j: &[[R; N]; M], v: &[R; M]) -> Result<[R; N]> {
        let factor = self.factor_task(posture, j)?;
        Ok(self.solve_factored(&factor, j, v))
    }

    /// Forward dynamics q̈ = B⁻¹ (τ − C q̇ − g − F q̇), rad/s².
    ///
    /// # Errors
    /// Non-finite state or torque; an inertia matrix that is not positive definite.
    fn forward_dynamics(&self, q: &[R; N], qd: &[R; N], tau: &[R; N]) -> Result<[R; N]>;

    /// The task coordinates' names for logs and messages (`x`, `y`, `z`, `phi`, …).
    fn task_coordinate_names(&self) -> [&'static str; M];

    /// Joint `index`'s name (0-based); provided: `q1` … from [`JOINT_LABELS`], `q?` beyond.
    fn joint_name(&self, index: usize) -> &str {
        JOINT_LABELS.get(index).copied().unwrap_or("q?")
    }
}
