//! Fig. 5: the desired trajectory in the plane, the mapping domain, and the arm.

use plotters::prelude::*;

use super::FONT;
use crate::data::{ArmPose, TrajectoryFigure};
use crate::error::{draw_err, Result};
use plotters::coord::types::RangedCoordf64;

/// Size of the figure as displayed (px).
const SIZE: (u32, u32) = (560, 540);
/// Drawing scale: the figure is drawn at `S` times its displayed size (plotters rounds to whole
/// pixels, which makes a dense path jitter) and the SVG's width and height are set back to
/// [`SIZE`], its view box kept.
const S: u32 = 2;

/// `v` px at the drawing scale.
const fn px(v: u32) -> u32 {
    v * S
}

/// `v` px at the drawing scale, signed.
const fn spx(v: i32) -> i32 {
    v * S as i32
}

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

/// The arm at each pose: links base–elbow–tip, joints as dots, the time beside the tip.
fn draw_poses<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    poses: &[ArmPose],
) -> core::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let arm = RGBColor(60, 60, 60);
    for pose in poses {
        let pts = vec![(0.0, 0.0), pose.elbow, pose.tip];
        chart.draw_series(core::iter::once(PathElement::new(
            pts,
            arm.stroke_width(px(3)),
        )))?;
        chart.draw_series(
            [(0.0, 0.0), pose.elbow, pose.tip]
                .into_iter()
                .map(|p| Circle::new(p, px(3), arm.filled())),
        )?;
        let label = format!("t = {:.1} s", pose.t);
        chart.draw_series(core::iter::once(
            EmptyElement::at(pose.tip) + Text::new(label, (spx(6), spx(-4)), (FONT, px(19))),
        ))?;
    }
    Ok(())
}

/// Fig. 5 as an SVG document.
///
/// # Errors
/// [`crate::ReportError::Draw`] if plotters fails.
pub(crate) fn trajectory(id: &str, title: &str, f: &TrajectoryFigure) -> Result<String> {
    let reach = f.domain_radius_m.1.max(0.1) * 1.08;
    // Down and left far enough for every drawn elbow (it dips below y = 0 at the start).
    let low = f
        .poses
        .iter()
        .flat_map(|p| [p.elbow.0, p.elbow.1])
        .filter(|v| v.is_finite())
        .fold(-0.06_f64, |m, v| m.min(v - 0.03));
    let e = draw_err(id);
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (px(SIZE.0), px(SIZE.1))).into_drawing_area();
        root.fill(&WHITE).map_err(&e)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, (FONT, px(19)))
            .margin(px(10))
            .x_label_area_size(px(36))
            .y_label_area_size(px(50))
            .build_cartesian_2d(low..reach, low..reach)
            .map_err(&e)?;
        chart
            .configure_mesh()
            .x_desc("x (m)")
            .y_desc("y (m)")
            .x_label_formatter(&|v| format!("{v:.2}"))
            .y_label_formatter(&|v| format!("{v:.2}"))
            .light_line_style(RGBColor(238, 238, 238))
            .label_style((FONT, px(19)))
            .axis_desc_style((FONT, px(19)))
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
            .legend(move |(x, y)| {
                Rectangle::new([(x, y - spx(5)), (x + spx(18), y + spx(5))], fill.filled())
            });
        let mut outline = dom;
        if let Some(&p) = outline.first() {
            outline.push(p);
        }
        chart
            .draw_series(core::iter::once(PathElement::new(
                outline,
                RGBColor(90, 130, 190).stroke_width(px(1)),
            )))
            .map_err(&e)?;
        let blue = RGBColor(31, 119, 180);
        chart
            .draw_series(LineSeries::new(
                f.desired.iter().copied(),
                blue.stroke_width(px(1)),
            ))
            .map_err(&e)?
            .label("desired p_d(t)")
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + spx(18), y)], blue.stroke_width(px(2)))
            });
        draw_poses(&mut chart, &f.poses).map_err(&e)?;
        chart
            .configure_series_labels()
            .legend_area_size(px(26))
            .margin(px(10))
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(160, 160, 160))
            .label_font((FONT, px(19)))
            .draw()
            .map_err(&e)?;
        root.present().map_err(&e)?;
    }
    let drawn = format!("width=\"{}\" height=\"{}\"", px(SIZE.0), px(SIZE.1));
    let shown = format!("width=\"{}\" height=\"{}\"", SIZE.0, SIZE.1);
    Ok(super::with_title(&buf.replacen(&drawn, &shown, 1), title))
}
