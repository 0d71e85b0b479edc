//! The paper's planar two-link SCARA (`fuzzymap_arm::Arm`) as a [`Manipulator`] with N = M = 2:
//! its closed forms, evaluated in the order of the "careful" control laws (two `sin_cos`
//! calls per step give p, J, J̇ v, cos q2 and sin q2).

use fuzzymap_arm::{Arm, ArmError, Mat2, Vec2};
use fuzzymap_real::Real;

use crate::error::{ManipulatorError, Result};
use crate::manipulator::Manipulator;

/// sin/cos of q1 and q1 + q2, the tool position from them, and what follows by a few flops.
///
/// Two transcendental calls (`sin_cos` of q1 and of q1 + q2) per posture; p = FK(q) is formed
/// here, once, so that J = [[−y, −l2 s12], [x, l2 c12]] reuses it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmPosture<R> {
    q: Vec2<R>,
    s1: R,
    c1: R,
    s12: R,
    c12: R,
    /// l2, m.
    l2: R,
    /// l1, m.
    l1: R,
    /// p = FK(q), m.
    p: Vec2<R>,
}

impl<R: Real> ArmPosture<R> {
    /// The posture of `arm` at q, rad.
    #[inline]
    pub fn new(arm: &Arm<R>, q: Vec2<R>) -> Self {
        let params = arm.params();
        let (s1, c1) = q[0].sin_cos();
        let (s12, c12) = (q[0] + q[1]).sin_cos();
        let (l1, l2) = (params.l1, params.l2);
        let p = [l1 * c1 + l2 * c12, l1 * s1 + l2 * s12];
        ArmPosture {
            q,
            s1,
            c1,
            s12,
            c12,
            l2,
            l1,
            p,
        }
    }

    /// p = FK(q), m (Eq. 6's kinematics).
    #[inline]
    pub fn position(&self) -> Vec2<R> {
        self.p
    }

    /// J(q), m/rad: [[−y, −l2 s12], [x, l2 c12]].
    #[inline]
    pub fn jacobian(&self) -> Mat2<R> {
        let p = self.p;
        Mat2::new(-p[1], -self.l2 * self.s12, p[0], self.l2 * self.c12)
    }

    /// cos q2 = c1 c12 + s1 s12.
    #[inline]
    pub fn cos_q2(&self) -> R {
        self.c1 * self.c12 + self.s1 * self.s12
    }

    /// sin q2 = s12 c1 − c12 s1.
    #[inline]
    pub fn sin_q2(&self) -> R {
        self.s12 * self.c1 - self.c12 * self.s1
    }

    /// J̇ v for the joint velocity q̇ and a joint vector v, m/s²:
    /// J̇ = [[−l1 c1 q̇1 − l2 c12 w, −l2 c12 w], [−l1 s1 q̇1 − l2 s12 w, −l2 s12 w]], w = q̇1 + q̇2,
    /// so J̇ v = (−l1 q̇1 v1) (c1, s1) − l2 w (v1 + v2) (c12, s12).
    #[inline]
    pub fn jacobian_dot_mul(&self, qd: Vec2<R>, v: Vec2<R>) -> Vec2<R> {
        let a = self.l1 * qd[0] * v[0];
        let b = self.l2 * (qd[0] + qd[1]) * (v[0] + v[1]);
        [-(a * self.c1) - b * self.c12, -(a * self.s1) - b * self.s12]
    }
}

impl<R: Real> Manipulator<R, 2, 2> for Arm<R> {
    type Posture = ArmPosture<R>;
    /// 1 / det J.
    type TaskFactor = R;

    #[inline]
    fn posture(&self, q: &Vec2<R>) -> ArmPosture<R> {
        ArmPosture::new(self, *q)
    }

    #[inline]
    fn joint_positions(&self, posture: &ArmPosture<R>) -> Vec2<R> {
        posture.q
    }

    #[inline]
    fn task_position(&self, posture: &ArmPosture<R>) -> Vec2<R> {
        posture.position()
    }

    #[inline]
    fn task_jacobian(&self, posture: &ArmPosture<R>) -> [[R; 2]; 2] {
        posture.jacobian().0
    }

    #[inline]
    fn task_jacobian_dot_mul(&self, posture: &ArmPosture<R>, qd: &Vec2<R>, v: &Vec2<R>) -> Vec2<R> {
        posture.jacobian_dot_mul(*qd, *v)
    }

    /// B (Eq. 4) from cos q2 = c1 c12 + s1 s12 (no third transcendental).
    #[inline]
    fn mass_matrix(&self, posture: &ArmPosture<R>) -> [[R; 2]; 2] {
        self.mass_matrix_from_cos(posture.cos_q2()).0
    }

    /// C(q, q̇) v with C = h sin q2 [[−q̇2, −(q̇1 + q̇2)], [q̇1, 0]] (Eq. 5).
    #[inline]
    fn coriolis_mul(&self, posture: &ArmPosture<R>, qd: &Vec2<R>, v: &Vec2<R>) -> Vec2<R> {
        let hs = self.h() * posture.sin_q2();
        [
            -(hs * (qd[1] * v[0] + (qd[0] + qd[1]) * v[1])),
            hs * qd[0] * v[0],
        ]
    }

    /// Zero: the SCARA moves in the horizontal plane.
    #[inline]
    fn gravity(&self, _posture: &ArmPosture<R>) -> Vec2<R> {
        [R::ZERO; 2]
    }

    #[inline]
    fn has_gravity(&self) -> bool {
        false
    }

    /// F q̇ = (μ1 q̇1, μ2 q̇2) (Eq. 7).
    #[inline]
    fn viscous(&self, qd: &Vec2<R>) -> Vec2<R> {
        let a = self.params();
        [a.mu1 * qd[0], a.mu2 * qd[1]]
    }

    /// 1 / det J, after the singularity check of `fuzzymap_arm::invert_jacobian`
    /// (|det J| ≤ [`Arm::singularity_tolerance`], m², or a non-finite det is singular).
    #[inline]
    fn factor_task(&self, posture: &ArmPosture<R>, j: &[[R; 2]; 2]) -> Result<R> {
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        if !det.is_finite() || det.abs() <= self.singularity_tolerance() {
            return Err(ManipulatorError::Arm {
                source: ArmError::Singular {
                    q1: posture.q[0].to_f64(),
                    q2: posture.q[1].to_f64(),
                    det: det.to_f64(),
                },
            });
        }
        Ok(R::ONE / det)
    }

    /// J⁻¹ v without forming J⁻¹: adj(J) v · (1 / det J).
    #[inline]
    fn solve_factored(&self, inv_det: &R, j: &[[R; 2]; 2], v: &Vec2<R>) -> Vec2<R> {
        [
            (j[1][1] * v[0] - j[0][1] * v[1]) * *inv_det,
            (j[0][0] * v[1] - j[1][0] * v[0]) * *inv_det,
        ]
    }

    fn forward_dynamics(&self, q: &Vec2<R>, qd: &Vec2<R>, tau: &Vec2<R>) -> Result<Vec2<R>> {
        Ok(Arm::forward_dynamics(self, *q, *qd, *tau)?)
    }

    fn task_coordinate_names(&self) -> [&'static str; 2] {
        ["x", "y"]
    }
}
