//! The inequality form `maximise c . x subject to a_k . x <= b_k`, `x` free: the common
//! form of the callers (redundancy removal, projection, the region LP) and the form every
//! general problem is reduced to.
//!
//! Rows are scaled to primitive integer rows and zero rows are settled directly; rows of
//! rank below `n` need no special care (the core keeps free directions as virtual rows).
//! Certificates come back in the caller's scaling, one multiplier per row.

use super::core::{self, CoreOutcome, System};
use super::problem::{FarkasCertificate, LpOutcome, OptimalSolution, UnboundedRay};
use crate::linalg::dot;
use crate::linalg::integer::integer_row;
use crate::num::Q;
use crate::polytope::Inequality;
use num_traits::Zero;

/// A row `coeffs . x <= rhs` of an inequality-form LP.
pub trait LpRow {
    fn coeffs(&self) -> &[Q];
    fn rhs(&self) -> &Q;
}

impl LpRow for (Vec<Q>, Q) {
    fn coeffs(&self) -> &[Q] {
        &self.0
    }
    fn rhs(&self) -> &Q {
        &self.1
    }
}

impl LpRow for Inequality {
    fn coeffs(&self) -> &[Q] {
        &self.coeffs
    }
    fn rhs(&self) -> &Q {
        &self.rhs
    }
}

/// Maximises `c . x` subject to `row.coeffs . x <= row.rhs` for every row, `x` free.
///
/// Certificates: `Optimal.duals[k] >= 0` with `sum_k duals[k] coeffs_k = c` and
/// `sum_k duals[k] rhs_k = value`; `Infeasible.multipliers[k] >= 0` with
/// `sum_k y_k coeffs_k = 0` and `sum_k y_k rhs_k < 0`; `Unbounded`: a feasible `x` and a
/// `ray` with `coeffs_k . ray <= 0` for every row and `c . ray > 0`. Coefficients missing
/// from a short row count as zero, extra ones are ignored (`verify` rejects such rows).
pub fn maximize_inequalities<R: LpRow>(c: &[Q], rows: &[R]) -> LpOutcome {
    maximize_inequalities_from(c, rows, &[])
}

/// [`maximize_inequalities`], starting from the rows `basis` (indices into `rows`) where they
/// are independent; they are completed to a basis and Phase 1 repairs infeasibility, so a
/// wrong guess costs time, never correctness.
pub fn maximize_inequalities_from<R: LpRow>(c: &[Q], rows: &[R], basis: &[usize]) -> LpOutcome {
    let n = c.len();
    let m = rows.len();
    let mut sys_rows = Vec::with_capacity(m);
    let mut sys_rhs = Vec::with_capacity(m);
    // origin[i] = (row index, scale): system row i is scale * (row).
    let mut origin: Vec<(usize, Q)> = Vec::with_capacity(m);
    let mut position = vec![None; m];
    for (k, row) in rows.iter().enumerate() {
        let mut full: Vec<Q> = (0..n)
            .map(|j| row.coeffs().get(j).cloned().unwrap_or_else(Q::zero))
            .collect();
        full.push(row.rhs().clone());
        let (mut ints, scale) = integer_row(&full);
        let b = ints.pop().unwrap_or_default();
        if ints.iter().all(Zero::is_zero) {
            if row.rhs().is_negative() {
                // 0 <= rhs < 0: the row alone is contradictory.
                let mut multipliers = vec![Q::zero(); m];
                multipliers[k] = Q::one();
                return LpOutcome::Infeasible(FarkasCertificate { multipliers });
            }
            continue;
        }
        position[k] = Some(sys_rows.len());
        sys_rows.push(ints);
        sys_rhs.push(b);
        origin.push((k, scale));
    }
    let real_rows = sys_rows.len();
    let sys = System::new(n, sys_rows, sys_rhs);
    let (c_int, c_scale) = integer_row(c);
    let preferred: Vec<usize> = basis
        .iter()
        .filter_map(|&k| position.get(k).copied().flatten())
        .collect();

    let outcome = core::maximize(&sys, &c_int, &preferred);
    let to_row_multipliers = |list: Vec<(usize, Q)>, divide: &Q| {
        let mut out = vec![Q::zero(); m];
        for (i, y) in list {
            if i < real_rows {
                let (k, scale) = &origin[i];
                out[*k] += y * scale / divide;
            }
        }
        out
    };
    match outcome {
        CoreOutcome::Infeasible { multipliers } => LpOutcome::Infeasible(FarkasCertificate {
            multipliers: to_row_multipliers(multipliers, &Q::one()),
        }),
        CoreOutcome::Unbounded { x, ray } => LpOutcome::Unbounded(UnboundedRay {
            x,
            ray: ray.into_iter().map(Q::from_bigint).collect(),
        }),
        CoreOutcome::Optimal { x, duals } => {
            let value = dot(c, &x);
            LpOutcome::Optimal(OptimalSolution {
                x,
                value,
                duals: to_row_multipliers(duals, &c_scale),
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(a: &[i64], b: i64) -> (Vec<Q>, Q) {
        (a.iter().map(|&x| Q::from_int(x)).collect(), Q::from_int(b))
    }

    fn qs(v: &[i64]) -> Vec<Q> {
        v.iter().map(|&x| Q::from_int(x)).collect()
    }

    #[test]
    fn square_by_hand() {
        // max x + y on [0, 1]^2 (written as four rows): optimum 2 at (1, 1).
        let rows = [
            row(&[1, 0], 1),
            row(&[0, 1], 1),
            row(&[-1, 0], 0),
            row(&[0, -1], 0),
        ];
        match maximize_inequalities(&qs(&[1, 1]), &rows) {
            LpOutcome::Optimal(s) => {
                assert_eq!(s.x, qs(&[1, 1]));
                assert_eq!(s.value, Q::from_int(2));
                assert_eq!(s.duals, qs(&[1, 1, 0, 0]));
            }
            other => panic!("expected optimal, got {other:?}"),
        }
    }

    #[test]
    fn infeasible_by_hand() {
        // x <= 1 and x >= 2: 1 * (x <= 1) + 1 * (-x <= -2) gives 0 <= -1.
        let rows = [row(&[1], 1), row(&[-1], -2)];
        match maximize_inequalities(&qs(&[1]), &rows) {
            LpOutcome::Infeasible(f) => assert_eq!(f.multipliers, qs(&[1, 1])),
            other => panic!("expected infeasible, got {other:?}"),
        }
    }

    #[test]
    fn unbounded_and_lineality_by_hand() {
        // max y subject to x <= 1: y is unconstrained (the rows have rank 1 < 2).
        let rows = [row(&[1, 0], 1)];
        match maximize_inequalities(&qs(&[0, 1]), &rows) {
            LpOutcome::Unbounded(u) => {
                assert!(dot(&u.x, &qs(&[1, 0])) <= Q::one());
                assert_eq!(u.ray, qs(&[0, 1]));
            }
            other => panic!("expected unbounded, got {other:?}"),
        }
        // max x subject to x <= 1: optimum 1 (y is free and irrelevant).
        match maximize_inequalities(&qs(&[1, 0]), &rows) {
            LpOutcome::Optimal(s) => {
                assert_eq!(s.value, Q::one());
                assert_eq!(s.duals, qs(&[1]));
            }
            other => panic!("expected optimal, got {other:?}"),
        }
        // max x - y subject to y >= x: unbounded along (1, 1)? no: x - y <= 0, optimum 0.
        let rows = [row(&[1, -1], 0)];
        match maximize_inequalities(&qs(&[1, -1]), &rows) {
            LpOutcome::Optimal(s) => assert_eq!(s.value, Q::zero()),
            other => panic!("expected optimal, got {other:?}"),
        }
    }
}
