//! Waypoints (t, x, y) joined by a clamped cubic spline per axis.

use std::io::Read;
use std::path::Path;

use fuzzymap_control::TaskReference;

use crate::error::{Result, SimError};
use crate::trajectory::Trajectory;

/// Waypoints joined by a clamped cubic spline (zero velocity at the first and last waypoint),
/// one per axis: p_d, ṗ_d and p̈_d are continuous on [t_0, t_n] (p̈_d piecewise linear).
/// Before t_0 and after t_n the reference rests at the end points.
#[derive(Debug, Clone, PartialEq)]
pub struct Waypoints {
    t: Vec<f64>,
    /// Per axis: knot values and second derivatives M_i.
    axes: [(Vec<f64>, Vec<f64>); 2],
}

fn bad(line: Option<u64>, message: impl Into<String>) -> SimError {
    SimError::Waypoints {
        line,
        message: message.into(),
    }
}

impl Waypoints {
    /// A spline through `points` = [(t, x, y)], t in s (strictly increasing, t_0 ≥ 0), x, y in m.
    ///
    /// # Errors
    /// [`SimError::Waypoints`] for fewer than 2 points, non-finite values, a negative t_0 or
    /// times that do not increase.
    pub fn new(points: &[(f64, f64, f64)]) -> Result<Self> {
        if points.len() < 2 {
            return Err(bad(
                None,
                format!("need at least 2 points, got {}", points.len()),
            ));
        }
        for (i, &(t, x, y)) in points.iter().enumerate() {
            if !(t.is_finite() && x.is_finite() && y.is_finite()) {
                return Err(bad(None, format!("point {}: non-finite value", i + 1)));
            }
            if i == 0 && t < 0.0 {
                return Err(bad(None, format!("point 1: t = {t} s, expected ≥ 0")));
            }
            if i > 0 && t <= points[i - 1].0 {
                return Err(bad(
                    None,
                    format!("point {}: t = {t} s does not increase", i + 1),
                ));
            }
        }
        let t: Vec<f64> = points.iter().map(|p| p.0).collect();
        let xs: Vec<f64> = points.iter().map(|p| p.1).collect();
        let ys: Vec<f64> = points.iter().map(|p| p.2).collect();
        let mx = clamped_second_derivatives(&t, &xs);
        let my = clamped_second_derivatives(&t, &ys);
        Ok(Waypoints {
            t,
            axes: [(xs, mx), (ys, my)],
        })
    }

    /// Reads a CSV with the header `t,x,y` (s, m, m); lines starting with `#` are comments.
    ///
    /// # Errors
    /// [`SimError::Waypoints`] naming the line for a wrong header, a malformed row or a bad
    /// value; the errors of [`Waypoints::new`].
    pub fn from_csv<Rd: Read>(reader: Rd) -> Result<Self> {
        let mut rdr = csv::ReaderBuilder::new()
            .comment(Some(b'#'))
            .trim(csv::Trim::All)
            .from_reader(reader);
        let header = rdr.headers().map_err(|e| bad(None, e.to_string()))?;
        let names: Vec<&str> = header.iter().collect();
        if names != ["t", "x", "y"] {
            return Err(bad(
                Some(1),
                format!("header {names:?}, expected [\"t\", \"x\", \"y\"]"),
            ));
        }
        let mut points = Vec::new();
        for rec in rdr.records() {
            let rec = rec.map_err(|e| bad(e.position().map(|p| p.line()), e.to_string()))?;
            let line = rec.position().map(|p| p.line());
            let mut v = [0.0; 3];
            for (i, slot) in v.iter_mut().enumerate() {
                let field = rec.get(i).unwrap_or("");
                *slot = field.parse::<f64>().map_err(|_| {
                    bad(
                        line,
                        format!("`{field}` is not a number (column {})", i + 1),
                    )
                })?;
            }
            points.push((v[0], v[1], v[2]));
        }
        Self::new(&points)
    }

    /// Reads a waypoint CSV file (see [`Waypoints::from_csv`]).
    ///
    /// # Errors
    /// [`SimError::Waypoints`] when the file cannot be opened or is malformed.
    pub fn from_csv_path(path: &Path) -> Result<Self> {
        let f =
            std::fs::File::open(path).map_err(|e| bad(None, format!("{}: {e}", path.display())))?;
        Self::from_csv(std::io::BufReader::new(f)).map_err(|e| match e {
            SimError::Waypoints { line, message } => SimError::Waypoints {
                line,
                message: format!("{}: {message}", path.display()),
            },
            other => other,
        })
    }

    /// (value, first, second derivative) of one axis at time `t`.
    fn eval_axis(&self, axis: usize, t: f64) -> (f64, f64, f64) {
        let (y, m) = &self.axes[axis];
        let n = self.t.len() - 1;
        if t <= self.t[0] {
            return (y[0], 0.0, 0.0);
        }
        if t >= self.t[n] {
            return (y[n], 0.0, 0.0);
        }
        // Interval i with t_i ≤ t < t_{i+1}.
        let i = self
            .t
            .partition_point(|&tk| tk <= t)
            .saturating_sub(1)
            .min(n - 1);
        let h = self.t[i + 1] - self.t[i];
        let a = self.t[i + 1] - t;
        let b = t - self.t[i];
        let ci = y[i] / h - m[i] * h / 6.0;
        let cj = y[i + 1] / h - m[i + 1] * h / 6.0;
        let v = m[i] * a * a * a / (6.0 * h) + m[i + 1] * b * b * b / (6.0 * h) + ci * a + cj * b;
        let d = -m[i] * a * a / (2.0 * h) + m[i + 1] * b * b / (2.0 * h) - ci + cj;
        let dd = (m[i] * a + m[i + 1] * b) / h;
        (v, d, dd)
    }
}

/// Second derivatives M of the clamped cubic spline (zero end slopes), by the Thomas algorithm
/// on the (diagonally dominant) tridiagonal system.
pub(crate) fn clamped_second_derivatives(t: &[f64], y: &[f64]) -> Vec<f64> {
    let n = t.len();
    let h: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
    let slope: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
    // Rows: sub[i] M_{i-1} + diag[i] M_i + sup[i] M_{i+1} = rhs[i].
    let mut sub = vec![0.0; n];
    let mut diag = vec![0.0; n];
    let mut sup = vec![0.0; n];
    let mut rhs = vec![0.0; n];
    diag[0] = 2.0 * h[0];
    sup[0] = h[0];
    rhs[0] = 6.0 * slope[0];
    for i in 1..n - 1 {
        sub[i] = h[i - 1];
        diag[i] = 2.0 * (h[i - 1] + h[i]);
        sup[i] = h[i];
        rhs[i] = 6.0 * (slope[i] - slope[i - 1]);
    }
    sub[n - 1] = h[n - 2];
    diag[n - 1] = 2.0 * h[n - 2];
    rhs[n - 1] = -6.0 * slope[n - 2];
    for i in 1..n {
        let w = sub[i] / diag[i - 1];
        diag[i] -= w * sup[i - 1];
        rhs[i] -= w * rhs[i - 1];
    }
    let mut m = vec![0.0; n];
    m[n - 1] = rhs[n - 1] / diag[n - 1];
    for i in (0..n - 1).rev() {
        m[i] = (rhs[i] - sup[i] * m[i + 1]) / diag[i];
    }
    m
}

impl Trajectory for Waypoints {
    fn kind(&self) -> crate::TrajectoryKind {
        crate::TrajectoryKind::Waypoints
    }
    fn reference(&self, t: f64) -> TaskReference<f64> {
        let (x, xd, xdd) = self.eval_axis(0, t);
        let (y, yd, ydd) = self.eval_axis(1, t);
        TaskReference {
            p: [x, y],
            v: [xd, yd],
            a: [xdd, ydd],
        }
    }
    fn duration(&self) -> f64 {
        self.t[self.t.len() - 1]
    }
}
