//! Arm parameters (paper Table 1) and their validation.

use fuzzymap_real::Real;

use crate::error::{ArmError, Result};

/// How the rotors' inertia enters the mass matrix.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum RotorModel {
    /// Paper Eq. 4: each rotor's reflected inertia j·kr² on its own joint's diagonal only (the
    /// "armature" of Pinocchio and MuJoCo).
    #[default]
    Reflected,
    /// Physically complete rotor model: additionally j2 on B11 and kr·j2 on B12 = B21 (the
    /// second rotor rides on link 1). Changes a2 by about 0.6 %.
    Complete,
}

/// Physical parameters of the planar two-link arm (paper Table 1).
///
/// | Name | Default | Unit | Meaning |
/// |---|---|---|---|
/// | `l1`, `l2` | 0.25 | m | link lengths |
/// | `lc1` | 0.118 | m | centre of mass of link 1 from joint 1 |
/// | `lc2` | 0.116 | m | centre of mass of link 2 from joint 2 |
/// | `m1` … `m4` | 11.4, 19.5, 2.0, 1.5 | kg | masses of links 1–4 (3 and 4 sit at the tip of link 2) |
/// | `i1` … `i4` | 0.23, 0.16, 0.10, 0.10 | kg m² | link inertias about the vertical axis |
/// | `j1`, `j2` | 5e-5 | kg m² | rotor inertias |
/// | `mu1`, `mu2` | 11.5, 6.0 | N m s/rad | viscous friction (Eq. 7) |
/// | `kr` | 100 | – | gear ratio |
/// | `rotor` | `Reflected` | – | rotor model ([`RotorModel`]) |
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(missing_docs)]
pub struct ArmParams<R> {
    pub l1: R,
    pub l2: R,
    pub lc1: R,
    pub lc2: R,
    pub m1: R,
    pub m2: R,
    pub m3: R,
    pub m4: R,
    pub i1: R,
    pub i2: R,
    pub i3: R,
    pub i4: R,
    pub j1: R,
    pub j2: R,
    pub mu1: R,
    pub mu2: R,
    pub kr: R,
    pub rotor: RotorModel,
}

impl ArmParams<f64> {
    /// The paper's Table 1.
    pub fn table1() -> Self {
        ArmParams {
            l1: 0.25,
            l2: 0.25,
            lc1: 0.118,
            lc2: 0.116,
            m1: 11.40,
            m2: 19.50,
            m3: 2.00,
            m4: 1.50,
            i1: 0.23,
            i2: 0.16,
            i3: 0.10,
            i4: 0.10,
            j1: 5.0e-5,
            j2: 5.0e-5,
            mu1: 11.50,
            mu2: 6.00,
            kr: 100.0,
            rotor: RotorModel::Reflected,
        }
    }
}

impl Default for ArmParams<f64> {
    fn default() -> Self {
        Self::table1()
    }
}

impl<R: Real> ArmParams<R> {
    /// The same parameters in another scalar type.
    pub fn cast<S: Real>(&self) -> ArmParams<S> {
        let c = |v: R| S::from_f64(v.to_f64());
        ArmParams {
            l1: c(self.l1),
            l2: c(self.l2),
            lc1: c(self.lc1),
            lc2: c(self.lc2),
            m1: c(self.m1),
            m2: c(self.m2),
            m3: c(self.m3),
            m4: c(self.m4),
            i1: c(self.i1),
            i2: c(self.i2),
            i3: c(self.i3),
            i4: c(self.i4),
            j1: c(self.j1),
            j2: c(self.j2),
            mu1: c(self.mu1),
            mu2: c(self.mu2),
            kr: c(self.kr),
            rotor: self.rotor,
        }
    }

    /// Checks every parameter: lengths and masses finite and > 0, inertias, friction and
    /// centre-of-mass distances finite and ≥ 0, gear ratio finite and > 0.
    ///
    /// # Errors
    /// [`ArmError::InvalidParameter`] naming the first offending key.
    pub fn validate(&self) -> Result<()> {
        let positive: [(&'static str, R); 7] = [
            ("l1", self.l1),
            ("l2", self.l2),
            ("m1", self.m1),
            ("m2", self.m2),
            ("m3", self.m3),
            ("m4", self.m4),
            ("kr", self.kr),
        ];
        for (key, v) in positive {
            if !(v.is_finite() && v > R::ZERO) {
                return Err(ArmError::InvalidParameter {
                    key,
                    value: v.to_f64(),
                    expected: "a finite number > 0",
                });
            }
        }
        let non_negative: [(&'static str, R); 10] = [
            ("lc1", self.lc1),
            ("lc2", self.lc2),
            ("i1", self.i1),
            ("i2", self.i2),
            ("i3", self.i3),
            ("i4", self.i4),
            ("j1", self.j1),
            ("j2", self.j2),
            ("mu1", self.mu1),
            ("mu2", self.mu2),
        ];
        for (key, v) in non_negative {
            if !(v.is_finite() && v >= R::ZERO) {
                return Err(ArmError::InvalidParameter {
                    key,
                    value: v.to_f64(),
                    expected: "a finite number ≥ 0",
                });
            }
        }
        Ok(())
    }
}
