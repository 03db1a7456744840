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

/// The pyramid side counts `plan` accepts: planning projects P_s, whose 4m pyramid rows
/// make the projection grow steeply in m. On the regular tetrahedron at mu = 1/4 (one
/// quadruple, 2 cores): m = 6 in 2.3 s and 0.14 GB, m = 8 in 3.5 s and 0.37 GB, m = 12 in
/// 33 s and 2.2 GB, m = 16 past 150 s and 8 GB. With m <= 8 the octahedron and a 16-gon
/// prism stayed under 0.4 GB.
pub const PLAN_PYRAMID_SIDES: std::ops::RangeInclusive<usize> = 3..=8;

/// Checks a `--cone` argument of `plan` against [`PLAN_PYRAMID_SIDES`].
pub fn check_plan_sides(m: usize) -> Result<(), String> {
    if PLAN_PYRAMID_SIDES.contains(&m) {
        return Ok(());
    }
    Err(format!(
        "--cone {m}: plan accepts pyramids of {} to {} sides. Planning projects the \
         concurrent-grasp polytope, whose 4m pyramid rows make the projection grow steeply \
         in m: on the regular tetrahedron m = 12 took 33 s and 2.2 GB, m = 16 over 150 s and \
         8 GB, m = 8 3.5 s and 0.4 GB. (fc, oracle and polytope accept up to {}.)",
        PLAN_PYRAMID_SIDES.start(),
        PLAN_PYRAMID_SIDES.end(),
        PYRAMID_SIDES.end()
    ))
}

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
