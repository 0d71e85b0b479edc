//! The side-by-side tracking table (issue 12, item 2): present, with the runs' numbers and
//! their deviations from the paper's, only when the runs have ideal-plant counterparts.

use fuzzymap_report::{render, ReportData};
use fuzzymap_sim::WindowMetrics;

use crate::synthetic;

/// Synthetic data whose runs also have ideal-plant metrics: RMS and variance scaled by
/// `factor`.
fn with_ideal(factor: f64) -> ReportData {
    let mut d = synthetic::data();
    for r in &mut d.controllers {
        r.ideal = Some(WindowMetrics {
            rms_error_m: r.whole.rms_error_m * factor,
            variance_m2: r.whole.variance_m2 * factor,
            ..r.whole
        });
    }
    d
}

#[test]
fn the_ideal_plant_table_is_absent_without_ideal_runs() {
    let r = render(&synthetic::data()).unwrap();
    assert!(!r.html.contains("id=\"tab-tracking-ideal\""));
    assert!(!r.markdown.contains("ideal plant"));
    assert!(!r.results_markdown.contains("ideal plant"));
}

#[test]
fn the_ideal_plant_table_shows_both_runs_and_their_deviation_from_the_paper() {
    let d = with_ideal(0.5);
    let r = render(&d).unwrap();
    assert!(r.html.contains("id=\"tab-tracking-ideal\""));
    let pd = d.controllers.iter().find(|c| c.name == "pd").unwrap();
    let (paper, ideal) = (pd.paper.as_ref().unwrap(), pd.ideal.unwrap());
    let pct = |v: f64| {
        format!(
            "{:+.1}",
            (v - paper.rms_error_m) / paper.rms_error_m * 100.0
        )
    };
    let row = format!(
        "| {} | {:.3} | {} | {:.3} | {} | {:.2} |",
        pd.label,
        pd.whole.rms_error_m * 1e3,
        pct(pd.whole.rms_error_m),
        ideal.rms_error_m * 1e3,
        pct(ideal.rms_error_m),
        paper.rms_error_m * 1e3
    );
    for text in [&r.markdown, &r.results_markdown] {
        assert!(text.contains(&row), "no row {row} in\n{text}");
    }
}

#[test]
fn the_finding_gives_the_largest_deviation_on_each_plant() {
    let d = with_ideal(0.5);
    let worst = |f: &dyn Fn(&fuzzymap_report::ControllerRun) -> f64| {
        d.controllers
            .iter()
            .filter_map(|c| {
                let p = c.paper.as_ref()?.rms_error_m;
                Some((f(c) - p).abs() / p * 100.0)
            })
            .fold(0.0, f64::max)
    };
    let plant = worst(&|c| c.whole.rms_error_m);
    let ideal = worst(&|c| c.ideal.unwrap().rms_error_m);
    let sentence = format!(
        "every RMS error is within {plant:.1} % of the paper's, against {ideal:.1} % on the \
         ideal plant"
    );
    let md = render(&d).unwrap().markdown;
    assert!(md.contains(&sentence), "no \"{sentence}\" in\n{md}");
}
