//! What is mapped: the elements of Jᵀ and B J⁻¹ (Eq. 10–13) or of their radius-only factors,
//! and their exact values at a point of the domain.

use core::fmt;

use fuzzymap_arm::{structured_factors, Arm, Elbow, Mat2, StructuredFactors};

use crate::error::Result;
use crate::ids::ElementId;

/// A matrix of the control law (Eq. 10) that a setup provides a map of.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Matrix {
    /// Jᵀ, m. Its mapping error is Ψ2 (Eq. 13).
    Jt,
    /// B J⁻¹, kg m. Its mapping error is Ψ1 (Eq. 12).
    BJinv,
}

impl Matrix {
    /// `"jt"` or `"bjinv"`.
    pub fn as_str(self) -> &'static str {
        match self {
            Matrix::Jt => "jt",
            Matrix::BJinv => "bjinv",
        }
    }

    /// The name of its mapping-error matrix: `"psi2"` for Jᵀ, `"psi1"` for B J⁻¹.
    pub fn psi(self) -> &'static str {
        match self {
            Matrix::Jt => "psi2",
            Matrix::BJinv => "psi1",
        }
    }
}

impl fmt::Display for Matrix {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Matrix::Jt => "Jᵀ",
            Matrix::BJinv => "B J⁻¹",
        })
    }
}

/// What a setup maps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SetupKind {
    /// The four elements of Jᵀ.
    Jt,
    /// The four elements of B J⁻¹.
    BJinv,
    /// The six radius-only factors; provides both Jᵀ and B J⁻¹.
    Structured,
}

impl SetupKind {
    /// Its elements, in order (one map each).
    pub fn elements(self) -> &'static [ElementId] {
        match self {
            SetupKind::Jt | SetupKind::BJinv => &ElementId::MATRIX,
            SetupKind::Structured => &ElementId::FACTORS,
        }
    }

    /// Its element named `name` (`11`, `kt21`, …: a file stem or configuration key).
    pub fn element_named(self, name: &str) -> Option<ElementId> {
        self.elements().iter().copied().find(|e| e.name() == name)
    }

    /// The element names as a sentence (for error messages).
    pub fn element_names_text(self) -> &'static str {
        match self {
            SetupKind::Jt | SetupKind::BJinv => "one of 11, 12, 21, 22",
            SetupKind::Structured => "one of kt21, kt22, bk11, bk12, bk21, bk22",
        }
    }

    /// The matrices a map set of this kind provides.
    pub fn matrices(self) -> &'static [Matrix] {
        match self {
            SetupKind::Jt => &[Matrix::Jt],
            SetupKind::BJinv => &[Matrix::BJinv],
            SetupKind::Structured => &[Matrix::Jt, Matrix::BJinv],
        }
    }

    /// The kind of a setup directory from its name: `jt*` → Jᵀ, `bjinv*` → B J⁻¹,
    /// `structured*` → structured; `None` otherwise.
    pub fn from_setup_name(name: &str) -> Option<SetupKind> {
        if name.starts_with("structured") {
            Some(SetupKind::Structured)
        } else if name.starts_with("bjinv") {
            Some(SetupKind::BJinv)
        } else if name.starts_with("jt") {
            Some(SetupKind::Jt)
        } else {
            None
        }
    }
}

/// The exact matrices at one point of the domain.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExactPoint {
    /// Polar angle θ, rad.
    pub angle: f64,
    /// Radius r, m.
    pub radius: f64,
    /// The joint angles, rad (inverse kinematics on the domain's elbow branch).
    pub q_joint: [f64; 2],
    /// Jᵀ(q), m (Eq. 6 transposed).
    pub jt: Mat2<f64>,
    /// B(q) J⁻¹(q), kg m (Eq. 10).
    pub bjinv: Mat2<f64>,
    /// The radius-only factors kt21, kt22, B K⁻¹.
    pub factors: StructuredFactors<f64>,
}

impl ExactPoint {
    /// The exact matrices at (angle, rad; radius, m) on the `elbow` branch.
    ///
    /// # Errors
    /// [`crate::MappingError::Arm`] when the point is unreachable or singular.
    pub fn new(arm: &Arm<f64>, elbow: Elbow, angle: f64, radius: f64) -> Result<Self> {
        let p = fuzzymap_arm::from_polar(angle, radius);
        let q = arm.inverse_kinematics(p, elbow)?;
        Ok(ExactPoint {
            angle,
            radius,
            q_joint: q,
            jt: arm.jacobian(q).transpose(),
            bjinv: arm.b_jinv(q)?,
            factors: structured_factors(arm, radius, elbow)?,
        })
    }

    /// The exact matrix `m` here.
    pub fn matrix(&self, m: Matrix) -> Mat2<f64> {
        match m {
            Matrix::Jt => self.jt,
            Matrix::BJinv => self.bjinv,
        }
    }

    /// The exact value of element `id` of a setup of `kind` (`None` when a setup of `kind`
    /// has no such element).
    pub fn element(&self, kind: SetupKind, id: ElementId) -> Option<f64> {
        match (kind, id) {
            (SetupKind::Jt, ElementId::Matrix(e)) => Some(e.of(&self.jt)),
            (SetupKind::BJinv, ElementId::Matrix(e)) => Some(e.of(&self.bjinv)),
            (SetupKind::Structured, ElementId::Factor(f)) => Some(f.of(&self.factors)),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;
    use fuzzymap_arm::ArmParams;

    #[test]
    fn exact_elements_are_the_arm_functions() {
        let arm = Arm::new(ArmParams::table1()).unwrap();
        let e = ExactPoint::new(&arm, Elbow::Positive, 0.7, 0.4).unwrap();
        let q = arm
            .inverse_kinematics([0.4 * 0.7_f64.cos(), 0.4 * 0.7_f64.sin()], Elbow::Positive)
            .unwrap();
        let jt = arm.jacobian(q).transpose();
        let bj = arm.b_jinv(q).unwrap();
        for (k, &id) in ElementId::MATRIX.iter().enumerate() {
            let (r, c) = (k / 2, k % 2);
            assert_abs_diff_eq!(e.element(SetupKind::Jt, id).unwrap(), jt.at(r, c));
            assert_abs_diff_eq!(e.element(SetupKind::BJinv, id).unwrap(), bj.at(r, c));
        }
        // Jᵀ row 1 is (−y, x).
        assert_abs_diff_eq!(e.jt.at(0, 0), -0.4 * 0.7_f64.sin(), epsilon = 1e-14);
        assert_abs_diff_eq!(e.jt.at(0, 1), 0.4 * 0.7_f64.cos(), epsilon = 1e-14);
        assert!(e
            .element(SetupKind::Jt, ElementId::Factor(crate::Factor::Kt21))
            .is_none());
        assert!(e
            .element(SetupKind::Structured, ElementId::MATRIX[0])
            .is_none());
        assert_abs_diff_eq!(
            e.element(
                SetupKind::Structured,
                ElementId::Factor(crate::Factor::Bk12)
            )
            .unwrap(),
            e.factors.bk.at(0, 1)
        );
        assert_eq!(
            SetupKind::Structured.element_named("kt22"),
            Some(ElementId::Factor(crate::Factor::Kt22))
        );
        assert_eq!(SetupKind::Jt.element_named("kt22"), None);
    }

    #[test]
    fn kinds_from_names() {
        assert_eq!(SetupKind::from_setup_name("jt_2d"), Some(SetupKind::Jt));
        assert_eq!(
            SetupKind::from_setup_name("bjinv_lowcost"),
            Some(SetupKind::BJinv)
        );
        assert_eq!(
            SetupKind::from_setup_name("structured"),
            Some(SetupKind::Structured)
        );
        assert_eq!(SetupKind::from_setup_name("other"), None);
    }
}
