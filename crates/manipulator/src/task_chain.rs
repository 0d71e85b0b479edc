//! A serial chain (`fuzzymap_chain::Chain`) with a task selection as a [`Manipulator`].

use fuzzymap_chain::{Chain, ChainPosture, JointKind};
use fuzzymap_real::Real;

use crate::error::{ManipulatorError, Result};
use crate::lu::{lu_factor, lu_solve, TaskLu};
use crate::manipulator::Manipulator;
use crate::rotation;

/// Which task coordinates of the tool frame the laws control.
///
/// | Task | M | Coordinates | Velocity coordinates | Jacobian rows |
/// |---|---|---|---|---|
/// | `Position` | 3 | x, y, z of the tool origin in the base frame, m | ẋ, ẏ, ż, m/s | vx vy vz |
/// | `Planar` | 3 | x, y, m, and φ = atan2(R₁₀, R₀₀), rad (every joint turns about the base z) | ẋ, ẏ, φ̇ | vx vy ωz |
/// | `Pose` | 6 | x, y, z, m, and the rotation vector θ = log R, rad (base axes) | ẋ, ẏ, ż, ω | all six |
///
/// The pose task's orientation error is the rotation vector of R_d Rᵀ (base axes):
/// e_o = log(R_d Rᵀ), |e_o| ≤ π rad, zero exactly when R = R_d; its velocity coordinates are
/// the angular velocity ω, so the reference's orientation rows are θ_d (the rotation vector
/// of R_d), ω_d and ω̇_d — not θ̇_d. For small errors ė_o = ω_d − ω to first order (the
/// geometric-Jacobian resolved-acceleration scheme of Siciliano et al., Robotics, §3.7.3).
/// The planar task's angle error is wrapped into (−π, π].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum TaskKind {
    /// The tool origin (x, y, z), M = 3.
    Position,
    /// (x, y, φ) of a planar arm, M = 3.
    Planar,
    /// Position and orientation (x, y, z, θx, θy, θz), M = 6.
    Pose,
}

impl TaskKind {
    /// The task dimension M.
    pub fn dimension(self) -> usize {
        match self {
            TaskKind::Position | TaskKind::Planar => 3,
            TaskKind::Pose => 6,
        }
    }

    /// The task coordinates' names (for logs: `x`, `y`, `z`, `phi`, `rx`, `ry`, `rz`).
    pub fn coordinate_names(self) -> &'static [&'static str] {
        match self {
            TaskKind::Position => &["x", "y", "z"],
            TaskKind::Planar => &["x", "y", "phi"],
            TaskKind::Pose => &["x", "y", "z", "rx", "ry", "rz"],
        }
    }

    /// The rows of the 6 × N tool Jacobian (vx vy vz ωx ωy ωz) the task keeps.
    fn rows(self) -> &'static [usize] {
        match self {
            TaskKind::Position => &[0, 1, 2],
            TaskKind::Planar => &[0, 1, 5],
            TaskKind::Pose => &[0, 1, 2, 3, 4, 5],
        }
    }

    /// The name in messages.
    pub fn name(self) -> &'static str {
        match self {
            TaskKind::Position => "position",
            TaskKind::Planar => "planar",
            TaskKind::Pose => "pose",
        }
    }
}

/// A serial chain of N joints with an M-dimensional task (see [`TaskKind`]).
///
/// J⁻¹ v (square tasks, M = N) goes through an LU factorisation with partial pivoting; a pivot
/// |u_kk| ≤ 1e-9 · max |J_ij| is singular ([`ManipulatorError::Singular`]).
#[derive(Debug, Clone, PartialEq)]
pub struct TaskChain<R, const N: usize, const M: usize> {
    chain: Chain<R, N>,
    kind: TaskKind,
    has_gravity: bool,
}

/// Relative pivot threshold of the task Jacobian's LU factorisation.
pub const PIVOT_TOLERANCE: f64 = 1e-9;

impl<R: Real, const N: usize, const M: usize> TaskChain<R, N, M> {
    /// The chain with the task `kind`.
    ///
    /// # Errors
    /// [`ManipulatorError::TaskDimension`] when M is not the task's dimension;
    /// [`ManipulatorError::NotPlanar`] for a planar task when a revolute joint's axis is not
    /// the base z axis at q = 0 (or a prismatic one not in the x-y plane).
    pub fn new(chain: Chain<R, N>, kind: TaskKind) -> Result<Self> {
        if kind.dimension() != M {
            return Err(ManipulatorError::TaskDimension {
                task: kind.name(),
                expected: kind.dimension(),
                found: M,
            });
        }
        if kind == TaskKind::Planar {
            check_planar(&chain)?;
        }
        let has_gravity = gravity_acts(&chain);
        Ok(TaskChain {
            chain,
            kind,
            has_gravity,
        })
    }

    /// The chain.
    pub fn chain(&self) -> &Chain<R, N> {
        &self.chain
    }

    /// The task.
    pub fn kind(&self) -> TaskKind {
        self.kind
    }

    fn select(&self, full: &[[R; N]; 6]) -> [[R; N]; M] {
        let rows = self.kind.rows();
        core::array::from_fn(|i| full[rows[i]])
    }
}

/// Every joint axis in base coordinates at q = 0 must be ±z (revolute) or ⟂ z (prismatic).
fn check_planar<R: Real, const N: usize>(chain: &Chain<R, N>) -> Result<()> {
    let posture = chain.posture(&[R::ZERO; N]);
    for (i, (body, link)) in posture.bodies.iter().zip(chain.links()).enumerate() {
        let r = &body.rotation;
        let a = link.axis;
        let z = (r[2][0] * a[0] + r[2][1] * a[1] + r[2][2] * a[2]).to_f64();
        let planar = match link.kind {
            JointKind::Revolute => (z.abs() - 1.0).abs() <= 1e-9,
            _ => z.abs() <= 1e-9,
        };
        if !planar {
            return Err(ManipulatorError::NotPlanar {
                joint: i,
                axis_z: z,
            });
        }
    }
    Ok(())
}

/// Whether g(q) can be non-zero: false for zero gravity, and for a chain whose revolute axes
/// are all parallel to gravity and whose prismatic axes are all perpendicular to it at q = 0
/// (a horizontal planar arm: turning about vertical axes keeps them vertical, so no joint
/// motion changes the potential energy and g(q) ≡ 0).
fn gravity_acts<R: Real, const N: usize>(chain: &Chain<R, N>) -> bool {
    let g = chain.gravity().map(|x| x.to_f64());
    let g_norm = (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt();
    if g_norm == 0.0 {
        return false;
    }
    let posture = chain.posture(&[R::ZERO; N]);
    let moves_against_gravity =
        |(body, link): (&fuzzymap_chain::Placement<R>, &fuzzymap_chain::Link<R>)| {
            let r = &body.rotation;
            let a: [f64; 3] = core::array::from_fn(|i| {
                (r[i][0] * link.axis[0] + r[i][1] * link.axis[1] + r[i][2] * link.axis[2]).to_f64()
            });
            let cos = (a[0] * g[0] + a[1] * g[1] + a[2] * g[2]) / g_norm;
            match link.kind {
                JointKind::Revolute => (cos.abs() - 1.0).abs() > 1e-9,
                _ => cos.abs() > 1e-9,
            }
        };
    posture
        .bodies
        .iter()
        .zip(chain.links())
        .any(moves_against_gravity)
}

/// φ error wrapped into (−π, π].
fn wrap_angle<R: Real>(e: R) -> R {
    let pi = R::from_f64(core::f64::consts::PI);
    let two_pi = R::from_f64(2.0 * core::f64::consts::PI);
    let mut e = e;
    while e > pi {
        e -= two_pi;
    }
    while e <= -pi {
        e += two_pi;
    }
    e
}

impl<R: Real, const N: usize, const M: usize> Manipulator<R, N, M> for TaskChain<R, N, M> {
    type Posture = ChainPosture<R, N>;
    type TaskFactor = TaskLu<R, N>;

    fn posture(&self, q: &[R; N]) -> ChainPosture<R, N> {
        self.chain.posture(q)
    }

    fn joint_positions(&self, posture: &ChainPosture<R, N>) -> [R; N] {
        posture.q
    }

    fn task_position(&self, posture: &ChainPosture<R, N>) -> [R; M] {
        let t = &posture.tool;
        let p = t.translation;
        let mut out = [R::ZERO; M];
        match self.kind {
            TaskKind::Position => out[..3].copy_from_slice(&p),
            TaskKind::Planar => {
                out[..2].copy_from_slice(&p[..2]);
                out[2] = t.rotation[1][0].atan2(t.rotation[0][0]);
            }
            TaskKind::Pose => {
                out[..3].copy_from_slice(&p);
                out[3..].copy_from_slice(&rotation::log(&t.rotation));
            }
        }
        out
    }

    /// p_d − p; the planar angle wrapped into (−π, π]; for the pose, log(R_d Rᵀ) with
    /// R_d = exp(θ_d) and R the posture's tool rotation.
    fn task_error(&self, posture: &ChainPosture<R, N>, desired: &[R; M], p: &[R; M]) -> [R; M] {
        let mut e: [R; M] = core::array::from_fn(|i| desired[i] - p[i]);
        match self.kind {
            TaskKind::Position => {}
            TaskKind::Planar => e[2] = wrap_angle(e[2]),
            TaskKind::Pose => {
                let theta_d = [desired[3], desired[4], desired[5]];
                let r_d = rotation::exp(&theta_d);
                let err = rotation::log(&rotation::mul_transpose(&r_d, &posture.tool.rotation));
                e[3..].copy_from_slice(&err);
            }
        }
        e
    }

    fn task_jacobian(&self, posture: &ChainPosture<R, N>) -> [[R; N]; M] {
        self.select(&self.chain.jacobian_at(posture))
    }

    fn task_jacobian_dot_mul(
        &self,
        posture: &ChainPosture<R, N>,
        qd: &[R; N],
        v: &[R; N],
    ) -> [R; M] {
        let full = self.chain.jacobian_dot_mul(posture, qd, v);
        let rows = self.kind.rows();
        core::array::from_fn(|i| full[rows[i]])
    }

    fn mass_matrix(&self, posture: &ChainPosture<R, N>) -> [[R; N]; N] {
        self.chain.mass_matrix_at_posture(posture)
    }

    /// B v by one RNEA pass (q̇ = 0, q̈ = v, no gravity), O(N).
    fn mass_matrix_mul(&self, posture: &ChainPosture<R, N>, v: &[R; N]) -> [R; N] {
        self.chain.mass_matrix_mul(posture, v)
    }

    fn coriolis_mul(&self, posture: &ChainPosture<R, N>, qd: &[R; N], v: &[R; N]) -> [R; N] {
        self.chain.coriolis_mul(posture, qd, v)
    }

    fn gravity(&self, posture: &ChainPosture<R, N>) -> [R; N] {
        self.chain.gravity_at(posture)
    }

    fn has_gravity(&self) -> bool {
        self.has_gravity
    }

    /// b q̇ per drive (Coulomb friction is the plant's, not the model's).
    fn viscous(&self, qd: &[R; N]) -> [R; N] {
        let links = self.chain.links();
        core::array::from_fn(|i| links[i].drive.viscous * qd[i])
    }

    fn factor_task(&self, _posture: &ChainPosture<R, N>, j: &[[R; N]; M]) -> Result<TaskLu<R, N>> {
        if M != N {
            return Err(ManipulatorError::NotSquare { joints: N, task: M });
        }
        let square: [[R; N]; N] = core::array::from_fn(|i| j[i]);
        lu_factor(&square, R::from_f64(PIVOT_TOLERANCE))
    }

    fn solve_factored(&self, factor: &TaskLu<R, N>, _j: &[[R; N]; M], v: &[R; M]) -> [R; N] {
        let rhs: [R; N] = core::array::from_fn(|i| if i < M { v[i] } else { R::ZERO });
        lu_solve(factor, &rhs)
    }

    /// The chain's forward dynamics (RNEA + CRBA + Cholesky; drives' viscous and Coulomb
    /// friction included).
    fn forward_dynamics(&self, q: &[R; N], qd: &[R; N], tau: &[R; N]) -> Result<[R; N]> {
        let finite = |v: &[R; N]| v.iter().all(|x| x.is_finite());
        if !(finite(q) && finite(qd)) {
            return Err(ManipulatorError::NonFinite {
                what: "joint state",
            });
        }
        if !finite(tau) {
            return Err(ManipulatorError::NonFinite {
                what: "joint torque",
            });
        }
        Ok(self.chain.forward_dynamics(q, qd, tau)?)
    }

    fn task_coordinate_names(&self) -> [&'static str; M] {
        let names = self.kind.coordinate_names();
        core::array::from_fn(|i| names[i])
    }
}
