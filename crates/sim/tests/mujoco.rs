//! Golden numbers from MuJoCo (an independent engine): the open-loop plant and the closed-loop
//! metrics of PD and PD+MBT (tests/data/mujoco_*.csv, headers say how they were made).

use fuzzymap_arm::{Arm, ArmParams};
use fuzzymap_control::{Controller, Gains, JointState, Pd, PdMbt};
use fuzzymap_sim::{Eq19, Plant, SimConfig, Simulator};

fn rows(text: &str) -> Vec<Vec<String>> {
    text.lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect()
}

#[test]
fn open_loop_plant_matches_mujoco() {
    let plant = Plant::new(ArmParams::table1()).unwrap();
    let golden = rows(include_str!("data/mujoco_open_loop.csv"));
    let mut s = JointState {
        q: [-0.5, 1.35],
        qd: [0.0, 0.0],
    };
    let mut worst: f64 = 0.0;
    let mut next = golden.iter().peekable();
    for k in 0..=2000 {
        let t = k as f64 / 1000.0;
        if k % 100 == 0 {
            let row: Vec<f64> = next
                .next()
                .unwrap()
                .iter()
                .map(|v| v.parse().unwrap())
                .collect();
            assert!((row[0] - t).abs() < 1e-12);
            for (a, b) in [s.q[0], s.q[1], s.qd[0], s.qd[1]].iter().zip(&row[1..]) {
                worst = worst.max((a - b).abs());
            }
        }
        let tau = [
            5.0 * (2.0 * core::f64::consts::PI * 0.7 * t).sin() + 2.0,
            3.0 * (2.0 * core::f64::consts::PI * 1.3 * t).cos(),
        ];
        for _ in 0..10 {
            s = plant.rk4_step(&s, tau, 1e-4).unwrap();
        }
    }
    assert!(next.peek().is_none());
    assert!(worst < 1e-10, "largest difference {worst:e}");
}

#[test]
fn closed_loop_metrics_match_mujoco() {
    let arm = Arm::new(ArmParams::table1()).unwrap();
    let sim = Simulator::new(
        SimConfig::default(),
        Plant::new(ArmParams::table1()).unwrap(),
    )
    .unwrap();
    let golden = rows(include_str!("data/mujoco_closed_loop.csv"));
    assert_eq!(golden.len(), 4);
    for name in ["pd", "mbt"] {
        let mut c: Box<dyn Controller<f64>> = match name {
            "pd" => Box::new(Pd::new(arm, Gains::pd_table2()).unwrap()),
            _ => Box::new(PdMbt::new(arm, Gains::mbt_table2()).unwrap()),
        };
        let m = sim
            .run(c.as_mut(), &Eq19::paper(), &mut ())
            .unwrap()
            .metrics;
        for row in golden.iter().filter(|r| r[0] == name) {
            let w = if row[1] == "whole" { m.whole } else { m.excl };
            let want: Vec<f64> = row[2..].iter().map(|v| v.parse().unwrap()).collect();
            let got = [
                w.rms_error_m,
                w.variance_m2,
                w.max_error_m,
                w.rms_torque_nm[0],
                w.rms_torque_nm[1],
            ];
            for (g, e) in got.iter().zip(&want) {
                assert!(
                    (g - e).abs() <= 1e-9 * e.abs(),
                    "{name} {}: {g} vs {e}",
                    row[1]
                );
            }
        }
    }
}
