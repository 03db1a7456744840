//! Hand cases of the checker's exact 2-D test of item 6 (a rectangle against the edge or
//! vertex another face shares with it): closed sets, so touching counts as meeting, on
//! every side and corner of the rectangle [0, 2] x [0, 2], from either end of the segment.

mod proof_support;

use certify_grasp::check::region::segment_meets_rect;
use certify_grasp::num::Q;
use certify_grasp::proof::types::{Rat, Rect};

fn square() -> Rect {
    let end = |x: i64| Rat(Q::from_int(x));
    Rect {
        a: [end(0), end(2)],
        b: [end(0), end(2)],
    }
}

fn meets(p: (i64, i64), t: (i64, i64)) -> bool {
    let q = Q::from_int;
    segment_meets_rect(&(q(p.0), q(p.1)), &(q(t.0), q(t.1)), &square())
}

#[test]
fn crossing_passing_and_points() {
    // A diagonal passing by the corner (2, 2) at distance: x + y = 5.
    assert!(!meets((5, 0), (0, 5)));
    // Crossing the rectangle.
    assert!(meets((-1, 1), (3, 1)));
    // Beside it, overlapping in a but not in b.
    assert!(!meets((-1, 3), (3, 3)));
    // A point inside and outside.
    assert!(meets((1, 1), (1, 1)));
    assert!(!meets((3, 1), (3, 1)));
}

#[test]
fn segments_touching_the_rectangle_meet_it() {
    // A point of each side and a point outside beyond it, in both directions.
    for (side, outside) in [
        ((2, 1), (3, 1)),
        ((0, 1), (-1, 1)),
        ((1, 2), (1, 3)),
        ((1, 0), (1, -1)),
    ] {
        assert!(meets(side, outside), "{side:?}-{outside:?}");
        assert!(meets(outside, side), "{outside:?}-{side:?}");
        assert!(meets(side, side), "{side:?}");
        assert!(!meets(outside, outside), "{outside:?}");
    }
    assert!(!meets((3, 1), (4, 1)));
    assert!(!meets((1, 3), (1, 4)));
    assert!(!meets((-2, 1), (-1, 1)));
    assert!(!meets((1, -2), (1, -1)));
    // The diagonal x + y = 4 through the corner (2, 2), in both directions (the
    // rectangle's corners are then all on one side or on the line, with either sign of
    // the segment's normal), and x + y = 5 beside it.
    assert!(meets((0, 4), (4, 0)));
    assert!(meets((4, 0), (0, 4)));
    assert!(!meets((0, 5), (5, 0)));
    // The diagonal x - y = 2 through the corner (2, 0), both ways, and x - y = 3 beside it.
    assert!(meets((3, 1), (1, -1)));
    assert!(meets((1, -1), (3, 1)));
    assert!(!meets((4, 1), (2, -1)));
}

mod recorded_directions {
    //! Item 5 where the focus point is a contact: the direction recorded there must be a
    //! non-zero direction of that contact's pyramid. Contacts x0 = 0, x1 = (1, 0, 0),
    //! x2 = (0, 1, 0), x3 = (0, 0, 1), focus x0, signs ++++: the lines from x1, x2, x3 point
    //! along -e1, -e2, -e3, and with the recorded d = (1, 1, 1) at x0 the unit forces
    //! d, -e1, -e2, -e3 sum to 0; their moments vanish since every line passes through x0.

    use certify_grasp::check::face::Face;
    use certify_grasp::check::pyramid::Pyramid;
    use certify_grasp::check::region::{check_vertex, Contact};
    use certify_grasp::check::vector::V;
    use certify_grasp::check::Item;
    use certify_grasp::num::Q;
    use certify_grasp::proof::types::{point, VertexCertificate};

    fn v(x: i64, y: i64, z: i64) -> V {
        [Q::from_int(x), Q::from_int(y), Q::from_int(z)]
    }

    /// A face through `origin` with no corners (so every point of its plane is in it).
    fn face(origin: V) -> Face {
        Face {
            corners: Vec::new(),
            normal: v(1, 0, 0),
            origin,
            u: v(0, 1, 0),
            v: v(0, 0, 1),
            whole: true,
        }
    }

    /// A pyramid given by its inward facet normals.
    fn pyramid(facets: &[V]) -> Pyramid {
        Pyramid::new(Vec::new(), facets.to_vec())
    }

    fn x() -> [V; 4] {
        [v(0, 0, 0), v(1, 0, 0), v(0, 1, 0), v(0, 0, 1)]
    }

    /// Checks the vertex with contact 0's pyramid `first` and the recorded directions, the
    /// forces derived (version 3).
    fn check(first: &Pyramid, directions: Vec<Option<V>>, focus: V) -> Result<(), String> {
        check_forces(first, directions, focus, None)
    }

    /// The same with the forces recorded (version 2).
    fn check_recorded(
        first: &Pyramid,
        directions: Vec<Option<V>>,
        focus: V,
        forces: [V; 4],
    ) -> Result<(), String> {
        check_forces(first, directions, focus, Some(forces))
    }

    fn check_forces(
        first: &Pyramid,
        directions: Vec<Option<V>>,
        focus: V,
        forces: Option<[V; 4]>,
    ) -> Result<(), String> {
        let faces = x().map(face);
        let others = [
            pyramid(&[v(-1, 0, 0)]),
            pyramid(&[v(0, -1, 0)]),
            pyramid(&[v(0, 0, -1)]),
        ];
        let contacts = [
            Contact {
                face: &faces[0],
                pyramid: first,
            },
            Contact {
                face: &faces[1],
                pyramid: &others[0],
            },
            Contact {
                face: &faces[2],
                pyramid: &others[1],
            },
            Contact {
                face: &faces[3],
                pyramid: &others[2],
            },
        ];
        let cert = VertexCertificate {
            focus: point(focus),
            forces: forces.map(|f| f.map(point)),
            directions: directions.into_iter().map(|d| d.map(point)).collect(),
        };
        let item = Item::Vertex {
            region: 1,
            vertex: 0,
        };
        check_vertex(&contacts, &[1, 1, 1, 1], &x(), &cert, &item).map_err(|f| f.to_string())
    }

    fn octant() -> Pyramid {
        pyramid(&[v(1, 0, 0), v(0, 1, 0), v(0, 0, 1)])
    }

    #[test]
    fn a_direction_of_the_pyramid_is_accepted() {
        assert_eq!(
            check(
                &octant(),
                vec![Some(v(1, 1, 1)), None, None, None],
                v(0, 0, 0)
            ),
            Ok(())
        );
    }

    #[test]
    fn derived_forces_need_cofactors_of_one_sign() {
        // d = (1, 1, 0) on the octant's boundary: d, -e1, -e2 are dependent (the cofactor
        // of -e3, -det(d, -e1, -e2) = -(d . e3), is 0), so no positive forces balance.
        let zero = check(
            &octant(),
            vec![Some(v(1, 1, 0)), None, None, None],
            v(0, 0, 0),
        );
        assert_eq!(
            zero.unwrap_err(),
            "region 1, vertex 0: cofactor 3 of the force directions is 0 (the other three \
             directions are linearly dependent): no positive forces along them balance"
        );
        // d = (1, 1, -1) in the half-space x >= 0: the cofactors are -1, -1, -1 and
        // -(d . e3) = 1 (d, -e1, -e2, -e3 all lie in the half-space z <= 0).
        let mixed = check(
            &pyramid(&[v(1, 0, 0)]),
            vec![Some(v(1, 1, -1)), None, None, None],
            v(0, 0, 0),
        );
        assert_eq!(
            mixed.unwrap_err(),
            "region 1, vertex 0: the cofactors of the force directions have signs - - - +: \
             the directions do not positively span R^3, no positive forces along them balance"
        );
        // Recorded forces are judged as recorded: the balancing unit forces pass with d =
        // (1, 1, 1), and the same d with derived forces passes too.
        let unit = [v(1, 1, 1), v(-1, 0, 0), v(0, -1, 0), v(0, 0, -1)];
        let dirs = vec![Some(v(1, 1, 1)), None, None, None];
        assert_eq!(
            check_recorded(&octant(), dirs.clone(), v(0, 0, 0), unit),
            Ok(())
        );
        assert_eq!(check(&octant(), dirs, v(0, 0, 0)), Ok(()));
    }

    #[test]
    fn forces_must_be_positive_multiples_of_their_directions() {
        let d = Some(v(1, 1, 1));
        let dirs = || vec![d.clone(), None, None, None];
        // Twice the unit forces: accepted.
        let twice = [v(2, 2, 2), v(-2, 0, 0), v(0, -2, 0), v(0, 0, -2)];
        assert_eq!(check_recorded(&octant(), dirs(), v(0, 0, 0), twice), Ok(()));
        // Forces 1 and 2 moved by -+t, t = (-1, 1, 0) along x2 - x1: the force and moment
        // sums stay 0 ((x1 - x2) x t = 0), but force 1 is off its line (f . w > 0 still).
        let skew = [v(2, 2, 2), v(-3, 1, 0), v(1, -3, 0), v(0, 0, -2)];
        assert_eq!(
            check_recorded(&octant(), dirs(), v(0, 0, 0), skew).unwrap_err(),
            "region 1, vertex 0: force 1 (-3, 1, 0) is not a positive multiple of its \
             direction (-1, 0, 0)"
        );
        // Force 3 reversed on its line.
        let reversed = [v(1, 1, 1), v(-1, 0, 0), v(0, -1, 0), v(0, 0, 1)];
        assert!(check_recorded(&octant(), dirs(), v(0, 0, 0), reversed)
            .unwrap_err()
            .starts_with("region 1, vertex 0: force 3 (0, 0, 1) is not a positive multiple"));
        // Every force on its line, force 0 twice as long: the sum is d. (With every line
        // through the focus the moments sum to focus x (force sum), so the moment check
        // cannot fail alone.)
        let unbalanced = [v(2, 2, 2), v(-1, 0, 0), v(0, -1, 0), v(0, 0, -1)];
        assert_eq!(
            check_recorded(&octant(), dirs(), v(0, 0, 0), unbalanced).unwrap_err(),
            "region 1, vertex 0: force sum is (1, 1, 1), not 0"
        );
    }

    #[test]
    fn a_direction_outside_the_pyramid_is_refused() {
        // The same certificate, but contact 0's pyramid is x <= 0: (1, 1, 1) is outside.
        let err = check(
            &pyramid(&[v(-1, 0, 0)]),
            vec![Some(v(1, 1, 1)), None, None, None],
            v(0, 0, 0),
        )
        .unwrap_err();
        assert_eq!(
            err,
            "region 1, vertex 0: recorded direction 0 is not a non-zero direction of the pyramid"
        );
    }

    #[test]
    fn a_zero_direction_is_refused() {
        let err = check(
            &octant(),
            vec![Some(v(0, 0, 0)), None, None, None],
            v(0, 0, 0),
        );
        assert_eq!(
            err.unwrap_err(),
            "region 1, vertex 0: recorded direction 0 is not a non-zero direction of the pyramid"
        );
    }

    #[test]
    fn a_direction_is_recorded_exactly_where_the_focus_is_a_contact() {
        let none = check(&octant(), Vec::new(), v(0, 0, 0)).unwrap_err();
        assert_eq!(
            none,
            "region 1, vertex 0: focus point equals contact 0 but no direction is recorded"
        );
        let extra = check(
            &octant(),
            vec![Some(v(1, 1, 1)), Some(v(-1, 0, 0)), None, None],
            v(0, 0, 0),
        )
        .unwrap_err();
        assert_eq!(
            extra,
            "region 1, vertex 0: a direction is recorded for contact 1 but the focus point is \
             not the contact"
        );
        let three = check(&octant(), vec![Some(v(1, 1, 1)), None, None], v(0, 0, 0));
        assert_eq!(
            three.unwrap_err(),
            "region 1, vertex 0: 3 directions recorded, expected 0 or 4"
        );
    }
}

mod pyramids {
    //! Item 3 by hand: strict cone membership, convex cyclic order, a zero edge, and the
    //! positive-spanning test of P3.

    use certify_grasp::check::pyramid::{check, positively_span, strictly_in_cone};
    use certify_grasp::check::vector::V;
    use certify_grasp::num::Q;

    fn v(x: i64, y: i64, z: i64) -> V {
        [Q::from_int(x), Q::from_int(y), Q::from_int(z)]
    }

    #[test]
    fn cone_membership_is_strict() {
        let n = v(0, 0, 1);
        let quarter = Q::new(1, 4).unwrap();
        // (1, 0, 4) is exactly on the cone of mu = 1/4: not strictly inside.
        assert!(!strictly_in_cone(&v(1, 0, 4), &n, &quarter));
        assert!(strictly_in_cone(&v(1, 0, 5), &n, &quarter));
        assert!(!strictly_in_cone(&v(0, 0, -1), &n, &quarter));
        // Along the normal, and perpendicular to it (e . n = 0).
        assert!(strictly_in_cone(&v(0, 0, 1), &n, &quarter));
        assert!(!strictly_in_cone(&v(1, 0, 0), &n, &quarter));
    }

    #[test]
    fn pyramids_in_convex_cyclic_order_are_accepted_and_others_refused() {
        let n = v(0, 0, 10);
        let mu = Q::one();
        let square = [v(1, 0, 10), v(0, 1, 10), v(-1, 0, 10), v(0, -1, 10)];
        let p = check(&square, &n, &mu, 4, 0)
            .map_err(|e| e.to_string())
            .unwrap();
        // The facets, turned towards the normal, are primitive: e_j x e_(j+1).
        assert_eq!(p.facets[0], v(-10, -10, 1));
        assert!(p.contains(&v(0, 0, 1)));
        assert!(!p.contains(&v(1, 1, 1)));
        // The reverse order gives the same cone.
        let mut reversed = square.clone();
        reversed.reverse();
        assert!(check(&reversed, &n, &mu, 4, 0).is_ok());
        let crossed = [v(1, 0, 10), v(-1, 0, 10), v(0, 1, 10), v(0, -1, 10)];
        let err = check(&crossed, &n, &mu, 4, 0).map(|_| ()).unwrap_err();
        assert!(err.to_string().contains("facet 0 is degenerate"), "{err}");
        // A quadrilateral around the axis taken out of order, no two consecutive edges in a
        // plane with the normal: every facet is proper, but the order is not convex.
        let star = [v(2, 1, 10), v(-1, -1, 10), v(-1, 2, 10), v(1, -1, 10)];
        let err = check(&star, &n, &mu, 4, 0).map(|_| ()).unwrap_err();
        assert!(
            err.to_string().contains("not in convex cyclic order"),
            "{err}"
        );
        let zero = [v(1, 0, 10), v(0, 0, 0), v(-1, 0, 10), v(0, -1, 10)];
        let err = check(&zero, &n, &mu, 4, 3).map(|_| ()).unwrap_err();
        assert_eq!(
            err.to_string(),
            "face 3, pyramid: edge 1 is the zero vector"
        );
        let err = check(&square, &n, &mu, 5, 0).map(|_| ()).unwrap_err();
        assert_eq!(
            err.to_string(),
            "face 0, pyramid: 4 edges, but m is 5 (at least 3)"
        );
        let wide = [v(1, 0, 1), v(0, 1, 10), v(-1, 0, 10), v(0, -1, 10)];
        let err = check(&wide, &n, &Q::new(1, 2).unwrap(), 4, 0)
            .map(|_| ())
            .unwrap_err();
        assert!(
            err.to_string()
                .contains("edge 0 (1, 0, 1) is not strictly inside"),
            "{err}"
        );
    }

    #[test]
    fn tetrahedron_directions_positively_span() {
        let (a, b, c, d) = (v(1, 1, 1), v(1, -1, -1), v(-1, 1, -1), v(-1, -1, 1));
        assert!(positively_span([&a, &b, &c, &d]));
        assert!(positively_span([&b, &a, &c, &d]));
        let e = v(1, 1, 2);
        assert!(!positively_span([&a, &b, &c, &e]));
        // Three in a plane with the fourth: a zero cofactor.
        let flat = v(0, 0, 1);
        assert!(!positively_span([
            &v(1, 0, 0),
            &v(0, 1, 0),
            &v(-1, -1, 0),
            &flat
        ]));
    }
}

mod rectangles_apart {
    //! Item 6's second certificate on the golden tetrahedron box: its rectangles miss the
    //! other faces; grown onto an edge or a corner of their face, they meet the face on the
    //! other side. Face 0 is (1,-1,-1) + a (0,2,2) + b (-2,-1,1), its corners (a, b) = (0, 0),
    //! (1, 0) and (1/2, 1) (by hand: (1,1,1) is a = 1, and (-1,-1,1) is the origin plus
    //! 1/2 (0,2,2) plus (-2,-1,1)); its edges b = 0, 2a + b = 2 and b = 2a are each shared with
    //! another face of the tetrahedron (b = 0 with the face through (1,1,1), (1,-1,-1) and
    //! (-1,1,-1)).

    use certify_grasp::check::face::Face;
    use certify_grasp::check::region::{check_rects_apart, Contact};
    use certify_grasp::check::{check_object_and_faces, Item};
    use certify_grasp::num::Q;
    use certify_grasp::proof::read_proof;
    use certify_grasp::proof::types::{Rat, Rect};
    use certify_grasp::proof::Proof;

    use super::proof_support::*;

    fn check(grow: impl Fn(&mut [Rect; 4])) -> Result<(), String> {
        check_skewed(false, grow)
    }

    /// As [`check`]; with `skew`, face 0's frame is (u, v + u) instead of (u, v), so that
    /// x = origin + a u + b (v + u), i.e. the true coordinates are (a + b, b): its corners
    /// are then (a, b) = (0, 0), (1, 0), (-1/2, 1).
    fn check_skewed(skew: bool, grow: impl Fn(&mut [Rect; 4])) -> Result<(), String> {
        let bytes = std::fs::read(repo(GOLDEN)).unwrap();
        let Ok(Proof::Regions(proof)) = read_proof(&bytes) else {
            unreachable!("the golden is a region proof")
        };
        let object = std::fs::read(repo(OBJECT)).unwrap();
        let verified = check_object_and_faces(&proof, &object).unwrap();
        let f0 = &verified.faces[0].1;
        let skewed = Face {
            corners: f0.corners.clone(),
            normal: f0.normal.clone(),
            origin: f0.origin.clone(),
            u: f0.u.clone(),
            v: [0, 1, 2].map(|k| &f0.v[k] + &f0.u[k]),
            whole: f0.whole,
        };
        let contacts = [0, 1, 2, 3].map(|i| Contact {
            face: if i == 0 && skew {
                &skewed
            } else {
                &verified.faces[i].1
            },
            pyramid: &verified.faces[i].2,
        });
        let mut rects = proof.regions[0].rects.clone();
        grow(&mut rects);
        let item = Item::Region { region: 1 };
        check_rects_apart(&contacts, &rects, &item).map_err(|f| f.to_string())
    }

    fn rat(n: i64, d: i64) -> Rat {
        Rat(Q::new(n, d).unwrap())
    }

    #[test]
    fn the_golden_rectangles_are_apart() {
        assert_eq!(check(|_| {}), Ok(()));
    }

    #[test]
    fn a_rectangle_reaching_an_edge_meets_the_neighbouring_face() {
        // Rectangle 0's b- moved from 32/105 onto the edge b = 0.
        let err = check(|r| r[0].b[0] = rat(0, 1)).unwrap_err();
        assert!(
            err.starts_with("region 1: rectangle 0 meets the face of contact "),
            "{err}"
        );
        // Just short of the edge it is apart.
        assert_eq!(check(|r| r[0].b[0] = rat(1, 1000)), Ok(()));
    }

    #[test]
    fn in_a_skewed_frame_too() {
        // u . (v + u) = 8: the (a, b) coordinates of the shared corners need the whole
        // Gram matrix. The edge b = 0 from (0, 0) to (1, 0) is shared, as before.
        let set = |a: [Rat; 2], b: [Rat; 2]| {
            move |r: &mut [Rect; 4]| {
                r[0] = Rect {
                    a: a.clone(),
                    b: b.clone(),
                }
            }
        };
        let near = set([rat(1, 2), rat(3, 5)], [rat(1, 100), rat(1, 10)]);
        assert_eq!(check_skewed(true, near), Ok(()));
        let onto = set([rat(1, 2), rat(3, 5)], [rat(0, 1), rat(1, 10)]);
        let err = check_skewed(true, onto).unwrap_err();
        assert!(
            err.starts_with("region 1: rectangle 0 meets the face of contact "),
            "{err}"
        );
        // Holding the corner (1, 0) only: a in [1, 11/10], b in [0, 1/10].
        let corner = set([rat(1, 1), rat(11, 10)], [rat(0, 1), rat(1, 10)]);
        assert!(check_skewed(true, corner).is_err());
        // Beside the edge from (1, 0) to (-1/2, 1), 2 (a + b) + b = 2 in these coordinates
        // (true 2A + B = 2, shared with another face): a in [1/2, 27/50], b in [1/5, 3/10]
        // reaches 2 (27/50 + 3/10) + 3/10 = 1.98 at most; a+ = 11/20 reaches 2.
        let beside = set([rat(1, 2), rat(27, 50)], [rat(1, 5), rat(3, 10)]);
        assert_eq!(check_skewed(true, beside), Ok(()));
        let reaching = set([rat(1, 2), rat(11, 20)], [rat(1, 5), rat(3, 10)]);
        assert!(check_skewed(true, reaching).is_err());
    }

    #[test]
    fn a_rectangle_reaching_a_corner_meets_the_faces_there() {
        // Rectangle 0 grown to [0, 21/40] x [0, 38/105] holds the corner (0, 0).
        let err = check(|r| {
            r[0].a[0] = rat(0, 1);
            r[0].b[0] = rat(0, 1);
        })
        .unwrap_err();
        assert!(
            err.contains("rectangle 0 meets the face of contact"),
            "{err}"
        );
    }
}

mod triangles {
    //! Item 6's first certificate by hand: contacts x0 = (0, a0, 0), x1 = (1, a1, 0),
    //! x2 = (2, 3/2, 0) and x3 = (0, 0, 5) (faces in planes x = const, coordinates (a, b)
    //! along y and z). The triangle 012 has normal D = (0, 0, 3/2 + a0 - 2 a1), zero where
    //! a1 = (a0 + 3/2) / 2; the triangle 013 has D = (5 (a1 - a0), -5, -a0), never zero.

    use certify_grasp::check::face::Face;
    use certify_grasp::check::pyramid::Pyramid;
    use certify_grasp::check::region::{non_collinear_triple, Contact};
    use certify_grasp::check::vector::V;
    use certify_grasp::num::Q;
    use certify_grasp::proof::types::{Rat, Rect};

    fn q(n: i64, d: i64) -> Q {
        Q::new(n, d).unwrap()
    }

    fn face(origin: V) -> Face {
        let v = |x, y, z| [Q::from_int(x), Q::from_int(y), Q::from_int(z)];
        Face {
            corners: Vec::new(),
            normal: v(1, 0, 0),
            origin,
            u: v(0, 1, 0),
            v: v(0, 0, 1),
            whole: true,
        }
    }

    /// The first certified triple with a0 in `a0`, a1 in `a1` (all other coordinates 0).
    fn triple(a0: [Q; 2], a1: [Q; 2]) -> Option<[usize; 3]> {
        let z = || Q::from_int(0);
        let faces = [
            face([z(), z(), z()]),
            face([Q::from_int(1), z(), z()]),
            face([Q::from_int(2), q(3, 2), z()]),
            face([z(), z(), Q::from_int(5)]),
        ];
        let pyramid = Pyramid::new(Vec::new(), Vec::new());
        let contacts = faces.each_ref().map(|f| Contact {
            face: f,
            pyramid: &pyramid,
        });
        let point = || [Rat(z()), Rat(z())];
        let rect = |a: [Q; 2]| Rect {
            a: a.map(Rat),
            b: point(),
        };
        let rects = [rect(a0), rect(a1), rect([z(), z()]), rect([z(), z()])];
        non_collinear_triple(&contacts, &rects)
    }

    #[test]
    fn a_triangle_degenerating_inside_the_box_is_skipped() {
        // a0 in [-1, 1], a1 in [0, 1]: 012 degenerates at a0 = -1/2, a1 = 1/2 (not at the
        // centre, where D = (0, 0, 1/2)); 013 never does.
        assert_eq!(
            triple([q(-1, 1), q(1, 1)], [q(0, 1), q(1, 1)]),
            Some([0, 1, 3])
        );
    }

    #[test]
    fn a_triangle_that_never_degenerates_is_found_first() {
        // a0 in [0, 1/4], a1 = 1/2: D_z = 1/2 + a0 in [1/2, 3/4], positive; at the centre
        // 5/8 (at twice the centre it would be -1/4).
        assert_eq!(
            triple([q(0, 1), q(1, 4)], [q(1, 2), q(1, 2)]),
            Some([0, 1, 2])
        );
        // a0 in [0, 1/4], a1 = 1: D_z = a0 - 1/2 in [-1/2, -1/4], negative, and so is c;
        // (at minus the half-width, (-1/8, 0), it would be 11/8).
        assert_eq!(
            triple([q(0, 1), q(1, 4)], [q(1, 1), q(1, 1)]),
            Some([0, 1, 2])
        );
    }

    #[test]
    fn a_triangle_degenerate_at_the_centre_is_skipped() {
        // The point box a0 = 1/2, a1 = 1: x0, x1, x2 are collinear there (D_z = 0, so
        // c = 0); 013 is certified.
        assert_eq!(
            triple([q(1, 2), q(1, 2)], [q(1, 1), q(1, 1)]),
            Some([0, 1, 3])
        );
    }
}
