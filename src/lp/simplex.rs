//! General linear programs, reduced to the inequality form of [`super::inequality`].
//!
//! `a . x <= b` stays, `a . x >= b` becomes `-a . x <= -b`, `a . x == b` becomes both, a
//! bound `x_j >= l` becomes `-x_j <= -l` and `x_j <= u` stays; a minimum of `c . x` is
//! the negated maximum of `-c . x`. The multipliers are mapped back to the layout of
//! [`crate::lp`] (one per constraint, then one per lower bound, then one per upper bound).

use super::inequality::maximize_inequalities_from;
use super::problem::{
    FarkasCertificate, LinearProgram, LpOutcome, OptimalSolution, Relation, Sense,
};
use crate::linalg::dot;
use crate::num::Q;

/// The inequality form of a problem: rows `coeffs . x <= rhs`, and for each row the
/// multiplier (layout index) it came from with the sign it was multiplied by.
pub(crate) struct InequalityForm {
    pub rows: Vec<(Vec<Q>, Q)>,
    pub origin: Vec<(usize, bool)>,
    /// Where each layout index's first row is (for warm starts).
    pub first_row: Vec<Option<usize>>,
    pub objective: Vec<Q>,
}

impl InequalityForm {
    pub(crate) fn new(lp: &LinearProgram) -> InequalityForm {
        let n = lp.num_vars;
        let m = lp.constraints.len();
        let mut form = InequalityForm {
            rows: Vec::new(),
            origin: Vec::new(),
            first_row: vec![None; m + 2 * n],
            objective: (0..n)
                .map(|j| {
                    let c = lp.objective.get(j).cloned().unwrap_or_else(Q::zero);
                    match lp.sense {
                        Sense::Maximize => c,
                        Sense::Minimize => -c,
                    }
                })
                .collect(),
        };
        for (i, c) in lp.constraints.iter().enumerate() {
            let coeffs: Vec<Q> = (0..n)
                .map(|j| c.coeffs.get(j).cloned().unwrap_or_else(Q::zero))
                .collect();
            if matches!(c.relation, Relation::LessEq | Relation::Equal) {
                form.push(i, false, coeffs.clone(), c.rhs.clone());
            }
            if matches!(c.relation, Relation::GreaterEq | Relation::Equal) {
                form.push(i, true, coeffs, c.rhs.clone());
            }
        }
        for j in 0..n {
            if let Some(Some(l)) = lp.lower.get(j) {
                form.push(m + j, true, unit(n, j), l.clone());
            }
        }
        for j in 0..n {
            if let Some(Some(u)) = lp.upper.get(j) {
                form.push(m + n + j, false, unit(n, j), u.clone());
            }
        }
        form
    }

    fn push(&mut self, index: usize, negated: bool, coeffs: Vec<Q>, rhs: Q) {
        self.first_row[index].get_or_insert(self.rows.len());
        let row = if negated {
            (coeffs.iter().map(|v| -v).collect(), -rhs)
        } else {
            (coeffs, rhs)
        };
        self.rows.push(row);
        self.origin.push((index, negated));
    }

    /// Maps per-row multipliers `y` (of `sum y_k row_k`) to the layout, times `factor`.
    fn to_layout(&self, y: &[Q], layout_len: usize, factor: &Q) -> Vec<Q> {
        let mut out = vec![Q::zero(); layout_len];
        for ((index, negated), yk) in self.origin.iter().zip(y) {
            if yk.is_zero() {
                continue;
            }
            let v = yk * factor;
            if *negated {
                out[*index] -= v;
            } else {
                out[*index] += v;
            }
        }
        out
    }
}

fn unit(n: usize, j: usize) -> Vec<Q> {
    let mut v = vec![Q::zero(); n];
    v[j] = Q::one();
    v
}

/// Solves `lp` exactly. Every answer carries a certificate that [`super::verify`] accepts.
pub fn solve(lp: &LinearProgram) -> LpOutcome {
    solve_from(lp, &[])
}

/// [`solve`], starting from the rows in `basis` (indices in the multiplier layout of
/// [`crate::lp`]) where they form part of a basis. The certificate is checked either way;
/// a bad basis only costs time.
pub fn solve_from(lp: &LinearProgram, basis: &[usize]) -> LpOutcome {
    let form = InequalityForm::new(lp);
    let start: Vec<usize> = basis
        .iter()
        .filter_map(|&i| form.first_row.get(i).copied().flatten())
        .collect();
    let layout_len = lp.constraints.len() + 2 * lp.num_vars;
    match maximize_inequalities_from(&form.objective, &form.rows, &start) {
        LpOutcome::Optimal(s) => {
            let factor = match lp.sense {
                Sense::Maximize => Q::one(),
                Sense::Minimize => -Q::one(),
            };
            let duals = form.to_layout(&s.duals, layout_len, &factor);
            let value = dot(&lp.objective, &s.x);
            LpOutcome::Optimal(OptimalSolution {
                x: s.x,
                value,
                duals,
            })
        }
        LpOutcome::Infeasible(f) => LpOutcome::Infeasible(FarkasCertificate {
            multipliers: form.to_layout(&f.multipliers, layout_len, &Q::one()),
        }),
        LpOutcome::Unbounded(u) => LpOutcome::Unbounded(u),
    }
}
