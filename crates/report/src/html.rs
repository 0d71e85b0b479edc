//! The self-contained HTML report: inline CSS and SVG, nothing loaded from the network.

use core::fmt::Write as _;

use crate::data::ReportData;
use crate::figures::Figure;
use crate::tables::Table;

/// The style sheet, inlined. Figures are drawn at most their own size and scale down to the
/// page's width (their text is drawn large enough to stay ≥ 10 px on a 400 px phone); a
/// map/error pair stays side by side at every width. Tables scroll sideways.
pub(crate) const CSS: &str =
    "body{font-family:sans-serif;max-width:1180px;margin:2em auto;padding:0 1em;\
color:#222;line-height:1.45}h1{font-size:1.6em}h2{border-bottom:1px solid #ccc;padding-bottom:.2em;\
margin-top:2em}.table{overflow-x:auto;margin:.6em 0 1.4em}table{border-collapse:collapse;\
font-size:.9em}th,td{border:1px solid #ccc;padding:.25em .6em;text-align:right}\
th{background:#f3f3f3}td:first-child,th:first-child{text-align:left}caption{caption-side:top;\
text-align:left;font-style:italic;padding:.3em 0}figure{margin:1.2em 0 2em}\
.panels{display:flex;flex-wrap:wrap;gap:6px}.panels svg{flex:0 1 auto;display:block;\
max-width:100%;height:auto;min-width:0}.pair{display:flex;flex-wrap:nowrap;gap:2px;\
flex:1 1 440px;max-width:590px;min-width:0;border:1px solid #eee}.pair svg{flex:1 1 0;\
width:100%}.block{display:flex;flex-wrap:wrap;gap:6px;flex:0 0 100%;min-width:0}\
figcaption{font-size:.92em;color:#333;margin-top:.4em}\
@media (max-width:600px){body{padding:0 .4em}figure{margin:1em 0 1.6em}}\
nav a{margin-right:1em}code{background:#f5f5f5;padding:0 .2em;overflow-wrap:anywhere}";

/// Escapes `&`, `<`, `>`, `"` and `'` for HTML text and attribute values.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            _ => out.push(c),
        }
    }
    out
}

/// Escapes `s` and turns `code` spans (pairs of backticks) into `<code>` elements.
pub(crate) fn escape_code(s: &str) -> String {
    let mut out = String::new();
    for (i, part) in escape(s).split('`').enumerate() {
        if i % 2 == 1 {
            let _ = write!(out, "<code>{part}</code>");
        } else {
            out.push_str(part);
        }
    }
    out
}

/// An SVG document prepared for inlining in HTML5: without the XML namespace attribute (HTML
/// parsers supply it), so the page holds no URL at all.
fn inline_svg(svg: &str) -> String {
    svg.replacen(" xmlns=\"http://www.w3.org/2000/svg\"", "", 1)
}

pub(crate) fn table(out: &mut String, t: &Table) {
    let _ = write!(
        out,
        "<div class=\"table\"><table id=\"{}\"><caption>{}</caption><thead><tr>",
        escape(&t.id),
        escape_code(&t.caption)
    );
    for h in &t.header {
        let _ = write!(out, "<th>{}</th>", escape(h));
    }
    out.push_str("</tr></thead><tbody>");
    for row in &t.rows {
        out.push_str("<tr>");
        for c in row {
            let _ = write!(out, "<td>{}</td>", escape(c));
        }
        out.push_str("</tr>");
    }
    out.push_str("</tbody></table></div>\n");
}

pub(crate) fn figure(out: &mut String, f: &Figure) {
    let _ = write!(
        out,
        "<figure id=\"{}\"><h3>{}</h3><div class=\"panels\">",
        escape(&f.id),
        escape(&f.title)
    );
    let block = if f.block > 0 {
        f.block
    } else {
        f.svgs.len().max(1)
    };
    for b in f.svgs.chunks(block) {
        if f.block > 0 {
            out.push_str("<div class=\"block\">");
        }
        for group in b.chunks(f.group.max(1)) {
            if f.group > 1 {
                out.push_str("<div class=\"pair\">");
            }
            for s in group {
                out.push_str(&inline_svg(s));
            }
            if f.group > 1 {
                out.push_str("</div>");
            }
        }
        if f.block > 0 {
            out.push_str("</div>");
        }
    }
    let _ = writeln!(
        out,
        "</div><figcaption>{}</figcaption></figure>",
        escape_code(&f.caption)
    );
}

fn robustness(out: &mut String, r: &crate::robustness::Section) {
    let _ = writeln!(out, "<h2 id=\"robustness\">{}</h2>", escape(&r.title));
    for p in &r.intro {
        let _ = writeln!(out, "<p>{}</p>", escape_code(p));
    }
    table(out, &r.table);
    out.push_str("<ul>");
    for f in &r.findings {
        let _ = write!(out, "<li>{}</li>", escape_code(f));
    }
    out.push_str("</ul>\n");
    figure(out, &r.figure);
}

/// The parts of the report, already computed.
#[derive(Debug)]
pub(crate) struct Parts<'a> {
    pub(crate) data: &'a ReportData,
    pub(crate) figures: &'a [Figure],
    pub(crate) tracking: &'a [Table],
    pub(crate) maps: &'a [Table],
    pub(crate) stability: &'a Table,
    pub(crate) load: Option<&'a Table>,
    /// The measured embedded tables, one per core (empty without `embedded.json`).
    pub(crate) embedded: &'a [Table],
    /// Their verdict sentences.
    pub(crate) embedded_verdict: &'a [String],
    pub(crate) settings: &'a Table,
    pub(crate) findings: &'a [String],
    /// The robustness section, if the experiment has a `[robustness]` table.
    pub(crate) robustness: Option<&'a crate::robustness::Section>,
}

/// Renders the whole HTML page.
pub(crate) fn render(p: &Parts<'_>) -> String {
    let mut out = String::with_capacity(1 << 20);
    let title = escape(&p.data.title);
    let _ = write!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\
         <title>{title}</title><style>{CSS}</style></head><body>\n<h1>{title}</h1>\n<nav>\
         <a href=\"#results\">Results</a><a href=\"#comparison\">Comparison</a>\
         <a href=\"#figures\">Figures</a>{}<a href=\"#maps\">Maps</a>\
         <a href=\"#stability\">Stability</a><a href=\"#load\">Load</a>\
         <a href=\"#settings\">Settings</a></nav>\n<p>{}</p>\n",
        if p.robustness.is_some() {
            "<a href=\"#robustness\">Robustness</a>"
        } else {
            ""
        },
        escape_code(crate::REGENERATE)
    );
    out.push_str("<h2 id=\"results\">Tracking performance (§6.1)</h2>\n");
    for t in p.tracking {
        table(&mut out, t);
    }
    out.push_str("<h2 id=\"comparison\">How this compares with the paper</h2>\n<ul>");
    for f in p.findings {
        let _ = write!(out, "<li>{}</li>", escape_code(f));
    }
    out.push_str("</ul>\n<h2 id=\"figures\">Figures</h2>\n");
    for f in p.figures {
        figure(&mut out, f);
    }
    if let Some(r) = p.robustness {
        robustness(&mut out, r);
    }
    out.push_str("<h2 id=\"maps\">Mapping errors (Tables 3–5)</h2>\n");
    for t in p.maps {
        table(&mut out, t);
    }
    out.push_str("<h2 id=\"stability\">Stability margins (§4)</h2>\n");
    table(&mut out, p.stability);
    out.push_str("<h2 id=\"load\">Computational load (§6.2)</h2>\n");
    match p.load {
        Some(t) => table(&mut out, t),
        None => out.push_str(
            "<p>Not measured in this run: <code>fuzzymap bench</code> measures the time and \
             the floating-point operations of one step of every controller.</p>\n",
        ),
    }
    for t in p.embedded {
        table(&mut out, t);
    }
    if !p.embedded_verdict.is_empty() {
        out.push_str("<p>Verdict (measured, mean cycles per step):</p>\n<ul>");
        for v in p.embedded_verdict {
            let _ = write!(out, "<li>{}</li>", escape_code(v));
        }
        out.push_str("</ul>\n");
    }
    out.push_str("<h2 id=\"settings\">Experiment settings</h2>\n");
    table(&mut out, p.settings);
    out.push_str("</body></html>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_markup() {
        assert_eq!(escape("a<b & \"c\"'"), "a&lt;b &amp; &quot;c&quot;&#39;");
    }

    #[test]
    fn backticks_become_code() {
        assert_eq!(escape_code("run `a<b` now"), "run <code>a&lt;b</code> now");
    }

    #[test]
    fn inlined_svg_has_no_url() {
        let s = inline_svg("<svg width=\"1\" xmlns=\"http://www.w3.org/2000/svg\"></svg>");
        assert!(!s.contains("http"));
    }
}
