//! The certificate checker: a small, independent test that an [`LpOutcome`] is right.
//!
//! It uses only Q arithmetic on the problem as given (no solver code): for `Optimal`, primal
//! feasibility, dual sign conditions, `sum y_k g_k = c` and `c . x = sum y_k rhs_k = value`
//! (weak duality then makes both optimal); for `Infeasible`, the Farkas combination
//! `sum y_k g_k = 0` with `sum y_k rhs_k < 0` and the signs that make it a valid consequence;
//! for `Unbounded`, a feasible point and a ray in the recession cone that improves the
//! objective. The multiplier layout is the one documented in [`crate::lp`].

use super::problem::{LinearProgram, LpOutcome, Relation, Sense};
use crate::linalg::dot;
use crate::linalg::integer::CommonDenominator;
use crate::num::Q;
use std::fmt;

/// Why a certificate was rejected, naming the item that failed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CertificateError {
    /// A vector has the wrong number of entries (`what`: "x", "duals", a constraint, ...).
    WrongLength {
        what: String,
        expected: usize,
        found: usize,
    },
    /// The point violates a constraint (`row`, in the multiplier layout).
    Infeasible { row: usize },
    /// A multiplier has the wrong sign for its row, or is nonzero for an absent bound.
    MultiplierSign { row: usize, value: Box<Q> },
    /// `sum y_k g_k` differs from what it must be (`c` or `0`) in coordinate `var`.
    Combination {
        var: usize,
        found: Box<Q>,
        expected: Box<Q>,
    },
    /// The claimed value, the primal value `c . x` and the dual value disagree.
    Value {
        claimed: Box<Q>,
        primal: Box<Q>,
        dual: Box<Q>,
    },
    /// The Farkas combination gives `0 <= rhs` with `rhs` not negative.
    NotContradictory { rhs: Box<Q> },
    /// The ray leaves the recession cone at row `row`.
    RayLeaves { row: usize },
    /// The ray does not improve the objective (`c . ray` is `slope`).
    RayNotImproving { slope: Box<Q> },
}

impl fmt::Display for CertificateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CertificateError::WrongLength {
                what,
                expected,
                found,
            } => write!(f, "{what} has {found} entries, expected {expected}"),
            CertificateError::Infeasible { row } => {
                write!(f, "the point violates row {row}")
            }
            CertificateError::MultiplierSign { row, value } => {
                write!(f, "multiplier {value} of row {row} has the wrong sign")
            }
            CertificateError::Combination {
                var,
                found,
                expected,
            } => write!(
                f,
                "the multipliers combine to {found} in coordinate {var}, expected {expected}"
            ),
            CertificateError::Value {
                claimed,
                primal,
                dual,
            } => write!(
                f,
                "claimed value {claimed}, primal value {primal} and dual value {dual} differ"
            ),
            CertificateError::NotContradictory { rhs } => {
                write!(
                    f,
                    "the Farkas combination gives 0 <= {rhs}, not a contradiction"
                )
            }
            CertificateError::RayLeaves { row } => {
                write!(f, "the ray leaves the recession cone at row {row}")
            }
            CertificateError::RayNotImproving { slope } => {
                write!(f, "the ray changes the objective at rate {slope}")
            }
        }
    }
}

impl std::error::Error for CertificateError {}

/// One row of the multiplier layout: `coeffs . x (relation) rhs`, or an absent bound.
struct Row<'a> {
    coeffs: RowCoeffs<'a>,
    relation: Relation,
    rhs: Option<&'a Q>,
}

enum RowCoeffs<'a> {
    Dense(&'a [Q]),
    Unit(usize),
}

impl Row<'_> {
    fn dot(&self, x: &[Q]) -> Q {
        match self.coeffs {
            RowCoeffs::Dense(a) => dot(a, x),
            RowCoeffs::Unit(j) => x[j].clone(),
        }
    }

    fn add_scaled_to(&self, y: &Q, acc: &mut [Q]) {
        match self.coeffs {
            RowCoeffs::Dense(a) => {
                for (s, ai) in acc.iter_mut().zip(a) {
                    *s += y * ai;
                }
            }
            RowCoeffs::Unit(j) => acc[j] += y,
        }
    }

    /// Whether `lhs (relation) rhs` holds (absent bounds always hold).
    fn holds(&self, lhs: &Q, rhs: &Q) -> bool {
        match self.relation {
            Relation::LessEq => lhs <= rhs,
            Relation::GreaterEq => lhs >= rhs,
            Relation::Equal => lhs == rhs,
        }
    }

    /// Whether `lhs (relation) rhs` holds, given how `lhs` compares with `rhs`.
    fn relation_holds(&self, order: std::cmp::Ordering) -> bool {
        use std::cmp::Ordering::{Greater, Less};
        match self.relation {
            Relation::LessEq => order != Greater,
            Relation::GreaterEq => order != Less,
            Relation::Equal => order.is_eq(),
        }
    }

    /// Whether `y` may multiply this row in a `<=`-combination (`y (coeffs . x) <= y rhs`).
    fn sign_ok(&self, y: &Q) -> bool {
        if self.rhs.is_none() {
            return y.is_zero();
        }
        match self.relation {
            Relation::LessEq => !y.is_negative(),
            Relation::GreaterEq => !y.is_positive(),
            Relation::Equal => true,
        }
    }
}

/// The rows of the layout: constraints, then lower bounds, then upper bounds.
fn layout(lp: &LinearProgram) -> Result<Vec<Row<'_>>, CertificateError> {
    let n = lp.num_vars;
    for (what, len) in [
        ("objective".to_string(), lp.objective.len()),
        ("lower bounds".to_string(), lp.lower.len()),
        ("upper bounds".to_string(), lp.upper.len()),
    ] {
        check_len(what, n, len)?;
    }
    let mut rows = Vec::new();
    for (i, c) in lp.constraints.iter().enumerate() {
        check_len(format!("constraint {i}"), n, c.coeffs.len())?;
        rows.push(Row {
            coeffs: RowCoeffs::Dense(&c.coeffs),
            relation: c.relation,
            rhs: Some(&c.rhs),
        });
    }
    for (j, l) in lp.lower.iter().enumerate() {
        rows.push(Row {
            coeffs: RowCoeffs::Unit(j),
            relation: Relation::GreaterEq,
            rhs: l.as_ref(),
        });
    }
    for (j, u) in lp.upper.iter().enumerate() {
        rows.push(Row {
            coeffs: RowCoeffs::Unit(j),
            relation: Relation::LessEq,
            rhs: u.as_ref(),
        });
    }
    Ok(rows)
}

fn check_len(what: String, expected: usize, found: usize) -> Result<(), CertificateError> {
    if expected == found {
        Ok(())
    } else {
        Err(CertificateError::WrongLength {
            what,
            expected,
            found,
        })
    }
}

fn check_feasible(rows: &[Row<'_>], x: &[Q]) -> Result<(), CertificateError> {
    let point = CommonDenominator::of(x);
    for (i, row) in rows.iter().enumerate() {
        if let Some(rhs) = row.rhs {
            let order = match row.coeffs {
                RowCoeffs::Dense(a) => point.compare(a, rhs),
                RowCoeffs::Unit(j) => x[j].cmp(rhs),
            };
            if !row.relation_holds(order) {
                return Err(CertificateError::Infeasible { row: i });
            }
        }
    }
    Ok(())
}

/// Checks the signs and returns `(sum y_k g_k, sum y_k rhs_k)`.
fn combine(rows: &[Row<'_>], y: &[Q], n: usize) -> Result<(Vec<Q>, Q), CertificateError> {
    check_len("multipliers".to_string(), rows.len(), y.len())?;
    let mut acc = vec![Q::zero(); n];
    let mut rhs = Q::zero();
    for (i, (row, yi)) in rows.iter().zip(y).enumerate() {
        if !row.sign_ok(yi) {
            return Err(CertificateError::MultiplierSign {
                row: i,
                value: Box::new(yi.clone()),
            });
        }
        if yi.is_zero() {
            continue;
        }
        if let Some(b) = row.rhs {
            row.add_scaled_to(yi, &mut acc);
            rhs += yi * b;
        }
    }
    Ok((acc, rhs))
}

fn check_equal(found: &[Q], expected: &[Q]) -> Result<(), CertificateError> {
    for (var, (f, e)) in found.iter().zip(expected).enumerate() {
        if f != e {
            return Err(CertificateError::Combination {
                var,
                found: Box::new(f.clone()),
                expected: Box::new(e.clone()),
            });
        }
    }
    Ok(())
}

/// Checks the certificate in `outcome` against `lp`.
pub fn verify(lp: &LinearProgram, outcome: &LpOutcome) -> Result<(), CertificateError> {
    let n = lp.num_vars;
    let rows = layout(lp)?;
    match outcome {
        LpOutcome::Optimal(s) => {
            check_len("x".to_string(), n, s.x.len())?;
            check_feasible(&rows, &s.x)?;
            // For a minimum, -c is maximised: the signs flip.
            let flip = lp.sense == Sense::Minimize;
            let y: Vec<Q> = if flip {
                s.duals.iter().map(|v| -v).collect()
            } else {
                s.duals.clone()
            };
            let (combination, dual_value) = combine(&rows, &y, n)?;
            let target: Vec<Q> = if flip {
                lp.objective.iter().map(|v| -v).collect()
            } else {
                lp.objective.clone()
            };
            check_equal(&combination, &target)?;
            let primal = dot(&lp.objective, &s.x);
            let dual = if flip { -dual_value } else { dual_value };
            if primal != s.value || dual != s.value {
                return Err(CertificateError::Value {
                    claimed: Box::new(s.value.clone()),
                    primal: Box::new(primal),
                    dual: Box::new(dual),
                });
            }
            Ok(())
        }
        LpOutcome::Infeasible(f) => {
            let (combination, rhs) = combine(&rows, &f.multipliers, n)?;
            check_equal(&combination, &vec![Q::zero(); n])?;
            if !rhs.is_negative() {
                return Err(CertificateError::NotContradictory { rhs: Box::new(rhs) });
            }
            Ok(())
        }
        LpOutcome::Unbounded(u) => {
            check_len("x".to_string(), n, u.x.len())?;
            check_len("ray".to_string(), n, u.ray.len())?;
            check_feasible(&rows, &u.x)?;
            for (i, row) in rows.iter().enumerate() {
                if row.rhs.is_some() && !row.holds(&row.dot(&u.ray), &Q::zero()) {
                    return Err(CertificateError::RayLeaves { row: i });
                }
            }
            let slope = dot(&lp.objective, &u.ray);
            let improving = match lp.sense {
                Sense::Maximize => slope.is_positive(),
                Sense::Minimize => slope.is_negative(),
            };
            if !improving {
                return Err(CertificateError::RayNotImproving {
                    slope: Box::new(slope),
                });
            }
            Ok(())
        }
    }
}

/// Checks an outcome of [`super::maximize_inequalities`]: the same problem as a
/// [`LinearProgram`] with `<=` rows and free variables, multipliers one per row.
pub fn verify_inequalities<R: super::LpRow>(
    c: &[Q],
    rows: &[R],
    outcome: &LpOutcome,
) -> Result<(), CertificateError> {
    let n = c.len();
    let mut lp = LinearProgram::new(n);
    lp.objective = c.to_vec();
    for (i, r) in rows.iter().enumerate() {
        check_len(format!("row {i}"), n, r.coeffs().len())?;
        lp.constraints.push(super::problem::Constraint {
            coeffs: r.coeffs().to_vec(),
            relation: Relation::LessEq,
            rhs: r.rhs().clone(),
        });
    }
    let padded = match outcome {
        LpOutcome::Optimal(s) => {
            let mut s = s.clone();
            check_len("duals".to_string(), rows.len(), s.duals.len())?;
            s.duals.extend(vec![Q::zero(); 2 * n]);
            LpOutcome::Optimal(s)
        }
        LpOutcome::Infeasible(f) => {
            let mut f = f.clone();
            check_len("multipliers".to_string(), rows.len(), f.multipliers.len())?;
            f.multipliers.extend(vec![Q::zero(); 2 * n]);
            LpOutcome::Infeasible(f)
        }
        LpOutcome::Unbounded(u) => LpOutcome::Unbounded(u.clone()),
    };
    verify(&lp, &padded)
}
