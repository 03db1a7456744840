//! Laws of the geometry: faces, normals and centres of mass move with exact rational rigid
//! motions and scalings; random convex hulls (built here by brute force) come out convex
//! with one face per hull plane and the hull's volume; triangulating faces changes nothing.

use certify_grasp::grasp::faces::{load_object, object_from_polygons};
use certify_grasp::grasp::Object;
use certify_grasp::linalg::Vec3;
use certify_grasp::num::Q;
use proptest::prelude::*;
use std::path::PathBuf;

fn q(n: i64, d: i64) -> Q {
    Q::new(n, d).unwrap()
}

/// The rotation of the integer quaternion (a, b, c, d) != 0, exactly rational.
fn rotation(a: i64, b: i64, c: i64, d: i64) -> [[Q; 3]; 3] {
    let n = a * a + b * b + c * c + d * d;
    let m = [
        [
            a * a + b * b - c * c - d * d,
            2 * (b * c - a * d),
            2 * (b * d + a * c),
        ],
        [
            2 * (b * c + a * d),
            a * a - b * b + c * c - d * d,
            2 * (c * d - a * b),
        ],
        [
            2 * (b * d - a * c),
            2 * (c * d + a * b),
            a * a - b * b - c * c + d * d,
        ],
    ];
    m.map(|row| row.map(|x| q(x, n)))
}

fn apply(r: &[[Q; 3]; 3], p: &Vec3) -> Vec3 {
    let row = |i: usize| &r[i][0] * &p.0[0] + &r[i][1] * &p.0[1] + &r[i][2] * &p.0[2];
    Vec3::new(row(0), row(1), row(2))
}

/// Whether `a` is a positive multiple of `b`.
fn same_direction(a: &Vec3, b: &Vec3) -> bool {
    a.cross(b).is_zero() && a.dot(b).is_positive()
}

fn read_off(name: &str) -> (Vec<Vec3>, Vec<Vec<usize>>) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("corpus/objects")
        .join(name);
    let text = std::fs::read_to_string(path).unwrap();
    let lines: Vec<&str> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .collect();
    let counts: Vec<usize> = lines[1]
        .split_whitespace()
        .map(|t| t.parse().unwrap())
        .collect();
    let vertices = lines[2..2 + counts[0]]
        .iter()
        .map(|l| {
            let c: Vec<Q> = l.split_whitespace().map(|t| Q::parse(t).unwrap()).collect();
            Vec3::new(c[0].clone(), c[1].clone(), c[2].clone())
        })
        .collect();
    let polygons = lines[2 + counts[0]..2 + counts[0] + counts[1]]
        .iter()
        .map(|l| {
            l.split_whitespace()
                .skip(1)
                .map(|t| t.parse().unwrap())
                .collect()
        })
        .collect();
    (vertices, polygons)
}

/// Checks that `moved` is `object` under x -> s R x + t.
fn assert_moved(object: &Object, moved: &Object, r: &[[Q; 3]; 3], s: &Q, t: &Vec3) {
    let map = |p: &Vec3| apply(r, p).scale(s).add(t);
    assert_eq!(object.faces.len(), moved.faces.len());
    assert_eq!(object.is_convex, moved.is_convex);
    assert_eq!(map(&object.centre_of_mass), moved.centre_of_mass);
    for (f, g) in object.faces.iter().zip(&moved.faces) {
        assert_eq!(f.source_polygons, g.source_polygons);
        let mapped: Vec<Vec3> = f.corners.iter().map(map).collect();
        assert_eq!(mapped, g.corners);
        assert!(same_direction(&apply(r, &f.normal), &g.normal));
        assert_eq!(f.edges.len(), g.edges.len());
    }
}

/// The faces of the convex hull of `points` (brute force over triples), each a polygon
/// counter-clockwise seen from outside, and six times the hull volume.
fn brute_hull(points: &[Vec3]) -> (Vec<Vec<usize>>, Q) {
    let n = points.len();
    let mut seen: Vec<Vec<usize>> = Vec::new();
    let mut polygons = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                let mut normal = points[j].sub(&points[i]).cross(&points[k].sub(&points[i]));
                if normal.is_zero() {
                    continue;
                }
                let side: Vec<Q> = points
                    .iter()
                    .map(|p| normal.dot(&p.sub(&points[i])))
                    .collect();
                if side.iter().all(|x| !x.is_positive()) {
                } else if side.iter().all(|x| !x.is_negative()) {
                    normal = normal.neg();
                } else {
                    continue;
                }
                let on: Vec<usize> = (0..n).filter(|&w| side[w].is_zero()).collect();
                if seen.contains(&on) {
                    continue;
                }
                seen.push(on.clone());
                polygons.push(order_about(points, &on, &normal));
            }
        }
    }
    let mut volume6 = Q::zero();
    for poly in &polygons {
        for w in 1..poly.len() - 1 {
            volume6 += Vec3::triple(&points[poly[0]], &points[poly[w]], &points[poly[w + 1]]);
        }
    }
    (polygons, volume6)
}

/// Coplanar points in convex position ordered counter-clockwise about `normal`: repeatedly
/// pick the next point with every other point on its left (gift wrapping).
fn order_about(points: &[Vec3], on: &[usize], normal: &Vec3) -> Vec<usize> {
    // The lexicographically smallest point is a vertex of the planar hull.
    let start = on
        .iter()
        .copied()
        .min_by(|&a, &b| points[a].cmp(&points[b]))
        .unwrap();
    let mut order = vec![start];
    loop {
        let last = *order.last().unwrap();
        let next = on
            .iter()
            .copied()
            .find(|&c| {
                c != last
                    && on.iter().all(|&w| {
                        let t = points[c]
                            .sub(&points[last])
                            .cross(&points[w].sub(&points[last]));
                        let d = t.dot(normal);
                        // w left of last->c, or on the segment before c
                        d.is_positive()
                            || (d.is_zero()
                                && points[w].sub(&points[last]).dot(&points[w].sub(&points[c]))
                                    <= Q::zero())
                    })
            })
            .unwrap();
        if next == order[0] {
            return order;
        }
        order.push(next);
    }
}

fn random_points() -> impl Strategy<Value = Vec<Vec3>> {
    prop::collection::vec((-6i64..=6, -6i64..=6, -6i64..=6, 1i64..=3), 6..10).prop_map(|v| {
        v.into_iter()
            .map(|(x, y, z, d)| Vec3::new(q(x, d), q(y, d), q(z, 1)))
            .collect::<std::collections::BTreeSet<_>>()
            .into_iter()
            .collect()
    })
}

fn quaternion() -> impl Strategy<Value = (i64, i64, i64, i64)> {
    (-4i64..=4, -4i64..=4, -4i64..=4, -4i64..=4)
        .prop_filter("non-zero", |(a, b, c, d)| a * a + b * b + c * c + d * d > 0)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn corpus_objects_move_with_rigid_motions(
        (a, b, c, d) in quaternion(),
        scale in 1i64..=7,
        denom in 1i64..=5,
        shift in (-9i64..=9, -9i64..=9, -9i64..=9),
        which in 0usize..4,
    ) {
        let name = ["l-prism.off", "irregular.off", "chamfered-cube.off", "tetrahedron.off"][which];
        let (vertices, polygons) = read_off(name);
        let object = object_from_polygons(vertices.clone(), polygons.clone()).unwrap();
        let file = load_object(&PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("corpus/objects").join(name)).unwrap();
        prop_assert_eq!(&object, &file);
        let r = rotation(a, b, c, d);
        let s = q(scale, denom);
        let t = Vec3::from_ints(shift.0, shift.1, shift.2);
        let moved: Vec<Vec3> = vertices.iter().map(|p| apply(&r, p).scale(&s).add(&t)).collect();
        let moved = object_from_polygons(moved, polygons).unwrap();
        assert_moved(&object, &moved, &r, &s, &t);
    }

    #[test]
    fn random_hulls_are_convex_with_one_face_per_plane(points in random_points()) {
        let (polygons, volume6) = brute_hull(&points);
        prop_assume!(volume6.is_positive());
        let used: std::collections::BTreeSet<usize> = polygons.iter().flatten().copied().collect();
        let object = object_from_polygons(points.clone(), polygons.clone()).unwrap();
        prop_assert!(object.is_convex);
        prop_assert_eq!(object.faces.len(), polygons.len());
        prop_assert_eq!(object.vertices.len(), used.len());
        let mut total = Q::zero();
        for face in &object.faces {
            for p in &points {
                prop_assert!(!face.normal.dot(&p.sub(&face.origin)).is_negative());
            }
            let c = &face.corners;
            for w in 1..c.len() - 1 {
                total += Vec3::triple(&c[0], &c[w], &c[w + 1]);
            }
        }
        prop_assert_eq!(&total, &volume6);
        // Fan-triangulating every hull polygon (and reversing the winding) gives the
        // same faces back.
        let triangles: Vec<Vec<usize>> = polygons
            .iter()
            .flat_map(|p| (1..p.len() - 1).map(move |w| vec![p[w + 1], p[w], p[0]]))
            .collect();
        let merged = object_from_polygons(points.clone(), triangles).unwrap();
        prop_assert_eq!(merged.faces.len(), object.faces.len());
        prop_assert_eq!(&merged.centre_of_mass, &object.centre_of_mass);
        let key = |o: &Object| {
            let mut faces: Vec<(Vec3, Vec<Vec3>)> = o
                .faces
                .iter()
                .map(|f| {
                    let mut c = f.corners.clone();
                    c.sort();
                    (f.normal.clone(), c)
                })
                .collect();
            faces.sort();
            faces
        };
        prop_assert_eq!(key(&merged), key(&object));
    }
}

/// Convex by definition: every vertex on the inner side of (or on) every face's plane.
fn convex_by_brute_force(object: &Object) -> bool {
    object.faces.iter().all(|face| {
        object
            .vertices
            .iter()
            .all(|w| !face.normal.dot(&w.sub(&face.corners[0])).is_negative())
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// The linear convexity test agrees with the quadratic definition on random hulls with
    /// one vertex moved (in or out, often making the solid non-convex), and on the
    /// triangulated L-prism, frame and cube with a vertex moved.
    #[test]
    fn convexity_agrees_with_the_definition(
        points in random_points(),
        which in 0usize..16,
        moved in (-3i64..=3, -3i64..=3, -3i64..=3),
        corpus in 0usize..4,
    ) {
        let (vertices, polygons) = if corpus == 0 {
            let (polygons, volume6) = brute_hull(&points);
            prop_assume!(volume6.is_positive());
            (points.clone(), polygons)
        } else {
            read_off(["l-prism.off", "frame.off", "cube.off"][corpus - 1])
        };
        // Fan triangles, so that moving a vertex keeps every polygon planar.
        let triangles: Vec<Vec<usize>> = polygons
            .iter()
            .flat_map(|p| (1..p.len() - 1).map(move |w| vec![p[0], p[w], p[w + 1]]))
            .collect();
        let mut vertices = vertices;
        let k = which % vertices.len();
        vertices[k] = vertices[k].add(&Vec3::from_ints(moved.0, moved.1, moved.2).scale(&q(1, 2)));
        let Ok(object) = object_from_polygons(vertices, triangles) else {
            return Ok(());
        };
        prop_assert_eq!(object.is_convex, convex_by_brute_force(&object));
    }
}
