//! A small SVG writer for the report's own charts: coordinates in tenths of a pixel (no
//! stair-stepping), text in px at 1×, a `<title>` on every document.

use core::fmt::Write as _;

use crate::html::escape;

/// Smallest text size of any chart, in the chart's own units (px at its drawn size). Charts
/// scale down to the page's width (at most to about 0.64 of their size on a 400 px phone, a
/// heat-map pair), so 16 units stay above 10 px there.
pub(crate) const TEXT: f64 = 16.0;
/// Title size (chart units).
pub(crate) const TITLE: f64 = 17.0;

/// An SVG document being written.
#[derive(Debug)]
pub(crate) struct Svg {
    buf: String,
}

/// Horizontal text anchor.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Anchor {
    /// Left-aligned at x.
    Start,
    /// Centred on x.
    Middle,
    /// Right-aligned at x.
    End,
}

impl Anchor {
    fn as_str(self) -> &'static str {
        match self {
            Anchor::Start => "start",
            Anchor::Middle => "middle",
            Anchor::End => "end",
        }
    }
}

impl Svg {
    /// A `w` × `h` px document titled `title` (the `<title>` element), white background.
    pub(crate) fn new(w: f64, h: f64, title: &str) -> Self {
        let mut buf = String::with_capacity(64 * 1024);
        let _ = write!(
            buf,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w:.0}\" height=\"{h:.0}\" \
             viewBox=\"0 0 {w:.0} {h:.0}\" font-family=\"sans-serif\" role=\"img\">\
             <title>{}</title><rect width=\"{w:.0}\" height=\"{h:.0}\" fill=\"#fff\"/>",
            escape(title)
        );
        Svg { buf }
    }

    /// Text at (x, y) (baseline), `size` px.
    pub(crate) fn text(&mut self, x: f64, y: f64, size: f64, anchor: Anchor, s: &str) {
        let _ = write!(
            self.buf,
            "<text x=\"{x:.1}\" y=\"{y:.1}\" font-size=\"{size:.0}\" text-anchor=\"{}\" \
             fill=\"#222\">{}</text>",
            anchor.as_str(),
            escape(s)
        );
    }

    /// Bold text.
    pub(crate) fn title(&mut self, x: f64, y: f64, s: &str) {
        let _ = write!(
            self.buf,
            "<text x=\"{x:.1}\" y=\"{y:.1}\" font-size=\"{TITLE:.0}\" font-weight=\"bold\" \
             text-anchor=\"middle\" fill=\"#222\">{}</text>",
            escape(s)
        );
    }

    /// Text rotated by −90° about (x, y) (a y-axis description).
    pub(crate) fn vtext(&mut self, x: f64, y: f64, s: &str) {
        let _ = write!(
            self.buf,
            "<text x=\"{x:.1}\" y=\"{y:.1}\" font-size=\"{TEXT:.0}\" text-anchor=\"middle\" \
             fill=\"#222\" transform=\"rotate(-90 {x:.1} {y:.1})\">{}</text>",
            escape(s)
        );
    }

    /// A straight line.
    pub(crate) fn line(
        &mut self,
        (x1, y1): (f64, f64),
        (x2, y2): (f64, f64),
        stroke: &str,
        w: f64,
    ) {
        let _ = write!(
            self.buf,
            "<line x1=\"{x1:.1}\" y1=\"{y1:.1}\" x2=\"{x2:.1}\" y2=\"{y2:.1}\" \
             stroke=\"{stroke}\" stroke-width=\"{w}\"/>"
        );
    }

    /// A rectangle.
    pub(crate) fn rect(
        &mut self,
        (x, y): (f64, f64),
        (w, h): (f64, f64),
        fill: &str,
        stroke: &str,
    ) {
        let _ = write!(
            self.buf,
            "<rect x=\"{x:.1}\" y=\"{y:.1}\" width=\"{w:.1}\" height=\"{h:.1}\" \
             fill=\"{fill}\" stroke=\"{stroke}\"/>"
        );
    }

    /// A polyline through `pts` (px), `dash` an SVG dash array or empty.
    pub(crate) fn polyline(&mut self, pts: &[(f64, f64)], stroke: &str, w: f64, dash: &str) {
        if pts.is_empty() {
            return;
        }
        let _ = write!(
            self.buf,
            "<polyline fill=\"none\" stroke=\"{stroke}\" stroke-width=\"{w}\" \
             stroke-linejoin=\"round\""
        );
        if !dash.is_empty() {
            let _ = write!(self.buf, " stroke-dasharray=\"{dash}\"");
        }
        self.buf.push_str(" points=\"");
        for (x, y) in pts {
            let _ = write!(self.buf, "{x:.1},{y:.1} ");
        }
        self.buf.push_str("\"/>");
    }

    /// An embedded raster image (a `data:` URI), scaled to the box without smoothing.
    pub(crate) fn image(&mut self, (x, y): (f64, f64), (w, h): (f64, f64), data_uri: &str) {
        let _ = write!(
            self.buf,
            "<image x=\"{x:.1}\" y=\"{y:.1}\" width=\"{w:.1}\" height=\"{h:.1}\" \
             preserveAspectRatio=\"none\" style=\"image-rendering:pixelated\" \
             href=\"{data_uri}\"/>"
        );
    }

    /// The finished document.
    pub(crate) fn finish(mut self) -> String {
        self.buf.push_str("</svg>\n");
        self.buf
    }
}

/// A colour as `#rrggbb`.
pub(crate) fn hex((r, g, b): (u8, u8, u8)) -> String {
    format!("#{r:02x}{g:02x}{b:02x}")
}

/// About `n` "nice" ticks (steps 1, 2 or 5 × 10^k) inside [lo, hi].
pub(crate) fn nice_ticks(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let span = hi - lo;
    if !(span.is_finite() && span > 0.0) || n == 0 {
        return vec![lo];
    }
    let raw = span / n as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// A tick label for `v` with the decimals a step of `step` needs.
pub(crate) fn tick_label(v: f64, step: f64) -> String {
    let v = if v.abs() < 1e-9 * step.abs() { 0.0 } else { v };
    if step.abs() >= 1e5 || (step.abs() < 1e-4 && step != 0.0) {
        return format!("{v:.1e}");
    }
    let decimals = if step > 0.0 {
        (-step.log10() - 1e-9).ceil().max(0.0) as usize
    } else {
        0
    };
    let scaled = step * 10f64.powi(decimals as i32);
    let decimals = if (scaled - scaled.round()).abs() > 1e-6 {
        decimals + 1
    } else {
        decimals
    };
    format!("{v:.decimals$}")
}

/// A decade label: `0.01`, `1`, `100`, or `1e-5`.
pub(crate) fn decade_label(k: i32) -> String {
    if (-3..=3).contains(&k) {
        let v = 10f64.powi(k);
        tick_label(v, v)
    } else {
        format!("1e{k}")
    }
}

/// A rough text width (px) of `s` at `size` px (sans-serif averages about 0.58 em).
pub(crate) fn text_width(s: &str, size: f64) -> f64 {
    s.chars().count() as f64 * size * 0.58
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_nice_and_inside() {
        assert_eq!(nice_ticks(0.0, 20.0, 5), vec![0.0, 5.0, 10.0, 15.0, 20.0]);
        let t = nice_ticks(0.295, 0.495, 4);
        assert!(
            t.iter().all(|v| (0.295..=0.495).contains(v)) && t.len() >= 3,
            "{t:?}"
        );
        assert_eq!(tick_label(0.30000000000000004, 0.05), "0.30");
        assert_eq!(tick_label(12.0, 5.0), "12");
        assert_eq!(tick_label(2.5, 2.5), "2.5");
        assert_eq!(tick_label(0.45, 0.4 - 0.35), "0.45");
        assert_eq!(decade_label(-2), "0.01");
        assert_eq!(decade_label(-6), "1e-6");
    }

    #[test]
    fn documents_have_a_title_and_escape_text() {
        let mut s = Svg::new(100.0, 50.0, "a < b");
        s.text(1.0, 2.0, TEXT, Anchor::Start, "x & y");
        let d = s.finish();
        assert!(d.contains("<title>a &lt; b</title>") && d.contains("x &amp; y"));
        assert!(d.trim_end().ends_with("</svg>"));
    }
}
