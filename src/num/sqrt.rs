//! Rational square roots from below, at a stated relative precision, that commute with
//! scaling: `sqrt_below(k^2 x) = |k| sqrt_below(x)` for every rational `k` whose numerator
//! and denominator have no prime factor of [`SMOOTH_BOUND`] or more.
//!
//! Face-axis lengths and pyramid radii are square roots of rationals. Rounding
//! `sqrt(x)` directly would round `sqrt(k^2 x)` differently from `k sqrt(x)`, so an object
//! scaled by 3/2 would get pyramids and box sizes that differ from the original's in the
//! last digits. Instead `x = p/q` is written `sqrt(x) = S sqrt(T) / q` with `p q = S^2 T`,
//! `S` collecting the square part of the small primes, and only `sqrt(T)` is rounded.
//! Scaling by a smooth `k` multiplies `p q` by the square of a smooth rational, which
//! changes `S` and `q` but not `T` (see [`split_square`]).

use super::Q;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};
use std::sync::OnceLock;

/// Primes below this bound are split off as squares; scaling by rationals whose prime
/// factors are all below it commutes with [`sqrt_below`].
pub const SMOOTH_BOUND: u32 = 1000;

/// A rational `r` with `(1 - 1/precision) sqrt(x) <= r <= sqrt(x)`, equal to `sqrt(x)`
/// when that is rational, for `x >= 0` (`0` for negative `x`) and `precision >= 1`.
pub fn sqrt_below(x: &Q, precision: u64) -> Q {
    if !x.is_positive() {
        return Q::zero();
    }
    let (square, rest) = split_square(&(x.numer() * x.denom()));
    let root_of_rest = match exact_sqrt(&rest) {
        Some(root) => Q::from_bigint(root),
        None => integer_sqrt_below(&rest, precision),
    };
    Q::from_bigint(square) * root_of_rest / Q::from_bigint(x.denom().clone())
}

/// A rational `r` with `(1 - 1/precision) sqrt(x) <= r < sqrt(x)` for `x > 0` and
/// `precision >= 2` (`0` for `x <= 0`): [`sqrt_below`], lowered by the factor
/// `1 - 1/precision` when the root is rational, which keeps the commuting with scaling.
pub fn sqrt_strictly_below(x: &Q, precision: u64) -> Q {
    let r = sqrt_below(x, 2 * precision);
    if &(&r * &r) < x {
        r
    } else {
        let p = Q::from_bigint(BigInt::from(precision));
        r * (&p - Q::one()) / p
    }
}

/// `n = S^2 T` for a positive integer `n`: `S` is the product of `p^floor(e/2)` over the
/// primes `p < SMOOTH_BOUND` dividing `n` `e` times, `T = n / S^2`. Multiplying `n` by
/// `c^2` for a rational `c` built from such primes (with `n c^2` an integer) keeps `T`.
pub fn split_square(n: &BigInt) -> (BigInt, BigInt) {
    let mut square = BigInt::one();
    let mut rest = n.abs();
    for &p in small_primes() {
        let p = BigInt::from(p);
        let p2 = &p * &p;
        loop {
            let (quotient, remainder) = rest.div_rem(&p2);
            if !remainder.is_zero() {
                break;
            }
            rest = quotient;
            square *= &p;
        }
    }
    (square, rest)
}

/// The primes below [`SMOOTH_BOUND`].
fn small_primes() -> &'static [u32] {
    static PRIMES: OnceLock<Vec<u32>> = OnceLock::new();
    PRIMES.get_or_init(|| {
        (2..SMOOTH_BOUND)
            .filter(|&n| (2..n).take_while(|d| d * d <= n).all(|d| n % d != 0))
            .collect()
    })
}

/// The integer square root of `n` if `n` is a perfect square.
fn exact_sqrt(n: &BigInt) -> Option<BigInt> {
    let root = n.sqrt();
    (&root * &root == *n).then_some(root)
}

/// `isqrt(n K^2) / K` for the smallest power of ten `K` with `K^2 n >= precision^2`: below
/// `sqrt(n)` by less than `1/K <= sqrt(n)/precision`, for a positive non-square `n`.
fn integer_sqrt_below(n: &BigInt, precision: u64) -> Q {
    let target = BigInt::from(precision) * BigInt::from(precision);
    let mut k = BigInt::one();
    while &(&k * &k) * n < target {
        k *= 10;
    }
    let root = (n * &k * &k).sqrt();
    Q::from_bigints(root, k).unwrap_or_else(Q::zero)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn q(n: i64, d: i64) -> Q {
        Q::new(n, d).unwrap()
    }

    fn within(r: &Q, x: &Q, precision: u64) -> bool {
        let p = Q::from_int(precision as i64);
        let low = &(r * &p) / (&p - Q::one());
        &(r * r) <= x && &(&low * &low) >= x
    }

    #[test]
    fn rational_roots_are_exact_and_others_are_below() {
        assert_eq!(sqrt_below(&q(9, 4), 1000), q(3, 2));
        assert_eq!(sqrt_below(&Q::zero(), 1000), Q::zero());
        assert_eq!(sqrt_below(&q(-4, 1), 1000), Q::zero());
        let r = sqrt_below(&Q::from_int(2), 1000);
        assert!(within(&r, &Q::from_int(2), 1000));
        assert!(&r * &r < Q::from_int(2));
        // sqrt(2) = 1.41421356...: within 1/1000 below.
        assert!(r > q(1413, 1000) && r < q(1415, 1000));
    }

    #[test]
    fn strictly_below_even_for_rational_roots() {
        let r = sqrt_strictly_below(&q(1, 4), 1000);
        assert!(r < q(1, 2) && r >= q(999, 2000));
        let r = sqrt_strictly_below(&Q::from_int(3), 1000);
        assert!(&r * &r < Q::from_int(3) && within(&r, &Q::from_int(3), 1000));
    }

    #[test]
    fn square_split_by_hand() {
        // 2^5 * 3^2 * 7 * 1009^2 = 32 * 9 * 7 * 1018081: S = 2^2 * 3, T = 2 * 7 * 1009^2
        // (1009 is above the bound, so its square stays in T).
        let n = BigInt::from(32 * 9 * 7) * BigInt::from(1009 * 1009);
        let (s, t) = split_square(&n);
        assert_eq!(s, BigInt::from(12));
        assert_eq!(t, BigInt::from(14) * BigInt::from(1009 * 1009));
    }

    proptest! {
        #[test]
        fn bounds_hold(n in 1i64..1_000_000_000, d in 1i64..1_000_000, precision in 2u64..1_000_000_000) {
            let x = q(n, d);
            let r = sqrt_below(&x, precision);
            prop_assert!(within(&r, &x, precision), "{} {}", x, r);
            let s = sqrt_strictly_below(&x, precision);
            prop_assert!(&s * &s < x && within(&s, &x, precision));
        }

        #[test]
        fn commutes_with_smooth_scaling(
            n in 1i64..1_000_000_000,
            d in 1i64..1_000_000,
            kn in 1i64..5000,
            kd in 1i64..5000,
        ) {
            // k = kn/kd with prime factors below 1000 only: drop the other ones.
            let smooth = |mut m: i64| {
                let mut out = 1;
                for p in 2..1000 {
                    while m % p == 0 {
                        out *= p;
                        m /= p;
                    }
                }
                out
            };
            let k = q(smooth(kn), smooth(kd));
            let x = q(n, d);
            let scaled = &k * &k * &x;
            prop_assert_eq!(sqrt_below(&scaled, 1_000_000_000), &k * sqrt_below(&x, 1_000_000_000));
            prop_assert_eq!(sqrt_strictly_below(&scaled, 1000), &k * sqrt_strictly_below(&x, 1000));
        }
    }
}
