//! Grasp geometry: meshes, faces and their parametrisations, friction pyramids, wrenches,
//! force-closure verdicts with certificates, P3, and the concurrent-grasp polytopes.

pub mod float_fc;
pub mod object;
pub mod p3;
pub mod verdict;
pub mod wrench;

pub use object::{EdgeConstraint, Face, Object};
