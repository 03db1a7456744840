//! `Q`, the exact rational number every decision of the tool is made in.

use super::gcd::gcd;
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
            let g = gcd(&numer, &denom);
            let (numer, denom) = if denom.is_negative() {
                (-numer / &g, -denom / &g)
            } else {
                (numer / &g, denom / &g)
            };
            Some(Q(lowest(numer, denom)))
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

    /// The simplest rational in the closed interval `[lo, hi]`: the one with the smallest
    /// denominator, and among those the smallest absolute numerator (found by continued
    /// fractions); `None` if `lo > hi`.
    pub fn simplest_between(lo: &Q, hi: &Q) -> Option<Q> {
        if lo > hi {
            return None;
        }
        if !lo.is_positive() && !hi.is_negative() {
            return Some(Q::zero());
        }
        if hi.is_negative() {
            return Q::simplest_between(&-hi, &-lo).map(|q| -q);
        }
        Some(simplest_positive(lo, hi))
    }

    /// The digits of the longer of its numerator and denominator (`-123/47` has 3): the
    /// size the documented input limits count.
    pub fn digits(&self) -> usize {
        let d = |n: &BigInt| n.magnitude().to_string().len();
        d(self.numer()).max(d(self.denom()))
    }

    /// `self` as a person reads it: exact when short (`1/4`, at most 10 characters), else
    /// in decimal with 6 significant digits (`0.333333`). Output that must be exact (JSON,
    /// proofs) uses the exact value.
    pub fn to_short(&self) -> String {
        let exact = self.to_string();
        if exact.len() <= 10 {
            exact
        } else {
            self.to_decimal(6)
        }
    }

    /// `self` in decimal with `significant` significant digits (at least 1), rounded to
    /// nearest (halves away from zero), trailing zeros after the point dropped: `1/3` with
    /// 4 digits is `0.3333`, `-2/3` is `-0.6667`, `12345` with 2 digits is `12000`; below
    /// 10^-10 or from 10^21 on, scientific (`1e300`, `4.86e-15`). For display and reports;
    /// computed exactly, without floats.
    pub fn to_decimal(&self, significant: usize) -> String {
        let significant = significant.max(1);
        if self.is_zero() {
            return "0".to_string();
        }
        let a = self.abs();
        let ten = BigInt::from(10);
        let pow10 = |e: i64| -> Q {
            let p = Q::from_bigint(num_traits::Pow::pow(&ten, e.unsigned_abs()));
            if e >= 0 {
                p
            } else {
                Q::one() / p
            }
        };
        // 10^e <= a < 10^(e + 1), starting from the digit counts.
        let digits = |n: &BigInt| n.to_string().trim_start_matches('-').len() as i64;
        let mut e = digits(a.numer()) - digits(a.denom());
        while pow10(e) > a {
            e -= 1;
        }
        while pow10(e + 1) <= a {
            e += 1;
        }
        let shift = significant as i64 - 1 - e;
        let half = Q::one() / Q::from_int(2);
        let mut n = (&a * &pow10(shift) + half).floor();
        if n.to_string().len() > significant {
            n /= &ten;
            e += 1;
        }
        let text = n.to_string();
        let point = e + 1; // digits before the decimal point
        let mut out = if !(-10..=20).contains(&e) {
            // Far from 1: scientific, so that 10^300 is not 301 digits for people.
            let mantissa = format!("{}.{}", &text[..1], &text[1..]);
            let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
            format!("{mantissa}e{e}")
        } else if point <= 0 {
            format!("0.{}{}", "0".repeat((-point) as usize), text)
        } else if point as usize >= text.len() {
            format!("{}{}", text, "0".repeat(point as usize - text.len()))
        } else {
            format!("{}.{}", &text[..point as usize], &text[point as usize..])
        };
        if out.contains('.') && !out.contains('e') {
            out = out.trim_end_matches('0').trim_end_matches('.').to_string();
        }
        if self.is_negative() {
            out.insert(0, '-');
        }
        out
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

/// [`Q::simplest_between`] for `0 < lo <= hi`: with `n = floor(lo)`, the integer `n` or
/// `n + 1` if one lies in the interval, else `n + 1 / x` for the simplest `x` in
/// `[1 / (hi - n), 1 / (lo - n)]` (iterated, building the continued fraction).
fn simplest_positive(lo: &Q, hi: &Q) -> Q {
    let mut terms: Vec<BigInt> = Vec::new();
    let (mut lo, mut hi) = (lo.clone(), hi.clone());
    let last = loop {
        let n = lo.floor();
        let whole = Q::from_bigint(n.clone());
        if whole == lo {
            break whole;
        }
        let next = &whole + Q::one();
        if next <= hi {
            break next;
        }
        terms.push(n);
        // lo - n and hi - n lie in (0, 1), so both reciprocals exist.
        let (Some(new_lo), Some(new_hi)) = ((&hi - &whole).recip(), (&lo - &whole).recip()) else {
            break lo;
        };
        lo = new_lo;
        hi = new_hi;
    };
    terms.into_iter().rev().fold(last, |x, n| {
        Q::from_bigint(n) + x.recip().unwrap_or_else(Q::zero)
    })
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

/// `x + y` in lowest terms (Knuth, TAOCP vol. 2, 4.5.1): gcds of denominators only, none
/// at all when one side is an integer.
fn add(x: &BigRational, y: &BigRational) -> BigRational {
    let (a, b) = (x.numer(), x.denom());
    let (c, d) = (y.numer(), y.denom());
    if b.is_one() {
        return BigRational::new_raw(a * d + c, d.clone());
    }
    if d.is_one() {
        return BigRational::new_raw(a + c * b, b.clone());
    }
    let g = gcd(b, d);
    if g.is_one() {
        return lowest(a * d + b * c, b * d);
    }
    let t = a * (d / &g) + c * (b / &g);
    let h = gcd(&t, &g);
    let den = (b / &g) * (d / &h);
    lowest(t / &h, den)
}

/// `x * y` in lowest terms: cross-cancel first, so the product needs no further gcd.
fn mul(x: &BigRational, y: &BigRational) -> BigRational {
    let (a, b) = (x.numer(), x.denom());
    let (c, d) = (y.numer(), y.denom());
    if a.is_zero() || c.is_zero() {
        return BigRational::zero();
    }
    let g1 = if d.is_one() { BigInt::one() } else { gcd(a, d) };
    let g2 = if b.is_one() { BigInt::one() } else { gcd(c, b) };
    let (num, den) = if g1.is_one() && g2.is_one() {
        (a * c, b * d)
    } else {
        ((a / &g1) * (c / &g2), (b / &g2) * (d / &g1))
    };
    BigRational::new_raw(num, den)
}

/// `x / y` in lowest terms. Division by zero panics like integer division; callers divide
/// only by values they checked.
fn div(x: &BigRational, y: &BigRational) -> BigRational {
    assert!(!y.is_zero(), "division by zero");
    let (c, d) = (y.numer(), y.denom());
    let reciprocal = if c.is_negative() {
        BigRational::new_raw(-d, -c)
    } else {
        BigRational::new_raw(d.clone(), c.clone())
    };
    mul(x, &reciprocal)
}

fn sub(x: &BigRational, y: &BigRational) -> BigRational {
    add(x, &-y)
}

/// `num / den` for coprime `num` and positive `den`, with zero as `0/1`.
fn lowest(num: BigInt, den: BigInt) -> BigRational {
    if num.is_zero() {
        BigRational::zero()
    } else {
        BigRational::new_raw(num, den)
    }
}

macro_rules! binary_op {
    ($trait:ident, $method:ident, $assign_trait:ident, $assign_method:ident, $op:ident) => {
        impl $trait<Q> for Q {
            type Output = Q;
            fn $method(self, rhs: Q) -> Q {
                Q($op(&self.0, &rhs.0))
            }
        }
        impl<'a> $trait<&'a Q> for Q {
            type Output = Q;
            fn $method(self, rhs: &'a Q) -> Q {
                Q($op(&self.0, &rhs.0))
            }
        }
        impl<'a> $trait<Q> for &'a Q {
            type Output = Q;
            fn $method(self, rhs: Q) -> Q {
                Q($op(&self.0, &rhs.0))
            }
        }
        impl<'a, 'b> $trait<&'b Q> for &'a Q {
            type Output = Q;
            fn $method(self, rhs: &'b Q) -> Q {
                Q($op(&self.0, &rhs.0))
            }
        }
        impl $assign_trait<Q> for Q {
            fn $assign_method(&mut self, rhs: Q) {
                self.0 = $op(&self.0, &rhs.0);
            }
        }
        impl<'a> $assign_trait<&'a Q> for Q {
            fn $assign_method(&mut self, rhs: &'a Q) {
                self.0 = $op(&self.0, &rhs.0);
            }
        }
    };
}

binary_op!(Add, add, AddAssign, add_assign, add);
binary_op!(Sub, sub, SubAssign, sub_assign, sub);
binary_op!(Mul, mul, MulAssign, mul_assign, mul);
binary_op!(Div, div, DivAssign, div_assign, div);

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
    fn decimals_by_hand() {
        assert_eq!(q(1, 3).to_decimal(4), "0.3333");
        assert_eq!(q(-2, 3).to_decimal(4), "-0.6667");
        assert_eq!(q(12345, 1).to_decimal(2), "12000");
        assert_eq!(q(5, 2).to_decimal(6), "2.5");
        assert_eq!(q(99996, 100000).to_decimal(4), "1");
        assert_eq!(q(1, 80000).to_decimal(3), "0.0000125");
        assert_eq!(q(7, 1).to_decimal(1), "7");
        assert_eq!(Q::zero().to_decimal(5), "0");
        assert_eq!(q(1, 2).to_decimal(0), "0.5");
        assert_eq!(q(-95, 100).to_decimal(1), "-1");
        // Far from 1, scientific.
        assert_eq!(Q::from_int(10).pow(300).to_decimal(5), "1e300");
        assert_eq!(
            (Q::from_int(-74774) * Q::from_int(10).pow(296)).to_decimal(5),
            "-7.4774e300"
        );
        assert_eq!(q(1, 3).pow(30).to_decimal(3), "4.86e-15");
        assert_eq!(
            Q::from_int(10).pow(20).to_decimal(2),
            "100000000000000000000"
        );
        assert_eq!(Q::from_int(10).pow(21).to_decimal(2), "1e21");
    }

    #[test]
    fn digits_count_the_longer_of_numerator_and_denominator() {
        assert_eq!(q(-123, 47).digits(), 3);
        assert_eq!(q(-123, 45).digits(), 2); // 41/15
        assert_eq!(q(1, 1000).digits(), 4);
        assert_eq!(Q::zero().digits(), 1);
        assert_eq!(Q::from_int(10).pow(100).digits(), 101);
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

    /// num-rational's own operators (reduce after every operation) are the reference.
    fn reference(x: &Q, y: &Q, op: u8) -> Q {
        let (a, b) = (x.as_big_rational(), y.as_big_rational());
        Q::from_big_rational(match op {
            0 => a + b,
            1 => a - b,
            2 => a * b,
            _ => a / b,
        })
    }

    proptest::proptest! {
        #[test]
        fn operators_agree_with_num_rational(
            n in proptest::collection::vec(-10_000_000_000i64..10_000_000_000, 4),
            d in proptest::collection::vec(1i64..1_000_000, 4),
            scale in 0u32..40,
        ) {
            // Shared factors in the denominators exercise every branch of `add`.
            let k = Q::from_int(6).pow(scale);
            let x = Q::new(n[0], d[0]).unwrap() * &k + Q::new(n[1], d[1]).unwrap();
            let y = Q::new(n[2], d[2]).unwrap() / &k + Q::new(n[3], d[3]).unwrap();
            for op in 0..4u8 {
                if op == 3 && y.is_zero() {
                    continue;
                }
                let got = match op {
                    0 => &x + &y,
                    1 => &x - &y,
                    2 => &x * &y,
                    _ => &x / &y,
                };
                let want = reference(&x, &y, op);
                proptest::prop_assert_eq!(got.numer(), want.numer());
                proptest::prop_assert_eq!(got.denom(), want.denom());
            }
        }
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

    /// The simplest fraction in `[lo, hi]` by brute force: denominators 1, 2, ... and the
    /// numerator of least absolute value.
    fn simplest_by_search(lo: &Q, hi: &Q) -> Q {
        for d in 1..=400i64 {
            let dq = Q::from_int(d);
            let mut best: Option<Q> = None;
            let first = (lo * &dq).floor();
            let mut n = first;
            while Q::from_bigint(n.clone()) <= hi * &dq {
                let x = Q::from_bigint(n.clone()) / dq.clone();
                if &x >= lo && best.as_ref().is_none_or(|b| x.abs() < b.abs()) {
                    best = Some(x);
                }
                n += 1;
            }
            if let Some(b) = best {
                return b;
            }
        }
        unreachable!("the test intervals contain a fraction with denominator <= 400")
    }

    #[test]
    fn simplest_between_matches_a_search_over_denominators() {
        let ends: Vec<Q> = (-9..=9)
            .flat_map(|n| [q(n, 7), q(n, 13), q(n * 5 + 1, 11), q(n * 17 + 3, 19)])
            .collect();
        for lo in &ends {
            for hi in &ends {
                if lo > hi {
                    assert_eq!(Q::simplest_between(lo, hi), None);
                    continue;
                }
                let got = Q::simplest_between(lo, hi).unwrap();
                assert_eq!(got, simplest_by_search(lo, hi), "[{lo}, {hi}]");
            }
        }
    }

    #[test]
    fn simplest_between_a_point_is_the_point() {
        let x = q(-355, 113);
        assert_eq!(Q::simplest_between(&x, &x), Some(x));
    }
}
