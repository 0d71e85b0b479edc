//! Rigid-body spatial inertia about a frame's origin.
//!
//! Stored as (m, h = m c, I_O): mass, first moment and the rotational inertia about the
//! origin (not the centre of mass), so that adding two bodies and changing frames need no
//! division (a massless link is exact) and stay valid for any scalar.

use fuzzymap_real::Real;

use crate::spatial::{add, cross, mat_mul, mat_vec, scale, sub, transpose, Force, Mat3, Motion};
use crate::spatial::{Placement, Vec3};

/// The inertia of a rigid body about a frame's origin, in that frame's coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpatialInertia<R> {
    /// Mass m, kg.
    pub mass: R,
    /// First moment h = m c, kg·m (c the centre of mass).
    pub first_moment: Vec3<R>,
    /// Rotational inertia about the origin `I_O = I_c − m [c]×²`, kg·m², symmetric.
    pub rotational: Mat3<R>,
}

/// [a]× b × … as a matrix: [a]× [b]× (for the parallel-axis terms).
fn skew_skew<R: Real>(a: Vec3<R>, b: Vec3<R>) -> Mat3<R> {
    // [a]×[b]× = b aᵀ − (a·b) I.
    let d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let mut m = [[R::ZERO; 3]; 3];
    for (i, row) in m.iter_mut().enumerate() {
        for (j, e) in row.iter_mut().enumerate() {
            *e = b[i] * a[j];
        }
        row[i] -= d;
    }
    m
}

fn mat_add<R: Real>(a: &Mat3<R>, b: &Mat3<R>) -> Mat3<R> {
    [add(a[0], b[0]), add(a[1], b[1]), add(a[2], b[2])]
}

fn mat_sub<R: Real>(a: &Mat3<R>, b: &Mat3<R>) -> Mat3<R> {
    [sub(a[0], b[0]), sub(a[1], b[1]), sub(a[2], b[2])]
}

impl<R: Real> SpatialInertia<R> {
    /// No mass.
    pub fn zero() -> Self {
        Self {
            mass: R::ZERO,
            first_moment: [R::ZERO; 3],
            rotational: [[R::ZERO; 3]; 3],
        }
    }

    /// From a URDF `<inertial>`: mass m (kg), centre of mass c (m) and the inertia I_c
    /// (kg·m², about c, in axes rotated by `com_rotation` from the frame's).
    pub fn from_com(mass: R, com: Vec3<R>, com_rotation: &Mat3<R>, inertia_com: &Mat3<R>) -> Self {
        let i_c = mat_mul(
            &mat_mul(com_rotation, inertia_com),
            &transpose(com_rotation),
        );
        // I_O = I_c − m [c]×[c]×.
        let i_o = mat_sub(&i_c, &scale_mat(mass, &skew_skew(com, com)));
        Self {
            mass,
            first_moment: scale(mass, com),
            rotational: i_o,
        }
    }

    /// The sum of two bodies given in the same frame.
    pub fn add(&self, o: &Self) -> Self {
        Self {
            mass: self.mass + o.mass,
            first_moment: add(self.first_moment, o.first_moment),
            rotational: mat_add(&self.rotational, &o.rotational),
        }
    }

    /// This inertia, given in the child frame of `placement`, about the parent frame's origin
    /// in parent coordinates: `I_O' = R I_O Rᵀ − [p]×[Rh]× − [Rh]×[p]× − m [p]×[p]×`.
    pub fn transformed(&self, placement: &Placement<R>) -> Self {
        let r = &placement.rotation;
        let p = placement.translation;
        let rh = mat_vec(r, self.first_moment);
        let rot = mat_mul(&mat_mul(r, &self.rotational), &transpose(r));
        let cross_terms = mat_add(&skew_skew(p, rh), &skew_skew(rh, p));
        let shift = mat_add(&cross_terms, &scale_mat(self.mass, &skew_skew(p, p)));
        Self {
            mass: self.mass,
            first_moment: add(rh, scale(self.mass, p)),
            rotational: mat_sub(&rot, &shift),
        }
    }

    /// The momentum I v of a body moving with twist v: (m v_lin − h × ω, I_O ω + h × v_lin).
    #[inline]
    pub(crate) fn momentum(&self, v: &Motion<R>) -> Force<R> {
        let lin = sub(scale(self.mass, v.lin), cross(self.first_moment, v.ang));
        let ang = add(
            mat_vec(&self.rotational, v.ang),
            cross(self.first_moment, v.lin),
        );
        Force { lin, ang }
    }
}

fn scale_mat<R: Real>(s: R, a: &Mat3<R>) -> Mat3<R> {
    [scale(s, a[0]), scale(s, a[1]), scale(s, a[2])]
}
