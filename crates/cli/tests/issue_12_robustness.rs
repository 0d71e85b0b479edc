//! Issue 12, item 4: `reproduce` with a `[robustness]` table runs its sweep, writes
//! `robustness/sweep.csv` and `sweep.json` exactly as `fuzzymap sweep --robustness` does, and
//! the report states the answer; summary.json does not change.

use std::path::Path;
use std::process::{Command, Output};

use serde_json::Value;

use crate::common::scratch;
use crate::ideal_plant::SHORT;

/// A friction plant (Coulomb and Stribeck, as calibrated).
const PLANT: &str = "[plant]\ncoulomb_nm = [1.5, 0.5]\nstatic_friction_nm = [2.25, 1.0]\n";

const TABLE: &str = r#"
[robustness]
runs = 4
seed = 5
controllers = ["pd", "mbt", "fmt_lowcost"]
mass_scale = "uniform:0.8:1.2"
coulomb_nm = "uniform:0:2"
"#;

fn fuzzymap(args: &[&str], exp: &Path, out: &Path) -> Output {
    let o = Command::new(env!("CARGO_BIN_EXE_fuzzymap"))
        .args(args)
        .arg("--experiment")
        .arg(exp)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    o
}

#[test]
fn reproduce_answers_the_robustness_question_from_its_sweep() {
    let dir = scratch("issue_12_robustness");
    let (with, without) = (dir.join("with.toml"), dir.join("without.toml"));
    std::fs::write(&with, format!("{SHORT}{PLANT}{TABLE}")).unwrap();
    std::fs::write(&without, format!("{SHORT}{PLANT}")).unwrap();
    fuzzymap(&["reproduce"], &with, &dir.join("a"));
    fuzzymap(&["reproduce"], &without, &dir.join("b"));
    let read = |p: &str| std::fs::read_to_string(dir.join(p)).unwrap();

    // The sweep's files: a nominal row per controller, then 4 runs × 3 controllers.
    let csv = read("a/robustness/sweep.csv");
    assert_eq!(csv.lines().count(), 1 + 3 + 4 * 3, "{csv}");
    assert!(csv.lines().next().unwrap().starts_with(
        "run,controller,status,plant.mass_scale,plant.coulomb_nm[0],plant.coulomb_nm[1],"
    ));
    let json: Value = serde_json::from_str(&read("a/robustness/sweep.json")).unwrap();
    let follow = json["arguments"]["follow"].as_array().unwrap();
    assert_eq!(
        follow.len(),
        2,
        "F_s follows F_c on both joints: {follow:?}"
    );
    // Joint 1 is centred on its 1.5 N m, joint 2's interval moves up to start at 0.
    assert_eq!(
        json["arguments"]["vary"],
        serde_json::json!([
            "plant.mass_scale=uniform:0.8:1.2",
            "plant.coulomb_nm[0]=uniform:0.5:2.5",
            "plant.coulomb_nm[1]=uniform:0:2"
        ])
    );
    assert!(!dir.join("b/robustness").exists(), "no table, no sweep");

    // summary.json is the same with and without the table (but for the source's name).
    let summary = |p: &str| {
        let mut v: Value = serde_json::from_str(&read(p)).unwrap();
        v["experiment"]["source"] = Value::Null;
        v
    };
    assert_eq!(summary("a/summary.json"), summary("b/summary.json"));

    // The report's section, its numbers those of sweep.json.
    let md = read("a/report.md");
    assert!(
        md.contains("## Robustness: ±20 % mass, 0.5–2.5 / 0–2 N·m Coulomb"),
        "{md}"
    );
    assert!(md.contains("4 Monte-Carlo runs (seed 5)"), "{md}");
    let mbt = &json["controllers"][1];
    assert_eq!(mbt["controller"], "mbt");
    let worst = format!(
        "{:.3}",
        mbt["metrics"]["rms_error_m"]["max"].as_f64().unwrap() * 1e3
    );
    let section = &md[md.find("## Robustness").unwrap()..];
    let row = section
        .lines()
        .find(|l| l.starts_with("| PD+MBT |"))
        .unwrap();
    assert!(row.contains(&format!("| {worst} |")), "{row} lacks {worst}");
    assert!(read("a/report.html").contains("<h2 id=\"robustness\">"));
    assert!(!read("b/report.html").contains("<h2 id=\"robustness\">"));

    // `fuzzymap sweep --robustness` writes the same files, byte for byte.
    let cmd = "sweep --robustness --runs 4 --seed 5 --controllers pd,mbt,fmt_lowcost";
    assert!(
        section.contains("--runs 40 --seed 5 --controllers pd,mbt,fmt_lowcost"),
        "a larger sweep: {section}"
    );
    let args: Vec<&str> = cmd.split(' ').collect();
    fuzzymap(&args, &with, &dir.join("s"));
    for f in ["sweep.csv", "sweep.json"] {
        assert_eq!(
            read(&format!("s/{f}")),
            read(&format!("a/robustness/{f}")),
            "{f}"
        );
    }
}
