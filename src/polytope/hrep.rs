//! The H-representation: a polytope as a system of linear inequalities (and equalities).

use crate::num::Q;

/// The half-space `coeffs . x <= rhs` (cdd writes this row as `rhs -coeffs`).
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Inequality {
    pub coeffs: Vec<Q>,
    pub rhs: Q,
}

/// `{ x in Q^dim : every inequality holds, every equality (coeffs . x == rhs) holds }`.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct HPolytope {
    pub dim: usize,
    pub inequalities: Vec<Inequality>,
    /// cdd's `linearity` rows: `coeffs . x == rhs`.
    pub equalities: Vec<Inequality>,
}

impl HPolytope {
    /// The whole space Q^dim (no rows yet).
    pub fn new(dim: usize) -> HPolytope {
        HPolytope {
            dim,
            inequalities: Vec::new(),
            equalities: Vec::new(),
        }
    }
}
