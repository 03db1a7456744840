//! Fraction-free (Bareiss) elimination on integer matrices, and the scaling of rational rows
//! to primitive integer rows that lets exact code work on integers.
//!
//! Bareiss' rule divides every updated entry by the previous pivot; the division is exact
//! because each entry is a minor of the input, so numbers stay as small as determinants.

use crate::num::Q;
use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};

/// A primitive integer row `v` and the positive rational `scale` with `v = scale * row`
/// (the entries of `v` have no common factor). A zero row gives zeros and scale one.
pub fn integer_row(row: &[Q]) -> (Vec<BigInt>, Q) {
    let mut lcm = BigInt::one();
    for q in row {
        if !q.is_zero() {
            lcm = crate::num::lcm(&lcm, q.denom());
        }
    }
    let scaled: Vec<BigInt> = row.iter().map(|q| q.numer() * (&lcm / q.denom())).collect();
    let mut gcd = BigInt::zero();
    for v in &scaled {
        gcd = crate::num::gcd(&gcd, v);
    }
    if gcd.is_zero() {
        return (scaled, Q::one());
    }
    let primitive = scaled.into_iter().map(|v| v / &gcd).collect();
    let scale = Q::from_bigints(lcm, gcd).unwrap_or_else(Q::one);
    (primitive, scale)
}

/// A rational point written as integer numerators over one positive common denominator,
/// so that testing integer rows against it needs no rational arithmetic (no gcd per step).
pub struct CommonDenominator {
    values: Vec<Q>,
    numerators: Vec<BigInt>,
    denominator: BigInt,
}

impl CommonDenominator {
    /// The point `x` over the least common denominator of its coordinates.
    pub fn of(x: &[Q]) -> CommonDenominator {
        let denominator = x
            .iter()
            .fold(BigInt::one(), |acc, q| crate::num::lcm(&acc, q.denom()));
        let numerators = x
            .iter()
            .map(|q| q.numer() * (&denominator / q.denom()))
            .collect();
        CommonDenominator {
            values: x.to_vec(),
            numerators,
            denominator,
        }
    }

    /// How `row . x` compares with `rhs`, exactly. Coefficients beyond the point's length
    /// are ignored, missing ones count as zero (as in `linalg::dot`).
    pub fn compare(&self, row: &[Q], rhs: &Q) -> std::cmp::Ordering {
        if !rhs.is_integer() || row.iter().any(|a| !a.is_integer()) {
            return super::dot(row, &self.values).cmp(rhs);
        }
        let mut lhs = BigInt::zero();
        for (a, n) in row.iter().zip(&self.numerators) {
            if !a.is_zero() && !n.is_zero() {
                lhs += a.numer() * n;
            }
        }
        lhs.cmp(&(rhs.numer() * &self.denominator))
    }
}

/// The signed volume and first moment of a closed polygon mesh by fan tetrahedra against
/// the origin, summed as integers: every vertex is written over the common denominator `L`
/// of all coordinates (`crate::num::points_over_common_denominator`), so the sums take no gcd
/// (summing fractions reduces every partial sum, and with distinct denominators those grow
/// with each term: 42 vertices with 2,000-digit denominators took minutes).
pub struct FanIntegrals {
    /// `sum det(P_0, P_a, P_b)`: six times the signed volume, times `L^3`.
    pub volume: BigInt,
    /// `sum det(P_0, P_a, P_b) (P_0 + P_a + P_b)`: 24 times the first moment, times `L^4`.
    pub moment: [BigInt; 3],
    /// `L`.
    pub common: BigInt,
}

impl FanIntegrals {
    /// With `L p = c_p P_p` (`crate::num::CommonPoints`), `det(L p_0, L p_a, L p_b)` is the
    /// small determinant `det(P_0, P_a, P_b)` times three cofactors, and the moment is
    /// `sum_p (L p) W_p`, `W_p` the sum of the determinants of the tetrahedra at p.
    pub fn of(vertices: &[super::Vec3], polygons: &[Vec<usize>]) -> FanIntegrals {
        let points = crate::num::points_over_common_denominator(
            vertices.iter().map(|v| [&v.0[0], &v.0[1], &v.0[2]]),
        );
        let (small, cofactor) = (&points.small, &points.cofactor);
        let mut volume = BigInt::zero();
        let mut weight = vec![BigInt::zero(); vertices.len()];
        for polygon in polygons {
            let Some(&p0) = polygon.first() else {
                continue;
            };
            for w in polygon[1..].windows(2) {
                let (a, b) = (w[0], w[1]);
                let (x, y, z) = (&small[p0], &small[a], &small[b]);
                let mut d = &x[0] * (&y[1] * &z[2] - &y[2] * &z[1])
                    + &x[1] * (&y[2] * &z[0] - &y[0] * &z[2])
                    + &x[2] * (&y[0] * &z[1] - &y[1] * &z[0]);
                for c in [&cofactor[p0], &cofactor[a], &cofactor[b]] {
                    if !c.is_one() {
                        d *= c;
                    }
                }
                for v in [p0, a, b] {
                    weight[v] += &d;
                }
                volume += d;
            }
        }
        let mut moment: [BigInt; 3] = Default::default();
        for (v, w) in weight.iter().enumerate() {
            if w.is_zero() {
                continue;
            }
            let scaled = if cofactor[v].is_one() {
                w.clone()
            } else {
                w * &cofactor[v]
            };
            for k in 0..3 {
                moment[k] += &small[v][k] * &scaled;
            }
        }
        FanIntegrals {
            volume,
            moment,
            common: points.common,
        }
    }

    /// Six times the signed volume.
    pub fn volume6(&self) -> Q {
        Q::from_bigints(self.volume.clone(), self.common.pow(3)).unwrap_or_else(Q::zero)
    }

    /// The centre of mass `moment / (4 L volume)`, or `None` for zero volume.
    pub fn centre(&self) -> Option<[Q; 3]> {
        let d = &self.volume * &self.common * BigInt::from(4);
        if d.is_zero() {
            return None;
        }
        let [x, y, z] = self.moment.clone().map(|m| Q::from_bigints(m, d.clone()));
        Some([x?, y?, z?])
    }
}

/// Divides the vector by the gcd of its entries (no-op for the zero vector). The direction and
/// the orientation are kept.
pub fn make_primitive(v: &mut [BigInt]) {
    let mut g = BigInt::zero();
    for x in v.iter() {
        if !x.is_zero() {
            g = crate::num::gcd(&g, x);
            if g.is_one() {
                return;
            }
        }
    }
    if g.is_zero() || g.is_one() {
        return;
    }
    for x in v.iter_mut() {
        *x /= &g;
    }
}

/// The integer dot product.
pub fn int_dot(a: &[BigInt], b: &[BigInt]) -> BigInt {
    let mut acc = BigInt::zero();
    for (x, y) in a.iter().zip(b) {
        if !x.is_zero() && !y.is_zero() {
            acc += x * y;
        }
    }
    acc
}

/// `v` as machine integers when every entry has magnitude below `2^bits` (`bits <= 63`).
pub fn to_small(v: &[BigInt], bits: u32) -> Option<Vec<i64>> {
    let limit = 1i64 << bits.min(62);
    v.iter()
        .map(|x| {
            i64::try_from(x)
                .ok()
                .filter(|y| y.unsigned_abs() < limit.unsigned_abs())
        })
        .collect()
}

/// `v` as `i128` when every entry has magnitude below `2^bits` (`bits <= 126`).
pub fn to_wide(v: &[BigInt], bits: u32) -> Option<Vec<i128>> {
    let limit = 1u128 << bits.min(126);
    v.iter()
        .map(|x| i128::try_from(x).ok().filter(|y| y.unsigned_abs() < limit))
        .collect()
}

/// How many bits a vector's entries may have so that [`wide_dot`] with rows of entries
/// below `2^31` cannot overflow for `terms` terms.
pub fn wide_bits(terms: usize) -> u32 {
    let log = usize::BITS - terms.leading_zeros();
    126u32.saturating_sub(31 + log)
}

/// The dot product of a row with entries below `2^31` and a vector with entries below
/// `2^wide_bits(len)`: every product is below `2^(126 - log2 len)`, so the sum fits `i128`.
pub fn wide_dot(row: &[i64], v: &[i128]) -> i128 {
    row.iter().zip(v).map(|(&a, &b)| i128::from(a) * b).sum()
}

/// The result of fraction-free forward elimination: the matrix is in row echelon form, the
/// first `pivots.len()` rows are nonzero with their leading entries in the columns `pivots`.
#[derive(Clone, Debug)]
pub struct Echelon {
    /// Pivot column of each nonzero row, increasing.
    pub pivots: Vec<usize>,
    /// The number of row swaps done, modulo 2 (`true` for odd).
    pub odd_swaps: bool,
    /// `order[i]` is the input row now at position `i`.
    pub order: Vec<usize>,
}

/// Bareiss forward elimination in place over the first `cols` columns (later columns, such
/// as a right-hand side, are carried along). Returns the pivot structure.
pub fn bareiss_echelon(m: &mut [Vec<BigInt>], cols: usize) -> Echelon {
    let rows = m.len();
    let width = m.first().map_or(0, Vec::len);
    let mut order: Vec<usize> = (0..rows).collect();
    let mut pivots = Vec::new();
    let mut odd_swaps = false;
    let mut prev = BigInt::one();
    let mut r = 0;
    for col in 0..cols {
        if r == rows {
            break;
        }
        let Some(found) = (r..rows).find(|&i| !m[i][col].is_zero()) else {
            continue;
        };
        if found != r {
            m.swap(found, r);
            order.swap(found, r);
            odd_swaps = !odd_swaps;
        }
        let (top, bottom) = m.split_at_mut(r + 1);
        let pivot_row = &top[r];
        let pivot = pivot_row[col].clone();
        for row in bottom.iter_mut() {
            let factor = std::mem::take(&mut row[col]);
            for j in col + 1..width {
                let v = &pivot * &row[j] - &factor * &pivot_row[j];
                row[j] = if prev.is_one() { v } else { v / &prev };
            }
        }
        prev = pivot;
        pivots.push(col);
        r += 1;
    }
    Echelon {
        pivots,
        odd_swaps,
        order,
    }
}

/// For a square nonsingular integer matrix `a` (given by rows), a pair `(r, d)` with
/// `a * r = d * I` and `d > 0`; `r` is plus or minus the adjugate and `d = |det a|`.
/// `None` when `a` is singular or not square.
pub fn adjugate(a: &[&[BigInt]]) -> Option<(Vec<Vec<BigInt>>, BigInt)> {
    let n = a.len();
    if a.iter().any(|row| row.len() != n) {
        return None;
    }
    // Fraction-free Gauss-Jordan on [a | I]: the left block ends as d I, the right as d a^-1.
    let mut m: Vec<Vec<BigInt>> = a
        .iter()
        .enumerate()
        .map(|(i, row)| {
            let mut v = row.to_vec();
            v.extend((0..n).map(|j| {
                if i == j {
                    BigInt::one()
                } else {
                    BigInt::zero()
                }
            }));
            v
        })
        .collect();
    let mut prev = BigInt::one();
    for k in 0..n {
        let found = (k..n).find(|&i| !m[i][k].is_zero())?;
        m.swap(found, k);
        let pivot_row = m[k].clone();
        let pivot = pivot_row[k].clone();
        for (i, row) in m.iter_mut().enumerate() {
            if i == k {
                continue;
            }
            let factor = std::mem::take(&mut row[k]);
            for j in 0..2 * n {
                if j == k {
                    continue;
                }
                let mut v = &pivot * &row[j];
                if !factor.is_zero() && !pivot_row[j].is_zero() {
                    v -= &factor * &pivot_row[j];
                }
                row[j] = if prev.is_one() { v } else { v / &prev };
            }
        }
        prev = pivot;
    }
    let negate = prev.is_negative();
    let r = m
        .into_iter()
        .map(|row| {
            row.into_iter()
                .skip(n)
                .map(|v| if negate { -v } else { v })
                .collect()
        })
        .collect();
    Some((r, prev.abs()))
}

/// Indices (into `rows`, in increasing order of consideration) of a maximal linearly
/// independent subset, chosen greedily: `preferred` first, then all rows in order, stopping
/// at `limit` rows. Also returns the echelon basis of their span (as reduced integer rows).
pub fn independent_rows(
    rows: &[&[BigInt]],
    preferred: &[usize],
    limit: usize,
) -> (Vec<usize>, Vec<Vec<BigInt>>) {
    let mut chosen = Vec::new();
    // Echelon rows with their pivot columns; each new row is reduced against them.
    let mut basis: Vec<(usize, Vec<BigInt>)> = Vec::new();
    let mut seen = vec![false; rows.len()];
    let candidates = preferred
        .iter()
        .copied()
        .chain(0..rows.len())
        .filter(|&i| i < rows.len());
    for i in candidates {
        if chosen.len() == limit {
            break;
        }
        if seen[i] {
            continue;
        }
        seen[i] = true;
        let mut v = rows[i].to_vec();
        for (pc, b) in &basis {
            if v[*pc].is_zero() {
                continue;
            }
            let (f, g) = (b[*pc].clone(), v[*pc].clone());
            for (x, y) in v.iter_mut().zip(b) {
                *x = &f * &*x - &g * y;
            }
            let mut gcd = BigInt::zero();
            for x in &v {
                gcd = crate::num::gcd(&gcd, x);
            }
            if !gcd.is_zero() && !gcd.is_one() {
                for x in v.iter_mut() {
                    *x = &*x / &gcd;
                }
            }
        }
        if let Some(pc) = v.iter().position(|x| !x.is_zero()) {
            chosen.push(i);
            basis.push((pc, v));
        }
    }
    (chosen, basis.into_iter().map(|(_, v)| v).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ints(v: &[i64]) -> Vec<BigInt> {
        v.iter().map(|&x| BigInt::from(x)).collect()
    }

    #[test]
    fn wide_dot_agrees_with_big_dot() {
        let a = ints(&[(1 << 31) - 1, -((1 << 31) - 1), 7]);
        let bits = wide_bits(3);
        assert_eq!(bits, 126 - 31 - 2);
        let big: BigInt = (BigInt::one() << bits) - 1;
        let b = vec![big.clone(), -big, BigInt::from(-5)];
        let (sa, sb) = (to_small(&a, 31).unwrap(), to_wide(&b, bits).unwrap());
        assert_eq!(BigInt::from(wide_dot(&sa, &sb)), int_dot(&a, &b));
        assert!(to_small(&ints(&[1 << 31]), 31).is_none());
        assert!(to_small(&[BigInt::from(i64::MIN)], 62).is_none());
        let too_big: BigInt = BigInt::one() << bits;
        assert!(to_wide(&[too_big], bits).is_none());
    }

    #[test]
    fn integer_row_is_primitive_and_scaled_positively() {
        let row = [Q::new(1, 2).unwrap(), Q::new(-3, 4).unwrap(), Q::zero()];
        let (v, s) = integer_row(&row);
        assert_eq!(v, ints(&[2, -3, 0]));
        assert_eq!(s, Q::from_int(4));
        let (v, s) = integer_row(&[Q::from_int(6), Q::from_int(-4)]);
        assert_eq!(v, ints(&[3, -2]));
        assert_eq!(s, Q::new(1, 2).unwrap());
        let (v, s) = integer_row(&[Q::zero(), Q::zero()]);
        assert_eq!(v, ints(&[0, 0]));
        assert_eq!(s, Q::one());
    }

    #[test]
    fn adjugate_of_a_2x2_matrix() {
        // [[2, 1], [7, 4]] has determinant 1 and inverse [[4, -1], [-7, 2]].
        let a = [ints(&[2, 1]), ints(&[7, 4])];
        let rows: Vec<&[BigInt]> = a.iter().map(Vec::as_slice).collect();
        let (r, d) = adjugate(&rows).unwrap();
        assert_eq!(d, BigInt::from(1));
        assert_eq!(r, vec![ints(&[4, -1]), ints(&[-7, 2])]);
        // [[0, 1], [1, 0]] has determinant -1: r = -adj = -[[0, -1], [-1, 0]].
        let b = [ints(&[0, 1]), ints(&[1, 0])];
        let rows: Vec<&[BigInt]> = b.iter().map(Vec::as_slice).collect();
        let (r, d) = adjugate(&rows).unwrap();
        assert_eq!(d, BigInt::from(1));
        assert_eq!(r, vec![ints(&[0, 1]), ints(&[1, 0])]);
        let singular = [ints(&[1, 2]), ints(&[2, 4])];
        let rows: Vec<&[BigInt]> = singular.iter().map(Vec::as_slice).collect();
        assert!(adjugate(&rows).is_none());
    }

    #[test]
    fn independent_rows_skips_combinations() {
        let a = [
            ints(&[1, 0, 1]),
            ints(&[2, 0, 2]),
            ints(&[0, 1, 0]),
            ints(&[1, 1, 1]),
            ints(&[0, 0, 5]),
        ];
        let rows: Vec<&[BigInt]> = a.iter().map(Vec::as_slice).collect();
        let (chosen, _) = independent_rows(&rows, &[], 3);
        assert_eq!(chosen, vec![0, 2, 4]);
        let (chosen, _) = independent_rows(&rows, &[3, 1], 3);
        // Row 2 = row 3 - row 1 / 2 once rows 3 and 1 are in.
        assert_eq!(chosen, vec![3, 1, 4]);
    }
}
