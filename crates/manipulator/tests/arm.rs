//! The SCARA's `Manipulator` implementation against the arm's own matrix functions.

use approx::assert_relative_eq;
use fuzzymap_arm::{Arm, ArmError, ArmParams, Mat2};
use fuzzymap_manipulator::{mat_t_vec, mat_vec, Manipulator, ManipulatorError};
use proptest::prelude::*;

fn arm() -> Arm<f64> {
    Arm::new(ArmParams::table1()).unwrap()
}

fn close(a: &[f64], b: &[f64], tol: f64) {
    for (x, y) in a.iter().zip(b) {
        assert_relative_eq!(*x, *y, epsilon = tol, max_relative = tol);
    }
}

/// The bit patterns, for bit-identity checks.
fn bits<const N: usize>(a: [f64; N]) -> [u64; N] {
    a.map(f64::to_bits)
}

fn flat(m: &Mat2<f64>) -> [f64; 4] {
    [m.0[0][0], m.0[0][1], m.0[1][0], m.0[1][1]]
}

proptest! {
    #[test]
    fn terms_equal_the_arms_functions(
        q1 in -3.2..3.2_f64, q2 in -3.2..3.2_f64,
        w1 in -4.0..4.0_f64, w2 in -4.0..4.0_f64,
        v1 in -2.0..2.0_f64, v2 in -2.0..2.0_f64,
    ) {
        let arm = arm();
        let (q, qd, v) = ([q1, q2], [w1, w2], [v1, v2]);
        let posture = Manipulator::<f64, 2, 2>::posture(&arm, &q);
        prop_assert_eq!(bits(arm.joint_positions(&posture)), bits(q));
        // The same expressions as forward_kinematics: the same bits.
        prop_assert_eq!(bits(arm.task_position(&posture)), bits(arm.forward_kinematics(q)));
        let j = arm.task_jacobian(&posture);
        close(&flat(&Mat2(j)), &flat(&arm.jacobian(q)), 1e-15);
        close(
            &arm.task_jacobian_dot_mul(&posture, &qd, &v),
            &arm.jacobian_dot(q, qd).mul_vec(v),
            1e-13,
        );
        close(&flat(&Mat2(Manipulator::mass_matrix(&arm, &posture))), &flat(&arm.mass_matrix(q)), 1e-14);
        close(&arm.mass_matrix_mul(&posture, &v), &arm.mass_matrix(q).mul_vec(v), 1e-14);
        close(
            &arm.coriolis_mul(&posture, &qd, &v),
            &arm.coriolis(q, qd).mul_vec(v),
            1e-12,
        );
        prop_assert_eq!(bits(Manipulator::viscous(&arm, &qd)), bits(arm.friction().mul_vec(qd)));
        prop_assert_eq!(bits(arm.gravity(&posture)), [0; 2]);
        prop_assert!(!arm.has_gravity());
        let tau = [v1 * 10.0, v2 * 3.0];
        prop_assert_eq!(
            bits(Manipulator::forward_dynamics(&arm, &q, &qd, &tau).unwrap()),
            bits(Arm::forward_dynamics(&arm, q, qd, tau).unwrap())
        );
        if let Ok(jinv) = arm.jacobian_inverse(q) {
            if q2.sin().abs() > 1e-3 {
                let x = arm.solve_task(&posture, &j, &v).unwrap();
                close(&x, &jinv.mul_vec(v), 1e-9);
                close(&mat_vec(&j, &x), &v, 1e-9);
            }
        }
        close(&mat_t_vec(&j, &v), &arm.jacobian(q).transpose().mul_vec(v), 1e-14);
    }
}

#[test]
fn singular_jacobian_is_the_arms_error_with_det() {
    let arm = arm();
    let posture = Manipulator::<f64, 2, 2>::posture(&arm, &[0.4, 0.0]);
    let j = arm.task_jacobian(&posture);
    match arm.solve_task(&posture, &j, &[1.0, 0.0]) {
        Err(ManipulatorError::Arm {
            source: ArmError::Singular { q1, q2, det },
        }) => {
            assert_relative_eq!(q1, 0.4);
            assert_relative_eq!(q2, 0.0);
            assert!(det.abs() <= arm.singularity_tolerance());
        }
        other => panic!("expected a singular Jacobian, got {other:?}"),
    }
    assert_eq!(arm.task_coordinate_names(), ["x", "y"]);
    assert_eq!(Manipulator::<f64, 2, 2>::joint_name(&arm, 1), "q2");
}
