//! Small fixed-size spatial algebra: 3-vectors, 3 × 3 matrices, rigid placements (SE(3)),
//! motion and force vectors.
//!
//! Written by hand rather than with nalgebra because the scalar must be any
//! [`fuzzymap_real::Real`], including the operation-counting `Counted`, which is not a
//! `nalgebra::RealField` (no `SimdValue`, `ComplexField`, ...); and because a 6-vector split
//! into its linear and angular halves lets every product skip the zero blocks of a spatial
//! transform (Featherstone 2008, ch. 2; the conventions are Pinocchio's: linear part first,
//! a placement `M = (R, p)` maps child coordinates to parent coordinates, x_parent = R x + p).

use fuzzymap_real::Real;

/// A 3-vector (m, m/s, rad/s, N, N·m depending on use).
pub type Vec3<R> = [R; 3];
/// A 3 × 3 matrix, row-major.
pub type Mat3<R> = [[R; 3]; 3];

/// a + b.
#[inline]
pub(crate) fn add<R: Real>(a: Vec3<R>, b: Vec3<R>) -> Vec3<R> {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
/// a − b.
#[inline]
pub(crate) fn sub<R: Real>(a: Vec3<R>, b: Vec3<R>) -> Vec3<R> {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
/// s a.
#[inline]
pub(crate) fn scale<R: Real>(s: R, a: Vec3<R>) -> Vec3<R> {
    [s * a[0], s * a[1], s * a[2]]
}
/// a · b.
#[inline]
pub(crate) fn dot<R: Real>(a: Vec3<R>, b: Vec3<R>) -> R {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
/// a × b.
#[inline]
pub(crate) fn cross<R: Real>(a: Vec3<R>, b: Vec3<R>) -> Vec3<R> {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
/// A v.
#[inline]
pub(crate) fn mat_vec<R: Real>(a: &Mat3<R>, v: Vec3<R>) -> Vec3<R> {
    [dot(a[0], v), dot(a[1], v), dot(a[2], v)]
}
/// Aᵀ v.
#[inline]
pub(crate) fn mat_t_vec<R: Real>(a: &Mat3<R>, v: Vec3<R>) -> Vec3<R> {
    [
        a[0][0] * v[0] + a[1][0] * v[1] + a[2][0] * v[2],
        a[0][1] * v[0] + a[1][1] * v[1] + a[2][1] * v[2],
        a[0][2] * v[0] + a[1][2] * v[1] + a[2][2] * v[2],
    ]
}
/// A B.
#[inline]
pub(crate) fn mat_mul<R: Real>(a: &Mat3<R>, b: &Mat3<R>) -> Mat3<R> {
    let mut m = [[R::ZERO; 3]; 3];
    for (i, row) in m.iter_mut().enumerate() {
        for (j, e) in row.iter_mut().enumerate() {
            *e = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    m
}
/// Aᵀ.
#[inline]
pub(crate) fn transpose<R: Real>(a: &Mat3<R>) -> Mat3<R> {
    [
        [a[0][0], a[1][0], a[2][0]],
        [a[0][1], a[1][1], a[2][1]],
        [a[0][2], a[1][2], a[2][2]],
    ]
}
/// The identity matrix.
#[inline]
pub(crate) fn identity<R: Real>() -> Mat3<R> {
    let (o, z) = (R::ONE, R::ZERO);
    [[o, z, z], [z, o, z], [z, z, o]]
}

/// Rotation by `angle` rad about the unit `axis` (Rodrigues: I + sin θ [a]× + (1 − cos θ) [a]×²).
pub(crate) fn axis_angle<R: Real>(axis: Vec3<R>, angle: R) -> Mat3<R> {
    let (s, c) = angle.sin_cos();
    let t = R::ONE - c;
    let [x, y, z] = axis;
    [
        [c + t * x * x, t * x * y - s * z, t * x * z + s * y],
        [t * x * y + s * z, c + t * y * y, t * y * z - s * x],
        [t * x * z - s * y, t * y * z + s * x, c + t * z * z],
    ]
}

/// URDF roll-pitch-yaw (rad, fixed axes x, y, z): R = Rz(yaw) Ry(pitch) Rx(roll).
pub(crate) fn rpy<R: Real>(rpy: Vec3<R>) -> Mat3<R> {
    let (sr, cr) = rpy[0].sin_cos();
    let (sp, cp) = rpy[1].sin_cos();
    let (sy, cy) = rpy[2].sin_cos();
    [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]
}

/// A rigid placement of a child frame in a parent frame: x_parent = R x_child + p (SE(3)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement<R> {
    /// Rotation R (child axes in parent coordinates), row-major.
    pub rotation: Mat3<R>,
    /// Translation p, m: the child origin in parent coordinates.
    pub translation: Vec3<R>,
}

impl<R: Real> Placement<R> {
    /// The identity placement.
    pub fn identity() -> Self {
        Self {
            rotation: identity(),
            translation: [R::ZERO; 3],
        }
    }
    /// A URDF `<origin xyz rpy>`: translation xyz (m), rotation Rz(yaw) Ry(pitch) Rx(roll)
    /// from roll-pitch-yaw angles (rad).
    pub fn from_xyz_rpy(xyz: Vec3<R>, roll_pitch_yaw: Vec3<R>) -> Self {
        Self {
            rotation: rpy(roll_pitch_yaw),
            translation: xyz,
        }
    }
    /// self ∘ other: the placement of other's child in self's parent.
    pub fn compose(&self, other: &Self) -> Self {
        Self {
            rotation: mat_mul(&self.rotation, &other.rotation),
            translation: add(mat_vec(&self.rotation, other.translation), self.translation),
        }
    }
    /// A point given in child coordinates, in parent coordinates (m).
    pub fn act_point(&self, x: Vec3<R>) -> Vec3<R> {
        add(mat_vec(&self.rotation, x), self.translation)
    }
    /// A motion given in parent coordinates, in child coordinates.
    #[inline]
    pub(crate) fn act_inv_motion(&self, m: &Motion<R>) -> Motion<R> {
        let lin = sub(m.lin, cross(self.translation, m.ang));
        Motion {
            lin: mat_t_vec(&self.rotation, lin),
            ang: mat_t_vec(&self.rotation, m.ang),
        }
    }
    /// A force given in child coordinates, in parent coordinates.
    #[inline]
    pub(crate) fn act_force(&self, f: &Force<R>) -> Force<R> {
        let lin = mat_vec(&self.rotation, f.lin);
        let ang = add(mat_vec(&self.rotation, f.ang), cross(self.translation, lin));
        Force { lin, ang }
    }
}

/// A spatial motion vector (twist or acceleration) at a frame's origin, in its coordinates.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Motion<R> {
    /// Linear part, m/s (or m/s²).
    pub(crate) lin: Vec3<R>,
    /// Angular part, rad/s (or rad/s²).
    pub(crate) ang: Vec3<R>,
}

impl<R: Real> Motion<R> {
    /// The zero motion.
    #[inline]
    pub(crate) fn zero() -> Self {
        Self {
            lin: [R::ZERO; 3],
            ang: [R::ZERO; 3],
        }
    }
    /// self + other.
    #[inline]
    pub(crate) fn add(&self, o: &Self) -> Self {
        Self {
            lin: add(self.lin, o.lin),
            ang: add(self.ang, o.ang),
        }
    }
    /// s self.
    #[inline]
    pub(crate) fn scale(&self, s: R) -> Self {
        Self {
            lin: scale(s, self.lin),
            ang: scale(s, self.ang),
        }
    }
    /// The motion cross product self × m (Featherstone's crm).
    #[inline]
    pub(crate) fn cross_motion(&self, m: &Self) -> Self {
        Self {
            lin: add(cross(self.ang, m.lin), cross(self.lin, m.ang)),
            ang: cross(self.ang, m.ang),
        }
    }
    /// The force cross product self ×* f (Featherstone's crf).
    #[inline]
    pub(crate) fn cross_force(&self, f: &Force<R>) -> Force<R> {
        Force {
            lin: cross(self.ang, f.lin),
            ang: add(cross(self.ang, f.ang), cross(self.lin, f.lin)),
        }
    }
    /// The pairing ⟨self, f⟩ (power, W).
    #[inline]
    pub(crate) fn dot_force(&self, f: &Force<R>) -> R {
        dot(self.lin, f.lin) + dot(self.ang, f.ang)
    }
}

/// A spatial force vector (wrench) at a frame's origin, in its coordinates.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Force<R> {
    /// Force, N.
    pub(crate) lin: Vec3<R>,
    /// Moment about the origin, N·m.
    pub(crate) ang: Vec3<R>,
}

impl<R: Real> Force<R> {
    /// self + other.
    #[inline]
    pub(crate) fn add(&self, o: &Self) -> Self {
        Self {
            lin: add(self.lin, o.lin),
            ang: add(self.ang, o.ang),
        }
    }
    /// s self.
    #[inline]
    pub(crate) fn scale(&self, s: R) -> Self {
        Self {
            lin: scale(s, self.lin),
            ang: scale(s, self.ang),
        }
    }
}
