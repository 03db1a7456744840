//! The paper's projection by Gaussian elimination on `(k+1)`-tuples (sections 3.2.1, 4.1.1).
//!
//! Rows whose eliminated coefficients are all zero ("vertical" rows) pass through. Every
//! other candidate is a positive combination `sum l_i r_i` of a tuple of non-vertical rows
//! whose eliminated-coefficient vectors `v_i` have a one-dimensional, strictly positive
//! dependency `sum l_i v_i = 0` (this is the paper's sign condition at each Gaussian step).
//! For a tuple of `k + 1` rows the dependency is the vector of signed maximal minors
//! `l_i = (-1)^i det(v_j, j != i)`, which must be non-zero and of one sign; the `k x k`
//! minors are computed once per `k`-subset. Tuples where some minor vanishes are the
//! degenerate cases: their dependencies have smaller support, and smaller tuples (sizes
//! `2..=k`) are examined too, by exact null space. These supports are exactly the extreme
//! rays of the projection cone `{u >= 0 : u^T A_elim = 0}`, so the candidates describe the
//! projection exactly (bounded or not, empty or not).
//!
//! The candidates are deduplicated; each is then decided in the lifted space
//! ([`LiftedFaces`]): the equality set `E0` of the lifted polyhedron is found first (one LP
//! when it is full-dimensional), a candidate is a facet iff its face has excess
//! `excess(E0) + 1`, and the projection's equalities are the vertical part of the row space
//! of `E0`. This holds with equalities in the input, a lower-dimensional lift, or an
//! unbounded one, so no LP over the candidates in the projected space is needed. The result
//! is equal to Fourier-Motzkin's after canonicalisation.

use super::lifted_facets::{integer_system, LiftedFaces};
use super::{empty_polytope, substitute_equalities, Projection, ProjectionError, ProjectionStats};
use crate::num::Q;
use crate::polytope::canonical::canonical_form;
use crate::polytope::gauss::{
    common_strict_sign, integer_determinant, primitive_scaling, unique_dependency,
};
use crate::polytope::hrep::{HPolytope, Inequality};
use num_bigint::BigInt;
use num_traits::Zero;
use std::collections::BTreeMap;

/// Calls `f` on every increasing `r`-subset of `0..n`, in lexicographic order.
pub fn for_each_combination(n: usize, r: usize, mut f: impl FnMut(&[usize])) {
    if r > n {
        return;
    }
    let mut c: Vec<usize> = (0..r).collect();
    loop {
        f(&c);
        let Some(i) = (0..r).rev().find(|&i| c[i] != i + n - r) else {
            return;
        };
        c[i] += 1;
        for j in i + 1..r {
            c[j] = c[j - 1] + 1;
        }
    }
}

fn binomial_table(n: usize, r: usize) -> Vec<Vec<usize>> {
    let mut t = vec![vec![0usize; r + 1]; n + 1];
    for row in t.iter_mut() {
        row[0] = 1;
    }
    for i in 1..=n {
        for j in 1..=r.min(i) {
            t[i][j] = t[i - 1][j - 1].saturating_add(t[i - 1][j]);
        }
    }
    t
}

/// The rank of an increasing combination in the combinatorial number system.
fn combination_rank(c: &[usize], binom: &[Vec<usize>]) -> usize {
    c.iter().enumerate().map(|(i, &x)| binom[x][i + 1]).sum()
}

/// Largest number of `k x k` minors stored at once; beyond it they are recomputed.
const MINOR_TABLE_LIMIT: usize = 4_000_000;

/// The most tuples (subsets of 2 to `k + 1` rows) the method examines; beyond, it refuses
/// with [`ProjectionError::TooManyTuples`] before starting. The paper's use, 3 variables
/// and 40 rows, is 102,050 tuples; random test polytopes reach 3.5 million (4 variables,
/// 54 rows); 8 and 28 would be 11.7 million and take minutes.
pub const TUPLE_LIMIT: u128 = 5_000_000;

/// `sum_{s = 2}^{k + 1} C(n, s)`, saturating.
pub fn tuples_examined(n: usize, k: usize) -> u128 {
    let mut total: u128 = 0;
    let mut choose: u128 = 1; // C(n, s), from s = 0
    for s in 1..=(k + 1).min(n) {
        choose = choose.saturating_mul((n + 1 - s) as u128) / s as u128;
        if s >= 2 {
            total = total.saturating_add(choose);
        }
    }
    total
}

/// `sum l_i rows_i`, made primitive.
fn combine(rows: &[&Vec<BigInt>], l: &[BigInt]) -> Vec<BigInt> {
    let width = rows.first().map_or(0, |r| r.len());
    let mut out = vec![BigInt::zero(); width];
    for (row, li) in rows.iter().zip(l) {
        for (o, x) in out.iter_mut().zip(row.iter()) {
            if !x.is_zero() {
                *o += li * x;
            }
        }
    }
    let values: Vec<Q> = out.into_iter().map(Q::from_bigint).collect();
    primitive_scaling(&values).1
}

fn to_inequality(v: &[BigInt]) -> Inequality {
    let mut coeffs: Vec<Q> = v.iter().cloned().map(Q::from_bigint).collect();
    let rhs = coeffs.pop().unwrap_or_else(Q::zero);
    Inequality::new(coeffs, rhs)
}

/// See the module documentation.
pub fn project(p: &HPolytope, eliminate: &[usize]) -> Result<Projection, ProjectionError> {
    let mut stats = ProjectionStats::default();
    let q = substitute_equalities(p, eliminate);
    let elim_cols: Vec<usize> = eliminate
        .iter()
        .copied()
        .filter(|&v| q.inequalities.iter().any(|r| r.involves(v)))
        .collect();
    let k = elim_cols.len();
    // The inequalities' primitive integer rows, then each remaining equality (in kept
    // variables only, after the substitution) as two rows: the faces are decided over all.
    let (lifted_rows, equality_rows) = integer_system(&q);
    let rows = &lifted_rows[..q.inequalities.len()];
    // Each distinct candidate row with the first positive circuit that produced it.
    let mut candidates: BTreeMap<Vec<BigInt>, Vec<usize>> = BTreeMap::new();
    let mut nonvertical: Vec<usize> = Vec::new();
    for (i, row) in rows.iter().enumerate() {
        if elim_cols.iter().all(|&v| row[v].is_zero()) {
            candidates.entry(row.clone()).or_insert_with(|| vec![i]);
        } else {
            nonvertical.push(i);
        }
    }
    let vectors: Vec<Vec<BigInt>> = nonvertical
        .iter()
        .map(|&i| elim_cols.iter().map(|&v| rows[i][v].clone()).collect())
        .collect();
    let n = nonvertical.len();
    let tuples = tuples_examined(n, k);
    if tuples > TUPLE_LIMIT {
        return Err(ProjectionError::TooManyTuples { k, rows: n, tuples });
    }
    if k > 0 {
        let minor = |c: &[usize]| -> BigInt {
            integer_determinant(c.iter().map(|&j| vectors[j].clone()).collect())
        };
        let binom = binomial_table(n, k + 1);
        let table_size = binom[n][k];
        let table: Option<Vec<BigInt>> = (table_size <= MINOR_TABLE_LIMIT).then(|| {
            let mut t = vec![BigInt::zero(); table_size];
            for_each_combination(n, k, |c| t[combination_rank(c, &binom)] = minor(c));
            t
        });
        let mut sub = vec![0usize; k];
        for_each_combination(n, k + 1, |tuple| {
            stats.tuples_checked += 1;
            let mut l = Vec::with_capacity(k + 1);
            for skip in 0..=k {
                let mut pos = 0;
                for (i, &t) in tuple.iter().enumerate() {
                    if i != skip {
                        sub[pos] = t;
                        pos += 1;
                    }
                }
                let det = match &table {
                    Some(t) => t[combination_rank(&sub, &binom)].clone(),
                    None => minor(&sub),
                };
                if det.is_zero() {
                    return;
                }
                l.push(if skip % 2 == 0 { det } else { -det });
            }
            let Some(sign) = common_strict_sign(&l) else {
                return;
            };
            if sign < 0 {
                l.iter_mut().for_each(|x| *x = -x.clone());
            }
            let members: Vec<&Vec<BigInt>> = tuple.iter().map(|&t| &rows[nonvertical[t]]).collect();
            candidates
                .entry(combine(&members, &l))
                .or_insert_with(|| tuple.iter().map(|&t| nonvertical[t]).collect());
        });
        // Degenerate dependencies of smaller support.
        for s in 2..=k {
            for_each_combination(n, s, |tuple| {
                stats.small_tuples_checked += 1;
                let columns: Vec<Vec<Q>> = tuple
                    .iter()
                    .map(|&t| vectors[t].iter().cloned().map(Q::from_bigint).collect())
                    .collect();
                let Some(l) = unique_dependency(&columns) else {
                    return;
                };
                let (_, mut ints) = primitive_scaling(&l);
                let Some(sign) = common_strict_sign(&ints) else {
                    return;
                };
                if sign < 0 {
                    ints.iter_mut().for_each(|x| *x = -x.clone());
                }
                let members: Vec<&Vec<BigInt>> =
                    tuple.iter().map(|&t| &rows[nonvertical[t]]).collect();
                candidates
                    .entry(combine(&members, &ints))
                    .or_insert_with(|| tuple.iter().map(|&t| nonvertical[t]).collect());
            });
        }
    }
    stats.candidates = candidates.len();
    let kept_dim = p.dim - eliminate.len();
    let Some(faces) = LiftedFaces::general(&lifted_rows, q.dim, &elim_cols, &equality_rows)? else {
        return Ok(Projection {
            polytope: empty_polytope(kept_dim),
            stats,
        });
    };
    let mut facets = Vec::new();
    for (row, support) in &candidates {
        if faces.is_facet(support)? {
            facets.push(to_inequality(row).without_columns(eliminate));
        }
    }
    let mut reduced = HPolytope::from_inequalities(kept_dim, facets);
    reduced.equalities = faces
        .hull_equalities()
        .iter()
        .map(|row| to_inequality(row).without_columns(eliminate))
        .collect();
    let polytope = canonical_form(&reduced);
    Ok(Projection { polytope, stats })
}

#[cfg(test)]
mod tests {
    #[test]
    fn tuples_examined_counts_subsets_of_two_to_k_plus_one_rows() {
        assert_eq!(tuples_examined(40, 3), 780 + 9880 + 91390);
        assert_eq!(tuples_examined(28, 8), 11_698_194);
        assert_eq!(tuples_examined(5, 0), 0);
        assert_eq!(tuples_examined(3, 5), 3 + 1);
        assert!(tuples_examined(10_000, 40) > TUPLE_LIMIT);
    }

    use super::*;
    use crate::polytope::projection::{project as project_any, Method};

    #[test]
    fn combinations_in_order() {
        let mut all = Vec::new();
        for_each_combination(4, 2, |c| all.push(c.to_vec()));
        assert_eq!(
            all,
            vec![
                vec![0, 1],
                vec![0, 2],
                vec![0, 3],
                vec![1, 2],
                vec![1, 3],
                vec![2, 3]
            ]
        );
        // Colexicographic ranks are a bijection onto 0..C(4,2).
        let binom = binomial_table(4, 2);
        let mut ranks: Vec<usize> = all.iter().map(|c| combination_rank(c, &binom)).collect();
        ranks.sort_unstable();
        assert_eq!(ranks, (0..6).collect::<Vec<_>>());
    }

    #[test]
    fn cube_shadow_along_two_axes() {
        // The unit cube, eliminating y and z: 0 <= x <= 1.
        let mut rows = Vec::new();
        for v in 0..3 {
            let mut a = vec![0i64; 3];
            a[v] = 1;
            rows.push(Inequality::from_ints(&a, 1));
            a[v] = -1;
            rows.push(Inequality::from_ints(&a, 0));
        }
        let p = HPolytope::from_inequalities(3, rows);
        let r = project_any(&p, &[1, 2], Method::Tuple).unwrap();
        assert_eq!(
            r.polytope.inequalities,
            vec![
                Inequality::from_ints(&[-1], 0),
                Inequality::from_ints(&[1], 1)
            ]
        );
    }

    #[test]
    fn octahedron_projection_matches_fourier_motzkin() {
        // |x| + |y| + |z| <= 1, eliminating z: the diamond |x| + |y| <= 1.
        let mut rows = Vec::new();
        for sx in [-1, 1] {
            for sy in [-1, 1] {
                for sz in [-1, 1] {
                    rows.push(Inequality::from_ints(&[sx, sy, sz], 1));
                }
            }
        }
        let p = HPolytope::from_inequalities(3, rows);
        let t = project_any(&p, &[2], Method::Tuple).unwrap();
        let f = project_any(&p, &[2], Method::FourierMotzkin).unwrap();
        assert_eq!(t.polytope, f.polytope);
        assert_eq!(t.polytope.inequalities.len(), 4);
        let t = project_any(&p, &[0, 2], Method::Tuple).unwrap();
        assert_eq!(
            t.polytope.inequalities,
            vec![
                Inequality::from_ints(&[-1], 1),
                Inequality::from_ints(&[1], 1)
            ]
        );
    }
}
