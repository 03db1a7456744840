//! H-polytopes (systems of linear inequalities), cdd `.ine`/`.ext` I/O, canonical form,
//! redundancy removal by exact LP, and projection (Fourier-Motzkin, tuple elimination,
//! contour tracking).

pub mod canonical;
pub mod cdd;
pub mod gauss;
pub mod hrep;
pub mod projection;
pub mod raycast;
pub mod redundancy;
pub mod vrep;

pub use canonical::canonical_form;
pub use hrep::{HPolytope, Inequality};
pub use vrep::VPolytope;
