//! An exact linear program over a system of inequalities in few variables:
//! maximise `c . x` subject to `A x <= b`, `E x = f`, with `x` free in Q^d.
//!
//! It is solved as its dual in standard form, `minimise b . y + f . w` subject to
//! `A^T y + E^T w = c`, `y >= 0`, by a revised simplex method whose basis has only `d`
//! columns (one per variable), so the cost of an iteration is linear in the number of rows.
//! Every pivot is exact; rows are scaled to primitive integers so that pricing is integer
//! arithmetic. Dantzig's rule is used until a run of degenerate pivots, then Bland's rule
//! (which cannot cycle) for the rest of the solve. The simplex multipliers of an optimal
//! basis are the optimal primal point.
//!
//! Every answer carries its certificate, in the original (unscaled) rows.

use super::gauss::primitive_scaling;
use super::hrep::Inequality;
use crate::num::Q;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};

/// The answer of [`maximize`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LpAnswer {
    /// `x` is feasible, `value = c . x`, and the dual `(y >= 0, w)` has
    /// `A^T y + E^T w = c`, `b . y + f . w = value`: `x` is optimal.
    Optimal {
        x: Vec<Q>,
        value: Q,
        y: Vec<Q>,
        w: Vec<Q>,
    },
    /// The dual `(y >= 0, w)` has `A^T y + E^T w = c` and `b . y + f . w = bound`, with
    /// `bound <= stop_at`: every feasible `x` has `c . x <= bound` (the solve stopped early).
    BoundReached { y: Vec<Q>, w: Vec<Q>, bound: Q },
    /// `A z <= 0`, `E z = 0`, `c . z > 0`: `c . x` is unbounded on the feasible set if it is
    /// not empty (feasibility is not decided by this answer).
    Ray { z: Vec<Q> },
    /// `y >= 0`, `A^T y + E^T w = 0`, `b . y + f . w < 0`: no `x` is feasible (Farkas).
    Infeasible { y: Vec<Q>, w: Vec<Q> },
}

/// A row `a . x <= b` scaled by a positive factor to primitive integers, prepared once
/// for many LPs: the original row is `(a, b) / scale`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct IntRow {
    pub a: Vec<BigInt>,
    pub b: BigInt,
    pub scale: Q,
}

impl IntRow {
    /// The primitive integer form of `row`.
    pub fn new(row: &Inequality) -> IntRow {
        let mut values: Vec<Q> = row.coeffs.clone();
        values.push(row.rhs.clone());
        let (scale, mut ints) = primitive_scaling(&values);
        let b = ints.pop().unwrap_or_default();
        IntRow { a: ints, b, scale }
    }
}

/// A column of the dual: a row (or `+-` an equality), in integers.
struct Column<'a> {
    row: Option<&'a IntRow>,
    negate: bool,
    kind: ColumnKind,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum ColumnKind {
    Row(usize),
    EqualityPlus(usize),
    EqualityMinus(usize),
    /// The artificial column `sign * e_r` of phase one.
    Artificial(usize, i8),
}

/// The revised simplex, fraction-free: the basis inverse is kept as `adj / det` with an
/// integer adjugate, and the basic solution as `ybar / det`; every update divides exactly.
struct Simplex<'a> {
    d: usize,
    columns: Vec<Column<'a>>,
    basis: Vec<usize>,
    in_basis: Vec<bool>,
    det: BigInt,
    adj: Vec<Vec<BigInt>>,
    ybar: Vec<BigInt>,
    /// The objective scaled to integers: `c_int = c * c_scale`.
    c_scale: Q,
    phase_one: bool,
    bland: bool,
    degenerate_run: usize,
}

/// Consecutive degenerate pivots after which Bland's rule takes over.
const DEGENERATE_LIMIT: usize = 40;

impl<'a> Simplex<'a> {
    fn new(rows: &[&'a IntRow], equalities: &[&'a IntRow], objective: &[Q]) -> Simplex<'a> {
        let d = objective.len();
        let mut columns = Vec::with_capacity(rows.len() + 2 * equalities.len() + d);
        for (j, row) in rows.iter().enumerate() {
            columns.push(Column {
                row: Some(row),
                negate: false,
                kind: ColumnKind::Row(j),
            });
        }
        for (k, eq) in equalities.iter().enumerate() {
            columns.push(Column {
                row: Some(eq),
                negate: false,
                kind: ColumnKind::EqualityPlus(k),
            });
            columns.push(Column {
                row: Some(eq),
                negate: true,
                kind: ColumnKind::EqualityMinus(k),
            });
        }
        let (c_scale, c_int) = scale_to_integers(objective);
        let mut basis = Vec::with_capacity(d);
        let mut adj = vec![vec![BigInt::zero(); d]; d];
        let mut ybar = Vec::with_capacity(d);
        let mut det = BigInt::one();
        let signs: Vec<i8> = c_int
            .iter()
            .map(|c| if c.is_negative() { -1 } else { 1 })
            .collect();
        for &s in &signs {
            if s < 0 {
                det = -det;
            }
        }
        for (r, c) in c_int.iter().enumerate() {
            // B = diag(signs), B^-1 = B, adj = det * B.
            adj[r][r] = &det * BigInt::from(signs[r]);
            basis.push(columns.len());
            ybar.push(&det * c.abs());
            columns.push(Column {
                row: None,
                negate: false,
                kind: ColumnKind::Artificial(r, signs[r]),
            });
        }
        let mut in_basis = vec![false; columns.len()];
        for &b in &basis {
            in_basis[b] = true;
        }
        Simplex {
            d,
            columns,
            basis,
            in_basis,
            det,
            adj,
            ybar,
            c_scale,
            phase_one: true,
            bland: false,
            degenerate_run: 0,
        }
    }

    /// Entry `i` of column `j`.
    fn entry(&self, j: usize, i: usize) -> BigInt {
        let col = &self.columns[j];
        match (col.row, col.kind) {
            (_, ColumnKind::Artificial(r, s)) => {
                if r == i {
                    BigInt::from(s)
                } else {
                    BigInt::zero()
                }
            }
            (Some(row), _) => {
                if col.negate {
                    -row.a[i].clone()
                } else {
                    row.a[i].clone()
                }
            }
            (None, _) => BigInt::zero(),
        }
    }

    /// The cost of a column in the current phase.
    fn cost(&self, j: usize) -> BigInt {
        let col = &self.columns[j];
        match (self.phase_one, col.kind, col.row) {
            (true, ColumnKind::Artificial(..), _) => BigInt::one(),
            (true, _, _) | (false, ColumnKind::Artificial(..), _) | (false, _, None) => {
                BigInt::zero()
            }
            (false, _, Some(row)) => {
                if col.negate {
                    -row.b.clone()
                } else {
                    row.b.clone()
                }
            }
        }
    }

    /// `det * pi` where `pi = c_B^T B^-1` are the simplex multipliers.
    fn multipliers(&self) -> Vec<BigInt> {
        let costs: Vec<BigInt> = self.basis.iter().map(|&j| self.cost(j)).collect();
        (0..self.d)
            .map(|i| {
                costs
                    .iter()
                    .zip(&self.adj)
                    .filter(|(c, _)| !c.is_zero())
                    .map(|(c, row)| c * &row[i])
                    .sum()
            })
            .collect()
    }

    /// `det * (c_B . y_B)`, the scaled objective value.
    fn value_times_det(&self) -> BigInt {
        self.basis
            .iter()
            .zip(&self.ybar)
            .map(|(&j, y)| self.cost(j) * y)
            .sum()
    }

    /// The objective value of the original problem.
    fn value(&self) -> Q {
        let v = Q::from_bigints(self.value_times_det(), self.det.clone()).unwrap_or_else(Q::zero);
        &v / &self.c_scale
    }

    /// The entering column (negative reduced cost), if any.
    fn price(&self, pibar: &[BigInt]) -> Option<usize> {
        let positive_det = self.det.is_positive();
        let mut best: Option<(usize, BigInt)> = None;
        for (j, col) in self.columns.iter().enumerate() {
            if self.in_basis[j] {
                continue;
            }
            let Some(row) = col.row else { continue };
            // det * reduced cost = cost * det - pibar . a
            let mut reduced = if self.phase_one {
                BigInt::zero()
            } else {
                &row.b * &self.det
            };
            for (a, pv) in row.a.iter().zip(pibar) {
                if !a.is_zero() && !pv.is_zero() {
                    reduced -= a * pv;
                }
            }
            if col.negate {
                reduced = -reduced;
            }
            if !positive_det {
                reduced = -reduced;
            }
            if !reduced.is_negative() {
                continue;
            }
            if self.bland {
                return Some(j);
            }
            if best.as_ref().is_none_or(|(_, r)| reduced < *r) {
                best = Some((j, reduced));
            }
        }
        best.map(|(j, _)| j)
    }

    /// `det * B^-1 a_j`.
    fn direction(&self, j: usize) -> Vec<BigInt> {
        let a: Vec<BigInt> = (0..self.d).map(|i| self.entry(j, i)).collect();
        self.adj
            .iter()
            .map(|row| {
                row.iter()
                    .zip(&a)
                    .filter(|(_, x)| !x.is_zero())
                    .map(|(b, x)| b * x)
                    .sum()
            })
            .collect()
    }

    /// The leaving basis position for direction `ubar = det * u`, or `None` if unbounded.
    fn ratio_test(&self, ubar: &[BigInt]) -> Option<usize> {
        let positive_det = self.det.is_positive();
        // u_r > 0 iff ubar_r and det have the same sign; ratio y_r / u_r = ybar_r / ubar_r.
        let mut best: Option<(usize, BigInt, BigInt)> = None;
        for (r, ur) in ubar.iter().enumerate() {
            let artificial = matches!(self.columns[self.basis[r]].kind, ColumnKind::Artificial(..));
            let (num, den) = if !self.phase_one && artificial && !ur.is_zero() {
                // An artificial variable at level zero must leave before it moves.
                (BigInt::zero(), BigInt::one())
            } else if ur.is_positive() == positive_det && !ur.is_zero() {
                (self.ybar[r].abs(), ur.abs())
            } else {
                continue;
            };
            let better = match &best {
                None => true,
                Some((br, bn, bd)) => {
                    let lhs = &num * bd;
                    let rhs = bn * &den;
                    lhs < rhs || (lhs == rhs && self.basis[r] < self.basis[*br])
                }
            };
            if better {
                best = Some((r, num, den));
            }
        }
        best.map(|(r, _, _)| r)
    }

    fn pivot(&mut self, r: usize, j: usize, ubar: &[BigInt]) {
        let ur = ubar[r].clone();
        if self.ybar[r].is_zero() {
            self.degenerate_run += 1;
            if self.degenerate_run > DEGENERATE_LIMIT {
                self.bland = true;
            }
        } else {
            self.degenerate_run = 0;
        }
        let pivot_row = self.adj[r].clone();
        let yr = self.ybar[r].clone();
        for (k, uk) in ubar.iter().enumerate() {
            if k == r {
                continue;
            }
            for (v, p) in self.adj[k].iter_mut().zip(&pivot_row) {
                *v = (&ur * &*v - uk * p) / &self.det;
            }
            self.ybar[k] = (&ur * &self.ybar[k] - uk * &yr) / &self.det;
        }
        self.det = ur;
        self.in_basis[self.basis[r]] = false;
        self.basis[r] = j;
        self.in_basis[j] = true;
    }

    /// `(y, w)` in the original rows from scaled column multipliers `bar / (det * c_scale)`.
    fn unscale(
        &self,
        entries: &[(usize, BigInt)],
        n_rows: usize,
        n_eqs: usize,
    ) -> (Vec<Q>, Vec<Q>) {
        let mut y = vec![Q::zero(); n_rows];
        let mut w = vec![Q::zero(); n_eqs];
        let denom = Q::from_bigint(self.det.clone()) * &self.c_scale;
        let inv = denom.recip().unwrap_or_else(Q::one);
        for (j, value) in entries {
            if value.is_zero() {
                continue;
            }
            let col = &self.columns[*j];
            let Some(row) = col.row else { continue };
            let v = Q::from_bigint(value.clone()) * &row.scale * &inv;
            match col.kind {
                ColumnKind::Row(i) => y[i] += v,
                ColumnKind::EqualityPlus(k) => w[k] += v,
                ColumnKind::EqualityMinus(k) => w[k] -= v,
                ColumnKind::Artificial(..) => {}
            }
        }
        (y, w)
    }

    fn basic_entries(&self) -> Vec<(usize, BigInt)> {
        self.basis
            .iter()
            .cloned()
            .zip(self.ybar.iter().cloned())
            .collect()
    }

    /// `pi = pibar / det` as rationals.
    fn point(&self, pibar: &[BigInt]) -> Vec<Q> {
        pibar
            .iter()
            .map(|p| Q::from_bigints(p.clone(), self.det.clone()).unwrap_or_else(Q::zero))
            .collect()
    }
}

/// `(s, v)` with `v = s * values` integers and `s > 0`.
fn scale_to_integers(values: &[Q]) -> (Q, Vec<BigInt>) {
    let mut lcm = BigInt::one();
    for v in values {
        lcm = lcm.lcm(v.denom());
    }
    let ints = values
        .iter()
        .map(|v| v.numer() * (&lcm / v.denom()))
        .collect();
    (Q::from_bigint(lcm), ints)
}

/// Maximises `objective . x` subject to `rows` (`a . x <= b`) and `equalities`
/// (`e . x = f`), with `x` free. With `stop_at`, returns [`LpAnswer::BoundReached`] as soon
/// as the dual proves `objective . x <= stop_at` on the feasible set.
pub fn maximize(
    rows: &[&Inequality],
    equalities: &[&Inequality],
    objective: &[Q],
    stop_at: Option<&Q>,
) -> LpAnswer {
    let rows: Vec<IntRow> = rows.iter().map(|r| IntRow::new(r)).collect();
    let equalities: Vec<IntRow> = equalities.iter().map(|r| IntRow::new(r)).collect();
    let row_refs: Vec<&IntRow> = rows.iter().collect();
    let eq_refs: Vec<&IntRow> = equalities.iter().collect();
    maximize_prepared(&row_refs, &eq_refs, objective, stop_at)
}

/// [`maximize`] over rows already in integer form.
pub fn maximize_prepared(
    rows: &[&IntRow],
    equalities: &[&IntRow],
    objective: &[Q],
    stop_at: Option<&Q>,
) -> LpAnswer {
    let mut s = Simplex::new(rows, equalities, objective);
    let (n, q) = (rows.len(), equalities.len());
    // Phase one: find A^T y + E^T w = c, y >= 0.
    loop {
        let pibar = s.multipliers();
        let Some(j) = s.price(&pibar) else {
            if !s.value_times_det().is_zero() {
                return LpAnswer::Ray { z: s.point(&pibar) };
            }
            break;
        };
        let u = s.direction(j);
        // Phase one is bounded below by zero, so a leaving column exists.
        let Some(r) = s.ratio_test(&u) else {
            return LpAnswer::Ray { z: s.point(&pibar) };
        };
        s.pivot(r, j, &u);
    }
    s.phase_one = false;
    s.degenerate_run = 0;
    loop {
        if let Some(limit) = stop_at {
            let value = s.value();
            if value <= *limit {
                let (y, w) = s.unscale(&s.basic_entries(), n, q);
                return LpAnswer::BoundReached { y, w, bound: value };
            }
        }
        let pibar = s.multipliers();
        let Some(j) = s.price(&pibar) else {
            let (y, w) = s.unscale(&s.basic_entries(), n, q);
            // The multipliers are the primal point (the objective's scaling only scales y).
            let x = s.point(&pibar);
            return LpAnswer::Optimal {
                x,
                value: s.value(),
                y,
                w,
            };
        };
        let u = s.direction(j);
        let Some(r) = s.ratio_test(&u) else {
            // The dual is unbounded: a Farkas certificate of primal infeasibility.
            // The ray is e_j - B^-1 a_j; pass |det| times it, which unscale divides by
            // det * c_scale: the sign of det is then corrected.
            let flip = if s.det.is_negative() {
                -BigInt::one()
            } else {
                BigInt::one()
            };
            let mut ray = vec![(j, &s.det * &flip)];
            for (k, uk) in u.iter().enumerate() {
                ray.push((s.basis[k], -uk * &flip));
            }
            let (y, w) = s.unscale(&ray, n, q);
            let fix = if s.det.is_negative() {
                -Q::one()
            } else {
                Q::one()
            };
            let y = y.into_iter().map(|v| v * &fix).collect();
            let w = w.into_iter().map(|v| v * &fix).collect();
            return LpAnswer::Infeasible { y, w };
        };
        s.pivot(r, j, &u);
    }
}

/// Checks an answer of [`maximize`] exactly against the problem; `Err` says what fails.
pub fn verify_answer(
    rows: &[&Inequality],
    equalities: &[&Inequality],
    objective: &[Q],
    answer: &LpAnswer,
) -> Result<(), String> {
    let d = objective.len();
    let combine = |y: &[Q], w: &[Q]| -> (Vec<Q>, Q) {
        let mut sum = vec![Q::zero(); d];
        let mut rhs = Q::zero();
        for (row, m) in rows.iter().zip(y).chain(equalities.iter().zip(w)) {
            if m.is_zero() {
                continue;
            }
            for (s, a) in sum.iter_mut().zip(&row.coeffs) {
                *s += m * a;
            }
            rhs += m * &row.rhs;
        }
        (sum, rhs)
    };
    let feasible = |x: &[Q]| {
        rows.iter().all(|r| !r.slack(x).is_negative())
            && equalities.iter().all(|e| e.slack(x).is_zero())
    };
    match answer {
        LpAnswer::Optimal { x, value, y, w } => {
            if !feasible(x) {
                return Err("optimal point is infeasible".into());
            }
            if crate::linalg::dot(objective, x) != *value {
                return Err("value differs from c . x".into());
            }
            if y.iter().any(Q::is_negative) {
                return Err("negative dual multiplier".into());
            }
            let (sum, rhs) = combine(y, w);
            if sum != objective || rhs != *value {
                return Err("dual does not match".into());
            }
        }
        LpAnswer::BoundReached { y, w, bound } => {
            if y.iter().any(Q::is_negative) {
                return Err("negative dual multiplier".into());
            }
            let (sum, rhs) = combine(y, w);
            if sum != objective || rhs != *bound {
                return Err("dual does not match".into());
            }
        }
        LpAnswer::Ray { z } => {
            if rows.iter().any(|r| r.lhs(z).is_positive())
                || equalities.iter().any(|e| !e.lhs(z).is_zero())
                || !crate::linalg::dot(objective, z).is_positive()
            {
                return Err("not an improving ray".into());
            }
        }
        LpAnswer::Infeasible { y, w } => {
            if y.iter().any(Q::is_negative) {
                return Err("negative Farkas multiplier".into());
            }
            let (sum, rhs) = combine(y, w);
            if sum.iter().any(|v| !v.is_zero()) || !rhs.is_negative() {
                return Err("not a Farkas certificate".into());
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64) -> Q {
        Q::from_int(n)
    }

    fn refs(rows: &[Inequality]) -> Vec<&Inequality> {
        rows.iter().collect()
    }

    #[test]
    fn maximum_over_a_triangle() {
        // x >= 0, y >= 0, x + 2y <= 4; maximise x + y: optimum (4, 0), value 4.
        let rows = vec![
            Inequality::from_ints(&[-1, 0], 0),
            Inequality::from_ints(&[0, -1], 0),
            Inequality::from_ints(&[1, 2], 4),
        ];
        let c = vec![q(1), q(1)];
        let answer = maximize(&refs(&rows), &[], &c, None);
        verify_answer(&refs(&rows), &[], &c, &answer).unwrap();
        match answer {
            LpAnswer::Optimal { x, value, .. } => {
                assert_eq!(value, q(4));
                assert_eq!(x, vec![q(4), q(0)]);
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn unbounded_and_infeasible() {
        let rows = vec![Inequality::from_ints(&[-1, 0], 0)];
        let c = vec![q(1), q(0)];
        let answer = maximize(&refs(&rows), &[], &c, None);
        assert!(matches!(answer, LpAnswer::Ray { .. }));
        verify_answer(&refs(&rows), &[], &c, &answer).unwrap();
        let rows = vec![
            Inequality::from_ints(&[1, 0], 0),
            Inequality::from_ints(&[-1, 0], -1),
        ];
        let answer = maximize(&refs(&rows), &[], &[q(0), q(0)], None);
        assert!(matches!(answer, LpAnswer::Infeasible { .. }));
        verify_answer(&refs(&rows), &[], &[q(0), q(0)], &answer).unwrap();
    }

    #[test]
    fn rational_objective_and_rows() {
        // x <= 1/2, y <= 1/3, -x - y <= 0; maximise x/2 + y/3: (1/2, 1/3), value 13/36.
        let rows = vec![
            Inequality::new(vec![q(1), q(0)], Q::new(1, 2).unwrap()),
            Inequality::new(vec![q(0), q(3)], q(1)),
            Inequality::from_ints(&[-1, -1], 0),
        ];
        let c = vec![Q::new(1, 2).unwrap(), Q::new(1, 3).unwrap()];
        let answer = maximize(&refs(&rows), &[], &c, None);
        verify_answer(&refs(&rows), &[], &c, &answer).unwrap();
        match answer {
            LpAnswer::Optimal { x, value, .. } => {
                assert_eq!(x, vec![Q::new(1, 2).unwrap(), Q::new(1, 3).unwrap()]);
                assert_eq!(value, Q::new(13, 36).unwrap());
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn equalities_and_early_stop() {
        // x + y = 2, x <= 3, y <= 3; maximise x: 3 (y = -1).
        let rows = vec![
            Inequality::from_ints(&[1, 0], 3),
            Inequality::from_ints(&[0, 1], 3),
        ];
        let eqs = vec![Inequality::from_ints(&[1, 1], 2)];
        let c = vec![q(1), q(0)];
        let answer = maximize(&refs(&rows), &refs(&eqs), &c, None);
        verify_answer(&refs(&rows), &refs(&eqs), &c, &answer).unwrap();
        assert!(matches!(answer, LpAnswer::Optimal { ref value, .. } if *value == q(3)));
        let answer = maximize(&refs(&rows), &refs(&eqs), &c, Some(&q(5)));
        verify_answer(&refs(&rows), &refs(&eqs), &c, &answer).unwrap();
        assert!(matches!(answer, LpAnswer::BoundReached { .. }));
    }
}
