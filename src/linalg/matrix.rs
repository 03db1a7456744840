//! Dense matrices over Q with rank, determinant, null space and linear solve.
//!
//! Every elimination scales each row to a primitive integer row first and then runs
//! fraction-free (Bareiss) elimination, so intermediate numbers stay the size of minors.

use super::integer::{bareiss_echelon, integer_row};
use crate::num::Q;
use num_bigint::BigInt;
use num_traits::Zero;
use std::fmt;

/// A dense `rows x cols` matrix over Q, stored row by row.
#[derive(Clone, PartialEq, Eq)]
pub struct Matrix {
    rows: usize,
    cols: usize,
    data: Vec<Q>,
}

/// Shapes that do not fit: ragged rows, or operands of incompatible sizes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum MatrixError {
    /// Row `row` has `found` entries where the first row has `expected`.
    RaggedRow {
        row: usize,
        expected: usize,
        found: usize,
    },
    /// An operation needed `expected` (rows or entries) and got `found`.
    DimensionMismatch { expected: usize, found: usize },
}

impl fmt::Display for MatrixError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MatrixError::RaggedRow {
                row,
                expected,
                found,
            } => write!(f, "row {row} has {found} entries, expected {expected}"),
            MatrixError::DimensionMismatch { expected, found } => {
                write!(f, "dimension mismatch: expected {expected}, found {found}")
            }
        }
    }
}

impl std::error::Error for MatrixError {}

impl Matrix {
    /// The `rows x cols` zero matrix.
    pub fn zeros(rows: usize, cols: usize) -> Matrix {
        Matrix {
            rows,
            cols,
            data: vec![Q::zero(); rows * cols],
        }
    }

    /// The `n x n` identity.
    pub fn identity(n: usize) -> Matrix {
        let mut m = Matrix::zeros(n, n);
        for i in 0..n {
            m.set(i, i, Q::one());
        }
        m
    }

    /// The matrix with the given rows; an empty list gives the `0 x 0` matrix.
    pub fn from_rows(rows: Vec<Vec<Q>>) -> Result<Matrix, MatrixError> {
        let cols = rows.first().map_or(0, Vec::len);
        let count = rows.len();
        let mut data = Vec::with_capacity(count * cols);
        for (i, row) in rows.into_iter().enumerate() {
            if row.len() != cols {
                return Err(MatrixError::RaggedRow {
                    row: i,
                    expected: cols,
                    found: row.len(),
                });
            }
            data.extend(row);
        }
        Ok(Matrix {
            rows: count,
            cols,
            data,
        })
    }

    /// The matrix of small integers, row by row (for tests and examples).
    pub fn from_int_rows(rows: &[&[i64]]) -> Result<Matrix, MatrixError> {
        Matrix::from_rows(
            rows.iter()
                .map(|r| r.iter().map(|&x| Q::from_int(x)).collect())
                .collect(),
        )
    }

    pub fn rows(&self) -> usize {
        self.rows
    }

    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Row `i` as a slice. Panics if `i >= rows()` (like slice indexing).
    pub fn row(&self, i: usize) -> &[Q] {
        &self.data[i * self.cols..(i + 1) * self.cols]
    }

    /// The entry in row `i`, column `j`. Panics out of range (like slice indexing).
    pub fn get(&self, i: usize, j: usize) -> &Q {
        &self.data[i * self.cols + j]
    }

    /// Sets the entry in row `i`, column `j`. Panics out of range (like slice indexing).
    pub fn set(&mut self, i: usize, j: usize, value: Q) {
        self.data[i * self.cols + j] = value;
    }

    /// All rows, in order.
    pub fn row_iter(&self) -> impl Iterator<Item = &[Q]> {
        (0..self.rows).map(move |i| self.row(i))
    }

    pub fn transpose(&self) -> Matrix {
        let mut t = Matrix::zeros(self.cols, self.rows);
        for i in 0..self.rows {
            for j in 0..self.cols {
                t.set(j, i, self.get(i, j).clone());
            }
        }
        t
    }

    /// The product `self * other`.
    pub fn mul(&self, other: &Matrix) -> Result<Matrix, MatrixError> {
        if self.cols != other.rows {
            return Err(MatrixError::DimensionMismatch {
                expected: self.cols,
                found: other.rows,
            });
        }
        let mut p = Matrix::zeros(self.rows, other.cols);
        for i in 0..self.rows {
            for j in 0..other.cols {
                let v: Q = (0..self.cols)
                    .map(|k| self.get(i, k) * other.get(k, j))
                    .sum();
                p.set(i, j, v);
            }
        }
        Ok(p)
    }

    /// The product `self * x`.
    pub fn mul_vec(&self, x: &[Q]) -> Result<Vec<Q>, MatrixError> {
        if self.cols != x.len() {
            return Err(MatrixError::DimensionMismatch {
                expected: self.cols,
                found: x.len(),
            });
        }
        Ok(self.row_iter().map(|r| super::dot(r, x)).collect())
    }

    /// Rows scaled to primitive integer rows (an extra column `extra` appended, scaled
    /// with its row), and the scales.
    fn integer_rows(&self, extra: Option<&[Q]>) -> (Vec<Vec<BigInt>>, Vec<Q>) {
        self.row_iter()
            .enumerate()
            .map(|(i, r)| {
                let mut row = r.to_vec();
                if let Some(e) = extra {
                    row.push(e[i].clone());
                }
                integer_row(&row)
            })
            .unzip()
    }

    /// The rank.
    pub fn rank(&self) -> usize {
        let (mut m, _) = self.integer_rows(None);
        bareiss_echelon(&mut m, self.cols).pivots.len()
    }

    /// The determinant, or `None` when the matrix is not square.
    pub fn determinant(&self) -> Option<Q> {
        if self.rows != self.cols {
            return None;
        }
        if self.rows == 0 {
            return Some(Q::one());
        }
        let (mut m, scales) = self.integer_rows(None);
        let echelon = bareiss_echelon(&mut m, self.cols);
        if echelon.pivots.len() < self.rows {
            return Some(Q::zero());
        }
        // The last Bareiss pivot is the determinant of the row-permuted integer matrix.
        let n = self.rows;
        let mut det = Q::from_bigint(m[n - 1][n - 1].clone());
        if echelon.odd_swaps {
            det = -det;
        }
        for s in &scales {
            det /= s;
        }
        Some(det)
    }

    /// A basis of `{ x : self * x = 0 }`, each vector a primitive integer vector (as Q).
    /// One vector per non-pivot column, in column order; empty when the columns are
    /// independent.
    pub fn null_space(&self) -> Vec<Vec<Q>> {
        let (mut m, _) = self.integer_rows(None);
        let echelon = bareiss_echelon(&mut m, self.cols);
        let free: Vec<usize> = (0..self.cols)
            .filter(|c| !echelon.pivots.contains(c))
            .collect();
        free.iter()
            .map(|&f| {
                let mut x = vec![Q::zero(); self.cols];
                x[f] = Q::one();
                back_substitute(&m, &echelon.pivots, &mut x, None);
                let (v, _) = integer_row(&x);
                v.into_iter().map(Q::from_bigint).collect()
            })
            .collect()
    }

    /// Some solution of `self * x = b` (free variables set to zero), `None` when there is
    /// none, or an error when `b` has the wrong length.
    pub fn solve(&self, b: &[Q]) -> Result<Option<Vec<Q>>, MatrixError> {
        if b.len() != self.rows {
            return Err(MatrixError::DimensionMismatch {
                expected: self.rows,
                found: b.len(),
            });
        }
        let (mut m, _) = self.integer_rows(Some(b));
        let echelon = bareiss_echelon(&mut m, self.cols);
        let rank = echelon.pivots.len();
        if m[rank..].iter().any(|row| !row[self.cols].is_zero()) {
            return Ok(None);
        }
        let mut x = vec![Q::zero(); self.cols];
        back_substitute(&m, &echelon.pivots, &mut x, Some(self.cols));
        Ok(Some(x))
    }
}

/// Solves the echelon rows for their pivot variables, last row first, with the non-pivot
/// entries of `x` given; `rhs_col` names the right-hand side column (none: zero).
fn back_substitute(m: &[Vec<BigInt>], pivots: &[usize], x: &mut [Q], rhs_col: Option<usize>) {
    for (i, &p) in pivots.iter().enumerate().rev() {
        let row = &m[i];
        let mut acc = match rhs_col {
            Some(c) => Q::from_bigint(row[c].clone()),
            None => Q::zero(),
        };
        for (j, xj) in x.iter().enumerate().skip(p + 1) {
            if !xj.is_zero() && !row[j].is_zero() {
                acc -= Q::from_bigint(row[j].clone()) * xj;
            }
        }
        x[p] = acc / Q::from_bigint(row[p].clone());
    }
}

impl fmt::Debug for Matrix {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_list().entries(self.row_iter()).finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn m(rows: &[&[i64]]) -> Matrix {
        Matrix::from_int_rows(rows).unwrap()
    }

    fn qs(v: &[i64]) -> Vec<Q> {
        v.iter().map(|&x| Q::from_int(x)).collect()
    }

    #[test]
    fn rank_and_determinant_by_hand() {
        // Third row = first + second.
        let a = m(&[&[1, 2, 3], &[4, 5, 6], &[5, 7, 9]]);
        assert_eq!(a.rank(), 2);
        assert_eq!(a.determinant(), Some(Q::zero()));
        // det [[2,0,1],[1,3,2],[1,1,1]] = 2(3-2) - 0 + 1(1-3) = 0.
        assert_eq!(
            m(&[&[2, 0, 1], &[1, 3, 2], &[1, 1, 1]]).determinant(),
            Some(Q::zero())
        );
        // det [[0,1],[1,0]] = -1 (needs a row swap).
        assert_eq!(m(&[&[0, 1], &[1, 0]]).determinant(), Some(Q::from_int(-1)));
        // det [[1/2, 1], [1, 3]] = 3/2 - 1 = 1/2.
        let half = Q::new(1, 2).unwrap();
        let b = Matrix::from_rows(vec![vec![half.clone(), Q::one()], qs(&[1, 3])]).unwrap();
        assert_eq!(b.determinant(), Some(half));
        assert_eq!(m(&[&[1, 2, 3]]).determinant(), None);
        assert_eq!(Matrix::zeros(0, 0).determinant(), Some(Q::one()));
        assert_eq!(Matrix::zeros(3, 4).rank(), 0);
    }

    #[test]
    fn null_space_by_hand() {
        // x + y + z = 0: basis (-1, 1, 0), (-1, 0, 1).
        let a = m(&[&[1, 1, 1]]);
        assert_eq!(a.null_space(), vec![qs(&[-1, 1, 0]), qs(&[-1, 0, 1])]);
        assert!(m(&[&[1, 0], &[0, 1]]).null_space().is_empty());
        // 2x + 4y = 0: (-2, 1).
        assert_eq!(m(&[&[2, 4], &[1, 2]]).null_space(), vec![qs(&[-2, 1])]);
    }

    #[test]
    fn solve_by_hand() {
        // x + y = 3, x - y = 1: (2, 1).
        let a = m(&[&[1, 1], &[1, -1]]);
        assert_eq!(a.solve(&qs(&[3, 1])).unwrap(), Some(qs(&[2, 1])));
        // Inconsistent: x + y = 1, 2x + 2y = 3.
        let b = m(&[&[1, 1], &[2, 2]]);
        assert_eq!(b.solve(&qs(&[1, 3])).unwrap(), None);
        assert_eq!(b.solve(&qs(&[1, 2])).unwrap(), Some(qs(&[1, 0])));
        assert!(b.solve(&qs(&[1])).is_err());
        // 2x = 1 has the solution 1/2.
        assert_eq!(
            m(&[&[2]]).solve(&qs(&[1])).unwrap(),
            Some(vec![Q::new(1, 2).unwrap()])
        );
    }

    #[test]
    fn ragged_rows_are_rejected() {
        let err = Matrix::from_rows(vec![qs(&[1, 2]), qs(&[1])]).unwrap_err();
        assert_eq!(
            err,
            MatrixError::RaggedRow {
                row: 1,
                expected: 2,
                found: 1
            }
        );
    }

    fn small_matrix(rows: usize, cols: usize) -> impl Strategy<Value = Matrix> {
        proptest::collection::vec(-3i64..=3, rows * cols).prop_map(move |v| {
            let rows_v: Vec<Vec<Q>> = v.chunks(cols).map(qs).collect();
            Matrix::from_rows(rows_v).unwrap()
        })
    }

    /// Rank by the independent definition: the largest nonzero minor, by brute force.
    fn rank_by_minors(a: &Matrix) -> usize {
        let (r, c) = (a.rows(), a.cols());
        for k in (1..=r.min(c)).rev() {
            for rs in subsets(r, k) {
                for cs in subsets(c, k) {
                    let sub = Matrix::from_rows(
                        rs.iter()
                            .map(|&i| cs.iter().map(|&j| a.get(i, j).clone()).collect())
                            .collect(),
                    )
                    .unwrap();
                    if !leibniz_det(&sub).is_zero() {
                        return k;
                    }
                }
            }
        }
        0
    }

    fn subsets(n: usize, k: usize) -> Vec<Vec<usize>> {
        if k == 0 {
            return vec![vec![]];
        }
        if n < k {
            return vec![];
        }
        let mut out = subsets(n - 1, k);
        for mut s in subsets(n - 1, k - 1) {
            s.push(n - 1);
            out.push(s);
        }
        out
    }

    /// The Leibniz (cofactor expansion) determinant, independent of elimination.
    fn leibniz_det(a: &Matrix) -> Q {
        let n = a.rows();
        if n == 0 {
            return Q::one();
        }
        let mut total = Q::zero();
        for j in 0..n {
            let minor = Matrix::from_rows(
                (1..n)
                    .map(|i| {
                        (0..n)
                            .filter(|&c| c != j)
                            .map(|c| a.get(i, c).clone())
                            .collect()
                    })
                    .collect(),
            )
            .unwrap_or_else(|_| Matrix::zeros(0, 0));
            let term = a.get(0, j) * leibniz_det(&minor);
            if j % 2 == 0 {
                total += term;
            } else {
                total -= term;
            }
        }
        total
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]

        #[test]
        fn rank_matches_minors(a in small_matrix(3, 4)) {
            prop_assert_eq!(a.rank(), rank_by_minors(&a));
        }

        #[test]
        fn rank_of_product_is_at_most_inner_dimension(
            a in small_matrix(4, 2), b in small_matrix(2, 5)
        ) {
            let p = a.mul(&b).unwrap();
            prop_assert!(p.rank() <= 2);
            prop_assert!(p.rank() <= a.rank().min(b.rank()));
            prop_assert_eq!(p.rank(), rank_by_minors(&p));
        }

        #[test]
        fn determinant_matches_leibniz_and_is_multiplicative(
            a in small_matrix(4, 4), b in small_matrix(4, 4)
        ) {
            let da = a.determinant().unwrap();
            prop_assert_eq!(&da, &leibniz_det(&a));
            let db = b.determinant().unwrap();
            let dab = a.mul(&b).unwrap().determinant().unwrap();
            prop_assert_eq!(dab, da * db);
        }

        #[test]
        fn null_vectors_are_killed_and_complete(a in small_matrix(3, 5)) {
            let ns = a.null_space();
            prop_assert_eq!(ns.len() + a.rank(), 5);
            for v in &ns {
                prop_assert!(a.mul_vec(v).unwrap().iter().all(Q::is_zero));
            }
            let basis = Matrix::from_rows(ns.clone()).unwrap();
            prop_assert_eq!(basis.rank(), ns.len());
        }

        #[test]
        fn solve_is_verified_by_substitution(a in small_matrix(3, 3), x in proptest::collection::vec(-4i64..=4, 3), b in proptest::collection::vec(-4i64..=4, 3)) {
            // A consistent system: b = A x.
            let rhs = a.mul_vec(&qs(&x)).unwrap();
            let sol = a.solve(&rhs).unwrap();
            prop_assert!(sol.is_some());
            prop_assert_eq!(a.mul_vec(&sol.unwrap()).unwrap(), rhs);
            // An arbitrary right-hand side: a solution exists iff rank [A | b] = rank A.
            let bq = qs(&b);
            let aug = Matrix::from_rows(
                (0..3).map(|i| { let mut r = a.row(i).to_vec(); r.push(bq[i].clone()); r }).collect()
            ).unwrap();
            match a.solve(&bq).unwrap() {
                Some(s) => prop_assert_eq!(a.mul_vec(&s).unwrap(), bq),
                None => prop_assert!(aug.rank() > a.rank()),
            }
        }
    }
}
