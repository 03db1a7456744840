//! A hint for the exact facet test of tuple elimination (`polytope::projection::lifted_facets`):
//! a point believed to satisfy every row of an integer system strictly, found by the float
//! version of the exact face LP, `max t` subject to `r_j . y + 2^(e_j) t <= b_j`, `t <= 1`
//! (with `2^(e_j)` near `|r_j|`, its optimum is a Chebyshev-like centre).
//!
//! The point and the rows tight at the float optimum (a starting basis for the exact LP) are
//! only proposals. It is returned as integers `z` with a common power-of-two
//! scale (`y = z * 2^exponent`), and the caller decides exactly whether `r_j . y < b_j` holds
//! for every row; when it does not, the caller runs its exact LP as if there were no hint.

use super::lp::{FloatLp, FloatStatus};
use crate::lp::problem::Relation;
use num_bigint::BigInt;
use num_traits::{Signed, ToPrimitive, Zero};

/// A point `y = numerators * 2^exponent` (exact once made; how it was found does not matter).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DyadicPoint {
    pub numerators: Vec<BigInt>,
    pub exponent: i32,
}

/// The float solver's budget per hint: the exact LP decides anyway, so a slow float solve is
/// cut short rather than waited for.
const HINT_TIME_LIMIT_SECONDS: f64 = 0.05;

/// Bits kept of each coordinate of the point.
const POINT_BITS: i32 = 60;

/// What the float LP proposes for one system.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct FaceHint {
    /// A point believed strictly inside, when the float depth is positive.
    pub point: Option<DyadicPoint>,
    /// The rows (indices into the system; `rows.len()` for `t <= 1`) tight at the float
    /// optimum, tightest first: a starting basis for the exact LP.
    pub tight: Vec<usize>,
}

/// The float LP's proposal for `{ y in Q^dim : coeffs . y <= rhs }` (rows as integer
/// `(coeffs, rhs)`): an interior point where its depth is positive, and the rows tight at its
/// optimum; empty when the float solver fails or finds the system infeasible.
pub fn face_hint(rows: &[(Vec<BigInt>, BigInt)], exponents: &[u64], dim: usize) -> FaceHint {
    let mut float_rows = Vec::with_capacity(rows.len());
    let mut owners = Vec::with_capacity(rows.len() + 1);
    for (k, ((coeffs, rhs), &exponent)) in rows.iter().zip(exponents).enumerate() {
        let Some((coeffs, rhs)) = weighted_row(coeffs, rhs, exponent) else {
            continue;
        };
        let mut row = coeffs;
        row.push(1.0);
        float_rows.push((row, Relation::LessEq, rhs));
        owners.push(k);
    }
    let mut objective = vec![0.0; dim + 1];
    objective[dim] = 1.0;
    let mut upper = vec![None; dim + 1];
    upper[dim] = Some(1.0);
    let lp = FloatLp {
        maximize: true,
        objective,
        rows: float_rows,
        lower: vec![None; dim + 1],
        upper,
    };
    let Some(solution) = lp.solve_within(HINT_TIME_LIMIT_SECONDS) else {
        return FaceHint::default();
    };
    if solution.status != FloatStatus::Optimal {
        return FaceHint::default();
    }
    let depth = solution.x[dim];
    let mut scored: Vec<(f64, usize)> = lp
        .rows
        .iter()
        .zip(&owners)
        .filter_map(|((row, _, rhs), &k)| {
            let lhs: f64 = row.iter().zip(&solution.x).map(|(a, v)| a * v).sum();
            let residual = (rhs - lhs).abs() / (1.0 + rhs.abs());
            (residual <= TIGHT).then_some((residual, k))
        })
        .collect();
    if (1.0 - depth).abs() <= TIGHT {
        scored.push(((1.0 - depth).abs(), rows.len()));
    }
    scored.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    FaceHint {
        point: (depth > 0.0)
            .then(|| dyadic_point(&solution.x[..dim]))
            .flatten(),
        tight: scored.into_iter().map(|(_, k)| k).collect(),
    }
}

/// Relative residual below which a row counts as tight at the float optimum.
const TIGHT: f64 = 1e-7;

/// The row divided by `2^exponent`, in floats; `None` when an entry is out of range (the
/// row is then left out of the hint, which the exact test does not rely on).
fn weighted_row(coeffs: &[BigInt], rhs: &BigInt, exponent: u64) -> Option<(Vec<f64>, f64)> {
    let coeffs: Vec<f64> = coeffs
        .iter()
        .map(|x| scaled(x, exponent))
        .collect::<Option<_>>()?;
    Some((coeffs, scaled(rhs, exponent)?))
}

/// `x / 2^exponent` in floats, `None` when not finite.
fn scaled(x: &BigInt, exponent: u64) -> Option<f64> {
    // Keep the top 62 bits of |x|: the rounding of a hint.
    let shift = x.bits().saturating_sub(62);
    let top = (x.abs() >> shift).to_f64()?;
    let power = i32::try_from(shift as i64 - exponent as i64).ok()?;
    let value = top * 2f64.powi(power);
    let value = if x.is_negative() { -value } else { value };
    value.is_finite().then_some(value)
}

/// `y` rounded to integers times one power of two, keeping [`POINT_BITS`] bits of the
/// largest coordinate; `None` when a coordinate is not finite.
fn dyadic_point(y: &[f64]) -> Option<DyadicPoint> {
    if y.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let largest = y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    // Below this the scale 2^-exponent would overflow (a garbage point, if a checked one).
    if largest != 0.0 && largest < f64::MIN_POSITIVE * 2f64.powi(POINT_BITS) {
        return None;
    }
    let magnitude = if largest > 0.0 {
        largest.log2().ceil() as i32
    } else {
        0
    };
    let exponent = magnitude - POINT_BITS;
    let numerators = y
        .iter()
        .map(|v| {
            let scaled = (v * 2f64.powi(-exponent)).round();
            num_bigint::BigInt::from(scaled as i128)
        })
        .collect::<Vec<_>>();
    if numerators.iter().all(Zero::is_zero) && largest > 0.0 {
        return None;
    }
    Some(DyadicPoint {
        numerators,
        exponent,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rows(list: &[(&[i64], i64)]) -> Vec<(Vec<BigInt>, BigInt)> {
        list.iter()
            .map(|(c, b)| {
                (
                    c.iter().map(|&x| BigInt::from(x)).collect(),
                    BigInt::from(*b),
                )
            })
            .collect()
    }

    fn value(point: &DyadicPoint, k: usize) -> f64 {
        point.numerators[k].to_f64().unwrap() * 2f64.powi(point.exponent)
    }

    #[test]
    fn the_hint_of_a_square_is_near_its_centre() {
        // 0 <= x <= 2, 0 <= y <= 2 (in huge units, to exercise the shift).
        let big = 1i64 << 40;
        let square = rows(&[
            (&[1, 0], 2),
            (&[-1, 0], 0),
            (&[0, big], 2 * big),
            (&[0, -big], 0),
        ]);
        let point = face_hint(&square, &[1, 1, 41, 41], 2)
            .point
            .expect("a square has depth");
        assert!((value(&point, 0) - 1.0).abs() < 1e-9);
        assert!((value(&point, 1) - 1.0).abs() < 1e-9);
    }

    #[test]
    fn a_flat_or_empty_system_has_no_hint() {
        // x <= 0 and -x <= 0: depth zero.
        let flat = face_hint(&rows(&[(&[1], 0), (&[-1], 0)]), &[1, 1], 1);
        assert_eq!(flat.point, None);
        assert_eq!(flat.tight, vec![0, 1]);
        // x <= -1 and -x <= 0: empty.
        let empty = face_hint(&rows(&[(&[1], -1), (&[-1], 0)]), &[1, 1], 1);
        assert_eq!(empty.point, None);
    }
}
