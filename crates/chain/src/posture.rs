//! One evaluation of q shared by every term a control law needs (issue 14): the placements,
//! the tool Jacobian J, J̇(q, q̇) v for any v, B v, C(q, q̇) v and g(q) from them.

use fuzzymap_real::Real;

use crate::model::{Chain, JointKind};
use crate::spatial::{add, cross, mat_vec, scale, sub, Force, Motion, Placement, Vec3};

/// What one evaluation of q gives a chain: each body's placement in its parent's frame and in
/// the base frame, and the tool frame's placement in the base frame (one sin/cos per joint).
///
/// Built by [`Chain::posture`]; every `*_at` method of [`Chain`] reads it instead of q.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChainPosture<R, const N: usize> {
    /// The joint positions q, rad or m.
    pub q: [R; N],
    /// Body i's placement in body i − 1's frame (the base's for i = 0).
    pub links: [Placement<R>; N],
    /// Body i's placement in the base frame (its origin is on joint i's axis).
    pub bodies: [Placement<R>; N],
    /// The tool frame's placement in the base frame.
    pub tool: Placement<R>,
}

/// Per-joint world quantities of the velocity pass: the joint axis a_i, the body origin o_i,
/// the body's angular velocity ω_i and its origin's velocity ȯ_i (base axes).
#[derive(Debug, Clone, Copy)]
struct JointMotion<R> {
    axis: Vec3<R>,
    origin: Vec3<R>,
    omega: Vec3<R>,
    origin_velocity: Vec3<R>,
}

impl<R: Real, const N: usize> Chain<R, N> {
    /// The posture at joint positions q (rad or m).
    pub fn posture(&self, q: &[R; N]) -> ChainPosture<R, N> {
        let links = self.link_placements(q);
        let mut bodies = links;
        for i in 1..N {
            bodies[i] = bodies[i - 1].compose(&links[i]);
        }
        let tool = bodies[N - 1].compose(&self.tool);
        ChainPosture {
            q: *q,
            links,
            bodies,
            tool,
        }
    }

    /// The 6 × N tool Jacobian at a posture (LOCAL_WORLD_ALIGNED, rows vx vy vz ωx ωy ωz):
    /// column i is [a_i × (p − o_i); a_i] for a revolute joint, [a_i; 0] for a prismatic one,
    /// with a_i joint i's axis and o_i a point on it, in base axes.
    pub fn jacobian_at(&self, posture: &ChainPosture<R, N>) -> [[R; N]; 6] {
        let p = posture.tool.translation;
        let mut j = [[R::ZERO; N]; 6];
        for (i, (body, link)) in posture.bodies.iter().zip(&self.links).enumerate() {
            let axis = mat_vec(&body.rotation, link.axis);
            let (lin, ang) = match link.kind {
                JointKind::Revolute => (cross(axis, sub(p, body.translation)), axis),
                JointKind::Prismatic => (axis, [R::ZERO; 3]),
            };
            for k in 0..3 {
                j[k][i] = lin[k];
                j[k + 3][i] = ang[k];
            }
        }
        j
    }

    /// The velocity pass: a_i, o_i, ω_i, ȯ_i per joint, and the tool origin's velocity ṗ.
    fn joint_motions(
        &self,
        posture: &ChainPosture<R, N>,
        qd: &[R; N],
    ) -> ([JointMotion<R>; N], Vec3<R>) {
        let zero = [R::ZERO; 3];
        let mut out = [JointMotion {
            axis: zero,
            origin: zero,
            omega: zero,
            origin_velocity: zero,
        }; N];
        let (mut omega, mut velocity, mut previous) = (zero, zero, zero);
        for (i, (body, link)) in posture.bodies.iter().zip(&self.links).enumerate() {
            let origin = body.translation;
            velocity = add(velocity, cross(omega, sub(origin, previous)));
            let axis = mat_vec(&body.rotation, link.axis);
            match link.kind {
                JointKind::Revolute => omega = add(omega, scale(qd[i], axis)),
                JointKind::Prismatic => velocity = add(velocity, scale(qd[i], axis)),
            }
            out[i] = JointMotion {
                axis,
                origin,
                omega,
                origin_velocity: velocity,
            };
            previous = origin;
        }
        let p = posture.tool.translation;
        let tool_velocity = add(velocity, cross(omega, sub(p, previous)));
        (out, tool_velocity)
    }

    /// J̇(q, q̇) v for any joint vector v (base axes, rows as [`Chain::jacobian_at`]): column
    /// i of J̇ is [ȧ_i × (p − o_i) + a_i × (ṗ − ȯ_i); ȧ_i] (revolute) or [ȧ_i; 0] (prismatic),
    /// with ȧ_i = ω_i × a_i, ω_i the angular velocity of the body that carries the axis. With
    /// v = q̇ it is the drift of [`Chain::jacobian_dot_qd`].
    pub fn jacobian_dot_mul(
        &self,
        posture: &ChainPosture<R, N>,
        qd: &[R; N],
        v: &[R; N],
    ) -> [R; 6] {
        let (motions, tool_velocity) = self.joint_motions(posture, qd);
        let p = posture.tool.translation;
        let (mut lin, mut ang) = ([R::ZERO; 3], [R::ZERO; 3]);
        for ((m, link), &vi) in motions.iter().zip(&self.links).zip(v) {
            let axis_dot = cross(m.omega, m.axis);
            match link.kind {
                JointKind::Revolute => {
                    let col = add(
                        cross(axis_dot, sub(p, m.origin)),
                        cross(m.axis, sub(tool_velocity, m.origin_velocity)),
                    );
                    lin = add(lin, scale(vi, col));
                    ang = add(ang, scale(vi, axis_dot));
                }
                JointKind::Prismatic => lin = add(lin, scale(vi, axis_dot)),
            }
        }
        [lin[0], lin[1], lin[2], ang[0], ang[1], ang[2]]
    }

    /// B(q) at a posture (CRBA), kg·m².
    pub fn mass_matrix_at_posture(&self, posture: &ChainPosture<R, N>) -> [[R; N]; N] {
        self.mass_matrix_at(&posture.links)
    }

    /// B(q) v (RNEA with q̇ = 0, q̈ = v, no gravity; rotor inertias included), N·m.
    pub fn mass_matrix_mul(&self, posture: &ChainPosture<R, N>, v: &[R; N]) -> [R; N] {
        self.rnea_at(&posture.links, &[R::ZERO; N], v, false)
    }

    /// g(q) at a posture (RNEA with q̇ = q̈ = 0), N·m.
    pub fn gravity_at(&self, posture: &ChainPosture<R, N>) -> [R; N] {
        self.rnea_at(&posture.links, &[R::ZERO; N], &[R::ZERO; N], true)
    }

    /// C(q, q̇) v, N·m, for the Coriolis matrix of the Christoffel symbols of the first kind
    /// (Ḃ − 2C skew-symmetric; C(q, q̇) q̇ = [`Chain::coriolis`]).
    ///
    /// The Coriolis torque c(q̇) = Σ Γ_ijk q̇_j q̇_k is a quadratic form whose Γ_ijk is symmetric
    /// in j, k, and C(q, q̇) v = Σ Γ_ijk v_j q̇_k is its polarisation: one RNEA pass with two
    /// velocity recursions, the products v × S q̇_i and v ×* I v symmetrised. With v = q̇ every
    /// symmetrised term is ½ (x + x) = x, so the bits are those of [`Chain::coriolis`].
    pub fn coriolis_mul(&self, posture: &ChainPosture<R, N>, qd: &[R; N], v: &[R; N]) -> [R; N] {
        let half = R::from_f64(0.5);
        let placements = &posture.links;
        let (mut vel_u, mut vel_w, mut acc) = (Motion::zero(), Motion::zero(), Motion::zero());
        let mut forces = [Force::default(); N];
        for i in 0..N {
            let link = &self.links[i];
            let s = link.subspace();
            let (ju, jw) = (s.scale(qd[i]), s.scale(v[i]));
            vel_u = placements[i].act_inv_motion(&vel_u).add(&ju);
            vel_w = placements[i].act_inv_motion(&vel_w).add(&jw);
            let bias = vel_u.cross_motion(&jw).add(&vel_w.cross_motion(&ju));
            acc = placements[i].act_inv_motion(&acc).add(&bias.scale(half));
            let inertia = &link.inertia;
            let gyro = vel_u
                .cross_force(&inertia.momentum(&vel_w))
                .add(&vel_w.cross_force(&inertia.momentum(&vel_u)));
            forces[i] = inertia.momentum(&acc).add(&gyro.scale(half));
        }
        let mut tau = [R::ZERO; N];
        for i in (0..N).rev() {
            tau[i] = self.links[i].subspace().dot_force(&forces[i]);
            if i > 0 {
                let f = placements[i].act_force(&forces[i]);
                forces[i - 1] = forces[i - 1].add(&f);
            }
        }
        tau
    }
}
