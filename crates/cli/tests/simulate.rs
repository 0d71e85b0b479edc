//! `fuzzymap simulate`: outputs, ordering, training without `--maps`, clear errors and no
//! half-written files.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use serde_json::Value;

use crate::common;

/// Eq. 19 shortened to 2 s, and quick map training.
const SHORT: &str = r#"
[trajectory]
kind = "eq19"
duration_s = 2.0

[mapping.jt]
epochs = 3
[mapping.bjinv_lowcost]
epochs = 3
[mapping.structured]
epochs = 3
"#;

fn scratch(name: &str) -> PathBuf {
    common::scratch(&format!("simulate-{name}"))
}

fn simulate(dir: &Path, experiment: &str, controller: &str, extra: &[&str]) -> Output {
    let exp = dir.join("exp.toml");
    std::fs::write(&exp, experiment).unwrap();
    Command::new(env!("CARGO_BIN_EXE_fuzzymap"))
        .arg("simulate")
        .args(["--controller", controller, "--experiment"])
        .arg(&exp)
        .arg("--out")
        .arg(dir.join("out"))
        .args(extra)
        .output()
        .unwrap()
}

fn summary(dir: &Path) -> Value {
    let text = std::fs::read_to_string(dir.join("out/summary.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

fn ok(o: &Output) {
    assert!(
        o.status.success(),
        "stdout: {}\nstderr: {}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn pd_writes_log_and_summary_and_mbt_tracks_better() {
    let dir = scratch("pd");
    ok(&simulate(&dir, SHORT, "pd", &[]));
    let log = std::fs::read_to_string(dir.join("out/log.csv")).unwrap();
    let lines: Vec<&str> = log.lines().collect();
    assert_eq!(
        lines[0],
        "t,q1,q2,qd1,qd2,tau1,tau2,x,y,xd,yd,e,ref_x,ref_y,ref_xd,ref_yd,ref_xdd,ref_ydd"
    );
    assert_eq!(lines.len(), 1 + 2001);
    let last: Vec<f64> = lines[2001].split(',').map(|v| v.parse().unwrap()).collect();
    assert_eq!(last.len(), 18);
    assert!((last[0] - 2.0).abs() < 1e-12);
    let s = summary(&dir);
    assert_eq!(s["controller"], "pd");
    for key in ["rms_error_m", "variance_m2", "max_error_m"] {
        assert!(s[key].as_f64().unwrap() > 0.0, "{key}");
        assert!(s["excl"][key].as_f64().unwrap() > 0.0, "excl.{key}");
    }
    for key in ["rms_torque_nm", "peak_torque_nm"] {
        assert_eq!(s[key].as_array().unwrap().len(), 2, "{key}");
        assert_eq!(s["excl"][key].as_array().unwrap().len(), 2, "excl.{key}");
    }
    assert!(s["experiment"]["trajectory"]
        .as_str()
        .unwrap()
        .contains("Eq. 19"));
    // No temporary files are left beside the outputs (only the marker and the lock).
    let mut names: Vec<String> = std::fs::read_dir(dir.join("out"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            ".fuzzymap-lock",
            ".fuzzymap-output",
            "log.csv",
            "summary.json"
        ]
    );

    let mbt_dir = scratch("mbt");
    ok(&simulate(&mbt_dir, SHORT, "mbt", &[]));
    let m = summary(&mbt_dir);
    assert!(
        m["excl"]["rms_error_m"].as_f64().unwrap() < s["excl"]["rms_error_m"].as_f64().unwrap()
    );
}

#[test]
fn fmt_controllers_train_their_maps_without_maps_dir() {
    for c in ["fmt_lowcost", "fmt_structured"] {
        let dir = scratch(c);
        let o = simulate(&dir, SHORT, c, &[]);
        ok(&o);
        assert!(String::from_utf8_lossy(&o.stderr).contains("training"));
        let s = summary(&dir);
        assert_eq!(s["controller"], c);
        assert!(s["rms_error_m"].as_f64().unwrap() < 0.05);
    }
}

#[test]
fn bad_experiment_names_the_key_and_writes_nothing() {
    let dir = scratch("bad");
    let o = simulate(&dir, "[arm]\nm1 = -3.0\n", "pd", &[]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("exp.toml") && err.contains("`arm.m1` = -3"),
        "{err}"
    );
    let o = simulate(&dir, "[simulation]\nsubstepz = 3\n", "pd", &[]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && err.contains("simulation.substepz"),
        "{err}"
    );
    assert!(!dir.join("out").exists());
}

#[test]
fn failed_run_leaves_no_half_written_log() {
    let dir = scratch("diverge");
    let exp = format!("{SHORT}\n[simulation]\nerror_bound_m = 1e-4\n");
    let o = simulate(&dir, &exp, "pd", &[]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("exceeds the bound") && err.contains("t = "),
        "{err}"
    );
    assert!(
        !dir.join("out").exists(),
        "the output directory the failed run created is removed"
    );
    let o = simulate(
        &dir,
        SHORT,
        "fmt_accurate",
        &["--maps", "/nonexistent/maps"],
    );
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("/nonexistent/maps"));
}

#[test]
fn maps_from_fuzzymap_train_give_the_same_run_as_training_in_place() {
    let dir = scratch("maps");
    let exp = dir.join("exp.toml");
    std::fs::write(&exp, SHORT).unwrap();
    let maps = dir.join("maps");
    let o = Command::new(env!("CARGO_BIN_EXE_fuzzymap"))
        .args(["train", "--quiet", "--experiment"])
        .arg(&exp)
        .arg("--out")
        .arg(&maps)
        .output()
        .unwrap();
    ok(&o);
    let with_maps = scratch("maps-loaded");
    ok(&simulate(
        &with_maps,
        SHORT,
        "fmt_lowcost",
        &["--maps", maps.to_str().unwrap()],
    ));
    let trained = scratch("maps-trained");
    ok(&simulate(&trained, SHORT, "fmt_lowcost", &[]));
    let (a, b) = (summary(&with_maps), summary(&trained));
    let (ra, rb) = (
        a["rms_error_m"].as_f64().unwrap(),
        b["rms_error_m"].as_f64().unwrap(),
    );
    assert!((ra - rb).abs() <= 1e-9 * rb, "{ra} vs {rb}");
}

/// Issue 11, item 10: `--maps` with a controller that uses no maps is said, not ignored
/// silently (a warning: scripts may pass one `--maps` to every controller), and the run is
/// the one without it.
#[test]
fn maps_given_to_a_model_based_controller_are_warned_about() {
    let dir = scratch("pd-maps");
    let o = simulate(&dir, SHORT, "pd", &["--maps", "no-such-dir"]);
    ok(&o);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(
        stderr.contains("warning: `--maps no-such-dir` is ignored") && stderr.contains("PD"),
        "{stderr}"
    );
    let plain = scratch("pd-plain");
    let p = simulate(&plain, SHORT, "pd", &[]);
    ok(&p);
    assert!(!String::from_utf8_lossy(&p.stderr).contains("warning"));
    assert_eq!(summary(&dir)["rms_error_m"], summary(&plain)["rms_error_m"]);
}

/// The controller values are the simulated rows of the experiment's controller table.
#[test]
fn controller_values_come_from_the_table() {
    let dir = scratch("bad-controller");
    let o = simulate(&dir, SHORT, "fmt", &[]);
    assert!(!o.status.success());
    let stderr = String::from_utf8_lossy(&o.stderr);
    for c in fuzzymap_experiment::CONTROLLERS
        .iter()
        .filter(|c| c.simulated)
    {
        assert!(stderr.contains(c.key), "{} not offered: {stderr}", c.key);
    }
}
