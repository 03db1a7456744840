//! Linear algebra over Q: 3-vectors, dense matrices, fraction-free elimination,
//! rank, null space, solve, determinant.

pub mod integer;
pub mod matrix;
pub mod vec3;

pub use matrix::{Matrix, MatrixError};
pub use vec3::Vec3;

use crate::num::Q;
use num_bigint::BigInt;
use num_traits::{One, Zero};

/// The dot product of two equally long vectors.
///
/// Accumulates one unreduced fraction (the products share denominators in the common
/// cases: integer rows, or points over one determinant) and reduces once at the end.
pub fn dot(a: &[Q], b: &[Q]) -> Q {
    debug_assert_eq!(a.len(), b.len());
    let mut num = BigInt::zero();
    let mut den = BigInt::one();
    for (x, y) in a.iter().zip(b) {
        if x.is_zero() || y.is_zero() {
            continue;
        }
        let pn = x.numer() * y.numer();
        let pd = x.denom() * y.denom();
        if pd == den {
            num += pn;
        } else if pd.is_one() {
            num += pn * &den;
        } else {
            let g = crate::num::gcd(&den, &pd);
            num = num * (&pd / &g) + pn * (&den / &g);
            den = den / &g * pd;
        }
    }
    Q::from_bigints(num, den).unwrap_or_else(Q::zero)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dot_with_mixed_denominators() {
        let q = |n, d| Q::new(n, d).unwrap();
        // 1/2 * 2/3 + 3 * 1/4 - 1/6 * 1 = 1/3 + 3/4 - 1/6 = 11/12.
        let a = [q(1, 2), q(3, 1), q(-1, 6), q(0, 1)];
        let b = [q(2, 3), q(1, 4), q(1, 1), q(5, 7)];
        assert_eq!(dot(&a, &b), q(11, 12));
        assert_eq!(dot(&[], &[]), Q::zero());
        assert_eq!(dot(&[q(1, 3)], &[q(3, 1)]), Q::one());
    }
}
