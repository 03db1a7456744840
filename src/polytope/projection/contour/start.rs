//! The first contour vertex: a vertex of P maximising a vertical objective, found exactly.
//!
//! An exact LP gives a feasible (normally optimal) point; it is purified to a vertex without
//! lowering the objective (steps along the null space of the tight rows), then improved along
//! the edges of P (the extreme rays of the tangent cone) until no edge raises the objective:
//! the vertex is then optimal, whatever the LP returned, so it lies on the contour.

use super::bits::Bits;
use super::cone::tangent_rays;
use super::int::{dot, gauss_jordan, make_primitive};
use super::{ContourError, System, Vertex};
use crate::lp::{maximize_inequalities, LpOutcome};
use crate::num::Q;
use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};

/// Checks that P is not empty.
pub(super) fn feasible(sys: &System) -> Result<(), ContourError> {
    feasible_point(sys, &vec![BigInt::zero(); sys.d]).map(|_| ())
}

/// A vertex of P maximising `objective` (which is zero on the eliminated coordinates).
pub(super) fn vertex(sys: &System, objective: &[BigInt]) -> Result<Vertex, ContourError> {
    let (x, den) = feasible_point(sys, objective)?;
    let v = purify(sys, objective, x, den)?;
    improve(sys, objective, v)
}

/// An exact LP optimum of `objective` over P (any feasible point would do), homogenised.
fn feasible_point(
    sys: &System,
    objective: &[BigInt],
) -> Result<(Vec<BigInt>, BigInt), ContourError> {
    let c: Vec<Q> = objective.iter().cloned().map(Q::from_bigint).collect();
    let rows: Vec<(Vec<Q>, Q)> = sys
        .rows
        .iter()
        .zip(&sys.rhs)
        .map(|(a, b)| {
            (
                a.iter().cloned().map(Q::from_bigint).collect(),
                Q::from_bigint(b.clone()),
            )
        })
        .collect();
    let x = match maximize_inequalities(&c, &rows) {
        LpOutcome::Optimal(solution) => solution.x,
        LpOutcome::Unbounded(_) => return Err(ContourError::Unbounded),
        LpOutcome::Infeasible(_) => return Err(ContourError::Empty),
    };
    if x.len() != sys.d {
        return Err(ContourError::Lp(
            "the LP solution has the wrong length".into(),
        ));
    }
    homogenise(&x).ok_or(ContourError::Internal("empty point"))
}

/// `x` as `(integer vector, positive common denominator)`, primitive.
fn homogenise(x: &[Q]) -> Option<(Vec<BigInt>, BigInt)> {
    let mut den = BigInt::one();
    for q in x {
        den = crate::num::lcm(&den, q.denom());
    }
    let mut v: Vec<BigInt> = x.iter().map(|q| q.numer() * (&den / q.denom())).collect();
    v.push(den);
    make_primitive(&mut v);
    let den = v.pop()?;
    Some((v, den))
}

/// The slacks `b den - a . x` and the rows where they vanish; an error if any is negative.
fn tight_rows(
    sys: &System,
    x: &[BigInt],
    den: &BigInt,
) -> Result<(Vec<BigInt>, Bits), ContourError> {
    let slacks: Vec<BigInt> = sys
        .rows
        .iter()
        .zip(&sys.rhs)
        .map(|(a, b)| b * den - dot(a, x))
        .collect();
    let mut tight = Bits::empty(sys.n());
    for (i, s) in slacks.iter().enumerate() {
        if s.is_negative() {
            return Err(ContourError::Lp("the LP solution violates a row".into()));
        }
        if s.is_zero() {
            tight.insert(i);
        }
    }
    Ok((slacks, tight))
}

/// Moves `x / den` along `direction` as far as P allows; `None` when nothing blocks.
fn step(
    sys: &System,
    x: &[BigInt],
    den: &BigInt,
    slacks: &[BigInt],
    direction: &[BigInt],
) -> Option<(Vec<BigInt>, BigInt)> {
    let mut best: Option<(usize, BigInt)> = None;
    for (i, a) in sys.rows.iter().enumerate() {
        let rate = dot(a, direction);
        if !rate.is_positive() {
            continue;
        }
        let better = match &best {
            None => true,
            Some((j, rate_j)) => &slacks[i] * rate_j < &slacks[*j] * &rate,
        };
        if better {
            best = Some((i, rate));
        }
    }
    let (j, rate_j) = best?;
    let mut v: Vec<BigInt> = x
        .iter()
        .zip(direction)
        .map(|(xi, yi)| xi * &rate_j + &slacks[j] * yi)
        .collect();
    v.push(den * &rate_j);
    make_primitive(&mut v);
    let den = v.pop()?;
    Some((v, den))
}

/// Steps inside the face of `x` until the tight rows have full rank, never lowering the
/// objective.
fn purify(
    sys: &System,
    objective: &[BigInt],
    mut x: Vec<BigInt>,
    mut den: BigInt,
) -> Result<Vertex, ContourError> {
    loop {
        let (slacks, tight) = tight_rows(sys, &x, &den)?;
        let rows: Vec<Vec<BigInt>> = tight.iter().map(|i| sys.rows[i].clone()).collect();
        let Some(mut direction) = null_direction(rows, sys.d) else {
            return Ok(Vertex {
                x,
                den,
                tight,
                seed: None,
            });
        };
        if dot(objective, &direction).is_negative() {
            direction.iter_mut().for_each(|y| *y = -y.clone());
        }
        let gain = dot(objective, &direction);
        let moved = match step(sys, &x, &den, &slacks, &direction) {
            Some(next) => next,
            None if gain.is_positive() => return Err(ContourError::Unbounded),
            None => {
                direction.iter_mut().for_each(|y| *y = -y.clone());
                step(sys, &x, &den, &slacks, &direction).ok_or(ContourError::Unbounded)?
            }
        };
        (x, den) = moved;
    }
}

/// A non-zero vector in the null space of `rows`, or `None` when they have rank `d`.
fn null_direction(rows: Vec<Vec<BigInt>>, d: usize) -> Option<Vec<BigInt>> {
    let reduced = if rows.is_empty() {
        return Some(
            (0..d)
                .map(|i| {
                    if i == 0 {
                        BigInt::one()
                    } else {
                        BigInt::zero()
                    }
                })
                .collect(),
        );
    } else {
        gauss_jordan(rows)
    };
    let free = (0..d).find(|c| !reduced.pivots.contains(c))?;
    let mut y = vec![BigInt::zero(); d];
    y[free] = reduced.pivot_value.clone();
    for (row, &pc) in reduced.rows.iter().zip(&reduced.pivots) {
        y[pc] = -row[free].clone();
    }
    make_primitive(&mut y);
    Some(y)
}

/// Walks edges of P that raise the objective until none does: the vertex is then optimal.
fn improve(sys: &System, objective: &[BigInt], mut v: Vertex) -> Result<Vertex, ContourError> {
    loop {
        let (_, rays) = tangent_rays(&sys.rows, &v.tight, sys.n(), None)
            .ok_or(ContourError::Internal("purified point is not a vertex"))?;
        let Some(ray) = rays
            .iter()
            .find(|r| dot(objective, &r.direction).is_positive())
        else {
            return Ok(v);
        };
        let (slacks, _) = tight_rows(sys, &v.x, &v.den)?;
        let (x, den) =
            step(sys, &v.x, &v.den, &slacks, &ray.direction).ok_or(ContourError::Unbounded)?;
        let (_, tight) = tight_rows(sys, &x, &den)?;
        v = Vertex {
            x,
            den,
            tight,
            seed: None,
        };
    }
}
