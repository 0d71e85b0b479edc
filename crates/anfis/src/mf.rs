//! Membership values and their analytic parameter derivatives for the trainable MF shapes.
//!
//! Definitions are MATLAB's (spec §1, the C evaluator's edge cases included); derivatives are
//! those of spec §4. At the kinks of trimf/trapmf (measure zero) one one-sided derivative is
//! used.

/// A trainable MF shape; its parameters live in a flat slice, in MATLAB's order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Shape {
    /// `gbellmf [a b c]`.
    Gbell,
    /// `gaussmf [sigma c]`.
    Gauss,
    /// `trimf [a b c]`.
    Tri,
    /// `trapmf [a b c d]`.
    Trap,
}

/// μ(x; p).
#[inline]
pub(crate) fn value(shape: Shape, p: &[f64], x: f64) -> f64 {
    match shape {
        Shape::Gbell => gbell(p, x, None),
        Shape::Gauss => gauss(p, x, None),
        Shape::Tri => tri(p, x, None),
        Shape::Trap => trap(p, x, None),
    }
}

/// μ(x; p), writing ∂μ/∂p into `d` (`d.len() == shape.n_params()`).
#[inline]
pub(crate) fn value_grad(shape: Shape, p: &[f64], x: f64, d: &mut [f64]) -> f64 {
    match shape {
        Shape::Gbell => gbell(p, x, Some(d)),
        Shape::Gauss => gauss(p, x, Some(d)),
        Shape::Tri => tri(p, x, Some(d)),
        Shape::Trap => trap(p, x, Some(d)),
    }
}

/// gbellmf: t = (x − c)/a, u = (t²)^b, μ = 1/(1 + u); u/(1+u)² = μ²u.
fn gbell(p: &[f64], x: f64, d: Option<&mut [f64]>) -> f64 {
    let (a, b, c) = (p[0], p[1], p[2]);
    let t = (x - c) / a;
    let t2 = t * t;
    if t2 == 0.0 {
        if let Some(d) = d {
            d.fill(0.0);
        }
        // MATLAB's C evaluator: b = 0 gives 0.5, b < 0 gives 0.
        return if b > 0.0 {
            1.0
        } else if b < 0.0 {
            0.0
        } else {
            0.5
        };
    }
    let ln_t2 = t2.ln();
    let u = (b * ln_t2).exp();
    let mu = 1.0 / (1.0 + u);
    if let Some(d) = d {
        let s = if u.is_finite() { mu * mu * u } else { 0.0 };
        d[0] = 2.0 * b * s / a;
        d[1] = -ln_t2 * s;
        d[2] = 2.0 * b * s / (x - c);
    }
    mu
}

/// gaussmf: μ = exp(−(x − c)²/(2σ²)).
fn gauss(p: &[f64], x: f64, d: Option<&mut [f64]>) -> f64 {
    let (s, c) = (p[0], p[1]);
    let dx = x - c;
    let mu = (-(dx * dx) / (2.0 * s * s)).exp();
    if let Some(d) = d {
        let s2 = s * s;
        d[0] = mu * dx * dx / (s2 * s);
        d[1] = mu * dx / s2;
    }
    mu
}

/// trimf (MATLAB C: shoulders when a = b or b = c, a spike when a = b = c).
#[allow(clippy::float_cmp)] // MATLAB's definition: exactly 1 at the vertex.
fn tri(p: &[f64], x: f64, d: Option<&mut [f64]>) -> f64 {
    let (a, b, c) = (p[0], p[1], p[2]);
    let mut g = [0.0; 3];
    let mu = if x == b {
        1.0
    } else if a < x && x < b {
        let w = b - a;
        g[0] = (x - b) / (w * w);
        g[1] = -(x - a) / (w * w);
        (x - a) / w
    } else if b < x && x < c {
        let w = c - b;
        g[1] = (c - x) / (w * w);
        g[2] = (x - b) / (w * w);
        (c - x) / w
    } else {
        0.0
    };
    if let Some(d) = d {
        d.copy_from_slice(&g);
    }
    mu
}

/// trapmf (MATLAB C): min of the rising and the falling edge, plateau on [b, c].
fn trap(p: &[f64], x: f64, d: Option<&mut [f64]>) -> f64 {
    let (a, b, c, dd) = (p[0], p[1], p[2], p[3]);
    let mut g = [0.0; 4];
    let y1 = if b <= x {
        1.0
    } else if x <= a {
        0.0
    } else {
        let w = b - a;
        g[0] = (x - b) / (w * w);
        g[1] = -(x - a) / (w * w);
        (x - a) / w
    };
    let y2 = if x <= c {
        1.0
    } else if dd <= x {
        0.0
    } else {
        let w = dd - c;
        g[2] = (dd - x) / (w * w);
        g[3] = (x - c) / (w * w);
        (dd - x) / w
    };
    // Only one edge can be below 1 when a ≤ b ≤ c ≤ d: keep that edge's derivative.
    let mu = if y1 <= y2 {
        g[2] = 0.0;
        g[3] = 0.0;
        y1
    } else {
        g[0] = 0.0;
        g[1] = 0.0;
        y2
    };
    if let Some(d) = d {
        d.copy_from_slice(&g);
    }
    mu
}

/// Keeps trimf/trapmf vertices ordered after a gradient step: the Euclidean projection onto
/// {p_1 ≤ p_2 ≤ …} (pool-adjacent-violators: crossing vertices meet at their mean).
/// Returns `true` if anything moved.
pub(crate) fn project_ordered(p: &mut [f64]) -> bool {
    let n = p.len();
    if p.windows(2).all(|w| w[0] <= w[1]) {
        return false;
    }
    // Blocks as (start, len, mean); at most 4 vertices, so a fixed array suffices.
    let mut start = [0usize; 4];
    let mut len = [0usize; 4];
    let mut mean = [0.0f64; 4];
    let mut nb = 0;
    for (i, &v) in p.iter().enumerate().take(4) {
        start[nb] = i;
        len[nb] = 1;
        mean[nb] = v;
        nb += 1;
        while nb > 1 && mean[nb - 2] > mean[nb - 1] {
            let (l1, l2) = (len[nb - 2] as f64, len[nb - 1] as f64);
            mean[nb - 2] = (mean[nb - 2] * l1 + mean[nb - 1] * l2) / (l1 + l2);
            len[nb - 2] += len[nb - 1];
            nb -= 1;
        }
    }
    for k in 0..nb {
        for v in &mut p[start[k]..(start[k] + len[k]).min(n)] {
            *v = mean[k];
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn projection_pools_violators() {
        let mut p = [0.0, 2.0, 1.0, 3.0];
        assert!(project_ordered(&mut p));
        assert_relative_eq!(p[1], 1.5);
        assert_relative_eq!(p[2], 1.5);
        let mut q = [3.0, 2.0, 1.0];
        project_ordered(&mut q);
        assert!(q.iter().all(|&v| (v - 2.0).abs() < 1e-15));
    }

    #[test]
    fn matlab_edge_cases() {
        assert_relative_eq!(value(Shape::Tri, &[0.0, 0.0, 5.0], 0.0), 1.0);
        assert_relative_eq!(value(Shape::Tri, &[0.0, 0.0, 5.0], -1.0), 0.0);
        assert_relative_eq!(value(Shape::Trap, &[0.0, 0.0, 0.3, 0.6], 0.45), 0.5);
        assert_relative_eq!(value(Shape::Gbell, &[1.0, 2.0, 0.0], 1.0), 0.5);
        assert_relative_eq!(value(Shape::Gbell, &[1.0, 2.0, 0.0], 0.0), 1.0);
    }
}
