//! Exact linear programming: a simplex method with every pivot over Q, certificates for
//! every answer (optimal, infeasible, unbounded), their checker, and the float hint path.

pub mod problem;

pub use problem::{
    Constraint, FarkasCertificate, LinearProgram, LpOutcome, OptimalSolution, Relation, Sense,
    UnboundedRay,
};
