//! Grasp geometry: meshes, faces and their parametrisations, friction pyramids, wrenches,
//! force-closure verdicts with certificates, P3, and the concurrent-grasp polytopes.

pub mod concurrent;
pub mod faces;
pub mod friction;
pub mod mesh;
pub mod object;

pub use object::{EdgeConstraint, Face, Object};
