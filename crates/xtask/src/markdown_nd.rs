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
        "ur5_pose" => "UR5 pose (position and rotation vector)",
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
        let unfit = e.not_fitting.get(core);
        for (law, label) in ND_ORDER {
            if let Some(c) = laws.get(law) {
                row(s, label, c, mbt);
            } else if let Some(why) = unfit.and_then(|u| u.get(law)) {
                let _ = writeln!(s, "| {label} | does not fit: {why} |{}", " – |".repeat(14));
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
         `TaskChain<f32, N, N>` (N = 3 or 6), the chain built on target from generated literals \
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
    // By joint count (stable: the experiments' order within one count).
    arms.sort_by_key(|(_, joints, _)| *joints);
    let mut s = String::from(
        "Mean cycles per step on the cores (`cargo run -p xtask -- embedded --out target/embedded`, \
         f32 in QEMU, cycles from the TRM timing table; the SCARA's PD+FMT is its structured \
         setup, the URDF arms' PD+FMT the maps `reproduce` trains; PD+MBT and the full law \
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
    for (key, e) in &r.nd {
        for (core, name) in CORES {
            for (law, why) in e.not_fitting.get(core).into_iter().flatten() {
                let label = ND_ORDER
                    .iter()
                    .find(|(k, _)| k == law)
                    .map_or(law.as_str(), |l| l.1);
                let _ = writeln!(
                    s,
                    "- **Does not fit the {name}:** {} {label}: {why}; not measured there (–).",
                    arm_label(key)
                );
            }
        }
    }
    s
}

/// The number of joints in words, for the verdict.
fn joints_word(j: usize) -> String {
    match j {
        2 => "two".into(),
        3 => "three".into(),
        6 => "six".into(),
        j => j.to_string(),
    }
}

/// "x.xx×" for one ratio, "lo–hi×" for several.
fn span(v: &[f64]) -> String {
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = v.iter().copied().fold(0.0, f64::max);
    if v.len() == 1 {
        format!("{lo:.2}×")
    } else {
        format!("{lo:.2}–{hi:.2}×")
    }
}

/// "cheaper on all 3 three-joint arms (…)" and the like, for the ratios of one joint count.
fn on_arms(j: usize, v: &[f64]) -> String {
    let word = joints_word(j);
    let cheaper = v.iter().filter(|&&x| x < 1.0).count();
    let what = match (cheaper, v.len()) {
        (0, 1) => format!("not cheaper on the {word}-joint arm"),
        (_, 1) => format!("cheaper on the {word}-joint arm"),
        (0, n) => format!("not cheaper on any of the {n} {word}-joint arms"),
        (c, n) if c == n => format!("cheaper on all {n} {word}-joint arms"),
        (c, n) => format!("cheaper on {c} of the {n} {word}-joint arms"),
    };
    format!("{what} ({})", span(v))
}

/// How the ratios `next` sit against `prev`: below all, above all, or among them.
fn trend(prev: &[f64], next: &[f64]) -> &'static str {
    let lo = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = |v: &[f64]| v.iter().copied().fold(0.0, f64::max);
    if hi(next) < lo(prev) {
        "falls"
    } else if lo(next) > hi(prev) {
        "rises"
    } else if prev.len() == 1 {
        "spreads around the SCARA's"
    } else {
        "stays within the previous range"
    }
}

/// "Is PD+FMT cheaper than PD+MBT on each core, and how does that change from 2 to 3 (to 6)
/// joints?", from the ratios (joints, [M4F, M0]); `None` is an arm with no measurement on that
/// core.
fn verdict(ratios: &[(usize, [Option<f64>; 2])]) -> String {
    let mut counts: Vec<usize> = ratios.iter().map(|(j, _)| *j).collect();
    counts.sort_unstable();
    counts.dedup();
    let mut s = String::new();
    for (i, (_, name)) in CORES.iter().enumerate() {
        let of = |j: usize| -> Vec<f64> {
            ratios
                .iter()
                .filter(|(k, _)| *k == j)
                .filter_map(|(_, r)| r[i])
                .collect()
        };
        let groups: Vec<(usize, Vec<f64>)> = counts
            .iter()
            .map(|&j| (j, of(j)))
            .filter(|(_, v)| !v.is_empty())
            .collect();
        let Some(((2, two), rest)) = groups.split_first() else {
            continue;
        };
        if rest.is_empty() {
            continue;
        }
        let scara = format!(
            "{} than PD+MBT on the 2-joint SCARA ({})",
            if two[0] < 1.0 {
                "cheaper"
            } else {
                "not cheaper"
            },
            span(two)
        );
        let arms: Vec<String> = core::iter::once(scara)
            .chain(rest.iter().map(|(j, v)| on_arms(*j, v)))
            .collect();
        let steps: Vec<String> = groups
            .windows(2)
            .map(|w| {
                format!(
                    "from {} to {} joints {}",
                    w[0].0,
                    w[1].0,
                    trend(&w[0].1, &w[1].1)
                )
            })
            .collect();
        let chain: Vec<String> = groups.iter().map(|(_, v)| span(v)).collect();
        let missing: Vec<String> = counts
            .iter()
            .filter(|&&j| {
                let all = ratios.iter().filter(|(k, _)| *k == j).count();
                j != 2 && of(j).len() < all
            })
            .map(|&j| joints_word(j))
            .collect();
        let _ = writeln!(
            s,
            "- **{name}:** PD+FMT is {}: the ratio {} ({}).{}",
            and_list(&arms),
            and_list(&steps),
            chain.join(" → "),
            if missing.is_empty() {
                String::new()
            } else {
                format!(
                    " The {}-joint arm's ratio is missing on this core (a law not measured there, \
                     below).",
                    missing.join(", ")
                )
            }
        );
    }
    s
}

/// "a", "a and b", "a, b and c".
fn and_list(v: &[String]) -> String {
    match v {
        [] => String::new(),
        [a] => a.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    }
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
        assert!(
            m4.contains("from 2 to 3 joints falls (4.93× → 1.88–2.15×)"),
            "{m4}"
        );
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
        let six = verdict(&[
            (2, [Some(4.93), Some(2.02)]),
            (3, [Some(2.15), Some(1.22)]),
            (3, [Some(1.88), Some(0.86)]),
            (6, [Some(0.70), None]),
        ]);
        let m4 = six.lines().next().unwrap();
        assert!(m4.contains("cheaper on the six-joint arm (0.70×)"), "{m4}");
        assert!(
            m4.contains("from 3 to 6 joints falls (4.93× → 1.88–2.15× → 0.70×)"),
            "{m4}"
        );
        let m0 = six.lines().nth(1).unwrap();
        assert!(m0.contains("The six-joint arm's ratio is missing"), "{m0}");
        assert!(!m4.contains("missing"), "{m4}");
    }
}
