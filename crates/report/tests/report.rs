//! The rendered report of synthetic data: every figure and table, no URL, escaped text.

use fuzzymap_report::{render, LoadRow, LoadTable, ReportError};

use crate::synthetic;

#[test]
fn html_has_every_figure_and_table() {
    let r = render(&synthetic::data()).unwrap();
    for id in [
        "fig4",
        "fig5",
        "fig6",
        "fig7",
        "fig8",
        "fig9",
        "fig10",
        "tab-tracking",
        "tab-torques",
        "tab-map-jt",
        "tab-map-bjinv_lowcost",
        "tab-stability",
        "tab-settings",
    ] {
        assert!(r.html.contains(&format!("id=\"{id}\"")), "missing {id}");
    }
    let ids: Vec<&str> = r.figures.iter().map(|f| f.id.as_str()).collect();
    assert_eq!(
        ids,
        ["fig4", "fig5", "fig6", "fig7", "fig8", "fig9", "fig10"]
    );
    let fig4 = &r.figures[0];
    assert_eq!(fig4.svgs.len(), 8);
    assert_eq!(r.figures[4].svgs.len(), 8, "4 mapped + 4 error panels");
    for f in &r.figures {
        assert!(!f.caption.is_empty());
        for s in &f.svgs {
            assert!(s.starts_with("<svg") && s.trim_end().ends_with("</svg>"));
            assert!(s.len() > 1000, "{} has a near-empty SVG", f.id);
        }
    }
}

#[test]
fn html_is_self_contained_and_well_formed() {
    let r = render(&synthetic::data()).unwrap();
    let h = &r.html;
    assert!(!h.contains("http"), "no URL, not even the SVG namespace");
    assert!(!h.contains("src="), "nothing loaded");
    assert!(h.starts_with("<!DOCTYPE html>"));
    assert!(h.trim_end().ends_with("</html>"));
    for tag in ["svg", "figure", "table", "tr", "ul", "figcaption"] {
        let open = h.matches(&format!("<{tag}")).count() - h.matches(&format!("<{tag}s")).count();
        let close = h.matches(&format!("</{tag}>")).count();
        assert_eq!(open, close, "<{tag}> opened {open}, closed {close}");
    }
    assert!(h.contains("&lt;markup&gt; &amp; &quot;quotes&quot;"));
    assert!(!h.contains("<markup>"));
    assert!(h.contains("Jᵀ &lt;angle only&gt;"));
    assert!(h.len() < 8_000_000, "{} bytes", h.len());
}

#[test]
fn tables_carry_the_papers_numbers() {
    let r = render(&synthetic::data()).unwrap();
    for s in [&r.html, &r.markdown] {
        assert!(s.contains("6.01") && s.contains("15.05"), "PD");
        assert!(s.contains("3.77") && s.contains("3.48"), "PD+MBT");
        assert!(s.contains("3.85") && s.contains("3.40"), "PD+FMT");
        assert!(s.contains("0.646") && s.contains("0.046"), "Tables 3 and 5");
        assert!(s.contains("as in the paper"), "ordering statement");
    }
    assert!(r.markdown.contains("| controller | RMS e (mm) |"));
    assert!(r.results_markdown.contains("| PD |"));
    assert!(r.results_markdown.lines().count() >= 6);
}

#[test]
fn load_hook_renders_when_given() {
    let mut d = synthetic::data();
    assert!(render(&d)
        .unwrap()
        .html
        .contains("Not measured in this run"));
    d.load = Some(LoadTable {
        method: "criterion, release".into(),
        rows: vec![LoadRow {
            controller: "PD+MBT".into(),
            ns_per_step: 123.4,
            flops: Some(321),
            remark: String::new(),
        }],
    });
    let r = render(&d).unwrap();
    assert!(r.html.contains("id=\"tab-load\"") && r.html.contains("123.4"));
    assert!(r.markdown.contains("| PD+MBT | 123.4 | 321 |"));
}

#[test]
fn bad_grids_are_refused() {
    let mut d = synthetic::data();
    d.exact_surfaces[2].z.truncate(5);
    assert!(matches!(render(&d), Err(ReportError::BadData { .. })));
}

#[test]
fn data_serialises() {
    let d = synthetic::data();
    let v = serde_json::to_value(d.controllers[0].whole).unwrap();
    for k in [
        "rms_error_m",
        "variance_m2",
        "max_error_m",
        "rms_torque_nm",
        "peak_torque_nm",
    ] {
        assert!(v.get(k).is_some(), "{k}");
    }
}
