//! Exact integer linear algebra for contour tracking: every row is scaled to a primitive integer
//! vector (a positive scaling keeps the half-space), so elimination is fraction-free (Bareiss)
//! and every intermediate value is a minor of the input.

use crate::num::Q;
use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};

/// `a . b`.
pub fn dot(a: &[BigInt], b: &[BigInt]) -> BigInt {
    let mut sum = BigInt::zero();
    for (x, y) in a.iter().zip(b) {
        if !x.is_zero() && !y.is_zero() {
            sum += x * y;
        }
    }
    sum
}

pub use crate::linalg::integer::make_primitive;

/// The row `coeffs . x <= rhs` scaled by a positive number to primitive integers: returns
/// `(integer coefficients, integer rhs)`.
pub fn integer_row(coeffs: &[Q], rhs: &Q) -> (Vec<BigInt>, BigInt) {
    let mut lcm = BigInt::one();
    for q in coeffs.iter().chain(std::iter::once(rhs)) {
        lcm = crate::num::lcm(&lcm, q.denom());
    }
    let mut all: Vec<BigInt> = coeffs
        .iter()
        .chain(std::iter::once(rhs))
        .map(|q| q.numer() * (&lcm / q.denom()))
        .collect();
    make_primitive(&mut all);
    let rhs = all.pop().unwrap_or_default();
    (all, rhs)
}

/// The result of fraction-free Gauss-Jordan elimination.
pub struct Reduced {
    /// The reduced rows; the first `pivots.len()` rows are the pivot rows.
    pub rows: Vec<Vec<BigInt>>,
    /// The pivot column of each pivot row.
    pub pivots: Vec<usize>,
    /// The common value of every pivot entry (1 when there is no pivot).
    pub pivot_value: BigInt,
}

/// Fraction-free Gauss-Jordan elimination (Bareiss): after it, pivot row `i` has the common
/// pivot value at column `pivots[i]` and zero at every other pivot column; the rows below the
/// pivot rows are zero. Every division is exact.
pub fn gauss_jordan(mut rows: Vec<Vec<BigInt>>) -> Reduced {
    let cols = rows.first().map_or(0, Vec::len);
    let mut pivots = Vec::new();
    let mut previous = BigInt::one();
    let mut r = 0;
    for c in 0..cols {
        if r == rows.len() {
            break;
        }
        let Some(p) = (r..rows.len()).find(|&i| !rows[i][c].is_zero()) else {
            continue;
        };
        rows.swap(r, p);
        let pivot_row = rows[r].clone();
        let pivot = pivot_row[c].clone();
        for (i, row) in rows.iter_mut().enumerate() {
            if i == r {
                continue;
            }
            let factor = row[c].clone();
            for (x, y) in row.iter_mut().zip(&pivot_row) {
                let value = &pivot * &*x - &factor * y;
                *x = value / &previous;
            }
        }
        previous = pivot;
        pivots.push(c);
        r += 1;
    }
    Reduced {
        rows,
        pivots,
        pivot_value: previous,
    }
}

/// When the rows (all of length `cols`) have rank exactly `cols - 1`, the primitive integer
/// vector spanning their null space (orientation unspecified); otherwise `None`.
pub fn null_vector_of_corank_one(rows: Vec<Vec<BigInt>>, cols: usize) -> Option<Vec<BigInt>> {
    let reduced = gauss_jordan(rows);
    if reduced.pivots.len() + 1 != cols {
        return None;
    }
    let free = (0..cols).find(|c| !reduced.pivots.contains(c))?;
    let mut lambda = vec![BigInt::zero(); cols];
    lambda[free] = reduced.pivot_value.clone();
    for (row, &pc) in reduced.rows.iter().zip(&reduced.pivots) {
        lambda[pc] = -row[free].clone();
    }
    make_primitive(&mut lambda);
    Some(lambda)
}

/// [`null_vector_of_corank_one`] in `i128` arithmetic: `Some(None)` when the rank is not
/// `cols - 1`, `None` when an intermediate value overflows (the caller then uses `BigInt`).
pub fn small_null_vector_of_corank_one(
    mut rows: Vec<Vec<i128>>,
    cols: usize,
) -> Option<Option<Vec<i128>>> {
    let mut pivots = Vec::new();
    let mut previous: i128 = 1;
    let mut r = 0;
    for c in 0..cols {
        if r == rows.len() {
            break;
        }
        let Some(p) = (r..rows.len()).find(|&i| rows[i][c] != 0) else {
            continue;
        };
        rows.swap(r, p);
        let pivot_row = rows[r].clone();
        let pivot = pivot_row[c];
        for (i, row) in rows.iter_mut().enumerate() {
            if i == r {
                continue;
            }
            let factor = row[c];
            for (x, y) in row.iter_mut().zip(&pivot_row) {
                let value = pivot
                    .checked_mul(*x)?
                    .checked_sub(factor.checked_mul(*y)?)?;
                *x = value / previous;
            }
        }
        previous = pivot;
        pivots.push(c);
        r += 1;
    }
    if pivots.len() + 1 != cols {
        return Some(None);
    }
    let Some(free) = (0..cols).find(|c| !pivots.contains(c)) else {
        return Some(None);
    };
    let mut lambda = vec![0i128; cols];
    lambda[free] = previous;
    for (row, &pc) in rows.iter().zip(&pivots) {
        lambda[pc] = row[free].checked_neg()?;
    }
    let g = lambda.iter().fold(0i128, |g, &x| gcd_i128(g, x));
    if g > 1 {
        for x in lambda.iter_mut() {
            *x /= g;
        }
    }
    Some(Some(lambda))
}

fn gcd_i128(a: i128, b: i128) -> i128 {
    let (mut a, mut b) = (a.unsigned_abs(), b.unsigned_abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    i128::try_from(a).unwrap_or(1)
}

/// The columns of `-D B^{-1}` for a non-singular square `B`, with `D = |det B|`: integer
/// vectors (the adjugate's columns, up to sign), the extreme rays of the simplicial cone
/// `{ y : B y <= 0 }`, ray `j` leaving row `j` (`b_j . ray_j = -D`) and keeping the others
/// tight. Returns `(rays, D)`, or `None` when `B` is singular.
pub fn simplicial_rays(b: &[Vec<BigInt>]) -> Option<(Vec<Vec<BigInt>>, BigInt)> {
    let d = b.len();
    let augmented: Vec<Vec<BigInt>> = b
        .iter()
        .enumerate()
        .map(|(i, row)| {
            let mut r = row.clone();
            r.extend((0..d).map(|j| {
                if i == j {
                    BigInt::one()
                } else {
                    BigInt::zero()
                }
            }));
            r
        })
        .collect();
    let reduced = gauss_jordan(augmented);
    if reduced.pivots.len() != d || reduced.pivots.iter().enumerate().any(|(i, &c)| i != c) {
        return None;
    }
    // Left block is p I with p = +-det B, right block is p B^{-1}.
    let negate = reduced.pivot_value.is_positive();
    let rays = (0..d)
        .map(|j| {
            reduced
                .rows
                .iter()
                .map(|row| {
                    if negate {
                        -row[d + j].clone()
                    } else {
                        row[d + j].clone()
                    }
                })
                .collect()
        })
        .collect();
    Some((rays, reduced.pivot_value.abs()))
}

/// An incrementally built echelon basis of the span of integer vectors.
#[derive(Clone, Debug, Default)]
pub struct Span {
    basis: Vec<(usize, Vec<BigInt>)>,
}

impl Span {
    pub fn new() -> Span {
        Span { basis: Vec::new() }
    }

    /// The dimension of the span so far.
    pub fn rank(&self) -> usize {
        self.basis.len()
    }

    /// Adds `v`; returns whether the rank grew.
    pub fn add(&mut self, mut v: Vec<BigInt>) -> bool {
        for (pivot, b) in &self.basis {
            if v[*pivot].is_zero() {
                continue;
            }
            let factor = v[*pivot].clone();
            let scale = &b[*pivot];
            for (x, y) in v.iter_mut().zip(b) {
                if y.is_zero() {
                    *x *= scale;
                } else {
                    *x = scale * &*x - &factor * y;
                }
            }
        }
        match v.iter().position(|x| !x.is_zero()) {
            Some(pivot) => {
                make_primitive(&mut v);
                self.basis.push((pivot, v));
                true
            }
            None => false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn big(rows: &[&[i64]]) -> Vec<Vec<BigInt>> {
        rows.iter()
            .map(|r| r.iter().map(|&x| BigInt::from(x)).collect())
            .collect()
    }

    #[test]
    fn integer_row_is_primitive_and_positively_scaled() {
        let coeffs = [Q::new(1, 2).unwrap(), Q::new(-3, 4).unwrap()];
        let (a, b) = integer_row(&coeffs, &Q::new(5, 6).unwrap());
        assert_eq!(a, vec![BigInt::from(6), BigInt::from(-9)]);
        assert_eq!(b, BigInt::from(10));
    }

    #[test]
    fn null_vector_of_a_rank_two_matrix() {
        // x + y + z = 0, x - y = 0 -> (1, 1, -2).
        let rows = big(&[&[1, 1, 1], &[1, -1, 0], &[2, 0, 1]]);
        let v = null_vector_of_corank_one(rows, 3).unwrap();
        let expected = [1, 1, -2].map(BigInt::from);
        assert!(v == expected || v == expected.map(|x| -x));
        assert!(null_vector_of_corank_one(big(&[&[1, 0, 0]]), 3).is_none());
    }

    #[test]
    fn small_null_vector_agrees_with_the_big_one() {
        let cases: [&[&[i64]]; 4] = [
            &[&[1, 1, 1], &[1, -1, 0], &[2, 0, 1]],
            &[&[3, -1, 4, 1], &[5, 9, -2, 6], &[5, 3, 5, 8]],
            &[&[1, 2], &[2, 4], &[0, 0]],
            &[&[0, 0, 0], &[1, 0, 0]],
        ];
        for rows in cases {
            let cols = rows[0].len();
            let small: Vec<Vec<i128>> = rows
                .iter()
                .map(|r| r.iter().map(|&x| i128::from(x)).collect())
                .collect();
            let fast = small_null_vector_of_corank_one(small, cols).unwrap();
            let slow = null_vector_of_corank_one(big(rows), cols);
            let fast: Option<Vec<BigInt>> = fast.map(|v| v.into_iter().map(BigInt::from).collect());
            assert_eq!(fast, slow);
        }
        let huge = vec![vec![i128::MAX / 2, 3], vec![5, i128::MAX / 3]];
        assert!(small_null_vector_of_corank_one(huge, 2).is_none());
    }

    #[test]
    fn simplicial_rays_invert() {
        let b = big(&[&[2, 1, 0], &[0, 1, 0], &[1, 0, 3]]);
        let (rays, scale) = simplicial_rays(&b).unwrap();
        assert_eq!(scale, BigInt::from(6));
        for (j, ray) in rays.iter().enumerate() {
            for (i, row) in b.iter().enumerate() {
                let value = dot(row, ray);
                if i == j {
                    assert_eq!(value, -scale.clone());
                } else {
                    assert!(value.is_zero());
                }
            }
        }
        assert!(simplicial_rays(&big(&[&[1, 2], &[2, 4]])).is_none());
    }

    #[test]
    fn span_rank() {
        let mut span = Span::new();
        assert!(span.add(vec![BigInt::from(0), BigInt::from(2), BigInt::from(4)]));
        assert!(!span.add(vec![BigInt::from(0), BigInt::from(-1), BigInt::from(-2)]));
        assert!(span.add(vec![BigInt::from(3), BigInt::from(1), BigInt::from(0)]));
        assert!(!span.add(vec![BigInt::from(3), BigInt::from(2), BigInt::from(2)]));
        assert_eq!(span.rank(), 2);
    }
}
