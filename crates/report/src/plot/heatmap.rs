//! Heat maps of a field over angle × radius, with a colour bar: one pixel per grid node of an
//! embedded PNG (so a 91 × 51 grid costs ~19 kB), drawn without smoothing.

use super::png::{base64, png_rgb};
use super::svg::{hex, nice_ticks, text_width, tick_label, Anchor, Svg, TEXT};
use crate::data::Surface;
use crate::error::{ReportError, Result};

/// Width and height of one heat-map panel (chart units; drawn at most this size, scaled down
/// to the page's width): two pairs fit side by side in 1180 px, one pair in a 400 px phone.
pub(crate) const SIZE: (u32, u32) = (290, 272);
const LEFT: f64 = 62.0;
const RIGHT: f64 = 86.0;
/// Room for a title of two lines.
const TOP: f64 = 48.0;
const BOTTOM: f64 = 48.0;

/// How values map to colours.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Scale {
    /// Viridis from the minimum to the maximum: for values.
    Sequential,
    /// Blue–white–red symmetric about zero: for errors.
    Diverging,
}

/// Viridis, piecewise linear through 9 anchors.
fn viridis(u: f64) -> (u8, u8, u8) {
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
fn diverging(u: f64) -> (u8, u8, u8) {
    const A: [(u8, u8, u8); 5] = [
        (33, 102, 172),
        (146, 197, 222),
        (247, 247, 247),
        (244, 165, 130),
        (178, 24, 43),
    ];
    lerp_anchors(&A, u)
}

fn lerp_anchors(a: &[(u8, u8, u8)], u: f64) -> (u8, u8, u8) {
    let u = if u.is_finite() {
        u.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let s = u * (a.len() - 1) as f64;
    let i = (s.floor() as usize).min(a.len() - 2);
    let f = s - i as f64;
    let mix = |p: u8, q: u8| (f64::from(p) + f * (f64::from(q) - f64::from(p))).round() as u8;
    (
        mix(a[i].0, a[i + 1].0),
        mix(a[i].1, a[i + 1].1),
        mix(a[i].2, a[i + 1].2),
    )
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

/// The outer edges of a grid of nodes: half a step beyond the first and last node.
fn span(g: &[f64]) -> (f64, f64) {
    match g {
        [] => (0.0, 1.0),
        [a] => (a - 0.5, a + 0.5),
        [a, b, ..] => {
            let n = g.len();
            let (y, z) = (g[n - 2], g[n - 1]);
            (a - 0.5 * (b - a), z + 0.5 * (z - y))
        }
    }
}

/// `title` in at most two lines of `width` units at [`TEXT`] size, split at a space (a longer
/// second line is left to overflow rather than cut).
fn title_lines(title: &str, width: f64) -> Vec<String> {
    if text_width(title, TEXT) <= width {
        return vec![title.to_owned()];
    }
    let words: Vec<&str> = title.split(' ').collect();
    let split = (1..words.len())
        .rev()
        .find(|&k| text_width(&words[..k].join(" "), TEXT) <= width)
        .unwrap_or(1);
    vec![words[..split].join(" "), words[split..].join(" ")]
}

/// The colour of value `z` on `scale` over (zmin, zmax) (grey where not finite).
fn colour(scale: Scale, (zmin, zmax): (f64, f64), z: f64) -> (u8, u8, u8) {
    if !z.is_finite() {
        return (200, 200, 200);
    }
    let u = (z - zmin) / (zmax - zmin);
    match scale {
        Scale::Sequential => viridis(u),
        Scale::Diverging => diverging(u),
    }
}

/// The plot area in chart units: left, top, width, height.
fn plot_area() -> (f64, f64, f64, f64) {
    let (w, h) = (f64::from(SIZE.0), f64::from(SIZE.1));
    (LEFT, TOP, w - LEFT - RIGHT, h - TOP - BOTTOM)
}

/// The angle and radius axes: ticks, tick labels and descriptions.
fn axes(svg: &mut Svg, s: &Surface) {
    let (_, _, pw, ph) = plot_area();
    let h = f64::from(SIZE.1);
    let (na, nr) = (s.angle_deg.len(), s.radius_m.len());
    let (a0, a1) = span(&s.angle_deg);
    let (r0, r1) = span(&s.radius_m);
    let xt = nice_ticks(s.angle_deg[0], s.angle_deg[na - 1], 4);
    let xstep = xt.get(1).zip(xt.first()).map_or(1.0, |(b, a)| b - a);
    for &t in &xt {
        let x = LEFT + (t - a0) / (a1 - a0) * pw;
        svg.line((x, TOP + ph), (x, TOP + ph + 4.0), "#666", 1.0);
        let label = tick_label(t, xstep);
        svg.text(x, TOP + ph + 19.0, TEXT, Anchor::Middle, &label);
    }
    let yt = nice_ticks(s.radius_m[0], s.radius_m[nr - 1], 4);
    let ystep = yt.get(1).zip(yt.first()).map_or(1.0, |(b, a)| b - a);
    for &t in &yt {
        let y = TOP + ph - (t - r0) / (r1 - r0) * ph;
        svg.line((LEFT - 4.0, y), (LEFT, y), "#666", 1.0);
        let label = tick_label(t, ystep);
        svg.text(LEFT - 6.0, y + 5.0, TEXT, Anchor::End, &label);
    }
    let desc = "angle θ (°)";
    svg.text(LEFT + pw / 2.0, h - 8.0, TEXT, Anchor::Middle, desc);
    svg.vtext(15.0, TOP + ph / 2.0, "radius r (m)");
}

/// The colour bar right of the plot area, with its ticks.
fn colour_bar(svg: &mut Svg, scale: Scale, (zmin, zmax): (f64, f64)) {
    const STEPS: usize = 40;
    let (_, _, pw, ph) = plot_area();
    let bx = LEFT + pw + 8.0;
    let dz = (zmax - zmin) / STEPS as f64;
    for i in 0..STEPS {
        let y = TOP + ph - (i + 1) as f64 * ph / STEPS as f64;
        let c = hex(colour(scale, (zmin, zmax), zmin + dz * (i as f64 + 0.5)));
        svg.rect((bx, y), (12.0, ph / STEPS as f64 + 0.3), &c, "none");
    }
    svg.rect((bx, TOP), (12.0, ph), "none", "#666");
    let bt = nice_ticks(zmin, zmax, 5);
    let bstep = bt
        .get(1)
        .zip(bt.first())
        .map_or(zmax - zmin, |(b, a)| b - a);
    for &t in &bt {
        let y = TOP + ph - (t - zmin) / (zmax - zmin) * ph;
        svg.line((bx + 12.0, y), (bx + 15.0, y), "#666", 1.0);
        let label = tick_label(t, bstep);
        svg.text(bx + 17.0, y + 5.0, TEXT, Anchor::Start, &label);
    }
}

/// One heat-map panel of `s` (x: angle in degrees, y: radius in m) with its colour bar over
/// `range` (values outside are drawn at its ends), as an SVG document. `note`, if not empty,
/// is written under the title (e.g. "|e| < 1e-12: shown as 0").
///
/// # Errors
/// [`ReportError::BadData`] if the grid is empty, not increasing or `z` has the wrong length.
pub(crate) fn heatmap(
    id: &str,
    s: &Surface,
    scale: Scale,
    (zmin, zmax): (f64, f64),
    note: &str,
) -> Result<String> {
    check(id, s)?;
    let range = if zmax > zmin {
        (zmin, zmax)
    } else {
        (zmin - 0.5, zmin + 0.5)
    };
    let (na, nr) = (s.angle_deg.len(), s.radius_m.len());
    // The PNG's rows run from the largest radius (top) down.
    let rgb: Vec<(u8, u8, u8)> = (0..nr)
        .rev()
        .flat_map(|ir| (0..na).map(move |ia| ir * na + ia))
        .map(|k| colour(scale, range, s.z[k]))
        .collect();
    let png = png_rgb(na, &rgb).map_err(crate::error::draw_err(id))?;
    let uri = format!("data:image/png;base64,{}", base64(&png));
    let w = f64::from(SIZE.0);
    let (_, _, pw, ph) = plot_area();
    let title = if s.unit.is_empty() {
        s.title.clone()
    } else {
        format!("{} ({})", s.title, s.unit)
    };
    let mut svg = Svg::new(w, f64::from(SIZE.1), &title);
    for (k, line) in title_lines(&title, w - 6.0).iter().enumerate() {
        svg.text(w / 2.0, 18.0 + 19.0 * k as f64, TEXT, Anchor::Middle, line);
    }
    svg.image((LEFT, TOP), (pw, ph), &uri);
    if !note.is_empty() {
        svg.text(LEFT + pw / 2.0, TOP + ph / 2.0, TEXT, Anchor::Middle, note);
    }
    svg.rect((LEFT, TOP), (pw, ph), "none", "#666");
    axes(&mut svg, s);
    colour_bar(&mut svg, scale, range);
    Ok(svg.finish())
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
    fn one_image_pixel_per_node_and_a_title() {
        let svg = heatmap("t", &surface(91, 51), Scale::Sequential, (0.0, 0.5), "").unwrap();
        assert!(svg.contains("<title>J 11 (m)</title>"));
        assert_eq!(svg.matches("<image").count(), 1);
        assert!(svg.len() < 40_000, "{} bytes", svg.len());
        let ok = heatmap("t", &surface(7, 5), Scale::Diverging, (-1.0, 1.0), "zero");
        assert!(ok.unwrap().contains(">zero</text>"));
    }

    #[test]
    fn refuses_wrong_sizes() {
        let mut s = surface(4, 3);
        s.z.pop();
        assert!(matches!(
            heatmap("t", &s, Scale::Sequential, (0.0, 1.0), ""),
            Err(ReportError::BadData { .. })
        ));
    }

    #[test]
    fn colour_maps_span_their_anchors() {
        assert_eq!(viridis(0.0), (68, 1, 84));
        assert_eq!(viridis(1.0), (253, 231, 37));
        assert_eq!(diverging(0.5), (247, 247, 247));
    }
}
