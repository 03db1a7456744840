//! The exact wrench-hull epsilon (`quality`) against brute force: every hyperplane through
//! six of the points that has all points on one side is a facet, and epsilon^2 is the
//! smallest squared distance of such a hyperplane from the origin. Random point sets and
//! degenerate ones (repeated points, points on facets, the cube).

use certify_grasp::linalg::Matrix;
use certify_grasp::num::Q;
use certify_grasp::quality::rows::{HullRows, Point};
use certify_grasp::quality::{polar, verify, Metric};
use proptest::prelude::*;

fn point(c: [i64; 6]) -> Point {
    c.map(Q::from_int)
}

/// epsilon^2 of the hull of `points` by brute force over 6-subsets (the origin inside).
fn brute_force_epsilon_squared(points: &[Point]) -> Option<Q> {
    let n = points.len();
    let mut best: Option<Q> = None;
    let mut subset = vec![0usize; 6];
    fn next(subset: &mut [usize], n: usize) -> bool {
        let k = subset.len();
        let mut i = k;
        while i > 0 {
            i -= 1;
            if subset[i] < n - k + i {
                subset[i] += 1;
                for j in i + 1..k {
                    subset[j] = subset[j - 1] + 1;
                }
                return true;
            }
        }
        false
    }
    for (i, s) in subset.iter_mut().enumerate() {
        *s = i;
    }
    loop {
        // a . p_j - b = 0 for the six points: the null space of [p_j, -1].
        let rows: Vec<Vec<Q>> = subset
            .iter()
            .map(|&j| {
                let mut r = points[j].to_vec();
                r.push(-Q::one());
                r
            })
            .collect();
        let null = Matrix::from_rows(rows).unwrap().null_space();
        if null.len() == 1 {
            let v = &null[0];
            let (a, b) = (&v[..6], &v[6]);
            let values: Vec<Q> = points
                .iter()
                .map(|p| p.iter().zip(a).map(|(x, y)| x * y).sum::<Q>() - b)
                .collect();
            let below = values.iter().all(|x| !x.is_positive());
            let above = values.iter().all(|x| !x.is_negative());
            if below || above {
                let norm: Q = a.iter().map(|x| x * x).sum();
                let d = b * b / norm;
                if best.as_ref().is_none_or(|x| &d < x) {
                    best = Some(d);
                }
            }
        }
        if !next(&mut subset, n) {
            break;
        }
    }
    best
}

/// epsilon^2 of the union hull by the polar walk, its certificate checked.
fn walk_epsilon_squared(points: &[Point]) -> Result<(Q, usize), String> {
    let members = verify::hull_points(Metric::L1, &[points.len()]).unwrap();
    let rows = HullRows::new(points, members.clone());
    let bases = polar::lex_bases(&rows, 100_000).map_err(|e| e.to_string())?;
    let facts = verify::verify_hull(points, &members, &bases)?;
    Ok((facts.largest_norm_squared.recip().unwrap(), facts.facets))
}

/// The twelve points +-e_i: the cross-polytope, whose 64 facets are at distance 1/sqrt(6).
fn cross_polytope() -> Vec<Point> {
    let mut v = Vec::new();
    for i in 0..6 {
        for s in [1, -1] {
            let mut c = [0; 6];
            c[i] = s;
            v.push(point(c));
        }
    }
    v
}

#[test]
fn the_cross_polytope_has_64_facets_at_distance_one_over_root_six() {
    let (e2, facets) = walk_epsilon_squared(&cross_polytope()).unwrap();
    assert_eq!(e2, Q::one() / Q::from_int(6));
    assert_eq!(facets, 64);
}

#[test]
fn the_cube_is_degenerate_and_has_12_facets_at_distance_one() {
    // 64 vertices, each polar vertex on 32 rows: as degenerate as a hull gets.
    let cube: Vec<Point> = (0..64)
        .map(|b| std::array::from_fn(|i| if b >> i & 1 == 1 { 1 } else { -1 }))
        .map(point)
        .collect();
    let (e2, facets) = walk_epsilon_squared(&cube).unwrap();
    assert_eq!(e2, Q::one());
    assert_eq!(facets, 12);
}

#[test]
fn repeated_points_and_points_on_facets_change_nothing() {
    let mut points = cross_polytope();
    let base = walk_epsilon_squared(&points).unwrap();
    points.push(points[3].clone());
    // The centre of a facet and the midpoint of an edge lie on the boundary.
    let third = Q::one() / Q::from_int(6);
    points.push(std::array::from_fn(|_| third.clone()));
    points.push(std::array::from_fn(|i| {
        if i < 2 {
            Q::one() / Q::from_int(2)
        } else {
            Q::zero()
        }
    }));
    points.push(point([0; 6]));
    assert_eq!(walk_epsilon_squared(&points).unwrap(), base);
}

#[test]
fn a_tampered_basis_list_is_rejected() {
    let points = cross_polytope();
    let members = verify::hull_points(Metric::L1, &[points.len()]).unwrap();
    let rows = HullRows::new(&points, members.clone());
    let bases = polar::lex_bases(&rows, 1000).unwrap();
    // A basis left out: some five rows lose their second basis.
    let missing = &bases[1..];
    let e = verify::verify_hull(&points, &members, missing).unwrap_err();
    assert!(e.contains("not closed"), "{e}");
    // A basis replaced by one whose vertex violates a point (or that is singular): the list
    // is then also not closed, which is checked first (it needs no arithmetic).
    let mut bad = bases.clone();
    bad[0] = [0, 1, 2, 3, 4, 5];
    let e = verify::verify_hull(&points, &members, &bad).unwrap_err();
    assert!(
        e.contains("singular") || e.contains("violates") || e.contains("not closed"),
        "{e}"
    );
    // A duplicate.
    let mut twice = bases.clone();
    twice.push(bases[0]);
    assert!(verify::verify_hull(&points, &members, &twice)
        .unwrap_err()
        .contains("twice"));
}

#[test]
fn an_unbounded_polar_is_reported() {
    // All points on one side of a hyperplane: the origin is outside their hull.
    let mut points = cross_polytope();
    points.retain(|p| !p[0].is_negative());
    let rows = HullRows::new(
        &points,
        verify::hull_points(Metric::L1, &[points.len()]).unwrap(),
    );
    assert!(matches!(
        polar::lex_bases(&rows, 1000),
        Err(polar::PolarError::Unbounded)
    ));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]
    /// Random small integer points plus the cross-polytope scaled (so the origin is
    /// inside), some repeated: the walk's epsilon equals brute force's.
    #[test]
    fn the_walk_agrees_with_brute_force(
        extra in prop::collection::vec(prop::array::uniform6(-3i64..=3), 1..4),
        scale in 1i64..4,
        repeat in any::<bool>(),
    ) {
        let mut points: Vec<Point> = cross_polytope()
            .into_iter()
            .map(|p| p.map(|x| x * Q::from_int(scale)))
            .collect();
        points.extend(extra.iter().copied().map(point));
        if repeat {
            points.push(points[points.len() - 1].clone());
        }
        let brute = brute_force_epsilon_squared(&points).unwrap();
        let (walked, _) = walk_epsilon_squared(&points).unwrap();
        prop_assert_eq!(walked, brute);
    }
}
