//! Grasp geometry: meshes, faces and their parametrisations, friction pyramids, wrenches,
//! force-closure verdicts with certificates, P3, and the concurrent-grasp polytopes.

pub mod concurrent;
pub mod coulomb;
pub mod faces;
pub mod friction;
pub mod mesh;
pub mod object;
pub mod p3;
pub mod tilt;
pub mod verdict;
pub mod wrench;

pub use object::{EdgeConstraint, Face, Object};

/// The pyramid side counts m accepted from users (command line, contact, claims and plan
/// files): at least a triangle, at most 64, since P3 alone checks m^4 edge choices.
pub const PYRAMID_SIDES: std::ops::RangeInclusive<usize> = 3..=64;

/// Checks a `--cone` argument against [`PYRAMID_SIDES`].
pub fn check_sides(m: usize) -> Result<(), String> {
    if PYRAMID_SIDES.contains(&m) {
        Ok(())
    } else {
        Err(format!(
            "--cone {m}: a pyramid has {} to {} sides (P3 checks m^4 edge choices)",
            PYRAMID_SIDES.start(),
            PYRAMID_SIDES.end()
        ))
    }
}
