//! H-polytopes (systems of linear inequalities), cdd `.ine`/`.ext` I/O, canonical form,
//! redundancy removal by exact LP, and projection (Fourier-Motzkin, tuple elimination,
//! contour tracking).

pub mod hrep;
pub mod projection;

pub use hrep::{HPolytope, Inequality};
