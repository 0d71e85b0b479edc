//! Issue 14: the generic laws (`nd::Pd`, `nd::PdMbt`, `nd::FullModel` over the SCARA's
//! `Manipulator` implementation) give BIT-IDENTICAL torques and the same operation counts as
//! the SCARA laws as they were before they delegated to them. `frozen` below is a verbatim copy
//! of `Pd`, `PdMbt` and `FullModel`'s `torque` from commit 88e8ad5 (with the crate-private
//! helpers inlined), the reference that cannot move with the code under test; the public
//! SCARA structs are checked against it too. States: proptest, and Eq. 19's reference samples.

use fuzzymap_arm::{Arm, ArmParams, Elbow, Mat2, Vec2};
use fuzzymap_control::{
    nd, Controller, FullModel, Gains, JointState, Pd, PdMbt, Result, TaskReference,
};
use fuzzymap_manipulator::ArmPosture;
use fuzzymap_real::{Counted, OpCounts, Real};
use proptest::prelude::*;

/// The SCARA laws of commit 88e8ad5, operation for operation.
mod frozen {
    use super::*;

    fn inverse_det<R: Real>(arm: &Arm<R>, det: R, q: Vec2<R>) -> Result<R> {
        let tol = arm.singularity_tolerance();
        if !det.is_finite() || det.abs() <= tol {
            return Err(fuzzymap_arm::ArmError::Singular {
                q1: q[0].to_f64(),
                q2: q[1].to_f64(),
                det: det.to_f64(),
            }
            .into());
        }
        Ok(R::ONE / det)
    }
    fn adj_solve<R: Real>(j: &Mat2<R>, inv_det: R, v: Vec2<R>) -> Vec2<R> {
        let m = &j.0;
        [
            (m[1][1] * v[0] - m[0][1] * v[1]) * inv_det,
            (m[0][0] * v[1] - m[1][0] * v[0]) * inv_det,
        ]
    }
    fn mul_transpose<R: Real>(j: &Mat2<R>, v: Vec2<R>) -> Vec2<R> {
        let m = &j.0;
        [
            m[0][0] * v[0] + m[1][0] * v[1],
            m[0][1] * v[0] + m[1][1] * v[1],
        ]
    }
    /// Tracking::new without the input check: posture, p, J, p̃, p̃̇.
    fn tracking<R: Real>(
        arm: &Arm<R>,
        x: &JointState<R>,
        r: &TaskReference<R>,
    ) -> (ArmPosture<R>, Mat2<R>, Vec2<R>, Vec2<R>) {
        let posture = ArmPosture::new(arm, x.q);
        let p = posture.position();
        let j = posture.jacobian();
        let pd = j.mul_vec(x.qd);
        let e = [r.p[0] - p[0], r.p[1] - p[1]];
        let ed = [r.v[0] - pd[0], r.v[1] - pd[1]];
        (posture, j, e, ed)
    }

    pub(super) fn pd<R: Real>(
        arm: &Arm<R>,
        g: Gains<R>,
        x: &JointState<R>,
        r: &TaskReference<R>,
    ) -> Vec2<R> {
        let (_, j, e, ed) = tracking(arm, x, r);
        let f = [g.kp * e[0] + g.kd * ed[0], g.kp * e[1] + g.kd * ed[1]];
        mul_transpose(&j, f)
    }

    pub(super) fn mbt<R: Real>(
        arm: &Arm<R>,
        g: Gains<R>,
        x: &JointState<R>,
        r: &TaskReference<R>,
    ) -> Result<Vec2<R>> {
        let (posture, j, e, ed) = tracking(arm, x, r);
        let (kp, kd) = (g.kp, g.kd);
        let sigma = [ed[0] + kp * e[0], ed[1] + kp * e[1]];
        let accel = [r.a[0] + kp * ed[0], r.a[1] + kp * ed[1]];
        let inv_det = inverse_det(arm, j.det(), x.q)?;
        let qdd_r = adj_solve(&j, inv_det, accel);
        let b_qdd = arm.mass_matrix_from_cos(posture.cos_q2()).mul_vec(qdd_r);
        let jt_sigma = mul_transpose(&j, sigma);
        Ok([kd * jt_sigma[0] + b_qdd[0], kd * jt_sigma[1] + b_qdd[1]])
    }

    pub(super) fn full<R: Real>(
        arm: &Arm<R>,
        g: Gains<R>,
        x: &JointState<R>,
        r: &TaskReference<R>,
    ) -> Result<Vec2<R>> {
        let (posture, j, e, ed) = tracking(arm, x, r);
        let (q, qd) = (x.q, x.qd);
        let (kp, kd) = (g.kp, g.kd);
        let sigma = [ed[0] + kp * e[0], ed[1] + kp * e[1]];
        let accel = [r.a[0] + kp * ed[0], r.a[1] + kp * ed[1]];
        let v_r = [r.v[0] + kp * e[0], r.v[1] + kp * e[1]];
        let inv_det = inverse_det(arm, j.det(), q)?;
        let qd_r = adj_solve(&j, inv_det, v_r);
        let jdot_qd_r = posture.jacobian_dot_mul(qd, qd_r);
        let qdd_r = adj_solve(
            &j,
            inv_det,
            [accel[0] - jdot_qd_r[0], accel[1] - jdot_qd_r[1]],
        );
        let b_qdd = arm.mass_matrix_from_cos(posture.cos_q2()).mul_vec(qdd_r);
        let hs = arm.h() * posture.sin_q2();
        let c_qd_r = [
            -(hs * (qd[1] * qd_r[0] + (qd[0] + qd[1]) * qd_r[1])),
            hs * qd[0] * qd_r[0],
        ];
        let a = arm.params();
        let jt_sigma = mul_transpose(&j, sigma);
        Ok([
            kd * jt_sigma[0] + b_qdd[0] + c_qd_r[0] + a.mu1 * qd_r[0],
            kd * jt_sigma[1] + b_qdd[1] + c_qd_r[1] + a.mu2 * qd_r[1],
        ])
    }
}

fn bits(v: Vec2<f64>) -> [u64; 2] {
    v.map(f64::to_bits)
}

/// Every law four ways (frozen, generic, public SCARA struct; f64) at one sample: the torques
/// must agree bit for bit, errors must be equal.
fn check_sample(arm: &Arm<f64>, x: &JointState<f64>, r: &TaskReference<f64>) {
    let (gpd, gm) = (Gains::pd_table2(), Gains::mbt_table2());
    let mut npd = nd::Pd::new(*arm, gpd).unwrap();
    let mut nmbt = nd::PdMbt::new(*arm, gm).unwrap();
    let mut nfull = nd::FullModel::new(*arm, gm).unwrap();
    let mut pd = Pd::new(*arm, gpd).unwrap();
    let mut mbt = PdMbt::new(*arm, gm).unwrap();
    let mut full = FullModel::new(*arm, gm).unwrap();
    let frozen_pd = frozen::pd(arm, gpd, x, r);
    assert_eq!(
        bits(npd.torque(0.0, x, r).unwrap()),
        bits(frozen_pd),
        "PD {x:?} {r:?}"
    );
    assert_eq!(
        bits(pd.torque(0.0, x, r).unwrap()),
        bits(frozen_pd),
        "PD struct"
    );
    let same =
        |ours: Result<Vec2<f64>>, theirs: &Result<Vec2<f64>>, what: &str| match (ours, theirs) {
            (Ok(a), Ok(b)) => assert_eq!(bits(a), bits(*b), "{what} {x:?} {r:?}"),
            (a, b) => assert_eq!(&a, b, "{what}"),
        };
    let fm = frozen::mbt(arm, gm, x, r);
    same(nmbt.torque(0.0, x, r), &fm, "PD+MBT");
    same(mbt.torque(0.0, x, r), &fm, "PD+MBT struct");
    let ff = frozen::full(arm, gm, x, r);
    same(nfull.torque(0.0, x, r), &ff, "full");
    same(full.torque(0.0, x, r), &ff, "full struct");
}

/// Operation counts (Counted) of the generic laws equal the frozen laws'.
fn check_counts(arm: &Arm<f64>, x: &JointState<f64>, r: &TaskReference<f64>) {
    let c = Counted;
    let arm_c = Arm::new(ArmParams::table1().cast::<Counted>()).unwrap();
    let _ = arm;
    let xc = JointState {
        q: x.q.map(c),
        qd: x.qd.map(c),
    };
    let rc = TaskReference {
        p: r.p.map(c),
        v: r.v.map(c),
        a: r.a.map(c),
    };
    let (gpd, gm) = (
        Gains::<Counted>::pd_table2(),
        Gains::<Counted>::mbt_table2(),
    );
    let count = |f: &mut dyn FnMut()| {
        OpCounts::reset();
        f();
        OpCounts::read()
    };
    let mut npd = nd::Pd::new(arm_c, gpd).unwrap();
    let mut nmbt = nd::PdMbt::new(arm_c, gm).unwrap();
    let mut nfull = nd::FullModel::new(arm_c, gm).unwrap();
    // The frozen laws skip the input and torque checks (comparisons, not counted ops).
    let generic = count(&mut || {
        let _ = npd.torque(c(0.0), &xc, &rc);
    });
    let reference = count(&mut || {
        let _ = frozen::pd(&arm_c, gpd, &xc, &rc);
    });
    assert_eq!(generic, reference, "PD operation counts");
    let generic = count(&mut || {
        let _ = nmbt.torque(c(0.0), &xc, &rc);
    });
    let reference = count(&mut || {
        let _ = frozen::mbt(&arm_c, gm, &xc, &rc);
    });
    assert_eq!(generic, reference, "PD+MBT operation counts");
    let generic = count(&mut || {
        let _ = nfull.torque(c(0.0), &xc, &rc);
    });
    let reference = count(&mut || {
        let _ = frozen::full(&arm_c, gm, &xc, &rc);
    });
    assert_eq!(generic, reference, "full operation counts");
}

fn table1() -> Arm<f64> {
    Arm::new(ArmParams::table1()).unwrap()
}

proptest! {
    #[test]
    fn generic_laws_are_bit_identical_on_random_states(
        q1 in -3.2..3.2_f64, q2 in -3.2..3.2_f64,
        w1 in -3.0..3.0_f64, w2 in -3.0..3.0_f64,
        px in -0.6..0.6_f64, py in -0.6..0.6_f64,
        vx in -1.0..1.0_f64, vy in -1.0..1.0_f64,
        ax in -5.0..5.0_f64, ay in -5.0..5.0_f64,
    ) {
        let arm = table1();
        let x = JointState { q: [q1, q2], qd: [w1, w2] };
        let r = TaskReference { p: [px, py], v: [vx, vy], a: [ax, ay] };
        check_sample(&arm, &x, &r);
        check_counts(&arm, &x, &r);
    }
}

/// Eq. 19 (spec/experiment.md, as printed): ρ(τ) = 0.39 + 0.08 sin(πτ) m, φ(τ) = 0.039 π τ +
/// π/18 rad, f1 = ρ (cos φ, sin φ) for t ≤ 10 s, f2 = the same with x and y swapped, τ = t − 10.
fn eq19(t: f64) -> TaskReference<f64> {
    use core::f64::consts::PI;
    let tau = if t <= 10.0 { t } else { t - 10.0 };
    let (sw, cw) = (PI * tau).sin_cos();
    let (rho, rho_d, rho_dd) = (0.39 + 0.08 * sw, 0.08 * PI * cw, -0.08 * PI * PI * sw);
    let w = 0.039 * PI;
    let (s, c) = (w * tau + PI / 18.0).sin_cos();
    let p = [rho * c, rho * s];
    let v = [rho_d * c - rho * w * s, rho_d * s + rho * w * c];
    let a = [
        rho_dd * c - 2.0 * rho_d * w * s - rho * w * w * c,
        rho_dd * s + 2.0 * rho_d * w * c - rho * w * w * s,
    ];
    let swap = |u: Vec2<f64>| if t <= 10.0 { u } else { [u[1], u[0]] };
    TaskReference {
        p: swap(p),
        v: swap(v),
        a: swap(a),
    }
}

#[test]
fn generic_laws_are_bit_identical_on_eq19_samples() {
    let arm = table1();
    for k in 0..=2000 {
        let t = k as f64 * 0.01;
        let r = eq19(t);
        // A state near the reference: IK of a slightly displaced point, J⁻¹ ṗ_d plus a bias.
        let off = 2e-3 * (k as f64 * 0.37).sin();
        let q = arm
            .inverse_kinematics([r.p[0] + off, r.p[1] - off], Elbow::Positive)
            .unwrap();
        let qd = arm.jacobian_inverse(q).unwrap().mul_vec(r.v);
        let x = JointState {
            q,
            qd: [qd[0] + off, qd[1] - 0.5 * off],
        };
        check_sample(&arm, &x, &r);
        if k % 50 == 0 {
            check_counts(&arm, &x, &r);
        }
    }
}

#[test]
fn a_singular_jacobian_is_the_same_error() {
    let arm = table1();
    let x = JointState {
        q: [0.3, 0.0],
        qd: [0.1, 0.2],
    };
    let r = TaskReference {
        p: [0.5, 0.1],
        v: [0.0; 2],
        a: [0.0; 2],
    };
    check_sample(&arm, &x, &r);
    let mut mbt = nd::PdMbt::new(arm, Gains::mbt_table2()).unwrap();
    assert!(matches!(
        mbt.torque(0.0, &x, &r),
        Err(fuzzymap_control::ControlError::Arm { .. })
    ));
}
