//! The grasped object: its convex planar faces, their parametrisations, and the solid's
//! centre of mass, all exact.

use crate::linalg::Vec3;
use crate::num::Q;

/// `ca * a + cb * b <= rhs`: one edge of a face in the face's own (a, b) coordinates.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EdgeConstraint {
    pub ca: Q,
    pub cb: Q,
    pub rhs: Q,
}

/// A convex planar face, parametrised as `x = origin + a u + b v`.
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
