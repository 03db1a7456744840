//! Fourier-Motzkin elimination, one variable at a time, with exact redundancy removal
//! after each step (so intermediate systems stay minimal).
//!
//! The next variable is one that an equality involves (then it is substituted out), else
//! the one with the smallest `#positive x #negative` coefficient product (ties: lowest index).
//!
//! A step's candidate rows are the product of those two counts, and each costs exact LPs
//! whose price grows with the coefficients' digits: the tetrahedron's P_s at mu = 1/4 and
//! m = 4 needs 784 candidates at the second step and 3,354 at the third (35 s for one sign
//! pattern of the sixteen; m = 3 has 529 at most, 3.1 s). So a step with
//! more than [`CANDIDATE_LIMIT`] candidates is refused before any LP
//! ([`ProjectionError::TooManyCandidates`]), and the error names the tuple method.

use super::{
    finish, substitute_equalities, LiftedHint, Projection, ProjectionError, ProjectionStats,
};
use crate::polytope::canonical::primitive;
use crate::polytope::hrep::{HPolytope, Inequality};
use crate::polytope::redundancy::{remove_redundancy_hinted, RedundancyOutcome};

/// The most candidate rows one elimination step may produce (see the module documentation).
/// Random polytopes of the tests and the cube-like inputs stay far below it.
pub const CANDIDATE_LIMIT: usize = 600;

/// The rows obtained by eliminating `v` from `rows`: those not involving it, and every
/// positive combination of a row with a positive and a row with a negative coefficient.
pub fn eliminate_variable(rows: &[Inequality], v: usize) -> (Vec<Inequality>, usize) {
    let mut out = Vec::new();
    let mut pos = Vec::new();
    let mut neg = Vec::new();
    for row in rows {
        let c = &row.coeffs[v];
        if c.is_positive() {
            pos.push(row);
        } else if c.is_negative() {
            neg.push(row);
        } else {
            out.push(row.clone());
        }
    }
    for p in &pos {
        for n in &neg {
            // (-c_n) * p + c_p * n has coefficient 0 in v; both factors are positive.
            let fp = -n.coeffs[v].clone();
            let fnn = p.coeffs[v].clone();
            let coeffs = p
                .coeffs
                .iter()
                .zip(&n.coeffs)
                .map(|(a, b)| &fp * a + &fnn * b)
                .collect();
            let rhs = &fp * &p.rhs + &fnn * &n.rhs;
            let mut row = primitive(&Inequality::new(coeffs, rhs));
            row.coeffs[v] = crate::num::Q::zero();
            out.push(row);
        }
    }
    (out, pos.len() * neg.len())
}

/// The number of rows [`eliminate_variable`] returns: those without `v`, and one per
/// pair of a positive and a negative coefficient.
fn candidate_count(rows: &[Inequality], v: usize) -> usize {
    let without = rows.iter().filter(|r| r.coeffs[v].is_zero()).count();
    without + product_size(rows, v)
}

fn product_size(rows: &[Inequality], v: usize) -> usize {
    let pos = rows.iter().filter(|r| r.coeffs[v].is_positive()).count();
    let neg = rows.iter().filter(|r| r.coeffs[v].is_negative()).count();
    pos * neg
}

/// See the module documentation.
pub fn project(p: &HPolytope, eliminate: &[usize]) -> Result<Projection, ProjectionError> {
    let mut stats = ProjectionStats::default();
    let mut current = p.clone();
    let mut remaining: Vec<usize> = eliminate.to_vec();
    remaining.sort_unstable();
    while !remaining.is_empty() {
        // Equalities first.
        if let Some(&v) = remaining
            .iter()
            .find(|&&v| current.equalities.iter().any(|e| e.involves(v)))
        {
            current = substitute_equalities(&current, &[v]);
            remaining.retain(|&u| u != v);
            continue;
        }
        let Some(&v) = remaining
            .iter()
            .min_by_key(|&&v| (product_size(&current.inequalities, v), v))
        else {
            break;
        };
        let candidates = candidate_count(&current.inequalities, v);
        if candidates > CANDIDATE_LIMIT {
            return Err(ProjectionError::TooManyCandidates {
                variable: v,
                step: eliminate.len() - remaining.len() + 1,
                candidates,
            });
        }
        let (rows, pairs) = eliminate_variable(&current.inequalities, v);
        stats.tuples_checked += pairs;
        stats.candidates += rows.len();
        remaining.retain(|&u| u != v);
        let next = HPolytope {
            dim: current.dim,
            inequalities: rows,
            equalities: current.equalities.clone(),
        };
        let hint = LiftedHint::new(p, &[]);
        current = match remove_redundancy_hinted(&next, &|row: &Inequality| hint.maximizer(row))? {
            RedundancyOutcome::Empty { .. } => {
                let polytope = super::empty_polytope(p.dim - eliminate.len());
                return Ok(Projection { polytope, stats });
            }
            RedundancyOutcome::NonEmpty(r) => r.minimal,
        };
    }
    let polytope = finish(p, current.inequalities, current.equalities, eliminate)?;
    Ok(Projection { polytope, stats })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::polytope::projection::{project as project_any, Method, ProjectionError};

    #[test]
    fn a_step_past_the_candidate_limit_is_refused_before_its_lps() {
        // 26 rows `y + i x <= i^2` and 26 rows `-y + i x <= i^2`: eliminating y pairs
        // them into 676 candidates.
        let mut rows = Vec::new();
        for i in 0..26i64 {
            rows.push(Inequality::from_ints(&[i, 1], i * i + 1));
            rows.push(Inequality::from_ints(&[i, -1], i * i + 1));
        }
        let p = HPolytope::from_inequalities(2, rows);
        match project_any(&p, &[1], Method::FourierMotzkin) {
            Err(ProjectionError::TooManyCandidates {
                variable: 1,
                step: 1,
                candidates: 676,
            }) => {}
            other => panic!("expected the candidate limit, got {other:?}"),
        }
    }

    #[test]
    fn triangle_onto_an_axis() {
        // x >= 0, y >= 0, x + y <= 1: eliminating y gives 0 <= x <= 1.
        let p = HPolytope::from_inequalities(
            2,
            vec![
                Inequality::from_ints(&[-1, 0], 0),
                Inequality::from_ints(&[0, -1], 0),
                Inequality::from_ints(&[1, 1], 1),
            ],
        );
        let r = project_any(&p, &[1], Method::FourierMotzkin).unwrap();
        assert_eq!(
            r.polytope.inequalities,
            vec![
                Inequality::from_ints(&[-1], 0),
                Inequality::from_ints(&[1], 1)
            ]
        );
    }
}
