//! The grasped object: its convex planar faces, their parametrisations, and the solid's
//! centre of mass, all exact.

use crate::linalg::Vec3;
use crate::num::{sqrt_below, Q};

/// The relative precision of a face axis's length in object units: [`Face::axis_lengths`]
/// are below the true lengths by less than one part in `LENGTH_PRECISION`.
pub const LENGTH_PRECISION: u64 = 1_000_000_000;

/// `ca * a + cb * b <= rhs`: one edge of a face in the face's own (a, b) coordinates.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EdgeConstraint {
    pub ca: Q,
    pub cb: Q,
    pub rhs: Q,
}

/// A convex planar face, parametrised as `x = origin + a u + b v` with `u` and `v`
/// orthogonal (so a box `[a-, a+] x [b-, b+]` is a rectangle of sides `|u| (a+ - a-)` and
/// `|v| (b+ - b-)`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Face {
    /// The face's corners in order (counter-clockwise seen from outside the solid).
    pub corners: Vec<Vec3>,
    /// The inward normal (not normalised).
    pub normal: Vec3,
    pub origin: Vec3,
    pub u: Vec3,
    pub v: Vec3,
    /// The polygon in (a, b) coordinates: one constraint per edge.
    pub edges: Vec<EdgeConstraint>,
    /// Indices of the input mesh's polygons (in file order) that make up this face.
    pub source_polygons: Vec<usize>,
}

impl Face {
    /// The point `origin + a u + b v` of the face's plane.
    pub fn point(&self, a: &Q, b: &Q) -> Vec3 {
        self.origin.add(&self.u.scale(a)).add(&self.v.scale(b))
    }

    /// `[|u|, |v|]` in object units, as rationals at most one part in
    /// [`LENGTH_PRECISION`] below the true lengths (exact when rational). They scale
    /// exactly with the object (see [`crate::num::sqrt_below`]).
    pub fn axis_lengths(&self) -> [Q; 2] {
        [
            sqrt_below(&self.u.norm_squared(), LENGTH_PRECISION),
            sqrt_below(&self.v.norm_squared(), LENGTH_PRECISION),
        ]
    }

    /// `u x v` pointing into the object (along the inward normal): an inward normal of
    /// length `|u| |v|` that, unlike the primitive integer [`Face::normal`], moves with the
    /// object under rotations and scalings.
    pub fn frame_normal(&self) -> Vec3 {
        let n = self.u.cross(&self.v);
        if n.dot(&self.normal).is_negative() {
            n.neg()
        } else {
            n
        }
    }

    /// The (a, b) of the orthogonal projection of `p` onto the face's plane (of `p` itself
    /// when it lies in the plane), exactly: the least-squares solution of
    /// `origin + a u + b v = p`, from the 2x2 Gram system of u and v.
    pub fn coordinates(&self, p: &Vec3) -> (Q, Q) {
        let d = p.sub(&self.origin);
        let (uu, uv, vv) = (
            self.u.dot(&self.u),
            self.u.dot(&self.v),
            self.v.dot(&self.v),
        );
        let (du, dv) = (d.dot(&self.u), d.dot(&self.v));
        let det = &(&uu * &vv) - &(&uv * &uv);
        // u and v span the plane, so the Gram determinant is positive.
        let inverse = det.recip().unwrap_or_else(Q::zero);
        let a = &(&(&du * &vv) - &(&dv * &uv)) * &inverse;
        let b = &(&(&dv * &uu) - &(&du * &uv)) * &inverse;
        (a, b)
    }

    /// Whether `p` lies in the face's plane.
    pub fn plane_contains(&self, p: &Vec3) -> bool {
        self.normal.dot(&p.sub(&self.origin)).is_zero()
    }

    /// The first edge constraint that (a, b) violates: `None` when (a, b) is in the face.
    pub fn violated_edge(&self, a: &Q, b: &Q) -> Option<usize> {
        self.edges
            .iter()
            .position(|e| &(&e.ca * a) + &(&e.cb * b) > e.rhs)
    }
}

/// A closed polyhedral solid with convex planar faces.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Object {
    pub vertices: Vec<Vec3>,
    pub faces: Vec<Face>,
    pub centre_of_mass: Vec3,
    /// Whether the solid is convex (decided exactly).
    pub is_convex: bool,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: i64, y: i64, z: i64) -> Vec3 {
        Vec3::new(Q::from_int(x), Q::from_int(y), Q::from_int(z))
    }

    /// The triangle (0,0,1), (2,0,1), (0,2,1) in the plane z = 1, with a skew frame
    /// u = (2, 0, 0), v = (1, 1, 0) (not orthogonal, not unit).
    fn triangle() -> Face {
        let e = |ca: i64, cb: i64, rhs: i64| EdgeConstraint {
            ca: Q::from_int(ca),
            cb: Q::from_int(cb),
            rhs: Q::from_int(rhs),
        };
        Face {
            corners: vec![v(0, 0, 1), v(2, 0, 1), v(0, 2, 1)],
            normal: v(0, 0, -1),
            origin: v(0, 0, 1),
            u: v(2, 0, 0),
            v: v(1, 1, 0),
            // x = 2a + b, y = b: y >= 0, x >= 0, x + y <= 2.
            edges: vec![e(0, -1, 0), e(-2, -1, 0), e(2, 2, 2)],
            source_polygons: vec![0],
        }
    }

    #[test]
    fn coordinates_invert_point_and_project_onto_the_plane() {
        let f = triangle();
        let (a, b) = (Q::new(1, 3).unwrap(), Q::new(1, 5).unwrap());
        let p = f.point(&a, &b);
        assert!(f.plane_contains(&p));
        assert_eq!(f.coordinates(&p), (a.clone(), b.clone()));
        // Moved off the plane along the normal: the same coordinates.
        let off = p.add(&v(0, 0, 7));
        assert!(!f.plane_contains(&off));
        assert_eq!(f.coordinates(&off), (a, b));
    }

    #[test]
    fn violated_edge_names_the_first_broken_constraint() {
        let f = triangle();
        let half = Q::new(1, 2).unwrap();
        assert_eq!(f.violated_edge(&half, &Q::zero()), None);
        // (a, b) = (1/2, -1/2): x = 1/2, y = -1/2 breaks y >= 0 first.
        assert_eq!(f.violated_edge(&half, &-&half), Some(0));
        assert_eq!(f.violated_edge(&Q::from_int(2), &Q::zero()), Some(2));
    }
}
