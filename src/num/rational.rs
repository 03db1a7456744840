//! `Q`, the exact rational number every decision of the tool is made in.

use super::Sign;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};
use std::fmt;
use std::iter::Sum;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// An exact rational number, always in lowest terms with a positive denominator.
#[derive(Clone, PartialEq, Eq, PartialOrd, Ord, Hash, Default)]
pub struct Q(BigRational);

impl Q {
    pub fn zero() -> Q {
        Q(BigRational::zero())
    }

    pub fn one() -> Q {
        Q(BigRational::one())
    }

    /// The integer `n`.
    pub fn from_int(n: i64) -> Q {
        Q(BigRational::from_integer(BigInt::from(n)))
    }

    /// The integer `n`.
    pub fn from_bigint(n: BigInt) -> Q {
        Q(BigRational::from_integer(n))
    }

    /// `numer / denom`, reduced. Returns `None` when `denom` is zero.
    pub fn new(numer: i64, denom: i64) -> Option<Q> {
        Q::from_bigints(BigInt::from(numer), BigInt::from(denom))
    }

    /// `numer / denom`, reduced. Returns `None` when `denom` is zero.
    pub fn from_bigints(numer: BigInt, denom: BigInt) -> Option<Q> {
        if denom.is_zero() {
            None
        } else {
            Some(Q(BigRational::new(numer, denom)))
        }
    }

    /// The exact value of a finite `f64` (every finite double is a dyadic rational).
    /// Used for binary STL input and to read float tools' claims; `None` for NaN or infinity.
    pub fn from_f64_exact(x: f64) -> Option<Q> {
        BigRational::from_float(x).map(Q)
    }

    /// The nearest `f64`: only for the float hint path and for approximate display.
    pub fn to_f64(&self) -> f64 {
        self.0.to_f64().unwrap_or(f64::NAN)
    }

    pub fn numer(&self) -> &BigInt {
        self.0.numer()
    }

    pub fn denom(&self) -> &BigInt {
        self.0.denom()
    }

    pub fn sign(&self) -> Sign {
        if self.0.is_zero() {
            Sign::Zero
        } else if self.0.is_positive() {
            Sign::Positive
        } else {
            Sign::Negative
        }
    }

    pub fn is_zero(&self) -> bool {
        self.0.is_zero()
    }

    pub fn is_positive(&self) -> bool {
        self.0.is_positive()
    }

    pub fn is_negative(&self) -> bool {
        self.0.is_negative()
    }

    pub fn is_integer(&self) -> bool {
        self.0.is_integer()
    }

    pub fn abs(&self) -> Q {
        Q(self.0.abs())
    }

    /// `1 / self`, or `None` for zero.
    pub fn recip(&self) -> Option<Q> {
        if self.is_zero() {
            None
        } else {
            Some(Q(self.0.recip()))
        }
    }

    /// The largest integer not above `self`.
    pub fn floor(&self) -> BigInt {
        self.0.floor().to_integer()
    }

    /// `self` raised to a non-negative integer power.
    pub fn pow(&self, exponent: u32) -> Q {
        Q(num_traits::Pow::pow(&self.0, exponent))
    }

    /// The underlying `BigRational`.
    pub fn as_big_rational(&self) -> &BigRational {
        &self.0
    }

    pub fn from_big_rational(r: BigRational) -> Q {
        Q(r)
    }
}

impl fmt::Display for Q {
    /// `p` for integers, `p/q` otherwise: the form cdd files and proofs use.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.0.is_integer() {
            write!(f, "{}", self.0.numer())
        } else {
            write!(f, "{}/{}", self.0.numer(), self.0.denom())
        }
    }
}

impl fmt::Debug for Q {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

impl From<i64> for Q {
    fn from(n: i64) -> Q {
        Q::from_int(n)
    }
}

impl From<i32> for Q {
    fn from(n: i32) -> Q {
        Q::from_int(i64::from(n))
    }
}

impl From<BigInt> for Q {
    fn from(n: BigInt) -> Q {
        Q::from_bigint(n)
    }
}

macro_rules! binary_op {
    ($trait:ident, $method:ident, $assign_trait:ident, $assign_method:ident) => {
        impl $trait<Q> for Q {
            type Output = Q;
            fn $method(self, rhs: Q) -> Q {
                Q(self.0.$method(rhs.0))
            }
        }
        impl<'a> $trait<&'a Q> for Q {
            type Output = Q;
            fn $method(self, rhs: &'a Q) -> Q {
                Q(self.0.$method(&rhs.0))
            }
        }
        impl<'a> $trait<Q> for &'a Q {
            type Output = Q;
            fn $method(self, rhs: Q) -> Q {
                Q((&self.0).$method(rhs.0))
            }
        }
        impl<'a, 'b> $trait<&'b Q> for &'a Q {
            type Output = Q;
            fn $method(self, rhs: &'b Q) -> Q {
                Q((&self.0).$method(&rhs.0))
            }
        }
        impl $assign_trait<Q> for Q {
            fn $assign_method(&mut self, rhs: Q) {
                self.0.$assign_method(rhs.0);
            }
        }
        impl<'a> $assign_trait<&'a Q> for Q {
            fn $assign_method(&mut self, rhs: &'a Q) {
                self.0.$assign_method(&rhs.0);
            }
        }
    };
}

binary_op!(Add, add, AddAssign, add_assign);
binary_op!(Sub, sub, SubAssign, sub_assign);
binary_op!(Mul, mul, MulAssign, mul_assign);
// Division by zero panics like integer division; callers divide only by values they checked.
binary_op!(Div, div, DivAssign, div_assign);

impl Neg for Q {
    type Output = Q;
    fn neg(self) -> Q {
        Q(-self.0)
    }
}

impl Neg for &Q {
    type Output = Q;
    fn neg(self) -> Q {
        Q(-&self.0)
    }
}

impl Sum for Q {
    fn sum<I: Iterator<Item = Q>>(iter: I) -> Q {
        iter.fold(Q::zero(), |acc, x| acc + x)
    }
}

impl<'a> Sum<&'a Q> for Q {
    fn sum<I: Iterator<Item = &'a Q>>(iter: I) -> Q {
        iter.fold(Q::zero(), |acc, x| acc + x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> Q {
        Q::new(n, d).unwrap()
    }

    #[test]
    fn arithmetic_is_exact_and_reduced() {
        assert_eq!(q(1, 3) + q(1, 6), q(1, 2));
        assert_eq!(q(2, 4).to_string(), "1/2");
        assert_eq!(q(-6, 3).to_string(), "-2");
        assert_eq!(q(3, -4).to_string(), "-3/4");
        assert_eq!(&q(1, 2) * &q(2, 3), q(1, 3));
        assert_eq!(q(1, 2).recip(), Some(q(2, 1)));
        assert_eq!(Q::zero().recip(), None);
        assert_eq!(Q::new(1, 0), None);
    }

    #[test]
    fn f64_conversion_is_exact() {
        assert_eq!(Q::from_f64_exact(0.5), Some(q(1, 2)));
        // 0.1 as a double is not 1/10.
        assert_ne!(Q::from_f64_exact(0.1), Some(q(1, 10)));
        assert_eq!(Q::from_f64_exact(f64::NAN), None);
    }

    #[test]
    fn floor_rounds_towards_minus_infinity() {
        assert_eq!(q(-1, 2).floor(), BigInt::from(-1));
        assert_eq!(q(7, 2).floor(), BigInt::from(3));
    }
}
