//! The rendered report of synthetic data: every figure and table, no URL, escaped text, and
//! text that follows the data (reference numbers, orderings, trajectory, plant, domain).

use fuzzymap_report::{
    render, ControllerRole, EmbeddedCore, EmbeddedLoad, EmbeddedLoadRow, EmbeddedRole, LoadRow,
    LoadTable, ReportData, ReportError,
};

use crate::synthetic;
use fuzzymap_sim::TrajectoryKind;

/// Every caption and finding, as one text.
fn prose(d: &ReportData) -> String {
    let r = render(d).unwrap();
    let mut s: Vec<String> = r.figures.iter().map(|f| f.caption.clone()).collect();
    s.push(r.markdown);
    s.join("\n")
}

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
    assert_eq!(r.figures[0].svgs.len(), 8);
    // Fig. 6: PD vs PD+MBT, the PD+MBT family, the zoom on their difference, the log panel.
    assert_eq!(r.figures[2].svgs.len(), 4);
    assert_eq!(r.figures[4].svgs.len(), 8, "4 mapped + 4 error panels");
    assert_eq!(r.figures[4].group, 2, "map/error pairs stay together");
    assert_eq!(
        r.html.matches("<div class=\"pair\">").count(),
        8,
        "4 pairs each in Figs. 8, 9"
    );
    for f in &r.figures {
        assert!(!f.caption.is_empty());
        for s in &f.svgs {
            assert!(s.starts_with("<svg") && s.trim_end().ends_with("</svg>"));
            assert!(s.contains("<title>"), "{} has an SVG without <title>", f.id);
            assert!(s.len() > 1000, "{} has a near-empty SVG", f.id);
        }
    }
}

/// An SVG's text stays ≥ 11 px at 1× and ≥ 10 px when the figure is `phone` px wide on a
/// 400 px phone (each SVG is shown at most at its `width` and scales with the page).
pub(crate) fn check_text_sizes(id: &str, svg: &str, phone: f64) {
    let (shown, view) = widths(svg);
    assert!(view > 0.0, "{id}: a view box");
    let sizes = font_sizes(svg);
    assert!(!sizes.is_empty(), "{id}: no text");
    let at = |page: f64| {
        let scale = shown.min(page) / view;
        sizes
            .iter()
            .map(|s| s * scale)
            .fold(f64::INFINITY, f64::min)
    };
    assert!(at(1180.0) >= 11.0, "{id}: text below 11 px at 1×");
    assert!(at(phone) >= 10.0, "{id}: text {} px at 400 px", at(phone));
}

/// Every `font-size` in an SVG document, in px.
fn font_sizes(html: &str) -> Vec<f64> {
    let mut out = Vec::new();
    for pat in ["font-size=\"", "font-size:"] {
        for part in html.split(pat).skip(1) {
            let n: String = part
                .chars()
                .take_while(|c| c.is_ascii_digit() || *c == '.')
                .collect();
            if let Ok(v) = n.parse() {
                out.push(v);
            }
        }
    }
    out
}

/// The `width` attribute and the view box's width of an SVG document (chart units).
fn widths(svg: &str) -> (f64, f64) {
    let num = |after: &str| -> f64 {
        svg.split(after)
            .nth(1)
            .map(|p| {
                p.chars()
                    .take_while(|c| c.is_ascii_digit() || *c == '.')
                    .collect::<String>()
            })
            .and_then(|n| n.parse().ok())
            .unwrap_or(0.0)
    };
    (num(" width=\""), num("viewBox=\"0 0 "))
}

#[test]
fn html_is_self_contained_readable_and_well_formed() {
    let r = render(&synthetic::data()).unwrap();
    let h = &r.html;
    assert!(!h.contains("http"), "no URL, not even the SVG namespace");
    assert!(!h.contains("src="), "nothing loaded");
    assert!(h.starts_with("<!DOCTYPE html>"));
    assert!(h.contains("<meta name=\"viewport\""));
    assert!(h.trim_end().ends_with("</html>"));
    assert!(!h.contains('`'), "backticks become <code>");
    for tag in ["svg", "figure", "table", "tr", "ul", "figcaption"] {
        let open = h.matches(&format!("<{tag}")).count() - h.matches(&format!("<{tag}s")).count();
        let close = h.matches(&format!("</{tag}>")).count();
        assert_eq!(open, close, "<{tag}> opened {open}, closed {close}");
    }
    assert_eq!(
        h.matches("<svg").count(),
        h.matches("<title>").count() - 1,
        "a <title> in every SVG (and the page's)"
    );
    assert_eq!(
        h.matches("<table").count(),
        h.matches("<div class=\"table\">").count(),
        "every table scrolls on its own"
    );
    assert!(h.contains("name=\"viewport\""), "a viewport tag");
    for f in &r.figures {
        // Each SVG is shown at most at its `width` and scales with the page. On a 400 px
        // phone the page's content is ~386 px wide (0.4 em padding each side), a pair's panel
        // half of it less the gap and borders.
        let phone = if f.group > 1 { 190.0 } else { 386.0 };
        for svg in &f.svgs {
            check_text_sizes(&f.id, svg, phone);
        }
    }
    assert!(
        h.contains("max-width:100%;height:auto"),
        "figures scale down to the page"
    );
    assert!(h.contains("&lt;markup&gt; &amp; &quot;quotes&quot;"));
    assert!(!h.contains("<markup>"));
    assert!(h.contains("Jᵀ &lt;angle only&gt;"));
    assert!(h.len() < 8_000_000, "{} bytes", h.len());
}

#[test]
fn reference_numbers_come_from_the_data() {
    let mut d = synthetic::data();
    let r = render(&d).unwrap();
    for s in [&r.html, &r.markdown] {
        assert!(s.contains("6.54") && s.contains("15.43"), "PD");
        assert!(s.contains("3.21") && s.contains("3.87"), "PD+MBT");
        assert!(s.contains("3.33") && s.contains("3.65"), "PD+FMT");
        assert!(
            s.contains("0.611") && s.contains("0.644"),
            "the map table's paper column"
        );
        assert!(s.contains("Table 9"));
    }
    // The paper's relative numbers are computed from them: (1 − 3.21/6.54) = 51 % less.
    assert!(r.markdown.contains("51 % less"), "{}", r.markdown);
    assert!(r.results_markdown.contains("| PD |"));
    // Change the reference data: the text follows.
    d.controllers[0].paper.as_mut().unwrap().rms_error_m = 9.87e-3;
    let md = render(&d).unwrap().markdown;
    assert!(md.contains("9.87") && !md.contains("6.54") && md.contains("67 % less"));
    // No reference data: no paper column values, no claim about the paper's ordering.
    for c in &mut d.controllers {
        c.paper = None;
    }
    let md = render(&d).unwrap().markdown;
    assert!(!md.contains("as in the paper") && !md.contains("UNLIKE the paper"));
    assert!(md.contains("the paper gives no numbers to compare"));
}

#[test]
fn ordering_as_in_the_paper_uses_the_stated_thresholds() {
    let md = prose(&synthetic::data());
    assert!(md.contains("as in the paper"), "{md}");
    // PD's errors are twice PD+MBT's: 50 % less, beyond the 25 % "much" threshold.
    assert!(md.contains("PD+MBT tracks much better than PD"), "{md}");
    assert!(md.contains("beyond 25 % \"much better\""));
    // Low cost is 5 % worse than PD+MBT: "worse than", not "slightly".
    assert!(md.contains("+5.0 % from PD+MBT: worse than PD+MBT"), "{md}");
}

#[test]
fn data_that_contradict_the_paper_say_so() {
    let mut d = synthetic::data();
    // A variant where PD beats PD+MBT.
    d.controllers[0] = synthetic::run("pd", ControllerRole::Pd, "PD", 0.6);
    let md = prose(&d);
    assert!(md.contains("UNLIKE the paper"), "{md}");
    assert!(md.contains("PD+MBT tracks much worse than PD"), "{md}");
    assert!(md.contains("% more):"), "{md}");
    assert!(!md.contains("as in the paper"));
    assert!(!md.contains("tracks much better"));
}

#[test]
fn a_circle_with_noise_on_another_domain_is_described_as_such() {
    let mut d = synthetic::data();
    let t = &mut d.context.trajectory;
    t.kind = TrajectoryKind::Circle;
    t.description = "circle about [0.3, 0.2] m, radius 0.05 m".into();
    t.starts_at_rest = true;
    t.start_speed_m_s = 0.157;
    t.jumps.clear();
    d.context.plant.sensor_nonidealities = vec!["noise σq = 1e-5 rad".into()];
    d.context.plant.model_differences = vec!["masses × 1.1".into()];
    d.context.plant.noise = true;
    d.context.domain.angle_deg = (10.0, 80.0);
    d.context.domain.radius_m = (0.3, 0.45);
    let text = prose(&d);
    let html = render(&d).unwrap().html;
    for s in [&text, &html] {
        assert!(!s.contains("Eq. 19"), "Eq. 19 named for a circle");
        assert!(
            !s.contains("1.36 mm") && !s.contains("0.256"),
            "Eq. 19's facts"
        );
        assert!(
            !s.contains("identical to the controllers"),
            "ideal plant claimed"
        );
        assert!(!s.contains("exact measurements"));
    }
    for f in render(&d).unwrap().figures {
        assert!(
            !f.caption.contains("0.295"),
            "the paper's domain in {}",
            f.id
        );
    }
    assert!(text.contains("circle about [0.3, 0.2] m"));
    assert!(text.contains("|ṗ_d(0)| = 0.157 m/s"));
    assert!(text.contains("noise σq = 1e-5 rad") && text.contains("masses × 1.1"));
    assert!(text.contains("angle 10–80°, radius 0.3–0.45 m"));
}

#[test]
fn the_full_law_is_credited_with_the_omitted_terms_only_at_equal_gains() {
    let mut d = synthetic::data();
    assert!(prose(&d).contains("the terms Eq. 10 leaves out (Coriolis, friction, J̇) change"));
    d.context.gains[1].kp = 1.0;
    let md = prose(&d);
    assert!(
        md.contains("but with other gains (kp = 100, kd = 200 against kp = 1, kd = 200)"),
        "{md}"
    );
}

#[test]
fn torque_peaks_are_found_in_the_data() {
    let mut d = synthetic::data();
    let pd = &mut d.controllers[0];
    pd.series.tau1[3] = 321.0;
    let md = prose(&d);
    assert!(
        md.contains("PD 321 N m at t = 0.003 s, the start from rest"),
        "{md}"
    );
    // Without the spike, every synthetic peak lies outside the transients.
    let md = prose(&synthetic::data());
    assert!(
        md.contains("No peak falls in the start or jump transients"),
        "{md}"
    );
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
        rows: vec![
            LoadRow {
                controller: "PD+MBT".into(),
                ns_per_step: 123.4,
                flops: Some(321),
                remark: String::new(),
            },
            LoadRow {
                controller: "PD+FMT".into(),
                ns_per_step: 61.7,
                flops: Some(100),
                remark: String::new(),
            },
        ],
    });
    let r = render(&d).unwrap();
    assert!(r.html.contains("id=\"tab-load\"") && r.html.contains("123.4"));
    assert!(r.markdown.contains("| PD+MBT | 123.4 | 321 |"));
    assert!(r.markdown.contains("(0.5×): the maps reduce the load here"));
}

/// The measured embedded table: one table per core in both HTML and Markdown, a caption and
/// a verdict computed from the numbers (flip them and the verdict flips).
#[test]
fn embedded_load_renders_the_measured_table_and_verdict() {
    let row = |controller: &str, role, cycles_mean: f64| EmbeddedLoadRow {
        controller: controller.into(),
        role,
        instructions_max: 1234,
        instructions_mean: 1000.0,
        cycles_mean,
        cycles_max: 4321,
        text_bytes: 5000,
        ram_bytes: 600,
        stack_bytes: 500,
        heap_bytes: 0,
        max_ulp_vs_host: 0,
    };
    let load = |fmt: f64| EmbeddedLoad {
        source: "target/embedded/embedded.json".into(),
        method: "25 traced states".into(),
        cores: vec![EmbeddedCore {
            key: "cortex-m0".into(),
            describe: "Cortex-M0 (no FPU)".into(),
            board: "microbit".into(),
            rows: vec![
                row("PD+MBT (careful)", EmbeddedRole::CarefulModelBased, 2000.0),
                row(
                    "PD+MBT (as the paper)",
                    EmbeddedRole::PaperModelBased,
                    3000.0,
                ),
                row("PD+FMT low cost", EmbeddedRole::Fuzzy, fmt),
            ],
        }],
    };
    let mut d = synthetic::data();
    assert!(!render(&d).unwrap().html.contains("tab-load-cortex-m0"));
    d.embedded_load = Some(load(2500.0));
    let r = render(&d).unwrap();
    assert!(r.html.contains("id=\"tab-load-cortex-m0\"") && r.html.contains("<td>4321</td>"));
    assert!(r
        .markdown
        .contains("| PD+FMT low cost | 1234 | 1000 | 2500 | 4321 | 1.25 |"));
    assert!(r
        .markdown
        .contains("takes 1.25× the mean cycles of careful PD+MBT"));
    let verdict = "PD+FMT low cost on cortex-m0, mean cycles per step: NOT cheaper than careful \
                   PD+MBT (2500 vs 2000 cycles, 1.25×), and cheaper than PD+MBT as the paper \
                   writes it (2500 vs 3000 cycles, 0.83×).";
    assert!(r.markdown.contains(verdict), "{}", r.markdown);
    assert!(r.html.contains(verdict));
    assert!(r.markdown.contains(
        "on cortex-m0 the cheapest PD+FMT (PD+FMT low cost) takes 1.25× the mean cycles of \
         careful PD+MBT and 0.83× those of PD+MBT as the paper writes it, so the paper's claim \
         does not hold there"
    ));
    d.embedded_load = Some(load(1000.0));
    let r = render(&d).unwrap();
    assert!(r
        .markdown
        .contains("cheaper than careful PD+MBT (1000 vs 2000"));
    assert!(!r.markdown.contains("NOT cheaper than careful PD+MBT (1000"));
}

#[test]
fn bad_grids_are_refused() {
    let mut d = synthetic::data();
    d.exact_surfaces[2].z.truncate(5);
    assert!(matches!(render(&d), Err(ReportError::BadData { .. })));
}

#[test]
fn rounding_noise_is_drawn_as_zero() {
    let mut d = synthetic::data();
    let (mapped, exact) = &mut d.mapped_surfaces[0].elements[0];
    *mapped = exact.clone();
    mapped.title = "11".into();
    for z in &mut mapped.z {
        *z += 1e-16;
    }
    let r = render(&d).unwrap();
    let fig8 = r.figures.iter().find(|f| f.id == "fig8").unwrap();
    assert!(
        fig8.svgs[1].contains("|error| &lt; 1e-12: 0"),
        "noise shown as zero"
    );
    assert!(fig8.svgs[1].contains("11 error, max 0 (m)"));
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
