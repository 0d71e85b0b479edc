//! Errors of the chain model and of the URDF reader.

use fuzzymap_real::Num;

#[cfg(feature = "std")]
use std::string::String;

/// What can go wrong building or using a chain.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ChainError {
    /// A chain-wide parameter is out of range.
    #[error("chain parameter `{key}` = {}: expected {expected}", Num(*.value))]
    InvalidParameter {
        /// The parameter's name.
        key: &'static str,
        /// The value given.
        value: f64,
        /// What was expected.
        expected: &'static str,
    },
    /// A parameter of one link (joint, body or drive) is out of range.
    #[error("joint {} parameter `{key}` = {}: expected {expected}", .index + 1, Num(*.value))]
    InvalidLink {
        /// The joint's 0-based index.
        index: usize,
        /// The parameter's name.
        key: &'static str,
        /// The value given.
        value: f64,
        /// What was expected.
        expected: &'static str,
    },
    /// A chain needs at least one moving joint.
    #[error("a chain needs at least one moving joint: expected N ≥ 1")]
    NoJoints,
    /// The inertia matrix is not positive definite (a massless moving body, or bad data).
    #[error(
        "inertia matrix not positive definite at joint {}: Cholesky pivot {} kg·m²",
        .index + 1, Num(*.pivot)
    )]
    NotPositiveDefinite {
        /// The 0-based row where the factorisation failed.
        index: usize,
        /// The pivot found (≤ 0 or NaN).
        pivot: f64,
    },
    /// The URDF is not well-formed XML, or cannot be read.
    #[cfg(feature = "std")]
    #[error("{file}: {message}")]
    Xml {
        /// The file (or `<string>`).
        file: String,
        /// The reader's message, with line and column.
        message: String,
    },
    /// An element or attribute of the URDF is missing or malformed.
    #[cfg(feature = "std")]
    #[error("{file}:{line}: <{element}> `{key}` = {value:?}: expected {expected}")]
    Malformed {
        /// The file.
        file: String,
        /// 1-based line of the element.
        line: u32,
        /// The element's tag.
        element: &'static str,
        /// The attribute or child.
        key: &'static str,
        /// The text found (empty when missing).
        value: String,
        /// What was expected.
        expected: &'static str,
    },
    /// A joint type the chain cannot model moves on the base → tool path.
    #[cfg(feature = "std")]
    #[error(
        "{file}:{line}: joint `{joint}` has type `{kind}`: expected revolute, continuous, \
         prismatic or fixed (or lock it)"
    )]
    UnsupportedJoint {
        /// The file.
        file: String,
        /// 1-based line.
        line: u32,
        /// The joint's name.
        joint: String,
        /// Its URDF type.
        kind: String,
    },
    /// A moving joint mimics another: not modelled (lock it).
    #[cfg(feature = "std")]
    #[error(
        "{file}:{line}: joint `{joint}` mimics `{of}`: mimic joints are not supported (lock it)"
    )]
    Mimic {
        /// The file.
        file: String,
        /// 1-based line.
        line: u32,
        /// The joint's name.
        joint: String,
        /// The joint it mimics.
        of: String,
    },
    /// A moving joint lies off the base → tool path: the tree is not a serial chain.
    #[cfg(feature = "std")]
    #[error(
        "{file}:{line}: joint `{joint}` moves but is not on the path from `{base}` to the tool \
         `{tool}`: expected a serial chain (lock the joint, or choose another tool link)"
    )]
    NotSerial {
        /// The file.
        file: String,
        /// 1-based line.
        line: u32,
        /// The off-path joint.
        joint: String,
        /// The root link.
        base: String,
        /// The tool link.
        tool: String,
    },
    /// A name (link, joint) that the URDF does not define, or defines twice.
    #[cfg(feature = "std")]
    #[error("{file}: {what} `{name}`: expected {expected}")]
    Name {
        /// The file.
        file: String,
        /// "tool link", "locked joint", "link", ...
        what: &'static str,
        /// The name.
        name: String,
        /// What was expected.
        expected: String,
    },
    /// A moving joint's body has no `<inertial>` at all (neither its link nor the links
    /// fixed to it).
    #[cfg(feature = "std")]
    #[error(
        "{file}: joint `{joint}` moves link `{link}`, which (with the links fixed to it) has no \
         <inertial>: expected a mass and an inertia"
    )]
    MissingInertial {
        /// The file.
        file: String,
        /// The joint.
        joint: String,
        /// Its child link.
        link: String,
    },
    /// The URDF's chain has another number of moving joints than the model's N.
    #[cfg(feature = "std")]
    #[error("{file}: the chain to `{tool}` has {found} moving joints ({joints}): expected N = {expected}")]
    JointCount {
        /// The file.
        file: String,
        /// The tool link.
        tool: String,
        /// Joints found.
        found: usize,
        /// Their names, comma-separated.
        joints: String,
        /// The model's N.
        expected: usize,
    },
}

/// Result alias of the chain crate.
pub type Result<T> = core::result::Result<T, ChainError>;
