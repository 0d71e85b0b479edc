//! Issue 14: adding a new arm is a URDF and an experiment file, no code — a 3-joint arm from a
//! test fixture (`tests/data/elbow3.urdf`) runs `reproduce --experiment` end to end.

use std::process::Command;

use serde_json::Value;

use crate::common::scratch;

const EXPERIMENT: &str = r#"
[arm]
urdf = "elbow3.urdf"
tool = "tool"
task = "position"
gravity = [0.0, 0.0, -9.81]
[arm.drives.elbow]
viscous_nm_s_rad = 0.2

[controllers]
pd = { kp = 2000.0, kd = 20.0 }
mbt = { kp = 100.0, kd = 20.0 }
full = { kp = 100.0, kd = 20.0 }

[trajectory]
kind = "line"
start = [0.55, 0.0, 0.15]
end = [0.45, 0.15, 0.25]
move_time_s = 1.0
duration_s = 1.2

[simulation]
initial_q_guess_rad = [0.0, -0.5, 1.0]
"#;

#[test]
fn a_new_arm_needs_only_a_urdf_and_an_experiment_file() {
    let dir = scratch("issue14-any-arm");
    std::fs::copy(
        concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/elbow3.urdf"),
        dir.join("elbow3.urdf"),
    )
    .unwrap();
    std::fs::write(dir.join("elbow3.toml"), EXPERIMENT).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_fuzzymap"))
        .args(["reproduce", "--experiment"])
        .arg(dir.join("elbow3.toml"))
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
    assert!(
        stdout.contains("3 joints (yaw, shoulder, elbow)"),
        "{stdout}"
    );
    assert!(stdout.contains("min |det J|"), "{stdout}");

    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("out/summary.json")).unwrap())
            .unwrap();
    let rms = |c: &str| {
        summary["controllers"][c]["whole"]["rms_error_m"]
            .as_f64()
            .unwrap()
    };
    for c in ["pd", "mbt_no_g", "mbt", "full", "fmt"] {
        assert_eq!(summary["controllers"][c]["samples"], 1201, "{c}");
        let log = std::fs::read_to_string(dir.join("out").join(c).join("log.csv")).unwrap();
        let mut lines = log.lines();
        assert_eq!(
            lines.next(),
            Some(
                "t,q1,q2,q3,qd1,qd2,qd3,tau1,tau2,tau3,x,y,z,xd,yd,zd,e,ref_x,ref_y,ref_z,\
                 ref_xd,ref_yd,ref_zd,ref_xdd,ref_ydd,ref_zdd"
            ),
            "{c}"
        );
        assert_eq!(lines.count(), 1201, "{c}");
    }
    // Gravity acts: the exact g term must pay, and the complete law track best.
    assert!(rms("mbt") < 0.5 * rms("mbt_no_g"), "{summary}");
    assert!(
        rms("mbt") < rms("pd") && rms("full") <= rms("mbt"),
        "{summary}"
    );
    assert!(
        rms("fmt") < 0.5 * rms("mbt_no_g"),
        "PD+FMT maps g too: {summary}"
    );
    assert!(summary["conditioning"]["max_condition"].as_f64().unwrap() < 100.0);
    let html = std::fs::read_to_string(dir.join("out/report.html")).unwrap();
    assert!(html.contains("Torque of elbow") && html.contains("z error"));
    // PD+FMT ran, so its mapping errors along the path are drawn (Jᵀ, B J⁻¹ and the mapped g).
    assert!(
        html.contains("Mapping errors along the path"),
        "map-error figure"
    );
    assert!(html.contains("Largest: Jᵀ ") && html.contains("; g "));
}

#[test]
fn a_redundant_or_unknown_tool_experiment_is_refused_before_any_output() {
    let dir = scratch("issue14-refused");
    std::fs::copy(
        concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/elbow3.urdf"),
        dir.join("elbow3.urdf"),
    )
    .unwrap();
    std::fs::write(
        dir.join("bad.toml"),
        EXPERIMENT.replace("tool = \"tool\"", "tool = \"gripper\""),
    )
    .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_fuzzymap"))
        .args(["reproduce", "--experiment"])
        .arg(dir.join("bad.toml"))
        .arg("--out")
        .arg(dir.join("out"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("bad.toml") && err.contains("gripper"), "{err}");
    assert!(!dir.join("out/summary.json").exists());
}
