//! The closed loop under the paper's controllers: convergence in the step, ordering, errors.

use fuzzymap_arm::{Arm, ArmParams, Vec2};
use fuzzymap_control::{
    ControlError, Controller, FullModel, Gains, JointState, Pd, PdMbt, TaskReference,
};
use fuzzymap_sim::{
    CsvLog, Eq19, InitialState, Metrics, Plant, Recording, SimConfig, SimError, Simulator,
    LOG_COLUMNS,
};

fn arm() -> Arm<f64> {
    Arm::new(ArmParams::table1()).unwrap()
}

fn simulator(config: SimConfig) -> Simulator {
    Simulator::new(config, Plant::new(ArmParams::table1()).unwrap()).unwrap()
}

fn run(config: SimConfig, controller: &mut dyn Controller<f64>) -> Metrics {
    simulator(config)
        .run(controller, &Eq19::paper(), &mut ())
        .unwrap()
        .metrics
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

#[test]
fn halving_the_integration_step_changes_the_metrics_by_less_than_1e_9() {
    let coarse = SimConfig::default();
    let fine = SimConfig {
        substeps: 20,
        ..coarse
    };
    let mut worst: f64 = 0.0;
    type Make = fn() -> Box<dyn Controller<f64>>;
    let makes: [Make; 3] = [
        || Box::new(Pd::new(arm(), Gains::pd_table2()).unwrap()),
        || Box::new(PdMbt::new(arm(), Gains::mbt_table2()).unwrap()),
        || Box::new(FullModel::new(arm(), Gains::mbt_table2()).unwrap()),
    ];
    for make in makes {
        let a = run(coarse, make().as_mut());
        let b = run(fine, make().as_mut());
        for (x, y) in [
            (a.whole.rms_error_m, b.whole.rms_error_m),
            (a.whole.variance_m2, b.whole.variance_m2),
            (a.whole.max_error_m, b.whole.max_error_m),
            (a.whole.rms_torque_nm[0], b.whole.rms_torque_nm[0]),
            (a.whole.rms_torque_nm[1], b.whole.rms_torque_nm[1]),
            (a.excl.rms_error_m, b.excl.rms_error_m),
            (a.excl.variance_m2, b.excl.variance_m2),
        ] {
            worst = worst.max(rel(x, y));
        }
    }
    assert!(worst < 1e-9, "largest relative change {worst:e}");
}

#[test]
fn mbt_tracks_better_than_pd_and_full_best() {
    let pd = run(
        SimConfig::default(),
        &mut Pd::new(arm(), Gains::pd_table2()).unwrap(),
    );
    let mbt = run(
        SimConfig::default(),
        &mut PdMbt::new(arm(), Gains::mbt_table2()).unwrap(),
    );
    let full = run(
        SimConfig::default(),
        &mut FullModel::new(arm(), Gains::mbt_table2()).unwrap(),
    );
    assert!(
        mbt.whole.rms_error_m < pd.whole.rms_error_m,
        "{mbt:?} {pd:?}"
    );
    assert!(mbt.excl.rms_error_m < pd.excl.rms_error_m);
    assert!(full.excl.rms_error_m < mbt.excl.rms_error_m);
    // The window leaves out 2 × 500 samples (the 0.5 s after t = 0 and after t = 10 s).
    assert_eq!(pd.whole.samples, 20001);
    assert_eq!(pd.excl.samples, 20001 - 500 - 499);
    assert!(mbt.whole.max_error_m >= mbt.excl.max_error_m);
}

#[test]
fn log_has_one_row_per_sample_with_the_documented_columns() {
    let cfg = SimConfig {
        duration_s: Some(0.05),
        ..SimConfig::default()
    };
    let mut log = CsvLog::new(Vec::new()).unwrap();
    let mut rec = Recording::default();
    let mut pd = Pd::new(arm(), Gains::pd_table2()).unwrap();
    let out = simulator(cfg)
        .run(&mut pd, &Eq19::paper(), &mut (&mut log, &mut rec))
        .unwrap();
    let text = String::from_utf8(log.finish().unwrap()).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], LOG_COLUMNS.join(","));
    assert_eq!(lines.len(), 1 + 51);
    assert_eq!(out.samples, 51);
    assert_eq!(rec.samples.len(), 51);
    let first: Vec<f64> = lines[1].split(',').map(|v| v.parse().unwrap()).collect();
    assert!((first[1] + 0.501598).abs() < 1e-6 && (first[2] - 1.352261).abs() < 1e-6);
    assert!(first[3].abs() < 1e-300 && first[4].abs() < 1e-300);
    // e at t = 0 is zero: the arm starts on p_d(0).
    assert!(first[11].abs() < 1e-12);
    let last: Vec<f64> = lines[51].split(',').map(|v| v.parse().unwrap()).collect();
    assert!((last[0] - 0.05).abs() < 1e-15);
    assert_eq!(last[5].to_bits(), rec.samples[50].tau[0].to_bits());
}

/// Outputs NaN from `t_bad` on.
#[derive(Debug)]
struct NanAfter(f64);

impl Controller<f64> for NanAfter {
    fn torque(
        &mut self,
        t: f64,
        _s: &JointState<f64>,
        _r: &TaskReference<f64>,
    ) -> Result<Vec2<f64>, ControlError> {
        Ok(if t >= self.0 {
            [f64::NAN, 0.0]
        } else {
            [0.0, 0.0]
        })
    }
}

#[test]
fn non_finite_torque_and_divergence_stop_the_run_naming_the_time() {
    let sim = simulator(SimConfig::default());
    match sim.run(&mut NanAfter(0.0105), &Eq19::paper(), &mut ()) {
        Err(SimError::NonFiniteState { t, .. }) => assert!((t - 0.011).abs() < 1e-12, "{t}"),
        other => panic!("{other:?}"),
    }
    // Zero torque: the arm stays put while p_d moves away; the bound trips at a named time.
    let err = sim
        .run(&mut NanAfter(f64::INFINITY), &Eq19::paper(), &mut ())
        .unwrap_err();
    match err {
        SimError::ErrorBound { t, error_m, .. } => {
            assert!(t > 0.1 && t < 2.0 && error_m > 0.1, "{t} {error_m}");
        }
        other => panic!("{other}"),
    }
    // A non-finite given start state is refused up front.
    let bad = SimConfig {
        initial: InitialState::Given(JointState {
            q: [f64::NAN, 0.0],
            qd: [0.0, 0.0],
        }),
        ..SimConfig::default()
    };
    assert!(Simulator::new(bad, Plant::new(ArmParams::table1()).unwrap()).is_err());
}

#[test]
fn invalid_settings_name_the_key() {
    let plant = Plant::new(ArmParams::table1()).unwrap();
    for (cfg, key) in [
        (
            SimConfig {
                substeps: 0,
                ..SimConfig::default()
            },
            "simulation.substeps",
        ),
        (
            SimConfig {
                control_rate_hz: -1.0,
                ..SimConfig::default()
            },
            "simulation.control_rate_hz",
        ),
        (
            SimConfig {
                torque_limit_nm: Some([1.0, 0.0]),
                ..SimConfig::default()
            },
            "plant.torque_limit_nm",
        ),
    ] {
        let err = Simulator::new(cfg, plant).unwrap_err();
        assert!(err.to_string().contains(key), "{err}");
    }
}

/// A trajectory sampled once ([`Simulator::references`]) runs any simulator with the same
/// rate, margin, lengths and duration setting, bit for bit as `run` (a sweep over plant keys
/// shares it), and is refused, naming `references`, by one with another rate.
#[test]
fn shared_references_give_the_run_bit_for_bit_and_other_settings_refuse_them() {
    let config = SimConfig {
        duration_s: Some(2.0),
        ..SimConfig::default()
    };
    let nominal = simulator(config);
    let shared = nominal.references(&Eq19::paper()).unwrap();
    assert_eq!(shared.len(), 2001);
    let heavier = Plant::new(
        fuzzymap_sim::PlantScales {
            mass: 1.2,
            ..Default::default()
        }
        .apply(&ArmParams::table1()),
    )
    .unwrap();
    let varied = Simulator::new(config, heavier).unwrap();
    let mut a = PdMbt::new(arm(), Gains::mbt_table2()).unwrap();
    let mut b = PdMbt::new(arm(), Gains::mbt_table2()).unwrap();
    let want = varied.run(&mut a, &Eq19::paper(), &mut ()).unwrap();
    let got = varied.run_on(&mut b, &shared, &mut ()).unwrap();
    assert_eq!(format!("{got:?}"), format!("{want:?}"));
    let other_rate = simulator(SimConfig {
        control_rate_hz: 500.0,
        ..config
    });
    let err = other_rate
        .run_on(
            &mut PdMbt::new(arm(), Gains::mbt_table2()).unwrap(),
            &shared,
            &mut (),
        )
        .unwrap_err();
    assert!(
        matches!(
            err,
            SimError::InvalidSetting {
                key: "references",
                ..
            }
        ),
        "{err}"
    );
}
