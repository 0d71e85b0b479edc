//! Energy balance of the plant integrated with classic RK4 (h = 1e-4 s): kinetic energy is
//! conserved without friction and torque; with them, dE/dt = −q̇ᵀ F q̇ + q̇ᵀ τ.

use fuzzymap_arm::{Arm, ArmParams, RotorModel};
use proptest::prelude::*;

type State = [f64; 5]; // q1, q2, q̇1, q̇2, W = ∫ (q̇ᵀ τ − q̇ᵀ F q̇) dt

fn deriv(arm: &Arm<f64>, s: &State, tau: [f64; 2]) -> State {
    let (q, qd) = ([s[0], s[1]], [s[2], s[3]]);
    let qdd = arm.forward_dynamics(q, qd, tau).unwrap();
    let p = arm.params();
    let power = qd[0] * tau[0] + qd[1] * tau[1] - p.mu1 * qd[0] * qd[0] - p.mu2 * qd[1] * qd[1];
    [qd[0], qd[1], qdd[0], qdd[1], power]
}

fn rk4(arm: &Arm<f64>, s0: State, tau: [f64; 2], h: f64, steps: usize) -> State {
    let mut s = s0;
    let axpy =
        |a: &State, k: &State, c: f64| core::array::from_fn::<f64, 5, _>(|i| a[i] + c * k[i]);
    for _ in 0..steps {
        let k1 = deriv(arm, &s, tau);
        let k2 = deriv(arm, &axpy(&s, &k1, h / 2.0), tau);
        let k3 = deriv(arm, &axpy(&s, &k2, h / 2.0), tau);
        let k4 = deriv(arm, &axpy(&s, &k3, h), tau);
        for i in 0..5 {
            s[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
    s
}

fn energy(arm: &Arm<f64>, s: &State) -> f64 {
    arm.kinetic_energy([s[0], s[1]], [s[2], s[3]])
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn unforced_frictionless_arm_conserves_kinetic_energy(
        q in prop::array::uniform2(-3.0..3.0_f64),
        qd in prop::array::uniform2(-3.0..3.0_f64),
        complete in any::<bool>(),
    ) {
        let arm = Arm::new(ArmParams {
            mu1: 0.0,
            mu2: 0.0,
            rotor: if complete { RotorModel::Complete } else { RotorModel::Reflected },
            ..ArmParams::table1()
        })
        .unwrap();
        let s0 = [q[0], q[1], qd[0], qd[1], 0.0];
        let s1 = rk4(&arm, s0, [0.0; 2], 1e-4, 10_000); // 1 s
        let (e0, e1) = (energy(&arm, &s0), energy(&arm, &s1));
        prop_assert!((e1 - e0).abs() <= 1e-10 * (1e-3 + e0), "E {e0} → {e1}");
    }

    #[test]
    fn with_friction_and_torque_energy_changes_by_the_work_done(
        q in prop::array::uniform2(-3.0..3.0_f64),
        qd in prop::array::uniform2(-3.0..3.0_f64),
        tau in prop::array::uniform2(-20.0..20.0_f64),
    ) {
        let arm = Arm::new(ArmParams::table1()).unwrap();
        let s0 = [q[0], q[1], qd[0], qd[1], 0.0];
        let s1 = rk4(&arm, s0, tau, 1e-4, 5_000); // 0.5 s
        let (e0, e1) = (energy(&arm, &s0), energy(&arm, &s1));
        let work = s1[4];
        prop_assert!((e1 - e0 - work).abs() <= 1e-9 * (1.0 + e0 + work.abs()),
            "ΔE {} vs work {work}", e1 - e0);
    }

    #[test]
    fn instantaneous_power_balance(
        q in prop::array::uniform2(-3.0..3.0_f64),
        qd in prop::array::uniform2(-3.0..3.0_f64),
        tau in prop::array::uniform2(-20.0..20.0_f64),
    ) {
        // dE/dt = q̇ᵀ B q̈ + ½ q̇ᵀ Ḃ q̇ (Ḃ = ∂B/∂q2 q̇2) = q̇ᵀ τ − q̇ᵀ F q̇.
        let arm = Arm::new(ArmParams::table1()).unwrap();
        let qdd = arm.forward_dynamics(q, qd, tau).unwrap();
        let bqdd = arm.mass_matrix(q).mul_vec(qdd);
        let hs = arm.h() * q[1].sin() * qd[1];
        let bdot_qd = [-2.0 * hs * qd[0] - hs * qd[1], -hs * qd[0]];
        let de = qd[0] * bqdd[0] + qd[1] * bqdd[1] + 0.5 * (qd[0] * bdot_qd[0] + qd[1] * bdot_qd[1]);
        let p = arm.params();
        let power = qd[0] * tau[0] + qd[1] * tau[1] - p.mu1 * qd[0] * qd[0] - p.mu2 * qd[1] * qd[1];
        prop_assert!((de - power).abs() < 1e-10 * (1.0 + power.abs()), "{de} vs {power}");
    }
}
