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
