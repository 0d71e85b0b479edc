//! Non-finite inputs, singular postures and invalid gains are errors, never a NaN torque.

use fuzzymap_arm::ArmError;
use fuzzymap_control::{
    ControlError, Controller, FullModel, Gains, JointState, Pd, PdFmt, PdFmtStructured, PdMbt,
    PdMbtPaper, TaskReference,
};

use crate::common::{arm, linspace, vertex_maps, vertex_structured};

fn all_controllers() -> Vec<(&'static str, Box<dyn Controller<f64>>)> {
    let arm = arm();
    let g = Gains::mbt_table2();
    let angles = linspace(0.0, core::f64::consts::FRAC_PI_2, 5);
    let radii = linspace(0.295, 0.495, 5);
    vec![
        ("pd", Box::new(Pd::new(arm, Gains::pd_table2()).unwrap())),
        ("mbt", Box::new(PdMbt::new(arm, g).unwrap())),
        ("mbt_paper", Box::new(PdMbtPaper::new(arm, g).unwrap())),
        ("full", Box::new(FullModel::new(arm, g).unwrap())),
        (
            "fmt",
            Box::new(PdFmt::new(arm, g, vertex_maps(&arm, &angles, &radii)).unwrap()),
        ),
        (
            "fmt_structured",
            Box::new(PdFmtStructured::new(arm, g, vertex_structured(&arm, &radii)).unwrap()),
        ),
    ]
}

fn good() -> (JointState<f64>, TaskReference<f64>) {
    let arm = arm();
    let q = arm
        .inverse_kinematics([0.3, 0.2], fuzzymap_arm::Elbow::Positive)
        .unwrap();
    (
        JointState { q, qd: [0.1, -0.2] },
        TaskReference {
            p: [0.301, 0.199],
            v: [0.01, 0.0],
            a: [0.0, 0.5],
        },
    )
}

#[test]
fn every_controller_rejects_every_non_finite_input() {
    for (name, mut c) in all_controllers() {
        let (x, r) = good();
        assert!(c.torque(0.0, &x, &r).is_ok(), "{name}: good input");
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for k in 0..2 {
                let mut xs = [x; 2];
                xs[0].q[k] = bad;
                xs[1].qd[k] = bad;
                for xb in xs {
                    let e = c.torque(0.0, &xb, &r).unwrap_err();
                    assert_eq!(
                        e,
                        ControlError::NonFinite {
                            what: "joint state"
                        },
                        "{name}"
                    );
                }
                let mut rs = [r; 3];
                rs[0].p[k] = bad;
                rs[1].v[k] = bad;
                rs[2].a[k] = bad;
                for rb in rs {
                    let e = c.torque(0.0, &x, &rb).unwrap_err();
                    assert_eq!(e, ControlError::NonFinite { what: "reference" }, "{name}");
                }
            }
            let e = c.torque(bad, &x, &r).unwrap_err();
            assert_eq!(e, ControlError::NonFinite { what: "time" }, "{name}");
        }
    }
}

#[test]
fn huge_finite_inputs_give_an_error_not_an_infinite_torque() {
    for (name, mut c) in all_controllers() {
        let (x, mut r) = good();
        r.v = [1e308, 1e308];
        match c.torque(0.0, &x, &r) {
            Ok(tau) => panic!("{name}: torque {tau:?} from an overflowing reference"),
            Err(e) => assert_eq!(e, ControlError::NonFinite { what: "torque" }, "{name}"),
        }
    }
}

#[test]
fn singular_jacobian_is_an_error_carrying_det() {
    let arm = arm();
    let g = Gains::mbt_table2();
    let (_, r) = good();
    for q in [[0.3, 0.0], [0.3, core::f64::consts::PI], [1.0, 1e-12]] {
        let x = JointState { q, qd: [0.0; 2] };
        let cs: [Box<dyn Controller<f64>>; 3] = [
            Box::new(PdMbt::new(arm, g).unwrap()),
            Box::new(PdMbtPaper::new(arm, g).unwrap()),
            Box::new(FullModel::new(arm, g).unwrap()),
        ];
        for mut c in cs {
            match c.torque(0.0, &x, &r) {
                Err(ControlError::Arm {
                    source: ArmError::Singular { det, q2, .. },
                }) => {
                    assert!(det.abs() <= 1e-9 * 0.0625, "det {det}");
                    assert!((q2 - q[1]).abs() < 1e-15);
                }
                other => panic!("expected Singular at q = {q:?}, got {other:?}"),
            }
        }
        // PD needs no inverse: it still gives a finite torque there.
        let tau = Pd::new(arm, Gains::pd_table2())
            .unwrap()
            .torque(0.0, &x, &r)
            .unwrap();
        assert!(tau.iter().all(|t| t.is_finite()));
    }
}

#[test]
fn invalid_gains_name_the_gain() {
    let arm = arm();
    for (kp, kd, name) in [
        (0.0, 1.0, "kp"),
        (-1.0, 1.0, "kp"),
        (f64::NAN, 1.0, "kp"),
        (1.0, 0.0, "kd"),
        (1.0, f64::INFINITY, "kd"),
    ] {
        let g = Gains { kp, kd };
        for e in [
            Pd::new(arm, g).unwrap_err(),
            PdMbt::new(arm, g).unwrap_err(),
            PdMbtPaper::new(arm, g).unwrap_err(),
            FullModel::new(arm, g).unwrap_err(),
        ] {
            match e {
                ControlError::InvalidGain { name: n, .. } => assert_eq!(n, name),
                other => panic!("{other:?}"),
            }
        }
    }
}

#[test]
fn error_messages_are_informative() {
    let e = ControlError::from(ArmError::Singular {
        q1: 0.1,
        q2: 0.0,
        det: 1e-20,
    });
    let msg = e.to_string();
    assert!(msg.contains("det J"), "{msg}");
    let e = ControlError::InvalidGain {
        name: "kd",
        value: -2.0,
    };
    assert!(e.to_string().contains("kd") && e.to_string().contains("-2"));
}
