//! The complete rotor model (spec/experiment.md): j2 on B11 and kr·j2 on B12 = B21, nothing on
//! B22, off by default.

use fuzzymap_arm::{Arm, ArmParams, RotorModel};

#[test]
fn complete_rotor_adds_j2_to_b11_and_kr_j2_to_b12() {
    let p = ArmParams::table1();
    assert_eq!(p.rotor, RotorModel::Reflected, "off by default");
    assert_eq!(RotorModel::default(), RotorModel::Reflected);
    let reflected = Arm::new(p).unwrap();
    let complete = Arm::new(ArmParams {
        rotor: RotorModel::Complete,
        ..p
    })
    .unwrap();
    for q2 in [-2.5, -0.3, 0.0, 0.7, 1.352261, 3.0] {
        let a = reflected.mass_matrix([0.4, q2]);
        let b = complete.mass_matrix([0.4, q2]);
        assert!((b.at(0, 0) - a.at(0, 0) - p.j2).abs() < 1e-15);
        assert!((b.at(0, 1) - a.at(0, 1) - p.kr * p.j2).abs() < 1e-15);
        assert!((b.at(1, 0) - a.at(1, 0) - p.kr * p.j2).abs() < 1e-15);
        assert!((b.at(1, 1) - a.at(1, 1)).abs() < 1e-15);
    }
    // kr j2 = 0.005 kg m² is 0.6 % of a2 = 0.841142 kg m².
    let rel = p.kr * p.j2 / 0.841142;
    assert!((rel - 0.0059443).abs() < 1e-6, "{rel}");
}

#[test]
fn complete_rotor_keeps_b_positive_definite_and_dynamics_consistent() {
    let arm = Arm::new(ArmParams {
        rotor: RotorModel::Complete,
        ..ArmParams::table1()
    })
    .unwrap();
    for k in 0..50 {
        let q = [0.1 * f64::from(k), -3.0 + 0.12 * f64::from(k)];
        let qd = [0.5, -1.0];
        let tau = [3.0, -2.0];
        let b = arm.mass_matrix(q);
        assert!(b.at(0, 0) > 0.0 && b.det() > 0.0);
        let qdd = arm.forward_dynamics(q, qd, tau).unwrap();
        // B q̈ + C q̇ + F q̇ = τ.
        let lhs = b.mul_vec(qdd);
        let cqd = (arm.coriolis(q, qd) + arm.friction()).mul_vec(qd);
        for i in 0..2 {
            assert!((lhs[i] + cqd[i] - tau[i]).abs() < 1e-12);
        }
    }
}
