//! Trajectories: analytic derivatives against finite differences, Eq. 19's documented
//! numbers, waypoint parsing, refusal of unreachable paths.

use approx::assert_relative_eq;
use fuzzymap_arm::{Arm, ArmParams, Elbow};
use fuzzymap_sim::{check_trajectory, Circle, Eq19, Line, SimError, Trajectory, Waypoints};
use proptest::prelude::*;

/// Central differences of p and ṗ at t against ṗ and p̈.
fn assert_derivatives<T: Trajectory>(traj: &T, t: f64) {
    let h = 1e-5;
    let (lo, hi) = (traj.reference(t - h), traj.reference(t + h));
    let r = traj.reference(t);
    for j in 0..2 {
        let v_fd = (hi.p[j] - lo.p[j]) / (2.0 * h);
        let a_fd = (hi.v[j] - lo.v[j]) / (2.0 * h);
        assert!(
            (v_fd - r.v[j]).abs() < 1e-7,
            "t={t} axis {j}: v {} vs fd {v_fd}",
            r.v[j]
        );
        assert!(
            (a_fd - r.a[j]).abs() < 1e-6,
            "t={t} axis {j}: a {} vs fd {a_fd}",
            r.a[j]
        );
    }
}

fn waypoints() -> Waypoints {
    let csv = "# test path\nt,x,y\n0,0.30,0.10\n1.5,0.35,0.20\n2.0,0.30,0.30\n4,0.25,0.20\n";
    Waypoints::from_csv(csv.as_bytes()).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn eq19_derivatives(t in prop_oneof![0.001f64..9.999, 10.001f64..19.999]) {
        assert_derivatives(&Eq19::paper(), t);
    }

    #[test]
    fn circle_derivatives(t in 0.0f64..5.0) {
        let c = Circle::new([0.3, 0.2], 0.05, 2.0, 0.3, 5.0).unwrap();
        assert_derivatives(&c, t);
    }

    #[test]
    fn line_derivatives(t in 0.0f64..3.0) {
        let l = Line::new([0.3, 0.1], [0.2, 0.35], 2.0, 3.0).unwrap();
        assert_derivatives(&l, t);
    }

    // Within the difference step h = 1e-5 s of the ends the reference rests (p̈ jumps to 0
    // there), so the central difference is one-sided: stay 1e-4 s inside [t_0, t_n].
    #[test]
    fn waypoint_derivatives(t in 1e-4f64..3.9999) {
        assert_derivatives(&waypoints(), t);
    }
}

#[test]
fn waypoints_pass_through_points_and_rest_at_ends() {
    let w = waypoints();
    for (t, x, y) in [
        (0.0, 0.30, 0.10),
        (1.5, 0.35, 0.20),
        (2.0, 0.30, 0.30),
        (4.0, 0.25, 0.20),
    ] {
        let r = w.reference(t);
        assert_relative_eq!(r.p[0], x, epsilon = 1e-15);
        assert_relative_eq!(r.p[1], y, epsilon = 1e-15);
    }
    for t in [0.0, 4.0, 5.0] {
        let r = w.reference(t);
        assert!(r.v[0].abs() < 1e-14 && r.v[1].abs() < 1e-14);
    }
    assert_relative_eq!(w.duration(), 4.0);
}

#[test]
fn bad_waypoints_name_the_line() {
    let err = Waypoints::from_csv("t,x,y\n0,0.3,0.1\n1,abc,0.2\n".as_bytes()).unwrap_err();
    match err {
        SimError::Waypoints { line, message } => {
            assert_eq!(line, Some(3));
            assert!(message.contains("abc"), "{message}");
        }
        other => panic!("{other}"),
    }
    let err = Waypoints::from_csv("t,x,y\n0,0.3,0.1\n0,0.3,0.2\n".as_bytes()).unwrap_err();
    assert!(err.to_string().contains("does not increase"), "{err}");
    let err = Waypoints::from_csv("time,x,y\n0,0.3,0.1\n".as_bytes()).unwrap_err();
    assert!(err.to_string().contains("header"), "{err}");
}

#[test]
fn eq19_jump_at_10_s_as_in_the_spec() {
    let e = Eq19::paper();
    assert_eq!(e.jump_times(), vec![10.0]);
    let before = e.reference(10.0);
    let after = e.reference(10.0 + 1e-12);
    let d = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]);
    assert!(
        (d(before.p, after.p) - 1.361e-3).abs() < 0.5e-6,
        "{}",
        d(before.p, after.p)
    );
    assert!(
        (d(before.v, after.v) - 0.0964).abs() < 0.5e-4,
        "{}",
        d(before.v, after.v)
    );
    assert!(
        (d(before.a, after.a) - 0.123).abs() < 0.5e-3,
        "{}",
        d(before.a, after.a)
    );
}

#[test]
fn eq19_start_speed_and_start_posture() {
    let r = Eq19::paper().reference(0.0);
    assert!((r.v[0].hypot(r.v[1]) - 0.2558).abs() < 0.5e-4);
    let arm = Arm::new(ArmParams::table1()).unwrap();
    let q0 = arm.inverse_kinematics(r.p, Elbow::Positive).unwrap();
    assert!((q0[0] + 0.501598).abs() < 0.5e-6, "{q0:?}");
    assert!((q0[1] - 1.352261).abs() < 0.5e-6, "{q0:?}");
}

#[test]
fn eq19_stays_in_the_documented_annulus() {
    let e = Eq19::paper();
    for k in 0..=20000 {
        let p = e.reference(k as f64 * 1e-3).p;
        let r = p[0].hypot(p[1]);
        assert!((0.309..=0.471).contains(&r), "r = {r}");
        assert!(p[0] > 0.0 && p[1] > 0.0);
    }
}

#[test]
fn unreachable_and_near_singular_paths_are_refused_with_the_time() {
    let arm = ArmParams::table1();
    // Farthest out 0.45 + 0.06 = 0.51 m > 0.5 m at t = 1 s; r passes 0.5 m at t ≈ 0.6 s.
    let c = Circle::new([0.45, 0.0], 0.06, 4.0, -core::f64::consts::FRAC_PI_2, 4.0).unwrap();
    match check_trajectory(&c, &arm, 0.0, 1e-3, 4.0).unwrap_err() {
        SimError::Unreachable { t, radius, .. } => {
            assert!(t > 0.55 && t < 0.65, "t = {t}");
            assert!(radius > 0.5);
        }
        other => panic!("{other}"),
    }
    // Within the default margin of the outer singularity (0.495 m > 0.5 − 0.01).
    let l = Line::new([0.3, 0.0], [0.495, 0.0], 1.0, 1.0).unwrap();
    let err = check_trajectory(&l, &arm, 0.01, 1e-3, 1.0).unwrap_err();
    assert!(matches!(err, SimError::Unreachable { .. }), "{err}");
    assert!(err.to_string().contains("t = 0."), "{err}");
    assert!(check_trajectory(&Eq19::paper(), &arm, 0.01, 1e-3, 20.0).is_ok());
}

#[test]
fn invalid_parameters_are_rejected() {
    assert!(Eq19::with_duration(25.0).is_err());
    assert!(Circle::new([0.3, 0.2], -0.05, 2.0, 0.0, 5.0).is_err());
    assert!(Line::new([0.3, 0.1], [0.2, 0.35], 2.0, 1.0).is_err());
    assert!(Waypoints::new(&[(0.0, 0.3, 0.1)]).is_err());
}
