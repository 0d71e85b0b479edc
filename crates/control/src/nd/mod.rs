//! The n-joint laws over `fuzzymap_manipulator::Manipulator`.

mod fmt;

pub use fmt::{NdFmtMaps, NdGravity, NdInput, NdMappedTerms, NdRotation, NdSlot, PdFmtNd};
