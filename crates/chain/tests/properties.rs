//! Properties that hold for any chain, checked on the reference arms with proptest: B
//! symmetric positive definite, RNEA ∘ FD = id, the Lagrangian identity of C q̇ (hence the
//! energy balance q̇ᵀ(Ḃ − 2C)q̇ = 0), g = ∂U/∂q, J and J̇ q̇ by finite differences, locking
//! a joint = fixing it in the full model, rotor inertia on B's diagonal, the scalar types.

use fuzzymap_chain::{cholesky, Chain, JointDrive};
use fuzzymap_real::{Counted, OpCounts, Real};
use proptest::prelude::*;

use crate::common::{PANDA, SO100_ARM3, UR5, UR5_ARM3};

fn arr<const N: usize>(v: &[f64]) -> [f64; N] {
    core::array::from_fn(|i| v[i])
}

fn axpy<const N: usize>(q: &[f64; N], h: f64, d: &[f64; N]) -> [f64; N] {
    core::array::from_fn(|i| q[i] + h * d[i])
}

fn max_abs(v: impl IntoIterator<Item = f64>) -> f64 {
    v.into_iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// Central difference step, rad.
const H: f64 = 1e-6;

/// The Lagrangian identity C(q, q̇) q̇ = Ḃ q̇ − ½ ∂(q̇ᵀ B q̇)/∂q, by central differences.
fn lagrange_residual<const N: usize>(chain: &Chain<f64, N>, q: &[f64; N], qd: &[f64; N]) -> f64 {
    let c = chain.coriolis(q, qd);
    let (bp, bm) = (
        chain.mass_matrix(&axpy(q, H, qd)),
        chain.mass_matrix(&axpy(q, -H, qd)),
    );
    let mut rhs = [0.0; N];
    for i in 0..N {
        let bdot_qd: f64 = (0..N)
            .map(|j| (bp[i][j] - bm[i][j]) / (2.0 * H) * qd[j])
            .sum();
        let mut e = [0.0; N];
        e[i] = 1.0;
        let tp = chain.kinetic_energy(&axpy(q, H, &e), qd);
        let tm = chain.kinetic_energy(&axpy(q, -H, &e), qd);
        rhs[i] = bdot_qd - (tp - tm) / (2.0 * H);
    }
    max_abs((0..N).map(|i| c[i] - rhs[i])) / (1.0 + max_abs(c))
}

fn check_all<const N: usize>(chain: &Chain<f64, N>, q: [f64; N], qd: [f64; N], tau: [f64; N]) {
    // B symmetric positive definite.
    let b = chain.mass_matrix(&q);
    for (i, row) in b.iter().enumerate() {
        for (j, bij) in row.iter().enumerate() {
            assert_eq!(bij.to_bits(), b[j][i].to_bits());
        }
    }
    assert!(cholesky(&b).is_ok(), "B(q) positive definite at {q:?}");
    // RNEA(q, q̇, FD(q, q̇, τ)) = τ.
    let qdd = chain
        .forward_dynamics(&q, &qd, &tau)
        .expect("B positive definite");
    let back = chain.inverse_dynamics(&q, &qd, &qdd);
    assert!(max_abs((0..N).map(|i| back[i] - tau[i])) <= 1e-9 * (1.0 + max_abs(tau)));
    // C q̇ from the Lagrangian; q̇ᵀ(Ḃ − 2C)q̇ = 0 follows (and is checked on its own).
    assert!(lagrange_residual(chain, &q, &qd) < 1e-6);
    let c = chain.coriolis(&q, &qd);
    let (bp, bm) = (
        chain.mass_matrix(&axpy(&q, H, &qd)),
        chain.mass_matrix(&axpy(&q, -H, &qd)),
    );
    let mut power = 0.0;
    for i in 0..N {
        for j in 0..N {
            power += qd[i] * (bp[i][j] - bm[i][j]) / (2.0 * H) * qd[j];
        }
        power -= 2.0 * qd[i] * c[i];
    }
    assert!(
        power.abs() < 1e-6 * (1.0 + max_abs(c) * max_abs(qd)),
        "q̇ᵀ(Ḃ − 2C)q̇ = {power}"
    );
    // g = ∂U/∂q and C q̇ + g = nle.
    let g = chain.gravity_torque(&q);
    let nle = chain.nonlinear_effects(&q, &qd);
    for i in 0..N {
        let mut e = [0.0; N];
        e[i] = 1.0;
        let du = (chain.potential_energy(&axpy(&q, H, &e))
            - chain.potential_energy(&axpy(&q, -H, &e)))
            / (2.0 * H);
        assert!(
            (du - g[i]).abs() < 1e-6 * (1.0 + max_abs(g)),
            "g{i} = {} vs ∂U = {du}",
            g[i]
        );
        assert!((nle[i] - c[i] - g[i]).abs() < 1e-12 * (1.0 + max_abs(nle)));
    }
    check_kinematics(chain, &q, &qd);
}

/// J q̇ = d/dt (p, θ) and J̇ q̇ = d/dt(J) q̇, by central differences along q̇.
fn check_kinematics<const N: usize>(chain: &Chain<f64, N>, q: &[f64; N], qd: &[f64; N]) {
    let (qp, qm) = (axpy(q, H, qd), axpy(q, -H, qd));
    let (tp, tm) = (chain.forward_kinematics(&qp), chain.forward_kinematics(&qm));
    let jac = chain.jacobian(q);
    let jv: [f64; 6] = core::array::from_fn(|k| (0..N).map(|i| jac[k][i] * qd[i]).sum());
    let r = chain.forward_kinematics(q).rotation;
    // Ṙ Rᵀ = [ω]×.
    let rdot = |a: usize, b: usize| (tp.rotation[a][b] - tm.rotation[a][b]) / (2.0 * H);
    let w = |a: usize, b: usize| (0..3).map(|k| rdot(a, k) * r[b][k]).sum::<f64>();
    let fd = [
        (tp.translation[0] - tm.translation[0]) / (2.0 * H),
        (tp.translation[1] - tm.translation[1]) / (2.0 * H),
        (tp.translation[2] - tm.translation[2]) / (2.0 * H),
        w(2, 1),
        w(0, 2),
        w(1, 0),
    ];
    assert!(
        max_abs((0..6).map(|k| jv[k] - fd[k])) < 1e-6 * (1.0 + max_abs(jv)),
        "J q̇"
    );
    let (jp, jm) = (chain.jacobian(&qp), chain.jacobian(&qm));
    let jdv = chain.jacobian_dot_qd(q, qd);
    let fd: [f64; 6] = core::array::from_fn(|k| {
        (0..N)
            .map(|i| (jp[k][i] - jm[k][i]) / (2.0 * H) * qd[i])
            .sum()
    });
    assert!(
        max_abs((0..6).map(|k| jdv[k] - fd[k])) < 1e-6 * (1.0 + max_abs(jdv)),
        "J̇ q̇"
    );
}

fn state(n: usize) -> impl Strategy<Value = (Vec<f64>, Vec<f64>, Vec<f64>)> {
    let v = |r: f64| prop::collection::vec(-r..r, n);
    (v(3.2), v(2.0), v(50.0))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn ur5_properties((q, qd, tau) in state(6)) {
        check_all::<6>(&UR5.chain().chain, arr(&q), arr(&qd), arr(&tau));
    }

    #[test]
    fn panda_properties((q, qd, tau) in state(7)) {
        check_all::<7>(&PANDA.chain().chain, arr(&q), arr(&qd), arr(&tau));
    }

    #[test]
    fn so100_arm3_with_drives_properties((q, qd, tau) in state(3)) {
        let mut chain = SO100_ARM3.chain::<f64, 3>().chain;
        let b0 = chain.mass_matrix(&arr(&q));
        let drive = JointDrive { rotor_inertia: 2e-5, gear_ratio: 50.0, viscous: 0.0, coulomb: 0.0 };
        chain.set_drive(1, drive).expect("valid drive");
        let b = chain.mass_matrix(&arr(&q));
        prop_assert!((b[1][1] - b0[1][1] - 2500.0 * 2e-5).abs() < 1e-14);
        prop_assert_eq!(b[0][1].to_bits(), b0[0][1].to_bits());
        check_all::<3>(&chain, arr(&q), arr(&qd), arr(&tau));
    }

    /// Friction enters the forward dynamics: RNEA(q, q̇, FD(τ)) + F(q̇) = τ.
    #[test]
    fn friction_in_forward_dynamics((q, qd, tau) in state(3)) {
        let mut chain = UR5_ARM3.chain::<f64, 3>().chain;
        for i in 0..3 {
            let drive = JointDrive { rotor_inertia: 1e-4, gear_ratio: 100.0, viscous: 2.0, coulomb: 1.5 };
            chain.set_drive(i, drive).expect("valid drive");
        }
        let (q, qd, tau) = (arr::<3>(&q), arr::<3>(&qd), arr::<3>(&tau));
        let qdd = chain.forward_dynamics(&q, &qd, &tau).expect("positive definite");
        let back = chain.inverse_dynamics(&q, &qd, &qdd);
        let f = chain.friction(&qd);
        for i in 0..3 {
            prop_assert!((back[i] + f[i] - tau[i]).abs() < 1e-9 * (1.0 + tau[i].abs()));
            prop_assert!((f[i] - 2.0 * qd[i] - 1.5 * qd[i].signum()).abs() < 1e-12);
        }
    }

    /// UR5 with the wrist locked at w = the full UR5 at (q, w) with the wrist at rest.
    #[test]
    fn locking_equals_fixing((q, qd, qdd) in state(3), w in prop::collection::vec(-3.0..3.0f64, 3)) {
        let spec = ["wrist_1_joint", "wrist_2_joint", "wrist_3_joint"]
            .iter()
            .zip(&w)
            .fold(UR5.spec(), |s, (j, &a)| s.lock(j, a));
        let path = crate::common::data(UR5.urdf);
        let arm3 = fuzzymap_chain::UrdfChain::<f64, 3>::from_file(&path, &spec).expect("reads").chain;
        let full = UR5.chain::<f64, 6>().chain;
        let q6 = [q[0], q[1], q[2], w[0], w[1], w[2]];
        let qd6 = [qd[0], qd[1], qd[2], 0.0, 0.0, 0.0];
        let qdd6 = [qdd[0], qdd[1], qdd[2], 0.0, 0.0, 0.0];
        let (t3, t6) = (arm3.inverse_dynamics(&arr(&q), &arr(&qd), &arr(&qdd)), full.inverse_dynamics(&q6, &qd6, &qdd6));
        let (b3, b6) = (arm3.mass_matrix(&arr(&q)), full.mass_matrix(&q6));
        let (p3, p6) = (arm3.forward_kinematics(&arr(&q)), full.forward_kinematics(&q6));
        for i in 0..3 {
            prop_assert!((t3[i] - t6[i]).abs() < 1e-11 * (1.0 + t6[i].abs()));
            for j in 0..3 {
                prop_assert!((b3[i][j] - b6[i][j]).abs() < 1e-12);
                prop_assert!((p3.rotation[i][j] - p6.rotation[i][j]).abs() < 1e-12);
            }
            prop_assert!((p3.translation[i] - p6.translation[i]).abs() < 1e-12);
        }
    }
}

/// The same code in f32 (close to f64) and in Counted (the f64 bits, and counted operations).
#[test]
fn scalar_types_agree() {
    let c64 = UR5.chain::<f64, 6>().chain;
    let c32 = UR5.chain::<f32, 6>().chain;
    let cc = UR5.chain::<Counted, 6>().chain;
    let q = [0.3, -1.1, 0.7, 0.2, -0.5, 1.3];
    let qd = [0.5, -0.4, 0.3, 1.0, -0.8, 0.6];
    let qdd = [1.0, 2.0, -1.5, 0.5, -2.5, 3.0];
    let t64 = c64.inverse_dynamics(&q, &qd, &qdd);
    let t32 = c32.inverse_dynamics(
        &q.map(|x| x as f32),
        &qd.map(|x| x as f32),
        &qdd.map(|x| x as f32),
    );
    let cnt = |a: [f64; 6]| a.map(Counted::from_f64);
    OpCounts::reset();
    let tc = cc.inverse_dynamics(&cnt(q), &cnt(qd), &cnt(qdd));
    let ops = OpCounts::read();
    for i in 0..6 {
        assert!(
            (t32[i] as f64 - t64[i]).abs() < 1e-4 * (1.0 + t64[i].abs()),
            "f32 τ{i}"
        );
        assert_eq!(tc[i].to_f64().to_bits(), t64[i].to_bits(), "Counted τ{i}");
    }
    // Six joints: six sin_cos pairs and a few hundred flops, all counted.
    assert_eq!(ops.transcendentals, 12);
    assert!(ops.flops() > 500, "{ops:?}");
}
