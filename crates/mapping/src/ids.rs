//! Typed names of what is mapped: an [`Element`] of Jᵀ or B J⁻¹, a structured [`Factor`],
//! and [`ElementId`], either of them, the key of one fuzzy map in a setup. Their strings
//! (`"11"`, `"kt21"`) are made by one function each, [`ElementId::name`], and used only at the
//! edges: `.fis` file names, JSON keys, printed labels.

use core::fmt;

use fuzzymap_arm::{Mat2, StructuredFactors};

/// An element of a 2×2 matrix (Jᵀ or B J⁻¹), row and column from 1 as in the paper.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Element {
    /// Row, 1 or 2.
    pub row: u8,
    /// Column, 1 or 2.
    pub col: u8,
}

impl Element {
    /// The four elements, row-major: 11, 12, 21, 22.
    pub const ALL: [Element; 4] = [
        Element { row: 1, col: 1 },
        Element { row: 1, col: 2 },
        Element { row: 2, col: 1 },
        Element { row: 2, col: 2 },
    ];

    /// Row-major index 0–3 (into [`Element::ALL`] and the paper's error rows).
    pub fn index(self) -> usize {
        usize::from(2 * (self.row.clamp(1, 2) - 1) + (self.col.clamp(1, 2) - 1))
    }

    /// Its name in map directories, JSON keys and tables: `"11"` … `"22"` (the one place
    /// this string is made).
    pub fn name(self) -> &'static str {
        ["11", "12", "21", "22"][self.index()]
    }

    /// The element named `"11"` … `"22"`.
    pub fn from_name(name: &str) -> Option<Element> {
        Element::ALL.into_iter().find(|e| e.name() == name)
    }

    /// This element of `m`.
    pub fn of(self, m: &Mat2<f64>) -> f64 {
        let i = self.index();
        m.at(i / 2, i % 2)
    }
}

impl fmt::Display for Element {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.pad(self.name())
    }
}

/// A structured factor map: the elements of Kᵀ(r) and B K⁻¹(r) that are not constant.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Factor {
    /// Kᵀ 21.
    Kt21,
    /// Kᵀ 22.
    Kt22,
    /// B K⁻¹ 11.
    Bk11,
    /// B K⁻¹ 12.
    Bk12,
    /// B K⁻¹ 21.
    Bk21,
    /// B K⁻¹ 22.
    Bk22,
}

impl Factor {
    /// The six factors, in the order of `fuzzymap_control::StructuredMaps` and of
    /// [`StructuredFactors`]: kt21, kt22, bk11, bk12, bk21, bk22.
    pub const ALL: [Factor; 6] = [
        Factor::Kt21,
        Factor::Kt22,
        Factor::Bk11,
        Factor::Bk12,
        Factor::Bk21,
        Factor::Bk22,
    ];

    /// Its name in map directories: `kt21`, …
    pub fn name(self) -> &'static str {
        match self {
            Factor::Kt21 => "kt21",
            Factor::Kt22 => "kt22",
            Factor::Bk11 => "bk11",
            Factor::Bk12 => "bk12",
            Factor::Bk21 => "bk21",
            Factor::Bk22 => "bk22",
        }
    }

    /// The factor named `kt21`, …
    pub fn from_name(name: &str) -> Option<Factor> {
        Factor::ALL.into_iter().find(|f| f.name() == name)
    }

    /// This factor's value in `f`.
    pub fn of(self, f: &StructuredFactors<f64>) -> f64 {
        match self {
            Factor::Kt21 => f.kt21,
            Factor::Kt22 => f.kt22,
            Factor::Bk11 => f.bk.at(0, 0),
            Factor::Bk12 => f.bk.at(0, 1),
            Factor::Bk21 => f.bk.at(1, 0),
            Factor::Bk22 => f.bk.at(1, 1),
        }
    }
}

impl fmt::Display for Factor {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.pad(self.name())
    }
}

/// The key of one fuzzy map in a setup: an element of Jᵀ or B J⁻¹ (setups of kind
/// [`crate::SetupKind::Jt`], [`crate::SetupKind::BJinv`]) or a structured factor.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum ElementId {
    /// An element of the full matrix.
    Matrix(Element),
    /// A radius-only factor.
    Factor(Factor),
}

impl ElementId {
    /// The four matrix elements, row-major.
    pub const MATRIX: [ElementId; 4] = [
        ElementId::Matrix(Element::ALL[0]),
        ElementId::Matrix(Element::ALL[1]),
        ElementId::Matrix(Element::ALL[2]),
        ElementId::Matrix(Element::ALL[3]),
    ];

    /// The six factors, in [`Factor::ALL`] order.
    pub const FACTORS: [ElementId; 6] = [
        ElementId::Factor(Factor::ALL[0]),
        ElementId::Factor(Factor::ALL[1]),
        ElementId::Factor(Factor::ALL[2]),
        ElementId::Factor(Factor::ALL[3]),
        ElementId::Factor(Factor::ALL[4]),
        ElementId::Factor(Factor::ALL[5]),
    ];

    /// Its name: the `.fis` file stem, JSON key and table label (`11`, `kt21`).
    pub fn name(self) -> &'static str {
        match self {
            ElementId::Matrix(e) => e.name(),
            ElementId::Factor(f) => f.name(),
        }
    }

    /// The matrix element, if it is one.
    pub fn element(self) -> Option<Element> {
        match self {
            ElementId::Matrix(e) => Some(e),
            ElementId::Factor(_) => None,
        }
    }
}

impl fmt::Display for ElementId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.pad(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_index_the_matrix() {
        for (k, e) in Element::ALL.into_iter().enumerate() {
            assert_eq!(e.index(), k);
            assert_eq!(Element::from_name(e.name()), Some(e));
        }
        for f in Factor::ALL {
            assert_eq!(Factor::from_name(f.name()), Some(f));
        }
        assert_eq!(Element::from_name("13"), None);
        let m = Mat2::new(1.0, 2.0, 3.0, 4.0);
        let v: Vec<f64> = Element::ALL.iter().map(|e| e.of(&m)).collect();
        assert_eq!(v, [1.0, 2.0, 3.0, 4.0]);
        assert_eq!(ElementId::FACTORS[0].name(), "kt21");
        assert_eq!(ElementId::MATRIX[2].to_string(), "21");
    }
}
