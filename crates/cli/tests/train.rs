//! `fuzzymap train` and `fuzzymap stability`: files written, reported numbers equal to what the
//! written `.fis` files do (recomputed here independently), exit codes.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use fuzzymap_arm::{Arm, ArmParams, Elbow};
use fuzzymap_fis::{read_fis_file, write_fis, Consequent, NoFirePolicy};

fn fuzzymap(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fuzzymap"))
        .args(args)
        .output()
        .unwrap()
}

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("fuzzymap-cli-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// Max |fis − exact| of `DIR/<setup>/<element>.fis` over the paper's 91 × 51 evaluation grid
/// (angle 0–90°, radius 0.295–0.495 m, edges included), computed from the arm directly.
fn max_error(dir: &Path, setup: &str, element: &str) -> f64 {
    let arm = Arm::new(ArmParams::table1()).unwrap();
    let (fis, _) = read_fis_file(dir.join(setup).join(format!("{element}.fis"))).unwrap();
    let (r, c) = match element {
        "11" => (0, 0),
        "12" => (0, 1),
        "21" => (1, 0),
        _ => (1, 1),
    };
    let mut max: f64 = 0.0;
    for i in 0..91 {
        for k in 0..51 {
            let angle = if i == 90 {
                core::f64::consts::FRAC_PI_2
            } else {
                core::f64::consts::FRAC_PI_2 * f64::from(i) / 90.0
            };
            let radius = if k == 50 {
                0.495
            } else {
                0.295 + 0.2 * f64::from(k) / 50.0
            };
            let q = arm
                .inverse_kinematics(
                    [radius * angle.cos(), radius * angle.sin()],
                    Elbow::Positive,
                )
                .unwrap();
            let exact = if setup.starts_with("jt") {
                arm.jacobian(q).transpose().at(r, c)
            } else {
                arm.b_jinv(q).unwrap().at(r, c)
            };
            let x = if fis.inputs.len() == 1 {
                vec![angle]
            } else {
                vec![angle, radius]
            };
            let mut y = [0.0];
            fis.evaluate(&x, &mut y, NoFirePolicy::Midpoint).unwrap();
            max = max.max((y[0] - exact).abs());
        }
    }
    max
}

#[test]
fn train_writes_maps_whose_errors_are_reported() {
    let dir = temp_dir("train");
    let out = fuzzymap(&["train", "--out", dir.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("Table 5") && text.contains("psi1"), "{text}");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("mapping.json")).unwrap()).unwrap();
    for setup in ["jt", "jt_2d", "bjinv_accurate", "bjinv_lowcost"] {
        for el in ["11", "12", "21", "22"] {
            let reported = json[setup][el]["max_abs_error"].as_f64().unwrap();
            let recomputed = max_error(&dir, setup, el);
            assert!(
                (reported - recomputed).abs() <= 1e-12 * (1.0 + recomputed),
                "{setup}/{el}: reported {reported}, the file does {recomputed}"
            );
            for key in ["rms_error", "max_rel_error", "rms_rel_error"] {
                assert!(json[setup][el][key].as_f64().unwrap() >= 0.0);
            }
        }
    }
    for el in ["kt21", "kt22", "bk11", "bk12", "bk21", "bk22"] {
        assert!(dir.join("structured").join(format!("{el}.fis")).is_file());
        assert!(json["structured"][el]["max_abs_error"].as_f64().unwrap() >= 0.0);
    }
    assert!(json["stability"]["jt"]["psi2_min_eig"].as_f64().unwrap() > 0.0);
    assert!(
        json["stability"]["bjinv_lowcost"]["psi1_min_eig"]
            .as_f64()
            .unwrap()
            > 0.0
    );
    assert_eq!(
        json["stability"]["bjinv_accurate"]["worst"]
            .as_array()
            .unwrap()
            .len(),
        2
    );
    assert!(json["stability"]["structured"]["trajectory"]["psi1_min_eig"].is_number());

    // `stability` on the same directory agrees and exits 0.
    let out = fuzzymap(&["stability", "--maps", dir.to_str().unwrap(), "--json"]);
    assert_eq!(out.status.code(), Some(0));
    let again: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(again, json);

    // Negated Jᵀ maps: I + Ψ2 = −I, the precondition fails, exit code 1.
    for el in ["11", "12", "21", "22"] {
        let path = dir.join("jt").join(format!("{el}.fis"));
        let (mut fis, _) = read_fis_file(&path).unwrap();
        for t in &mut fis.outputs[0].terms {
            if let Consequent::Constant(c) = &mut t.consequent {
                *c = -*c;
            }
        }
        std::fs::write(&path, write_fis(&fis)).unwrap();
    }
    let out = fuzzymap(&["stability", "--maps", dir.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stdout).contains("VIOLATED"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_inputs_are_errors_naming_the_cause() {
    let dir = temp_dir("bad");
    std::fs::create_dir_all(&dir).unwrap();
    let exp = dir.join("exp.toml");
    std::fs::write(&exp, "[mapping.jt]\nmfs = [1]\n").unwrap();
    let out = fuzzymap(&[
        "train",
        "--experiment",
        exp.to_str().unwrap(),
        "--out",
        dir.join("out").to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("jt"));
    let out = fuzzymap(&["stability", "--maps", dir.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no map set"));
    let _ = std::fs::remove_dir_all(&dir);
}
