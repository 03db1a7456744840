//! The linear program and the certified answers the exact simplex gives.

use crate::num::Q;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Relation {
    LessEq,
    GreaterEq,
    Equal,
}

/// `coeffs . x  (<= | >= | ==)  rhs`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Constraint {
    pub coeffs: Vec<Q>,
    pub relation: Relation,
    pub rhs: Q,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Sense {
    Maximize,
    Minimize,
}

/// Optimise `objective . x` subject to the constraints and the variable bounds.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LinearProgram {
    pub num_vars: usize,
    pub sense: Sense,
    pub objective: Vec<Q>,
    pub constraints: Vec<Constraint>,
    /// Per variable: `Some(l)` for `x >= l`, `None` for no lower bound.
    pub lower: Vec<Option<Q>>,
    /// Per variable: `Some(u)` for `x <= u`, `None` for no upper bound.
    pub upper: Vec<Option<Q>>,
}

impl LinearProgram {
    /// `num_vars` free variables, objective zero, maximise, no constraints.
    pub fn new(num_vars: usize) -> LinearProgram {
        LinearProgram {
            num_vars,
            sense: Sense::Maximize,
            objective: vec![Q::zero(); num_vars],
            constraints: Vec::new(),
            lower: vec![None; num_vars],
            upper: vec![None; num_vars],
        }
    }
}

/// An optimal vertex with its dual certificate.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OptimalSolution {
    pub x: Vec<Q>,
    pub value: Q,
    /// Dual multipliers; the exact layout is documented by the solver module.
    pub duals: Vec<Q>,
}

/// A Farkas vector proving that no point satisfies the constraints.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FarkasCertificate {
    pub multipliers: Vec<Q>,
}

/// A feasible point and a ray along which the objective improves without bound.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnboundedRay {
    pub x: Vec<Q>,
    pub ray: Vec<Q>,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LpOutcome {
    Optimal(OptimalSolution),
    Infeasible(FarkasCertificate),
    Unbounded(UnboundedRay),
}
