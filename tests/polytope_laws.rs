//! Laws of the polytope code on random and deliberately degenerate polytopes:
//! Fourier-Motzkin and tuple elimination agree; both agree with a brute-force projection
//! (exact vertex enumeration, projection, brute-force hull facets); every redundancy
//! certificate verifies; cdd files round-trip.

use certify_grasp::num::Q;
use certify_grasp::polytope::canonical::primitive;
use certify_grasp::polytope::cdd::{read_ine, write_ine};
use certify_grasp::polytope::gauss::{rank, rref};
use certify_grasp::polytope::projection::{project, Method};
use certify_grasp::polytope::redundancy::{
    remove_redundancy, verify_redundancy_certificate, RedundancyOutcome,
};
use certify_grasp::polytope::{canonical_form, HPolytope, Inequality};
use proptest::prelude::*;

fn row(a: &[i64], b: i64) -> Inequality {
    Inequality::from_ints(a, b)
}

/// The box [-3, 3]^d.
fn bounding_box(d: usize) -> Vec<Inequality> {
    let mut rows = Vec::new();
    for v in 0..d {
        let mut a = vec![0i64; d];
        a[v] = 1;
        rows.push(row(&a, 3));
        a[v] = -1;
        rows.push(row(&a, 3));
    }
    rows
}

/// The kinds of polytopes generated.
#[derive(Clone, Debug)]
enum Kind {
    Random,
    ThroughOneVertex,
    DuplicatedAndScaled,
    Parallel,
    LowerDimensional,
    Empty,
}

fn kind() -> impl Strategy<Value = Kind> {
    prop_oneof![
        Just(Kind::Random),
        Just(Kind::ThroughOneVertex),
        Just(Kind::DuplicatedAndScaled),
        Just(Kind::Parallel),
        Just(Kind::LowerDimensional),
        Just(Kind::Empty),
    ]
}

/// A bounded polytope in `d` dimensions of the given kind, from raw random integers.
fn build(d: usize, kind: &Kind, raw: &[(Vec<i64>, i64)]) -> HPolytope {
    let mut rows = bounding_box(d);
    for (a, b) in raw {
        let a: Vec<i64> = a[..d].to_vec();
        match kind {
            Kind::Random | Kind::Parallel | Kind::DuplicatedAndScaled => rows.push(row(&a, *b)),
            Kind::ThroughOneVertex => {
                // Every plane through the vertex (1, 1, .., 1): a . x <= a . 1.
                let through: i64 = a.iter().sum();
                rows.push(row(&a, through));
            }
            Kind::LowerDimensional | Kind::Empty => rows.push(row(&a, *b)),
        }
    }
    match kind {
        Kind::DuplicatedAndScaled => {
            let extra: Vec<Inequality> = rows
                .iter()
                .step_by(2)
                .map(|r| r.scaled(&Q::from_int(3)))
                .collect();
            rows.extend(extra);
        }
        Kind::Parallel => {
            let extra: Vec<Inequality> = rows
                .iter()
                .skip(2 * d)
                .map(|r| Inequality::new(r.coeffs.clone(), &r.rhs + &Q::one()))
                .collect();
            rows.extend(extra);
        }
        Kind::LowerDimensional => {
            // x0 + x1 = 1 (d >= 2) as two inequalities.
            let mut a = vec![0i64; d];
            a[0] = 1;
            a[d - 1] += 1;
            rows.push(row(&a, 1));
            let neg: Vec<i64> = a.iter().map(|x| -x).collect();
            rows.push(row(&neg, -1));
        }
        Kind::Empty => {
            let mut a = vec![0i64; d];
            a[0] = 1;
            rows.push(row(&a, -1));
            a[0] = -1;
            rows.push(row(&a, -1));
        }
        _ => {}
    }
    HPolytope::from_inequalities(d, rows)
}

fn raw_rows() -> impl Strategy<Value = Vec<(Vec<i64>, i64)>> {
    prop::collection::vec((prop::collection::vec(-3i64..=3, 4), -2i64..=6), 1..6)
}

/// The exact vertices of a bounded polytope: solutions of every d-subset of rows that are
/// independent, kept when they satisfy all rows.
fn vertices(p: &HPolytope) -> Vec<Vec<Q>> {
    let d = p.dim;
    let n = p.inequalities.len();
    let mut out: Vec<Vec<Q>> = Vec::new();
    let mut subset: Vec<usize> = (0..d).collect();
    if d > n {
        return out;
    }
    loop {
        let rows: Vec<Vec<Q>> = subset
            .iter()
            .map(|&i| {
                let r = &p.inequalities[i];
                let mut v = r.coeffs.clone();
                v.push(r.rhs.clone());
                v
            })
            .collect();
        let (reduced, pivots) = rref(rows, d);
        if pivots.len() == d {
            let x: Vec<Q> = reduced.iter().map(|r| r[d].clone()).collect();
            if p.contains(&x) && !out.contains(&x) {
                out.push(x);
            }
        }
        let Some(i) = (0..d).rev().find(|&i| subset[i] != i + n - d) else {
            break;
        };
        subset[i] += 1;
        for j in i + 1..d {
            subset[j] = subset[j - 1] + 1;
        }
    }
    out
}

fn drop_columns(x: &[Q], drop: &[usize]) -> Vec<Q> {
    x.iter()
        .enumerate()
        .filter(|(i, _)| !drop.contains(i))
        .map(|(_, v)| v.clone())
        .collect()
}

/// The affine dimension of a point set.
fn affine_dim(points: &[&Vec<Q>]) -> usize {
    let Some(first) = points.first() else {
        return 0;
    };
    let diffs: Vec<Vec<Q>> = points[1..]
        .iter()
        .map(|p| p.iter().zip(first.iter()).map(|(a, b)| a - b).collect())
        .collect();
    if diffs.is_empty() {
        0
    } else {
        rank(&diffs)
    }
}

/// Facets of the convex hull of `points` (full-dimensional in `e` dimensions), by brute
/// force: hyperplanes through `e` affinely independent points with all points on one side.
fn hull_facets(points: &[Vec<Q>], e: usize) -> Vec<Inequality> {
    let mut facets: Vec<Inequality> = Vec::new();
    let n = points.len();
    if n < e || e == 0 {
        return facets;
    }
    let mut subset: Vec<usize> = (0..e).collect();
    loop {
        // Normal: null vector of the (e-1) x e difference matrix, via rref of [diffs].
        let base = &points[subset[0]];
        let diffs: Vec<Vec<Q>> = subset[1..]
            .iter()
            .map(|&i| points[i].iter().zip(base).map(|(a, b)| a - b).collect())
            .collect();
        let (reduced, pivots) = if diffs.is_empty() {
            (Vec::new(), Vec::new())
        } else {
            rref(diffs, e)
        };
        if pivots.len() + 1 == e {
            let free = (0..e).find(|c| !pivots.contains(c)).unwrap();
            let mut normal = vec![Q::zero(); e];
            normal[free] = Q::one();
            for (r, &pc) in reduced.iter().zip(&pivots) {
                normal[pc] = -r[free].clone();
            }
            let offset: Q = normal.iter().zip(base).map(|(a, b)| a * b).sum();
            let sides: Vec<Q> = points
                .iter()
                .map(|x| normal.iter().zip(x).map(|(a, b)| a * b).sum::<Q>() - &offset)
                .collect();
            for sign in [1i64, -1] {
                let s = Q::from_int(sign);
                if sides.iter().all(|v| !(v * &s).is_positive()) {
                    let f = primitive(&Inequality::new(
                        normal.iter().map(|a| a * &s).collect(),
                        &offset * &s,
                    ));
                    if !facets.contains(&f) {
                        facets.push(f);
                    }
                }
            }
        }
        let Some(i) = (0..e).rev().find(|&i| subset[i] != i + n - e) else {
            break;
        };
        subset[i] += 1;
        for j in i + 1..e {
            subset[j] = subset[j - 1] + 1;
        }
    }
    facets
}

fn is_empty_result(p: &HPolytope) -> bool {
    p.inequalities.len() == 1
        && p.inequalities[0].is_trivial()
        && p.inequalities[0].rhs.is_negative()
}

fn check_against_brute_force(p: &HPolytope, eliminate: &[usize], result: &HPolytope) {
    let verts = vertices(p);
    if verts.is_empty() {
        assert!(
            is_empty_result(result),
            "P is empty but the projection is {result:?}"
        );
        return;
    }
    let projected: Vec<Vec<Q>> = verts.iter().map(|v| drop_columns(v, eliminate)).collect();
    for y in &projected {
        assert!(
            result.contains(y),
            "projected vertex {y:?} violates {result:?}"
        );
    }
    let refs: Vec<&Vec<Q>> = projected.iter().collect();
    let e = affine_dim(&refs);
    assert_eq!(
        result.dim - result.equalities.len(),
        e,
        "dimension of the projection"
    );
    // Each facet is tight on e affinely independent projected vertices.
    for f in &result.inequalities {
        let tight: Vec<&Vec<Q>> = projected.iter().filter(|y| f.slack(y).is_zero()).collect();
        assert_eq!(affine_dim(&tight) + 1, e, "facet {f:?} is not a facet");
    }
    // Every brute-force hull facet is present (when the projection is full-dimensional).
    if e == result.dim {
        let mut expected = hull_facets(&projected, e);
        expected.sort();
        assert_eq!(
            expected, result.inequalities,
            "facet set differs from brute force"
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn fm_and_tuple_agree_with_brute_force(
        d in 2usize..=4,
        kind in kind(),
        raw in raw_rows(),
        elim_two in any::<bool>(),
        first in 0usize..4,
    ) {
        let p = build(d, &kind, &raw);
        let a = first % d;
        let mut eliminate = vec![a];
        if elim_two && d >= 3 {
            eliminate.push((a + 1) % d);
        }
        let fm = project(&p, &eliminate, Method::FourierMotzkin).unwrap();
        let tuple = project(&p, &eliminate, Method::Tuple).unwrap();
        prop_assert_eq!(&fm.polytope, &tuple.polytope);
        prop_assert_eq!(canonical_form(&fm.polytope), fm.polytope.clone());
        check_against_brute_force(&p, &eliminate, &tuple.polytope);
    }

    #[test]
    fn redundancy_certificates_verify(d in 1usize..=4, kind in kind(), raw in raw_rows()) {
        let d = if matches!(kind, Kind::LowerDimensional) { d.max(2) } else { d };
        let p = build(d, &kind, &raw);
        let outcome = remove_redundancy(&p).unwrap();
        verify_redundancy_certificate(&p, &outcome).unwrap();
        let verts = vertices(&p);
        match &outcome {
            RedundancyOutcome::Empty { .. } => prop_assert!(verts.is_empty()),
            RedundancyOutcome::NonEmpty(r) => {
                prop_assert!(!verts.is_empty());
                // The minimal system has the same vertices.
                let mut again = vertices(&r.minimal_as_inequalities());
                let mut verts = verts;
                again.sort();
                verts.sort();
                prop_assert_eq!(again, verts);
            }
        }
    }

    #[test]
    fn cdd_round_trip(d in 1usize..=5, raw in raw_rows(), den in 1i64..=7, eqs in 0usize..=2) {
        let mut p = build(d.min(4), &Kind::Random, &raw);
        for r in p.inequalities.iter_mut() {
            *r = r.scaled(&Q::new(1, den).unwrap());
        }
        let k = eqs.min(p.inequalities.len());
        p.equalities = p.inequalities.drain(..k).collect();
        let text = write_ine(&p, Some("random"));
        prop_assert_eq!(read_ine(&text).unwrap(), p.clone());
        prop_assert_eq!(write_ine(&read_ine(&text).unwrap(), Some("random")), text);
    }
}

/// `HPolytope` equalities written as two inequalities (so vertex enumeration sees them).
trait AsInequalities {
    fn minimal_as_inequalities(&self) -> HPolytope;
}

impl AsInequalities for certify_grasp::polytope::redundancy::Redundancy {
    fn minimal_as_inequalities(&self) -> HPolytope {
        let m = &self.minimal;
        let mut rows = m.inequalities.clone();
        for e in &m.equalities {
            rows.push(e.clone());
            rows.push(e.scaled(&Q::from_int(-1)));
        }
        HPolytope::from_inequalities(m.dim, rows)
    }
}

#[test]
fn square_pyramid_apex_is_degenerate_but_exact() {
    // Apex (0, 0, 1) lies on four facets; z <= 1 touches only the apex; eliminating z gives
    // the base square |x|, |y| <= 1.
    let p = HPolytope::from_inequalities(
        3,
        vec![
            row(&[0, 0, -1], 0),
            row(&[1, 0, 1], 1),
            row(&[-1, 0, 1], 1),
            row(&[0, 1, 1], 1),
            row(&[0, -1, 1], 1),
            row(&[0, 0, 1], 1),
        ],
    );
    for method in [Method::FourierMotzkin, Method::Tuple] {
        let r = project(&p, &[2], method).unwrap();
        assert_eq!(
            r.polytope.inequalities,
            vec![
                row(&[-1, 0], 1),
                row(&[0, -1], 1),
                row(&[0, 1], 1),
                row(&[1, 0], 1)
            ]
        );
    }
}

#[test]
fn unbounded_projection() {
    // The cone x >= |y|, eliminating y: x >= 0.
    let p = HPolytope::from_inequalities(2, vec![row(&[-1, 1], 0), row(&[-1, -1], 0)]);
    for method in [Method::FourierMotzkin, Method::Tuple] {
        let r = project(&p, &[1], method).unwrap();
        assert_eq!(r.polytope.inequalities, vec![row(&[-1], 0)]);
    }
}

#[test]
fn equalities_pass_through_or_substitute() {
    // z = x + y on the unit square, eliminating x and y: 0 <= z <= 2.
    let mut p = HPolytope::from_inequalities(
        3,
        vec![
            row(&[-1, 0, 0], 0),
            row(&[0, -1, 0], 0),
            row(&[1, 0, 0], 1),
            row(&[0, 1, 0], 1),
        ],
    );
    p.equalities.push(row(&[1, 1, -1], 0));
    for method in [Method::FourierMotzkin, Method::Tuple] {
        let r = project(&p, &[0, 1], method).unwrap();
        assert_eq!(r.polytope.inequalities, vec![row(&[-1], 0), row(&[1], 2)]);
        assert!(r.polytope.equalities.is_empty());
    }
    // Eliminating z only keeps the square and no equality.
    let r = project(&p, &[2], Method::Tuple).unwrap();
    assert_eq!(r.polytope.inequalities.len(), 4);
    // A lower-dimensional projection: x = 1/2 fixed, eliminating y.
    let mut q = p.clone();
    q.equalities = vec![Inequality::new(
        vec![Q::from_int(2), Q::zero(), Q::zero()],
        Q::one(),
    )];
    let r = project(&q, &[1], Method::Tuple).unwrap();
    let f = project(&q, &[1], Method::FourierMotzkin).unwrap();
    assert_eq!(r.polytope, f.polytope);
    assert_eq!(r.polytope.equalities, vec![row(&[2, 0], 1)]);
}
