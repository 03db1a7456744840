//! The checker's own 3-vector arithmetic over Q (it does not use `crate::linalg`).

use crate::num::Q;
use crate::proof::types::Point;
use num_bigint::BigInt;
use num_traits::{One, Zero};

/// A point or direction.
pub type V = [Q; 3];

/// The exact coordinates of a proof point.
pub fn of(p: &Point) -> V {
    [p[0].0.clone(), p[1].0.clone(), p[2].0.clone()]
}

pub fn dot(a: &V, b: &V) -> Q {
    &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]
}

pub fn cross(a: &V, b: &V) -> V {
    [
        &a[1] * &b[2] - &a[2] * &b[1],
        &a[2] * &b[0] - &a[0] * &b[2],
        &a[0] * &b[1] - &a[1] * &b[0],
    ]
}

pub fn add(a: &V, b: &V) -> V {
    [&a[0] + &b[0], &a[1] + &b[1], &a[2] + &b[2]]
}

pub fn sub(a: &V, b: &V) -> V {
    [&a[0] - &b[0], &a[1] - &b[1], &a[2] - &b[2]]
}

pub fn scale(a: &V, k: &Q) -> V {
    [&a[0] * k, &a[1] * k, &a[2] * k]
}

pub fn zero() -> V {
    [Q::zero(), Q::zero(), Q::zero()]
}

pub fn is_zero(a: &V) -> bool {
    a.iter().all(Q::is_zero)
}

/// det(a, b, c).
pub fn det(a: &V, b: &V, c: &V) -> Q {
    dot(a, &cross(b, c))
}

/// `(x, y, z)` for messages.
pub fn show(a: &V) -> String {
    format!("({}, {}, {})", a[0], a[1], a[2])
}

/// The primitive integer vector with the direction of `a` (a positive multiple of it), or
/// `a` itself if it is zero. Predicates on signs are unchanged and integer arithmetic is
/// much faster than arithmetic on fractions. The gcd and lcm are integer ones (Lehmer's),
/// so 4,000-digit coordinates cost milliseconds.
pub fn primitive(a: &V) -> V {
    let lcm = a
        .iter()
        .fold(BigInt::one(), |acc, x| crate::num::lcm(&acc, x.denom()));
    let ints: Vec<BigInt> = a.iter().map(|x| x.numer() * (&lcm / x.denom())).collect();
    let g = ints
        .iter()
        .fold(BigInt::zero(), |acc, x| crate::num::gcd(&acc, x));
    if g.is_zero() {
        return a.clone();
    }
    let [x, y, z] = [0, 1, 2].map(|k| Q::from_bigint(&ints[k] / &g));
    [x, y, z]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn primitive_vectors_are_coprime_integer_positive_multiples() {
        let q = |n, d| Q::new(n, d).unwrap();
        let a = [q(3, 4), q(-9, 10), q(0, 1)];
        assert_eq!(primitive(&a), [q(5, 1), q(-6, 1), q(0, 1)]);
        assert_eq!(primitive(&zero()), zero());
        assert_eq!(
            primitive(&[q(-12, 1), q(18, 1), q(0, 1)]),
            [q(-2, 1), q(3, 1), q(0, 1)]
        );
        assert_eq!(
            primitive(&[q(0, 1), q(-2, 7), q(0, 1)]),
            [q(0, 1), q(-1, 1), q(0, 1)]
        );
    }
}
