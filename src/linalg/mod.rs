//! Linear algebra over Q: 3-vectors, dense matrices, fraction-free elimination,
//! rank, null space, solve, determinant.

pub mod integer;
pub mod matrix;
pub mod vec3;

pub use matrix::{Matrix, MatrixError};
pub use vec3::Vec3;

use crate::num::Q;

/// The dot product of two equally long vectors.
pub fn dot(a: &[Q], b: &[Q]) -> Q {
    debug_assert_eq!(a.len(), b.len());
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}
