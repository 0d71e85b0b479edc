//! The Markdown report: the same tables as the HTML, for a terminal or a repository page.

use core::fmt::Write as _;

use crate::html::Parts;
use crate::tables::Table;

/// Escapes the characters that break a Markdown table cell.
fn cell(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', " ")
}

/// One table in GitHub-flavoured Markdown, preceded by its caption in italics.
pub(crate) fn table(out: &mut String, t: &Table) {
    let _ = writeln!(out, "*{}*\n", cell(&t.caption));
    let _ = writeln!(
        out,
        "| {} |",
        t.header
            .iter()
            .map(|h| cell(h))
            .collect::<Vec<_>>()
            .join(" | ")
    );
    let _ = writeln!(
        out,
        "|{}",
        t.header
            .iter()
            .enumerate()
            .map(|(i, _)| if i == 0 { ":---|" } else { "---:|" })
            .collect::<String>()
    );
    for row in &t.rows {
        let _ = writeln!(
            out,
            "| {} |",
            row.iter().map(|c| cell(c)).collect::<Vec<_>>().join(" | ")
        );
    }
    out.push('\n');
}

/// Renders the whole Markdown report (tables and findings; the figures are in the HTML).
pub(crate) fn render(p: &Parts<'_>) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "# {}\n\n{}\n", p.data.title, crate::REGENERATE);
    out.push_str("## Tracking performance (§6.1)\n\n");
    for t in p.tracking {
        table(&mut out, t);
    }
    out.push_str("## How this compares with the paper\n\n");
    for f in p.findings {
        let _ = writeln!(out, "- {f}");
    }
    out.push_str("\n## Figures\n\nThe figures are in `report.html`:\n\n");
    for f in p.figures {
        let _ = writeln!(out, "- **{}**: {}", f.title, f.caption);
    }
    if let Some(r) = p.robustness {
        let _ = writeln!(out, "\n## {}\n", r.title);
        for p in &r.intro {
            let _ = writeln!(out, "{p}\n");
        }
        table(&mut out, &r.table);
        for f in &r.findings {
            let _ = writeln!(out, "- {f}");
        }
        let _ = writeln!(
            out,
            "\n{} (in `report.html`): {}",
            r.figure.title, r.figure.caption
        );
    }
    out.push_str("\n## Mapping errors (Tables 3–5)\n\n");
    for t in p.maps {
        table(&mut out, t);
    }
    out.push_str("## Stability margins (§4)\n\n");
    table(&mut out, p.stability);
    out.push_str("## Computational load (§6.2)\n\n");
    match p.load {
        Some(t) => table(&mut out, t),
        None => out.push_str("Not measured in this run (see `fuzzymap bench`).\n\n"),
    }
    for t in p.embedded {
        table(&mut out, t);
    }
    if !p.embedded_verdict.is_empty() {
        out.push_str("Verdict (measured, mean cycles per step):\n\n");
        for v in p.embedded_verdict {
            let _ = writeln!(out, "- {v}");
        }
        out.push('\n');
    }
    out.push_str("## Experiment settings\n\n");
    table(&mut out, p.settings);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pipes_are_escaped() {
        let t = Table {
            id: "x".into(),
            caption: "c".into(),
            header: vec!["a|b".into(), "c".into()],
            rows: vec![vec!["1".into(), "2".into()]],
        };
        let mut s = String::new();
        table(&mut s, &t);
        assert!(s.contains("| a\\|b | c |"));
        assert!(s.contains("|:---|---:|"));
    }
}
