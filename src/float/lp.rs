//! The float path: the same LP solved in `f64` by good_lp's minilp backend (microlp).
//!
//! It serves two purposes, both outside every exact decision: as the float LP other modules
//! compare against ([`solve_float`]), and as a *hint* ([`basis_hint`]): the rows tight at the
//! float optimum, which the exact simplex tries as its starting basis. A wrong hint costs
//! Phase 1 pivots, never correctness: the exact path re-derives everything over Q.

use crate::lp::inequality::{maximize_inequalities_from, LpRow};
use crate::lp::problem::{LinearProgram, LpOutcome, Relation, Sense};
use crate::lp::simplex::solve_from;
use good_lp::{
    microlp, variable, Expression, ProblemVariables, Solution, SolverModel, WithTimeLimit,
};

/// What the float solver concluded.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FloatStatus {
    Optimal,
    Infeasible,
    Unbounded,
}

/// A float answer: `x` and `value` are meaningful only for [`FloatStatus::Optimal`]
/// (empty and NaN otherwise).
#[derive(Clone, Debug, PartialEq)]
pub struct FloatSolution {
    pub status: FloatStatus,
    pub x: Vec<f64>,
    pub value: f64,
}

/// A proposed starting basis: indices of rows believed tight at the optimum, most tight
/// first (in the multiplier layout of [`crate::lp`] for general problems, row indices for the
/// inequality form).
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct BasisHint {
    pub rows: Vec<usize>,
}

/// A problem in float form: rows `coeffs (rel) rhs` and bounds.
pub(crate) struct FloatLp {
    pub(crate) maximize: bool,
    pub(crate) objective: Vec<f64>,
    pub(crate) rows: Vec<(Vec<f64>, Relation, f64)>,
    pub(crate) lower: Vec<Option<f64>>,
    pub(crate) upper: Vec<Option<f64>>,
}

/// The float solver's time budget per LP, for every microlp solve in the crate. microlp can
/// cycle on degenerate LPs (a random case of `tests/lp_hint.rs` ran for over 13 minutes);
/// out of time it gives no answer, which as a hint only means the exact simplex starts from
/// its own basis, and in the float implementations is reported as a failed float solve. Our
/// LPs take it well under a second.
pub const FLOAT_TIME_LIMIT_SECONDS: f64 = 10.0;

impl FloatLp {
    /// The float optimum, or `None` when the solver fails (or panics) or runs out of time.
    fn solve(&self) -> Option<FloatSolution> {
        self.solve_within(FLOAT_TIME_LIMIT_SECONDS)
    }

    /// [`Self::solve`] with a time budget of `seconds`.
    pub(crate) fn solve_within(&self, seconds: f64) -> Option<FloatSolution> {
        let mut vars = ProblemVariables::new();
        let xs: Vec<good_lp::Variable> = (0..self.objective.len())
            .map(|j| {
                let mut def = variable();
                if let Some(l) = self.lower[j] {
                    def = def.min(l);
                }
                if let Some(u) = self.upper[j] {
                    def = def.max(u);
                }
                vars.add(def)
            })
            .collect();
        let linear = |coeffs: &[f64]| {
            let mut e = Expression::with_capacity(coeffs.len());
            for (a, x) in coeffs.iter().zip(&xs) {
                if *a != 0.0 {
                    e.add_mul(*a, *x);
                }
            }
            e
        };
        let objective = linear(&self.objective);
        let unsolved = if self.maximize {
            vars.maximise(objective)
        } else {
            vars.minimise(objective)
        };
        let mut model = unsolved.using(microlp).with_time_limit(seconds);
        for (coeffs, relation, rhs) in &self.rows {
            let e = linear(coeffs);
            model = model.with(match relation {
                Relation::LessEq => e.leq(*rhs),
                Relation::GreaterEq => e.geq(*rhs),
                Relation::Equal => e.eq(*rhs),
            });
        }
        match super::plan::guarded_solve(|| model.solve())? {
            Ok(solution) => {
                let x: Vec<f64> = xs.iter().map(|v| solution.value(*v)).collect();
                let value = self.objective.iter().zip(&x).map(|(c, v)| c * v).sum();
                Some(FloatSolution {
                    status: FloatStatus::Optimal,
                    x,
                    value,
                })
            }
            Err(good_lp::ResolutionError::Infeasible) => Some(failed(FloatStatus::Infeasible)),
            Err(good_lp::ResolutionError::Unbounded) => Some(failed(FloatStatus::Unbounded)),
            Err(_) => None,
        }
    }
}

fn failed(status: FloatStatus) -> FloatSolution {
    FloatSolution {
        status,
        x: Vec::new(),
        value: f64::NAN,
    }
}

fn floats(v: &[crate::num::Q]) -> Vec<f64> {
    v.iter().map(crate::num::Q::to_f64).collect()
}

fn float_lp(lp: &LinearProgram) -> FloatLp {
    FloatLp {
        maximize: lp.sense == Sense::Maximize,
        objective: floats(&lp.objective),
        rows: lp
            .constraints
            .iter()
            .map(|c| (floats(&c.coeffs), c.relation, c.rhs.to_f64()))
            .collect(),
        lower: lp
            .lower
            .iter()
            .map(|b| b.as_ref().map(|q| q.to_f64()))
            .collect(),
        upper: lp
            .upper
            .iter()
            .map(|b| b.as_ref().map(|q| q.to_f64()))
            .collect(),
    }
}

fn float_inequalities<R: LpRow>(c: &[crate::num::Q], rows: &[R]) -> FloatLp {
    FloatLp {
        maximize: true,
        objective: floats(c),
        rows: rows
            .iter()
            .map(|r| (floats(r.coeffs()), Relation::LessEq, r.rhs().to_f64()))
            .collect(),
        lower: vec![None; c.len()],
        upper: vec![None; c.len()],
    }
}

/// Solves `lp` in floating point (minilp). `None` when the float solver fails outright.
pub fn solve_float(lp: &LinearProgram) -> Option<FloatSolution> {
    float_lp(lp).solve()
}

/// Solves `max c . x` s.t. `row.coeffs . x <= row.rhs` in floating point (minilp).
pub fn maximize_inequalities_float<R: LpRow>(
    c: &[crate::num::Q],
    rows: &[R],
) -> Option<FloatSolution> {
    float_inequalities(c, rows).solve()
}

/// Indices of the rows `items` whose float residual at `x` is small, tightest first.
fn tight_rows(items: &[(usize, Vec<f64>, f64)], x: &[f64]) -> Vec<usize> {
    let mut scored: Vec<(f64, usize)> = items
        .iter()
        .filter_map(|(index, coeffs, rhs)| {
            let lhs: f64 = coeffs.iter().zip(x).map(|(a, v)| a * v).sum();
            let scale: f64 = 1.0
                + rhs.abs()
                + coeffs
                    .iter()
                    .zip(x)
                    .map(|(a, v)| (a * v).abs())
                    .sum::<f64>();
            let residual = (rhs - lhs).abs() / scale;
            (residual <= 1e-7).then_some((residual, *index))
        })
        .collect();
    scored.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    scored.into_iter().map(|(_, i)| i).collect()
}

/// The rows tight at the float optimum of `lp` (layout indices), or `None` when the float
/// solver finds no optimum.
pub fn basis_hint(lp: &LinearProgram) -> Option<BasisHint> {
    let float = float_lp(lp);
    let solution = float.solve()?;
    if solution.status != FloatStatus::Optimal {
        return None;
    }
    let n = lp.num_vars;
    let m = lp.constraints.len();
    let mut items: Vec<(usize, Vec<f64>, f64)> = float
        .rows
        .iter()
        .enumerate()
        .map(|(i, (c, _, r))| (i, c.clone(), *r))
        .collect();
    for j in 0..n {
        let mut e = vec![0.0; n];
        e[j] = 1.0;
        if let Some(l) = float.lower[j] {
            items.push((m + j, e.clone(), l));
        }
        if let Some(u) = float.upper[j] {
            items.push((m + n + j, e, u));
        }
    }
    Some(BasisHint {
        rows: tight_rows(&items, &solution.x),
    })
}

/// The rows tight at the float optimum of the inequality form (row indices).
pub fn inequality_basis_hint<R: LpRow>(c: &[crate::num::Q], rows: &[R]) -> Option<BasisHint> {
    let float = float_inequalities(c, rows);
    let solution = float.solve()?;
    if solution.status != FloatStatus::Optimal {
        return None;
    }
    let items: Vec<(usize, Vec<f64>, f64)> = float
        .rows
        .into_iter()
        .enumerate()
        .map(|(i, (c, _, r))| (i, c, r))
        .collect();
    Some(BasisHint {
        rows: tight_rows(&items, &solution.x),
    })
}

/// Solves `lp` exactly, starting from the basis `hint` proposes where it is one.
pub fn solve_with_hint(lp: &LinearProgram, hint: &BasisHint) -> LpOutcome {
    solve_from(lp, &hint.rows)
}

/// Solves `lp` exactly after asking the float solver for a starting basis.
pub fn solve_hinted(lp: &LinearProgram) -> LpOutcome {
    let hint = basis_hint(lp).unwrap_or_default();
    solve_with_hint(lp, &hint)
}

/// [`super::maximize_inequalities`] after asking the float solver for a starting basis.
pub fn maximize_inequalities_hinted<R: LpRow>(c: &[crate::num::Q], rows: &[R]) -> LpOutcome {
    let hint = inequality_basis_hint(c, rows).unwrap_or_default();
    maximize_inequalities_from(c, rows, &hint.rows)
}
