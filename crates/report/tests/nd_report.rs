//! The n-joint report (issue 14 item 5): per-joint torque and per-coordinate error panels, the
//! tables from the data, no heat maps, inconsistent series refused.

use fuzzymap_report::{render_nd, NdReportData, NdRun, ReportError};

fn run(key: &str, scale: f64) -> NdRun {
    let t: Vec<f64> = (0..200).map(|k| k as f64 * 0.01).collect();
    let e: Vec<f64> = t.iter().map(|t| scale * 1e-3 * (1.0 + t.sin())).collect();
    NdRun {
        key: key.into(),
        label: format!("law {key}"),
        coordinate_error: vec![e.clone(), e.clone(), e.iter().map(|v| 0.1 * v).collect()],
        tau: vec![e.iter().map(|v| v * 1e3).collect(); 3],
        error_m: e,
        t,
        rms_error_m: scale * 1.2e-3,
        max_error_m: scale * 2e-3,
        variance_m2: scale * 1e-7,
        rms_error_excl_m: scale * 1.1e-3,
        rms_per_coordinate: vec![scale * 1e-3, scale * 2e-3, scale * 3e-3],
        max_per_coordinate: vec![scale * 2e-3; 3],
        rms_torque_nm: vec![1.5, 2.5, 3.5],
        peak_torque_nm: vec![4.0, 5.0, 6.0],
    }
}

fn data() -> NdReportData {
    NdReportData {
        title: "planar3 <arm>".into(),
        settings: vec![("urdf".into(), "urdf/planar3.urdf".into())],
        joint_names: vec!["j1".into(), "j2".into(), "j3".into()],
        coordinate_names: vec!["x".into(), "y".into(), "phi".into()],
        position_coordinates: 2,
        facts: vec!["min |det J| along the path: 0.05".into()],
        runs: vec![run("pd", 3.0), run("mbt", 1.0)],
        notes: vec![],
        map_errors: fuzzymap_report::NdMapErrors::default(),
        map_tables: fuzzymap_report::NdMapTables::default(),
    }
}

#[test]
fn panels_follow_the_joints_and_coordinates_and_tables_the_metrics() {
    let r = render_nd(&data()).unwrap();
    let ids: Vec<&str> = r.figures.iter().map(|f| f.id.as_str()).collect();
    assert_eq!(ids, ["fig-error", "fig-coordinates", "fig-torques"]);
    assert_eq!(r.figures[1].svgs.len(), 3, "one panel per coordinate");
    assert_eq!(r.figures[2].svgs.len(), 3, "one panel per joint");
    assert!(r.figures[2].svgs[2].contains("Torque of j3"));
    assert!(r.figures[1].svgs[2].contains("mrad"), "phi is an angle");
    assert!(r.html.contains("planar3 &lt;arm&gt;") && !r.html.contains("<arm>"));
    assert!(!r.html.contains("heat"), "no angle × radius heat maps");
    // the tables are the data: pd's RMS 3.6 mm, its phi RMS 9 mrad, j3's torques
    assert!(
        r.markdown.contains("| law pd | 3.6000 | 3.3000 | 6.0000 |"),
        "{}",
        r.markdown
    );
    assert!(r.markdown.contains("| 9.0000 |"));
    assert!(r.markdown.contains("3.500 / 6.000"));
    assert!(r.markdown.contains("min |det J| along the path: 0.05"));
    assert!(r.results_markdown.contains("law mbt"));
}

#[test]
fn series_that_do_not_match_the_joints_are_refused() {
    let mut d = data();
    d.runs[1].tau.pop();
    let e = render_nd(&d).unwrap_err();
    assert!(matches!(e, ReportError::BadData { .. }), "{e}");
    assert!(e.to_string().contains("mbt"), "{e}");
}

#[test]
fn mapping_errors_along_the_path_are_drawn_and_their_caption_follows_the_data() {
    let mut d = data();
    let none = render_nd(&d).unwrap();
    assert!(!none.html.contains("Mapping errors along the path"));
    d.map_errors = fuzzymap_report::NdMapErrors {
        t: vec![0.0, 0.05, 0.1],
        series: vec![
            ("Jᵀ".into(), vec![0.001, 0.004, 0.002]),
            ("B J⁻¹".into(), vec![0.02, 0.01, 0.03]),
        ],
    };
    let r = render_nd(&d).unwrap();
    assert!(r.html.contains("Mapping errors along the path"));
    assert!(
        r.html.contains("Jᵀ 0.400 % at t = 0.05 s"),
        "caption from the data"
    );
    assert!(r.html.contains("B J⁻¹ 3.000 % at t = 0.10 s"));
    d.map_errors.series[0].1.pop();
    assert!(
        render_nd(&d).is_err(),
        "a series shorter than the times is refused"
    );
}

#[test]
fn map_costs_and_margins_are_tabled_and_a_failing_margin_says_no() {
    let mut d = data();
    assert!(!render_nd(&d).unwrap().markdown.contains("PD+FMT's maps"));
    d.map_tables = fuzzymap_report::NdMapTables {
        cost: vec![
            fuzzymap_report::NdCostRow {
                label: "this set (dependence analysis)".into(),
                maps: 49,
                rules: 574,
                params: 3815,
                flops: 8635,
                divisions: 265,
            },
            fuzzymap_report::NdCostRow {
                label: "every element from all inputs".into(),
                maps: 78,
                rules: 2496,
                params: 17316,
                flops: 41328,
                divisions: 858,
            },
        ],
        margins: vec![
            fuzzymap_report::NdMarginRow {
                term: "Ψ2 (Jᵀ)".into(),
                domain: 0.9947,
                trajectory: 0.9981,
            },
            fuzzymap_report::NdMarginRow {
                term: "Ψ1 (B J⁻¹)".into(),
                domain: -0.25,
                trajectory: 0.5,
            },
        ],
    };
    let r = render_nd(&d).unwrap();
    for part in ["PD+FMT's maps", "| 49 | 574 | 3815 | 8635 | 265 |", "41328"] {
        assert!(r.markdown.contains(part), "{part}");
    }
    assert!(r.markdown.contains("| Ψ2 (Jᵀ) | 0.9947 | 0.9981 | yes |"));
    assert!(r
        .markdown
        .contains("| Ψ1 (B J⁻¹) | -0.2500 | 0.5000 | NO |"));
    assert!(r.html.contains("tab-map-cost") && r.html.contains("tab-map-margins"));
}
