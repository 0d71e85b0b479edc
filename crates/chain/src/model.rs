//! The chain model: n moving joints, each carrying one rigid body, a tool frame and gravity.

use fuzzymap_real::Real;

use crate::error::{ChainError, Result};
use crate::inertia::SpatialInertia;
use crate::spatial::{add, axis_angle, dot, mat_vec, scale, Motion, Placement, Vec3};

/// Whether a joint axis is a coordinate axis ±e_k, so that its rotation needs 12 products
/// instead of Rodrigues' formula and a 3 × 3 product (Pinocchio's RevoluteX/Y/Z joints).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum AxisAlignment {
    /// The axis is +e_index (or −e_index).
    Unit {
        /// 0, 1, 2 for x, y, z.
        index: usize,
        /// True for −e_index.
        negative: bool,
    },
    /// Any other unit axis.
    General,
}

impl AxisAlignment {
    fn of<R: Real>(axis: &Vec3<R>) -> Self {
        let a = axis.map(|x| x.to_f64());
        for index in 0..3 {
            let (b, c) = (a[(index + 1) % 3], a[(index + 2) % 3]);
            if b == 0.0 && c == 0.0 && (a[index].abs() - 1.0).abs() <= f64::EPSILON {
                return Self::Unit {
                    index,
                    negative: a[index] < 0.0,
                };
            }
        }
        Self::General
    }
}

/// How a joint moves (fixed joints never reach the model: they are merged into a body).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum JointKind {
    /// Rotation q (rad) about the axis (URDF `revolute` and `continuous`).
    Revolute,
    /// Translation q (m) along the axis (URDF `prismatic`).
    Prismatic,
}

/// Position, velocity and effort limits of one joint (URDF `<limit>`; ±∞ where absent).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointLimits<R> {
    /// Lower position limit, rad or m.
    pub lower: R,
    /// Upper position limit, rad or m.
    pub upper: R,
    /// Speed limit, rad/s or m/s.
    pub velocity: R,
    /// Effort limit, N·m or N.
    pub effort: R,
}

/// What a URDF lacks: the drive behind a joint (all zero for the Pinocchio vectors).
///
/// | Name | Default | Unit | Meaning |
/// |---|---|---|---|
/// | `rotor_inertia` | 0 | kg·m² | motor rotor inertia J_m (on the motor side) |
/// | `gear_ratio` | 1 | – | k, motor turns per joint turn; adds k² J_m to B's diagonal |
/// | `viscous` | 0 | N·m·s/rad | viscous friction b: τ_f = b q̇ |
/// | `coulomb` | 0 | N·m | Coulomb friction f_c: τ_f = f_c sign(q̇) |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointDrive<R> {
    /// Rotor inertia J_m, kg·m² (kg for a prismatic joint's drive).
    pub rotor_inertia: R,
    /// Gear ratio k (dimensionless).
    pub gear_ratio: R,
    /// Viscous friction coefficient b, N·m·s/rad.
    pub viscous: R,
    /// Coulomb friction f_c, N·m.
    pub coulomb: R,
}

impl<R: Real> Default for JointDrive<R> {
    fn default() -> Self {
        Self {
            rotor_inertia: R::ZERO,
            gear_ratio: R::ONE,
            viscous: R::ZERO,
            coulomb: R::ZERO,
        }
    }
}

impl<R: Real> JointDrive<R> {
    /// The reflected rotor inertia k² J_m (Pinocchio's `armature`), kg·m².
    pub fn armature(&self) -> R {
        self.gear_ratio * self.gear_ratio * self.rotor_inertia
    }
}

/// One moving joint and the rigid body it carries (with everything fixed to that body merged).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Link<R> {
    /// The placement of the joint frame in the previous body's frame (the base's for joint 1),
    /// fixed and locked joints in between included.
    pub joint_placement: Placement<R>,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// The unit joint axis in the joint frame.
    pub axis: Vec3<R>,
    /// The limits.
    pub limits: JointLimits<R>,
    /// The drive (rotor, gear, friction).
    pub drive: JointDrive<R>,
    /// The body's inertia about the joint frame's origin, in joint-frame coordinates.
    pub inertia: SpatialInertia<R>,
}

impl<R: Real> Link<R> {
    /// The placement of the body in the previous body's frame at joint position q (rad or m).
    /// `aligned` is the joint's [`AxisAlignment`] (precomputed by [`Chain::new`]).
    #[inline]
    pub(crate) fn placement(&self, q: R, aligned: AxisAlignment) -> Placement<R> {
        let t = &self.joint_placement;
        match (self.kind, aligned) {
            (JointKind::Revolute, AxisAlignment::Unit { index, negative }) => {
                let (s, c) = q.sin_cos();
                let s = if negative { -s } else { s };
                // R_T R_k(q): two columns of R_T turn in their plane, the axis column stays.
                let (a, b) = ((index + 1) % 3, (index + 2) % 3);
                let mut rotation = t.rotation;
                for row in &mut rotation {
                    let (ra, rb) = (row[a], row[b]);
                    row[a] = c * ra + s * rb;
                    row[b] = c * rb - s * ra;
                }
                Placement {
                    rotation,
                    translation: t.translation,
                }
            }
            (JointKind::Revolute, AxisAlignment::General) => t.compose(&Placement {
                rotation: axis_angle(self.axis, q),
                translation: [R::ZERO; 3],
            }),
            (JointKind::Prismatic, _) => Placement {
                rotation: t.rotation,
                translation: add(t.translation, mat_vec(&t.rotation, scale(q, self.axis))),
            },
        }
    }

    /// The joint's motion subspace S (unit twist per unit q̇), in the body frame.
    #[inline]
    pub(crate) fn subspace(&self) -> Motion<R> {
        match self.kind {
            JointKind::Revolute => Motion {
                lin: [R::ZERO; 3],
                ang: self.axis,
            },
            JointKind::Prismatic => Motion {
                lin: self.axis,
                ang: [R::ZERO; 3],
            },
        }
    }
}

/// A serial chain of `N` moving joints: the computation model (no_std, allocation-free).
///
/// Built from a URDF by `UrdfChain::from_file` or `Chain::from_urdf_str` (feature `std`) or from [`Link`]s by
/// [`Chain::new`]. Joint order is the URDF's, from the base to the tool.
#[derive(Debug, Clone, PartialEq)]
pub struct Chain<R, const N: usize> {
    pub(crate) links: [Link<R>; N],
    pub(crate) tool: Placement<R>,
    pub(crate) gravity: Vec3<R>,
    pub(crate) aligned: [AxisAlignment; N],
}

impl<R: Real, const N: usize> Chain<R, N> {
    /// A chain from its links, the tool frame's placement in the last body's frame and the
    /// gravity vector g in base coordinates (m/s², e.g. (0, 0, −9.81)).
    ///
    /// # Errors
    /// [`ChainError::InvalidParameter`] when a number is not finite, an axis is not a unit
    /// vector (to 1e-6), a mass, a rotor inertia or a friction coefficient is negative, or a
    /// gear ratio is not positive; [`ChainError::NoJoints`] when N = 0.
    pub fn new(links: [Link<R>; N], tool: Placement<R>, gravity: Vec3<R>) -> Result<Self> {
        if N == 0 {
            return Err(ChainError::NoJoints);
        }
        for (i, link) in links.iter().enumerate() {
            validate_link(i, link)?;
        }
        let invalid = |(key, value, expected): Invalid| ChainError::InvalidParameter {
            key,
            value,
            expected,
        };
        finite_all("tool placement", &placement_numbers(&tool)).map_err(invalid)?;
        finite_all("gravity", &gravity).map_err(invalid)?;
        let aligned = links.map(|l| AxisAlignment::of(&l.axis));
        Ok(Self {
            links,
            tool,
            gravity,
            aligned,
        })
    }

    /// The links, base to tool.
    pub fn links(&self) -> &[Link<R>; N] {
        &self.links
    }
    /// The tool frame's placement in the last body's frame.
    pub fn tool_placement(&self) -> &Placement<R> {
        &self.tool
    }
    /// Gravity in base coordinates, m/s².
    pub fn gravity(&self) -> Vec3<R> {
        self.gravity
    }
    /// Sets the drive (rotor, gear, friction) of joint `index` (0-based).
    ///
    /// # Errors
    /// [`ChainError::InvalidParameter`] as in [`Chain::new`], or for an index ≥ N.
    pub fn set_drive(&mut self, index: usize, drive: JointDrive<R>) -> Result<()> {
        let mut link = *self.links.get(index).ok_or(ChainError::InvalidParameter {
            key: "joint index",
            value: index as f64,
            expected: "less than the number of joints",
        })?;
        link.drive = drive;
        validate_link(index, &link)?;
        self.links[index] = link;
        Ok(())
    }
    /// Sets gravity (base coordinates, m/s²).
    ///
    /// # Errors
    /// [`ChainError::InvalidParameter`] when a component is not finite.
    pub fn set_gravity(&mut self, gravity: Vec3<R>) -> Result<()> {
        finite_all("gravity", &gravity).map_err(|(key, value, expected)| {
            ChainError::InvalidParameter {
                key,
                value,
                expected,
            }
        })?;
        self.gravity = gravity;
        Ok(())
    }
}

fn placement_numbers<R: Real>(p: &Placement<R>) -> [R; 12] {
    let r = &p.rotation;
    let t = p.translation;
    [
        r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2], t[0],
        t[1], t[2],
    ]
}

/// A parameter check's failure: the key, the value, what was expected.
type Invalid = (&'static str, f64, &'static str);

fn finite_all<R: Real>(key: &'static str, values: &[R]) -> core::result::Result<(), Invalid> {
    match values.iter().find(|v| !v.is_finite()) {
        Some(v) => Err((key, v.to_f64(), "finite")),
        None => Ok(()),
    }
}

fn at_least(key: &'static str, value: f64, strict: bool) -> core::result::Result<(), Invalid> {
    match (strict, value > 0.0, value >= 0.0) {
        (true, true, _) | (false, _, true) => Ok(()),
        (true, ..) => Err((key, value, "positive")),
        (false, ..) => Err((key, value, "non-negative")),
    }
}

fn validate_link<R: Real>(index: usize, link: &Link<R>) -> Result<()> {
    check_link(link).map_err(|(key, value, expected)| ChainError::InvalidLink {
        index,
        key,
        value,
        expected,
    })
}

fn check_link<R: Real>(link: &Link<R>) -> core::result::Result<(), Invalid> {
    finite_all("joint placement", &placement_numbers(&link.joint_placement))?;
    finite_all("axis", &link.axis)?;
    let norm = dot(link.axis, link.axis).to_f64();
    if (norm - 1.0).abs() > 1e-6 {
        return Err(("axis |a|²", norm, "a unit axis (|a|² = 1 ± 1e-6)"));
    }
    let inertia = &link.inertia;
    let mut numbers = [inertia.mass; 13];
    numbers[1..4].copy_from_slice(&inertia.first_moment);
    for (k, row) in inertia.rotational.iter().enumerate() {
        numbers[4 + 3 * k..7 + 3 * k].copy_from_slice(row);
    }
    finite_all("inertia", &numbers)?;
    at_least("mass", inertia.mass.to_f64(), false)?;
    let d = &link.drive;
    finite_all(
        "drive",
        &[d.rotor_inertia, d.gear_ratio, d.viscous, d.coulomb],
    )?;
    at_least("rotor_inertia", d.rotor_inertia.to_f64(), false)?;
    at_least("gear_ratio", d.gear_ratio.to_f64(), true)?;
    at_least("viscous", d.viscous.to_f64(), false)?;
    at_least("coulomb", d.coulomb.to_f64(), false)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spatial::Placement;

    /// The elementary-rotation path equals Rodrigues' formula for ±x, ±y, ±z.
    #[test]
    fn aligned_axes_match_rodrigues() {
        let t = Placement::from_xyz_rpy([0.1, -0.2, 0.3], [0.4, -1.1, 2.5]);
        for index in 0..3 {
            for sign in [1.0, -1.0] {
                let mut axis = [0.0; 3];
                axis[index] = sign;
                let link = Link {
                    joint_placement: t,
                    kind: JointKind::Revolute,
                    axis,
                    limits: JointLimits {
                        lower: -1.0,
                        upper: 1.0,
                        velocity: 1.0,
                        effort: 1.0,
                    },
                    drive: JointDrive::default(),
                    inertia: crate::inertia::SpatialInertia::zero(),
                };
                let aligned = AxisAlignment::of(&axis);
                assert_eq!(
                    aligned,
                    AxisAlignment::Unit {
                        index,
                        negative: sign < 0.0
                    }
                );
                for q in [-2.9, -0.3, 0.0, 0.8, 3.1] {
                    let fast = link.placement(q, aligned);
                    let slow = link.placement(q, AxisAlignment::General);
                    for (r, s) in fast.rotation.iter().zip(&slow.rotation) {
                        for (a, b) in r.iter().zip(s) {
                            assert!((a - b).abs() < 1e-15, "axis {axis:?}, q {q}: {a} vs {b}");
                        }
                    }
                    assert_eq!(
                        fast.translation.map(f64::to_bits),
                        t.translation.map(f64::to_bits)
                    );
                }
            }
        }
        assert_eq!(AxisAlignment::of(&[0.6, 0.8, 0.0]), AxisAlignment::General);
    }
}
