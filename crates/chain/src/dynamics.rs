//! Joint-space dynamics of the chain (paper Eq. 1 for n joints: B(q) q̈ + C(q, q̇) q̇ + g(q) +
//! F(q̇) = τ): RNEA, CRBA and forward dynamics by Cholesky (Featherstone 2008, ch. 5–6).

use fuzzymap_real::Real;

use crate::error::{ChainError, Result};
use crate::model::Chain;
use crate::spatial::{Force, Motion, Placement};

impl<R: Real, const N: usize> Chain<R, N> {
    /// The placement of each body in the previous one's frame (the base's for body 1).
    #[inline]
    pub(crate) fn link_placements(&self, q: &[R; N]) -> [Placement<R>; N] {
        let mut m = [Placement::identity(); N];
        for (i, mi) in m.iter_mut().enumerate() {
            *mi = self.links[i].placement(q[i], self.aligned[i]);
        }
        m
    }

    /// The recursive Newton–Euler algorithm with an explicit base acceleration (base
    /// coordinates): a₀ = −g for the dynamics, 0 for kinematic drifts.
    fn rnea_with(&self, q: &[R; N], qd: &[R; N], qdd: &[R; N], gravity: bool) -> [R; N] {
        self.rnea_at(&self.link_placements(q), qd, qdd, gravity)
    }

    /// RNEA given the link placements at q.
    pub(crate) fn rnea_at(
        &self,
        placements: &[Placement<R>; N],
        qd: &[R; N],
        qdd: &[R; N],
        gravity: bool,
    ) -> [R; N] {
        let g = if gravity { self.gravity } else { [R::ZERO; 3] };
        let mut parent_acc = Motion {
            lin: [-g[0], -g[1], -g[2]],
            ang: [R::ZERO; 3],
        };
        let mut parent_vel = Motion::zero();
        let mut forces = [Force::default(); N];
        for i in 0..N {
            let link = &self.links[i];
            let s = link.subspace();
            let vj = s.scale(qd[i]);
            let v = placements[i].act_inv_motion(&parent_vel).add(&vj);
            let a = placements[i]
                .act_inv_motion(&parent_acc)
                .add(&s.scale(qdd[i]))
                .add(&v.cross_motion(&vj));
            let inertia = &link.inertia;
            forces[i] = inertia
                .momentum(&a)
                .add(&v.cross_force(&inertia.momentum(&v)));
            parent_vel = v;
            parent_acc = a;
        }
        let mut tau = [R::ZERO; N];
        for i in (0..N).rev() {
            let link = &self.links[i];
            tau[i] = link.subspace().dot_force(&forces[i]) + link.drive.armature() * qdd[i];
            if i > 0 {
                let f = placements[i].act_force(&forces[i]);
                forces[i - 1] = forces[i - 1].add(&f);
            }
        }
        tau
    }

    /// Inverse dynamics τ = B(q) q̈ + C(q, q̇) q̇ + g(q) (RNEA; Eq. 1 without friction), N·m
    /// (N for prismatic joints). q in rad (m), q̇ in rad/s, q̈ in rad/s². The rotor inertia
    /// k² J_m of each drive is included (Pinocchio's armature); friction is not
    /// ([`Chain::friction`]).
    ///
    /// # Example
    /// ```
    /// # #[cfg(feature = "std")] {
    /// use fuzzymap_chain::{Chain, ChainSpec};
    /// let urdf = r#"<robot name="pendulum"><link name="base"/>
    ///   <link name="rod"><inertial><origin xyz="0.5 0 0"/><mass value="2"/>
    ///     <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
    ///   <joint name="j" type="continuous"><parent link="base"/><child link="rod"/>
    ///     <axis xyz="0 1 0"/></joint></robot>"#;
    /// let chain = Chain::<f64, 1>::from_urdf_str(urdf, &ChainSpec::new("rod"))?;
    /// // Horizontal rod, at rest: τ = m g l_c = 2 · 9.81 · 0.5 N·m about −y.
    /// let tau = chain.inverse_dynamics(&[0.0], &[0.0], &[0.0]);
    /// assert!((tau[0] + 9.81).abs() < 1e-12);
    /// # }
    /// # Ok::<(), fuzzymap_chain::ChainError>(())
    /// ```
    pub fn inverse_dynamics(&self, q: &[R; N], qd: &[R; N], qdd: &[R; N]) -> [R; N] {
        self.rnea_with(q, qd, qdd, true)
    }

    /// The nonlinear effects C(q, q̇) q̇ + g(q) (RNEA with q̈ = 0), N·m.
    pub fn nonlinear_effects(&self, q: &[R; N], qd: &[R; N]) -> [R; N] {
        self.rnea_with(q, qd, &[R::ZERO; N], true)
    }

    /// The Coriolis and centrifugal torques C(q, q̇) q̇ (RNEA with q̈ = 0 and no gravity), N·m.
    pub fn coriolis(&self, q: &[R; N], qd: &[R; N]) -> [R; N] {
        self.rnea_with(q, qd, &[R::ZERO; N], false)
    }

    /// The gravity torques g(q) (RNEA with q̇ = q̈ = 0), N·m.
    pub fn gravity_torque(&self, q: &[R; N]) -> [R; N] {
        self.rnea_with(q, &[R::ZERO; N], &[R::ZERO; N], true)
    }

    /// The potential energy U(q) = −Σ m_i gᵀ c_i of the bodies in the gravity field, J
    /// (zero at the base origin); g(q) = ∂U/∂q.
    pub fn potential_energy(&self, q: &[R; N]) -> R {
        let placements = self.link_placements(q);
        let mut body = Placement::identity();
        let mut u = R::ZERO;
        for (link, placement) in self.links.iter().zip(&placements) {
            body = body.compose(placement);
            let h = &link.inertia.first_moment;
            // m c in base coordinates = R h + m p.
            let mc = crate::spatial::add(
                crate::spatial::mat_vec(&body.rotation, *h),
                crate::spatial::scale(link.inertia.mass, body.translation),
            );
            u -= crate::spatial::dot(self.gravity, mc);
        }
        u
    }

    /// The kinetic energy T = ½ q̇ᵀ B(q) q̇, J (rotor inertias included).
    pub fn kinetic_energy(&self, q: &[R; N], qd: &[R; N]) -> R {
        let b = self.mass_matrix(q);
        let mut t = R::ZERO;
        for i in 0..N {
            for j in 0..N {
                t += qd[i] * b[i][j] * qd[j];
            }
        }
        t / R::from_f64(2.0)
    }

    /// The friction torques F(q̇) = b q̇ + f_c sign(q̇) of the drives (sign(0) = 0), N·m.
    pub fn friction(&self, qd: &[R; N]) -> [R; N] {
        let mut f = [R::ZERO; N];
        for ((fi, link), &v) in f.iter_mut().zip(&self.links).zip(qd) {
            let d = &link.drive;
            let sign = if v > R::ZERO {
                R::ONE
            } else if v < R::ZERO {
                -R::ONE
            } else {
                R::ZERO
            };
            *fi = d.viscous * v + d.coulomb * sign;
        }
        f
    }

    /// The joint-space inertia matrix B(q) (CRBA; symmetric positive definite for massive
    /// bodies), kg·m², with the drives' rotor inertias k² J_m on the diagonal.
    pub fn mass_matrix(&self, q: &[R; N]) -> [[R; N]; N] {
        self.mass_matrix_at(&self.link_placements(q))
    }

    /// CRBA given the link placements at q.
    pub(crate) fn mass_matrix_at(&self, placements: &[Placement<R>; N]) -> [[R; N]; N] {
        let mut composite = [self.links[0].inertia; N];
        for (c, link) in composite.iter_mut().zip(&self.links) {
            *c = link.inertia;
        }
        for i in (1..N).rev() {
            let child = composite[i].transformed(&placements[i]);
            composite[i - 1] = composite[i - 1].add(&child);
        }
        let mut b = [[R::ZERO; N]; N];
        for i in 0..N {
            let s = self.links[i].subspace();
            let mut f = composite[i].momentum(&s);
            b[i][i] = s.dot_force(&f) + self.links[i].drive.armature();
            for j in (0..i).rev() {
                f = placements[j + 1].act_force(&f);
                let bij = self.links[j].subspace().dot_force(&f);
                b[i][j] = bij;
                b[j][i] = bij;
            }
        }
        b
    }

    /// Forward dynamics q̈ = B(q)⁻¹ (τ − C(q, q̇) q̇ − g(q) − F(q̇)) (Eq. 1 solved by Cholesky),
    /// rad/s². τ in N·m.
    ///
    /// # Errors
    /// [`ChainError::NotPositiveDefinite`] when B(q) is not positive definite.
    pub fn forward_dynamics(&self, q: &[R; N], qd: &[R; N], tau: &[R; N]) -> Result<[R; N]> {
        // One set of placements (one sin/cos per joint) for both RNEA and CRBA.
        let placements = self.link_placements(q);
        let nle = self.rnea_at(&placements, qd, &[R::ZERO; N], true);
        let friction = self.friction(qd);
        let mut rhs = [R::ZERO; N];
        for i in 0..N {
            rhs[i] = tau[i] - nle[i] - friction[i];
        }
        let l = cholesky(&self.mass_matrix_at(&placements))?;
        Ok(cholesky_solve(&l, rhs))
    }
}

/// The lower Cholesky factor L of a symmetric positive definite A = L Lᵀ.
///
/// # Errors
/// [`ChainError::NotPositiveDefinite`] at the first pivot that is not positive.
pub fn cholesky<R: Real, const N: usize>(a: &[[R; N]; N]) -> Result<[[R; N]; N]> {
    let mut l = [[R::ZERO; N]; N];
    for j in 0..N {
        let mut d = a[j][j];
        for &x in &l[j][..j] {
            d -= x * x;
        }
        if d.partial_cmp(&R::ZERO) != Some(core::cmp::Ordering::Greater) {
            return Err(ChainError::NotPositiveDefinite {
                index: j,
                pivot: d.to_f64(),
            });
        }
        let ljj = d.sqrt();
        l[j][j] = ljj;
        for i in j + 1..N {
            let mut s = a[i][j];
            for (x, y) in l[i][..j].iter().zip(&l[j][..j]) {
                s -= *x * *y;
            }
            l[i][j] = s / ljj;
        }
    }
    Ok(l)
}

/// Solves L Lᵀ x = b for x, given the Cholesky factor L.
pub fn cholesky_solve<R: Real, const N: usize>(l: &[[R; N]; N], mut b: [R; N]) -> [R; N] {
    for i in 0..N {
        for k in 0..i {
            let t = l[i][k] * b[k];
            b[i] -= t;
        }
        b[i] /= l[i][i];
    }
    for i in (0..N).rev() {
        for k in i + 1..N {
            let t = l[k][i] * b[k];
            b[i] -= t;
        }
        b[i] /= l[i][i];
    }
    b
}
