//! Line charts of time series (downsampled), with a legend.

use plotters::prelude::*;

use super::{downsample, fmt_tick, value_range, FONT};
use crate::error::{draw_err, Result};

/// Buckets of the min/max downsampling: at most about 2000 points per line.
const BUCKETS: usize = 1000;

/// One line of a chart.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Line<'a> {
    /// Legend text.
    pub(crate) label: &'a str,
    /// Abscissae.
    pub(crate) x: &'a [f64],
    /// Ordinates (same length as `x`).
    pub(crate) y: &'a [f64],
    /// Colour.
    pub(crate) color: RGBColor,
    /// Stroke width (px).
    pub(crate) width: u32,
}

/// How a line chart maps ordinates.
#[derive(Debug, Clone, Copy)]
pub(crate) struct YAxis {
    /// Multiplies every ordinate (e.g. 1000 to plot metres as mm).
    pub(crate) scale: f64,
    /// Logarithmic axis (values ≤ 0 are raised to 1e-9 of the largest).
    pub(crate) log: bool,
    /// Fixed range (after scaling); values outside are drawn at the bounds.
    pub(crate) range: Option<(f64, f64)>,
}

impl YAxis {
    /// A linear axis with `scale` and the data's range.
    pub(crate) fn linear(scale: f64) -> Self {
        YAxis {
            scale,
            log: false,
            range: None,
        }
    }
}

/// The range of `v` between its `q` and `1 − q` quantiles, padded by 10 %: a y range that a
/// few extreme samples (a start transient) do not flatten.
pub(crate) fn robust_range(v: impl IntoIterator<Item = f64>, q: f64) -> Option<(f64, f64)> {
    let mut s: Vec<f64> = v.into_iter().filter(|x| x.is_finite()).collect();
    if s.is_empty() {
        return None;
    }
    s.sort_by(f64::total_cmp);
    let at = |f: f64| s[((s.len() - 1) as f64 * f).round() as usize];
    let (lo, hi) = (at(q), at(1.0 - q));
    let pad = 0.1 * (hi - lo).max(1e-12);
    Some((lo - pad, hi + pad))
}

/// A line chart of `lines` in a `size` px SVG, axes described by `x_desc` and `y_desc`.
///
/// # Errors
/// [`crate::ReportError::Draw`] if plotters fails.
pub(crate) fn line_chart(
    id: &str,
    title: &str,
    (x_desc, y_desc): (&str, &str),
    lines: &[Line<'_>],
    y_axis: YAxis,
    size: (u32, u32),
) -> Result<String> {
    let mut pts: Vec<Vec<(f64, f64)>> = lines
        .iter()
        .map(|l| {
            downsample(l.x, l.y, BUCKETS)
                .into_iter()
                .map(|(x, y)| (x, y * y_axis.scale))
                .collect()
        })
        .collect();
    if y_axis.log {
        let top = pts
            .iter()
            .flatten()
            .map(|p| p.1)
            .filter(|v| v.is_finite())
            .fold(0.0_f64, f64::max);
        let floor = if top > 0.0 { top * 1e-9 } else { 1e-300 };
        for p in pts.iter_mut().flatten() {
            p.1 = p.1.max(floor).log10();
        }
    }
    let (x0, x1) = value_range(pts.iter().flatten().map(|p| &p.0), 0.0);
    let (y0, y1) = match y_axis.range {
        Some((lo, hi)) if hi > lo && !y_axis.log => (lo, hi),
        _ => value_range(pts.iter().flatten().map(|p| &p.1), 0.05),
    };
    for p in pts.iter_mut().flatten() {
        p.1 = p.1.clamp(y0, y1);
    }
    let log = y_axis.log;
    let y_label = move |v: &f64| {
        if log {
            format!("{:.0e}", 10f64.powf(*v))
        } else {
            fmt_tick(*v, y1 - y0)
        }
    };
    let e = draw_err(id);
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, size).into_drawing_area();
        root.fill(&WHITE).map_err(&e)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, (FONT, 16))
            .margin(8)
            .x_label_area_size(36)
            .y_label_area_size(60)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(&e)?;
        chart
            .configure_mesh()
            .x_desc(x_desc)
            .y_desc(y_desc)
            .x_labels(11)
            .y_labels(6)
            .x_label_formatter(&|v| fmt_tick(*v, x1 - x0))
            .y_label_formatter(&y_label)
            .light_line_style(RGBColor(235, 235, 235))
            .label_style((FONT, 11))
            .axis_desc_style((FONT, 12))
            .draw()
            .map_err(&e)?;
        for (l, p) in lines.iter().zip(pts) {
            let style = l.color.stroke_width(l.width);
            let c = l.color;
            chart
                .draw_series(LineSeries::new(p, style))
                .map_err(&e)?
                .label(l.label)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2))
                });
        }
        if lines.len() > 1 || !lines.iter().all(|l| l.label.is_empty()) {
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .background_style(WHITE.mix(0.85))
                .border_style(RGBColor(160, 160, 160))
                .label_font((FONT, 11))
                .draw()
                .map_err(&e)?;
        }
        root.present().map_err(&e)?;
    }
    Ok(buf)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_a_downsampled_line() {
        let x: Vec<f64> = (0..20001).map(|i| f64::from(i) * 1e-3).collect();
        let y: Vec<f64> = x.iter().map(|t| (3.0 * t).sin()).collect();
        let l = Line {
            label: "sin",
            x: &x,
            y: &y,
            color: RED,
            width: 1,
        };
        let svg = line_chart(
            "t",
            "title",
            ("t (s)", "y"),
            &[l, l],
            YAxis::linear(1.0),
            (600, 300),
        )
        .unwrap();
        assert!(svg.contains("<polyline") || svg.contains("<path"));
        assert!(svg.len() < 200_000, "{} bytes", svg.len());
        let log = YAxis {
            scale: 1.0,
            log: true,
            range: None,
        };
        assert!(line_chart("t", "log", ("t", "y"), &[l], log, (600, 300)).is_ok());
    }

    #[test]
    fn robust_range_ignores_outliers() {
        let mut v: Vec<f64> = (0..1000).map(|i| f64::from(i % 10)).collect();
        v[0] = 1e6;
        let (lo, hi) = robust_range(v, 0.002).unwrap();
        assert!(lo < 0.0 && hi < 20.0, "{lo} {hi}");
    }
}
