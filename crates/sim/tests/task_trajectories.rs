//! Task-space trajectories of M coordinates: derivatives against finite differences, shapes,
//! end conditions, validation.

use approx::assert_abs_diff_eq;
use fuzzymap_sim::{SimError, TaskCircle, TaskLine, TaskTrajectory, TaskWaypoints};
use proptest::prelude::*;

/// Central differences of p and ṗ agree with ṗ and p̈ at `t`.
fn check_derivatives<const M: usize>(tr: &impl TaskTrajectory<M>, t: f64, tol: f64) {
    let h = 1e-5;
    let (lo, mid, hi) = (tr.point(t - h), tr.point(t), tr.point(t + h));
    for i in 0..M {
        assert_abs_diff_eq!((hi.p[i] - lo.p[i]) / (2.0 * h), mid.v[i], epsilon = tol);
        assert_abs_diff_eq!((hi.v[i] - lo.v[i]) / (2.0 * h), mid.a[i], epsilon = tol);
    }
}

#[test]
fn circle_stays_on_its_plane_at_its_radius() {
    let c = TaskCircle::new(
        [0.4, 0.1, 0.3],
        [[1.0, 0.0, 0.0], [1.0, 1.0, 0.0]],
        0.05,
        4.0,
        0.3,
        8.0,
    )
    .unwrap();
    for k in 0..80 {
        let p = c.point(k as f64 * 0.1);
        let d = [p.p[0] - 0.4, p.p[1] - 0.1, p.p[2] - 0.3];
        assert_abs_diff_eq!(
            d.iter().map(|x| x * x).sum::<f64>().sqrt(),
            0.05,
            epsilon = 1e-15
        );
        assert_abs_diff_eq!(d[2], 0.0, epsilon = 1e-17);
        let speed = p.v.iter().map(|x| x * x).sum::<f64>().sqrt();
        assert_abs_diff_eq!(
            speed,
            0.05 * 2.0 * core::f64::consts::PI / 4.0,
            epsilon = 1e-14
        );
    }
    assert_abs_diff_eq!(c.duration(), 8.0);
}

#[test]
fn circle_refuses_parallel_directions_and_bad_radius() {
    let e = TaskCircle::new(
        [0.0; 3],
        [[1.0, 0.0, 0.0], [2.0, 0.0, 0.0]],
        0.1,
        1.0,
        0.0,
        1.0,
    )
    .unwrap_err();
    assert!(e.to_string().contains("trajectory.plane"), "{e}");
    let e = TaskCircle::new([0.0; 2], [[1.0, 0.0], [0.0, 1.0]], -0.1, 1.0, 0.0, 1.0).unwrap_err();
    assert!(matches!(
        e,
        SimError::InvalidSetting {
            key: "trajectory.radius_m",
            ..
        }
    ));
}

#[test]
fn line_rests_at_both_ends() {
    let l = TaskLine::new([0.3, 0.0, 0.2], [0.3, 0.2, 0.4], 2.0, 3.0).unwrap();
    let a = l.point(0.0);
    let b = l.point(2.0);
    let c = l.point(2.5);
    assert_abs_diff_eq!(&a.p[..], &[0.3, 0.0, 0.2][..]);
    assert_abs_diff_eq!(&b.p[..], &[0.3, 0.2, 0.4][..]);
    assert_abs_diff_eq!(&c.p[..], &b.p[..]);
    for p in [a, b, c] {
        assert_abs_diff_eq!(&p.v[..], &[0.0; 3][..]);
        assert_abs_diff_eq!(&p.a[..], &[0.0; 3][..]);
    }
    // Halfway along the path at half the move time (the quintic law is symmetric).
    let m = l.point(1.0);
    assert_abs_diff_eq!(m.p[1], 0.1, epsilon = 1e-15);
    assert!(TaskLine::new([0.0; 3], [1.0; 3], 2.0, 1.0).is_err());
}

#[test]
fn waypoints_pass_through_their_points_and_refuse_bad_times() {
    let pts = [
        (0.0, [0.3, 0.0, 0.2]),
        (1.0, [0.35, 0.1, 0.25]),
        (2.5, [0.3, 0.2, 0.3]),
    ];
    let w = TaskWaypoints::new(&pts).unwrap();
    for (t, p) in pts {
        assert_abs_diff_eq!(&w.point(t).p[..], &p[..], epsilon = 1e-15);
    }
    assert_abs_diff_eq!(&w.point(0.0).v[..], &[0.0; 3][..]);
    assert_abs_diff_eq!(w.duration(), 2.5);
    let e = TaskWaypoints::new(&[(0.0, [0.0; 2]), (0.0, [1.0; 2])]).unwrap_err();
    assert!(e.to_string().contains("point 2"), "{e}");
}

proptest! {
    #[test]
    fn derivatives_match_finite_differences(t in 0.01f64..3.9, phase in -3.0f64..3.0) {
        let c = TaskCircle::new(
            [0.1, 0.2, 0.3], [[0.0, 1.0, 0.0], [0.3, 0.0, 1.0]], 0.1, 2.0, phase, 4.0,
        ).unwrap();
        check_derivatives(&c, t, 1e-6);
        let l = TaskLine::new([0.1, 0.2, 0.3], [0.4, -0.1, 0.5], 4.0, 4.0).unwrap();
        check_derivatives(&l, t, 1e-6);
        let w = TaskWaypoints::new(&[
            (0.0, [0.1, 0.2, 0.3]), (1.3, [0.2, 0.1, 0.4]), (4.0, [0.0, 0.3, 0.3]),
        ]).unwrap();
        prop_assume!((t - 1.3).abs() > 1e-4);
        check_derivatives(&w, t, 1e-5);
    }
}
