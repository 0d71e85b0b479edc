//! Issue 14: PD+FMT for the 6-joint UR5 pose task on the `reproduce --experiment` path, with a
//! small budget (the shipped `experiments/ur5-pose.toml` with 3 points per joint, 2 epochs and
//! a 1 s run): the maps train, §4's margins are reported and PD+FMT is simulated.

use std::path::Path;
use std::process::Command;

use serde_json::Value;

use crate::common::scratch;

#[test]
fn ur5_pose_pd_fmt_trains_and_runs_on_the_reproduce_path() {
    let dir = scratch("issue14-ur5-pose-fmt");
    let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let urdf = repo.join("experiments/urdf/ur5_robot.urdf");
    let text = std::fs::read_to_string(repo.join("experiments/ur5-pose.toml"))
        .unwrap()
        .replace(
            "urdf = \"urdf/ur5_robot.urdf\"",
            &format!("urdf = {:?}", urdf.display().to_string()),
        )
        .replace("duration_s = 20.0", "duration_s = 1.0")
        .replace("epochs = 10", "epochs = 2")
        .replace("points_per_joint = 4", "points_per_joint = 3");
    assert!(text.contains("joint_sums = true") && text.contains("epochs = 2"));
    std::fs::write(dir.join("pose.toml"), text).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_fuzzymap"))
        .args(["reproduce", "--experiment"])
        .arg(dir.join("pose.toml"))
        .arg("--out")
        .arg(dir.join("out"))
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let read = |f: &str| -> Value {
        serde_json::from_str(&std::fs::read_to_string(dir.join("out").join(f)).unwrap()).unwrap()
    };
    let summary = read("summary.json");
    let fmt = &summary["controllers"]["fmt"];
    assert_eq!(fmt["samples"], 1001, "{fmt}");
    let rms = fmt["whole"]["rms_error_m"].as_f64().unwrap();
    assert!(rms < 1e-3, "PD+FMT RMS {rms} m");
    let maps = read("fmt/maps.json");
    assert_eq!(maps["structured"], true);
    for m in ["jt", "bjinv"] {
        for set in ["margins", "trajectory_margins"] {
            let eig = maps[set][m]["min_eig"].as_f64().unwrap();
            assert!(eig.is_finite(), "{set} {m}");
            assert_eq!(maps[set][m]["holds"], eig > 0.0);
        }
    }
    // The dependence analysis saves on the 6-joint set, and some element takes a joint sum.
    let (s, u) = (&maps["step_cost"], &maps["unreduced_step_cost"]);
    for k in ["rules", "params", "flops"] {
        assert!(s[k].as_u64() < u[k].as_u64(), "{k}: {s} {u}");
    }
    let elements = maps["elements"].as_object().unwrap();
    assert!(elements.values().any(|e| e["inputs"]
        .as_array()
        .unwrap()
        .iter()
        .any(|i| i.as_str().unwrap().contains('+'))));
    let report = std::fs::read_to_string(dir.join("out/report.md")).unwrap();
    assert!(report.contains("Dependence analysis"), "{report}");
    assert!(report.contains("§4 margins"), "{report}");
}
