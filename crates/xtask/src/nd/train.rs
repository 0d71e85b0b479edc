//! PD+FMT's n-joint maps trained as `fuzzymap reproduce --experiment FILE` trains them
//! (`crates/cli/src/commands/reproduce/nd_fmt.rs`): over the joint box around the path's joint
//! states (inverse kinematics every 0.05 s), structured by the rotation about the base's
//! vertical axis when the arm has one, plain otherwise, or from `[mapping] inputs` when the
//! experiment lists them; the experiment's `[mapping]` settings (MFs, consequents, epochs, box
//! margin, points per joint, joint sums) as `ChainMapSettings` reads them.

use anyhow::{Context, Result};
use fuzzymap_experiment::chain::ChainExperiment;
use fuzzymap_manipulator::TaskChain;
use fuzzymap_mapping::nd::{train_nd_maps, JointBox, MapInput, NdMapConfig, NdMapSet, NdModel};
use fuzzymap_sim::TaskTrajectory;

/// The spacing of the path's joint states (reproduce's `FMT_PATH_STEP_S`), s.
const PATH_STEP_S: f64 = 0.05;

/// The joint states along the path every [`PATH_STEP_S`], by inverse kinematics from `q0`.
fn path_states<const N: usize>(
    model: &TaskChain<f64, N, N>,
    trajectory: &(dyn TaskTrajectory<N> + Send + Sync),
    q0: &[f64; N],
    duration: f64,
) -> Result<Vec<Vec<f64>>> {
    let steps = (duration / PATH_STEP_S).round() as usize;
    let mut q = *q0;
    let mut out = Vec::with_capacity(steps + 1);
    for k in 0..=steps {
        let t = (k as f64 * PATH_STEP_S).min(duration);
        q = fuzzymap_sim::inverse_kinematics(model, &trajectory.point(t).p, &q, t)?;
        out.push(q.to_vec());
    }
    Ok(out)
}

/// The trained maps of `exp` (structured first, plain when the structure does not apply) and
/// whether they are structured.
pub fn train<const N: usize>(
    exp: &ChainExperiment,
    model: &TaskChain<f64, N, N>,
    trajectory: &(dyn TaskTrajectory<N> + Send + Sync),
    q0: &[f64; N],
    gravity: bool,
) -> Result<(NdMapSet, bool)>
where
    TaskChain<f64, N, N>: NdModel,
{
    let set = &exp.mapping;
    let states = path_states(model, trajectory, q0, exp.sim.duration_s)?;
    let domain = JointBox::covering(&states, set.box_margin_rad, &[set.points_per_joint; N])?;
    let attempt = |c: NdMapConfig| {
        let structured = c.structured;
        train_nd_maps(model, &c, &states, &())
            .map(|t| (t.maps, structured))
            .with_context(|| format!("training PD+FMT's maps of {}", exp.source))
    };
    match &set.inputs {
        // `[mapping] inputs`: those, once, structured when none of them turns with joint 1.
        Some(inputs) => {
            attempt(set.map_config(inputs.clone(), set.structured(exp.task), gravity, domain))
        }
        // Default: q2 … qN structured, or q1 … qN plain when the structure does not apply.
        None => attempt(set.map_config(
            (1..N).map(MapInput::Joint).collect(),
            true,
            gravity,
            domain.clone(),
        ))
        .or_else(|_| {
            attempt(set.map_config(
                (0..N).map(MapInput::Joint).collect(),
                false,
                gravity,
                domain,
            ))
        }),
    }
}
