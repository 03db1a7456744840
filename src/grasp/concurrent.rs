//! The concurrent-grasp polytopes P_s of the paper's section 3.1 (SPEC section 4).
//!
//! Variables, in order: `a1 b1 a2 b2 a3 b3 a4 b4 x0 y0 z0` (R^11). For each finger i, in
//! order: the `m` pyramid rows `s_i (x0 - x_i(a_i, b_i)) . n_ij >= 0`, then the face's
//! edge rows `ca a_i + cb b_i <= rhs`. All rows are stored as `coeffs . x <= rhs`.

use super::friction::Pyramid;
use super::object::Object;
use crate::num::{Sign, Q};
use crate::polytope::{HPolytope, Inequality};
use std::fmt;

/// The dimension of the concurrent-grasp space.
pub const DIM: usize = 11;

/// Why a concurrent-grasp polytope cannot be built.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ConcurrentError {
    /// A face index not below the object's face count.
    FaceOutOfRange { face: usize, faces: usize },
    /// The same face given twice.
    RepeatedFace { face: usize },
    /// A sign that is zero.
    ZeroSign { finger: usize },
    /// Not exactly four pyramids.
    PyramidCount(usize),
    /// A sign pattern that is not four `+`/`-` characters.
    BadSignPattern(String),
}

impl fmt::Display for ConcurrentError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ConcurrentError::FaceOutOfRange { face, faces } => write!(
                f,
                "face index {face} out of range (the object has {faces} faces, 0..{})",
                faces.saturating_sub(1)
            ),
            ConcurrentError::RepeatedFace { face } => {
                write!(f, "face {face} is given twice; the four faces must differ")
            }
            ConcurrentError::ZeroSign { finger } => {
                write!(f, "the sign of finger {finger} must be + or -, not 0")
            }
            ConcurrentError::PyramidCount(n) => write!(f, "expected 4 pyramids, got {n}"),
            ConcurrentError::BadSignPattern(s) => write!(
                f,
                "bad sign pattern '{s}': expected four characters, each + or - (e.g. ++-+)"
            ),
        }
    }
}

impl std::error::Error for ConcurrentError {}

/// Parses a sign pattern such as `++-+`.
pub fn parse_signs(text: &str) -> Result<[Sign; 4], ConcurrentError> {
    let bad = || ConcurrentError::BadSignPattern(text.to_string());
    let signs: Vec<Sign> = text
        .trim()
        .chars()
        .map(|c| match c {
            '+' => Ok(Sign::Positive),
            '-' => Ok(Sign::Negative),
            _ => Err(bad()),
        })
        .collect::<Result<_, _>>()?;
    signs.try_into().map_err(|_| bad())
}

/// The pattern written as four `+`/`-` characters.
pub fn format_signs(signs: &[Sign; 4]) -> String {
    signs
        .iter()
        .map(|s| if *s == Sign::Negative { '-' } else { '+' })
        .collect()
}

/// The 16 sign patterns, `++++` first, in binary order with `-` as 1 (finger 1 most
/// significant).
pub fn all_sign_patterns() -> Vec<[Sign; 4]> {
    (0..16)
        .map(|bits: u32| {
            let s = |k: u32| {
                if bits & (8 >> k) != 0 {
                    Sign::Negative
                } else {
                    Sign::Positive
                }
            };
            [s(0), s(1), s(2), s(3)]
        })
        .collect()
}

/// Checks four distinct, existing face indices.
pub fn check_faces(object: &Object, faces: &[usize; 4]) -> Result<(), ConcurrentError> {
    for (i, &face) in faces.iter().enumerate() {
        if face >= object.faces.len() {
            return Err(ConcurrentError::FaceOutOfRange {
                face,
                faces: object.faces.len(),
            });
        }
        if faces[..i].contains(&face) {
            return Err(ConcurrentError::RepeatedFace { face });
        }
    }
    Ok(())
}

/// P_s in R^11 for the faces `faces` with sign pattern `signs` and one pyramid per finger
/// (the pyramid of finger i belongs to face `faces[i]`): `4m + sum n_i` rows.
pub fn concurrent_grasp_polytope(
    object: &Object,
    faces: &[usize; 4],
    signs: &[Sign; 4],
    pyramids: &[Pyramid],
) -> Result<HPolytope, ConcurrentError> {
    check_faces(object, faces)?;
    if pyramids.len() != 4 {
        return Err(ConcurrentError::PyramidCount(pyramids.len()));
    }
    if let Some(finger) = signs.iter().position(|s| *s == Sign::Zero) {
        return Err(ConcurrentError::ZeroSign { finger });
    }
    let mut polytope = HPolytope::new(DIM);
    for i in 0..4 {
        let face = &object.faces[faces[i]];
        let s = Q::from_int(i64::from(signs[i].as_i32()));
        let (ai, bi) = (2 * i, 2 * i + 1);
        for n in &pyramids[i].facet_normals {
            // s (x0 - p - a u - b v) . n >= 0  <=>  s(u.n) a + s(v.n) b - s n . x0 <= -s p.n
            let mut coeffs = vec![Q::zero(); DIM];
            coeffs[ai] = &s * face.u.dot(n);
            coeffs[bi] = &s * face.v.dot(n);
            for k in 0..3 {
                coeffs[8 + k] = -(&s * &n.0[k]);
            }
            let rhs = -(&s * face.origin.dot(n));
            polytope.inequalities.push(Inequality { coeffs, rhs });
        }
        for e in &face.edges {
            let mut coeffs = vec![Q::zero(); DIM];
            coeffs[ai] = e.ca.clone();
            coeffs[bi] = e.cb.clone();
            polytope.inequalities.push(Inequality {
                coeffs,
                rhs: e.rhs.clone(),
            });
        }
    }
    Ok(polytope)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sign_patterns_parse_and_format() {
        let s = parse_signs("++-+").unwrap();
        assert_eq!(
            s,
            [
                Sign::Positive,
                Sign::Positive,
                Sign::Negative,
                Sign::Positive
            ]
        );
        assert_eq!(format_signs(&s), "++-+");
        assert!(parse_signs("++-").is_err());
        assert!(parse_signs("++0+").is_err());
        let all = all_sign_patterns();
        assert_eq!(all.len(), 16);
        assert_eq!(format_signs(&all[0]), "++++");
        assert_eq!(format_signs(&all[15]), "----");
        assert_eq!(format_signs(&all[1]), "+++-");
    }
}
