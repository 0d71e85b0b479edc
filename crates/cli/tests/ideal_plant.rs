//! `fuzzymap reproduce` with a non-ideal plant also runs the ideal one (every `[plant]` key at
//! its default) and shows both beside the paper's; with the ideal plant it does not.

use std::path::Path;
use std::process::Command;

use serde_json::Value;

use crate::common::scratch;

/// A short experiment: 2 s of Eq. 19 and 2 training epochs per map.
pub(crate) const SHORT: &str = r#"
[trajectory]
kind = "eq19"
duration_s = 2.0

[mapping.jt]
epochs = 2
[mapping.jt_2d]
epochs = 2
[mapping.bjinv_accurate]
epochs = 2
[mapping.bjinv_lowcost]
epochs = 2
[mapping.structured]
epochs = 2
"#;

/// Runs `reproduce` on `experiment`; returns summary.json, report.md and stdout.
fn reproduce(dir: &Path, experiment: &str) -> (Value, String, String) {
    let exp = dir.join("exp.toml");
    std::fs::write(&exp, experiment).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_fuzzymap"))
        .args(["reproduce", "--experiment"])
        .arg(&exp)
        .arg("--out")
        .arg(dir.join("out"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let read = |f: &str| std::fs::read_to_string(dir.join("out").join(f)).unwrap();
    (
        serde_json::from_str(&read("summary.json")).unwrap(),
        read("report.md"),
        String::from_utf8(out.stdout).unwrap(),
    )
}

const CAPTION: &str = "beside the ideal plant";

#[test]
fn a_non_ideal_plant_is_shown_beside_the_ideal_one_with_the_ideal_runs_numbers() {
    let (ideal, ideal_md, ideal_stdout) = reproduce(&scratch("ideal-plant-a"), SHORT);
    assert!(ideal.get("ideal_plant").is_none());
    assert!(!ideal_md.contains(CAPTION) && !ideal_stdout.contains(CAPTION));

    let friction = format!("{SHORT}\n[plant]\ncoulomb_nm = [1.5, 0.8]\nmass_scale = 1.1\n");
    let (real, md, stdout) = reproduce(&scratch("ideal-plant-b"), &friction);
    // The ideal-plant runs are the ideal experiment's runs, to the bit.
    assert_eq!(real["ideal_plant"]["controllers"], ideal["controllers"]);
    assert_ne!(real["controllers"], ideal["controllers"]);
    let rms = |s: &Value, k: &str| s["controllers"][k]["rms_error_m"].as_f64().unwrap() * 1e3;
    let row = format!(
        "| PD | {:.3} | {} | {:.3} |",
        rms(&real, "pd"),
        deviation(rms(&real, "pd")),
        rms(&ideal, "pd")
    );
    for text in [&md, &stdout] {
        assert!(text.contains(CAPTION), "{text}");
        assert!(text.contains(&row), "no row {row} in\n{text}");
    }
    assert!(md.contains("on the ideal plant (the largest relative deviation"));
}

/// The paper's PD RMS error is 6.01 mm (§6.1); the relative deviation from it (%).
fn deviation(rms_mm: f64) -> String {
    let paper = fuzzymap_experiment::PAPER_TRACKING
        .iter()
        .find(|p| p.label == "PD")
        .map(|p| p.rms_error_m * 1e3)
        .unwrap();
    format!("{:+.1}", (rms_mm - paper) / paper * 100.0)
}
