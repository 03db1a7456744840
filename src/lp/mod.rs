//! Exact linear programming: a simplex method with every pivot over Q, certificates for
//! every answer (optimal, infeasible, unbounded) and their checker (the float LP and its
//! starting-basis hint are `crate::float::lp`).
//!
//! # Entry points
//! - [`solve`] for a general [`LinearProgram`] (`<=`, `>=`, `=` rows, bounds, either sense);
//! - [`maximize_inequalities`] for the common form `max c . x` s.t. `a_k . x <= b_k`, `x`
//!   free, with one multiplier per row;
//! - [`verify`] and [`verify_inequalities`], the independent certificate checkers.
//!
//! # Multiplier layout of [`solve`]
//! `OptimalSolution::duals` and `FarkasCertificate::multipliers` both have
//! `m + 2 n` entries for `m` constraints and `n` variables: first one per constraint (in
//! order), then one per lower bound `x_j >= l_j` (index `m + j`), then one per upper bound
//! `x_j <= u_j` (index `m + n + j`); the entry of an absent bound is zero. Writing each row
//! as `g_k . x (rel) rhs_k` (a bound's `g_k` is the unit vector `e_j`):
//! - Optimal, `Maximize`: `sum_k y_k g_k = c`, `sum_k y_k rhs_k = value = c . x`, with
//!   `y_k >= 0` on `<=` rows and upper bounds, `y_k <= 0` on `>=` rows and lower bounds,
//!   `y_k` free on `=` rows. `Minimize`: the same equations, all signs reversed.
//! - Infeasible (either sense): `sum_k y_k g_k = 0` and `sum_k y_k rhs_k < 0` with the
//!   signs of the `Maximize` case, so the rows imply `0 <= sum y_k rhs_k < 0`.
//! - Unbounded: `x` feasible and `ray` with `g_k . ray (rel) 0` for every row (`<= 0` for
//!   `<=` rows and upper bounds, `>= 0` for `>=` rows and lower bounds, `= 0` for `=`
//!   rows), and `c . ray > 0` for `Maximize` (`< 0` for `Minimize`).
//!
//! [`maximize_inequalities`] uses one multiplier per row, all `>= 0`, with the same meaning.

mod core;
pub mod inequality;
pub mod problem;
pub mod simplex;
pub mod verify;

pub use inequality::{maximize_inequalities, maximize_inequalities_from, LpRow};
pub use problem::{
    Constraint, FarkasCertificate, LinearProgram, LpOutcome, OptimalSolution, Relation, Sense,
    UnboundedRay,
};
pub use simplex::{solve, solve_from};
pub use verify::{verify, verify_inequalities, CertificateError};
