//! The n-joint laws on URDF chains (planar3 with the (x, y, φ) task, the UR5 and SO-100 with
//! the wrist locked and the position task, the 6-joint UR5 with the pose task), by properties:
//! on target and at rest PD+MBT gives B J⁻¹ p̈_d (+ g with the exact gravity term) and PD gives
//! 0 (+ g); the complete law with the exact model (g exact) started with zero error keeps it
//! zero along a moving reference (closed loop: the chain's forward dynamics, RK4 with the law
//! evaluated at every stage).

use std::path::PathBuf;

use fuzzymap_chain::{ChainSpec, UrdfChain};
use fuzzymap_control::{nd, Controller, Gains, JointState, TaskReference};
use fuzzymap_manipulator::{mat_vec, Manipulator, TaskChain, TaskKind};

/// A chain of the chain crate's reference data (crates/chain/tests/data, with provenance).
fn chain<const N: usize, const M: usize>(
    urdf: &str,
    tool: &str,
    locked: &[&str],
    kind: TaskKind,
) -> TaskChain<f64, N, M> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../chain/tests/data")
        .join(urdf);
    let spec = locked
        .iter()
        .fold(ChainSpec::new(tool), |s, j| s.lock(j, 0.0));
    let chain = UrdfChain::from_file(&path, &spec).unwrap().chain;
    TaskChain::new(chain, kind).unwrap()
}

fn planar3() -> TaskChain<f64, 3, 3> {
    chain("planar3.urdf", "tool", &[], TaskKind::Planar)
}
fn ur5_position() -> TaskChain<f64, 3, 3> {
    let wrist = ["wrist_1_joint", "wrist_2_joint", "wrist_3_joint"];
    chain("ur5_robot.urdf", "tool0", &wrist, TaskKind::Position)
}
fn so100_position() -> TaskChain<f64, 3, 3> {
    let wrist = ["wrist_flex", "wrist_roll", "gripper"];
    chain("so100.urdf", "jaw", &wrist, TaskKind::Position)
}
fn ur5_pose() -> TaskChain<f64, 6, 6> {
    chain("ur5_robot.urdf", "tool0", &[], TaskKind::Pose)
}

fn close(a: &[f64], b: &[f64], tol: f64, what: &str) {
    let scale = b.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
    for (x, y) in a.iter().zip(b) {
        assert!((x - y).abs() <= tol * scale, "{what}: {a:?} vs {b:?}");
    }
}

/// On target (p_d = k(q)), at rest, with p̈_d = `accel`: PD+MBT = B J⁻¹ p̈_d (+ g), PD = 0 (+ g).
///
/// To 1e-11 relative: on target the pose task's orientation error log(R Rᵀ) is rounding
/// (~1e-16 rad), which kd kp Jᵀ (2·10⁴) turns into ~1e-12 N·m.
const TOL: f64 = 1e-11;

fn on_target_at_rest<const N: usize>(arm: TaskChain<f64, N, N>, q: [f64; N], accel: [f64; N]) {
    let posture = arm.posture(&q);
    let reference = TaskReference {
        p: arm.task_position(&posture),
        v: [0.0; N],
        a: accel,
    };
    let state = JointState { q, qd: [0.0; N] };
    let j = arm.task_jacobian(&posture);
    let qdd = arm.solve_task(&posture, &j, &accel).unwrap();
    let b_qdd = mat_vec(&Manipulator::mass_matrix(&arm, &posture), &qdd);
    let g = arm.gravity(&posture);
    assert_eq!(
        arm.has_gravity(),
        g.iter().any(|x| x.abs() > 1e-9),
        "has_gravity"
    );
    let gains = Gains::mbt_table2();
    let mut mbt = nd::PdMbt::new(arm.clone(), gains).unwrap();
    close(
        &mbt.torque(0.0, &state, &reference).unwrap(),
        &b_qdd,
        TOL,
        "PD+MBT",
    );
    let mut mbt_g = nd::PdMbt::with_exact_gravity(arm.clone(), gains).unwrap();
    let expected: [f64; N] = core::array::from_fn(|i| b_qdd[i] + g[i]);
    close(
        &mbt_g.torque(0.0, &state, &reference).unwrap(),
        &expected,
        TOL,
        "PD+MBT + g",
    );
    let mut pd = nd::Pd::with_exact_gravity(arm, Gains::pd_table2()).unwrap();
    close(
        &pd.torque(0.0, &state, &reference).unwrap(),
        &g,
        TOL,
        "PD + g",
    );
}

#[test]
fn on_target_and_at_rest_the_laws_give_the_model_torques() {
    on_target_at_rest(planar3(), [0.3, 0.9, -0.6], [0.4, -0.2, 1.5]);
    on_target_at_rest(ur5_position(), [0.4, -1.1, 1.3], [0.5, -0.3, 0.8]);
    on_target_at_rest(so100_position(), [0.2, 1.0, -0.7], [0.1, 0.2, -0.3]);
    on_target_at_rest(
        ur5_pose(),
        [0.4, -1.1, 1.3, -0.8, 1.2, 0.3],
        [0.2, -0.1, 0.3, 0.5, -0.4, 0.2],
    );
}

/// q_d(t) = q0 + A sin(ω t + i) per joint i (A = 0.2 rad, ω = 2 rad/s), q̇_d, q̈_d.
fn joint_reference<const N: usize>(q0: &[f64; N], t: f64) -> ([f64; N], [f64; N], [f64; N]) {
    let (amp, w) = (0.2, 2.0);
    let phase = |i: usize| w * t + i as f64;
    (
        core::array::from_fn(|i| q0[i] + amp * phase(i).sin()),
        core::array::from_fn(|i| amp * w * phase(i).cos()),
        core::array::from_fn(|i| -amp * w * w * phase(i).sin()),
    )
}

/// A reference made from a joint trajectory q_d(t) = q0 + A sin(ω t): p_d = k(q_d),
/// ṗ_d = J q̇_d, p̈_d = J q̈_d + J̇ q̇_d (for the pose, the orientation rows are ω and ω̇).
fn reference<const N: usize>(
    arm: &TaskChain<f64, N, N>,
    q0: &[f64; N],
    t: f64,
) -> TaskReference<f64, N> {
    let (q, qd, qdd) = joint_reference(q0, t);
    let posture = arm.posture(&q);
    let j = arm.task_jacobian(&posture);
    let jdot_qd = arm.task_jacobian_dot_mul(&posture, &qd, &qd);
    let j_qdd = mat_vec(&j, &qdd);
    TaskReference {
        p: arm.task_position(&posture),
        v: mat_vec(&j, &qd),
        a: core::array::from_fn(|i| j_qdd[i] + jdot_qd[i]),
    }
}

/// Runs the complete law (exact g) for 0.5 s from zero error; returns the largest task error
/// (seen: ≤ 9.1e-14 m for planar3, 1.8e-14 for the UR5 pose; without the C q̇_r term planar3
/// drifts to 3e-5 m).
///
/// The law is evaluated at every RK4 stage (continuous-time control), step 50 µs: the σ loop
/// B̄ σ̇ = −kd σ is stiff where the task inertia is small (planar3's φ, the UR5's wrist:
/// kd / B̄ up to ~2·10⁴ 1/s), and RK4 needs h·λ < 2.8.
fn full_law_keeps_zero_error<const N: usize>(arm: TaskChain<f64, N, N>, q0: [f64; N]) -> f64 {
    let mut law = nd::FullModel::with_exact_gravity(arm.clone(), Gains::mbt_table2()).unwrap();
    // Zero initial error: on the reference with its velocity.
    let (q, qd, _) = joint_reference(&q0, 0.0);
    let mut x = JointState { q, qd };
    let mut dynamics = |t: f64, s: &JointState<f64, N>| -> ([f64; N], [f64; N]) {
        let tau = law.torque(t, s, &reference(&arm, &q0, t)).unwrap();
        (s.qd, arm.forward_dynamics(&s.q, &s.qd, &tau).unwrap())
    };
    let h = 5e-5;
    let mut worst = 0.0_f64;
    for k in 0..10_000 {
        let t = k as f64 * h;
        let stage = |s: &JointState<f64, N>, d: &([f64; N], [f64; N]), c: f64| JointState {
            q: core::array::from_fn(|i| s.q[i] + c * d.0[i]),
            qd: core::array::from_fn(|i| s.qd[i] + c * d.1[i]),
        };
        let k1 = dynamics(t, &x);
        let k2 = dynamics(t + h / 2.0, &stage(&x, &k1, h / 2.0));
        let k3 = dynamics(t + h / 2.0, &stage(&x, &k2, h / 2.0));
        let k4 = dynamics(t + h, &stage(&x, &k3, h));
        for i in 0..N {
            x.q[i] += h / 6.0 * (k1.0[i] + 2.0 * k2.0[i] + 2.0 * k3.0[i] + k4.0[i]);
            x.qd[i] += h / 6.0 * (k1.1[i] + 2.0 * k2.1[i] + 2.0 * k3.1[i] + k4.1[i]);
        }
        let r = reference(&arm, &q0, t + h);
        let posture = arm.posture(&x.q);
        let e = arm.task_error(&posture, &r.p, &arm.task_position(&posture));
        worst = worst.max(e.iter().fold(0.0_f64, |m, v| m.max(v.abs())));
    }
    worst
}

#[test]
fn the_complete_law_with_the_exact_model_keeps_zero_error() {
    let cases = [
        (
            "planar3",
            full_law_keeps_zero_error(planar3(), [0.3, 0.9, -0.6]),
        ),
        (
            "ur5 position",
            full_law_keeps_zero_error(ur5_position(), [0.4, -1.1, 1.3]),
        ),
        (
            "so100 position",
            full_law_keeps_zero_error(so100_position(), [0.2, 1.0, -0.7]),
        ),
    ];
    for (name, worst) in cases {
        assert!(worst < 1e-12, "{name}: largest task error {worst:e} m");
    }
    let pose = full_law_keeps_zero_error(ur5_pose(), [0.4, -1.1, 1.3, -0.8, 1.2, 0.3]);
    assert!(pose < 1e-12, "ur5 pose: largest task error {pose:e}");
}

/// A "map" that returns the model's exact g(q) (from q): PD+MBT with it, with
/// `ExactGravity` and with the run-time `GravityCompensation::Exact` give the same bits.
#[derive(Clone)]
struct ExactMap(TaskChain<f64, 3, 3>);

impl nd::GravityMap<f64, 3> for ExactMap {
    fn gravity_torque(
        &mut self,
        q: &[f64; 3],
        _p_task: &[f64; 3],
    ) -> fuzzymap_control::Result<[f64; 3]> {
        Ok(self.0.gravity(&self.0.posture(q)))
    }
}

#[test]
fn the_gravity_term_chosen_by_type_or_at_run_time_is_the_same() {
    let arm = ur5_position();
    let (state, r) = (
        JointState {
            q: [0.4, -1.1, 1.3],
            qd: [0.1, -0.2, 0.3],
        },
        TaskReference {
            p: [0.3, 0.2, 0.4],
            v: [0.1, 0.0, -0.1],
            a: [0.0, 0.5, 0.0],
        },
    );
    let gains = Gains::mbt_table2();
    let bits = |t: [f64; 3]| t.map(f64::to_bits);
    let exact = nd::PdMbt::with_exact_gravity(arm.clone(), gains)
        .unwrap()
        .torque(0.0, &state, &r)
        .unwrap();
    let run_time = nd::PdMbt::with_gravity(
        arm.clone(),
        gains,
        nd::GravityCompensation::<nd::NoGravityMap>::Exact,
    )
    .unwrap()
    .torque(0.0, &state, &r)
    .unwrap();
    let mapped =
        nd::PdMbt::with_gravity(arm.clone(), gains, nd::MappedGravity(ExactMap(arm.clone())))
            .unwrap()
            .torque(0.0, &state, &r)
            .unwrap();
    let none = nd::PdMbt::new(arm.clone(), gains)
        .unwrap()
        .torque(0.0, &state, &r)
        .unwrap();
    assert_eq!(bits(run_time), bits(exact));
    assert_eq!(bits(mapped), bits(exact));
    let g = arm.gravity(&arm.posture(&state.q));
    close(
        &exact,
        &core::array::from_fn::<f64, 3, _>(|i| none[i] + g[i]),
        1e-15,
        "τ + g",
    );
    assert!(
        g.iter().any(|x| x.abs() > 1.0),
        "the UR5 carries its arm: {g:?}"
    );
}
