//! Bar charts of one statistic per controller, with the paper's value as a marker.

use plotters::prelude::*;

use super::{fmt_tick, palette, FONT};
use crate::error::{draw_err, Result};

/// A bar chart: one bar per name (colour `palette(i)`), and where `paper[i]` is given a black
/// diamond at the paper's value. Values are multiplied by `scale` before plotting.
///
/// # Errors
/// [`crate::ReportError::Draw`] if plotters fails.
pub(crate) fn bar_chart(
    id: &str,
    title: &str,
    y_desc: &str,
    bars: &[(String, f64, Option<f64>)],
    scale: f64,
    size: (u32, u32),
) -> Result<String> {
    let n = bars.len().max(1);
    let top = bars
        .iter()
        .flat_map(|(_, v, p)| [Some(*v), *p])
        .flatten()
        .map(|v| v * scale)
        .filter(|v| v.is_finite())
        .fold(0.0_f64, f64::max);
    let top = if top > 0.0 { top * 1.15 } else { 1.0 };
    let e = draw_err(id);
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, size).into_drawing_area();
        root.fill(&WHITE).map_err(&e)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, (FONT, 17))
            .margin(8)
            .x_label_area_size(32)
            .y_label_area_size(60)
            .build_cartesian_2d((0..n - 1).into_segmented(), 0.0..top)
            .map_err(&e)?;
        let names: Vec<&str> = bars.iter().map(|b| b.0.as_str()).collect();
        chart
            .configure_mesh()
            .disable_x_mesh()
            .y_desc(y_desc)
            .y_labels(6)
            .y_label_formatter(&|v| fmt_tick(*v, top))
            .x_label_formatter(&|v| match v {
                SegmentValue::CenterOf(i) | SegmentValue::Exact(i) => {
                    names.get(*i).map_or_else(String::new, |s| (*s).to_owned())
                }
                SegmentValue::Last => String::new(),
            })
            .label_style((FONT, 16))
            .axis_desc_style((FONT, 16))
            .draw()
            .map_err(&e)?;
        chart
            .draw_series(bars.iter().enumerate().map(|(i, (_, v, _))| {
                let mut r = Rectangle::new(
                    [
                        (SegmentValue::Exact(i), 0.0),
                        (SegmentValue::Exact(i + 1), v * scale),
                    ],
                    palette(i).filled(),
                );
                r.set_margin(0, 0, 6, 6);
                r
            }))
            .map_err(&e)?;
        chart
            .draw_series(bars.iter().enumerate().filter_map(|(i, (_, _, p))| {
                p.map(|p| {
                    EmptyElement::at((SegmentValue::CenterOf(i), p * scale))
                        + Polygon::new(vec![(0, -6), (6, 0), (0, 6), (-6, 0)], BLACK.filled())
                })
            }))
            .map_err(&e)?;
        root.present().map_err(&e)?;
    }
    Ok(super::with_title(&buf, title))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_bars_and_paper_markers() {
        let bars = vec![
            ("PD".to_owned(), 2e-3, Some(6.01e-3)),
            ("MBT".to_owned(), 1e-3, None),
        ];
        let svg = bar_chart("t", "RMS", "mm", &bars, 1e3, (300, 280)).unwrap();
        assert!(svg.contains("<rect"));
        assert!(svg.contains("<polygon"));
    }
}
