//! The robustness section (issue 12, item 4): present only with a sweep, its table and box
//! plots drawn from the sweep, and findings that follow the data (the same code on two sweeps
//! that come out differently states two different answers).

use fuzzymap_report::{render, RobustnessData, SweepController, SweepData};

use crate::synthetic;

/// One controller's sweep: RMS error `nominal` (m) grown by `growth` × the Coulomb sample and
/// `inertia` × the inertia sample over `n` runs; the max error is 2 × the RMS error.
fn controller(key: &str, label: &str, nominal: f64, growth: f64, inertia: f64) -> SweepController {
    let n = 40;
    let coulomb: Vec<f64> = (0..n).map(|i| 2.0 * f64::from(i) / f64::from(n)).collect();
    let scale: Vec<f64> = (0..n)
        .map(|i| 0.8 + 0.4 * f64::from((i * 7) % n) / f64::from(n))
        .collect();
    let rms: Vec<f64> = coulomb
        .iter()
        .zip(&scale)
        .map(|(c, s)| nominal * (1.0 + growth * c + inertia * (s - 1.0)))
        .collect();
    SweepController {
        key: key.into(),
        label: label.into(),
        nominal: vec![Some(nominal), Some(2.0 * nominal)],
        runs: (0..n as usize).collect(),
        values: vec![rms.clone(), rms.iter().map(|v| 2.0 * v).collect()],
        samples: vec![scale, coulomb],
        failures: 0,
    }
}

/// pd, mbt, fmt_lowcost (the synthetic report's controllers); `fmt_growth`: how fast PD+FMT's
/// error grows with the Coulomb level.
fn robustness(fmt_growth: f64) -> RobustnessData {
    robustness_with(2.8e-3, fmt_growth)
}

/// [`robustness`] with PD+FMT's nominal RMS error `fmt_nominal` (m).
fn robustness_with(fmt_nominal: f64, fmt_growth: f64) -> RobustnessData {
    RobustnessData {
        description: "±20 % inertia, 0–2 N·m Coulomb".into(),
        vary: vec![
            "plant.inertia_scale=uniform:0.8:1.2".into(),
            "plant.coulomb_nm[1]=uniform:0:2".into(),
        ],
        runs: 40,
        seed: 3,
        files: "`robustness/sweep.csv`".into(),
        larger_sweep: "fuzzymap sweep --robustness --runs 400 --out DIR".into(),
        sweep: SweepData {
            title: "t".into(),
            arguments: Vec::new(),
            metrics: vec!["rms_error_m".into(), "max_error_m".into()],
            keys: vec!["plant.inertia_scale".into(), "plant.coulomb_nm[1]".into()],
            controllers: vec![
                controller("pd", "PD", 5e-3, 0.0, 0.5),
                controller("mbt", "PD+MBT", 2.8e-3, 0.06, 0.0),
                controller(
                    "fmt_lowcost",
                    "PD+FMT (low cost)",
                    fmt_nominal,
                    fmt_growth,
                    0.0,
                ),
            ],
        },
    }
}

fn markdown_section(fmt_growth: f64) -> String {
    section_of(robustness(fmt_growth))
}

fn section_of(r: RobustnessData) -> String {
    let mut data = synthetic::data();
    data.robustness = Some(r);
    let report = render(&data).unwrap();
    let md = report.markdown;
    let start = md.find("## Robustness").expect("the section");
    let end = md[start..].find("## Mapping").unwrap() + start;
    md[start..end].to_owned()
}

#[test]
fn no_sweep_no_section() {
    let report = render(&synthetic::data()).unwrap();
    assert!(!report.html.contains("id=\"robustness\""));
    assert!(!report.markdown.contains("## Robustness"));
}

#[test]
fn the_section_has_its_table_plots_and_command() {
    let mut data = synthetic::data();
    data.robustness = Some(robustness(0.06));
    let report = render(&data).unwrap();
    let html = &report.html;
    assert!(html.contains("<h2 id=\"robustness\">Robustness: ±20 % inertia, 0–2 N·m Coulomb</h2>"));
    assert!(html.contains("href=\"#robustness\""));
    assert!(html.contains("id=\"tab-robustness\"") && html.contains("id=\"fig-robustness\""));
    assert_eq!(
        html.matches("Box plot of").count(),
        3,
        "RMS and max error, RMS over nominal"
    );
    assert!(html.contains("--runs 400"), "the larger sweep's command");
    assert!(!html.contains("http"), "self-contained");
    // The box plots' text is readable at 1× and on a phone, like every figure's.
    let fig = &html[html.find("id=\"fig-robustness\"").unwrap()..];
    let fig = &fig[..fig.find("</figure>").unwrap()];
    for svg in fig.split("<svg").skip(1) {
        crate::report::check_text_sizes("fig-robustness", &format!("<svg{svg}"), 386.0);
    }
    let md = markdown_section(0.06);
    // PD's row: nominal 5.000 mm, worst 5.000 × (1 + 0.5 × 0.19) mm.
    let pd = md.lines().find(|l| l.starts_with("| PD |")).unwrap();
    assert!(pd.starts_with("| PD | 40 | 0 | 5.000 |"), "{pd}");
    assert!(pd.contains("| 10.000 |"), "max nominal = 2 × RMS: {pd}");
}

#[test]
fn findings_follow_the_data() {
    // PD+FMT's error grows with friction a little slower than PD+MBT's: it keeps PD+MBT's
    // robustness (PD+MBT degrades most).
    let alike = markdown_section(0.055);
    assert!(
        alike.contains("the fuzzy maps keep PD+MBT's robustness"),
        "{alike}"
    );
    assert!(!alike.contains("do not keep"), "{alike}");
    // PD+FMT's error grows five times as fast: it does not, and it degrades most.
    let worse = markdown_section(0.3);
    assert!(
        worse.contains("do not keep PD+MBT's robustness with PD+FMT (low cost)"),
        "{worse}"
    );
    assert!(worse.contains("Degrades most from its nominal rms_error_m: PD+FMT (low cost)"));
    assert!(
        alike.contains("Degrades most from its nominal rms_error_m: PD+MBT"),
        "{alike}"
    );
    // The driving key: the Coulomb level for the model-based laws, the inertia for PD.
    for s in [&alike, &worse] {
        assert!(
            s.contains("plant.coulomb_nm[1] for PD+MBT and PD+FMT (low cost)")
                && s.contains("plant.inertia_scale for PD"),
            "{s}"
        );
    }
    assert_ne!(alike, worse);
    // Robustness is the growth from the nominal error: a PD+FMT 10 % worse to begin with whose
    // error grows as PD+MBT's keeps PD+MBT's robustness although its worst case is worse.
    let offset = section_of(robustness_with(1.1 * 2.8e-3, 0.06));
    assert!(
        offset.contains("the fuzzy maps keep PD+MBT's robustness"),
        "{offset}"
    );
    assert!(
        offset.contains("(worst 3.440 mm, worse than PD+MBT's)"),
        "{offset}"
    );
}
