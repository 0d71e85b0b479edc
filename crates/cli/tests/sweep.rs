//! `fuzzymap sweep`: shards merged equal one sweep byte for byte, thread count does not
//! matter, failures are rows, keys the maps depend on are refused.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use serde_json::Value;

use crate::common;

/// Eq. 19 shortened to 1 s, quick map training.
const SHORT: &str = r#"
[trajectory]
kind = "eq19"
duration_s = 1.0

[mapping.jt]
epochs = 3
[mapping.bjinv_lowcost]
epochs = 3
"#;

const VARY: [&str; 6] = [
    "--vary",
    "plant.mass_scale=uniform:0.8:1.2",
    "--vary",
    "plant.coulomb_nm[1]=normal:1:0.5",
    "--vary",
    "plant.noise_seed=seq:1",
];

fn sweep(dir: &Path, out: &str, extra: &[&str], threads: &str) -> Output {
    let exp = dir.join("exp.toml");
    std::fs::write(
        &exp,
        SHORT.to_owned() + "[plant]\ncoulomb_nm = [0.5, 0.5]\n",
    )
    .unwrap();
    Command::new(env!("CARGO_BIN_EXE_fuzzymap"))
        .arg("sweep")
        .arg("--experiment")
        .arg(&exp)
        .args([
            "--runs",
            "7",
            "--seed",
            "11",
            "--controllers",
            "pd,mbt,fmt_lowcost",
        ])
        .args(VARY)
        .arg("--out")
        .arg(dir.join(out))
        .args(extra)
        .env("RAYON_NUM_THREADS", threads)
        .output()
        .unwrap()
}

fn ok(o: &Output) {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

fn read(dir: &Path, out: &str, file: &str) -> Vec<u8> {
    std::fs::read(dir.join(out).join(file)).unwrap()
}

#[test]
fn shards_merged_are_one_sweep_and_threads_do_not_matter() {
    let d = common::scratch("sweep-shards");
    ok(&sweep(&d, "whole", &[], "2"));
    ok(&sweep(&d, "serial", &[], "1"));
    for k in 0..3 {
        ok(&sweep(
            &d,
            &format!("s{k}"),
            &["--shard", &format!("{k}/3")],
            "1",
        ));
    }
    let shard_dirs: Vec<PathBuf> = [2, 0, 1].iter().map(|k| d.join(format!("s{k}"))).collect();
    let m = Command::new(env!("CARGO_BIN_EXE_fuzzymap"))
        .args(["sweep", "merge"])
        .args(&shard_dirs)
        .arg("--out")
        .arg(d.join("merged"))
        .output()
        .unwrap();
    ok(&m);
    for f in ["sweep.csv", "sweep.json", "sweep.html"] {
        assert!(
            read(&d, "whole", f) == read(&d, "merged", f),
            "{f}: merged differs"
        );
        assert!(
            read(&d, "whole", f) == read(&d, "serial", f),
            "{f}: 1 thread differs"
        );
    }
    assert!(read(&d, "whole", "sweep.csv") != read(&d, "s0", "sweep.csv"));
    let csv = String::from_utf8(read(&d, "whole", "sweep.csv")).unwrap();
    // Header, 3 nominal rows, 7 runs × 3 controllers.
    assert_eq!(csv.lines().count(), 1 + 3 + 21);
    assert!(csv.lines().nth(4).unwrap().starts_with("0,pd,ok,"));
    let json: Value = serde_json::from_slice(&read(&d, "whole", "sweep.json")).unwrap();
    let mbt = &json["controllers"][1];
    assert_eq!(mbt["controller"], "mbt");
    assert_eq!(mbt["runs"], 7);
    let s = &mbt["metrics"]["rms_error_m"];
    let (p5, p50, p95, max) = (
        s["p5"].as_f64().unwrap(),
        s["p50"].as_f64().unwrap(),
        s["p95"].as_f64().unwrap(),
        s["max"].as_f64().unwrap(),
    );
    assert!(p5 <= p50 && p50 <= p95 && p95 <= max && p5 > 0.0, "{s}");
    assert!(json["arguments"].get("shard").is_none());
    // A missing shard is refused.
    let m = Command::new(env!("CARGO_BIN_EXE_fuzzymap"))
        .args(["sweep", "merge"])
        .args(&shard_dirs[..2])
        .arg("--out")
        .arg(d.join("partial"))
        .output()
        .unwrap();
    assert!(!m.status.success());
    assert!(String::from_utf8_lossy(&m.stderr).contains("shards missing: 1/3"));
}

fn sweep_args(d: &Path, out: &str, args: &[&str]) -> Output {
    let exp = d.join("exp.toml");
    std::fs::write(&exp, SHORT).unwrap();
    Command::new(env!("CARGO_BIN_EXE_fuzzymap"))
        .arg("sweep")
        .arg("--experiment")
        .arg(&exp)
        .args(args)
        .arg("--out")
        .arg(d.join(out))
        .output()
        .unwrap()
}

#[test]
fn failures_are_rows_with_their_reason() {
    let d = common::scratch("sweep-failures");
    let o = sweep_args(
        &d,
        "out",
        &[
            "--runs",
            "4",
            "--controllers",
            "pd,mbt",
            "--vary",
            "plant.mass_scale=choice:1|-1",
            "--vary",
            "simulation.error_bound_m=choice:0.1|1e-5",
        ],
    );
    ok(&o);
    let csv = String::from_utf8(read(&d, "out", "sweep.csv")).unwrap();
    let runs: Vec<&str> = csv.lines().skip(3).collect();
    assert_eq!(runs.len(), 8);
    for r in &runs {
        let f: Vec<&str> = r.split(',').collect();
        match (f[3], f[4]) {
            ("1", "0.1") => assert_eq!(f[2], "ok", "{r}"),
            ("-1", _) => assert!(f[2] == "invalid" && r.contains("mass_scale"), "{r}"),
            _ => assert!(f[2] == "failed" && r.contains("bound"), "{r}"),
        }
    }
    let json: Value = serde_json::from_slice(&read(&d, "out", "sweep.json")).unwrap();
    let fails = json["controllers"][0]["failures"].as_u64().unwrap();
    let bad = runs
        .iter()
        .filter(|r| r.contains(",pd,") && !r.contains(",ok,"))
        .count();
    assert_eq!(fails, bad as u64);
}

#[test]
fn keys_the_maps_depend_on_and_unknown_keys_are_refused() {
    let d = common::scratch("sweep-refused");
    let o = sweep_args(
        &d,
        "a",
        &[
            "--controllers",
            "mbt,fmt_lowcost",
            "--vary",
            "arm.m1=uniform:10:12",
        ],
    );
    assert!(!o.status.success());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(
        e.contains("arm.m1") && e.contains("trained") && e.contains("fmt_lowcost"),
        "{e}"
    );
    assert!(!d.join("a").join("sweep.csv").exists());
    let o = sweep_args(
        &d,
        "b",
        &["--controllers", "mbt", "--vary", "plant.mass=uniform:1:2"],
    );
    assert!(!o.status.success());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("plant.mass") && e.contains("mass_scale"), "{e}");
    let o = sweep_args(
        &d,
        "c",
        &[
            "--controllers",
            "mbt",
            "--vary",
            "plant.mass_scale=beta:1:2",
        ],
    );
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("uniform:LO:HI"));
}
