//! `TaskChain` against Pinocchio 4.1 (tool placement, J and J̇ q̇ rows of each task, to 1e-12
//! relative on the 200 states of each arm) and by properties (J = ∂k/∂q for the position and
//! planar coordinates, J⁻¹ v, the pose error, the refusals).

use fuzzymap_manipulator::{mat_vec, Manipulator, ManipulatorError, TaskChain, TaskKind};

use crate::common::{rel_error, vector, Case, PANDA, PLANAR3, SO100, SO100_ARM3, UR5, UR5_ARM3};

const TOLERANCE: f64 = 1e-12;

/// Task rows of the 6 × N Jacobian (vx vy vz ωx ωy ωz).
fn rows(kind: TaskKind) -> &'static [usize] {
    match kind {
        TaskKind::Position => &[0, 1, 2],
        TaskKind::Planar => &[0, 1, 5],
        _ => &[0, 1, 2, 3, 4, 5],
    }
}

/// Worst relative deviation of (p, J, J̇ q̇) over the case's states.
fn against_pinocchio<const N: usize, const M: usize>(case: &Case, kind: TaskKind) -> [f64; 3] {
    let arm = TaskChain::<f64, N, M>::new(case.chain::<f64, N>().chain, kind).unwrap();
    let mut worst = [0.0_f64; 3];
    for row in &case.rows() {
        let q: [f64; N] = vector(row, "q");
        let qd: [f64; N] = vector(row, "v");
        let posture = arm.posture(&q);
        let p = arm.task_position(&posture);
        let mut p_ref = vec![row["px"], row["py"], row["pz"]];
        match kind {
            TaskKind::Planar => p_ref[2] = row["R10"].atan2(row["R00"]),
            TaskKind::Pose => {
                // exp(θ) must give Pinocchio's rotation: compare rotations, not angles.
                let r = exp(&[p[3], p[4], p[5]]);
                let r_ref: Vec<f64> = (0..9)
                    .map(|k| row[&format!("R{}{}", k / 3, k % 3)])
                    .collect();
                worst[0] = worst[0].max(rel_error(&r.concat(), &r_ref));
            }
            _ => {}
        }
        worst[0] = worst[0].max(rel_error(&p[..3], &p_ref));
        let j = arm.task_jacobian(&posture);
        let j_ref: Vec<f64> = rows(kind)
            .iter()
            .flat_map(|r| (0..N).map(move |k| (r, k)))
            .map(|(r, k)| row[&format!("J{r}{k}")])
            .collect();
        worst[1] = worst[1].max(rel_error(&j.concat(), &j_ref));
        let drift = arm.task_jacobian_dot_mul(&posture, &qd, &qd);
        let d_ref: Vec<f64> = rows(kind).iter().map(|r| row[&format!("Jdv{r}")]).collect();
        worst[2] = worst[2].max(rel_error(&drift, &d_ref));
    }
    for (what, w) in ["p", "J", "Jdot qd"].iter().zip(worst) {
        assert!(
            w <= TOLERANCE,
            "{} {kind:?}: {what} deviates by {w:e}",
            case.name
        );
    }
    worst
}

/// Rodrigues' formula (test copy, f64).
fn exp(theta: &[f64; 3]) -> [[f64; 3]; 3] {
    let t = (theta[0].powi(2) + theta[1].powi(2) + theta[2].powi(2)).sqrt();
    let k = [
        [0.0, -theta[2], theta[1]],
        [theta[2], 0.0, -theta[0]],
        [-theta[1], theta[0], 0.0],
    ];
    let (a, b) = if t > 1e-8 {
        (t.sin() / t, (1.0 - t.cos()) / (t * t))
    } else {
        (1.0, 0.5)
    };
    core::array::from_fn(|i| {
        core::array::from_fn(|j| {
            let k2: f64 = (0..3).map(|m| k[i][m] * k[m][j]).sum();
            f64::from(u8::from(i == j)) + a * k[i][j] + b * k2
        })
    })
}

#[test]
fn task_rows_equal_pinocchio() {
    against_pinocchio::<3, 3>(&PLANAR3, TaskKind::Planar);
    against_pinocchio::<3, 3>(&PLANAR3, TaskKind::Position);
    against_pinocchio::<3, 3>(&UR5_ARM3, TaskKind::Position);
    against_pinocchio::<3, 3>(&SO100_ARM3, TaskKind::Position);
    against_pinocchio::<6, 6>(&UR5, TaskKind::Pose);
    against_pinocchio::<6, 6>(&SO100, TaskKind::Pose);
    against_pinocchio::<7, 3>(&PANDA, TaskKind::Position);
}

/// J equals ∂k/∂q by central differences for the coordinate tasks.
fn jacobian_is_derivative<const N: usize>(case: &Case, kind: TaskKind) {
    let arm = TaskChain::<f64, N, 3>::new(case.chain::<f64, N>().chain, kind).unwrap();
    let h = 1e-6;
    for row in case.rows().iter().take(40) {
        let q: [f64; N] = vector(row, "q");
        let j = arm.task_jacobian(&arm.posture(&q));
        for k in 0..N {
            let (mut qp, mut qm) = (q, q);
            qp[k] += h;
            qm[k] -= h;
            let (pp, pm) = (
                arm.task_position(&arm.posture(&qp)),
                arm.task_position(&arm.posture(&qm)),
            );
            let pose = arm.posture(&q);
            let dp = arm.task_error(&pose, &pp, &pm);
            let fd: Vec<f64> = dp.iter().map(|d| d / (2.0 * h)).collect();
            let col: Vec<f64> = (0..3).map(|r| j[r][k]).collect();
            assert!(rel_error(&col, &fd) < 1e-8, "{} column {k}", case.name);
        }
    }
}

#[test]
fn coordinate_jacobians_are_derivatives() {
    jacobian_is_derivative::<3>(&PLANAR3, TaskKind::Planar);
    jacobian_is_derivative::<3>(&UR5_ARM3, TaskKind::Position);
    jacobian_is_derivative::<3>(&SO100_ARM3, TaskKind::Position);
}

#[test]
fn solve_task_inverts_the_jacobian() {
    let arm = TaskChain::<f64, 6, 6>::new(UR5.chain::<f64, 6>().chain, TaskKind::Pose).unwrap();
    let mut solved = 0;
    for row in UR5.rows().iter().take(50) {
        let q: [f64; 6] = vector(row, "q");
        let v: [f64; 6] = vector(row, "a");
        let posture = arm.posture(&q);
        let j = arm.task_jacobian(&posture);
        if let Ok(x) = arm.solve_task(&posture, &j, &v) {
            assert!(rel_error(&mat_vec(&j, &x), &v) < 1e-9);
            solved += 1;
        }
    }
    assert!(solved > 40, "{solved} of 50 random UR5 states regular");
}

#[test]
fn pose_error_is_the_rotation_between_desired_and_actual() {
    let arm = TaskChain::<f64, 6, 6>::new(UR5.chain::<f64, 6>().chain, TaskKind::Pose).unwrap();
    let row = &UR5.rows()[3];
    let q: [f64; 6] = vector(row, "q");
    let posture = arm.posture(&q);
    let p = arm.task_position(&posture);
    assert!(arm
        .task_error(&posture, &p, &p)
        .iter()
        .all(|e| e.abs() < 1e-12));
    // Desired = a rotation by 0.2 rad about base z on top of the actual one.
    let r = exp(&[p[3], p[4], p[5]]);
    let rz = exp(&[0.0, 0.0, 0.2]);
    let r_d: [[f64; 3]; 3] = core::array::from_fn(|i| {
        core::array::from_fn(|j| (0..3).map(|m| rz[i][m] * r[m][j]).sum())
    });
    // θ_d = log(R_d) by the test's own log; the error must be the 0.2 rad turn about z.
    let theta_d = log(&r_d);
    let desired = [p[0] + 0.01, p[1], p[2], theta_d[0], theta_d[1], theta_d[2]];
    let e = arm.task_error(&posture, &desired, &p);
    let expected = [0.01, 0.0, 0.0, 0.0, 0.0, 0.2];
    assert!(rel_error(&e, &expected) < 1e-12, "{e:?}");
}

/// The rotation vector of a rotation away from θ = π (test copy).
fn log(r: &[[f64; 3]; 3]) -> [f64; 3] {
    let w = [
        (r[2][1] - r[1][2]) / 2.0,
        (r[0][2] - r[2][0]) / 2.0,
        (r[1][0] - r[0][1]) / 2.0,
    ];
    let s = (w[0].powi(2) + w[1].powi(2) + w[2].powi(2)).sqrt();
    let theta = s.atan2((r[0][0] + r[1][1] + r[2][2] - 1.0) / 2.0);
    w.map(|x| x * theta / s)
}

#[test]
fn refusals_name_the_problem() {
    let panda =
        TaskChain::<f64, 7, 3>::new(PANDA.chain::<f64, 7>().chain, TaskKind::Position).unwrap();
    let posture = panda.posture(&[0.1; 7]);
    let j = panda.task_jacobian(&posture);
    let err = panda.solve_task(&posture, &j, &[0.0; 3]).unwrap_err();
    assert_eq!(err, ManipulatorError::NotSquare { joints: 7, task: 3 });
    assert!(err.to_string().contains("no null-space term"));
    assert!(matches!(
        TaskChain::<f64, 3, 6>::new(UR5_ARM3.chain::<f64, 3>().chain, TaskKind::Position),
        Err(ManipulatorError::TaskDimension {
            expected: 3,
            found: 6,
            ..
        })
    ));
    let planar = TaskChain::<f64, 3, 3>::new(UR5_ARM3.chain::<f64, 3>().chain, TaskKind::Planar);
    assert!(
        matches!(planar, Err(ManipulatorError::NotPlanar { joint: 1, .. })),
        "{planar:?}"
    );
    // A planar arm cannot move its tool along z: the position task's J has a zero row.
    let flat =
        TaskChain::<f64, 3, 3>::new(PLANAR3.chain::<f64, 3>().chain, TaskKind::Position).unwrap();
    let posture = flat.posture(&[0.3, 0.5, -0.4]);
    let j = flat.task_jacobian(&posture);
    let singular = flat.solve_task(&posture, &j, &[0.1, 0.0, 0.0]);
    assert!(
        matches!(
            singular,
            Err(ManipulatorError::Singular {
                dim: 3,
                column: 2,
                ..
            })
        ),
        "{singular:?}"
    );
    let ur5 =
        TaskChain::<f64, 3, 3>::new(UR5_ARM3.chain::<f64, 3>().chain, TaskKind::Position).unwrap();
    assert_eq!(ur5.task_coordinate_names(), ["x", "y", "z"]);
}
