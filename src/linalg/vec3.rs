//! Exact 3-vectors: points and directions of the grasped object.

use crate::num::Q;
use std::fmt;

/// A point or direction in R^3 with rational coordinates.
#[derive(Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct Vec3(pub [Q; 3]);

impl Vec3 {
    pub fn new(x: Q, y: Q, z: Q) -> Vec3 {
        Vec3([x, y, z])
    }

    pub fn from_ints(x: i64, y: i64, z: i64) -> Vec3 {
        Vec3([Q::from_int(x), Q::from_int(y), Q::from_int(z)])
    }

    pub fn zero() -> Vec3 {
        Vec3([Q::zero(), Q::zero(), Q::zero()])
    }

    pub fn x(&self) -> &Q {
        &self.0[0]
    }

    pub fn y(&self) -> &Q {
        &self.0[1]
    }

    pub fn z(&self) -> &Q {
        &self.0[2]
    }

    pub fn dot(&self, other: &Vec3) -> Q {
        &self.0[0] * &other.0[0] + &self.0[1] * &other.0[1] + &self.0[2] * &other.0[2]
    }

    pub fn cross(&self, other: &Vec3) -> Vec3 {
        let [a1, a2, a3] = &self.0;
        let [b1, b2, b3] = &other.0;
        Vec3([a2 * b3 - a3 * b2, a3 * b1 - a1 * b3, a1 * b2 - a2 * b1])
    }

    pub fn add(&self, other: &Vec3) -> Vec3 {
        Vec3([
            &self.0[0] + &other.0[0],
            &self.0[1] + &other.0[1],
            &self.0[2] + &other.0[2],
        ])
    }

    pub fn sub(&self, other: &Vec3) -> Vec3 {
        Vec3([
            &self.0[0] - &other.0[0],
            &self.0[1] - &other.0[1],
            &self.0[2] - &other.0[2],
        ])
    }

    pub fn scale(&self, factor: &Q) -> Vec3 {
        Vec3([
            &self.0[0] * factor,
            &self.0[1] * factor,
            &self.0[2] * factor,
        ])
    }

    pub fn neg(&self) -> Vec3 {
        Vec3([-&self.0[0], -&self.0[1], -&self.0[2]])
    }

    /// The squared Euclidean norm (rational, unlike the norm).
    pub fn norm_squared(&self) -> Q {
        self.dot(self)
    }

    pub fn is_zero(&self) -> bool {
        self.0.iter().all(Q::is_zero)
    }

    /// The determinant of the 3x3 matrix with rows `a`, `b`, `c`.
    pub fn triple(a: &Vec3, b: &Vec3, c: &Vec3) -> Q {
        a.dot(&b.cross(c))
    }
}

impl fmt::Debug for Vec3 {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "({}, {}, {})", self.0[0], self.0[1], self.0[2])
    }
}

impl fmt::Display for Vec3 {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self, f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cross_product_is_orthogonal_and_right_handed() {
        let x = Vec3::from_ints(1, 0, 0);
        let y = Vec3::from_ints(0, 1, 0);
        assert_eq!(x.cross(&y), Vec3::from_ints(0, 0, 1));
        let a = Vec3::from_ints(2, -3, 5);
        let b = Vec3::from_ints(-1, 4, 7);
        let c = a.cross(&b);
        assert!(c.dot(&a).is_zero() && c.dot(&b).is_zero());
        assert_eq!(
            Vec3::triple(&x, &y, &Vec3::from_ints(0, 0, 3)),
            Q::from_int(3)
        );
    }
}
