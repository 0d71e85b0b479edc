//! Errors: unreachable points, singular Jacobians, invalid parameters (naming the key).

use fuzzymap_arm::{Arm, ArmError, ArmParams, Elbow};

fn arm() -> Arm<f64> {
    Arm::new(ArmParams::table1()).unwrap()
}

#[test]
fn unreachable_points_are_an_error_with_the_annulus() {
    let arm = arm();
    for p in [[0.6, 0.0], [0.3, 0.45], [-0.36, -0.36], [1e3, 1e3]] {
        for elbow in [Elbow::Positive, Elbow::Negative] {
            match arm.inverse_kinematics(p, elbow) {
                Err(ArmError::Unreachable {
                    x,
                    y,
                    radius,
                    r_min,
                    r_max,
                }) => {
                    assert!((x - p[0]).abs() < 1e-15 && (y - p[1]).abs() < 1e-15);
                    assert!((radius - p[0].hypot(p[1])).abs() < 1e-12);
                    assert!(r_min.abs() < 1e-15 && (r_max - 0.5).abs() < 1e-15);
                }
                other => panic!("{p:?}: expected Unreachable, got {other:?}"),
            }
        }
    }
    // Unequal links: the inner hole |l1 − l2| is unreachable too.
    let inner = Arm::new(ArmParams {
        l1: 0.3,
        l2: 0.2,
        ..ArmParams::table1()
    })
    .unwrap();
    assert!(matches!(
        inner.inverse_kinematics([0.05, 0.0], Elbow::Positive),
        Err(ArmError::Unreachable { r_min, .. }) if (r_min - 0.1).abs() < 1e-15
    ));
    // The boundary itself is reachable (stretched arm).
    let q = arm.inverse_kinematics([0.5, 0.0], Elbow::Positive).unwrap();
    assert!(q[1].abs() < 1e-6);
    let msg = arm
        .inverse_kinematics([0.6, 0.0], Elbow::Positive)
        .unwrap_err()
        .to_string();
    assert!(msg.contains("unreachable") && msg.contains("0.5"), "{msg}");
}

#[test]
fn non_finite_inputs_are_errors() {
    let arm = arm();
    assert!(matches!(
        arm.inverse_kinematics([f64::NAN, 0.1], Elbow::Positive),
        Err(ArmError::NonFinite { .. })
    ));
    assert!(matches!(
        arm.forward_dynamics([0.0, f64::INFINITY], [0.0; 2], [0.0; 2]),
        Err(ArmError::NonFinite {
            what: "joint state"
        })
    ));
    assert!(matches!(
        arm.forward_dynamics([0.0, 1.0], [0.0; 2], [f64::NAN, 0.0]),
        Err(ArmError::NonFinite {
            what: "joint torque"
        })
    ));
}

#[test]
fn singular_jacobian_carries_det() {
    let arm = arm();
    for q in [
        [0.2, 0.0],
        [-1.0, core::f64::consts::PI],
        [0.5, 1e-11],
        [0.0, -1e-12],
    ] {
        let expected_det = 0.0625 * q[1].sin();
        for r in [
            arm.jacobian_inverse(q).map(|_| ()),
            arm.b_jinv(q).map(|_| ()),
            arm.task_inertia(q).map(|_| ()),
            arm.task_coriolis(q, [0.1, 0.2]).map(|_| ()),
            arm.task_friction(q).map(|_| ()),
        ] {
            match r {
                Err(ArmError::Singular { q1, q2, det }) => {
                    assert!((q1 - q[0]).abs() < 1e-15 && (q2 - q[1]).abs() < 1e-15);
                    assert!(
                        (det - expected_det).abs() < 1e-15,
                        "{det} vs {expected_det}"
                    );
                }
                other => panic!("{q:?}: expected Singular, got {other:?}"),
            }
        }
    }
    // Just above the tolerance it inverts.
    assert!(arm.jacobian_inverse([0.0, 1e-6]).is_ok());
    let msg = arm.jacobian_inverse([0.2, 0.0]).unwrap_err().to_string();
    assert!(msg.contains("det J"), "{msg}");
}

#[test]
fn invalid_parameters_name_the_key() {
    let base = ArmParams::table1();
    type Set = fn(&mut ArmParams<f64>, f64);
    let positive: [(&str, Set); 7] = [
        ("l1", |p, v| p.l1 = v),
        ("l2", |p, v| p.l2 = v),
        ("m1", |p, v| p.m1 = v),
        ("m2", |p, v| p.m2 = v),
        ("m3", |p, v| p.m3 = v),
        ("m4", |p, v| p.m4 = v),
        ("kr", |p, v| p.kr = v),
    ];
    let non_negative: [(&str, Set); 10] = [
        ("lc1", |p, v| p.lc1 = v),
        ("lc2", |p, v| p.lc2 = v),
        ("i1", |p, v| p.i1 = v),
        ("i2", |p, v| p.i2 = v),
        ("i3", |p, v| p.i3 = v),
        ("i4", |p, v| p.i4 = v),
        ("j1", |p, v| p.j1 = v),
        ("j2", |p, v| p.j2 = v),
        ("mu1", |p, v| p.mu1 = v),
        ("mu2", |p, v| p.mu2 = v),
    ];
    let check = |key: &str, set: Set, bad: &[f64], good: &[f64]| {
        for &v in bad {
            let mut p = base;
            set(&mut p, v);
            match (p.validate(), Arm::new(p)) {
                (Err(ArmError::InvalidParameter { key: k, value, .. }), Err(e2)) => {
                    assert_eq!(k, key);
                    assert!(value.to_bits() == v.to_bits() || (value.is_nan() && v.is_nan()));
                    assert!(e2.to_string().contains(key), "{e2}");
                }
                other => panic!("{key} = {v}: {other:?}"),
            }
        }
        for &v in good {
            let mut p = base;
            set(&mut p, v);
            assert!(p.validate().is_ok(), "{key} = {v}");
        }
    };
    let nonfinite = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
    for (key, set) in positive {
        check(
            key,
            set,
            &[0.0, -1.0, nonfinite[0], nonfinite[1], nonfinite[2]],
            &[1e-3, 7.0],
        );
    }
    for (key, set) in non_negative {
        check(
            key,
            set,
            &[-1e-9, nonfinite[0], nonfinite[1], nonfinite[2]],
            &[0.0, 2.0],
        );
    }
    assert!(base.validate().is_ok());
    assert_eq!(ArmParams::default(), base);
}

#[test]
fn cast_preserves_parameters() {
    let p = ArmParams::table1();
    let p32 = p.cast::<f32>();
    assert!((f64::from(p32.lc2) - 0.116).abs() < 1e-7);
    assert_eq!(p32.rotor, p.rotor);
    let back = p32.cast::<f64>();
    assert!((back.m2 - 19.5).abs() < 1e-12);
}
