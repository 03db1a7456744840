//! Contour tracking against a brute-force projection: enumerate the vertices of P exactly
//! (every d-subset of rows), project them, and take the facets of their hull by brute force
//! (every hyperplane through (d-k) projected points with all points on one side).

use certify_grasp::num::Q;
use certify_grasp::polytope::projection::contour::{contour_project, ContourError};
use certify_grasp::polytope::{HPolytope, Inequality};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Zero};
use proptest::prelude::*;

type Facet = (Vec<BigInt>, BigInt);

/// Row-reduces `m` over Q; returns the reduced rows and the pivot columns.
fn rref(mut m: Vec<Vec<Q>>) -> (Vec<Vec<Q>>, Vec<usize>) {
    let cols = m.first().map_or(0, Vec::len);
    let mut pivots = Vec::new();
    let mut r = 0;
    for c in 0..cols {
        let Some(p) = (r..m.len()).find(|&i| !m[i][c].is_zero()) else {
            continue;
        };
        m.swap(r, p);
        let inv = m[r][c].recip().unwrap();
        for x in m[r].iter_mut() {
            *x = &*x * &inv;
        }
        let pivot_row = m[r].clone();
        for (i, row) in m.iter_mut().enumerate() {
            if i != r && !row[c].is_zero() {
                let f = row[c].clone();
                for (x, y) in row.iter_mut().zip(&pivot_row) {
                    *x = &*x - &(&f * y);
                }
            }
        }
        pivots.push(c);
        r += 1;
        if r == m.len() {
            break;
        }
    }
    (m, pivots)
}

fn dot(a: &[Q], b: &[Q]) -> Q {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn subsets(n: usize, size: usize) -> Vec<Vec<usize>> {
    fn go(n: usize, size: usize, start: usize, cur: &mut Vec<usize>, out: &mut Vec<Vec<usize>>) {
        if cur.len() == size {
            out.push(cur.clone());
            return;
        }
        for i in start..n {
            cur.push(i);
            go(n, size, i + 1, cur, out);
            cur.pop();
        }
    }
    let mut out = Vec::new();
    go(n, size, 0, &mut Vec::new(), &mut out);
    out
}

/// Every vertex of P, exactly.
fn vertices(p: &HPolytope) -> Vec<Vec<Q>> {
    let d = p.dim;
    let mut out: Vec<Vec<Q>> = Vec::new();
    for s in subsets(p.inequalities.len(), d) {
        let m: Vec<Vec<Q>> = s
            .iter()
            .map(|&i| {
                let row = &p.inequalities[i];
                let mut r = row.coeffs.clone();
                r.push(row.rhs.clone());
                r
            })
            .collect();
        let (red, pivots) = rref(m);
        if pivots.len() != d || pivots.iter().enumerate().any(|(i, &c)| i != c) {
            continue;
        }
        let x: Vec<Q> = (0..d).map(|i| red[i][d].clone()).collect();
        let feasible = p
            .inequalities
            .iter()
            .all(|row| dot(&row.coeffs, &x) <= row.rhs);
        if feasible && !out.contains(&x) {
            out.push(x);
        }
    }
    out
}

/// Primitive integer form of `(c, beta)`.
fn primitive(c: &[Q], beta: &Q) -> Facet {
    let mut lcm = BigInt::one();
    for q in c.iter().chain(std::iter::once(beta)) {
        lcm = lcm.lcm(q.denom());
    }
    let mut v: Vec<BigInt> = c
        .iter()
        .chain(std::iter::once(beta))
        .map(|q| q.numer() * (&lcm / q.denom()))
        .collect();
    let mut g = BigInt::zero();
    for x in &v {
        g = g.gcd(x);
    }
    if !g.is_zero() {
        for x in v.iter_mut() {
            *x = &*x / &g;
        }
    }
    let b = v.pop().unwrap();
    (v, b)
}

/// The facets of the convex hull of `points` (full-dimensional in Q^e), by brute force.
fn hull_facets(points: &[Vec<Q>], e: usize) -> Vec<Facet> {
    let mut out: Vec<Facet> = Vec::new();
    for s in subsets(points.len(), e) {
        // Hyperplane c . x = beta through the chosen points: null space of [p, -1].
        let m: Vec<Vec<Q>> = s
            .iter()
            .map(|&i| {
                let mut r = points[i].clone();
                r.push(-Q::one());
                r
            })
            .collect();
        let (red, pivots) = rref(m);
        if pivots.len() != e {
            continue;
        }
        let free = (0..=e).find(|c| !pivots.contains(c)).unwrap();
        let mut h = vec![Q::zero(); e + 1];
        h[free] = Q::one();
        for (row, &pc) in red.iter().zip(&pivots) {
            h[pc] = -row[free].clone();
        }
        let beta = h.pop().unwrap();
        let signs: Vec<Q> = points.iter().map(|p| &dot(&h, p) - &beta).collect();
        let (c, beta) = if signs.iter().all(|v| !v.is_positive()) {
            (h, beta)
        } else if signs.iter().all(|v| !v.is_negative()) {
            (h.iter().map(|q| -q.clone()).collect(), -beta)
        } else {
            continue;
        };
        let f = primitive(&c, &beta);
        if !out.contains(&f) {
            out.push(f);
        }
    }
    out.sort();
    out
}

/// The projections of the vertices of P onto the kept coordinates, without repetition.
fn projected_vertices(p: &HPolytope, eliminate: &[usize]) -> Vec<Vec<Q>> {
    let keep: Vec<usize> = (0..p.dim).filter(|i| !eliminate.contains(i)).collect();
    let mut projected: Vec<Vec<Q>> = Vec::new();
    for v in vertices(p) {
        let q: Vec<Q> = keep.iter().map(|&i| v[i].clone()).collect();
        if !projected.contains(&q) {
            projected.push(q);
        }
    }
    projected
}

/// The affine dimension of a non-empty point set.
fn affine_dimension(points: &[Vec<Q>]) -> usize {
    let differences: Vec<Vec<Q>> = points
        .iter()
        .map(|p| p.iter().zip(&points[0]).map(|(a, b)| a - b).collect())
        .collect();
    rref(differences).1.len()
}

/// The facets of the projection of P (bounded, full-dimensional projection) by brute force.
fn brute_projection(p: &HPolytope, eliminate: &[usize]) -> Vec<Facet> {
    hull_facets(&projected_vertices(p, eliminate), p.dim - eliminate.len())
}

fn contour_facets(p: &HPolytope, eliminate: &[usize]) -> Vec<Facet> {
    let result = contour_project(p, eliminate).unwrap();
    let mut out: Vec<Facet> = result
        .polytope
        .inequalities
        .iter()
        .map(|row| primitive(&row.coeffs, &row.rhs))
        .collect();
    out.sort();
    out
}

fn q(n: i64) -> Q {
    Q::from_int(n)
}

fn row(coeffs: &[i64], rhs: i64) -> Inequality {
    Inequality {
        coeffs: coeffs.iter().map(|&c| q(c)).collect(),
        rhs: q(rhs),
    }
}

fn polytope(dim: usize, rows: Vec<Inequality>) -> HPolytope {
    HPolytope {
        dim,
        inequalities: rows,
        equalities: Vec::new(),
    }
}

/// The box `-1 <= x_i <= 1`.
fn cube_rows(d: usize) -> Vec<Inequality> {
    let mut rows = Vec::new();
    for i in 0..d {
        for s in [1, -1] {
            let mut c = vec![0; d];
            c[i] = s;
            rows.push(row(&c, 1));
        }
    }
    rows
}

/// The cross-polytope `sum |x_i| <= 1`.
fn cross_rows(d: usize) -> Vec<Inequality> {
    (0..1usize << d)
        .map(|mask| {
            let c: Vec<i64> = (0..d)
                .map(|i| if mask >> i & 1 == 1 { -1 } else { 1 })
                .collect();
            row(&c, 1)
        })
        .collect()
}

#[test]
fn square_pyramid_onto_its_base_plane() {
    // Pyramid with apex (0,0,1) over the square |x|,|y| <= 1 at z = 0: projecting out z gives
    // the square.
    let p = polytope(
        3,
        vec![
            row(&[1, 0, 1], 1),
            row(&[-1, 0, 1], 1),
            row(&[0, 1, 1], 1),
            row(&[0, -1, 1], 1),
            row(&[0, 0, -1], 0),
        ],
    );
    let expected = vec![
        (vec![BigInt::from(-1), BigInt::zero()], BigInt::one()),
        (vec![BigInt::zero(), BigInt::from(-1)], BigInt::one()),
        (vec![BigInt::zero(), BigInt::one()], BigInt::one()),
        (vec![BigInt::one(), BigInt::zero()], BigInt::one()),
    ];
    assert_eq!(contour_facets(&p, &[2]), expected);
    assert_eq!(brute_projection(&p, &[2]), expected);
}

#[test]
fn cube_and_cross_polytope_projections() {
    for d in 3..=4 {
        for k in 1..d {
            let eliminate: Vec<usize> = (0..k).collect();
            let cube = polytope(d, cube_rows(d));
            assert_eq!(
                contour_facets(&cube, &eliminate),
                brute_projection(&cube, &eliminate)
            );
            let cross = polytope(d, cross_rows(d));
            assert_eq!(
                contour_facets(&cross, &eliminate),
                brute_projection(&cross, &eliminate)
            );
        }
    }
}

#[test]
fn unbounded_and_lower_dimensional_inputs_are_errors() {
    // A half-space is unbounded.
    let p = polytope(3, vec![row(&[1, 1, 1], 1)]);
    assert_eq!(
        contour_project(&p, &[0]).unwrap_err(),
        ContourError::Unbounded
    );
    // A square times a line: the projection is bounded, but P has no vertex.
    let mut rows = cube_rows(2);
    for r in rows.iter_mut() {
        r.coeffs.push(q(0));
    }
    let p = polytope(3, rows);
    assert_eq!(
        contour_project(&p, &[2]).unwrap_err(),
        ContourError::Unbounded
    );
    // A flat polytope whose projection is a segment in the plane.
    let mut p = polytope(3, cube_rows(3));
    p.equalities.push(row(&[1, -1, 0], 0));
    match contour_project(&p, &[2]) {
        Err(ContourError::LowerDimensional { dim: 1, kept: 2 }) => {}
        other => panic!("expected a lower-dimensional error, got {other:?}"),
    }
    // Empty: x <= -1 and -x <= 0.
    let p2 = polytope(3, vec![row(&[1, 0, 0], -1), row(&[-1, 0, 0], 0)]);
    assert_eq!(contour_project(&p2, &[0]).unwrap_err(), ContourError::Empty);
    assert!(matches!(
        contour_project(&p, &[3]),
        Err(ContourError::BadEliminate { index: 3, dim: 3 })
    ));
}

/// A random polytope containing the origin: random rows with non-negative right-hand sides,
/// some of them tight at a common vertex, duplicated, scaled or parallel, inside a box.
fn random_polytope() -> impl Strategy<Value = (HPolytope, Vec<usize>)> {
    (3usize..=4)
        .prop_flat_map(|d| {
            let rows = proptest::collection::vec(
                (proptest::collection::vec(-3i64..=3, d), 0i64..=4, 0u8..6),
                1..=5,
            );
            let apex = proptest::collection::vec(-1i64..=1, d);
            (Just(d), rows, apex, 1usize..d, any::<u64>())
        })
        .prop_map(|(d, rows, apex, k, seed)| {
            let mut out = cube_rows(d);
            for r in out.iter_mut() {
                r.rhs = q(2);
            }
            for (coeffs, rhs, kind) in rows {
                if coeffs.iter().all(|&c| c == 0) {
                    continue;
                }
                let apex_value: i64 = coeffs.iter().zip(&apex).map(|(a, b)| a * b).sum();
                match kind {
                    // Through the apex (many planes meet there), when that keeps the origin.
                    0 | 1 if apex_value >= 0 => out.push(row(&coeffs, apex_value)),
                    2 => {
                        out.push(row(&coeffs, rhs));
                        let scaled: Vec<i64> = coeffs.iter().map(|c| 3 * c).collect();
                        out.push(row(&scaled, 3 * rhs));
                    }
                    3 => {
                        out.push(row(&coeffs, rhs));
                        out.push(row(&coeffs, rhs + 1));
                        let negated: Vec<i64> = coeffs.iter().map(|c| -c).collect();
                        out.push(row(&negated, rhs));
                    }
                    _ => out.push(row(&coeffs, rhs)),
                }
            }
            let mut eliminate: Vec<usize> = (0..d).collect();
            // A seeded choice of k coordinates to eliminate.
            let mut s = seed;
            for i in (1..d).rev() {
                let j = (s % (i as u64 + 1)) as usize;
                s /= i as u64 + 1;
                eliminate.swap(i, j);
            }
            eliminate.truncate(k);
            eliminate.sort_unstable();
            // Move the polytope off the origin: x -> x + shift.
            let shift: Vec<Q> = (0..d).map(|i| Q::new(i as i64 - 1, 2).unwrap()).collect();
            for r in out.iter_mut() {
                r.rhs = &r.rhs + &dot(&r.coeffs, &shift);
            }
            (polytope(d, out), eliminate)
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(120))]

    #[test]
    fn contour_matches_brute_force((p, eliminate) in random_polytope()) {
        let kept = p.dim - eliminate.len();
        let dim = affine_dimension(&projected_vertices(&p, &eliminate));
        if dim < kept {
            prop_assert_eq!(
                contour_project(&p, &eliminate).unwrap_err(),
                ContourError::LowerDimensional { dim, kept }
            );
        } else {
            prop_assert_eq!(contour_facets(&p, &eliminate), brute_projection(&p, &eliminate));
        }
    }
}
