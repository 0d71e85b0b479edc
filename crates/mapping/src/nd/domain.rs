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
