//! Closed-loop sanity: each law on the exact plant (RK4, 1 kHz zero-order hold) tracks a
//! circle in the first quadrant, in the order the paper's analysis predicts.

use fuzzymap_arm::{Arm, Elbow};
use fuzzymap_control::{
    Controller, FullModel, Gains, JointState, Pd, PdFmtStructured, PdMbt, TaskReference,
};

use crate::common::{arm, linspace, vertex_structured};

/// Circle of radius 5 cm around (0.3, 0.2) m, one turn in 2 s.
fn circle(t: f64) -> TaskReference<f64> {
    let w = core::f64::consts::PI;
    let rho = 0.05;
    let (s, c) = (w * t).sin_cos();
    TaskReference {
        p: [0.3 + rho * c, 0.2 + rho * s],
        v: [-rho * w * s, rho * w * c],
        a: [-rho * w * w * c, -rho * w * w * s],
    }
}

/// Max tracking error ‖p_d − p‖, m, over 2 s, starting on the path with its velocity.
fn max_error(arm: &Arm<f64>, ctrl: &mut dyn Controller<f64>) -> f64 {
    let r0 = circle(0.0);
    let q = arm.inverse_kinematics(r0.p, Elbow::Positive).unwrap();
    let qd = arm.jacobian_inverse(q).unwrap().mul_vec(r0.v);
    let mut x = JointState { q, qd };
    let h = 1e-4;
    let mut worst: f64 = 0.0;
    for k in 0..2000 {
        let t = k as f64 * 1e-3;
        let r = circle(t);
        let p = arm.forward_kinematics(x.q);
        worst = worst.max(((r.p[0] - p[0]).powi(2) + (r.p[1] - p[1]).powi(2)).sqrt());
        let tau = ctrl.torque(t, &x, &r).unwrap();
        for _ in 0..10 {
            let f = |q: [f64; 2], qd: [f64; 2]| (qd, arm.forward_dynamics(q, qd, tau).unwrap());
            let add = |a: [f64; 2], b: [f64; 2], s: f64| [a[0] + s * b[0], a[1] + s * b[1]];
            let (k1q, k1v) = f(x.q, x.qd);
            let (k2q, k2v) = f(add(x.q, k1q, h / 2.0), add(x.qd, k1v, h / 2.0));
            let (k3q, k3v) = f(add(x.q, k2q, h / 2.0), add(x.qd, k2v, h / 2.0));
            let (k4q, k4v) = f(add(x.q, k3q, h), add(x.qd, k3v, h));
            for i in 0..2 {
                x.q[i] += h / 6.0 * (k1q[i] + 2.0 * k2q[i] + 2.0 * k3q[i] + k4q[i]);
                x.qd[i] += h / 6.0 * (k1v[i] + 2.0 * k2v[i] + 2.0 * k3v[i] + k4v[i]);
            }
        }
    }
    worst
}

#[test]
fn model_based_laws_track_better_than_pd() {
    let arm = arm();
    let pd = max_error(&arm, &mut Pd::new(arm, Gains::pd_table2()).unwrap());
    let mbt = max_error(&arm, &mut PdMbt::new(arm, Gains::mbt_table2()).unwrap());
    let full = max_error(&arm, &mut FullModel::new(arm, Gains::mbt_table2()).unwrap());
    let maps = vertex_structured(&arm, &linspace(0.295, 0.495, 41));
    let fmt = max_error(
        &arm,
        &mut PdFmtStructured::new(arm, Gains::mbt_table2(), maps).unwrap(),
    );
    eprintln!(
        "max error, m: PD {pd:.3e}, PD+MBT {mbt:.3e}, full {full:.3e}, structured FMT {fmt:.3e}"
    );
    assert!(pd < 0.02, "PD error {pd} m");
    assert!(mbt < pd, "PD+MBT {mbt} m vs PD {pd} m");
    assert!(full < mbt, "full {full} m vs PD+MBT {mbt} m");
    assert!(full < 1e-4, "full {full} m");
    assert!(
        (fmt - mbt).abs() < 0.05 * mbt,
        "structured FMT {fmt} m vs PD+MBT {mbt} m"
    );
}
