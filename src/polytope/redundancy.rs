//! Exact redundancy removal for H-polytopes, with a certificate for every row.
//!
//! For the polytope `P = { x : A x <= b, E x = f }`:
//! 1. rows `0 <= b` are redundant when `b >= 0` and prove `P` empty when `b < 0`;
//!    rows equal up to a positive factor keep only their first copy;
//! 2. the LP `max t : a_j x + t <= b_j, E x = f, t <= 1` decides emptiness (`t* < 0`, with a
//!    Farkas certificate) or finds the implicit equalities (rows tight on all of `P`: those
//!    with a positive dual multiplier when `t* = 0`; repeated until `t* > 0`), and gives a
//!    relative interior point `z`;
//! 3. every other row `i`, in order, is redundant iff `max a_i x <= b_i` over the rows not
//!    removed so far (zero distance counts as redundant, so a plane touching `P` only along
//!    a lower-dimensional face is removed; of duplicate rows exactly one survives). The LP
//!    is first run over the rows already known to be kept only (Clarkson's method): if it
//!    proves the bound, the row is redundant; otherwise its optimum `x*` violates row `i`,
//!    and the ray from `z` towards `x*` crosses a row that is certainly kept (if it crosses
//!    one row first); only when that ray is degenerate is the full LP used.
//!
//! Certificates: a kept row has a witness point satisfying the equalities, the implicit
//! equalities and all other kept rows, and violating it; a redundant row has non-negative
//! multipliers on rows that are kept, implicit equalities, or redundant rows decided after
//! it, plus free multipliers on the equalities, whose combination equals its coefficients
//! with a right-hand side at most its own. [`verify_redundancy_certificate`] checks them.

use super::gauss::{primitive_scaling, rank};
use super::hrep::{HPolytope, Inequality};
use super::raycast::{FirstHit, PreparedRows, RayCaster};
use crate::lp::{maximize_inequalities, LpOutcome, LpRow};
use crate::num::Q;
use std::collections::BTreeMap;
use std::fmt;

/// The answer of [`maximize`], with the multipliers split into rows and equalities.
#[derive(Debug)]
enum LpAnswer {
    /// `x` is optimal with value `value`; `y >= 0` on the rows and free `w` on the
    /// equalities combine to the objective with right-hand side `value`.
    Optimal {
        x: Vec<Q>,
        value: Q,
        y: Vec<Q>,
        w: Vec<Q>,
    },
    /// The objective grows without bound along `z` (from a feasible point).
    Ray { z: Vec<Q> },
    /// `y >= 0` and free `w` combine to `0 . x <= negative`.
    Infeasible { y: Vec<Q>, w: Vec<Q> },
}

/// A row of the LP: an inequality as given, or one side of an equality.
enum Side<'a> {
    Given(&'a Inequality),
    Negated(Inequality),
}

impl LpRow for Side<'_> {
    fn coeffs(&self) -> &[Q] {
        match self {
            Side::Given(r) => &r.coeffs,
            Side::Negated(r) => &r.coeffs,
        }
    }
    fn rhs(&self) -> &Q {
        match self {
            Side::Given(r) => &r.rhs,
            Side::Negated(r) => &r.rhs,
        }
    }
}

/// Maximises `objective . x` subject to `rows` and `equalities` (each as two rows), `x`
/// free, by the exact simplex of [`crate::lp`].
fn maximize(rows: &[&Inequality], equalities: &[&Inequality], objective: &[Q]) -> LpAnswer {
    let n = rows.len();
    let mut lp: Vec<Side> = rows.iter().map(|r| Side::Given(r)).collect();
    for e in equalities {
        lp.push(Side::Given(e));
        lp.push(Side::Negated(e.scaled(&-Q::one())));
    }
    let split = |m: Vec<Q>| -> (Vec<Q>, Vec<Q>) {
        let w = m[n..].chunks(2).map(|pair| &pair[0] - &pair[1]).collect();
        let mut y = m;
        y.truncate(n);
        (y, w)
    };
    match maximize_inequalities(objective, &lp) {
        LpOutcome::Optimal(s) => {
            let (y, w) = split(s.duals);
            LpAnswer::Optimal {
                x: s.x,
                value: s.value,
                y,
                w,
            }
        }
        LpOutcome::Infeasible(f) => {
            let (y, w) = split(f.multipliers);
            LpAnswer::Infeasible { y, w }
        }
        LpOutcome::Unbounded(u) => LpAnswer::Ray { z: u.ray },
    }
}

/// A sparse non-negative combination of inequality rows plus free equality multipliers.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Combination {
    /// `(row index, multiplier)`, multipliers positive, indices increasing.
    pub rows: Vec<(usize, Q)>,
    /// One multiplier per equality of the input (any sign).
    pub equalities: Vec<Q>,
}

impl Combination {
    /// `(sum of multiplier * coefficients, sum of multiplier * rhs)`.
    pub fn evaluate(&self, p: &HPolytope) -> Option<(Vec<Q>, Q)> {
        let mut sum = vec![Q::zero(); p.dim];
        let mut rhs = Q::zero();
        for (i, m) in &self.rows {
            let row = p.inequalities.get(*i)?;
            add_scaled(&mut sum, &mut rhs, row, m);
        }
        if self.equalities.len() != p.equalities.len() {
            return None;
        }
        for (row, m) in p.equalities.iter().zip(&self.equalities) {
            add_scaled(&mut sum, &mut rhs, row, m);
        }
        Some((sum, rhs))
    }
}

fn add_scaled(sum: &mut [Q], rhs: &mut Q, row: &Inequality, m: &Q) {
    if m.is_zero() {
        return;
    }
    for (s, a) in sum.iter_mut().zip(&row.coeffs) {
        if !a.is_zero() {
            *s += m * a;
        }
    }
    *rhs += m * &row.rhs;
}

/// The verdict on one inequality row, with its certificate.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RowVerdict {
    /// `witness` satisfies every equality, implicit equality and other kept row, and
    /// violates this row.
    Kept { witness: Vec<Q> },
    /// The combination equals this row's coefficients with a right-hand side `<=` its own.
    Redundant { certificate: Combination },
    /// Tight on the whole polytope (see [`Redundancy::implicit`]).
    ImplicitEquality,
}

/// The outcome of redundancy removal on a non-empty polytope.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Redundancy {
    /// One verdict per input inequality, in input order.
    pub verdicts: Vec<RowVerdict>,
    /// A combination summing to `0 . x <= 0` whose rows are exactly the implicit equalities
    /// (so each is tight on the whole polytope); `None` when there are none.
    pub implicit: Option<Combination>,
    /// A point of the polytope strictly inside every kept row (so no kept row is an
    /// implicit equality).
    pub interior: Vec<Q>,
    /// The redundant rows in the order they were removed: a redundant row's certificate
    /// cites only rows that are kept, implicit equalities, or removed after it.
    pub removal_order: Vec<usize>,
    /// The minimal description: an independent subset of the equalities and implicit
    /// equalities as equalities, the kept rows (input order) as inequalities.
    pub minimal: HPolytope,
}

/// Redundancy removal either proves the polytope empty or classifies every row.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RedundancyOutcome {
    /// The combination sums to `0 . x <= c` with `c < 0`: no point satisfies the rows.
    Empty {
        certificate: Combination,
    },
    NonEmpty(Redundancy),
}

/// Why redundancy removal could not run or a certificate is wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RedundancyError {
    /// A row's length differs from the dimension.
    RowLength {
        row: usize,
        expected: usize,
        found: usize,
    },
    /// An exact LP gave an answer that cannot occur for this problem (a bug).
    Internal(String),
    /// A certificate does not prove what it claims (from the verifier).
    BadCertificate { row: Option<usize>, reason: String },
}

impl fmt::Display for RedundancyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RedundancyError::RowLength {
                row,
                expected,
                found,
            } => write!(f, "row {row} has {found} coefficients, expected {expected}"),
            RedundancyError::Internal(what) => write!(f, "internal error: {what}"),
            RedundancyError::BadCertificate {
                row: Some(r),
                reason,
            } => {
                write!(f, "row {r}: {reason}")
            }
            RedundancyError::BadCertificate { row: None, reason } => write!(f, "{reason}"),
        }
    }
}

impl std::error::Error for RedundancyError {}

fn check_shape(p: &HPolytope) -> Result<(), RedundancyError> {
    for (row, r) in p.equalities.iter().chain(&p.inequalities).enumerate() {
        if r.dim() != p.dim {
            return Err(RedundancyError::RowLength {
                row,
                expected: p.dim,
                found: r.dim(),
            });
        }
    }
    Ok(())
}

/// The primitive integer form of a row and the positive factor that produced it.
fn primitive_key(row: &Inequality) -> (Vec<Q>, Q) {
    let mut values = row.coeffs.clone();
    values.push(row.rhs.clone());
    let (factor, ints) = primitive_scaling(&values);
    (ints.into_iter().map(Q::from_bigint).collect(), factor)
}

/// A combination in progress: free multipliers on rows (implicit equalities may be
/// negative until fixed) and on the input equalities.
struct Draft {
    rows: BTreeMap<usize, Q>,
    equalities: Vec<Q>,
}

impl Draft {
    fn new(n_eqs: usize) -> Draft {
        Draft {
            rows: BTreeMap::new(),
            equalities: vec![Q::zero(); n_eqs],
        }
    }

    fn add_row(&mut self, i: usize, m: &Q) {
        if m.is_zero() {
            return;
        }
        let entry = self.rows.entry(i).or_insert_with(Q::zero);
        *entry += m;
        if entry.is_zero() {
            self.rows.remove(&i);
        }
    }

    /// Adds `factor * other`.
    fn add(&mut self, other: &Combination, factor: &Q) {
        for (i, m) in &other.rows {
            self.add_row(*i, &(m * factor));
        }
        for (e, m) in self.equalities.iter_mut().zip(&other.equalities) {
            *e += m * factor;
        }
    }

    /// Makes the multipliers of implicit rows non-negative by adding multiples of the
    /// zero combination `global`, which is positive on every implicit row.
    fn fix_with(&mut self, global: &Combination) {
        loop {
            let negative = self
                .rows
                .iter()
                .find(|(_, m)| m.is_negative())
                .map(|(i, m)| (*i, m.clone()));
            let Some((i, m)) = negative else { break };
            let Some(gi) = global.rows.iter().find(|(j, _)| *j == i).map(|(_, g)| g) else {
                break;
            };
            let factor = -(&m / gi);
            self.add(global, &factor);
        }
    }

    fn finish(self) -> Combination {
        Combination {
            rows: self
                .rows
                .into_iter()
                .filter(|(_, m)| !m.is_zero())
                .collect(),
            equalities: self.equalities,
        }
    }
}

/// The rows the LP works with: inequality rows by input index plus equalities, where the
/// equalities are the input ones followed by implicit-equality rows.
struct Context<'a> {
    p: &'a HPolytope,
    implicit_rows: Vec<usize>,
}

impl<'a> Context<'a> {
    fn equality_refs(&self) -> Vec<&'a Inequality> {
        let p = self.p;
        p.equalities
            .iter()
            .chain(self.implicit_rows.iter().map(|&i| &p.inequalities[i]))
            .collect()
    }

    /// A draft from LP multipliers `y` on `rows` and `w` on [`Self::equality_refs`].
    fn draft(&self, y: &[Q], rows: &[usize], w: &[Q]) -> Draft {
        let q0 = self.p.equalities.len();
        let mut draft = Draft::new(q0);
        for (m, &i) in y.iter().zip(rows) {
            draft.add_row(i, m);
        }
        for (k, m) in w.iter().enumerate() {
            if k < q0 {
                draft.equalities[k] += m;
            } else {
                draft.add_row(self.implicit_rows[k - q0], m);
            }
        }
        draft
    }
}

/// The result of the implicit-equality phase.
enum Interior {
    Empty(Combination),
    Found {
        point: Vec<Q>,
        implicit_rows: Vec<usize>,
        global: Option<Combination>,
    },
}

/// Step 2 of the module documentation over the `active` rows.
fn find_interior(p: &HPolytope, active: &[usize]) -> Result<Interior, RedundancyError> {
    let d = p.dim;
    let lifted = |row: &Inequality, t: i64| -> Inequality {
        let mut coeffs = row.coeffs.clone();
        coeffs.push(Q::from_int(t));
        Inequality::new(coeffs, row.rhs.clone())
    };
    let mut objective = vec![Q::zero(); d + 1];
    objective[d] = Q::one();
    let mut t_cap_coeffs = vec![Q::zero(); d + 1];
    t_cap_coeffs[d] = Q::one();
    let t_cap = Inequality::new(t_cap_coeffs, Q::one());
    let mut ctx = Context {
        p,
        implicit_rows: Vec::new(),
    };
    let mut certificates: Vec<Combination> = Vec::new();
    let mut global: Option<Combination> = None;
    loop {
        let remaining: Vec<usize> = active
            .iter()
            .copied()
            .filter(|i| !ctx.implicit_rows.contains(i))
            .collect();
        let mut lp_rows: Vec<Inequality> = remaining
            .iter()
            .map(|&i| lifted(&p.inequalities[i], 1))
            .collect();
        lp_rows.push(t_cap.clone());
        let eqs: Vec<Inequality> = ctx
            .equality_refs()
            .into_iter()
            .map(|e| lifted(e, 0))
            .collect();
        let row_refs: Vec<&Inequality> = lp_rows.iter().collect();
        let eq_refs: Vec<&Inequality> = eqs.iter().collect();
        match maximize(&row_refs, &eq_refs, &objective) {
            LpAnswer::Infeasible { y, w } => {
                let draft = ctx.draft(&y[..remaining.len()], &remaining, &w);
                return Ok(Interior::Empty(draft.finish()));
            }
            LpAnswer::Optimal { x, value, y, w } => {
                if value.is_positive() {
                    let point = x[..d].to_vec();
                    return Ok(Interior::Found {
                        point,
                        implicit_rows: ctx.implicit_rows,
                        global,
                    });
                }
                let draft = ctx.draft(&y[..remaining.len()], &remaining, &w);
                if value.is_negative() {
                    // Only the first round can be negative (later rounds have t* >= 0).
                    let mut draft = draft;
                    if let Some(g) = &global {
                        draft.fix_with(g);
                    }
                    return Ok(Interior::Empty(draft.finish()));
                }
                let newly: Vec<usize> = remaining
                    .iter()
                    .zip(&y)
                    .filter(|(_, m)| m.is_positive())
                    .map(|(&i, _)| i)
                    .collect();
                if newly.is_empty() {
                    return Err(RedundancyError::Internal(
                        "zero interior LP optimum without a tight row".into(),
                    ));
                }
                let mut draft = draft;
                if let Some(g) = &global {
                    draft.fix_with(g);
                }
                let certificate = draft.finish();
                let mut sum = Draft::new(p.equalities.len());
                if let Some(g) = &global {
                    sum.add(g, &Q::one());
                }
                sum.add(&certificate, &Q::one());
                global = Some(sum.finish());
                certificates.push(certificate);
                ctx.implicit_rows.extend(newly);
                ctx.implicit_rows.sort_unstable();
            }
            other => {
                return Err(RedundancyError::Internal(format!(
                    "interior LP answered {other:?}"
                )))
            }
        }
    }
}

/// Removes redundant rows of `p` exactly; see the module documentation.
pub fn remove_redundancy(p: &HPolytope) -> Result<RedundancyOutcome, RedundancyError> {
    remove_redundancy_hinted(p, &|_: &Inequality| None)
}

/// A hint for [`remove_redundancy_hinted`]: for a row, a point of the polytope that
/// maximises the row's left-hand side over it (or `None`).
pub type MaximizerHint<'a> = dyn Fn(&Inequality) -> Option<Vec<Q>> + 'a;

/// [`remove_redundancy`] with a hint that proposes, for a row `c . x <= b`, a point `y` of
/// the polytope maximising `c . x`. The hint decides nothing: `c` is redundant if it lies in
/// the cone of the rows already kept that are tight at `y` (an LP over those rows only,
/// whose dual is the certificate; any rows of the polytope that imply `c` certify it, and
/// once the facets through `y` are kept they do). When the hint is missing, violates a kept
/// row, or those rows do not imply `c`, Clarkson's test of step 3 runs. Projections use it
/// with maximisers computed in the lifted space, where the LPs are small.
///
/// An earlier version ran the LP over every alive row tight at `y`. On degenerate
/// polytopes (Fourier-Motzkin's candidates) hundreds or thousands of rows are tight there
/// and that LP took up to 0.1 s: projecting the tetrahedron's P_s at m = 4 by
/// Fourier-Motzkin (3,360 candidates at its last step) took 44 s, now 17.6 s; plans are
/// unchanged or a little faster (octahedron at mu = 1/4: 14.7 s to 13.6 s).
pub fn remove_redundancy_hinted(
    p: &HPolytope,
    hint: &MaximizerHint,
) -> Result<RedundancyOutcome, RedundancyError> {
    check_shape(p)?;
    let n = p.inequalities.len();
    let q0 = p.equalities.len();
    let mut verdicts: Vec<Option<RowVerdict>> = vec![None; n];
    // Step 1: trivial rows and duplicates.
    let mut first_of: BTreeMap<Vec<Q>, (usize, Q)> = BTreeMap::new();
    let mut removal_order = Vec::new();
    let mut active = Vec::new();
    for (i, row) in p.inequalities.iter().enumerate() {
        if row.is_trivial() {
            if row.rhs.is_negative() {
                let certificate = Combination {
                    rows: vec![(i, Q::one())],
                    equalities: vec![Q::zero(); q0],
                };
                return Ok(RedundancyOutcome::Empty { certificate });
            }
            verdicts[i] = Some(RowVerdict::Redundant {
                certificate: Combination {
                    rows: Vec::new(),
                    equalities: vec![Q::zero(); q0],
                },
            });
            removal_order.push(i);
            continue;
        }
        let (key, factor) = primitive_key(row);
        if let Some((j, factor_j)) = first_of.get(&key) {
            // row = key / factor, row_j = key / factor_j: row = (factor_j / factor) row_j.
            let m = factor_j / &factor;
            verdicts[i] = Some(RowVerdict::Redundant {
                certificate: Combination {
                    rows: vec![(*j, m)],
                    equalities: vec![Q::zero(); q0],
                },
            });
            removal_order.push(i);
        } else {
            first_of.insert(key, (i, factor));
            active.push(i);
        }
    }
    // Duplicates point at an earlier row; re-point them at the surviving copy if needed
    // below (the first copy is never removed as a duplicate, but may be redundant: then
    // the duplicate's certificate references a row decided before it, so re-derive).
    // Step 2: emptiness, implicit equalities, interior point.
    let (z, implicit_rows, global) = match find_interior(p, &active)? {
        Interior::Empty(certificate) => return Ok(RedundancyOutcome::Empty { certificate }),
        Interior::Found {
            point,
            implicit_rows,
            global,
        } => (point, implicit_rows, global),
    };
    for &i in &implicit_rows {
        verdicts[i] = Some(RowVerdict::ImplicitEquality);
    }
    let ctx = Context {
        p,
        implicit_rows: implicit_rows.clone(),
    };
    let eq_refs = ctx.equality_refs();
    // Step 3: Clarkson's method over the remaining rows.
    let candidates: Vec<usize> = active
        .iter()
        .copied()
        .filter(|i| !implicit_rows.contains(i))
        .collect();
    let all_refs: Vec<&Inequality> = p.inequalities.iter().collect();
    let prepared = PreparedRows::new(&all_refs);
    let caster = RayCaster::new(&prepared, &z);
    let mut alive = vec![false; n];
    for &i in &candidates {
        alive[i] = true;
    }
    let mut kept: Vec<usize> = Vec::new();
    for &i in &candidates {
        if verdicts[i].is_some() {
            continue;
        }
        let row = &p.inequalities[i];
        let hinted = hint_point(p, &ctx, row, hint)
            .and_then(|y| implied_by_kept(p, &ctx, &prepared, &kept, i, &y, global.as_ref()));
        if let Some(verdict) = hinted {
            if let RowVerdict::Redundant { .. } = verdict {
                alive[i] = false;
                removal_order.push(i);
            } else {
                kept.push(i);
            }
            verdicts[i] = Some(verdict);
            continue;
        }
        loop {
            let kept_refs: Vec<&Inequality> = kept.iter().map(|&k| &p.inequalities[k]).collect();
            let answer = maximize(&kept_refs, &eq_refs, &row.coeffs);
            let dir: Vec<Q> = match answer {
                LpAnswer::Optimal { x, value, y, w } => {
                    if value <= row.rhs {
                        let mut draft = ctx.draft(&y, &kept, &w);
                        if let Some(g) = &global {
                            draft.fix_with(g);
                        }
                        verdicts[i] = Some(RowVerdict::Redundant {
                            certificate: draft.finish(),
                        });
                        alive[i] = false;
                        removal_order.push(i);
                        break;
                    }
                    x.iter().zip(&z).map(|(a, b)| a - b).collect()
                }
                LpAnswer::Ray { z: ray } => ray,
                LpAnswer::Infeasible { .. } => {
                    return Err(RedundancyError::Internal(
                        "kept rows became infeasible".into(),
                    ))
                }
            };
            match caster.shoot(&dir, |j| alive[j], &all_refs) {
                FirstHit::Unique { row: j, beyond, .. } => {
                    let witness = caster.point(&dir, &beyond);
                    verdicts[j] = Some(RowVerdict::Kept { witness });
                    kept.push(j);
                    if j == i {
                        break;
                    }
                }
                FirstHit::None | FirstHit::Tie { .. } => {
                    let verdict = full_test(p, &ctx, &alive, i, &z, global.as_ref())?;
                    if let RowVerdict::Redundant { .. } = verdict {
                        alive[i] = false;
                        removal_order.push(i);
                    } else {
                        kept.push(i);
                    }
                    verdicts[i] = Some(verdict);
                    break;
                }
            }
        }
    }
    let verdicts: Vec<RowVerdict> = verdicts
        .into_iter()
        .map(|v| v.unwrap_or(RowVerdict::ImplicitEquality))
        .collect();
    let minimal = minimal_polytope(p, &verdicts, &implicit_rows);
    Ok(RedundancyOutcome::NonEmpty(Redundancy {
        verdicts,
        implicit: global,
        interior: z,
        removal_order,
        minimal,
    }))
}

/// The hint's maximiser of `row`, if it is a point of the right dimension on the
/// equalities.
fn hint_point(
    p: &HPolytope,
    ctx: &Context,
    row: &Inequality,
    hint: &MaximizerHint,
) -> Option<Vec<Q>> {
    let y = hint(row)?;
    if y.len() != p.dim || ctx.equality_refs().iter().any(|e| !e.slack(&y).is_zero()) {
        return None;
    }
    Some(y)
}

/// Row `i` shown redundant by the rows already kept that are tight at its hinted
/// maximiser `y` (see [`remove_redundancy_hinted`]). `None` if they do not imply it, or if
/// `y` violates a kept row (then the hint is not a maximiser).
fn implied_by_kept(
    p: &HPolytope,
    ctx: &Context,
    prepared: &PreparedRows,
    kept: &[usize],
    i: usize,
    y: &[Q],
    global: Option<&Combination>,
) -> Option<RowVerdict> {
    let slacks = prepared.scaled_slacks_of(y, kept.iter().copied());
    if slacks.iter().any(|s| s.sign() == num_bigint::Sign::Minus) {
        return None;
    }
    let tight: Vec<usize> = kept
        .iter()
        .zip(&slacks)
        .filter(|(_, s)| s.sign() == num_bigint::Sign::NoSign)
        .map(|(&j, _)| j)
        .collect();
    let refs: Vec<&Inequality> = tight.iter().map(|&j| &p.inequalities[j]).collect();
    match maximize(&refs, &ctx.equality_refs(), &p.inequalities[i].coeffs) {
        LpAnswer::Optimal {
            value, y: dual, w, ..
        } if value <= p.inequalities[i].rhs => {
            let mut draft = ctx.draft(&dual, &tight, &w);
            if let Some(g) = global {
                draft.fix_with(g);
            }
            Some(RowVerdict::Redundant {
                certificate: draft.finish(),
            })
        }
        _ => None,
    }
}

/// The exact test of row `i` against every alive row (the fallback of step 3).
fn full_test(
    p: &HPolytope,
    ctx: &Context,
    alive: &[bool],
    i: usize,
    z: &[Q],
    global: Option<&Combination>,
) -> Result<RowVerdict, RedundancyError> {
    let others: Vec<usize> = (0..p.inequalities.len())
        .filter(|&j| j != i && alive[j])
        .collect();
    let refs: Vec<&Inequality> = others.iter().map(|&j| &p.inequalities[j]).collect();
    let eq_refs = ctx.equality_refs();
    let row = &p.inequalities[i];
    let redundant = |y: &[Q], w: &[Q]| {
        let mut draft = ctx.draft(y, &others, w);
        if let Some(g) = global {
            draft.fix_with(g);
        }
        RowVerdict::Redundant {
            certificate: draft.finish(),
        }
    };
    match maximize(&refs, &eq_refs, &row.coeffs) {
        LpAnswer::Optimal { x, value, y, w } => {
            if value <= row.rhs {
                Ok(redundant(&y, &w))
            } else {
                Ok(RowVerdict::Kept { witness: x })
            }
        }
        LpAnswer::Ray { z: ray } => {
            // z is feasible for every row; walk along the ray until row i is violated.
            let rate = row.lhs(&ray);
            let t = &row.slack(z) / &rate + Q::one();
            let witness = z.iter().zip(&ray).map(|(a, r)| a + &(r * &t)).collect();
            Ok(RowVerdict::Kept { witness })
        }
        LpAnswer::Infeasible { .. } => Err(RedundancyError::Internal(
            "alive rows became infeasible".into(),
        )),
    }
}

/// Equalities (an independent subset of input equalities and implicit rows) and kept rows.
fn minimal_polytope(p: &HPolytope, verdicts: &[RowVerdict], implicit: &[usize]) -> HPolytope {
    let mut equalities: Vec<Inequality> = Vec::new();
    let mut basis: Vec<Vec<Q>> = Vec::new();
    for row in p
        .equalities
        .iter()
        .chain(implicit.iter().map(|&i| &p.inequalities[i]))
    {
        let mut v = row.coeffs.clone();
        v.push(row.rhs.clone());
        basis.push(v);
        if rank(&basis) == basis.len() {
            equalities.push(row.clone());
        } else {
            basis.pop();
        }
    }
    let inequalities = p
        .inequalities
        .iter()
        .zip(verdicts)
        .filter(|(_, v)| matches!(v, RowVerdict::Kept { .. }))
        .map(|(r, _)| r.clone())
        .collect();
    HPolytope {
        dim: p.dim,
        inequalities,
        equalities,
    }
}

fn bad(row: Option<usize>, reason: impl Into<String>) -> RedundancyError {
    RedundancyError::BadCertificate {
        row,
        reason: reason.into(),
    }
}

fn check_nonnegative(c: &Combination, row: Option<usize>) -> Result<(), RedundancyError> {
    if c.rows.iter().any(|(_, m)| !m.is_positive()) {
        return Err(bad(row, "a row multiplier is not positive"));
    }
    Ok(())
}

/// Checks every certificate of `outcome` against `p`, exactly.
pub fn verify_redundancy_certificate(
    p: &HPolytope,
    outcome: &RedundancyOutcome,
) -> Result<(), RedundancyError> {
    check_shape(p)?;
    let red = match outcome {
        RedundancyOutcome::Empty { certificate } => {
            check_nonnegative(certificate, None)?;
            let (sum, rhs) = certificate
                .evaluate(p)
                .ok_or_else(|| bad(None, "certificate references a missing row"))?;
            if sum.iter().any(|v| !v.is_zero()) || !rhs.is_negative() {
                return Err(bad(
                    None,
                    "emptiness certificate does not sum to 0 <= negative",
                ));
            }
            return Ok(());
        }
        RedundancyOutcome::NonEmpty(red) => red,
    };
    let n = p.inequalities.len();
    if red.verdicts.len() != n {
        return Err(bad(None, "one verdict per row expected"));
    }
    let is_implicit = |i: usize| matches!(red.verdicts[i], RowVerdict::ImplicitEquality);
    // Implicit equalities.
    let implicit_rows: Vec<usize> = (0..n).filter(|&i| is_implicit(i)).collect();
    match &red.implicit {
        None if !implicit_rows.is_empty() => {
            return Err(bad(None, "implicit equalities without certificate"))
        }
        None => {}
        Some(c) => {
            check_nonnegative(c, None)?;
            let (sum, rhs) = c
                .evaluate(p)
                .ok_or_else(|| bad(None, "certificate references a missing row"))?;
            if sum.iter().any(|v| !v.is_zero()) || !rhs.is_zero() {
                return Err(bad(
                    None,
                    "implicit-equality combination does not sum to 0 <= 0",
                ));
            }
            let support: Vec<usize> = c.rows.iter().map(|(i, _)| *i).collect();
            if support != implicit_rows {
                return Err(bad(
                    None,
                    "implicit-equality combination is not on exactly the implicit rows",
                ));
            }
        }
    }
    // Interior point.
    let z = &red.interior;
    if z.len() != p.dim || !p.contains(z) {
        return Err(bad(None, "interior point is not in the polytope"));
    }
    for (i, row) in p.inequalities.iter().enumerate() {
        let kept = matches!(red.verdicts[i], RowVerdict::Kept { .. });
        if kept && !row.slack(z).is_positive() {
            return Err(bad(
                Some(i),
                "interior point is not strictly inside this row",
            ));
        }
    }
    // Removal order: exactly the redundant rows, each once.
    let mut position = vec![None; n];
    for (k, &i) in red.removal_order.iter().enumerate() {
        match red.verdicts.get(i) {
            Some(RowVerdict::Redundant { .. }) if position[i].is_none() => position[i] = Some(k),
            _ => {
                return Err(bad(
                    Some(i),
                    "removal order lists a row that is not redundant, or twice",
                ))
            }
        }
    }
    // Rows.
    for (i, verdict) in red.verdicts.iter().enumerate() {
        let row = &p.inequalities[i];
        match verdict {
            RowVerdict::ImplicitEquality => {}
            RowVerdict::Kept { witness } => {
                if witness.len() != p.dim {
                    return Err(bad(Some(i), "witness has the wrong length"));
                }
                if !row.slack(witness).is_negative() {
                    return Err(bad(Some(i), "witness does not violate the row"));
                }
                if p.equalities.iter().any(|e| !e.slack(witness).is_zero()) {
                    return Err(bad(Some(i), "witness violates an equality"));
                }
                for (j, other) in p.inequalities.iter().enumerate() {
                    let ok = match &red.verdicts[j] {
                        _ if j == i => true,
                        RowVerdict::ImplicitEquality => other.slack(witness).is_zero(),
                        RowVerdict::Kept { .. } => !other.slack(witness).is_negative(),
                        RowVerdict::Redundant { .. } => true,
                    };
                    if !ok {
                        return Err(bad(Some(i), format!("witness violates row {j}")));
                    }
                }
            }
            RowVerdict::Redundant { certificate } => {
                check_nonnegative(certificate, Some(i))?;
                let Some(here) = position[i] else {
                    return Err(bad(Some(i), "redundant row missing from the removal order"));
                };
                for (j, _) in &certificate.rows {
                    let allowed = match red.verdicts.get(*j) {
                        None => false,
                        Some(RowVerdict::Redundant { .. }) => {
                            position[*j].is_some_and(|k| k > here)
                        }
                        Some(_) => *j != i,
                    };
                    if !allowed {
                        return Err(bad(
                            Some(i),
                            format!("certificate cites row {j}, which is removed before this row"),
                        ));
                    }
                }
                let (sum, rhs) = certificate
                    .evaluate(p)
                    .ok_or_else(|| bad(Some(i), "certificate references a missing row"))?;
                if sum != row.coeffs || rhs > row.rhs {
                    return Err(bad(Some(i), "combination does not dominate the row"));
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ineqs(rows: &[(&[i64], i64)]) -> Vec<Inequality> {
        rows.iter()
            .map(|(a, b)| Inequality::from_ints(a, *b))
            .collect()
    }

    fn kept_rows(outcome: &RedundancyOutcome) -> Vec<usize> {
        match outcome {
            RedundancyOutcome::NonEmpty(r) => r
                .verdicts
                .iter()
                .enumerate()
                .filter(|(_, v)| matches!(v, RowVerdict::Kept { .. }))
                .map(|(i, _)| i)
                .collect(),
            RedundancyOutcome::Empty { .. } => panic!("unexpected empty"),
        }
    }

    #[test]
    fn square_with_redundant_and_duplicate_rows() {
        let p = HPolytope::from_inequalities(
            2,
            ineqs(&[
                (&[1, 0], 1),
                (&[0, 1], 1),
                (&[-1, 0], 0),
                (&[0, -1], 0),
                (&[1, 1], 2), // touches the square only at the corner (1, 1)
                (&[2, 0], 2), // duplicate of row 0
                (&[1, 1], 5), // far away
                (&[0, 0], 1), // trivial
            ]),
        );
        let outcome = remove_redundancy(&p).unwrap();
        verify_redundancy_certificate(&p, &outcome).unwrap();
        assert_eq!(kept_rows(&outcome), vec![0, 1, 2, 3]);
    }

    #[test]
    fn duplicate_pair_keeps_exactly_one() {
        let p = HPolytope::from_inequalities(1, ineqs(&[(&[2], 2), (&[1], 1), (&[-1], 0)]));
        let outcome = remove_redundancy(&p).unwrap();
        verify_redundancy_certificate(&p, &outcome).unwrap();
        assert_eq!(kept_rows(&outcome), vec![0, 2]);
    }

    #[test]
    fn implicit_equalities_are_found() {
        // x <= 0, -x <= 0 (so x = 0), 0 <= y <= 1, and x + y <= 1 (redundant on x = 0).
        let p = HPolytope::from_inequalities(
            2,
            ineqs(&[
                (&[1, 0], 0),
                (&[0, 1], 1),
                (&[-1, 0], 0),
                (&[0, -1], 0),
                (&[1, 1], 1),
            ]),
        );
        let outcome = remove_redundancy(&p).unwrap();
        verify_redundancy_certificate(&p, &outcome).unwrap();
        let RedundancyOutcome::NonEmpty(r) = &outcome else {
            panic!()
        };
        assert_eq!(r.verdicts[0], RowVerdict::ImplicitEquality);
        assert_eq!(r.verdicts[2], RowVerdict::ImplicitEquality);
        assert_eq!(kept_rows(&outcome).len(), 2);
        assert_eq!(r.minimal.equalities.len(), 1);
    }

    #[test]
    fn empty_polytope_has_a_farkas_certificate() {
        let p = HPolytope::from_inequalities(2, ineqs(&[(&[1, 1], 0), (&[-1, -1], -1)]));
        let outcome = remove_redundancy(&p).unwrap();
        assert!(matches!(outcome, RedundancyOutcome::Empty { .. }));
        verify_redundancy_certificate(&p, &outcome).unwrap();
    }

    #[test]
    fn unbounded_polyhedron() {
        // x >= 0, y >= 0, x + y >= 1, x >= -5 (redundant).
        let p = HPolytope::from_inequalities(
            2,
            ineqs(&[(&[-1, 0], 0), (&[0, -1], 0), (&[-1, -1], -1), (&[-1, 0], 5)]),
        );
        let outcome = remove_redundancy(&p).unwrap();
        verify_redundancy_certificate(&p, &outcome).unwrap();
        assert_eq!(kept_rows(&outcome), vec![0, 1, 2]);
    }

    #[test]
    fn tampered_certificates_are_rejected() {
        let p = HPolytope::from_inequalities(
            2,
            ineqs(&[
                (&[1, 0], 1),
                (&[0, 1], 1),
                (&[-1, 0], 0),
                (&[0, -1], 0),
                (&[1, 1], 3),
            ]),
        );
        let outcome = remove_redundancy(&p).unwrap();
        verify_redundancy_certificate(&p, &outcome).unwrap();
        let RedundancyOutcome::NonEmpty(mut r) = outcome else {
            panic!()
        };
        r.verdicts[0] = RowVerdict::Kept {
            witness: vec![Q::zero(), Q::zero()],
        };
        let e = verify_redundancy_certificate(&p, &RedundancyOutcome::NonEmpty(r)).unwrap_err();
        assert!(e.to_string().contains("does not violate"), "{e}");
    }
}
