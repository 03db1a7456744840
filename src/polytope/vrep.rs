//! The V-representation: a polyhedron as the convex hull of points plus the cone of rays
//! plus the span of lines (what cdd's `.ext` files describe).

use crate::num::Q;

/// `conv(points) + cone(rays) + span(lines)` in Q^dim.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct VPolytope {
    pub dim: usize,
    pub points: Vec<Vec<Q>>,
    pub rays: Vec<Vec<Q>>,
    pub lines: Vec<Vec<Q>>,
}

impl VPolytope {
    /// No generators yet (the empty set).
    pub fn new(dim: usize) -> VPolytope {
        VPolytope {
            dim,
            points: Vec::new(),
            rays: Vec::new(),
            lines: Vec::new(),
        }
    }
}
