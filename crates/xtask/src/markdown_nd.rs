//! The n-joint part of `embedded.md` (issue 14 item 6) and the per-arm cycles table with its
//! verdict (`embedded-per-arm.md`, which `scripts/readme-load.sh` writes into the README's
//! "The paper's question per arm"), computed from the report.

use core::fmt::Write as _;

use crate::schema::{ControllerReport, EmbeddedReport, NdExperimentReport};

/// Report order and labels of the n-joint laws.
const ND_ORDER: [(&str, &str); 4] = [
    ("pd", "PD"),
    ("mbt", "PD+MBT"),
    ("fmt", "PD+FMT"),
    ("full", "full model"),
];

/// The cores, in report order, with short names.
const CORES: [(&str, &str); 2] = [("cortex-m4f", "Cortex-M4F"), ("cortex-m0", "Cortex-M0")];

/// The arm of an experiment key, as the README's per-arm table names it.
fn arm_label(key: &str) -> &str {
    match key {
        "planar3" => "planar3 (x, y, φ)",
        "ur5_position" => "UR5 position, wrist locked",
        "so100_position" => "SO-100 position, wrist locked",
        other => other,
    }
}

fn kib(b: u64) -> String {
    format!("{:.1}", b as f64 / 1024.0)
}

fn row(s: &mut String, label: &str, c: &ControllerReport, mbt: Option<&ControllerReport>) {
    let ratio = mbt.map_or("–".to_string(), |m| {
        format!("{:.2}", c.cycles_per_step_mean / m.cycles_per_step_mean)
    });
    let cat = |k: &str| c.cycles_by_category.get(k).copied().unwrap_or(0.0);
    let _ = writeln!(
        s,
        "| {label} | {:.0} | {} | {:.0} | {} | {ratio} | {:.0} / {:.0} | {:.0} | {} | {} | {} | {} | {} | {} | {} |",
        c.instructions_per_step_mean,
        c.instructions_per_step,
        c.cycles_per_step_mean,
        c.cycles_per_step,
        cat("maps"),
        c.cycles_per_step_mean - cat("maps"),
        c.f64_routines
            .iter()
            .fold(0.0, |a, f| a + f.instructions_per_step),
        kib(c.text_bytes),
        kib(c.rodata_bytes),
        c.flash_bytes,
        c.ram_bytes,
        c.stack_bytes,
        c.heap_bytes,
        c.max_ulp_vs_host,
    );
}

/// One experiment's tables, per core.
fn experiment(s: &mut String, key: &str, e: &NdExperimentReport) {
    let _ = writeln!(
        s,
        "### {} (`{}`, {} joints)\n\n{} states ({}); instructions and cycles over the first {}. \
         Gravity {}; PD+FMT: {}.\n",
        arm_label(key),
        e.experiment,
        e.joints,
        e.states,
        e.states_source,
        e.states_traced,
        if e.gravity {
            "does work: PD+MBT and the full law add the exact g(q), PD+FMT a mapped ĝ(q)"
        } else {
            "does no work (no g term)"
        },
        e.maps
    );
    for (core, name) in CORES {
        let Some(laws) = e.targets.get(core) else {
            continue;
        };
        let _ = writeln!(
            s,
            "{name}:\n\n\
             | controller | instr/step mean | instr max | cycles/step mean | cycles max | × PD+MBT | cycles maps / rest | f64 instr/step | text KiB | rodata KiB | flash B | RAM B | stack B | heap B | max ulp vs host |\n\
             |---|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|"
        );
        let mbt = laws.get("mbt");
        for (law, label) in ND_ORDER {
            if let Some(c) = laws.get(law) {
                row(s, label, c, mbt);
            }
        }
        s.push('\n');
    }
}

/// The n-joint section of `embedded.md` (empty without n-joint results).
pub fn render_nd(r: &EmbeddedReport) -> String {
    let mut s = String::new();
    if r.nd.is_empty() {
        return s;
    }
    s.push_str(
        "## The n-joint laws (issue 14)\n\n`fuzzymap_control::nd` on \
         `TaskChain<f32, 3, 3>`, the chain built on target from generated literals \
         (`gen/chain_<experiment>.rs`); \"cycles maps\" is PD+FMT's map evaluation, \"rest\" \
         everything else of the step.\n\n",
    );
    for (key, e) in &r.nd {
        experiment(&mut s, key, e);
    }
    s.push_str(&per_arm(r));
    s
}

fn mean(c: Option<&ControllerReport>) -> Option<f64> {
    c.map(|c| c.cycles_per_step_mean)
}

/// One arm's mean cycles of PD, PD+MBT, PD+FMT and the full law on `core`.
fn arm_cycles(r: &EmbeddedReport, key: Option<&str>, core: &str) -> [Option<f64>; 4] {
    match key {
        None => {
            let c = r.targets.get(core).map(|t| &t.controllers);
            let get = |n: &str| mean(c.and_then(|c| c.get(n)));
            [get("pd"), get("mbt"), get("fmt_structured"), get("full")]
        }
        Some(k) => {
            let c = r.nd.get(k).and_then(|e| e.targets.get(core));
            let get = |n: &str| mean(c.and_then(|c| c.get(n)));
            [get("pd"), get("mbt"), get("fmt"), get("full")]
        }
    }
}

fn cell(v: Option<f64>) -> String {
    v.map_or("–".into(), |v| format!("{v:.0}"))
}

fn ratio(c: &[Option<f64>; 4]) -> Option<f64> {
    Some(c[2]? / c[1]?)
}

/// The per-arm table of mean cycles per step on both cores, and the verdict.
pub fn per_arm(r: &EmbeddedReport) -> String {
    let mut arms: Vec<(String, usize, Option<&str>)> = vec![(
        "SCARA (paper), structured maps, careful PD+MBT".into(),
        2,
        None,
    )];
    for (key, e) in &r.nd {
        arms.push((arm_label(key).to_string(), e.joints, Some(key.as_str())));
    }
    let mut s = String::from(
        "Mean cycles per step on the cores (`cargo run -p xtask -- embedded --out target/embedded`, \
         f32 in QEMU, cycles from the TRM timing table; the SCARA's PD+FMT is its structured \
         setup, the 3-joint arms' PD+FMT the maps `reproduce` trains; PD+MBT and the full law \
         with the exact g(q) where gravity acts, PD+FMT with a mapped ĝ(q) there):\n\n\
         | arm | joints | M4F PD / PD+MBT / PD+FMT / full | M4F PD+FMT / PD+MBT | M0 PD / PD+MBT / PD+FMT / full | M0 PD+FMT / PD+MBT |\n\
         |---|---:|---|---:|---|---:|\n",
    );
    let mut ratios: Vec<(usize, [Option<f64>; 2])> = Vec::new();
    for (label, joints, key) in &arms {
        let mut cells = Vec::new();
        let mut rs = [None; 2];
        for (i, (core, _)) in CORES.iter().enumerate() {
            let c = arm_cycles(r, *key, core);
            cells.push(c.iter().map(|&v| cell(v)).collect::<Vec<_>>().join(" / "));
            rs[i] = ratio(&c);
            cells.push(rs[i].map_or("–".into(), |v| format!("{v:.2}×")));
        }
        ratios.push((*joints, rs));
        let _ = writeln!(s, "| {label} | {joints} | {} |", cells.join(" | "));
    }
    s.push('\n');
    s.push_str(&verdict(&ratios));
    s
}

/// "Is PD+FMT cheaper than PD+MBT on each core, and how does that change from 2 to 3
/// joints?", from the ratios (joints, [M4F, M0]).
fn verdict(ratios: &[(usize, [Option<f64>; 2])]) -> String {
    let mut s = String::new();
    for (i, (_, name)) in CORES.iter().enumerate() {
        let two: Vec<f64> = ratios
            .iter()
            .filter(|(j, _)| *j == 2)
            .filter_map(|(_, r)| r[i])
            .collect();
        let three: Vec<f64> = ratios
            .iter()
            .filter(|(j, _)| *j == 3)
            .filter_map(|(_, r)| r[i])
            .collect();
        let (Some(&two), false) = (two.first(), three.is_empty()) else {
            continue;
        };
        let lo = three.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = three.iter().copied().fold(0.0, f64::max);
        let cheaper = three.iter().filter(|&&v| v < 1.0).count();
        let on_three = match cheaper {
            0 => format!("not cheaper on any of the {} three-joint arms", three.len()),
            n if n == three.len() => format!("cheaper on all {n} three-joint arms"),
            n => format!("cheaper on {n} of the {} three-joint arms", three.len()),
        };
        let _ = writeln!(
            s,
            "- **{name}:** PD+FMT is {} than PD+MBT on the 2-joint SCARA ({two:.2}×) and {on_three} \
             ({lo:.2}–{hi:.2}×): from 2 to 3 joints the ratio {} ({two:.2}× → {lo:.2}–{hi:.2}×).",
            if two < 1.0 { "cheaper" } else { "not cheaper" },
            if hi < two {
                "falls"
            } else if lo > two {
                "rises"
            } else {
                "spreads around the SCARA's"
            }
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_verdict_follows_the_ratios() {
        let r = [
            (2, [Some(4.93), Some(2.02)]),
            (3, [Some(2.15), Some(1.22)]),
            (3, [Some(1.88), Some(0.86)]),
        ];
        let v = verdict(&r);
        let m4 = v.lines().next().unwrap();
        assert!(
            m4.contains("Cortex-M4F") && m4.contains("not cheaper on any of the 2 three-joint"),
            "{m4}"
        );
        assert!(m4.contains("falls (4.93× → 1.88–2.15×)"), "{m4}");
        let m0 = v.lines().nth(1).unwrap();
        assert!(
            m0.contains("cheaper on 1 of the 2 three-joint arms (0.86–1.22×)"),
            "{m0}"
        );
        let rising = verdict(&[(2, [Some(0.5), None]), (3, [Some(0.9), None])]);
        assert!(
            rising.contains("is cheaper than PD+MBT on the 2-joint") && rising.contains("rises")
        );
        assert_eq!(rising.lines().count(), 1, "no M0 line without M0 data");
    }
}
