//! Grasp geometry: meshes, faces and their parametrisations, friction pyramids, wrenches,
//! force-closure verdicts with certificates, P3, and the concurrent-grasp polytopes.

pub mod concurrent;
pub mod coulomb;
pub mod faces;
pub mod float_fc;
pub mod friction;
pub mod mesh;
pub mod object;
pub mod p3;
pub mod tilt;
pub mod verdict;
pub mod wrench;

pub use object::{EdgeConstraint, Face, Object};
