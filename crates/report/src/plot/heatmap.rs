//! Heat maps of a field over angle × radius, with a colour bar.

use plotters::prelude::*;

use super::{fmt_tick, value_range, FONT};
use crate::data::Surface;
use crate::error::{draw_err, ReportError, Result};

/// Width and height of one heat-map panel (px).
const SIZE: (u32, u32) = (330, 250);
/// Width of the colour-bar strip (px).
const BAR_W: u32 = 78;
/// Steps of the colour bar.
const BAR_STEPS: usize = 48;

/// How values map to colours.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Scale {
    /// Viridis from the minimum to the maximum: for values.
    Sequential,
    /// Blue–white–red symmetric about zero: for errors.
    Diverging,
}

/// Viridis, piecewise linear through 9 anchors.
fn viridis(u: f64) -> RGBColor {
    const A: [(u8, u8, u8); 9] = [
        (68, 1, 84),
        (71, 44, 122),
        (59, 81, 139),
        (44, 113, 142),
        (33, 144, 141),
        (39, 173, 129),
        (92, 200, 99),
        (170, 220, 50),
        (253, 231, 37),
    ];
    lerp_anchors(&A, u)
}

/// Blue (−) – white (0) – red (+).
fn diverging(u: f64) -> RGBColor {
    const A: [(u8, u8, u8); 5] = [
        (33, 102, 172),
        (146, 197, 222),
        (247, 247, 247),
        (244, 165, 130),
        (178, 24, 43),
    ];
    lerp_anchors(&A, u)
}

fn lerp_anchors(a: &[(u8, u8, u8)], u: f64) -> RGBColor {
    let u = if u.is_finite() {
        u.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let s = u * (a.len() - 1) as f64;
    let i = (s.floor() as usize).min(a.len() - 2);
    let f = s - i as f64;
    let mix = |p: u8, q: u8| (f64::from(p) + f * (f64::from(q) - f64::from(p))).round() as u8;
    RGBColor(
        mix(a[i].0, a[i + 1].0),
        mix(a[i].1, a[i + 1].1),
        mix(a[i].2, a[i + 1].2),
    )
}

/// Cell edges of a grid: midpoints between nodes, half a step beyond the ends.
fn edges(g: &[f64]) -> Vec<f64> {
    let n = g.len();
    if n == 1 {
        return vec![g[0] - 0.5, g[0] + 0.5];
    }
    let mut e = Vec::with_capacity(n + 1);
    e.push(g[0] - 0.5 * (g[1] - g[0]));
    e.extend(g.windows(2).map(|w| 0.5 * (w[0] + w[1])));
    e.push(g[n - 1] + 0.5 * (g[n - 1] - g[n - 2]));
    e
}

fn check(id: &str, s: &Surface) -> Result<()> {
    let (na, nr) = (s.angle_deg.len(), s.radius_m.len());
    let bad = |message: String| ReportError::BadData {
        what: format!("{id}: {}", s.title),
        message,
    };
    if na == 0 || nr == 0 {
        return Err(bad("empty grid".to_owned()));
    }
    if s.z.len() != na * nr {
        return Err(bad(format!("{} values for a {nr} × {na} grid", s.z.len())));
    }
    let increasing = |g: &[f64]| g.windows(2).all(|w| w[1] > w[0]);
    if !increasing(&s.angle_deg) || !increasing(&s.radius_m) {
        return Err(bad("grid axes must increase".to_owned()));
    }
    Ok(())
}

/// One heat-map panel of `s` (x: angle in degrees, y: radius in m) with its colour bar, as an
/// SVG document.
///
/// # Errors
/// [`ReportError::BadData`] if the grid is empty, not increasing or `z` has the wrong length;
/// [`ReportError::Draw`] if plotters fails.
pub(crate) fn heatmap(id: &str, s: &Surface, scale: Scale) -> Result<String> {
    check(id, s)?;
    let (zmin, zmax) = match scale {
        Scale::Sequential => value_range(&s.z, 0.0),
        Scale::Diverging => {
            let m =
                s.z.iter()
                    .filter(|v| v.is_finite())
                    .fold(0.0_f64, |m, v| m.max(v.abs()));
            let m = if m > 0.0 { m } else { 1.0 };
            (-m, m)
        }
    };
    let color = |z: f64| {
        let u = (z - zmin) / (zmax - zmin);
        match scale {
            Scale::Sequential => viridis(u),
            Scale::Diverging => diverging(u),
        }
    };
    let (ea, er) = (edges(&s.angle_deg), edges(&s.radius_m));
    let na = s.angle_deg.len();
    let e = draw_err(id);
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(&e)?;
        let (left, right) = root.split_horizontally(SIZE.0 - BAR_W);
        let title = if s.unit.is_empty() {
            s.title.clone()
        } else {
            format!("{} ({})", s.title, s.unit)
        };
        let mut chart = ChartBuilder::on(&left)
            .caption(title, (FONT, 13))
            .margin(6)
            .x_label_area_size(34)
            .y_label_area_size(52)
            .build_cartesian_2d(ea[0]..ea[na], er[0]..er[er.len() - 1])
            .map_err(&e)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("angle θ (°)")
            .y_desc("radius r (m)")
            .x_labels(5)
            .y_labels(5)
            .x_label_formatter(&|v| format!("{v:.0}"))
            .y_label_formatter(&|v| format!("{v:.2}"))
            .label_style((FONT, 11))
            .axis_desc_style((FONT, 12))
            .draw()
            .map_err(&e)?;
        let cells = s.z.iter().enumerate().map(|(k, &z)| {
            let (ir, ia) = (k / na, k % na);
            Rectangle::new(
                [(ea[ia], er[ir]), (ea[ia + 1], er[ir + 1])],
                color(z).filled(),
            )
        });
        chart.draw_series(cells).map_err(&e)?;

        let mut bar = ChartBuilder::on(&right)
            .margin_top(30)
            .margin_bottom(40)
            .margin_right(4)
            .set_label_area_size(LabelAreaPosition::Right, 54)
            .build_cartesian_2d(0.0..1.0, zmin..zmax)
            .map_err(&e)?;
        bar.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_labels(5)
            .y_label_formatter(&|v| fmt_tick(*v, zmax - zmin))
            .label_style((FONT, 10))
            .draw()
            .map_err(&e)?;
        let dz = (zmax - zmin) / BAR_STEPS as f64;
        bar.draw_series((0..BAR_STEPS).map(|i| {
            let z0 = zmin + dz * i as f64;
            Rectangle::new([(0.0, z0), (1.0, z0 + dz)], color(z0 + 0.5 * dz).filled())
        }))
        .map_err(&e)?;
        root.present().map_err(&e)?;
    }
    Ok(buf)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn surface(na: usize, nr: usize) -> Surface {
        let angle_deg: Vec<f64> = (0..na).map(|i| 90.0 * i as f64 / (na - 1) as f64).collect();
        let radius_m: Vec<f64> = (0..nr)
            .map(|i| 0.295 + 0.2 * i as f64 / (nr - 1) as f64)
            .collect();
        let z = radius_m
            .iter()
            .flat_map(|r| angle_deg.iter().map(move |a| r * a.to_radians().cos()))
            .collect();
        Surface {
            title: "J 11".into(),
            unit: "m".into(),
            angle_deg,
            radius_m,
            z,
        }
    }

    #[test]
    fn draws_one_rect_per_cell() {
        let svg = heatmap("t", &surface(7, 5), Scale::Sequential).unwrap();
        assert!(svg.starts_with("<svg"));
        assert!(svg.matches("<rect").count() >= 35 + BAR_STEPS);
        assert!(heatmap("t", &surface(7, 5), Scale::Diverging).is_ok());
    }

    #[test]
    fn refuses_wrong_sizes() {
        let mut s = surface(4, 3);
        s.z.pop();
        assert!(matches!(
            heatmap("t", &s, Scale::Sequential),
            Err(ReportError::BadData { .. })
        ));
    }

    #[test]
    fn colour_maps_span_their_anchors() {
        assert_eq!(viridis(0.0), RGBColor(68, 1, 84));
        assert_eq!(viridis(1.0), RGBColor(253, 231, 37));
        assert_eq!(diverging(0.5), RGBColor(247, 247, 247));
    }
}
