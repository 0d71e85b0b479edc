//! The calibration: the bounded transform, the rewritten experiment, the evaluator against the
//! simulate path, determinism, and the committed `experiments/paper-calibrated.toml`.

use approx::assert_relative_eq;
use fuzzymap_calibrate::{
    calibrate, calibrated_experiment, to_bounded, to_unbounded, CalibrationConfig, Evaluator,
    PlantParameters, ALL, IDEAL, PARAMETERS,
};
use fuzzymap_experiment::{self as experiment, PAPER_TOML};

/// The committed calibration (written by `fuzzymap calibrate --out DIR`, DIR/experiment.toml).
const CALIBRATED: &str = include_str!("../../../experiments/paper-calibrated.toml");

/// Exact equality of floats, bit for bit.
fn bits(v: [f64; 2]) -> [u64; 2] {
    v.map(f64::to_bits)
}

#[test]
fn the_transform_stays_inside_the_bounds_and_inverts() {
    for k in 0..200 {
        let z: Vec<f64> = (0..4)
            .map(|i| (k as f64 * 0.37 + i as f64) * 1.7 - 50.0)
            .collect();
        let theta = to_bounded(&z);
        for (t, p) in theta.iter().zip(&PARAMETERS) {
            assert!(*t >= p.lower && *t <= p.upper, "{} = {t}", p.name);
        }
        let back = to_bounded(&to_unbounded(&theta));
        for (a, b) in theta.iter().zip(back) {
            assert_relative_eq!(*a, b, epsilon = 1e-9);
        }
    }
}

#[test]
fn the_rewritten_experiment_loads_with_the_parameters() {
    let p = PlantParameters {
        coulomb_nm: [1.25, 0.5],
        static_ratio: 1.5,
        viscous_scale: 1.2,
    };
    let text =
        calibrated_experiment(PAPER_TOML, "paper", &CalibrationConfig::default(), &p).unwrap();
    let exp = experiment::parse(&text, "rewritten", None).unwrap();
    let f = exp.sim.plant().friction();
    assert_eq!(bits(f.coulomb_nm), bits([1.25, 0.5]));
    assert_eq!(bits(f.static_nm), bits([1.875, 0.75]));
    assert_relative_eq!(exp.sim.plant().arm().params().mu1, 11.5 * 1.2);
    // Everything else is the paper's.
    let paper = experiment::load(None).unwrap();
    assert_eq!(exp.arm, paper.arm);
    assert_eq!(exp.sim.config(), paper.sim.config());
}

fn short() -> experiment::Experiment {
    let text = PAPER_TOML.replace("duration_s = 20.0", "duration_s = 2.0");
    experiment::parse(&text, "paper, 2 s", None).unwrap()
}

#[test]
fn the_evaluator_simulates_what_the_simulate_path_does() {
    let exp = short();
    let eval = Evaluator::new(&exp, &()).unwrap();
    let c = eval.compare(&IDEAL, &ALL).unwrap();
    let maps = experiment::maps_for(&exp, ALL[2], None, &()).unwrap();
    for (id, got) in ALL.iter().zip(&c) {
        let mut ctl = experiment::controller(&exp, *id, &maps).unwrap();
        let m = exp
            .sim
            .run(&mut *ctl, &*exp.trajectory, &mut ())
            .unwrap()
            .metrics;
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits();
        assert!(same(got.rms_error_m, m.whole.rms_error_m), "{}", id.key());
        assert!(same(got.variance_m2, m.whole.variance_m2), "{}", id.key());
        let paper = id.info().paper.unwrap();
        assert_relative_eq!(
            got.rms_residual,
            (m.whole.rms_error_m - paper.rms_error_m) / paper.rms_error_m
        );
    }
    // Friction raises the error of every controller (the direction the paper needs).
    let rough = PlantParameters {
        coulomb_nm: [2.0, 2.0],
        static_ratio: 1.5,
        viscous_scale: 1.0,
    };
    let r = eval.compare(&rough, &ALL).unwrap();
    for (a, b) in c.iter().zip(&r) {
        assert!(b.rms_error_m > a.rms_error_m, "{}", a.controller);
    }
}

#[test]
fn a_calibration_is_deterministic_for_a_seed_and_lowers_the_cost() {
    let exp = short();
    let config = CalibrationConfig {
        seed: 7,
        max_iters: 3,
        ..CalibrationConfig::default()
    };
    let a = calibrate(&exp, &config, &(), &()).unwrap();
    let b = calibrate(&exp, &config, &(), &()).unwrap();
    assert_eq!(a, b);
    let start = fuzzymap_calibrate::cost(
        &Evaluator::new(&exp, &())
            .unwrap()
            .compare(&config.start(), &fuzzymap_calibrate::FITTED)
            .unwrap(),
    );
    assert!(a.fit.cost <= start, "{} > {start}", a.fit.cost);
    assert_eq!(a.sensitivity.jacobian.len(), 6);
    let other = calibrate(&exp, &CalibrationConfig { seed: 8, ..config }, &(), &()).unwrap();
    assert_ne!(other.fit.start, a.fit.start);
}

/// The seed and iteration budget stated in the committed file's header.
fn committed_config() -> CalibrationConfig {
    let line = CALIBRATED.lines().next().unwrap();
    let word = |flag: &str| -> u64 {
        let rest = &line[line.find(flag).unwrap() + flag.len()..];
        rest.split(|c: char| !c.is_ascii_digit())
            .find(|s| !s.is_empty())
            .unwrap()
            .parse()
            .unwrap()
    };
    CalibrationConfig {
        seed: word("--seed "),
        max_iters: word("--max-iters "),
        ..CalibrationConfig::default()
    }
}

fn committed_parameters(exp: &experiment::Experiment) -> PlantParameters {
    let f = exp.sim.plant().friction();
    PlantParameters {
        coulomb_nm: f.coulomb_nm,
        static_ratio: if f.coulomb_nm[0] > 0.0 {
            f.static_nm[0] / f.coulomb_nm[0]
        } else {
            1.0
        },
        viscous_scale: exp.sim.plant().arm().params().mu1 / exp.arm.mu1,
    }
}

#[test]
fn the_committed_file_is_what_calibrate_writes_for_its_parameters() {
    let config = committed_config();
    let committed = experiment::parse(CALIBRATED, "paper-calibrated.toml", None).unwrap();
    let p = committed_parameters(&committed);
    for (v, info) in p.to_vector().iter().zip(&PARAMETERS) {
        assert!(*v >= info.lower && *v <= info.upper, "{} = {v}", info.name);
    }
    let text = calibrated_experiment(PAPER_TOML, experiment::PAPER_SOURCE, &config, &p).unwrap();
    // Same header (command, seed, source), same keys; values equal up to the rounding of
    // F_s / F_c and μ / μ_model.
    let head = |t: &str| t.lines().take(3).collect::<Vec<_>>().join("\n");
    assert_eq!(head(&text), head(CALIBRATED));
    assert_eq!(text.lines().count(), CALIBRATED.lines().count());
    let again = experiment::parse(&text, "rewritten", None).unwrap();
    assert_eq!(again.arm, committed.arm);
    assert_eq!(again.sim.config(), committed.sim.config());
    let (a, b) = (again.sim.plant(), committed.sim.plant());
    for j in 0..2 {
        assert_eq!(
            a.friction().coulomb_nm[j].to_bits(),
            b.friction().coulomb_nm[j].to_bits()
        );
        assert_relative_eq!(
            a.friction().static_nm[j],
            b.friction().static_nm[j],
            max_relative = 1e-14
        );
    }
    assert_relative_eq!(
        a.arm().params().mu2,
        b.arm().params().mu2,
        max_relative = 1e-14
    );
}

/// The full recalibration from the committed seed (two 20 s runs per evaluation, some hundred
/// evaluations: minutes). `cargo test -p fuzzymap-calibrate -- --ignored`.
#[test]
#[ignore]
fn recalibration_from_the_committed_seed_reproduces_the_committed_file() {
    let config = committed_config();
    let exp = experiment::load(None).unwrap();
    let cal = calibrate(&exp, &config, &(), &()).unwrap();
    let text = calibrated_experiment(
        PAPER_TOML,
        experiment::PAPER_SOURCE,
        &config,
        &cal.fit.parameters,
    )
    .unwrap();
    assert_eq!(text, CALIBRATED);
}
