//! The arms and states the n-joint load measurements share (included by `examples/nd_load.rs`
//! and `benches/nd_laws.rs`): planar3 (x, y, φ), the UR5 with the wrist locked (position), the
//! 6-joint UR5 (pose), URDFs from crates/chain/tests/data (Pinocchio's conformance set).

use std::path::PathBuf;

use fuzzymap_chain::{ChainSpec, UrdfChain};
use fuzzymap_control::{JointState, TaskReference};
use fuzzymap_manipulator::{mat_vec, Manipulator, TaskChain, TaskKind};
use fuzzymap_real::Real;

/// The chain `urdf` to `tool` with `locked` joints at 0, in scalar R, with task `kind`.
pub(crate) fn task_chain<R: Real, const N: usize, const M: usize>(
    urdf: &str,
    tool: &str,
    locked: &[&str],
    kind: TaskKind,
) -> TaskChain<R, N, M> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../chain/tests/data")
        .join(urdf);
    let spec = locked
        .iter()
        .fold(ChainSpec::new(tool), |s, j| s.lock(j, 0.0));
    let chain = UrdfChain::<R, N>::from_file(&path, &spec)
        .expect("reference URDF reads")
        .chain;
    TaskChain::new(chain, kind).expect("task fits the chain")
}

/// planar3 with the (x, y, φ) task.
pub(crate) fn planar3<R: Real>() -> TaskChain<R, 3, 3> {
    task_chain("planar3.urdf", "tool", &[], TaskKind::Planar)
}

/// The UR5 with wrist_1/2/3 locked at 0 and the tool0 position task.
pub(crate) fn ur5_position<R: Real>() -> TaskChain<R, 3, 3> {
    let wrist = ["wrist_1_joint", "wrist_2_joint", "wrist_3_joint"];
    task_chain("ur5_robot.urdf", "tool0", &wrist, TaskKind::Position)
}

/// The 6-joint UR5 with the tool0 pose task.
pub(crate) fn ur5_pose<R: Real>() -> TaskChain<R, 6, 6> {
    task_chain("ur5_robot.urdf", "tool0", &[], TaskKind::Pose)
}

/// `n` states near a joint-space sine q_d(t) = q0 + 0.2 sin(2t + i) rad (t over 0–10 s), each
/// with the reference from q_d (p_d = k(q_d), ṗ_d = J q̇_d, p̈_d = J q̈_d + J̇ q̇_d) and the
/// measured state offset by up to 5 mrad and 0.05 rad/s.
pub(crate) fn samples<const N: usize>(
    arm: &TaskChain<f64, N, N>,
    q0: [f64; N],
    n: usize,
) -> Vec<(JointState<f64, N>, TaskReference<f64, N>)> {
    (0..n)
        .map(|k| {
            let t = 10.0 * k as f64 / n as f64;
            let phase = |i: usize| 2.0 * t + i as f64;
            let q: [f64; N] = core::array::from_fn(|i| q0[i] + 0.2 * phase(i).sin());
            let qd: [f64; N] = core::array::from_fn(|i| 0.4 * phase(i).cos());
            let qdd: [f64; N] = core::array::from_fn(|i| -0.8 * phase(i).sin());
            let posture = arm.posture(&q);
            let j = arm.task_jacobian(&posture);
            let (j_qdd, drift) = (
                mat_vec(&j, &qdd),
                arm.task_jacobian_dot_mul(&posture, &qd, &qd),
            );
            let reference = TaskReference {
                p: arm.task_position(&posture),
                v: mat_vec(&j, &qd),
                a: core::array::from_fn(|i| j_qdd[i] + drift[i]),
            };
            let state = JointState {
                q: core::array::from_fn(|i| q[i] + 5e-3 * (7.0 * t + i as f64).sin()),
                qd: core::array::from_fn(|i| qd[i] + 5e-2 * (3.0 * t + i as f64).cos()),
            };
            (state, reference)
        })
        .collect()
}

/// A sample in another scalar type.
pub(crate) fn cast<R: Real, const N: usize>(
    s: &(JointState<f64, N>, TaskReference<f64, N>),
) -> (JointState<R, N>, TaskReference<R, N>) {
    let c = |v: &[f64; N]| v.map(R::from_f64);
    (
        JointState {
            q: c(&s.0.q),
            qd: c(&s.0.qd),
        },
        TaskReference {
            p: c(&s.1.p),
            v: c(&s.1.v),
            a: c(&s.1.a),
        },
    )
}

/// Starting postures away from singularities, rad.
pub(crate) const PLANAR3_Q0: [f64; 3] = [0.3, 0.9, -0.6];
/// The UR5 (wrist locked): shoulder lifted, elbow bent.
pub(crate) const UR5_ARM3_Q0: [f64; 3] = [0.4, -1.1, 1.3];
/// The 6-joint UR5: a bent wrist.
pub(crate) const UR5_Q0: [f64; 6] = [0.4, -1.1, 1.3, -0.8, 1.2, 0.3];
