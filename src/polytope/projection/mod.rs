//! Projection of an H-polytope onto a coordinate subspace (elimination of chosen variables).

pub mod contour;
