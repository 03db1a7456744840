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

/// The most digits a friction coefficient's numerator or denominator may have. Every
/// physical coefficient fits, and so does the exact value of every double between 1e-9 and
/// 1e9 (a numerator of at most 34 digits over a power of two of at most 25); beyond, the
/// pyramids' exact edges grow without bound in size (`--mu 1e10000` never ended).
pub const MU_DIGITS: usize = 40;

/// Checks that `mu` (already known positive) is written in at most [`MU_DIGITS`] digits
/// above and below its fraction bar.
pub fn check_mu_digits(mu: &crate::num::Q) -> Result<(), String> {
    if mu.digits() <= MU_DIGITS {
        return Ok(());
    }
    let digits = |n: &num_bigint::BigInt| n.magnitude().to_string().len();
    let (above, below) = (digits(mu.numer()), digits(mu.denom()));
    Err(format!(
        "mu = {} has {above} digits above its fraction bar and {below} below: at most \
         {MU_DIGITS} each are accepted (every physical friction coefficient fits, and every \
         double between 1e-9 and 1e9 read exactly)",
        mu.to_short()
    ))
}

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
