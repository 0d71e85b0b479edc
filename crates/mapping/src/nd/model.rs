//! The exact terms an n-joint map set is trained on and checked against: the task position
//! p(q), Jᵀ(q), B(q) J(q)⁻¹ (paper Eq. 10) and g(q), from a `fuzzymap_chain::Chain`.

use fuzzymap_chain::{Chain, JointKind};
use fuzzymap_manipulator::{Manipulator, TaskChain, TaskKind};
use nalgebra::{DMatrix, DVector};

use crate::error::{MappingError, Result};

/// The task coordinates of a chain (issue 14's task selections with a square Jacobian).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum NdTask {
    /// (x, y, z) of the tool origin in the base frame, m; J = rows vx, vy, vz of the tool
    /// Jacobian (LOCAL_WORLD_ALIGNED).
    Position,
    /// (x, y, φ) of a planar arm: the tool origin's x, y (m) and φ = atan2(R₁₀, R₀₀) (rad);
    /// J = rows vx, vy, ωz.
    Planar,
    /// (x, y, z, rx, ry, rz): position and rotation vector of the tool (a `TaskChain`'s pose
    /// task, whose velocity coordinates of the orientation are ω); J = the 6 × N tool Jacobian.
    Pose,
}

impl TryFrom<TaskKind> for NdTask {
    type Error = MappingError;

    /// The mapping task of a `TaskChain`'s task (`Position`, `Planar`).
    ///
    /// # Errors
    /// [`MappingError::Config`] for a task kind this crate does not know.
    fn try_from(kind: TaskKind) -> Result<Self> {
        match kind {
            TaskKind::Position => Ok(NdTask::Position),
            TaskKind::Planar => Ok(NdTask::Planar),
            TaskKind::Pose => Ok(NdTask::Pose),
            other => Err(MappingError::Config {
                key: "task".into(),
                value: other.name().to_string(),
                expected: "position, planar or pose",
            }),
        }
    }
}

impl NdTask {
    /// The task coordinates' names, in order (`x y z`, `x y phi` or `x y z rx ry rz`).
    pub fn coordinate_names(self) -> &'static [&'static str] {
        match self {
            NdTask::Position => &["x", "y", "z"],
            NdTask::Planar => &["x", "y", "phi"],
            NdTask::Pose => &["x", "y", "z", "rx", "ry", "rz"],
        }
    }

    /// The task dimension M (3 or 6).
    pub fn dimension(self) -> usize {
        self.coordinate_names().len()
    }

    /// The `TaskChain` task of the same coordinates.
    pub fn kind(self) -> TaskKind {
        match self {
            NdTask::Position => TaskKind::Position,
            NdTask::Planar => TaskKind::Planar,
            NdTask::Pose => TaskKind::Pose,
        }
    }
}

/// The exact terms at one joint state.
///
/// | Field | Unit | Meaning |
/// |---|---|---|
/// | `q` | rad | the joint state |
/// | `p` | task units | task position p(q) |
/// | `jt` | m (rad for φ columns) | Jᵀ(q), N × M |
/// | `bjinv` | kg m (per task unit) | B(q) J(q)⁻¹, N × M (Eq. 10) |
/// | `g` | N m | g(q), N |
#[derive(Debug, Clone, PartialEq)]
pub struct NdExact {
    /// Joint state, rad.
    pub q: Vec<f64>,
    /// Task position.
    pub p: Vec<f64>,
    /// Jᵀ(q).
    pub jt: DMatrix<f64>,
    /// B(q) J(q)⁻¹.
    pub bjinv: DMatrix<f64>,
    /// g(q).
    pub g: DVector<f64>,
}

/// The axis and origin of the chain's first joint in the base frame (what the structured maps
/// rotate about).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BaseAxis {
    /// Unit axis, base coordinates.
    pub axis: [f64; 3],
    /// A point on the axis (the joint frame's origin), m.
    pub origin: [f64; 3],
}

/// What the n-joint mapping needs of an arm model: the joint count, the task and the exact
/// terms at a joint state (a runtime-sized view of a `Chain<f64, N>`, so the training code is
/// compiled once for every N).
pub trait NdModel: Sync {
    /// Number of moving joints N.
    fn joints(&self) -> usize;
    /// The task.
    fn task(&self) -> NdTask;
    /// True when gravity acts (g(q) not identically zero).
    fn has_gravity(&self) -> bool;
    /// The first joint's axis, if it is revolute.
    fn base_axis(&self) -> Option<BaseAxis>;
    /// The exact terms at `q` (N values, rad).
    ///
    /// # Errors
    /// [`MappingError::Config`] for a wrong length, [`MappingError::SingularAtState`] where J
    /// is singular.
    fn exact(&self, q: &[f64]) -> Result<NdExact>;
}

/// A chain with a task: the [`NdModel`] of a URDF arm with N = 3 task coordinates. Its terms
/// come from a `fuzzymap_manipulator::TaskChain` (the laws' own kinematics and dynamics: one
/// source of p, Jᵀ, B J⁻¹ and g for the maps, the controllers and the simulator).
#[derive(Debug, Clone)]
pub struct ChainModel<const N: usize> {
    /// The chain (f64).
    pub chain: Chain<f64, N>,
    /// The task.
    pub task: NdTask,
    model: TaskChain<f64, N, 3>,
}

impl<const N: usize> ChainModel<N> {
    /// The model of `chain` with `task`.
    ///
    /// # Errors
    /// [`MappingError::Config`] for the pose task (use a `TaskChain<f64, 6, 6>`) or unless
    /// N = 3 (B J⁻¹ needs a square Jacobian; no null-space term is implemented);
    /// [`MappingError::Structure`] when the `TaskChain` refuses the task (a planar task on
    /// axes that are not all ±z).
    pub fn new(chain: Chain<f64, N>, task: NdTask) -> Result<Self> {
        if N != 3 || task == NdTask::Pose {
            return Err(MappingError::Config {
                key: "task".into(),
                value: format!("{N} joints for the {task:?} task"),
                expected: "as many joints as task coordinates (3): B J⁻¹ needs a square task \
                           Jacobian; no null-space term is implemented",
            });
        }
        let model =
            TaskChain::new(chain.clone(), task.kind()).map_err(|e| MappingError::Structure {
                reason: format!("the {task:?} task on this chain: {e}"),
            })?;
        Ok(Self { chain, task, model })
    }
}

impl<const N: usize> NdModel for ChainModel<N> {
    fn joints(&self) -> usize {
        N
    }

    fn task(&self) -> NdTask {
        self.task
    }

    fn has_gravity(&self) -> bool {
        NdModel::has_gravity(&self.model)
    }

    fn base_axis(&self) -> Option<BaseAxis> {
        first_axis(&self.chain)
    }

    fn exact(&self, q: &[f64]) -> Result<NdExact> {
        self.model.exact(q)
    }
}

/// The first joint's axis and origin of `chain` in the base frame, if it is revolute.
fn first_axis<const N: usize>(chain: &Chain<f64, N>) -> Option<BaseAxis> {
    let first = chain.links().first()?;
    (first.kind == JointKind::Revolute).then(|| {
        let r = &first.joint_placement.rotation;
        let a = first.axis;
        let axis = core::array::from_fn(|i| r[i][0] * a[0] + r[i][1] * a[1] + r[i][2] * a[2]);
        BaseAxis {
            axis,
            origin: first.joint_placement.translation,
        }
    })
}

/// B J⁻¹ and the checks shared by both models.
fn bjinv(q: &[f64], j: DMatrix<f64>, b: DMatrix<f64>) -> Result<DMatrix<f64>> {
    let singular = || MappingError::SingularAtState {
        matrix: "J",
        q: q.to_vec(),
    };
    if !j.is_square() {
        return Err(singular());
    }
    let jinv = j.try_inverse().ok_or_else(singular)?;
    if !jinv.iter().all(|v| v.is_finite()) {
        return Err(singular());
    }
    Ok(b * jinv)
}

/// The experiments' arm model: a `TaskChain` with a square task (position or planar with
/// N = M = 3, the pose with N = M = 6), its terms through the `Manipulator` trait (the laws'
/// own kinematics).
impl<const N: usize, const M: usize> NdModel for TaskChain<f64, N, M> {
    fn joints(&self) -> usize {
        N
    }

    fn task(&self) -> NdTask {
        NdTask::try_from(self.kind()).unwrap_or(NdTask::Position)
    }

    fn has_gravity(&self) -> bool {
        Manipulator::has_gravity(self)
    }

    fn base_axis(&self) -> Option<BaseAxis> {
        first_axis(self.chain())
    }

    fn exact(&self, q: &[f64]) -> Result<NdExact> {
        let q: [f64; N] = q.try_into().map_err(|_| MappingError::Config {
            key: "q".into(),
            value: format!("{} values", q.len()),
            expected: "one value per moving joint",
        })?;
        let posture = self.posture(&q);
        let j = self.task_jacobian(&posture);
        let b = self.mass_matrix(&posture);
        let g = Manipulator::gravity(self, &posture);
        let jm = DMatrix::from_fn(M, N, |r, c| j[r][c]);
        Ok(NdExact {
            q: q.to_vec(),
            p: self.task_position(&posture).to_vec(),
            jt: jm.transpose(),
            bjinv: bjinv(&q, jm, DMatrix::from_fn(N, N, |r, c| b[r][c]))?,
            g: DVector::from_column_slice(&g),
        })
    }
}
