//! URDF errors.
