//! The facets of a wrench hull, found as the vertices of its polar by a walk over the
//! lexicographically feasible bases.
//!
//! For points p_1..p_n in Q^6 whose convex hull has the origin in its interior, the polar
//! `Y = { y : p_i . y <= 1 for all i }` is a bounded polytope, and the hull's facets are
//! `{ w : y . w <= 1 }` for the vertices y of Y (the facet's distance from the origin is
//! `1 / |y|`). The vertices are enumerated as in lrs (Avis): perturb the right-hand sides
//! to `1 + eps^i` (eps^1 >> eps^2 >> ..., symbolically). Then every vertex of the perturbed
//! polytope lies on exactly six constraints (a *basis*), its graph is connected, and every
//! vertex of Y is the unperturbed point of some lexicographically feasible basis. A
//! breadth-first walk from one such basis, pivoting out each of its six rows in turn and in
//! the row that the lexicographic ratio test picks, visits all of them.
//!
//! The walk is the computation; what it finds is checked by `super::verify`, which repeats
//! none of it (no ratio test): each basis is lexicographically feasible, and each set of
//! five rows of a basis lies in a second listed basis.
//!
//! Rows are integers: `a_r = b_r p_r` with b_r the least common denominator of p_r, so the
//! constraints read `a_r . y <= b_r (1 + eps^r)`. A row may be the sum of several base rows (the Minkowski
//! points of the L-infinity hull), and dot products are then summed from the base rows'.

use super::rows::{HullRows, BASIS_SIZE};
use crate::linalg::integer::adjugate;
use crate::linalg::Matrix;
use crate::num::Q;
use num_bigint::BigInt;
use num_traits::{Signed, Zero};
use std::cmp::Ordering;
use std::collections::{HashSet, VecDeque};

/// Six row indices in increasing order.
pub type Basis = [u32; BASIS_SIZE];

/// Why the walk cannot run.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PolarError {
    /// The polar is unbounded: the origin is not inside the hull (along this direction of
    /// the walk no row limits the step).
    Unbounded,
    /// A basis matrix was singular, or the perturbed start was not a vertex (a bug).
    Internal(String),
    /// More bases than the stated limit.
    TooManyBases(usize),
}

impl std::fmt::Display for PolarError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PolarError::Unbounded => write!(
                f,
                "the origin is not inside the wrench hull (the polar is unbounded)"
            ),
            PolarError::Internal(e) => write!(f, "internal error in the hull walk: {e}"),
            PolarError::TooManyBases(n) => write!(
                f,
                "the wrench hull has more than {n} lexicographic bases; refused to bound \
                 time and memory"
            ),
        }
    }
}

/// One basis seen from its rows: `a_B r = d I` (`r` the scaled inverse, `d > 0`), the
/// right-hand sides `b_B`, and for every row i the products `lambda_i = a_i r` (row i in
/// the basis' coordinates, times d) and the scaled slack
/// `sigma_i = b_i d - sum_k lambda_ik b_(B_k)` (d times the slack at the vertex).
pub struct BasisView {
    pub d: BigInt,
    pub inverse: Vec<Vec<BigInt>>,
    pub rhs: [BigInt; BASIS_SIZE],
    pub lambda: Vec<[BigInt; BASIS_SIZE]>,
    pub sigma: Vec<BigInt>,
}

/// The view of `basis`, or `None` if its rows are linearly dependent.
pub fn view(rows: &HullRows, basis: &Basis) -> Option<BasisView> {
    let matrix: Vec<Vec<BigInt>> = basis.iter().map(|&r| rows.row(r as usize)).collect();
    let refs: Vec<&[BigInt]> = matrix.iter().map(Vec::as_slice).collect();
    let (inverse, d) = adjugate(&refs)?;
    let rhs: [BigInt; BASIS_SIZE] = std::array::from_fn(|k| rows.rhs(basis[k] as usize).clone());
    let lambda = rows.times_matrix(&inverse);
    let sigma = lambda
        .iter()
        .enumerate()
        .map(|(i, l)| {
            l.iter()
                .zip(&rhs)
                .fold(rows.rhs(i) * &d, |acc, (x, b)| acc - x * b)
        })
        .collect();
    Some(BasisView {
        d,
        inverse,
        rhs,
        lambda,
        sigma,
    })
}

impl BasisView {
    /// The coefficient of eps^t in the slack of row `i` (times d; the perturbation of
    /// row r is `b_r eps^r`): `b_i d` for `t = i`, `-lambda_ik b_t` for the basis row
    /// `t = basis[k]`, zero otherwise.
    fn coefficient(&self, rows: &HullRows, basis: &Basis, i: usize, t: u32) -> BigInt {
        if t as usize == i {
            return rows.rhs(i) * &self.d;
        }
        match basis.iter().position(|&b| b == t) {
            Some(k) => -(&self.lambda[i][k] * &self.rhs[k]),
            None => BigInt::zero(),
        }
    }

    /// Compares the lexicographic step lengths `slack_i(eps) / g_i` and
    /// `slack_j(eps) / g_j` of two rows that limit a step (`g > 0`).
    fn compare_steps(
        &self,
        rows: &HullRows,
        basis: &Basis,
        (i, gi): (usize, &BigInt),
        (j, gj): (usize, &BigInt),
    ) -> Ordering {
        let constant = (&self.sigma[i] * gj).cmp(&(&self.sigma[j] * gi));
        if constant != Ordering::Equal {
            return constant;
        }
        let mut indices: Vec<u32> = basis.to_vec();
        indices.push(i as u32);
        indices.push(j as u32);
        indices.sort_unstable();
        indices.dedup();
        for t in indices {
            let ci = self.coefficient(rows, basis, i, t) * gj;
            let cj = self.coefficient(rows, basis, j, t) * gi;
            match ci.cmp(&cj) {
                Ordering::Equal => continue,
                other => return other,
            }
        }
        Ordering::Equal
    }

    /// The basis reached by pivoting out `basis[k]`: the row with the lexicographically
    /// smallest step along the edge that leaves row `basis[k]`.
    fn pivot(&self, rows: &HullRows, basis: &Basis, k: usize) -> Result<Basis, PolarError> {
        // Moving along -r[:, k] lowers row basis[k] by d per unit and keeps the others;
        // row i changes by g_i = -lambda_ik per unit.
        let mut best: Option<(usize, BigInt)> = None;
        for (i, l) in self.lambda.iter().enumerate() {
            if basis.contains(&(i as u32)) {
                continue;
            }
            let g = -&l[k];
            if !g.is_positive() {
                continue;
            }
            let better = match &best {
                None => true,
                Some((j, gj)) => {
                    self.compare_steps(rows, basis, (i, &g), (*j, gj)) == Ordering::Less
                }
            };
            if better {
                best = Some((i, g));
            }
        }
        let (entering, _) = best.ok_or(PolarError::Unbounded)?;
        let mut next = *basis;
        next[k] = entering as u32;
        next.sort_unstable();
        Ok(next)
    }
}

/// All lexicographically feasible bases of the polar of `rows`, in breadth-first order
/// from the start that [`start_basis`] finds; at most `limit` of them.
pub fn lex_bases(rows: &HullRows, limit: usize) -> Result<Vec<Basis>, PolarError> {
    let start = start_basis(rows)?;
    let mut seen: HashSet<Basis> = HashSet::from([start]);
    let mut order = vec![start];
    let mut queue = VecDeque::from([start]);
    while let Some(basis) = queue.pop_front() {
        let view = view(rows, &basis)
            .ok_or_else(|| PolarError::Internal(format!("basis {basis:?} is singular")))?;
        for k in 0..BASIS_SIZE {
            let next = view.pivot(rows, &basis, k)?;
            if seen.insert(next) {
                if order.len() >= limit {
                    return Err(PolarError::TooManyBases(limit));
                }
                order.push(next);
                queue.push_back(next);
            }
        }
    }
    Ok(order)
}

/// A point of the perturbed polar: `y(eps) = base + sum_t coefficient_t eps^t` over the
/// rows t made tight so far.
struct PerturbedPoint {
    base: Vec<Q>,
    terms: Vec<(u32, Vec<Q>)>,
}

/// The perturbed slack of row `i` at `point`, as its constant and its eps coefficients by
/// row index (sorted): `1 + eps^i - p_i . y(eps)`.
fn perturbed_slack(rows: &HullRows, point: &PerturbedPoint, i: usize) -> (Q, Vec<(u32, Q)>) {
    let row = rows.rational_row(i);
    let dot = |v: &[Q]| -> Q { row.iter().zip(v).map(|(a, b)| a * b).sum() };
    let constant = Q::one() - dot(&point.base);
    let mut terms: Vec<(u32, Q)> = point.terms.iter().map(|(t, c)| (*t, -dot(c))).collect();
    match terms.iter_mut().find(|(t, _)| *t as usize == i) {
        Some((_, c)) => *c += Q::one(),
        None => terms.push((i as u32, Q::one())),
    }
    terms.sort_by_key(|(t, _)| *t);
    (constant, terms)
}

/// The lexicographic order of two perturbed quantities given as constant and sorted
/// coefficients.
fn compare_perturbed(a: &(Q, Vec<(u32, Q)>), b: &(Q, Vec<(u32, Q)>)) -> Ordering {
    let c = a.0.cmp(&b.0);
    if c != Ordering::Equal {
        return c;
    }
    let mut indices: Vec<u32> = a.1.iter().chain(&b.1).map(|(t, _)| *t).collect();
    indices.sort_unstable();
    indices.dedup();
    let at = |v: &[(u32, Q)], t: u32| {
        v.iter()
            .find(|(s, _)| *s == t)
            .map_or_else(Q::zero, |(_, c)| c.clone())
    };
    for t in indices {
        let o = at(&a.1, t).cmp(&at(&b.1, t));
        if o != Ordering::Equal {
            return o;
        }
    }
    Ordering::Equal
}

/// A lexicographically feasible basis, found by shooting rays from the origin (strictly
/// inside the perturbed polar): each step moves within the rows made tight so far, along
/// a direction of their null space, until the lexicographically first row stops it; six
/// steps make six independent rows tight.
pub fn start_basis(rows: &HullRows) -> Result<Basis, PolarError> {
    let mut point = PerturbedPoint {
        base: vec![Q::zero(); BASIS_SIZE],
        terms: Vec::new(),
    };
    let mut tight: Vec<u32> = Vec::new();
    while tight.len() < BASIS_SIZE {
        let direction = free_direction(rows, &tight)?;
        let (entering, step) = first_stop(rows, &point, &tight, &direction)
            .or_else(|| {
                let back: Vec<Q> = direction.iter().map(|x| -x).collect();
                first_stop(rows, &point, &tight, &back)
            })
            .ok_or(PolarError::Unbounded)?;
        let (constant, terms, along) = step;
        point.base = add_scaled(&point.base, &along, &constant);
        for (t, c) in terms {
            match point.terms.iter_mut().find(|(s, _)| *s == t) {
                Some((_, v)) => *v = add_scaled(v, &along, &c),
                None => point
                    .terms
                    .push((t, along.iter().map(|x| x * &c).collect())),
            }
        }
        tight.push(entering as u32);
    }
    let mut basis: Basis = [0; BASIS_SIZE];
    basis.copy_from_slice(&tight);
    basis.sort_unstable();
    Ok(basis)
}

/// `a + k b`.
fn add_scaled(a: &[Q], b: &[Q], k: &Q) -> Vec<Q> {
    a.iter().zip(b).map(|(x, y)| x + y * k).collect()
}

/// A non-zero direction orthogonal to the rows `tight` (they are independent and fewer
/// than six).
fn free_direction(rows: &HullRows, tight: &[u32]) -> Result<Vec<Q>, PolarError> {
    if tight.is_empty() {
        let mut d = vec![Q::zero(); BASIS_SIZE];
        d[0] = Q::one();
        return Ok(d);
    }
    let matrix = Matrix::from_rows(
        tight
            .iter()
            .map(|&t| rows.rational_row(t as usize))
            .collect(),
    )
    .map_err(|e| PolarError::Internal(format!("{e:?}")))?;
    matrix
        .null_space()
        .into_iter()
        .next()
        .ok_or_else(|| PolarError::Internal("the tight rows leave no direction".into()))
}

/// The step (the row that stops it first, lexicographically, and the step length as a
/// perturbed quantity, with the direction) when moving from `point` along `direction`;
/// `None` if no row stops it.
#[allow(clippy::type_complexity)]
fn first_stop(
    rows: &HullRows,
    point: &PerturbedPoint,
    tight: &[u32],
    direction: &[Q],
) -> Option<(usize, (Q, Vec<(u32, Q)>, Vec<Q>))> {
    let mut best: Option<(usize, (Q, Vec<(u32, Q)>))> = None;
    for i in 0..rows.len() {
        if tight.contains(&(i as u32)) {
            continue;
        }
        let row = rows.rational_row(i);
        let g: Q = row.iter().zip(direction).map(|(a, b)| a * b).sum();
        if !g.is_positive() {
            continue;
        }
        let (constant, terms) = perturbed_slack(rows, point, i);
        let step = (
            constant / &g,
            terms.into_iter().map(|(t, c)| (t, c / &g)).collect(),
        );
        let better = match &best {
            None => true,
            Some((_, b)) => compare_perturbed(&step, b) == Ordering::Less,
        };
        if better {
            best = Some((i, step));
        }
    }
    best.map(|(i, (c, t))| (i, (c, t, direction.to_vec())))
}

/// The unperturbed vertex `y = r b_B / d` of a basis' view.
pub fn vertex(view: &BasisView) -> Vec<Q> {
    let d = Q::from_bigint(view.d.clone());
    view.inverse
        .iter()
        .map(|row| {
            let sum = row
                .iter()
                .zip(&view.rhs)
                .fold(BigInt::zero(), |acc, (x, b)| acc + x * b);
            Q::from_bigint(sum) / &d
        })
        .collect()
}
