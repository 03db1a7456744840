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
