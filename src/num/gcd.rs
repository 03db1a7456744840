//! Greatest common divisors of big integers by Lehmer's algorithm.
//!
//! num-bigint's `gcd` is Stein's binary algorithm: one shift and one subtraction of the
//! whole number per bit, so a gcd of two 500-bit numbers costs hundreds of passes (and
//! `gcd(x, 1)` as many). Exact code here reduces determinant-sized numbers all the time, and
//! that gcd was most of the run time. Lehmer's algorithm (Knuth, TAOCP vol. 2, 4.5.2,
//! Algorithm L) runs Euclid on the leading 60 bits in machine words and applies the
//! collected quotients to the whole numbers at once: one pass per ~30 bits.
//!
//! Every step multiplies `(x, y)` by an integer matrix of determinant +-1, so the gcd is
//! unchanged whatever the quotients were; the checks below only decide whether a step is
//! taken (both results non-negative and smaller), and a plain division step is taken
//! otherwise. Correctness therefore does not rest on the bounds of Algorithm L.

use num_bigint::{BigInt, BigUint, Sign};
use num_integer::Integer;
use num_traits::Zero;
use std::cmp::Ordering;

/// The greatest common divisor of `a` and `b`, non-negative (`gcd(0, 0) = 0`).
pub fn gcd(a: &BigInt, b: &BigInt) -> BigInt {
    BigInt::from_biguint(Sign::Plus, gcd_unsigned(a.magnitude(), b.magnitude()))
}

/// The least common multiple of `a` and `b`, non-negative (zero if either is zero).
pub fn lcm(a: &BigInt, b: &BigInt) -> BigInt {
    if a.is_zero() || b.is_zero() {
        return BigInt::zero();
    }
    let g = gcd(a, b);
    let product = (a / &g) * b;
    if product.sign() == Sign::Minus {
        -product
    } else {
        product
    }
}

/// The greatest common divisor of two naturals.
pub fn gcd_unsigned(a: &BigUint, b: &BigUint) -> BigUint {
    if a.is_zero() {
        return b.clone();
    }
    if b.is_zero() {
        return a.clone();
    }
    let x = a.to_u64_digits();
    let y = b.to_u64_digits();
    if x.len() == 1 && y.len() == 1 {
        return BigUint::from(gcd_u64(x[0], y[0]));
    }
    from_limbs(&gcd_limbs(x, y))
}

/// Bits of the leading parts Euclid runs on in machine words.
const LEADING_BITS: u32 = 60;
/// Cofactors stay below this, so `a * x_i + b * y_i + carry` fits an `i128`.
const COFACTOR_LIMIT: i128 = 1 << 61;

/// Lehmer's algorithm on little-endian 64-bit limbs (no trailing zero limbs, both non-zero).
fn gcd_limbs(mut x: Vec<u64>, mut y: Vec<u64>) -> Vec<u64> {
    if compare(&x, &y) == Ordering::Less {
        std::mem::swap(&mut x, &mut y);
    }
    loop {
        // Invariant: x >= y.
        if y.is_empty() {
            return x;
        }
        if x.len() <= 2 {
            return limbs_of_u128(gcd_u128(to_u128(&x), to_u128(&y)));
        }
        if y.len() == 1 {
            let r = rem_u64(&x, y[0]);
            return vec![gcd_u64(y[0], r)];
        }
        let shift = bit_length(&x) - u64::from(LEADING_BITS);
        let (a, b, c, d) = leading_cofactors(bits_at(&x, shift), bits_at(&y, shift));
        let stepped = if b == 0 {
            None
        } else {
            match (combine(&x, &y, a, b), combine(&x, &y, c, d)) {
                (Some(nx), Some(ny)) if compare(&nx, &x) == Ordering::Less => Some((nx, ny)),
                _ => None,
            }
        };
        match stepped {
            Some((nx, ny)) => {
                x = nx;
                y = ny;
                if compare(&x, &y) == Ordering::Less {
                    std::mem::swap(&mut x, &mut y);
                }
            }
            None => {
                let r = division_remainder(&x, &y);
                x = y;
                y = r;
            }
        }
    }
}

/// Knuth's Algorithm L, steps L2-L3, on the leading parts `xh >= yh`: the cofactors
/// `(a, b, c, d)` with `x' = a x + b y`, `y' = c x + d y` for as many Euclid steps as the
/// leading parts decide. `b == 0` means none was decided.
fn leading_cofactors(xh: u64, yh: u64) -> (i128, i128, i128, i128) {
    let (mut xh, mut yh) = (i128::from(xh), i128::from(yh));
    let (mut a, mut b, mut c, mut d) = (1i128, 0i128, 0i128, 1i128);
    loop {
        let (num_lo, den_lo, num_hi, den_hi) = (xh + a, yh + c, xh + b, yh + d);
        if den_lo <= 0 || den_hi <= 0 || num_lo < 0 || num_hi < 0 {
            break;
        }
        // All four are below 2^62 here: divide in 64 bits (an i128 division is a slow call).
        let q = (num_lo as u64) / (den_lo as u64);
        if q != (num_hi as u64) / (den_hi as u64) {
            break;
        }
        let q = i128::from(q);
        let (nc, nd) = (a - q * c, b - q * d);
        if nc.abs() >= COFACTOR_LIMIT || nd.abs() >= COFACTOR_LIMIT {
            break;
        }
        (a, b, c, d) = (c, d, nc, nd);
        (xh, yh) = (yh, xh - q * yh);
    }
    (a, b, c, d)
}

/// `a x + b y` (|a|, |b| < 2^61), or `None` if it is negative.
fn combine(x: &[u64], y: &[u64], a: i128, b: i128) -> Option<Vec<u64>> {
    let mut out = Vec::with_capacity(x.len());
    let mut carry: i128 = 0;
    for (i, &xi) in x.iter().enumerate() {
        let xi = i128::from(xi);
        let yi = i128::from(y.get(i).copied().unwrap_or(0));
        let acc = a * xi + b * yi + carry;
        out.push(acc as u64);
        carry = acc >> 64;
    }
    if carry < 0 {
        return None;
    }
    if carry > 0 {
        out.push(carry as u64);
    }
    trim(&mut out);
    Some(out)
}

/// `x mod y` by num-bigint's long division (taken when the leading parts decide nothing).
fn division_remainder(x: &[u64], y: &[u64]) -> Vec<u64> {
    let r = from_limbs(x) % from_limbs(y);
    r.to_u64_digits()
}

fn trim(v: &mut Vec<u64>) {
    while v.last() == Some(&0) {
        v.pop();
    }
}

fn compare(x: &[u64], y: &[u64]) -> Ordering {
    x.len()
        .cmp(&y.len())
        .then_with(|| x.iter().rev().cmp(y.iter().rev()))
}

fn bit_length(x: &[u64]) -> u64 {
    match x.last() {
        Some(top) => 64 * (x.len() as u64 - 1) + u64::from(64 - top.leading_zeros()),
        None => 0,
    }
}

/// `floor(x / 2^shift) mod 2^64`.
fn bits_at(x: &[u64], shift: u64) -> u64 {
    let limb = (shift / 64) as usize;
    let offset = shift % 64;
    let low = x.get(limb).copied().unwrap_or(0) >> offset;
    let high = if offset == 0 {
        0
    } else {
        x.get(limb + 1).copied().unwrap_or(0) << (64 - offset)
    };
    low | high
}

fn rem_u64(x: &[u64], m: u64) -> u64 {
    let m = u128::from(m);
    x.iter()
        .rev()
        .fold(0u128, |r, &limb| ((r << 64) | u128::from(limb)) % m) as u64
}

fn to_u128(x: &[u64]) -> u128 {
    x.iter()
        .rev()
        .fold(0u128, |acc, &limb| (acc << 64) | u128::from(limb))
}

fn limbs_of_u128(v: u128) -> Vec<u64> {
    let mut out = vec![v as u64, (v >> 64) as u64];
    trim(&mut out);
    out
}

fn from_limbs(x: &[u64]) -> BigUint {
    let halves: Vec<u32> = x
        .iter()
        .flat_map(|&limb| [limb as u32, (limb >> 32) as u32])
        .collect();
    BigUint::new(halves)
}

fn gcd_u64(a: u64, b: u64) -> u64 {
    a.gcd(&b)
}

/// Binary gcd on `u128`.
fn gcd_u128(mut a: u128, mut b: u128) -> u128 {
    if a == 0 {
        return b;
    }
    if b == 0 {
        return a;
    }
    let shift = (a | b).trailing_zeros();
    a >>= a.trailing_zeros();
    loop {
        b >>= b.trailing_zeros();
        if a > b {
            std::mem::swap(&mut a, &mut b);
        }
        b -= a;
        if b == 0 {
            return a << shift;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn big(limbs: &[u64]) -> BigInt {
        BigInt::from_biguint(Sign::Plus, from_limbs(limbs))
    }

    /// num-bigint's own gcd (Stein's algorithm), the independent reference.
    fn reference(a: &BigInt, b: &BigInt) -> BigInt {
        Integer::gcd(a, b)
    }

    #[test]
    fn small_and_special_cases() {
        let cases: [(i64, i64); 8] = [
            (0, 0),
            (0, 7),
            (-12, 0),
            (12, -18),
            (1, 1),
            (17, 5),
            (i64::MAX, i64::MAX - 1),
            (-(1 << 40), 1 << 20),
        ];
        for (a, b) in cases {
            let (a, b) = (BigInt::from(a), BigInt::from(b));
            assert_eq!(gcd(&a, &b), reference(&a, &b), "gcd({a}, {b})");
        }
        assert_eq!(lcm(&BigInt::from(-4), &BigInt::from(6)), BigInt::from(12));
        assert_eq!(lcm(&BigInt::from(0), &BigInt::from(6)), BigInt::from(0));
    }

    #[test]
    fn consecutive_fibonacci_numbers_are_coprime() {
        // The longest quotient sequences (all quotients 1) for their size.
        let (mut f, mut g) = (BigInt::from(1), BigInt::from(1));
        for _ in 0..2000 {
            let h = &f + &g;
            f = g;
            g = h;
        }
        assert_eq!(gcd(&f, &g), BigInt::from(1));
        let k = BigInt::from(3u64).pow(200u32);
        assert_eq!(gcd(&(&f * &k), &(&g * &k)), k);
    }

    #[test]
    fn a_number_and_one_or_itself() {
        let x = BigInt::from(7u64).pow(300u32) + 2;
        assert_eq!(gcd(&x, &BigInt::from(1)), BigInt::from(1));
        assert_eq!(gcd(&x, &x), x);
        assert_eq!(gcd(&x, &(&x * 5)), x);
        let two = BigInt::from(2u64).pow(1000u32);
        assert_eq!(gcd(&two, &(&two / 8 * 3)), &two / 8);
    }

    proptest! {
        /// The leading-part step is a unimodular matrix that keeps both numbers non-negative
        /// (so it is taken, not skipped for a division step), and it decides some quotients.
        #[test]
        fn leading_cofactors_are_unimodular(xh in (1u64 << 59)..(1u64 << 60), yh in 1u64..(1u64 << 59)) {
            let (a, b, c, d) = leading_cofactors(xh, yh);
            prop_assert!((a * d - b * c).abs() == 1);
            prop_assert!(b != 0);
            let (x, y) = (i128::from(xh), i128::from(yh));
            prop_assert!(a * x + b * y >= 0 && c * x + d * y >= 0);
        }

        #[test]
        fn agrees_with_stein(
            a in prop::collection::vec(any::<u64>(), 0..12),
            b in prop::collection::vec(any::<u64>(), 0..12),
            f in prop::collection::vec(any::<u64>(), 0..6),
            negate in any::<bool>(),
        ) {
            // A shared factor makes the gcd non-trivial.
            let common = big(&f) + 1;
            let x = big(&a) * &common;
            let y: BigInt = big(&b) * &common;
            let y = if negate { -y } else { y };
            prop_assert_eq!(gcd(&x, &y), reference(&x, &y));
            prop_assert_eq!(gcd(&y, &x), reference(&x, &y));
        }

        #[test]
        fn agrees_with_stein_on_close_numbers(
            a in prop::collection::vec(any::<u64>(), 1..10),
            delta in any::<u64>(),
        ) {
            let x = big(&a);
            let y = &x + BigInt::from(delta);
            prop_assert_eq!(gcd(&x, &y), reference(&x, &y));
        }
    }
}
