//! The n-joint controllers an experiment simulates: one typed table (keys, labels), and the
//! laws built for a monomorphised joint count.

use fuzzymap_control::{nd, Controller};
use fuzzymap_manipulator::{Manipulator, TaskChain};

use super::ChainExperiment;
use crate::error::Result;

/// The laws of an n-joint experiment (issue 14 item 3), in report order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum NdControllerId {
    /// PD in task space, τ = Jᵀ (kp p̃ + kd p̃̇), no gravity term.
    Pd,
    /// PD+MBT, Eq. 10 as the paper writes it (no g(q)); simulated only where gravity acts,
    /// to show what the gravity term is worth.
    MbtNoGravity,
    /// PD+MBT, Eq. 10 plus the exact g(q) where gravity acts (Eq. 10 alone otherwise).
    Mbt,
    /// The complete model-based law (Slotine–Li form) plus the exact g(q).
    Full,
    /// PD+FMT (Eq. 11): maps of Jᵀ and B J⁻¹, and of g where gravity does work.
    Fmt,
}

/// A controller's table row.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct NdControllerInfo {
    /// The id.
    pub id: NdControllerId,
    /// The key: output folder and JSON key.
    pub key: &'static str,
    /// The label in reports where gravity acts.
    pub label: &'static str,
    /// The label where it does not (no g term is added then).
    pub label_no_gravity: &'static str,
}

impl NdControllerInfo {
    /// The label for an arm on which gravity acts or not.
    pub fn label_for(&self, gravity_acts: bool) -> &'static str {
        if gravity_acts {
            self.label
        } else {
            self.label_no_gravity
        }
    }
}

/// Every n-joint controller, in report order.
pub const ND_CONTROLLERS: [NdControllerInfo; 5] = [
    NdControllerInfo {
        id: NdControllerId::Pd,
        key: "pd",
        label: "PD",
        label_no_gravity: "PD",
    },
    NdControllerInfo {
        id: NdControllerId::MbtNoGravity,
        key: "mbt_no_g",
        label: "PD+MBT (Eq. 10, no g)",
        label_no_gravity: "PD+MBT (Eq. 10)",
    },
    NdControllerInfo {
        id: NdControllerId::Mbt,
        key: "mbt",
        label: "PD+MBT (Eq. 10 + exact g)",
        label_no_gravity: "PD+MBT (Eq. 10)",
    },
    NdControllerInfo {
        id: NdControllerId::Full,
        key: "full",
        label: "full model + exact g",
        label_no_gravity: "full model",
    },
    NdControllerInfo {
        id: NdControllerId::Fmt,
        key: "fmt",
        label: "PD+FMT (maps of Jᵀ, B J⁻¹, g)",
        label_no_gravity: "PD+FMT (maps of Jᵀ, B J⁻¹)",
    },
];

impl NdControllerId {
    /// The table row.
    pub fn info(self) -> &'static NdControllerInfo {
        match self {
            NdControllerId::Pd => &ND_CONTROLLERS[0],
            NdControllerId::MbtNoGravity => &ND_CONTROLLERS[1],
            NdControllerId::Mbt => &ND_CONTROLLERS[2],
            NdControllerId::Full => &ND_CONTROLLERS[3],
            NdControllerId::Fmt => &ND_CONTROLLERS[4],
        }
    }
}

/// A boxed n-joint controller that can run on its own thread.
pub type BoxedController<const N: usize> = Box<dyn Controller<f64, N, N> + Send>;

impl ChainExperiment {
    /// The model of the arm: the URDF chain with the experiment's task (N joints, N task
    /// coordinates).
    ///
    /// # Errors
    /// A URDF or task error ([`crate::ExperimentError::Chain`],
    /// [`crate::ExperimentError::Control`] for a task the chain cannot serve, e.g. a planar
    /// task on an arm whose axes are not vertical).
    pub fn model<const N: usize>(&self) -> Result<TaskChain<f64, N, N>> {
        let file = self.urdf.display().to_string();
        let chain = fuzzymap_chain::UrdfChain::<f64, N>::from_str_named(
            &self.urdf_text,
            &file,
            &self.spec,
        )?
        .chain;
        TaskChain::new(chain, self.task).map_err(|e| {
            crate::ExperimentError::invalid("arm.task", self.task.name(), e.to_string())
        })
    }

    /// Does gravity do work on this arm (g(q) ≠ 0)? False for a planar arm whose axes are
    /// along gravity, even with a gravity vector set.
    ///
    /// # Errors
    /// As [`ChainExperiment::model`].
    pub fn gravity_acts<const N: usize>(&self) -> Result<bool> {
        Ok(gravity_acts(&self.model::<N>()?, &self.sim.initial_q_guess))
    }

    /// The controllers this experiment simulates (Eq. 10 without g only where gravity acts),
    /// each with its model of the arm.
    ///
    /// # Errors
    /// As [`ChainExperiment::model`]; invalid gains.
    pub fn controllers<const N: usize>(&self) -> Result<Vec<(NdControllerId, BoxedController<N>)>> {
        let model = self.model::<N>()?;
        let gravity = gravity_acts(&model, &self.sim.initial_q_guess);
        let g = &self.gains;
        let mut out: Vec<(NdControllerId, BoxedController<N>)> = vec![(
            NdControllerId::Pd,
            Box::new(nd::Pd::new(model.clone(), g.pd)?),
        )];
        if gravity {
            out.push((
                NdControllerId::MbtNoGravity,
                Box::new(nd::PdMbt::new(model.clone(), g.mbt)?),
            ));
            out.push((
                NdControllerId::Mbt,
                Box::new(nd::PdMbt::with_exact_gravity(model.clone(), g.mbt)?),
            ));
            out.push((
                NdControllerId::Full,
                Box::new(nd::FullModel::with_exact_gravity(model, g.full)?),
            ));
        } else {
            out.push((
                NdControllerId::Mbt,
                Box::new(nd::PdMbt::new(model.clone(), g.mbt)?),
            ));
            out.push((
                NdControllerId::Full,
                Box::new(nd::FullModel::new(model, g.full)?),
            ));
        }
        Ok(out)
    }
}

/// g(q) ≠ 0 at the initial guess or at one generic posture (a planar arm with vertical axes
/// gives exact zeros: the moment of a vertical force about a vertical axis vanishes).
fn gravity_acts<const N: usize>(model: &TaskChain<f64, N, N>, guess: &[f64]) -> bool {
    if !Manipulator::<f64, N, N>::has_gravity(model) {
        return false;
    }
    let generic: [f64; N] = core::array::from_fn(|i| 0.3 + 0.4 * i as f64);
    let at_guess: [f64; N] = core::array::from_fn(|i| guess.get(i).copied().unwrap_or(0.0));
    [generic, at_guess].iter().any(|q| {
        let posture = model.posture(q);
        model.gravity(&posture).iter().any(|g| *g != 0.0)
    })
}
