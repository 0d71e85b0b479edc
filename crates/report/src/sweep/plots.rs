//! The sweep's figures: box plots per controller, scatter of a metric against a varied key.

use plotters::prelude::*;

use super::{quantile, sorted, unit, SweepData};
use crate::error::{draw_err, Result};
use crate::plot::{palette, with_title, FONT};

const SIZE: (u32, u32) = (520, 340);

/// The (lo, hi) of finite `values`, widened by 5 % (a unit range around a constant).
fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = if hi > lo { 0.05 * (hi - lo) } else { 0.5 };
    (lo - pad, hi + pad)
}

/// Box plot of main metric `m`: box p25–p75, median line, whiskers p5–p95, dots beyond, a
/// black cross at the nominal value.
pub(super) fn box_plot(data: &SweepData, m: usize) -> Result<String> {
    box_plot_sized(data, m, 12)
}

/// [`box_plot`] with labels of `font` px (12 on the sweep page; larger in the report, whose
/// figures scale down to a phone's width).
pub(crate) fn box_plot_sized(data: &SweepData, m: usize, font: u32) -> Result<String> {
    let metric = &data.metrics[m];
    let id = format!("sweep-box-{metric}");
    let (u, f) = unit(metric);
    let cols: Vec<Vec<f64>> = data
        .controllers
        .iter()
        .map(|c| c.values.get(m).map_or_else(Vec::new, |v| sorted(v)))
        .collect();
    let nominal: Vec<Option<f64>> = data
        .controllers
        .iter()
        .map(|c| c.nominal.get(m).copied().flatten())
        .collect();
    let (lo, hi) = range(
        cols.iter()
            .flatten()
            .copied()
            .chain(nominal.iter().flatten().copied())
            .map(|v| v * f),
    );
    let n = data.controllers.len().max(1);
    let e = draw_err(&id);
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(&e)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(format!("{metric} per controller"), (FONT, font + 4))
            .margin(8)
            .x_label_area_size(30 * font / 12)
            .y_label_area_size(60 * font / 12)
            .build_cartesian_2d(-0.5..(n as f64 - 0.5), lo..hi)
            .map_err(&e)?;
        let labels: Vec<&str> = data.controllers.iter().map(|c| c.key.as_str()).collect();
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(n)
            .x_label_formatter(&|x| {
                let i = x.round();
                if (x - i).abs() < 1e-6 && i >= 0.0 {
                    labels
                        .get(i as usize)
                        .map_or_else(String::new, |s| (*s).to_owned())
                } else {
                    String::new()
                }
            })
            .y_desc(if u.is_empty() {
                metric.clone()
            } else {
                format!("{metric} ({u})")
            })
            .label_style((FONT, font))
            .draw()
            .map_err(&e)?;
        for (i, v) in cols.iter().enumerate() {
            let x = i as f64;
            let col = palette(i);
            if let Some(nv) = nominal[i] {
                chart
                    .draw_series([Cross::new((x, nv * f), 6, BLACK.stroke_width(2))])
                    .map_err(&e)?;
            }
            if v.is_empty() {
                continue;
            }
            let q = |p: f64| quantile(v, p) * f;
            let (p5, p25, p50, p75, p95) = (q(0.05), q(0.25), q(0.5), q(0.75), q(0.95));
            let w = 0.3;
            chart
                .draw_series([Rectangle::new(
                    [(x - w, p25), (x + w, p75)],
                    col.mix(0.35).filled(),
                )])
                .map_err(&e)?;
            let lines = [
                vec![(x - w, p50), (x + w, p50)],
                vec![(x, p75), (x, p95)],
                vec![(x, p25), (x, p5)],
                vec![(x - w / 2.0, p95), (x + w / 2.0, p95)],
                vec![(x - w / 2.0, p5), (x + w / 2.0, p5)],
            ];
            chart
                .draw_series(
                    lines
                        .into_iter()
                        .map(|l| PathElement::new(l, col.stroke_width(2))),
                )
                .map_err(&e)?;
            let outside = v.iter().map(|y| y * f).filter(|y| *y < p5 || *y > p95);
            chart
                .draw_series(outside.map(|y| Circle::new((x, y), 2, col.filled())))
                .map_err(&e)?;
        }
        root.present().map_err(&e)?;
    }
    Ok(with_title(
        &buf,
        &format!("Box plot of {metric}: box p25–p75, line p50, whiskers p5–p95, × nominal"),
    ))
}

/// Main metric `m` against varied key `j`, one colour per controller; `None` when the key has
/// no numeric sample.
pub(super) fn scatter(data: &SweepData, m: usize, j: usize) -> Result<Option<String>> {
    let metric = &data.metrics[m];
    let key = &data.keys[j];
    let (u, f) = unit(metric);
    let pairs: Vec<Vec<(f64, f64)>> = data
        .controllers
        .iter()
        .map(|c| match (c.samples.get(j), c.values.get(m)) {
            (Some(x), Some(y)) => x
                .iter()
                .zip(y)
                .filter(|(a, b)| a.is_finite() && b.is_finite())
                .map(|(a, b)| (*a, b * f))
                .collect(),
            _ => Vec::new(),
        })
        .collect();
    if pairs.iter().all(Vec::is_empty) {
        return Ok(None);
    }
    let (xlo, xhi) = range(pairs.iter().flatten().map(|p| p.0));
    let (ylo, yhi) = range(pairs.iter().flatten().map(|p| p.1));
    let id = format!("sweep-scatter-{metric}-{key}");
    let e = draw_err(&id);
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(&e)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(format!("{metric} against {key}"), (FONT, 16))
            .margin(8)
            .x_label_area_size(36)
            .y_label_area_size(60)
            .build_cartesian_2d(xlo..xhi, ylo..yhi)
            .map_err(&e)?;
        chart
            .configure_mesh()
            .x_desc(key.as_str())
            .y_desc(format!("{metric} ({u})"))
            .label_style((FONT, 12))
            .draw()
            .map_err(&e)?;
        for (i, (c, pts)) in data.controllers.iter().zip(&pairs).enumerate() {
            let col = palette(i);
            chart
                .draw_series(
                    pts.iter()
                        .map(|p| Circle::new(*p, 2, col.mix(0.6).filled())),
                )
                .map_err(&e)?
                .label(c.key.as_str())
                .legend(move |(x, y)| Circle::new((x, y), 4, col.filled()));
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .label_font((FONT, 12))
            .draw()
            .map_err(&e)?;
        root.present().map_err(&e)?;
    }
    Ok(Some(with_title(&buf, &format!("{metric} against {key}"))))
}
