//! `fuzzymap reproduce` end to end on a short experiment: every output is there, with the
//! keys of issue 5's summary.json, and the controllers keep the paper's ordering.

use std::path::Path;
use std::process::Command;

use serde_json::Value;

use crate::common::scratch;

/// The paper's experiment, shortened: 3 s of Eq. 19 and 3 training epochs per map.
const SHORT: &str = r#"
[trajectory]
kind = "eq19"
duration_s = 3.0

[mapping.jt]
epochs = 3
[mapping.jt_2d]
epochs = 3
[mapping.bjinv_accurate]
epochs = 3
[mapping.bjinv_lowcost]
epochs = 3
[mapping.structured]
epochs = 3
"#;

const CONTROLLERS: [&str; 6] = [
    "pd",
    "mbt",
    "fmt_lowcost",
    "fmt_accurate",
    "fmt_structured",
    "full",
];

fn reproduce(dir: &Path, experiment: &str) -> std::process::Output {
    reproduce_with(dir, experiment, &[])
}

fn reproduce_with(dir: &Path, experiment: &str, args: &[&str]) -> std::process::Output {
    let exp = dir.join("short.toml");
    std::fs::write(&exp, experiment).unwrap();
    Command::new(env!("CARGO_BIN_EXE_fuzzymap"))
        .arg("reproduce")
        .arg("--experiment")
        .arg(&exp)
        .arg("--out")
        .arg(dir.join("out"))
        .args(args)
        .output()
        .unwrap()
}

/// The reader's fixture: a real `cargo run -p xtask -- embedded` output.
fn embedded_fixture() -> String {
    concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../experiment/tests/data/embedded.json"
    )
    .to_owned()
}

fn rms(summary: &Value, controller: &str) -> f64 {
    summary["controllers"][controller]["rms_error_m"]
        .as_f64()
        .unwrap()
}

#[test]
fn short_run_writes_every_output_in_order() {
    let dir = scratch("reproduce_short");
    let o = reproduce_with(&dir, SHORT, &["--embedded", &embedded_fixture()]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "stderr: {stderr}");
    assert!(stderr.contains("training"), "progress on stderr: {stderr}");

    let out = dir.join("out");
    for f in [
        "summary.json",
        "report.html",
        "report.md",
        "maps/mapping.json",
    ] {
        assert!(out.join(f).is_file(), "missing {f}");
    }
    for s in ["jt", "jt_2d", "bjinv_accurate", "bjinv_lowcost"] {
        for e in ["11", "12", "21", "22"] {
            assert!(out.join(format!("maps/{s}/{e}.fis")).is_file(), "{s}/{e}");
        }
    }
    for e in ["kt21", "kt22", "bk11", "bk12", "bk21", "bk22"] {
        assert!(
            out.join(format!("maps/structured/{e}.fis")).is_file(),
            "{e}"
        );
    }
    for c in CONTROLLERS {
        let log = std::fs::read_to_string(out.join(c).join("log.csv")).unwrap();
        let mut lines = log.lines();
        assert_eq!(
            lines.next(),
            Some("t,q1,q2,qd1,qd2,tau1,tau2,x,y,xd,yd,e,ref_x,ref_y,ref_xd,ref_yd,ref_xdd,ref_ydd")
        );
        assert_eq!(lines.count(), 3001, "{c}: one row per ms over 3 s");
    }

    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    for k in ["experiment", "controllers", "maps", "stability"] {
        assert!(summary.get(k).is_some(), "summary.json lacks {k}");
    }
    for c in CONTROLLERS {
        let m = &summary["controllers"][c];
        for w in [m, &m["excl"]] {
            for k in ["rms_error_m", "variance_m2", "max_error_m"] {
                assert!(w[k].as_f64().is_some_and(f64::is_finite), "{c}.{k}");
            }
            for k in ["rms_torque_nm", "peak_torque_nm"] {
                assert_eq!(w[k].as_array().map(Vec::len), Some(2), "{c}.{k}");
            }
        }
    }
    stdout_table_is_the_summary_beside_the_papers(&String::from_utf8_lossy(&o.stdout), &summary);
    assert!(summary["maps"]["jt"]["11"]["max_abs_error"].is_number());
    assert!(summary["maps"].get("stability").is_none());
    assert!(summary["stability"]["bjinv_lowcost"].is_object());

    // The paper's ordering: PD+MBT tracks better than PD, and so do the fuzzy versions.
    let pd = rms(&summary, "pd");
    assert!(
        rms(&summary, "mbt") < pd,
        "mbt {} vs pd {pd}",
        rms(&summary, "mbt")
    );
    assert!(rms(&summary, "fmt_lowcost") < pd);
    assert!(rms(&summary, "full") < rms(&summary, "mbt"));

    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    for id in [
        "fig4",
        "fig5",
        "fig6",
        "fig7",
        "fig8",
        "fig9",
        "fig10",
        "tab-tracking",
    ] {
        assert!(html.contains(&format!("id=\"{id}\"")), "report lacks {id}");
    }
    assert!(!html.contains("http"));
    // `--embedded`: the load section shows the measured Cortex-M tables and the verdict, and
    // the x86 remarks no longer carry the assumed-cycle estimates.
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    for (text, what) in [(&html, "html"), (&md, "md")] {
        for needle in [
            "One controller step (f32) on cortex-m4f",
            "One controller step (f32) on cortex-m0",
            "PD+FMT structured on cortex-m0, mean cycles per step:",
        ] {
            assert!(text.contains(needle), "report.{what} lacks {needle:?}");
        }
        assert!(!text.contains("assumed cycle"), "report.{what}");
    }
    assert!(html.contains("id=\"tab-load-cortex-m0\""));
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with('.'))
        .collect();
    assert!(
        leftovers.is_empty(),
        "temporary directories left: {leftovers:?}"
    );
}

/// The results table on stdout shows this run's summary.json numbers (not numbers of its
/// own), and beside them the paper's from the experiment crate's one table (itself checked
/// against the paper's text in `fuzzymap-experiment`'s tests).
fn stdout_table_is_the_summary_beside_the_papers(stdout: &str, summary: &Value) {
    let f = |v: f64| format!("{v:.3}");
    for c in fuzzymap_experiment::CONTROLLERS
        .iter()
        .filter(|c| c.simulated)
    {
        let row: Vec<&str> = stdout
            .lines()
            .find(|l| l.starts_with(&format!("| {} |", c.short_label)))
            .unwrap_or_else(|| panic!("no stdout row for {}: {stdout}", c.short_label))
            .trim_matches('|')
            .split('|')
            .map(str::trim)
            .collect();
        let m = &summary["controllers"][c.key];
        let num = |w: &Value, k: &str| w[k].as_f64().unwrap();
        assert_eq!(row[1], f(num(m, "rms_error_m") * 1e3), "{}: {row:?}", c.key);
        assert_eq!(row[2], f(num(m, "variance_m2") * 1e6), "{}: {row:?}", c.key);
        assert_eq!(
            row[3],
            f(num(&m["excl"], "rms_error_m") * 1e3),
            "{}: {row:?}",
            c.key
        );
        let paper = c.paper.map_or_else(
            || ["—".to_string(), "—".to_string()],
            |p| {
                [
                    format!("{:.2}", p.rms_error_m * 1e3),
                    format!("{:.2}", p.variance_m2 * 1e6),
                ]
            },
        );
        assert_eq!(row[4..6], paper, "{}: {row:?}", c.key);
    }
}

/// Every file below `dir` (relative path, contents), sorted.
fn tree(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                let rel = p.strip_prefix(dir).unwrap().display().to_string();
                out.push((rel, std::fs::read(&p).unwrap()));
            }
        }
    }
    out.sort();
    out
}

#[test]
fn a_failed_run_leaves_the_previous_outputs() {
    let dir = scratch("reproduce_failed");
    let out = dir.join("out");
    let o = reproduce(&dir, SHORT);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    std::fs::write(out.join("keep.txt"), "mine").unwrap();
    let before = tree(&out);
    // Refused while loading, before anything is written.
    let o = reproduce(&dir, "[simulation]\nsubsteps = 0\n");
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("substeps"));
    // Fails late: the maps train, then the first run exceeds its error bound.
    let late = format!("{SHORT}\n[simulation]\nerror_bound_m = 1e-7\n");
    let o = reproduce(&dir, &late);
    assert!(!o.status.success());
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(
        stderr.contains("training"),
        "failed after training: {stderr}"
    );
    assert_eq!(tree(&out), before, "the previous outputs, untouched");
    let leftovers = std::fs::read_dir(&dir)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .file_name()
                .to_string_lossy()
                .starts_with('.')
        })
        .count();
    assert_eq!(leftovers, 0, "no temporary directory left");
}
