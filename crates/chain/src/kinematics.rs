//! Tool-frame kinematics: placement, Jacobian and the classical acceleration drift J̇ q̇, in
//! Pinocchio's LOCAL_WORLD_ALIGNED convention (the tool origin's velocity and the angular
//! velocity, both in base axes; rows vx, vy, vz, ωx, ωy, ωz).

use fuzzymap_real::Real;

use crate::model::{Chain, JointKind};
use crate::spatial::{cross, mat_vec, sub, Motion, Placement};

impl<R: Real, const N: usize> Chain<R, N> {
    /// The placement of every body in the base frame.
    fn body_placements(&self, q: &[R; N]) -> [Placement<R>; N] {
        let mut o = self.link_placements(q);
        for i in 1..N {
            o[i] = o[i - 1].compose(&o[i]);
        }
        o
    }

    /// Forward kinematics: the tool frame's placement in the base frame (rotation and
    /// translation in m) at joint positions q (rad or m).
    pub fn forward_kinematics(&self, q: &[R; N]) -> Placement<R> {
        self.body_placements(q)[N - 1].compose(&self.tool)
    }

    /// The tool placement and the 6 × N tool Jacobian J(q) (LOCAL_WORLD_ALIGNED: row k of
    /// [ṗ; ω] = J q̇, with ṗ the tool origin's velocity in m/s and ω in rad/s, base axes).
    pub fn forward_kinematics_and_jacobian(&self, q: &[R; N]) -> (Placement<R>, [[R; N]; 6]) {
        let bodies = self.body_placements(q);
        let tool = bodies[N - 1].compose(&self.tool);
        let mut j = [[R::ZERO; N]; 6];
        for (i, (body, link)) in bodies.iter().zip(&self.links).enumerate() {
            let axis = mat_vec(&body.rotation, link.axis);
            let (lin, ang) = match link.kind {
                JointKind::Revolute => (cross(axis, sub(tool.translation, body.translation)), axis),
                JointKind::Prismatic => (axis, [R::ZERO; 3]),
            };
            for k in 0..3 {
                j[k][i] = lin[k];
                j[k + 3][i] = ang[k];
            }
        }
        (tool, j)
    }

    /// The tool Jacobian J(q), 6 × N (see [`Chain::forward_kinematics_and_jacobian`]).
    pub fn jacobian(&self, q: &[R; N]) -> [[R; N]; 6] {
        self.forward_kinematics_and_jacobian(q).1
    }

    /// The drift J̇(q, q̇) q̇: the tool's classical acceleration (p̈ of its origin, ω̇) at q̈ = 0,
    /// in base axes, m/s² and rad/s² (Pinocchio's `getFrameClassicalAcceleration`,
    /// LOCAL_WORLD_ALIGNED, with a = 0).
    pub fn jacobian_dot_qd(&self, q: &[R; N], qd: &[R; N]) -> [R; 6] {
        let placements = self.link_placements(q);
        let mut v = Motion::zero();
        let mut a = Motion::zero();
        let mut rotation = crate::spatial::identity();
        for i in 0..N {
            let vj = self.links[i].subspace().scale(qd[i]);
            v = placements[i].act_inv_motion(&v).add(&vj);
            a = placements[i].act_inv_motion(&a).add(&v.cross_motion(&vj));
            rotation = crate::spatial::mat_mul(&rotation, &placements[i].rotation);
        }
        let v_tool = self.tool.act_inv_motion(&v);
        let a_tool = self.tool.act_inv_motion(&a);
        let rotation = crate::spatial::mat_mul(&rotation, &self.tool.rotation);
        let classical = crate::spatial::add(a_tool.lin, cross(v_tool.ang, v_tool.lin));
        let lin = mat_vec(&rotation, classical);
        let ang = mat_vec(&rotation, a_tool.ang);
        [lin[0], lin[1], lin[2], ang[0], ang[1], ang[2]]
    }
}
