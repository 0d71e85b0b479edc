//! The n-dimensional mapping domain: a box in joint space, its training grid, the offset
//! checking grid, and the budgets that keep grid-partition sizes (products) in check.

use crate::domain::{linspace, midpoints};
use crate::error::{MappingError, Result};

/// A box of joint space sampled on a product grid.
///
/// | Field | Unit | Meaning |
/// |---|---|---|
/// | `ranges` | rad | [min, max] of each joint; min = max holds the joint at that value |
/// | `points` | – | training-grid points of each joint (1 for a held joint, else ≥ 2) |
///
/// The checking grid is the training grid offset by half a step in every varying joint
/// (points − 1 cell centres per joint).
#[derive(Debug, Clone, PartialEq)]
pub struct JointBox {
    /// Per-joint range, rad.
    pub ranges: Vec<[f64; 2]>,
    /// Per-joint training points.
    pub points: Vec<usize>,
}

/// Size limits checked before anything is allocated or trained.
///
/// | Name | Default | Meaning |
/// |---|---|---|
/// | `max_grid_points` | 200 000 | points of the training grid (product of per-joint points) |
/// | `max_rules` | 4 096 | rules of one map (product of its MF counts) |
/// | `max_params` | 5 000 | parameters of one map (its least-squares problem grows as their square) |
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct NdBudget {
    /// Training-grid points.
    pub max_grid_points: usize,
    /// Rules per map.
    pub max_rules: usize,
    /// Parameters per map.
    pub max_params: usize,
}

impl Default for NdBudget {
    fn default() -> Self {
        Self {
            max_grid_points: 200_000,
            max_rules: 4_096,
            max_params: 5_000,
        }
    }
}

/// The product of `sizes`, or `None` on overflow.
pub(crate) fn checked_product(sizes: impl IntoIterator<Item = usize>) -> Option<usize> {
    sizes
        .into_iter()
        .try_fold(1usize, |acc, s| acc.checked_mul(s))
}

impl JointBox {
    /// Number of joints.
    pub fn joints(&self) -> usize {
        self.ranges.len()
    }

    /// Checks the box against `joints` and `budget`.
    ///
    /// # Errors
    /// [`MappingError::Config`] for a bad range or point count, [`MappingError::Budget`] when
    /// the grid has more points than `budget.max_grid_points`.
    pub fn validate(&self, joints: usize, budget: &NdBudget) -> Result<()> {
        let bad = |key: String, value: String, expected| MappingError::Config {
            key,
            value,
            expected,
        };
        if self.ranges.len() != joints || self.points.len() != joints {
            return Err(bad(
                "domain".into(),
                format!(
                    "{} ranges, {} point counts",
                    self.ranges.len(),
                    self.points.len()
                ),
                "one range and one point count per moving joint",
            ));
        }
        for (k, (r, &n)) in self.ranges.iter().zip(&self.points).enumerate() {
            if !(r[0].is_finite() && r[1].is_finite() && r[0] <= r[1]) {
                return Err(bad(
                    format!("domain.q{}", k + 1),
                    format!("[{}, {}]", r[0], r[1]),
                    "a finite range [min, max] in rad with min ≤ max",
                ));
            }
            let held = r[1] <= r[0];
            if (held && n != 1) || (!held && n < 2) {
                return Err(bad(
                    format!("domain.points.q{}", k + 1),
                    n.to_string(),
                    "1 for a held joint (min = max), else at least 2",
                ));
            }
        }
        let total = checked_product(self.points.iter().copied()).unwrap_or(usize::MAX);
        if total > budget.max_grid_points {
            return Err(MappingError::Budget {
                what: "training grid points (product of the per-joint points)".into(),
                value: total,
                limit: budget.max_grid_points,
                hint: format!(
                    "points per joint {:?}: use fewer points or hold joints",
                    self.points
                ),
            });
        }
        Ok(())
    }

    /// The training grid, last joint varying fastest (bounds included).
    pub fn train_grid(&self) -> Vec<Vec<f64>> {
        let axes: Vec<Vec<f64>> = self
            .ranges
            .iter()
            .zip(&self.points)
            .map(|(r, &n)| {
                if n == 1 {
                    vec![r[0]]
                } else {
                    linspace(r[0], r[1], n)
                }
            })
            .collect();
        product(&axes)
    }

    /// The checking grid: cell centres of the training grid, last joint fastest.
    pub fn check_grid(&self) -> Vec<Vec<f64>> {
        let axes: Vec<Vec<f64>> = self
            .ranges
            .iter()
            .zip(&self.points)
            .map(|(r, &n)| {
                if n == 1 {
                    vec![r[0]]
                } else {
                    midpoints(&linspace(r[0], r[1], n))
                }
            })
            .collect();
        product(&axes)
    }

    /// The smallest box that holds every joint state of `states` (rad, e.g. a trajectory's
    /// inverse kinematics), widened by `margin` rad on each side, with `points` training
    /// points per joint (a joint whose range is empty is held, with 1 point).
    ///
    /// # Errors
    /// [`MappingError::Config`] for no states, states of different lengths, a non-finite
    /// value or margin, or a point count per joint missing.
    pub fn covering(states: &[Vec<f64>], margin: f64, points: &[usize]) -> Result<JointBox> {
        let n = points.len();
        let bad = |value: String, expected| MappingError::Config {
            key: "domain".into(),
            value,
            expected,
        };
        if states.is_empty() || !(margin.is_finite() && margin >= 0.0) {
            return Err(bad(
                format!("{} states, margin {margin}", states.len()),
                "at least one state and a finite margin ≥ 0 rad",
            ));
        }
        let mut ranges = vec![[f64::INFINITY, f64::NEG_INFINITY]; n];
        for q in states {
            if q.len() != n || !q.iter().all(|v| v.is_finite()) {
                return Err(bad(
                    format!("{q:?}"),
                    "finite joint states with one value per point count",
                ));
            }
            for (r, &v) in ranges.iter_mut().zip(q) {
                *r = [r[0].min(v - margin), r[1].max(v + margin)];
            }
        }
        let points = ranges
            .iter()
            .zip(points)
            .map(|(r, &p)| if r[1] > r[0] { p } else { 1 })
            .collect();
        Ok(JointBox { ranges, points })
    }

    /// The box with joint 1 held at 0 (where the structured factors are sampled).
    pub fn with_first_held(&self) -> JointBox {
        let mut b = self.clone();
        if let (Some(r), Some(n)) = (b.ranges.first_mut(), b.points.first_mut()) {
            *r = [0.0, 0.0];
            *n = 1;
        }
        b
    }

    /// Grid strides of the training grid (index step of each joint), last joint 1.
    pub(crate) fn strides(&self) -> Vec<usize> {
        let mut s = vec![1; self.points.len()];
        for k in (0..self.points.len().saturating_sub(1)).rev() {
            s[k] = s[k + 1] * self.points[k + 1];
        }
        s
    }
}

/// The product grid of `axes`, last axis fastest.
fn product(axes: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let mut out: Vec<Vec<f64>> = vec![Vec::with_capacity(axes.len())];
    for axis in axes {
        out = out
            .iter()
            .flat_map(|prefix| {
                axis.iter().map(move |&v| {
                    let mut p = prefix.clone();
                    p.push(v);
                    p
                })
            })
            .collect();
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn boxed() -> JointBox {
        JointBox {
            ranges: vec![[0.0, 1.0], [2.0, 2.0], [-1.0, 1.0]],
            points: vec![3, 1, 5],
        }
    }

    #[test]
    fn grids_are_products_last_joint_fastest() {
        let b = boxed();
        b.validate(3, &NdBudget::default()).unwrap();
        let g = b.train_grid();
        assert_eq!(g.len(), 15);
        assert_eq!(g[1], vec![0.0, 2.0, -0.5]);
        assert_eq!(g[14], vec![1.0, 2.0, 1.0]);
        assert_eq!(b.strides(), vec![5, 5, 1]);
        let c = b.check_grid();
        assert_eq!(c.len(), 2 * 4);
        assert_eq!(c[0], vec![0.25, 2.0, -0.75]);
    }

    #[test]
    fn a_covering_box_holds_the_states_with_the_margin() {
        let states = vec![vec![0.1, 1.0, 0.5], vec![-0.2, 1.4, 0.5]];
        let b = JointBox::covering(&states, 0.1, &[3, 4, 5]).unwrap();
        let close =
            |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).abs() < 1e-15 && (a[1] - b[1]).abs() < 1e-15;
        assert!(
            close(b.ranges[0], [-0.3, 0.2])
                && close(b.ranges[1], [0.9, 1.5])
                && close(b.ranges[2], [0.4, 0.6])
        );
        assert_eq!(b.points, vec![3, 4, 5]);
        let held = JointBox::covering(&states, 0.0, &[3, 4, 5]).unwrap();
        assert_eq!(held.points, vec![3, 4, 1]);
        held.validate(3, &NdBudget::default()).unwrap();
        assert!(JointBox::covering(&[], 0.1, &[3]).is_err());
        assert!(JointBox::covering(&states, 0.1, &[3, 4]).is_err());
    }

    #[test]
    fn budgets_and_bad_boxes_are_refused() {
        let mut b = boxed();
        let tight = NdBudget {
            max_grid_points: 14,
            ..NdBudget::default()
        };
        assert!(matches!(
            b.validate(3, &tight),
            Err(MappingError::Budget { value: 15, .. })
        ));
        assert!(b.validate(2, &NdBudget::default()).is_err());
        b.points[1] = 2;
        assert!(b.validate(3, &NdBudget::default()).is_err());
        b.points[1] = 1;
        b.ranges[0] = [1.0, 0.0];
        assert!(b.validate(3, &NdBudget::default()).is_err());
    }
}
