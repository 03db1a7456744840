//! Corpus objects through `load_object`: face counts, exact normals, centres of mass and
//! volumes computed by hand, convexity, and the invariants every face must satisfy.

use certify_grasp::grasp::concurrent::{concurrent_grasp_polytope, parse_signs};
use certify_grasp::grasp::faces::load_object;
use certify_grasp::grasp::friction::{inscribed_pyramid, strictly_inside_cone};
use certify_grasp::grasp::{Face, Object};
use certify_grasp::linalg::Vec3;
use certify_grasp::num::Q;
use std::path::PathBuf;

fn corpus(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("corpus/objects")
        .join(name)
}

fn load(name: &str) -> Object {
    match load_object(&corpus(name)) {
        Ok(object) => object,
        Err(e) => panic!("{name}: {e}"),
    }
}

fn q(n: i64, d: i64) -> Q {
    Q::new(n, d).unwrap()
}

fn v(x: Q, y: Q, z: Q) -> Vec3 {
    Vec3::new(x, y, z)
}

const ALL: &[&str] = &[
    "tetrahedron.off",
    "cube.off",
    "chamfered-cube.off",
    "prism.off",
    "octahedron.off",
    "l-prism.off",
    "decimal-box.obj",
    "cube-ascii.stl",
    "cube-binary.stl",
    "thin-plate.off",
    "far-tetrahedron.off",
    "irregular.off",
    "frame.off",
    "l-prism.stl",
];

/// (a, b) of a point of the face's plane.
fn coords(face: &Face, x: &Vec3) -> (Q, Q) {
    let d = x.sub(&face.origin);
    (
        d.dot(&face.u) / face.u.norm_squared(),
        d.dot(&face.v) / face.v.norm_squared(),
    )
}

/// Six times the volume bounded by the faces (corners counter-clockwise from outside).
fn volume6_from_faces(object: &Object) -> Q {
    let mut total = Q::zero();
    for face in &object.faces {
        let c = &face.corners;
        for w in 1..c.len() - 1 {
            total += Vec3::triple(&c[0], &c[w], &c[w + 1]);
        }
    }
    total
}

#[test]
fn every_face_is_a_parametrised_strictly_convex_polygon() {
    for name in ALL {
        let object = load(name);
        let mut area_sum = Vec3::zero();
        for (k, face) in object.faces.iter().enumerate() {
            let n = &face.normal;
            assert!(face.corners.len() >= 3, "{name} face {k}");
            assert!(
                face.u.dot(n).is_zero() && !face.u.is_zero(),
                "{name} face {k}"
            );
            // The frame: origin a corner, u the edge to the next corner, v orthogonal to u
            // in the plane, pointing into the face; so u x v points out of the object (the
            // corners turn counter-clockwise seen from outside).
            assert!(face.v.dot(n).is_zero() && face.v.dot(&face.u).is_zero());
            let at = face.corners.iter().position(|c| c == &face.origin);
            let at = at.unwrap_or_else(|| panic!("{name} face {k}: origin is not a corner"));
            let next = &face.corners[(at + 1) % face.corners.len()];
            assert_eq!(&face.origin.add(&face.u), next, "{name} face {k}");
            assert!(
                face.u.cross(&face.v).dot(n).is_negative(),
                "{name} face {k}"
            );
            assert_eq!(
                face.frame_normal(),
                face.v.cross(&face.u),
                "{name} face {k}"
            );
            assert_eq!(face.edges.len(), face.corners.len(), "{name} face {k}");
            // Corners counter-clockwise seen from outside: vector area against N.
            let c = &face.corners;
            let mut newell = Vec3::zero();
            for w in 1..c.len() - 1 {
                newell = newell.add(&c[w].sub(&c[0]).cross(&c[w + 1].sub(&c[0])));
            }
            assert!(newell.dot(n).is_negative(), "{name} face {k} winding");
            area_sum = area_sum.add(&newell);
            for (j, corner) in c.iter().enumerate() {
                assert!(n.dot(&corner.sub(&face.origin)).is_zero(), "{name} {k} {j}");
                let (a, b) = coords(face, corner);
                assert_eq!(&face.point(&a, &b), corner);
                let tight = face
                    .edges
                    .iter()
                    .filter(|e| {
                        let s = &e.ca * &a + &e.cb * &b;
                        assert!(s <= e.rhs, "{name} face {k} corner {j}");
                        s == e.rhs
                    })
                    .count();
                assert_eq!(tight, 2, "{name} face {k} corner {j}: not strictly convex");
            }
            if object.is_convex {
                for w in &object.vertices {
                    assert!(!n.dot(&w.sub(&face.origin)).is_negative(), "{name} {k}");
                }
            }
        }
        // A closed surface has zero total vector area.
        assert!(area_sum.is_zero(), "{name}: faces do not close up");
        assert!(volume6_from_faces(&object).is_positive(), "{name}");
    }
}

#[test]
fn face_counts() {
    let expected = [
        ("tetrahedron.off", 4),
        ("cube.off", 6),
        ("chamfered-cube.off", 18),
        ("prism.off", 5),
        ("octahedron.off", 8),
        // 6 side rectangles and two L caps split into two convex pieces each.
        ("l-prism.off", 10),
        ("decimal-box.obj", 6),
        ("cube-ascii.stl", 6),
        ("cube-binary.stl", 6),
        ("thin-plate.off", 6),
        ("far-tetrahedron.off", 4),
        ("irregular.off", 20),
        // Annular top and bottom: four convex trapezoids each, plus 8 walls.
        ("frame.off", 16),
        // The L caps as four triangles each merge into two convex pieces each.
        ("l-prism.stl", 10),
        ("irregular.ply", 20),
        ("tetrahedron-binary.ply", 4),
        ("cube-big-endian.ply", 6),
    ];
    for (name, count) in expected {
        assert_eq!(load(name).faces.len(), count, "{name}");
    }
    let chamfered = load("chamfered-cube.off");
    let squares = chamfered
        .faces
        .iter()
        .filter(|f| f.corners.len() == 4)
        .count();
    let hexagons = chamfered
        .faces
        .iter()
        .filter(|f| f.corners.len() == 6)
        .count();
    assert_eq!((squares, hexagons), (6, 12));
}

#[test]
fn stl_cubes_merge_triangles_into_six_squares() {
    for name in ["cube-ascii.stl", "cube-binary.stl"] {
        let cube = load(name);
        assert_eq!(cube.faces.len(), 6, "{name}");
        assert_eq!(cube.vertices.len(), 8, "{name}: welding");
        for face in &cube.faces {
            assert_eq!(face.corners.len(), 4, "{name}");
            assert_eq!(face.source_polygons.len(), 2, "{name}");
        }
        let half = q(1, 2);
        assert_eq!(cube.centre_of_mass, v(half.clone(), half.clone(), half));
        assert!(cube.is_convex);
    }
}

#[test]
fn tetrahedron_normals_point_at_the_opposite_vertex() {
    // For these vertices the plane of the face opposite vertex V is V . x = -1, so the
    // inward normal is V itself.
    let t = load("tetrahedron.off");
    let vertices = [
        Vec3::from_ints(1, 1, 1),
        Vec3::from_ints(1, -1, -1),
        Vec3::from_ints(-1, 1, -1),
        Vec3::from_ints(-1, -1, 1),
    ];
    let mut normals = Vec::new();
    for face in &t.faces {
        let opposite: Vec<&Vec3> = vertices
            .iter()
            .filter(|w| !face.corners.contains(w))
            .collect();
        assert_eq!(opposite.len(), 1);
        assert_eq!(&face.normal, opposite[0]);
        normals.push(face.normal.clone());
    }
    normals.sort();
    let mut expected = vertices.to_vec();
    expected.sort();
    assert_eq!(normals, expected);
    assert_eq!(t.centre_of_mass, Vec3::zero());
    // Edge 2 sqrt 2: volume a^3 / (6 sqrt 2) = 8/3.
    assert_eq!(volume6_from_faces(&t), Q::from_int(16));
}

#[test]
fn decimal_coordinates_are_exact() {
    let b = load("decimal-box.obj");
    let tenth = q(1, 10);
    assert!(b
        .vertices
        .iter()
        .any(|w| w == &v(tenth.clone(), q(1, 5), q(3, 10))));
    assert_eq!(b.centre_of_mass, v(q(1, 20), q(1, 10), q(3, 20)));
    // 6 * 0.1 * 0.2 * 0.3
    assert_eq!(volume6_from_faces(&b), q(36, 1000));
}

#[test]
fn centres_of_mass_and_convexity_by_hand() {
    let cube = load("cube.off");
    assert_eq!(cube.centre_of_mass, v(q(1, 2), q(1, 2), q(1, 2)));
    assert!(cube.is_convex);
    // L = three unit squares with centres (1/2,1/2), (3/2,1/2), (1/2,3/2).
    let l = load("l-prism.off");
    assert_eq!(l.centre_of_mass, v(q(5, 6), q(5, 6), q(1, 2)));
    assert!(!l.is_convex);
    assert_eq!(volume6_from_faces(&l), Q::from_int(18));
    // Prism: triangle centroid (1, 2/3), mid-height 2.
    let prism = load("prism.off");
    assert_eq!(prism.centre_of_mass, v(Q::one(), q(2, 3), Q::from_int(2)));
    // Far tetrahedron: centroid is the vertex mean.
    let far = load("far-tetrahedron.off");
    assert_eq!(
        far.centre_of_mass,
        v(q(4_000_004, 4), q(4_000_003, 4), q(4_000_005, 4))
    );
    let frame = load("frame.off");
    assert_eq!(frame.centre_of_mass, v(q(3, 2), q(3, 2), q(1, 2)));
    // (9 - 1) * 1
    assert_eq!(volume6_from_faces(&frame), Q::from_int(48));
    let l_stl = load("l-prism.stl");
    assert_eq!(l_stl.centre_of_mass, l.centre_of_mass);
    assert_eq!(volume6_from_faces(&l_stl), Q::from_int(18));
    // The split caps of the STL L-prism cover the same cap area as the OFF one's.
    let cap_area = |o: &Object| -> Q {
        o.faces
            .iter()
            .filter(|f| f.normal == Vec3::from_ints(0, 0, -1))
            .map(|f| {
                let c = &f.corners;
                (1..c.len() - 1)
                    .map(|w| c[w].sub(&c[0]).cross(&c[w + 1].sub(&c[0])).z().clone())
                    .sum::<Q>()
            })
            .sum()
    };
    assert_eq!(cap_area(&l), Q::from_int(6));
    assert_eq!(cap_area(&l_stl), Q::from_int(6));
    let non_convex = ["l-prism.off", "l-prism.stl", "frame.off"];
    for name in ALL {
        assert_eq!(load(name).is_convex, !non_convex.contains(name), "{name}");
    }
}

#[test]
fn inscribed_pyramids_are_strictly_inside_and_oriented() {
    let object = load("irregular.off");
    for mu in [q(1, 10), q(1, 2), Q::one(), Q::from_int(3)] {
        for m in [3, 4, 5, 6, 8] {
            for face in &object.faces {
                let p = inscribed_pyramid(face, &mu, m).unwrap();
                assert_eq!(p.edges.len(), m);
                for (j, e) in p.edges.iter().enumerate() {
                    assert!(strictly_inside_cone(e, &face.normal, &mu), "m {m} edge {j}");
                }
                for (j, n) in p.facet_normals.iter().enumerate() {
                    assert!(n.dot(&face.normal).is_positive());
                    assert!(n.dot(&p.edges[j]).is_zero());
                    assert!(n.dot(&p.edges[(j + 1) % m]).is_zero());
                    for e in &p.edges {
                        assert!(!n.dot(e).is_negative());
                    }
                }
            }
        }
    }
}

#[test]
fn tetrahedron_polytope_has_28_rows_and_contains_a_hand_grasp() {
    let t = load("tetrahedron.off");
    let mu = q(1, 2);
    let pyramids: Vec<_> = t
        .faces
        .iter()
        .map(|f| inscribed_pyramid(f, &mu, 4).unwrap())
        .collect();
    let signs = parse_signs("++++").unwrap();
    let p = concurrent_grasp_polytope(&t, &[0, 1, 2, 3], &signs, &pyramids).unwrap();
    assert_eq!(p.dim, 11);
    assert_eq!(p.inequalities.len(), 28);
    // Contacts at the face centroids with focus point 0: each direction 0 - x_i is along
    // the inward normal, inside every pyramid.
    let mut x = Vec::new();
    for face in &t.faces {
        let c = face
            .corners
            .iter()
            .fold(Vec3::zero(), |a, b| a.add(b))
            .scale(&q(1, 3));
        let (a, b) = coords(face, &c);
        x.push(a);
        x.push(b);
    }
    x.extend([Q::zero(), Q::zero(), Q::zero()]);
    for row in &p.inequalities {
        let lhs: Q = row.coeffs.iter().zip(&x).map(|(c, y)| c * y).sum();
        assert!(lhs <= row.rhs);
    }
    // A focus point far outside violates the internal-cone rows.
    x[8] = Q::from_int(100);
    assert!(p.inequalities.iter().any(|row| {
        let lhs: Q = row.coeffs.iter().zip(&x).map(|(c, y)| c * y).sum();
        lhs > row.rhs
    }));
}

#[test]
fn ply_objects_are_the_objects_they_were_written_from() {
    // corpus/objects/make_ply.py writes each PLY file from the OFF file of the same solid,
    // with the same vertices and faces in the same order, so the objects are equal.
    for (ply, off) in [
        ("irregular.ply", "irregular.off"),
        ("tetrahedron-binary.ply", "tetrahedron.off"),
        ("cube-big-endian.ply", "cube.off"),
    ] {
        assert_eq!(load(ply), load(off), "{ply}");
    }
}
