//! Line charts of time series and x–y paths, written as SVG directly: legend above the plot
//! (never over the data), coordinates to a tenth of a pixel, logarithmic axes over the range
//! of the data's positive values.

use plotters::style::RGBColor;

use super::svg::{decade_label, hex, nice_ticks, text_width, tick_label, Anchor, Svg, TEXT};
use super::{downsample, value_range};

/// Left, right, bottom margins of the plot area (px).
const LEFT: f64 = 80.0;
const RIGHT: f64 = 16.0;
const BOTTOM: f64 = 48.0;
/// Height of one legend row (px).
const LEGEND_ROW: f64 = 21.0;
/// Space after a legend entry (px; `text_width` is an estimate, so generous).
const LEGEND_GAP: f64 = 26.0;

/// One line of a chart.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Line<'a> {
    /// Legend text (empty: not in the legend).
    pub(crate) label: &'a str,
    /// Abscissae.
    pub(crate) x: &'a [f64],
    /// Ordinates (same length as `x`).
    pub(crate) y: &'a [f64],
    /// Colour.
    pub(crate) color: RGBColor,
    /// Stroke width (px).
    pub(crate) width: f64,
    /// SVG dash array (empty: solid).
    pub(crate) dash: &'static str,
}

/// How a chart maps ordinates.
#[derive(Debug, Clone, Copy)]
pub(crate) struct YAxis {
    /// Multiplies every ordinate (e.g. 1000 to plot metres as mm).
    pub(crate) scale: f64,
    /// Logarithmic axis: from the 0.5 % quantile of the positive values (rounded down to a
    /// decade) to just above their maximum; smaller values, zeros included, are drawn at the
    /// bottom.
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

    /// A logarithmic axis with `scale`.
    pub(crate) fn log(scale: f64) -> Self {
        YAxis {
            scale,
            log: true,
            range: None,
        }
    }
}

/// A chart: what to draw and how.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Chart<'a> {
    /// Title (above the legend) and the SVG's `<title>`.
    pub(crate) title: &'a str,
    /// Axis descriptions.
    pub(crate) x_desc: &'a str,
    /// Axis descriptions.
    pub(crate) y_desc: &'a str,
    /// Size (px at 1×).
    pub(crate) size: (u32, u32),
    /// The ordinate axis.
    pub(crate) y: YAxis,
    /// Fixed abscissa range (default: the data's).
    pub(crate) x_range: Option<(f64, f64)>,
    /// An x–y path (equal scales on both axes, no time ordering) rather than a time series.
    pub(crate) path: bool,
}

impl<'a> Chart<'a> {
    /// A time-series chart.
    pub(crate) fn new(
        title: &'a str,
        (x_desc, y_desc): (&'a str, &'a str),
        size: (u32, u32),
    ) -> Self {
        Chart {
            title,
            x_desc,
            y_desc,
            size,
            y: YAxis::linear(1.0),
            x_range: None,
            path: false,
        }
    }
}

/// The `q` quantile of the positive values of `v`.
fn positive_quantile(v: impl Iterator<Item = f64>, q: f64) -> Option<(f64, f64)> {
    let mut s: Vec<f64> = v.filter(|x| x.is_finite() && *x > 0.0).collect();
    if s.is_empty() {
        return None;
    }
    s.sort_by(f64::total_cmp);
    let at = s[((s.len() - 1) as f64 * q).round() as usize];
    Some((at, s[s.len() - 1]))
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

/// The legend rows: (label, colour, width, dash) laid out left to right, wrapped at `w`.
fn legend_layout<'a>(lines: &'a [Line<'a>], w: f64) -> Vec<Vec<&'a Line<'a>>> {
    let mut rows: Vec<Vec<&Line<'_>>> = vec![Vec::new()];
    let mut x = LEFT;
    for l in lines.iter().filter(|l| !l.label.is_empty()) {
        let need = 28.0 + text_width(l.label, TEXT) + LEGEND_GAP;
        if x + need > w - RIGHT && !rows.last().is_some_and(Vec::is_empty) {
            rows.push(Vec::new());
            x = LEFT;
        }
        x += need;
        if let Some(r) = rows.last_mut() {
            r.push(l);
        }
    }
    rows.retain(|r| !r.is_empty());
    rows
}

/// The points of each line in data units (ordinates scaled, and as log10 on a log axis is
/// applied later): a path keeps at most ~4000 points, a time series the samples inside the x
/// range, downsampled to twice the plot width.
fn line_points(c: &Chart<'_>, lines: &[Line<'_>], pw: f64) -> Vec<Vec<(f64, f64)>> {
    lines
        .iter()
        .map(|l| {
            let n = l.x.len().min(l.y.len());
            let raw = if c.path {
                let stride = (n / 4000).max(1);
                (0..n).step_by(stride).map(|i| (l.x[i], l.y[i])).collect()
            } else {
                let (lo, hi) = c.x_range.map_or((0, n), |(a, b)| {
                    (
                        l.x[..n].partition_point(|x| *x < a),
                        l.x[..n].partition_point(|x| *x <= b),
                    )
                });
                downsample(&l.x[lo..hi], &l.y[lo..hi], (2.0 * pw) as usize)
            };
            raw.into_iter().map(|(x, y)| (x, y * c.y.scale)).collect()
        })
        .collect()
}

/// The axes' ranges `((x0, x1), (y0, y1))`. On a log axis the ordinates of `pts` become
/// log10 (clamped to the bottom decade) and the y range is in decades; a path gets equal
/// scales on both axes.
fn ranges(c: &Chart<'_>, pts: &mut [Vec<(f64, f64)>], (pw, ph): (f64, f64)) -> Ranges {
    let (mut x0, mut x1) = c
        .x_range
        .unwrap_or_else(|| value_range(pts.iter().flatten().map(|p| &p.0), 0.0));
    let (mut y0, mut y1) = if c.y.log {
        let (lo, hi) =
            positive_quantile(pts.iter().flatten().map(|p| p.1), 0.005).unwrap_or((1e-3, 1.0));
        // From a whole decade below the data up to just above its maximum.
        let a = lo.log10().floor();
        let b = (hi.log10() + 0.05).max(a + 1.0);
        for p in pts.iter_mut().flatten() {
            p.1 = p.1.max(10f64.powf(a)).log10();
        }
        (a, b)
    } else {
        match c.y.range {
            Some((lo, hi)) if hi > lo => (lo, hi),
            _ => value_range(pts.iter().flatten().map(|p| &p.1), 0.05),
        }
    };
    if c.path {
        // Equal scales: widen the shorter range.
        let (ux, uy) = ((x1 - x0) / pw, (y1 - y0) / ph);
        if ux > uy {
            let m = 0.5 * (y0 + y1);
            let half = 0.5 * ux * ph;
            (y0, y1) = (m - half, m + half);
        } else {
            let m = 0.5 * (x0 + x1);
            let half = 0.5 * uy * pw;
            (x0, x1) = (m - half, m + half);
        }
    }
    ((x0, x1), (y0, y1))
}

/// `((x0, x1), (y0, y1))` of a chart.
type Ranges = ((f64, f64), (f64, f64));

/// Data to chart coordinates.
#[derive(Debug, Clone, Copy)]
struct Frame {
    top: f64,
    pw: f64,
    ph: f64,
    x: (f64, f64),
    y: (f64, f64),
}

impl Frame {
    fn px(&self, x: f64) -> f64 {
        LEFT + (x - self.x.0) / (self.x.1 - self.x.0) * self.pw
    }
    fn py(&self, y: f64) -> f64 {
        let (y0, y1) = self.y;
        self.top + self.ph - (y.clamp(y0, y1) - y0) / (y1 - y0) * self.ph
    }
}

/// The legend rows above the plot.
fn draw_legend(s: &mut Svg, legend: &[Vec<&Line<'_>>]) {
    for (k, row) in legend.iter().enumerate() {
        let y = 30.0 + LEGEND_ROW * k as f64 + 12.0;
        let mut x = LEFT;
        for l in row {
            let color = hex((l.color.0, l.color.1, l.color.2));
            s.polyline(
                &[(x, y - 4.0), (x + 22.0, y - 4.0)],
                &color,
                l.width.max(2.0),
                l.dash,
            );
            s.text(x + 28.0, y, TEXT, Anchor::Start, l.label);
            x += 28.0 + text_width(l.label, TEXT) + LEGEND_GAP;
        }
    }
}

const GRID: &str = "#e6e6e6";

/// Vertical grid lines and x tick labels.
fn draw_x_ticks(s: &mut Svg, f: &Frame) {
    let (x0, x1) = f.x;
    let xt = nice_ticks(x0, x1, ((f.pw / 80.0) as usize).max(2));
    let xstep = xt.get(1).zip(xt.first()).map_or(x1 - x0, |(b, a)| b - a);
    for &t in &xt {
        s.line((f.px(t), f.top), (f.px(t), f.top + f.ph), GRID, 1.0);
        let label = tick_label(t, xstep);
        s.text(f.px(t), f.top + f.ph + 19.0, TEXT, Anchor::Middle, &label);
    }
}

/// Horizontal grid lines and y tick labels: decades (with minor lines) on a log axis.
fn draw_y_ticks(s: &mut Svg, f: &Frame, log: bool) {
    let (y0, y1) = f.y;
    let (right, ph) = (LEFT + f.pw, f.ph);
    if log {
        let (a, b) = (y0 as i32, y1.floor() as i32);
        let every = ((b - a) / 6).max(1);
        for k in a..=b {
            for m in 2..10 {
                let v = f64::from(k) + f64::from(m).log10();
                if v < y1 {
                    s.line((LEFT, f.py(v)), (right, f.py(v)), "#f3f3f3", 1.0);
                }
            }
            if (k - a) % every == 0 {
                let y = f.py(f64::from(k));
                s.line((LEFT, y), (right, y), GRID, 1.0);
                s.text(LEFT - 6.0, y + 5.0, TEXT, Anchor::End, &decade_label(k));
            }
        }
    } else {
        let yt = nice_ticks(y0, y1, ((ph / 45.0) as usize).max(2));
        let ystep = yt.get(1).zip(yt.first()).map_or(y1 - y0, |(b, a)| b - a);
        for &t in &yt {
            s.line((LEFT, f.py(t)), (right, f.py(t)), GRID, 1.0);
            let label = tick_label(t, ystep);
            s.text(LEFT - 6.0, f.py(t) + 5.0, TEXT, Anchor::End, &label);
        }
    }
}

/// Draws `lines` as an SVG document.
pub(crate) fn line_chart(c: &Chart<'_>, lines: &[Line<'_>]) -> String {
    let (w, h) = (f64::from(c.size.0), f64::from(c.size.1));
    let legend = legend_layout(lines, w);
    let top = 30.0 + LEGEND_ROW * legend.len() as f64 + 6.0;
    let (pw, ph) = (w - LEFT - RIGHT, h - top - BOTTOM);
    let mut pts = line_points(c, lines, pw);
    let (x, y) = ranges(c, &mut pts, (pw, ph));
    let f = Frame { top, pw, ph, x, y };
    let mut s = Svg::new(w, h, c.title);
    s.title(w / 2.0, 20.0, c.title);
    draw_legend(&mut s, &legend);
    draw_x_ticks(&mut s, &f);
    draw_y_ticks(&mut s, &f, c.y.log);
    s.rect((LEFT, top), (pw, ph), "none", "#888");
    s.text(LEFT + pw / 2.0, h - 8.0, TEXT, Anchor::Middle, c.x_desc);
    s.vtext(16.0, top + ph / 2.0, c.y_desc);
    for (l, p) in lines.iter().zip(&pts) {
        let screen: Vec<(f64, f64)> = p
            .iter()
            .filter(|(x, y)| x.is_finite() && y.is_finite())
            .map(|&(x, y)| (f.px(x.clamp(f.x.0, f.x.1)), f.py(y)))
            .collect();
        s.polyline(
            &screen,
            &hex((l.color.0, l.color.1, l.color.2)),
            l.width,
            l.dash,
        );
    }
    s.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chart(y: YAxis) -> Chart<'static> {
        Chart {
            y,
            ..Chart::new("title", ("t (s)", "y"), (600, 300))
        }
    }

    #[test]
    fn draws_a_downsampled_line_with_legend_outside() {
        let x: Vec<f64> = (0..20001).map(|i| f64::from(i) * 1e-3).collect();
        let y: Vec<f64> = x.iter().map(|t| (3.0 * t).sin()).collect();
        let l = Line {
            label: "sin",
            x: &x,
            y: &y,
            color: RGBColor(200, 0, 0),
            width: 1.5,
            dash: "",
        };
        let svg = line_chart(&chart(YAxis::linear(1.0)), &[l, l]);
        assert_eq!(
            svg.matches("<polyline").count(),
            4,
            "2 lines + 2 legend swatches"
        );
        assert!(svg.contains("<title>title</title>"));
        assert!(svg.len() < 200_000, "{} bytes", svg.len());
    }

    #[test]
    fn log_axis_spans_the_positive_data_not_the_zero() {
        let x: Vec<f64> = (0..1000).map(f64::from).collect();
        let mut y: Vec<f64> = x.iter().map(|v| 1e-3 * (1.0 + v / 1000.0)).collect();
        y[0] = 0.0;
        let l = Line {
            label: "e",
            x: &x,
            y: &y,
            color: RGBColor(0, 0, 0),
            width: 1.0,
            dash: "",
        };
        let svg = line_chart(&chart(YAxis::log(1e3)), &[l]);
        // Values 1–2 (mm): decades 1 to 10, no 1e-8 on the axis.
        assert!(
            svg.contains(">1</text>") && svg.contains(">10</text>"),
            "{svg}"
        );
        assert!(!svg.contains("1e-"), "axis dragged down by the zero");
    }

    #[test]
    fn robust_range_ignores_outliers() {
        let mut v: Vec<f64> = (0..1000).map(|i| f64::from(i % 10)).collect();
        v[0] = 1e6;
        let (lo, hi) = robust_range(v, 0.002).unwrap();
        assert!(lo < 0.0 && hi < 20.0, "{lo} {hi}");
    }
}
