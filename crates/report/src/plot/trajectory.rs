//! Fig. 5: the desired trajectory in the plane, the mapping domain, and the arm.

use plotters::prelude::*;

use super::FONT;
use crate::data::TrajectoryFigure;
use crate::error::{draw_err, Result};

/// Size of the square figure (px).
const SIZE: (u32, u32) = (560, 540);

/// The annular sector θ ∈ [θ0, θ1], r ∈ [r0, r1] as a closed polygon (m).
fn sector(f: &TrajectoryFigure) -> Vec<(f64, f64)> {
    let (a0, a1) = f.domain_angle_deg;
    let (r0, r1) = f.domain_radius_m;
    let arc = |r: f64, rev: bool| {
        (0..=48).map(move |k| {
            let k = if rev { 48 - k } else { k };
            let a = (a0 + (a1 - a0) * f64::from(k) / 48.0).to_radians();
            (r * a.cos(), r * a.sin())
        })
    };
    arc(r1, false).chain(arc(r0, true)).collect()
}

/// Fig. 5 as an SVG document.
///
/// # Errors
/// [`crate::ReportError::Draw`] if plotters fails.
pub(crate) fn trajectory(id: &str, f: &TrajectoryFigure) -> Result<String> {
    let reach = f.domain_radius_m.1.max(0.1) * 1.08;
    let e = draw_err(id);
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(&e)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                "Desired trajectory (Eq. 19), mapping domain and arm",
                (FONT, 15),
            )
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(50)
            .build_cartesian_2d(-0.06..reach, -0.06..reach)
            .map_err(&e)?;
        chart
            .configure_mesh()
            .x_desc("x (m)")
            .y_desc("y (m)")
            .x_label_formatter(&|v| format!("{v:.2}"))
            .y_label_formatter(&|v| format!("{v:.2}"))
            .light_line_style(RGBColor(238, 238, 238))
            .label_style((FONT, 11))
            .axis_desc_style((FONT, 12))
            .draw()
            .map_err(&e)?;
        let dom = sector(f);
        let fill = RGBColor(190, 215, 245);
        chart
            .draw_series(core::iter::once(Polygon::new(
                dom.clone(),
                fill.mix(0.5).filled(),
            )))
            .map_err(&e)?
            .label("mapping domain")
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 18, y + 5)], fill.filled()));
        let mut outline = dom;
        if let Some(&p) = outline.first() {
            outline.push(p);
        }
        chart
            .draw_series(core::iter::once(PathElement::new(
                outline,
                RGBColor(90, 130, 190),
            )))
            .map_err(&e)?;
        let blue = RGBColor(31, 119, 180);
        chart
            .draw_series(LineSeries::new(
                f.desired.iter().copied(),
                blue.stroke_width(1),
            ))
            .map_err(&e)?
            .label("desired p_d(t)")
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], blue.stroke_width(2))
            });
        let arm = RGBColor(60, 60, 60);
        for pose in &f.poses {
            let pts = vec![(0.0, 0.0), pose.elbow, pose.tip];
            chart
                .draw_series(core::iter::once(PathElement::new(pts, arm.stroke_width(3))))
                .map_err(&e)?;
            chart
                .draw_series(
                    [(0.0, 0.0), pose.elbow, pose.tip]
                        .into_iter()
                        .map(|p| Circle::new(p, 3, arm.filled())),
                )
                .map_err(&e)?;
            let label = format!("t = {:.1} s", pose.t);
            chart
                .draw_series(core::iter::once(
                    EmptyElement::at(pose.tip) + Text::new(label, (6, -4), (FONT, 11)),
                ))
                .map_err(&e)?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(160, 160, 160))
            .label_font((FONT, 11))
            .draw()
            .map_err(&e)?;
        root.present().map_err(&e)?;
    }
    Ok(buf)
}
