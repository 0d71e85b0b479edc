//! Joints an element sees only through their sum (issue 14 item 4, "what other structure the
//! arm offers"): on an arm with consecutive parallel axes (the planar arms; the UR5's
//! shoulder, elbow and wrist 1) the orientation of every link after them depends on the sum
//! of their angles, and so do many elements of Kᵀ and B K⁻¹.
//!
//! An element f depends on joints k … l only through q_k + … + q_l iff it does not change when
//! an angle δ moves from one joint of the block to the next: f(q + δ (e_j − e_{j+1})) = f(q)
//! for j = k … l − 1 (these moves span the directions that keep the sum). It is checked on
//! the model, not on the maps: at up to [`SAMPLES`] cell centres of the checking grid (joint 1
//! held at 0 for structured sets), with δ = half the smaller grid step of the two joints (the
//! moved point stays in the box), an element is invariant when every change is at most
//! [`crate::nd::train::DEPENDENCE_TOLERANCE`] times the largest |element| of its matrix on the
//! training grid (the threshold of the other dependence tests). An exact invariance holds to
//! rounding (≈ 1e-15); a real dependence is many orders above the threshold.

use rayon::prelude::*;

use crate::error::Result;
use crate::nd::domain::JointBox;
use crate::nd::element::NdElement;
use crate::nd::inputs::MapInput;
use crate::nd::model::{NdExact, NdModel};

/// States of the checking grid the sum test uses (evenly picked).
pub const SAMPLES: usize = 64;

/// The model at the sampled states and at the same states with an angle moved from joint
/// `joint` to `joint + 1`.
pub(crate) struct Move {
    /// The first joint of the pair, from 0.
    pub joint: usize,
    base: Vec<NdExact>,
    moved: Vec<NdExact>,
}

/// The moves of every pair of consecutive joints that both vary over `domain`.
///
/// # Errors
/// The model's (a singular state in the box).
pub(crate) fn moves(model: &dyn NdModel, domain: &JointBox) -> Result<Vec<Move>> {
    let check = domain.check_grid();
    let every = check.len().div_ceil(SAMPLES).max(1);
    let samples: Vec<Vec<f64>> = check.into_iter().step_by(every).collect();
    let step =
        |j: usize| (domain.ranges[j][1] - domain.ranges[j][0]) / (domain.points[j] - 1) as f64;
    let eval = |states: &[Vec<f64>]| -> Result<Vec<NdExact>> {
        states.par_iter().map(|q| model.exact(q)).collect()
    };
    let base = eval(&samples)?;
    (0..domain.joints().saturating_sub(1))
        .filter(|&j| domain.points[j] > 1 && domain.points[j + 1] > 1)
        .map(|j| {
            let delta = 0.5 * step(j).min(step(j + 1));
            let shifted: Vec<Vec<f64>> = samples
                .iter()
                .map(|q| {
                    let mut q = q.clone();
                    q[j] += delta;
                    q[j + 1] -= delta;
                    q
                })
                .collect();
            Ok(Move {
                joint: j,
                base: base.clone(),
                moved: eval(&shifted)?,
            })
        })
        .collect()
}

/// The blocks (first, last joint, from 0; last > first) of joints in `depends_on` that
/// `element` sees only through their sum, by `moves`, with absolute tolerance `tol`.
pub(crate) fn sum_blocks(
    element: NdElement,
    depends_on: &[usize],
    moves: &[Move],
    tol: f64,
) -> Vec<(usize, usize)> {
    let invariant = |j: usize| {
        moves.iter().find(|m| m.joint == j).is_some_and(|m| {
            m.base
                .iter()
                .zip(&m.moved)
                .all(|(a, b)| (element.of(a) - element.of(b)).abs() <= tol)
        })
    };
    let linked: Vec<usize> = depends_on
        .iter()
        .copied()
        .filter(|&j| depends_on.contains(&(j + 1)) && invariant(j))
        .collect();
    let mut blocks: Vec<(usize, usize)> = Vec::new();
    for j in linked {
        match blocks.last_mut() {
            Some(b) if b.1 == j => b.1 = j + 1,
            _ => blocks.push((j, j + 1)),
        }
    }
    blocks
}

/// `inputs` (with their MF counts) with every block whose joints are all inputs replaced by
/// one sum input at the place of its first joint, MF count the largest of the block's.
pub(crate) fn merge_sums(
    inputs: &[MapInput],
    mfs: &[usize],
    blocks: &[(usize, usize)],
) -> (Vec<MapInput>, Vec<usize>) {
    let mut out: Vec<(MapInput, usize)> = inputs.iter().copied().zip(mfs.iter().copied()).collect();
    for &(first, last) in blocks {
        let members: Vec<usize> = (first..=last)
            .filter_map(|k| out.iter().position(|(i, _)| *i == MapInput::Joint(k)))
            .collect();
        if members.len() != last - first + 1 {
            continue;
        }
        let m = members.iter().map(|&p| out[p].1).max().unwrap_or(2);
        let at = members.iter().copied().min().unwrap_or(0);
        out[at] = (MapInput::JointSum { first, last }, m);
        let mut drop: Vec<usize> = members.into_iter().filter(|&p| p != at).collect();
        drop.sort_unstable_by(|a, b| b.cmp(a));
        for p in drop {
            out.remove(p);
        }
    }
    out.into_iter().unzip()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocks_merge_into_one_sum_input() {
        let inputs = [MapInput::Joint(1), MapInput::Joint(2), MapInput::Joint(3)];
        let (i, m) = merge_sums(&inputs, &[3, 4, 2], &[(1, 2)]);
        assert_eq!(
            i,
            vec![MapInput::JointSum { first: 1, last: 2 }, MapInput::Joint(3)]
        );
        assert_eq!(m, vec![4, 2]);
        // A block whose joints are not all inputs is left alone.
        let (i, _) = merge_sums(&inputs[..2], &[3, 3], &[(2, 3)]);
        assert_eq!(i, inputs[..2].to_vec());
    }
}
