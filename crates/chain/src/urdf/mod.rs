//! The URDF reader (feature `std`): a URDF file and a [`ChainSpec`] become a [`Chain`].
//!
//! Reads `<link>` (with `<inertial>`) and `<joint>` (revolute, continuous = revolute without
//! limits, prismatic, fixed; `<origin>`, `<axis>`, `<limit>`, `<mimic>`) elements that are
//! direct children of `<robot>`; visuals, collisions, transmissions and plugins are ignored.
//! The chain is the path from the root link to the tool link: fixed joints and joints locked by
//! the spec are merged into their parent body, wherever they are in the tree (a Panda's locked
//! fingers weigh on its hand); a moving joint off that path is an error (`NotSerial`), not
//! silently dropped: lock it, or choose another tool.

mod build;
mod parse;

use std::string::{String, ToString};
use std::vec::Vec;

use fuzzymap_real::Real;

use crate::error::{ChainError, Result};
use crate::inertia::SpatialInertia;
use crate::model::{Chain, JointDrive, JointLimits, Link};
use crate::spatial::Placement;

/// How to cut a chain out of a URDF: the tool link, locked joints, gravity, drives.
///
/// | Name | Default | Unit | Meaning |
/// |---|---|---|---|
/// | `tool` | – | – | the tool frame's link; the chain is the path from the root link to it |
/// | `locked` | none | rad or m | joints held at a position and merged into their parent body |
/// | `gravity` | (0, 0, −9.81) | m/s² | gravity in the root link's frame |
/// | `drives` | none | [`JointDrive`] | rotor inertia, gear ratio, friction per moving joint |
#[derive(Debug, Clone, PartialEq)]
pub struct ChainSpec {
    /// The tool link's name.
    pub tool: String,
    /// Locked joints: (name, position in rad or m).
    pub locked: Vec<(String, f64)>,
    /// Gravity in base coordinates, m/s².
    pub gravity: [f64; 3],
    /// Drives of moving joints: (joint name, drive).
    pub drives: Vec<(String, JointDrive<f64>)>,
}

impl ChainSpec {
    /// The chain to `tool`, nothing locked, gravity (0, 0, −9.81) m/s², ideal drives.
    pub fn new(tool: &str) -> Self {
        Self {
            tool: tool.to_string(),
            locked: Vec::new(),
            gravity: [0.0, 0.0, -9.81],
            drives: Vec::new(),
        }
    }
    /// Locks joint `name` at `position` (rad or m).
    pub fn lock(mut self, name: &str, position: f64) -> Self {
        self.locked.push((name.to_string(), position));
        self
    }
    /// Sets gravity (base coordinates, m/s²).
    pub fn with_gravity(mut self, gravity: [f64; 3]) -> Self {
        self.gravity = gravity;
        self
    }
    /// Sets the drive of the moving joint `name`.
    pub fn drive(mut self, name: &str, drive: JointDrive<f64>) -> Self {
        self.drives.push((name.to_string(), drive));
        self
    }
}

/// A chain read from a URDF, with the names of its moving joints (base to tool).
#[derive(Debug, Clone, PartialEq)]
pub struct UrdfChain<R, const N: usize> {
    /// The computation model.
    pub chain: Chain<R, N>,
    /// The URDF names of the N moving joints, base to tool.
    pub joint_names: Vec<String>,
}

fn convert_placement<R: Real>(p: &Placement<f64>) -> Placement<R> {
    Placement {
        rotation: p.rotation.map(|row| row.map(R::from_f64)),
        translation: p.translation.map(R::from_f64),
    }
}

fn convert_link<R: Real>(l: &Link<f64>) -> Link<R> {
    let f = R::from_f64;
    Link {
        joint_placement: convert_placement(&l.joint_placement),
        kind: l.kind,
        axis: l.axis.map(f),
        limits: JointLimits {
            lower: f(l.limits.lower),
            upper: f(l.limits.upper),
            velocity: f(l.limits.velocity),
            effort: f(l.limits.effort),
        },
        drive: JointDrive {
            rotor_inertia: f(l.drive.rotor_inertia),
            gear_ratio: f(l.drive.gear_ratio),
            viscous: f(l.drive.viscous),
            coulomb: f(l.drive.coulomb),
        },
        inertia: SpatialInertia {
            mass: f(l.inertia.mass),
            first_moment: l.inertia.first_moment.map(f),
            rotational: l.inertia.rotational.map(|r| r.map(f)),
        },
    }
}

impl<R: Real, const N: usize> UrdfChain<R, N> {
    /// Reads a URDF document; `file` names it in errors.
    ///
    /// # Errors
    /// [`ChainError::Xml`], [`ChainError::Malformed`], [`ChainError::UnsupportedJoint`],
    /// [`ChainError::Mimic`], [`ChainError::NotSerial`], [`ChainError::Name`],
    /// [`ChainError::MissingInertial`], [`ChainError::JointCount`] (N differs from the
    /// chain's), and those of [`Chain::new`].
    pub fn from_str_named(text: &str, file: &str, spec: &ChainSpec) -> Result<Self> {
        let robot = parse::parse(text, file)?;
        let built = build::build(file, &robot, spec)?;
        if built.links.len() != N {
            return Err(ChainError::JointCount {
                file: file.to_string(),
                tool: spec.tool.clone(),
                found: built.links.len(),
                joints: built.names.join(", "),
                expected: N,
            });
        }
        let first = built.links.first().ok_or(ChainError::NoJoints)?;
        let mut links = [convert_link::<R>(first); N];
        for (slot, link) in links.iter_mut().zip(&built.links) {
            *slot = convert_link(link);
        }
        let chain = Chain::new(
            links,
            convert_placement(&built.tool),
            spec.gravity.map(R::from_f64),
        )?;
        Ok(Self {
            chain,
            joint_names: built.names,
        })
    }

    /// Reads a URDF file.
    ///
    /// # Errors
    /// [`ChainError::Xml`] when the file cannot be read, and those of [`UrdfChain::from_str_named`].
    pub fn from_file(path: &std::path::Path, spec: &ChainSpec) -> Result<Self> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| ChainError::Xml {
            file: file.clone(),
            message: e.to_string(),
        })?;
        Self::from_str_named(&text, &file, spec)
    }
}

impl<R: Real, const N: usize> Chain<R, N> {
    /// Reads a chain from URDF text (see [`UrdfChain::from_str_named`]).
    ///
    /// # Errors
    /// As [`UrdfChain::from_str_named`].
    pub fn from_urdf_str(text: &str, spec: &ChainSpec) -> Result<Self> {
        UrdfChain::from_str_named(text, "<string>", spec).map(|c| c.chain)
    }
}
