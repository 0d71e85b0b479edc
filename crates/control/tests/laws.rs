//! Each law against a direct hand computation from the arm's own matrix functions.

use fuzzymap_arm::{Arm, ArmParams, Mat2};
use fuzzymap_control::{
    Controller, FullModel, Gains, JointState, Pd, PdMbt, PdMbtPaper, TaskReference, Vec2,
};
use fuzzymap_real::{Counted, OpCounts};
use proptest::prelude::*;

use crate::common::{arm, assert_close, state_at, ANGLE, RADIUS};

fn add(a: Vec2<f64>, b: Vec2<f64>) -> Vec2<f64> {
    [a[0] + b[0], a[1] + b[1]]
}
fn sub(a: Vec2<f64>, b: Vec2<f64>) -> Vec2<f64> {
    [a[0] - b[0], a[1] - b[1]]
}
fn scale(s: f64, a: Vec2<f64>) -> Vec2<f64> {
    [s * a[0], s * a[1]]
}

/// (p̃, p̃̇) computed from the arm's functions.
fn errors(arm: &Arm<f64>, x: &JointState<f64>, r: &TaskReference<f64>) -> (Vec2<f64>, Vec2<f64>) {
    let p = arm.forward_kinematics(x.q);
    let pd = arm.jacobian(x.q).mul_vec(x.qd);
    (sub(r.p, p), sub(r.v, pd))
}

fn hand_pd(
    arm: &Arm<f64>,
    g: Gains<f64>,
    x: &JointState<f64>,
    r: &TaskReference<f64>,
) -> Vec2<f64> {
    let (e, ed) = errors(arm, x, r);
    arm.jacobian(x.q)
        .transpose()
        .mul_vec(add(scale(g.kp, e), scale(g.kd, ed)))
}

fn hand_mbt(
    arm: &Arm<f64>,
    g: Gains<f64>,
    x: &JointState<f64>,
    r: &TaskReference<f64>,
) -> Vec2<f64> {
    let (e, ed) = errors(arm, x, r);
    let sigma = add(ed, scale(g.kp, e));
    let accel = add(r.a, scale(g.kp, ed));
    add(
        arm.jacobian(x.q).transpose().mul_vec(scale(g.kd, sigma)),
        arm.b_jinv(x.q).unwrap().mul_vec(accel),
    )
}

/// The full law in its operational-space form Jᵀ (kd σ + B̄ p̈_r + C̄ ṗ_r + F̄ ṗ_r) (Eq. 2–3).
fn hand_full(
    arm: &Arm<f64>,
    g: Gains<f64>,
    x: &JointState<f64>,
    r: &TaskReference<f64>,
) -> Vec2<f64> {
    let (e, ed) = errors(arm, x, r);
    let sigma = add(ed, scale(g.kp, e));
    let accel = add(r.a, scale(g.kp, ed));
    let v_r = add(r.v, scale(g.kp, e));
    let b_bar = arm.task_inertia(x.q).unwrap();
    let c_bar: Mat2<f64> = arm.task_coriolis(x.q, x.qd).unwrap();
    let f_bar = arm.task_friction(x.q).unwrap();
    let force = add(
        add(scale(g.kd, sigma), b_bar.mul_vec(accel)),
        (c_bar + f_bar).mul_vec(v_r),
    );
    arm.jacobian(x.q).transpose().mul_vec(force)
}

/// The full law in joint space: Jᵀ kd σ + B q̈_r + C q̇_r + F q̇_r.
fn hand_full_joint(
    arm: &Arm<f64>,
    g: Gains<f64>,
    x: &JointState<f64>,
    r: &TaskReference<f64>,
) -> Vec2<f64> {
    let (e, ed) = errors(arm, x, r);
    let sigma = add(ed, scale(g.kp, e));
    let accel = add(r.a, scale(g.kp, ed));
    let jinv = arm.jacobian_inverse(x.q).unwrap();
    let qd_r = jinv.mul_vec(add(r.v, scale(g.kp, e)));
    let qdd_r = jinv.mul_vec(sub(accel, arm.jacobian_dot(x.q, x.qd).mul_vec(qd_r)));
    let b = arm.mass_matrix(x.q);
    let cf = arm.coriolis(x.q, x.qd) + arm.friction();
    add(
        add(
            arm.jacobian(x.q).transpose().mul_vec(scale(g.kd, sigma)),
            b.mul_vec(qdd_r),
        ),
        cf.mul_vec(qd_r),
    )
}

prop_compose! {
    /// A state in the mapping domain with joint velocity up to 2 rad/s and a reference a few
    /// centimetres, 0.5 m/s and 5 m/s² away.
    fn case()(
        angle in ANGLE.0..ANGLE.1,
        radius in RADIUS.0..RADIUS.1,
        qd in prop::array::uniform2(-2.0..2.0_f64),
        dp in prop::array::uniform2(-0.03..0.03_f64),
        v in prop::array::uniform2(-0.5..0.5_f64),
        a in prop::array::uniform2(-5.0..5.0_f64),
    ) -> (JointState<f64>, TaskReference<f64>) {
        let arm = arm();
        let x = state_at(&arm, angle, radius, qd);
        let p = arm.forward_kinematics(x.q);
        (x, TaskReference { p: [p[0] + dp[0], p[1] + dp[1]], v, a })
    }
}

proptest! {
    #[test]
    fn pd_is_jt_times_pd_force((x, r) in case()) {
        let arm = arm();
        let g = Gains::pd_table2();
        let tau = Pd::new(arm, g).unwrap().torque(0.0, &x, &r).unwrap();
        assert_close(tau, hand_pd(&arm, g, &x, &r), 1e-12, "pd");
    }

    #[test]
    fn mbt_is_eq10((x, r) in case()) {
        let arm = arm();
        let g = Gains::mbt_table2();
        let tau = PdMbt::new(arm, g).unwrap().torque(0.0, &x, &r).unwrap();
        assert_close(tau, hand_mbt(&arm, g, &x, &r), 1e-12, "mbt");
    }

    #[test]
    fn mbt_careful_equals_paper_form((x, r) in case()) {
        let arm = arm();
        let g = Gains::mbt_table2();
        let a = PdMbt::new(arm, g).unwrap().torque(0.0, &x, &r).unwrap();
        let b = PdMbtPaper::new(arm, g).unwrap().torque(0.0, &x, &r).unwrap();
        assert_close(a, b, 1e-12, "careful vs paper");
    }

    #[test]
    fn full_is_slotine_li_in_both_forms((x, r) in case()) {
        let arm = arm();
        let g = Gains::mbt_table2();
        let tau = FullModel::new(arm, g).unwrap().torque(0.0, &x, &r).unwrap();
        assert_close(tau, hand_full_joint(&arm, g, &x, &r), 1e-12, "full (joint)");
        assert_close(tau, hand_full(&arm, g, &x, &r), 1e-10, "full (task)");
    }

    #[test]
    fn f32_agrees_with_f64((x, r) in case()) {
        let arm = arm();
        let arm32 = Arm::new(ArmParams::table1().cast::<f32>()).unwrap();
        let x32 = JointState { q: x.q.map(|v| v as f32), qd: x.qd.map(|v| v as f32) };
        let r32 = TaskReference {
            p: r.p.map(|v| v as f32),
            v: r.v.map(|v| v as f32),
            a: r.a.map(|v| v as f32),
        };
        let pairs: [(Vec2<f64>, Vec2<f32>); 3] = [
            (
                Pd::new(arm, Gains::pd_table2()).unwrap().torque(0.0, &x, &r).unwrap(),
                Pd::new(arm32, Gains::pd_table2()).unwrap().torque(0.0, &x32, &r32).unwrap(),
            ),
            (
                PdMbt::new(arm, Gains::mbt_table2()).unwrap().torque(0.0, &x, &r).unwrap(),
                PdMbt::new(arm32, Gains::mbt_table2()).unwrap().torque(0.0, &x32, &r32).unwrap(),
            ),
            (
                FullModel::new(arm, Gains::mbt_table2()).unwrap().torque(0.0, &x, &r).unwrap(),
                FullModel::new(arm32, Gains::mbt_table2()).unwrap().torque(0.0, &x32, &r32).unwrap(),
            ),
        ];
        // Torques reach ~1e3 N m from mm-sized position errors times kp kd = 2e4: f32's
        // 6e-8 relative rounding of q and p gives ~1e-3 relative on small differences.
        for (t64, t32) in pairs {
            let scale = 1.0 + t64[0].abs().max(t64[1].abs());
            for k in 0..2 {
                prop_assert!((f64::from(t32[k]) - t64[k]).abs() <= 2e-3 * scale,
                    "f32 {} vs f64 {}", t32[k], t64[k]);
            }
        }
    }
}

#[test]
fn counted_runs_every_law_with_the_same_numbers() {
    let arm = arm();
    let armc = Arm::new(ArmParams::table1().cast::<Counted>()).unwrap();
    let x = state_at(&arm, 0.6, 0.4, [0.3, -0.7]);
    let r = TaskReference {
        p: [0.31, 0.23],
        v: [0.1, -0.2],
        a: [1.0, 2.0],
    };
    let c = Counted;
    let xc = JointState {
        q: x.q.map(c),
        qd: x.qd.map(c),
    };
    let rc = TaskReference {
        p: r.p.map(c),
        v: r.v.map(c),
        a: r.a.map(c),
    };
    let gm = Gains::mbt_table2();
    let mut careful = PdMbt::new(armc, gm).unwrap();
    let mut paper = PdMbtPaper::new(armc, gm).unwrap();
    OpCounts::reset();
    let tc = careful.torque(c(0.0), &xc, &rc).unwrap();
    let n_careful = OpCounts::read();
    OpCounts::reset();
    let _ = paper.torque(c(0.0), &xc, &rc).unwrap();
    let n_paper = OpCounts::read();
    let count = |c: &mut dyn Controller<Counted>| {
        OpCounts::reset();
        c.torque(Counted(0.0), &xc, &rc).unwrap();
        OpCounts::read()
    };
    for (name, n) in [
        ("pd", count(&mut Pd::new(armc, Gains::pd_table2()).unwrap())),
        ("mbt", count(&mut PdMbt::new(armc, gm).unwrap())),
        ("mbt_paper", count(&mut PdMbtPaper::new(armc, gm).unwrap())),
        ("full", count(&mut FullModel::new(armc, gm).unwrap())),
    ] {
        eprintln!(
            "{name:>9}: {} add, {} mul, {} div, {} sqrt, {} transcendental, {} cmp",
            n.additions, n.multiplications, n.divisions, n.sqrts, n.transcendentals, n.comparisons
        );
    }
    let t = PdMbt::new(arm, Gains::mbt_table2())
        .unwrap()
        .torque(0.0, &x, &r)
        .unwrap();
    assert_close([tc[0].0, tc[1].0], t, 0.0, "Counted is f64");
    assert_eq!(n_careful.transcendentals, 4, "two sin_cos");
    assert!(n_paper.transcendentals > n_careful.transcendentals);
    assert!(
        n_paper.flops() > n_careful.flops(),
        "{n_paper:?} vs {n_careful:?}"
    );
}
