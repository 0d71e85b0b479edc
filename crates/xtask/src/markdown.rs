//! `embedded.md`: the measured table and the verdict, computed from the report.

use core::fmt::Write as _;

use crate::schema::{ControllerReport, EmbeddedReport};

/// Report order and labels of the controllers.
const ORDER: [(&str, &str); 7] = [
    ("pd", "PD"),
    ("mbt", "PD+MBT (careful)"),
    ("mbt_paper", "PD+MBT (as the paper)"),
    ("fmt_lowcost", "PD+FMT low cost"),
    ("fmt_accurate", "PD+FMT accurate"),
    ("fmt_structured", "PD+FMT structured"),
    ("full", "full model"),
];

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
        "| {label} | {:.0} | {} | {:.0} | {} | {ratio} | {:.0} / {:.0} / {:.0} / {:.0} | {} | {} | {} | {} | {} | {} |",
        c.instructions_per_step_mean,
        c.instructions_per_step,
        c.cycles_per_step_mean,
        c.cycles_per_step,
        cat("maps"),
        cat("polar"),
        cat("trig"),
        cat("rest"),
        kib(c.text_bytes),
        kib(c.rodata_bytes),
        c.ram_bytes,
        c.stack_bytes,
        c.heap_bytes,
        c.max_ulp_vs_host,
    );
}

/// The Markdown report.
pub fn render(r: &EmbeddedReport) -> String {
    let mut s = String::new();
    let m = &r.method;
    let _ = writeln!(
        s,
        "# Controllers on Cortex-M (measured in QEMU)\n\n\
         Made by `cargo run -p xtask -- embedded`. {} states; instructions and cycles over the \
         first {} (the exec trace), torques compared with the host's f32 laws on all {}. \
         Build: {}. {}. Cycles: {}.\n",
        m.states, m.states_traced, m.states, m.profile, m.rustc, m.cycle_model
    );
    let mut keys: Vec<&String> = r.targets.keys().collect();
    keys.sort_by_key(|k| {
        (
            k.as_str() != "cortex-m4f",
            k.as_str() != "cortex-m0",
            k.as_str(),
        )
    });
    for key in keys {
        let t = &r.targets[key];
        let _ = writeln!(s, "## {key}: {}\n", t.describe);
        let _ = writeln!(
            s,
            "| controller | instr/step mean | instr max | cycles/step mean | cycles max | × careful PD+MBT | cycles maps / polar / trig / rest | text KiB | rodata KiB | RAM B | stack B | heap B | max ulp vs host |\n\
             |---|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|"
        );
        let mbt = t.controllers.get("mbt");
        for (name, label) in ORDER {
            if let Some(c) = t.controllers.get(name) {
                row(&mut s, label, c, mbt);
            }
        }
        s.push('\n');
        s.push_str(&verdict(key, t));
    }
    s.push_str(&goals(r));
    s.push_str(&crate::markdown_nd::render_nd(r));
    s
}

/// The goals against the measured numbers.
fn goals(r: &EmbeddedReport) -> String {
    let get = |t: &str, c: &str| r.targets.get(t).and_then(|t| t.controllers.get(c));
    let mut s = String::from("## Goals (issue 9)\n\n| goal | measured | met |\n|---|---|---|\n");
    let mut line = |goal: &str, measured: String, met: Option<bool>| {
        let met = match met {
            Some(true) => "yes",
            Some(false) => "no",
            None => "not measured",
        };
        let _ = writeln!(s, "| {goal} | {measured} | {met} |");
    };
    for (t, c, label, limit) in [
        (
            "cortex-m4f",
            "mbt",
            "careful PD+MBT, Cortex-M4F: ≤ 600 cycles/step",
            600,
        ),
        ("cortex-m4f", "pd", "PD, Cortex-M4F: ≤ 500 cycles/step", 500),
        (
            "cortex-m0",
            "mbt",
            "careful PD+MBT, Cortex-M0: ≤ 8,000 cycles/step",
            8000,
        ),
    ] {
        let c = get(t, c);
        line(
            label,
            c.map_or("–".into(), |c| {
                format!(
                    "{:.0} mean, {} max",
                    c.cycles_per_step_mean, c.cycles_per_step
                )
            }),
            c.map(|c| c.cycles_per_step <= limit),
        );
    }
    let lc = get("cortex-m0", "fmt_lowcost");
    line(
        "PD+FMT low cost on Cortex-M0: RAM ≤ 16 KiB, flash ≤ 64 KiB, no heap",
        lc.map_or("–".into(), |c| {
            format!(
                "RAM {} B, flash {} B ({} B of it the states table), heap {} B",
                c.ram_bytes, c.flash_bytes, c.states_table_bytes, c.heap_bytes
            )
        }),
        lc.map(|c| {
            c.ram_bytes <= 16 * 1024
                && c.flash_bytes <= 64 * 1024
                && c.heap_bytes == 0
                && !c.alloc_linked
        }),
    );
    let all: Vec<_> = r
        .targets
        .values()
        .flat_map(|t| t.controllers.values())
        .collect();
    let worst = all.iter().map(|c| c.max_ulp_vs_host).max();
    line(
        "torques bit-identical to the host's f32",
        worst.map_or("–".into(), |w| {
            format!("largest distance {w} ulp over {} firmware", all.len())
        }),
        worst.map(|w| w == 0),
    );
    s.push('\n');
    s
}

/// Whether each PD+FMT setup is cheaper than careful PD+MBT and than PD+MBT as the paper
/// writes it, by mean cycles per step.
fn verdict(key: &str, t: &crate::schema::TargetReport) -> String {
    let mut s = String::new();
    let (Some(mbt), Some(paper)) = (t.controllers.get("mbt"), t.controllers.get("mbt_paper"))
    else {
        return s;
    };
    let fmts: Vec<_> = ORDER[3..6]
        .iter()
        .filter_map(|(n, l)| t.controllers.get(*n).map(|c| (l, c)))
        .collect();
    if fmts.is_empty() {
        let _ = writeln!(
            s,
            "Verdict on {key}: no PD+FMT firmware was measured (no baked maps), so the paper's load claim is not tested here.\n"
        );
        return s;
    }
    let cmp = |c: &ControllerReport, b: &ControllerReport| {
        let r = c.cycles_per_step_mean / b.cycles_per_step_mean;
        if r < 1.0 {
            format!("cheaper ({r:.2}×)")
        } else {
            format!("not cheaper ({r:.2}×)")
        }
    };
    let _ = writeln!(s, "Verdict on {key} (mean cycles per step):\n");
    for (label, c) in fmts {
        let _ = writeln!(
            s,
            "- {label}: against careful PD+MBT {}, against PD+MBT as the paper writes it {}.",
            cmp(c, mbt),
            cmp(c, paper)
        );
    }
    s.push('\n');
    s
}

/// `text` with its section `name` (between `<!-- section: NAME -->` and `<!-- end: NAME -->`)
/// replaced by `body`.
///
/// # Errors
/// When the markers are missing or out of order.
pub fn replace_section(text: &str, name: &str, body: &str) -> anyhow::Result<String> {
    let open = format!("<!-- section: {name} -->");
    let close = format!("<!-- end: {name} -->");
    let (Some(a), Some(b)) = (text.find(&open), text.find(&close)) else {
        anyhow::bail!("no `{open}` … `{close}` markers");
    };
    anyhow::ensure!(a < b, "`{close}` comes before `{open}`");
    Ok(format!(
        "{}{open}\n{}\n{}",
        &text[..a],
        body.trim_end(),
        &text[b..]
    ))
}

/// Headings one level deeper (`#` → `###`, `##` → `####`), for a section inside a README.
pub fn demote_headings(md: &str) -> String {
    md.lines()
        .map(|l| {
            if l.starts_with('#') {
                format!("##{l}")
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_section_is_replaced_between_its_markers() {
        let t = "a\n<!-- section: m -->\nold\n<!-- end: m -->\nb\n";
        let r = replace_section(t, "m", "new").unwrap();
        assert_eq!(r, "a\n<!-- section: m -->\nnew\n<!-- end: m -->\nb\n");
        assert!(replace_section(t, "x", "new").is_err());
    }
}
