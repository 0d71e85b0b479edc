//! The elements an n-joint map set maps: of Jᵀ, B J⁻¹ and g, or of the structured factors.

use core::fmt;

use crate::nd::model::NdExact;

/// Which matrix an element belongs to.
///
/// | Variant | Name | Meaning |
/// |---|---|---|
/// | `Jt` | `jt` | Jᵀ(q), N × M (Eq. 10) |
/// | `BJinv` | `bjinv` | B(q) J(q)⁻¹, N × M (Eq. 10) |
/// | `Gravity` | `g` | g(q), N × 1 |
/// | `Kt` | `kt` | Jᵀ at q1 = 0: Jᵀ(q) = Kᵀ(q2…) S(q1)ᵀ |
/// | `BK` | `bk` | B J⁻¹ at q1 = 0: B J⁻¹(q) = B K⁻¹(q2…) S(q1)ᵀ |
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum NdMatrix {
    /// Jᵀ.
    Jt,
    /// B J⁻¹.
    BJinv,
    /// g.
    Gravity,
    /// Kᵀ = Jᵀ(0, q2, …).
    Kt,
    /// B K⁻¹ = B J⁻¹(0, q2, …).
    BK,
}

impl NdMatrix {
    /// `jt`, `bjinv`, `g`, `kt`, `bk`.
    pub fn as_str(self) -> &'static str {
        match self {
            NdMatrix::Jt => "jt",
            NdMatrix::BJinv => "bjinv",
            NdMatrix::Gravity => "g",
            NdMatrix::Kt => "kt",
            NdMatrix::BK => "bk",
        }
    }
}

/// One element (row, col from 0) of an [`NdMatrix`]; named `jt_12`, `bk_31`, `g_2` (from 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct NdElement {
    /// The matrix.
    pub matrix: NdMatrix,
    /// Row, from 0.
    pub row: usize,
    /// Column, from 0 (0 for g).
    pub col: usize,
}

impl NdElement {
    /// The element's value in exact terms (for `Kt`/`BK`: terms computed at q1 = 0).
    pub fn of(self, e: &NdExact) -> f64 {
        match self.matrix {
            NdMatrix::Jt | NdMatrix::Kt => e.jt[(self.row, self.col)],
            NdMatrix::BJinv | NdMatrix::BK => e.bjinv[(self.row, self.col)],
            NdMatrix::Gravity => e.g[self.row],
        }
    }

    /// Every element of `matrix` for N joints and M task coordinates, row-major.
    pub fn all(matrix: NdMatrix, n: usize, m: usize) -> Vec<NdElement> {
        let cols = if matrix == NdMatrix::Gravity { 1 } else { m };
        (0..n)
            .flat_map(|row| (0..cols).map(move |col| NdElement { matrix, row, col }))
            .collect()
    }
}

impl fmt::Display for NdElement {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.matrix == NdMatrix::Gravity {
            write!(f, "g_{}", self.row + 1)
        } else {
            write!(
                f,
                "{}_{}{}",
                self.matrix.as_str(),
                self.row + 1,
                self.col + 1
            )
        }
    }
}
