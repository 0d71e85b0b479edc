//! Structural properties of the model as property tests (STYLE.md §11).

use core::f64::consts::PI;

use fuzzymap_arm::{from_polar, to_polar, Arm, ArmParams, Elbow, Mat2, RotorModel};
use proptest::prelude::*;

fn arm(complete: bool) -> Arm<f64> {
    let rotor = if complete {
        RotorModel::Complete
    } else {
        RotorModel::Reflected
    };
    Arm::new(ArmParams {
        rotor,
        ..ArmParams::table1()
    })
    .unwrap()
}

fn assert_mat(a: &Mat2<f64>, b: &Mat2<f64>, tol: f64, what: &str) {
    for r in 0..2 {
        for c in 0..2 {
            assert!(
                (a.at(r, c) - b.at(r, c)).abs() <= tol,
                "{what}[{r}{c}]: {} vs {}",
                a.at(r, c),
                b.at(r, c)
            );
        }
    }
}

/// Wraps an angle difference into (−π, π].
fn wrap(a: f64) -> f64 {
    let w = (a + PI).rem_euclid(2.0 * PI) - PI;
    if w <= -PI {
        w + 2.0 * PI
    } else {
        w
    }
}

fn q_any() -> impl Strategy<Value = [f64; 2]> {
    prop::array::uniform2(-PI..PI)
}
fn qd_any() -> impl Strategy<Value = [f64; 2]> {
    prop::array::uniform2(-3.0..3.0_f64)
}

proptest! {
    #[test]
    fn mass_matrix_is_symmetric_positive_definite(q in q_any(), complete in any::<bool>(), v in prop::array::uniform2(-1.0..1.0_f64)) {
        let b = arm(complete).mass_matrix(q);
        prop_assert!((b.at(0, 1) - b.at(1, 0)).abs() <= 0.0);
        prop_assert!(b.at(0, 0) > 0.0 && b.at(1, 1) > 0.0 && b.det() > 0.0);
        prop_assert!(b.sym_min_eigenvalue() > 0.0);
        let n2 = v[0] * v[0] + v[1] * v[1];
        let quad = v[0] * b.mul_vec(v)[0] + v[1] * b.mul_vec(v)[1];
        prop_assert!(quad >= b.sym_min_eigenvalue() * n2 * (1.0 - 1e-12));
    }

    #[test]
    fn bdot_minus_two_c_is_skew_symmetric(q in q_any(), qd in qd_any(), complete in any::<bool>()) {
        let arm = arm(complete);
        // Ḃ by central finite differences along the motion (B depends on q2 only; the chain
        // rule gives Ḃ = ∂B/∂q2 q̇2, and the finite difference along q̇ checks that too).
        let h = 1e-6;
        let plus = arm.mass_matrix([q[0] + h * qd[0], q[1] + h * qd[1]]);
        let minus = arm.mass_matrix([q[0] - h * qd[0], q[1] - h * qd[1]]);
        let bdot = (plus - minus).scale(1.0 / (2.0 * h));
        let c = arm.coriolis(q, qd);
        let n = bdot - c.scale(2.0);
        let sym = n + n.transpose();
        assert_mat(&sym, &Mat2::default(), 1e-7, "N + Nᵀ");
        // And the exact statement: C + Cᵀ = Ḃ with the analytic Ḃ.
        let hs = arm.h() * q[1].sin() * qd[1];
        let bdot_exact = Mat2::new(-2.0 * hs, -hs, -hs, 0.0);
        assert_mat(&(c + c.transpose()), &bdot_exact, 1e-12, "C + Cᵀ");
        assert_mat(&bdot, &bdot_exact, 1e-7, "Ḃ");
    }

    #[test]
    fn jacobian_is_the_derivative_of_forward_kinematics(q in q_any()) {
        let arm = arm(false);
        let h = 1e-6;
        let j = arm.jacobian(q);
        for col in 0..2 {
            let mut qp = q;
            let mut qm = q;
            qp[col] += h;
            qm[col] -= h;
            let (pp, pm) = (arm.forward_kinematics(qp), arm.forward_kinematics(qm));
            for row in 0..2 {
                let fd = (pp[row] - pm[row]) / (2.0 * h);
                prop_assert!((fd - j.at(row, col)).abs() < 1e-9, "J{row}{col}: {fd} vs {}", j.at(row, col));
            }
        }
        // ṗ = J q̇.
        let v = arm.task_velocity(q, [0.3, -0.2]);
        let jv = j.mul_vec([0.3, -0.2]);
        prop_assert!((v[0] - jv[0]).abs() < 1e-15 && (v[1] - jv[1]).abs() < 1e-15);
    }

    #[test]
    fn jacobian_dot_is_the_time_derivative_of_j(q in q_any(), qd in qd_any()) {
        let arm = arm(false);
        let h = 1e-6;
        let plus = arm.jacobian([q[0] + h * qd[0], q[1] + h * qd[1]]);
        let minus = arm.jacobian([q[0] - h * qd[0], q[1] - h * qd[1]]);
        let fd = (plus - minus).scale(1.0 / (2.0 * h));
        assert_mat(&fd, &arm.jacobian_dot(q, qd), 1e-8, "J̇");
    }

    #[test]
    fn inverse_kinematics_inverts_forward_kinematics_on_each_branch(
        q1 in -PI..PI,
        q2 in 0.02..(PI - 0.02),
        negative in any::<bool>(),
    ) {
        let arm = arm(false);
        let (q2, elbow) = if negative { (-q2, Elbow::Negative) } else { (q2, Elbow::Positive) };
        let q = [q1, q2];
        let back = arm.inverse_kinematics(arm.forward_kinematics(q), elbow).unwrap();
        prop_assert!(wrap(back[0] - q1).abs() < 1e-9, "q1 {} vs {q1}", back[0]);
        prop_assert!((back[1] - q2).abs() < 1e-9, "q2 {} vs {q2}", back[1]);
        // The other branch reaches the same point with −q2.
        let other = if negative { Elbow::Positive } else { Elbow::Negative };
        let q_other = arm.inverse_kinematics(arm.forward_kinematics(q), other).unwrap();
        prop_assert!((q_other[1] + q2).abs() < 1e-9);
        let p = arm.forward_kinematics(q);
        let p_other = arm.forward_kinematics(q_other);
        prop_assert!((p[0] - p_other[0]).abs() < 1e-12 && (p[1] - p_other[1]).abs() < 1e-12);
    }

    #[test]
    fn forward_kinematics_inverts_inverse_kinematics(angle in -PI..PI, radius in 0.005..0.4995_f64) {
        let arm = arm(false);
        let p = from_polar(angle, radius);
        for elbow in [Elbow::Positive, Elbow::Negative] {
            let q = arm.inverse_kinematics(p, elbow).unwrap();
            let on_branch = match elbow {
                Elbow::Positive => q[1] >= 0.0,
                Elbow::Negative => q[1] <= 0.0,
            };
            prop_assert!(on_branch);
            let back = arm.forward_kinematics(q);
            prop_assert!((back[0] - p[0]).abs() < 1e-12 && (back[1] - p[1]).abs() < 1e-12);
        }
        let (a, r) = to_polar(p);
        prop_assert!(wrap(a - angle).abs() < 1e-12 && (r - radius).abs() < 1e-15);
    }

    #[test]
    fn operational_space_dynamics_are_the_joint_dynamics(
        q1 in -PI..PI, q2 in 0.1..3.0_f64, qd in qd_any(),
        tau in prop::array::uniform2(-50.0..50.0_f64), complete in any::<bool>(),
    ) {
        // Eq. 2–3: J⁻ᵀ τ = B̄ p̈ + C̄ ṗ + F̄ ṗ with p̈ = J q̈ + J̇ q̇ and q̈ the forward dynamics.
        let arm = arm(complete);
        let q = [q1, q2];
        let qdd = arm.forward_dynamics(q, qd, tau).unwrap();
        let pd = arm.task_velocity(q, qd);
        let jdot_qd = arm.jacobian_dot(q, qd).mul_vec(qd);
        let j_qdd = arm.jacobian(q).mul_vec(qdd);
        let pdd = [j_qdd[0] + jdot_qd[0], j_qdd[1] + jdot_qd[1]];
        let force = arm.jacobian_inverse(q).unwrap().transpose().mul_vec(tau);
        let b = arm.task_inertia(q).unwrap();
        let cf = arm.task_coriolis(q, qd).unwrap() + arm.task_friction(q).unwrap();
        let rhs = [b.mul_vec(pdd)[0] + cf.mul_vec(pd)[0], b.mul_vec(pdd)[1] + cf.mul_vec(pd)[1]];
        let scale = 1.0 + force[0].abs().max(force[1].abs());
        prop_assert!((force[0] - rhs[0]).abs() < 1e-9 * scale && (force[1] - rhs[1]).abs() < 1e-9 * scale,
            "{force:?} vs {rhs:?}");
        // B̄ is symmetric positive definite; B J⁻¹ = J B̄ ... i.e. Jᵀ B̄ = B J⁻¹.
        prop_assert!(b.sym_min_eigenvalue() > 0.0);
        prop_assert!((b.at(0, 1) - b.at(1, 0)).abs() < 1e-9 * (1.0 + b.at(0, 1).abs()));
        let lhs = arm.jacobian(q).transpose() * b;
        let bj = arm.b_jinv(q).unwrap();
        assert_mat(&lhs, &bj, 1e-9 * (1.0 + bj.at(0, 0).abs().max(bj.at(1, 1).abs())), "Jᵀ B̄");
    }

    #[test]
    fn jacobian_inverse_is_an_inverse(q1 in -PI..PI, q2 in 0.05..3.0_f64) {
        let arm = arm(false);
        let q = [q1, q2];
        let i = arm.jacobian(q) * arm.jacobian_inverse(q).unwrap();
        assert_mat(&i, &Mat2::identity(), 1e-12, "J J⁻¹");
    }
}
