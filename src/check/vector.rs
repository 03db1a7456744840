//! The checker's own 3-vector arithmetic over Q (it does not use `crate::linalg`).

use crate::num::Q;
use crate::proof::types::Point;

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

/// The greatest common divisor of two integers (as rationals), by Euclid's algorithm.
fn gcd(a: &Q, b: &Q) -> Q {
    let (mut a, mut b) = (a.abs(), b.abs());
    while let Some(inv) = b.recip() {
        let r = &a - &b * Q::from_bigint((&a * &inv).floor());
        a = b;
        b = r;
    }
    a
}

/// The primitive integer vector with the direction of `a` (a positive multiple of it), or
/// `a` itself if it is zero. Predicates on signs are unchanged and integer arithmetic is
/// much faster than arithmetic on fractions.
pub fn primitive(a: &V) -> V {
    let denominators = a.iter().fold(Q::one(), |acc, x| {
        let d = Q::from_bigint(x.denom().clone());
        let g = gcd(&acc, &d);
        match g.recip() {
            Some(inv) => &acc * &d * inv,
            None => acc,
        }
    });
    let ints = scale(a, &denominators);
    let g = gcd(&gcd(&ints[0], &ints[1]), &ints[2]);
    match g.recip() {
        Some(inv) => scale(&ints, &inv),
        None => ints,
    }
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
        assert_eq!(gcd(&q(12, 1), &q(-18, 1)), q(6, 1));
    }
}
