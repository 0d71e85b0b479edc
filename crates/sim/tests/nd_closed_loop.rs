//! The n-joint loop: against the SCARA's own simulator on the paper's arm, its log, its start.

use fuzzymap_arm::{Arm, ArmParams};
use fuzzymap_control::{Gains, JointState, Pd, PdMbt};
use fuzzymap_manipulator::Manipulator;
use fuzzymap_sim::{
    inverse_kinematics, nd_log_columns, start_on, Eq19, NdConfig, NdCsvLog, NdRecording,
    NdSimulator, PlanarTask, Plant, SimConfig, SimError, Simulator, TaskCircle,
};

fn arm() -> Arm<f64> {
    Arm::new(ArmParams::table1()).unwrap()
}

fn config(duration_s: f64) -> NdConfig {
    NdConfig {
        control_rate_hz: 1000.0,
        substeps: 10,
        duration_s,
        error_bound_m: 0.1,
        position_coordinates: 2,
        exclude_start_s: 0.5,
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

#[test]
fn the_scara_through_the_generic_loop_matches_its_own_simulator() {
    let traj = Eq19::with_duration(3.0).unwrap();
    let scara = Simulator::new(
        SimConfig::default(),
        Plant::new(ArmParams::table1()).unwrap(),
    )
    .unwrap();
    let start = scara.initial_state(&traj).unwrap();
    let nd = NdSimulator::new(arm(), config(3.0)).unwrap();
    for (name, gains) in [("pd", Gains::pd_table2()), ("mbt", Gains::mbt_table2())] {
        let (a, b) = if name == "pd" {
            (
                scara
                    .run(&mut Pd::new(arm(), gains).unwrap(), &traj, &mut ())
                    .unwrap(),
                nd.run(
                    &mut Pd::new(arm(), gains).unwrap(),
                    &PlanarTask(traj),
                    start,
                    &mut (),
                )
                .unwrap(),
            )
        } else {
            (
                scara
                    .run(&mut PdMbt::new(arm(), gains).unwrap(), &traj, &mut ())
                    .unwrap(),
                nd.run(
                    &mut PdMbt::new(arm(), gains).unwrap(),
                    &PlanarTask(traj),
                    start,
                    &mut (),
                )
                .unwrap(),
            )
        };
        assert_eq!(a.samples, b.samples);
        for (x, y) in [
            (a.metrics.whole.rms_error_m, b.metrics.whole.rms_error_m),
            (a.metrics.whole.max_error_m, b.metrics.whole.max_error_m),
            (a.metrics.whole.variance_m2, b.metrics.whole.variance_m2),
            (
                a.metrics.whole.rms_torque_nm[0],
                b.metrics.whole.rms_torque_nm[0],
            ),
            (
                a.metrics.whole.rms_torque_nm[1],
                b.metrics.whole.rms_torque_nm[1],
            ),
        ] {
            assert!(rel(x, y) < 1e-9, "{name}: {x} vs {y}");
        }
    }
}

#[test]
fn the_log_has_one_column_per_joint_and_coordinate_and_the_reference() {
    let cols = nd_log_columns(3, &["x", "y", "phi"]);
    let text = cols.join(",");
    assert_eq!(
        text,
        "t,q1,q2,q3,qd1,qd2,qd3,tau1,tau2,tau3,x,y,phi,xd,yd,phid,e,\
         ref_x,ref_y,ref_phi,ref_xd,ref_yd,ref_phid,ref_xdd,ref_ydd,ref_phidd"
    );
    let traj = TaskCircle::new([0.3, 0.2], [[1.0, 0.0], [0.0, 1.0]], 0.05, 2.0, 0.0, 0.01).unwrap();
    let start = start_on(&arm(), &traj, &[0.0, 1.0]).unwrap();
    let nd = NdSimulator::new(arm(), config(0.01)).unwrap();
    let mut log = NdCsvLog::new(Vec::new(), 2, &["x", "y"]).unwrap();
    let mut rec = NdRecording::default();
    let mut c = PdMbt::new(arm(), Gains::mbt_table2()).unwrap();
    let out = nd
        .run(&mut c, &traj, start, &mut (&mut log, &mut rec))
        .unwrap();
    assert_eq!(out.samples, 11);
    let text = String::from_utf8(log.finish().unwrap()).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], nd_log_columns(2, &["x", "y"]).join(","));
    assert_eq!(lines.len(), 12);
    let row: Vec<f64> = lines[1].split(',').map(|v| v.parse().unwrap()).collect();
    assert_eq!(row.len(), 2 + 3 * 2 + 5 * 2);
    // the run starts on the reference: p = p_d, ṗ = ṗ_d
    let s = &rec.samples[0];
    for i in 0..2 {
        assert!((s.p[i] - s.reference.p[i]).abs() < 1e-12, "{s:?}");
        assert!((s.p_dot[i] - s.reference.v[i]).abs() < 1e-12, "{s:?}");
        assert!((row[1 + 6 + i] - s.p[i]).abs() < 1e-15);
    }
}

#[test]
fn inverse_kinematics_reaches_a_reachable_point_and_refuses_an_unreachable_one() {
    let a = arm();
    let q = inverse_kinematics(&a, &[0.3, 0.2], &[0.0, 1.0], 0.0).unwrap();
    let p = a.task_position(&Manipulator::<f64, 2, 2>::posture(&a, &q));
    assert!((p[0] - 0.3).abs() < 1e-12 && (p[1] - 0.2).abs() < 1e-12);
    let e = inverse_kinematics(&a, &[0.8, 0.0], &[0.0, 1.0], 1.5).unwrap_err();
    assert!(
        matches!(
            e,
            SimError::InverseKinematics { .. } | SimError::Model { .. }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("t = 1.5 s"), "{e}");
}

#[test]
fn the_error_bound_stops_the_run() {
    let traj = TaskCircle::new([0.3, 0.2], [[1.0, 0.0], [0.0, 1.0]], 0.05, 2.0, 0.0, 1.0).unwrap();
    let far = JointState {
        q: [0.3, 0.4],
        qd: [0.0, 0.0],
    };
    let nd = NdSimulator::new(
        arm(),
        NdConfig {
            error_bound_m: 0.01,
            ..config(1.0)
        },
    )
    .unwrap();
    let mut c = PdMbt::new(arm(), Gains::mbt_table2()).unwrap();
    let e = nd.run(&mut c, &traj, far, &mut ()).unwrap_err();
    assert!(matches!(e, SimError::ErrorBound { .. }), "{e}");
}
