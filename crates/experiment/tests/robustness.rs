//! `[robustness]` (issue 12, item 4): the perturbations as sweep distributions, centred on the
//! experiment's plant, and every validation error with its key, value and what is expected.

use fuzzymap_experiment::{
    parse, parse_with_overrides, sweep_overrides, ControllerId, Distribution, ExperimentError,
    OverrideValue, PAPER_TOML,
};

/// The committed calibration (fitted Coulomb and Stribeck friction).
const CALIBRATED: &str = include_str!("../../../experiments/paper-calibrated.toml");

/// A plant with Coulomb friction on both joints and no [robustness] yet.
const PLANT: &str = "[plant]\ncoulomb_nm = [0.0, 0.0]\n";

fn invalid(text: &str) -> (String, String, String) {
    let mut e = parse(text, "t.toml", None).expect_err(text);
    loop {
        e = match e {
            ExperimentError::InFile { cause, .. } | ExperimentError::Context { cause, .. } => {
                *cause
            }
            ExperimentError::Invalid {
                key,
                value,
                expected,
            } => return (key, value, expected),
            other => panic!("{text}: not an invalid value: {other}"),
        }
    }
}

#[test]
fn the_papers_table_is_the_readme_sweep() {
    let exp = parse(PAPER_TOML, "paper.toml", None).unwrap();
    let r = exp.robustness.expect("paper.toml has [robustness]");
    assert_eq!((r.runs, r.seed), (120, 1));
    assert_eq!(r.controllers, ControllerId::simulated().collect::<Vec<_>>());
    let texts: Vec<&str> = r.vary.iter().map(|v| v.text.as_str()).collect();
    assert_eq!(
        texts,
        [
            "plant.mass_scale=uniform:0.8:1.2",
            "plant.inertia_scale=uniform:0.8:1.2",
            "plant.coulomb_nm[0]=uniform:0:2",
            "plant.coulomb_nm[1]=uniform:0:2",
        ]
    );
    assert!(r.vary.iter().all(|v| v.followers.is_empty()));
    assert_eq!(
        r.description(),
        "±20 % mass and inertia, 0–2 N·m Coulomb per joint"
    );
}

#[test]
fn a_calibrated_plant_is_the_centre_and_static_friction_follows() {
    let exp = parse(CALIBRATED, "paper-calibrated.toml", None).unwrap();
    let f = *exp.sim.plant().friction();
    let r = exp
        .robustness
        .expect("the calibrated file has [robustness]");
    for j in 0..2 {
        let v = &r.vary[2 + j];
        let Distribution::Uniform { lo, hi } = v.dist else {
            panic!("{v:?}")
        };
        let c = f.coulomb_nm[j];
        assert!(c > 0.0);
        // Width 2 N m kept, centred on the fitted F_c unless that would reach below 0.
        assert!((hi - lo - 2.0).abs() < 1e-12, "{lo} {hi}");
        assert!(lo >= 0.0);
        if c >= 1.0 {
            assert!(((lo + hi) / 2.0 - c).abs() < 1e-12, "{lo} {hi} about {c}");
        } else {
            assert_eq!(lo.to_bits(), 0.0_f64.to_bits());
        }
        assert_eq!(v.followers.len(), 1);
        assert_eq!(v.followers[0].key, format!("plant.static_friction_nm[{j}]"));
    }
    // In every run, F_s / F_c stays the calibration's and the run's plant loads.
    for run in 0..5 {
        let o = sweep_overrides(&r.vary, r.seed, run);
        let e = parse_with_overrides(&r.text, "c.toml", None, &o).unwrap();
        let g = e.sim.plant().friction();
        for j in 0..2 {
            let ratio = g.static_nm[j] / g.coulomb_nm[j];
            let want = f.static_nm[j] / f.coulomb_nm[j];
            assert!((ratio - want).abs() < 1e-12, "{ratio} {want}");
            let OverrideValue::Float(x) = o[2 + 2 * j].value else {
                panic!("{o:?}")
            };
            assert_eq!(g.coulomb_nm[j].to_bits(), x.to_bits());
        }
    }
    assert!(r.description().contains(" / "), "{}", r.description());
}

#[test]
fn scales_are_centred_on_the_plants_scale() {
    let text =
        "[plant]\nmass_scale = 1.5\n[robustness]\nruns = 2\nmass_scale = \"uniform:0.8:1.2\"\n";
    let r = parse(text, "t.toml", None).unwrap().robustness.unwrap();
    let Distribution::Uniform { lo, hi } = r.vary[0].dist else {
        panic!("{:?}", r.vary[0])
    };
    assert!(
        (lo - 1.2).abs() < 1e-12 && (hi - 1.8).abs() < 1e-12,
        "{lo} {hi}"
    );
    assert_eq!(r.description(), "× 1.2–1.8 mass");
}

#[test]
fn a_friction_free_joint_keeps_the_interval_as_written() {
    let text = format!("{PLANT}[robustness]\nruns = 3\ncoulomb_nm = \"uniform:0.5:1.5\"\n");
    let r = parse(&text, "t.toml", None).unwrap().robustness.unwrap();
    assert_eq!(r.vary[0].text, "plant.coulomb_nm[0]=uniform:0.5:1.5");
    assert_eq!(r.description(), "0.5–1.5 N·m Coulomb per joint");
}

#[test]
fn every_bad_table_names_its_key_value_and_expectation() {
    let table = |body: &str| format!("{PLANT}[robustness]\n{body}\n");
    let cases: [(&str, &str, &str, &str); 12] = [
        (
            "mass_scale = \"uniform:0.8:1.2\"",
            "robustness.runs",
            "absent",
            "number of runs",
        ),
        (
            "runs = 0\nmass_scale = \"uniform:0.8:1.2\"",
            "robustness.runs",
            "0",
            "1 … 10000",
        ),
        (
            "runs = 20000\nmass_scale = \"uniform:0.8:1.2\"",
            "robustness.runs",
            "20000",
            "fuzzymap sweep",
        ),
        (
            "runs = 2",
            "robustness",
            "no perturbation",
            "mass_scale, inertia_scale, coulomb_nm",
        ),
        (
            "runs = 2\nmass_scale = \"uniform:-1:1\"",
            "robustness.mass_scale",
            "uniform:-1:1",
            "factor > 0",
        ),
        (
            "runs = 2\ninertia_scale = \"choice:1|2\"",
            "robustness.inertia_scale",
            "choice:1|2",
            "factor > 0",
        ),
        (
            "runs = 2\nmass_scale = \"uniform:2:1\"",
            "robustness.mass_scale",
            "uniform:2:1",
            "LO ≤ HI",
        ),
        (
            "runs = 2\nmass_scale = \"gauss:1\"",
            "robustness.mass_scale",
            "gauss:1",
            "uniform:LO:HI",
        ),
        (
            "runs = 2\ncoulomb_nm = \"normal:1:0.5\"",
            "robustness.coulomb_nm",
            "normal:1:0.5",
            "0 ≤ LO ≤ HI",
        ),
        (
            "runs = 2\ncoulomb_nm = \"uniform:-1:1\"",
            "robustness.coulomb_nm",
            "uniform:-1:1",
            "0 ≤ LO ≤ HI",
        ),
        (
            "runs = 2\ncoulomb_nm = \"uniform:0:2\"\ncontrollers = [\"pd\", \"pd\"]",
            "robustness.controllers",
            "`pd`",
            "distinct controllers",
        ),
        (
            "runs = 2\ncoulomb_nm = \"uniform:0:2\"\ncontrollers = [\"lqr\"]",
            "robustness.controllers",
            "`lqr`",
            "pd, mbt",
        ),
    ];
    for (body, key, value, expected) in cases {
        let (k, v, e) = invalid(&table(body));
        assert_eq!(k, key, "{body}");
        assert_eq!(v, value, "{body}");
        assert!(e.contains(expected), "{body}: {e}");
    }
    let (k, v, e) = invalid(&table(
        "runs = 2\ncoulomb_nm = \"uniform:0:2\"\ncontrollers = []",
    ));
    assert_eq!((k.as_str(), v.as_str()), ("robustness.controllers", "[]"));
    assert!(e.contains("distinct controllers"), "{e}");
    // Coulomb varied per element: the array must be in the file.
    let (k, _, e) = invalid("[robustness]\nruns = 2\ncoulomb_nm = \"uniform:0:2\"\n");
    assert_eq!(k, "robustness.coulomb_nm");
    assert!(e.contains("plant.coulomb_nm = [F1, F2]"), "{e}");
    // An unknown key is a TOML error with its key path.
    let e = parse(&table("runs = 2\nwind = 3"), "t.toml", None).unwrap_err();
    assert_eq!(e.location().key, Some("robustness.wind"), "{e}");
}
