//! Exact Gaussian elimination helpers for the polytope code: primitive integer scaling,
//! reduced row echelon form, null vectors, and fraction-free integer determinants.

use crate::num::Q;
use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};

/// The positive factor `s` that turns `values` into a primitive integer vector (integers
/// with gcd 1), and that vector. An all-zero input gives `s = 1` and zeros.
pub fn primitive_scaling(values: &[Q]) -> (Q, Vec<BigInt>) {
    let mut lcm = BigInt::one();
    for v in values {
        lcm = crate::num::lcm(&lcm, v.denom());
    }
    let scaled: Vec<BigInt> = values
        .iter()
        .map(|v| v.numer() * (&lcm / v.denom()))
        .collect();
    let mut gcd = BigInt::zero();
    for v in &scaled {
        gcd = crate::num::gcd(&gcd, v);
    }
    if gcd.is_zero() {
        return (Q::one(), scaled);
    }
    let ints: Vec<BigInt> = scaled.into_iter().map(|v| v / &gcd).collect();
    let factor = Q::from_bigints(lcm, gcd).unwrap_or_else(Q::one);
    (factor, ints)
}

/// Reduced row echelon form of `rows` (each of the same length): returns the non-zero rows,
/// each with a leading 1 in its pivot column and zeros above and below it, and the pivot
/// columns. Only columns `< pivot_limit` are used as pivots (so an augmented right-hand
/// side column is never a pivot unless asked).
pub fn rref(mut rows: Vec<Vec<Q>>, pivot_limit: usize) -> (Vec<Vec<Q>>, Vec<usize>) {
    let mut pivots = Vec::new();
    let mut rank = 0;
    for col in 0..pivot_limit {
        let Some(found) = (rank..rows.len()).find(|&r| !rows[r][col].is_zero()) else {
            continue;
        };
        rows.swap(rank, found);
        let Some(inv) = rows[rank][col].recip() else {
            continue;
        };
        for v in rows[rank].iter_mut() {
            *v = &*v * &inv;
        }
        let pivot_row = rows[rank].clone();
        for (r, row) in rows.iter_mut().enumerate() {
            if r == rank || row[col].is_zero() {
                continue;
            }
            let factor = row[col].clone();
            for (v, p) in row.iter_mut().zip(&pivot_row) {
                *v -= &factor * p;
            }
        }
        pivots.push(col);
        rank += 1;
    }
    rows.truncate(rank);
    (rows, pivots)
}

/// The rank of a matrix given by rows.
pub fn rank(rows: &[Vec<Q>]) -> usize {
    let width = rows.first().map_or(0, Vec::len);
    rref(rows.to_vec(), width).1.len()
}

/// A non-zero vector `l` with `sum_j l_j * columns[j] == 0` when the columns span a space
/// of dimension exactly `columns.len() - 1` (a one-dimensional dependency), else `None`.
pub fn unique_dependency(columns: &[Vec<Q>]) -> Option<Vec<Q>> {
    let s = columns.len();
    let height = columns.first().map_or(0, Vec::len);
    // Rows of the matrix whose columns are `columns`.
    let rows: Vec<Vec<Q>> = (0..height)
        .map(|i| columns.iter().map(|c| c[i].clone()).collect())
        .collect();
    let (reduced, pivots) = rref(rows, s);
    if pivots.len() + 1 != s {
        return None;
    }
    let free = (0..s).find(|c| !pivots.contains(c))?;
    let mut l = vec![Q::zero(); s];
    l[free] = Q::one();
    for (row, &p) in reduced.iter().zip(&pivots) {
        l[p] = -row[free].clone();
    }
    Some(l)
}

/// The determinant of a square integer matrix, by fraction-free (Bareiss) elimination.
pub fn integer_determinant(mut m: Vec<Vec<BigInt>>) -> BigInt {
    let n = m.len();
    if n == 0 {
        return BigInt::one();
    }
    let mut sign_flip = false;
    let mut previous = BigInt::one();
    for k in 0..n {
        if m[k][k].is_zero() {
            let Some(swap) = (k + 1..n).find(|&r| !m[r][k].is_zero()) else {
                return BigInt::zero();
            };
            m.swap(k, swap);
            sign_flip = !sign_flip;
        }
        for i in k + 1..n {
            for j in k + 1..n {
                let value = (&m[i][j] * &m[k][k] - &m[i][k] * &m[k][j]) / &previous;
                m[i][j] = value;
            }
        }
        previous = m[k][k].clone();
    }
    let det = m[n - 1][n - 1].clone();
    if sign_flip {
        -det
    } else {
        det
    }
}

/// Whether all entries are non-zero and of one sign; returns that sign as +1/-1.
pub fn common_strict_sign(values: &[BigInt]) -> Option<i32> {
    if values.iter().all(Signed::is_positive) {
        Some(1)
    } else if values.iter().all(Signed::is_negative) {
        Some(-1)
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> Q {
        Q::new(n, d).unwrap()
    }

    fn ints(v: &[i64]) -> Vec<BigInt> {
        v.iter().map(|&x| BigInt::from(x)).collect()
    }

    #[test]
    fn primitive_scaling_clears_denominators_and_gcd() {
        let (s, v) = primitive_scaling(&[q(1, 2), q(-3, 4), q(0, 1)]);
        assert_eq!(v, ints(&[2, -3, 0]));
        assert_eq!(s, q(4, 1));
        let (s, v) = primitive_scaling(&[q(6, 1), q(9, 1)]);
        assert_eq!(v, ints(&[2, 3]));
        assert_eq!(s, q(1, 3));
    }

    #[test]
    fn determinant_matches_hand_values() {
        let m = vec![ints(&[2, 0, 1]), ints(&[1, 3, 2]), ints(&[1, 1, 1])];
        // 2*(3-2) - 0 + 1*(1-3) = 0
        assert_eq!(integer_determinant(m), BigInt::zero());
        let m = vec![ints(&[0, 1]), ints(&[1, 0])];
        assert_eq!(integer_determinant(m), BigInt::from(-1));
        let m = vec![ints(&[2, 1, 0]), ints(&[1, 2, 1]), ints(&[0, 1, 2])];
        assert_eq!(integer_determinant(m), BigInt::from(4));
    }

    #[test]
    fn dependency_of_three_plane_vectors() {
        let cols = vec![
            vec![q(1, 1), q(0, 1)],
            vec![q(0, 1), q(1, 1)],
            vec![q(-1, 1), q(-1, 1)],
        ];
        let l = unique_dependency(&cols).unwrap();
        assert_eq!(l, vec![q(1, 1), q(1, 1), q(1, 1)]);
        let two_parallel = vec![vec![q(1, 1), q(2, 1)], vec![q(2, 1), q(4, 1)]];
        let l = unique_dependency(&two_parallel).unwrap();
        assert_eq!(l, vec![q(-2, 1), q(1, 1)]);
        let independent = vec![vec![q(1, 1), q(0, 1)], vec![q(0, 1), q(1, 1)]];
        assert!(unique_dependency(&independent).is_none());
    }

    #[test]
    fn rref_finds_rank() {
        let rows = vec![
            vec![q(1, 1), q(2, 1), q(3, 1)],
            vec![q(2, 1), q(4, 1), q(6, 1)],
            vec![q(0, 1), q(1, 1), q(1, 1)],
        ];
        assert_eq!(rank(&rows), 2);
    }
}
