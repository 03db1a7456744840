//! Canonical form of an H-representation, used to compare facet sets exactly.
//!
//! Each row is scaled by a positive factor to a primitive integer vector (coefficients and
//! right-hand side together have gcd 1). Equalities are replaced by the reduced row echelon
//! form of their span (so two descriptions of the same affine hull agree), then scaled the
//! same way; inequalities are first reduced modulo the equalities (their pivot coefficients
//! cleared), so that rows differing by a multiple of an equality coincide. Rows that read
//! `0 <= b` with `b >= 0` say nothing and are dropped; duplicates are removed; rows are sorted.

use super::gauss::{primitive_scaling, rref};
use super::hrep::{HPolytope, Inequality};
use crate::num::Q;

/// The row scaled by a positive factor to primitive integers (an all-zero row stays zero).
pub fn primitive(row: &Inequality) -> Inequality {
    let mut values = row.coeffs.clone();
    values.push(row.rhs.clone());
    let (_, ints) = primitive_scaling(&values);
    let mut out: Vec<Q> = ints.into_iter().map(Q::from_bigint).collect();
    let rhs = out.pop().unwrap_or_else(Q::zero);
    Inequality { coeffs: out, rhs }
}

/// The canonical equalities: a reduced row echelon basis of their span, each primitive,
/// sorted. Returns the reduced rows (with leading 1s, for reducing inequalities) too.
fn canonical_equalities(p: &HPolytope) -> (Vec<Inequality>, Vec<(usize, Vec<Q>)>) {
    let rows: Vec<Vec<Q>> = p
        .equalities
        .iter()
        .map(|e| {
            let mut v = e.coeffs.clone();
            v.push(e.rhs.clone());
            v
        })
        .collect();
    // Pivot on the right-hand side too, so an inconsistent system becomes `0 == 1`.
    let (reduced, pivots) = rref(rows, p.dim + 1);
    let mut canonical = Vec::new();
    let mut reducers = Vec::new();
    for (row, pivot) in reduced.into_iter().zip(pivots) {
        let (coeffs, rhs) = row.split_at(p.dim);
        canonical.push(primitive(&Inequality::new(coeffs.to_vec(), rhs[0].clone())));
        if pivot < p.dim {
            reducers.push((pivot, row));
        }
    }
    canonical.sort();
    (canonical, reducers)
}

/// The canonical form of `p` (see the module documentation).
pub fn canonical_form(p: &HPolytope) -> HPolytope {
    let (equalities, reducers) = canonical_equalities(p);
    let mut inequalities: Vec<Inequality> = p
        .inequalities
        .iter()
        .map(|row| {
            let mut reduced = row.clone();
            for (pivot, eq) in &reducers {
                let factor = reduced.coeffs[*pivot].clone();
                if factor.is_zero() {
                    continue;
                }
                for (c, e) in reduced.coeffs.iter_mut().zip(eq.iter()) {
                    *c -= &factor * e;
                }
                reduced.rhs -= &factor * &eq[p.dim];
            }
            primitive(&reduced)
        })
        .filter(|row| !row.is_trivial() || row.rhs.is_negative())
        .collect();
    inequalities.sort();
    inequalities.dedup();
    HPolytope {
        dim: p.dim,
        inequalities,
        equalities,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> Q {
        Q::new(n, d).unwrap()
    }

    #[test]
    fn primitive_scales_positively() {
        let row = Inequality::new(vec![q(-1, 2), q(3, 4)], q(-5, 6));
        // times 12: -6, 9, -10 ; gcd 1
        assert_eq!(primitive(&row), Inequality::from_ints(&[-6, 9], -10));
        let row = Inequality::from_ints(&[4, -8], 12);
        assert_eq!(primitive(&row), Inequality::from_ints(&[1, -2], 3));
    }

    #[test]
    fn duplicates_and_scaled_copies_collapse() {
        let p = HPolytope::from_inequalities(
            2,
            vec![
                Inequality::from_ints(&[2, 0], 2),
                Inequality::from_ints(&[0, 1], 1),
                Inequality::from_ints(&[1, 0], 1),
                Inequality::from_ints(&[0, 0], 3),
            ],
        );
        let c = canonical_form(&p);
        assert_eq!(
            c.inequalities,
            vec![
                Inequality::from_ints(&[0, 1], 1),
                Inequality::from_ints(&[1, 0], 1)
            ]
        );
    }

    #[test]
    fn equalities_span_is_canonical() {
        // x + y = 1, x - y = 0  is the same affine space as  2x = 1, 2y = 1.
        let mut a = HPolytope::new(2);
        a.equalities = vec![
            Inequality::from_ints(&[1, 1], 1),
            Inequality::from_ints(&[1, -1], 0),
        ];
        a.inequalities = vec![Inequality::from_ints(&[1, 1], 5)];
        let mut b = HPolytope::new(2);
        b.equalities = vec![
            Inequality::from_ints(&[0, 2], 1),
            Inequality::from_ints(&[2, 0], 1),
        ];
        b.inequalities = vec![Inequality::from_ints(&[1, 1], 5)];
        let (ca, cb) = (canonical_form(&a), canonical_form(&b));
        assert_eq!(ca, cb);
        assert_eq!(
            ca.equalities,
            vec![
                Inequality::from_ints(&[0, 2], 1),
                Inequality::from_ints(&[2, 0], 1)
            ]
        );
        // x + y <= 5 reduces to 0 <= 4 on that line and is dropped.
        assert!(ca.inequalities.is_empty());
    }
}
