//! Fixed-width signed integers on the stack, for exact signs of small polynomials in
//! integers too large for `i128` (3 x 3 determinants of vectors with up to
//! [`Wide::DET3_BITS`]-bit coordinates), without the heap allocation of a `BigInt` per
//! operation.
//!
//! A [`Wide`] is a sign and a magnitude of at most [`LIMBS`] 64-bit limbs. Products and
//! sums are exact: an operation whose result would need more limbs panics instead of
//! wrapping, and [`Wide::DET3_BITS`] states the coordinate size for which a determinant
//! (two products and a difference per cross-product coordinate, three products and two
//! sums for the dot product) stays within them.

use num_bigint::{BigInt, Sign};
use std::cmp::Ordering;

/// Limbs of a [`Wide`]: 640 bits.
pub const LIMBS: usize = 10;

/// An exact signed integer below `2^(64 * LIMBS)` in absolute value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Wide {
    negative: bool,
    /// Limbs in use (the highest is non-zero); 0 for zero.
    len: usize,
    limbs: [u64; LIMBS],
}

impl Wide {
    /// The largest coordinate bit length for which `det(a, b, c) = a . (b x c)` stays within
    /// [`LIMBS`] limbs at every step: with coordinates below `2^B`, a cross-product
    /// coordinate is below `2^(2B + 1)`, each of its products with a coordinate has at most
    /// `ceil(B / 64) + ceil((2B + 1) / 64)` limbs (10 for `B = 192`), and the determinant is
    /// below `3 * 2^(3B + 1) < 2^(3B + 3)`, 579 bits.
    pub const DET3_BITS: u64 = 192;

    /// Zero.
    pub const ZERO: Wide = Wide {
        negative: false,
        len: 0,
        limbs: [0; LIMBS],
    };

    /// `x`, or `None` when it needs more than [`LIMBS`] limbs.
    pub fn from_bigint(x: &BigInt) -> Option<Wide> {
        let (sign, digits) = x.to_u64_digits();
        if digits.len() > LIMBS {
            return None;
        }
        let mut limbs = [0; LIMBS];
        limbs[..digits.len()].copy_from_slice(&digits);
        Some(Wide {
            negative: sign == Sign::Minus,
            len: digits.len(),
            limbs,
        })
    }

    /// The same value as a `BigInt`.
    pub fn to_bigint(&self) -> BigInt {
        let sign = match (self.len, self.negative) {
            (0, _) => Sign::NoSign,
            (_, true) => Sign::Minus,
            (_, false) => Sign::Plus,
        };
        BigInt::from_slice(
            sign,
            &self.limbs[..self.len]
                .iter()
                .flat_map(|&l| [l as u32, (l >> 32) as u32])
                .collect::<Vec<u32>>(),
        )
    }

    /// -1, 0 or 1.
    pub fn signum(&self) -> i8 {
        match (self.len, self.negative) {
            (0, _) => 0,
            (_, true) => -1,
            (_, false) => 1,
        }
    }

    /// `self * other`. Panics if the product needs more than [`LIMBS`] limbs.
    pub fn mul(&self, other: &Wide) -> Wide {
        if self.len == 0 || other.len == 0 {
            return Wide::ZERO;
        }
        assert!(self.len + other.len <= LIMBS, "Wide product overflows");
        let mut limbs = [0u64; LIMBS];
        for i in 0..self.len {
            let mut carry = 0u128;
            for j in 0..other.len {
                let t = u128::from(limbs[i + j])
                    + u128::from(self.limbs[i]) * u128::from(other.limbs[j])
                    + carry;
                limbs[i + j] = t as u64;
                carry = t >> 64;
            }
            limbs[i + other.len] = carry as u64;
        }
        Wide::normalised(self.negative != other.negative, limbs, self.len + other.len)
    }

    /// `self + other`. Panics if the sum needs more than [`LIMBS`] limbs.
    pub fn add(&self, other: &Wide) -> Wide {
        let n = self.len.max(other.len);
        if self.negative == other.negative {
            let mut limbs = [0u64; LIMBS];
            let mut carry = false;
            for (k, out) in limbs.iter_mut().enumerate().take(n) {
                let (s, c1) = self.limbs[k].overflowing_add(other.limbs[k]);
                let (s, c2) = s.overflowing_add(u64::from(carry));
                *out = s;
                carry = c1 || c2;
            }
            if carry {
                assert!(n < LIMBS, "Wide sum overflows");
                limbs[n] = 1;
                return Wide {
                    negative: self.negative,
                    len: n + 1,
                    limbs,
                };
            }
            return Wide::normalised(self.negative, limbs, n);
        }
        let (larger, smaller) = match self.limbs[..n]
            .iter()
            .rev()
            .cmp(other.limbs[..n].iter().rev())
        {
            Ordering::Equal => return Wide::ZERO,
            Ordering::Greater => (self, other),
            Ordering::Less => (other, self),
        };
        let mut limbs = [0u64; LIMBS];
        let mut borrow = false;
        for (k, out) in limbs.iter_mut().enumerate().take(n) {
            let (d, b1) = larger.limbs[k].overflowing_sub(smaller.limbs[k]);
            let (d, b2) = d.overflowing_sub(u64::from(borrow));
            *out = d;
            borrow = b1 || b2;
        }
        Wide::normalised(larger.negative, limbs, n)
    }

    /// `self - other`. Panics if the difference needs more than [`LIMBS`] limbs.
    pub fn sub(&self, other: &Wide) -> Wide {
        self.add(&other.neg())
    }

    /// `-self`.
    pub fn neg(&self) -> Wide {
        Wide {
            negative: self.len != 0 && !self.negative,
            ..*self
        }
    }

    /// The value of `limbs`, of which those from `bound` on are zero.
    fn normalised(negative: bool, limbs: [u64; LIMBS], bound: usize) -> Wide {
        let len = limbs[..bound]
            .iter()
            .rposition(|&l| l != 0)
            .map_or(0, |top| top + 1);
        Wide {
            negative: negative && len != 0,
            len,
            limbs,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_traits::{One, Signed};
    use proptest::prelude::*;

    fn big(limbs: Vec<u64>, negative: bool) -> BigInt {
        let magnitude = limbs
            .iter()
            .rev()
            .fold(BigInt::from(0), |acc, &l| (acc << 64) + BigInt::from(l));
        if negative {
            -magnitude
        } else {
            magnitude
        }
    }

    fn operand() -> impl Strategy<Value = BigInt> {
        // Limb values near 0 and near 2^64 exercise carries and borrows.
        let limb = prop_oneof![any::<u64>(), 0u64..3, (u64::MAX - 2)..=u64::MAX];
        (prop::collection::vec(limb, 0..=5), any::<bool>()).prop_map(|(l, n)| big(l, n))
    }

    proptest! {
        #[test]
        fn operations_agree_with_bigint(a in operand(), b in operand()) {
            let (x, y) = (Wide::from_bigint(&a).unwrap(), Wide::from_bigint(&b).unwrap());
            prop_assert_eq!(x.to_bigint(), a.clone());
            prop_assert_eq!(x.mul(&y).to_bigint(), &a * &b);
            prop_assert_eq!(x.add(&y).to_bigint(), &a + &b);
            prop_assert_eq!(x.sub(&y).to_bigint(), &a - &b);
            prop_assert_eq!(x.sub(&x), Wide::ZERO);
            let sign = if a.is_positive() { 1 } else if a.is_negative() { -1 } else { 0 };
            prop_assert_eq!(x.signum(), sign);
        }
    }

    #[test]
    fn a_determinant_of_largest_coordinates_fits() {
        // Coordinates of +-(2^192 - 1), the worst case of DET3_BITS, in the pattern that
        // makes every product and sum as large as it can be.
        let top = (BigInt::one() << Wide::DET3_BITS) - 1;
        let w = Wide::from_bigint(&top).unwrap();
        let cross = w.mul(&w).sub(&w.neg().mul(&w));
        let det = w.mul(&cross).add(&w.mul(&cross)).add(&w.mul(&cross));
        assert_eq!(det.to_bigint(), BigInt::from(6) * &top * &top * &top);
    }

    #[test]
    fn values_beyond_the_limbs_are_refused() {
        assert!(Wide::from_bigint(&(BigInt::one() << (64 * LIMBS))).is_none());
        assert!(Wide::from_bigint(&((BigInt::one() << (64 * LIMBS)) - 1)).is_some());
    }
}
