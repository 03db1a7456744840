//! Embeddedness (issue 22): no two polygons of an object meet except at the vertices and
//! along the edges they share, decided exactly by the planner's reader
//! (`grasp::mesh::embedded`) and, on its own, by the checker's (`check::mesh`).
//!
//! - The adversary's constructions (`proofs/rejected/objects/inside-out-plate-*.off`) pass
//!   every other check and are refused by both readers and by the CLI.
//! - Every corpus object that loaded before still loads in both (no false positives).
//! - On random triangle soups over a small grid (shared corners, coplanar and collinear
//!   contacts, straight corners) the swept test equals the all-pairs one, and the checker
//!   names the same two polygons; on random closed meshes both readers accept the same.

mod cli_support;

use certify_grasp::check::mesh::{parse, Mesh};
use certify_grasp::grasp::faces::{load_object, object_from_polygons};
use certify_grasp::grasp::mesh::embedded::{check, check_all_pairs, Contact};
use certify_grasp::grasp::mesh::MeshErrorKind;
use certify_grasp::linalg::Vec3;
use certify_grasp::num::Q;
use certify_grasp::proof::types::MeshFormat;
use cli_support::{code, repo, run, stderr, stdout};
use proptest::prelude::*;
use std::path::Path;

const TUBE: &str = "proofs/rejected/objects/inside-out-plate-tube.off";
const BRIDGES: &str = "proofs/rejected/objects/inside-out-plate-bridges.off";

fn q(n: i64, d: i64) -> Q {
    Q::new(n, d).unwrap()
}

/// The checker's reading of an OFF text and its whole-mesh checks in the checker's order,
/// up to and including embeddedness.
fn checker_verdict(text: &str) -> Result<Mesh, String> {
    let mesh = parse(MeshFormat::Off, text.as_bytes())?;
    mesh.check_polygons()?;
    mesh.closed_and_oriented()?;
    mesh.connected()?;
    mesh.orientation()?;
    mesh.embedded()?;
    Ok(mesh)
}

fn format_of(path: &Path) -> Option<MeshFormat> {
    match path.extension()?.to_str()? {
        "off" => Some(MeshFormat::Off),
        "obj" => Some(MeshFormat::Obj),
        "stl" => Some(MeshFormat::Stl),
        "ply" => Some(MeshFormat::Ply),
        _ => None,
    }
}

#[test]
fn the_tube_mesh_passes_every_other_check_and_both_readers_refuse_it() {
    let text = std::fs::read_to_string(repo(TUBE)).unwrap();
    let mesh = parse(MeshFormat::Off, text.as_bytes()).unwrap();
    mesh.check_polygons().unwrap();
    mesh.closed_and_oriented().unwrap();
    mesh.connected().unwrap();
    assert_eq!(mesh.orientation().unwrap(), Q::one());
    let e = mesh.embedded().unwrap_err();
    assert!(
        e.starts_with("polygons 3 and 10 intersect along the segment (6/11, 51/11, 54/11)-(9/11, 54/11, 54/11)"),
        "{e}"
    );
    let e = load_object(&repo(TUBE)).unwrap_err();
    match &*e.kind {
        MeshErrorKind::SelfIntersecting { faces, contact } => {
            assert_eq!((faces.0.index, faces.1.index), (3, 10));
            let a = Vec3::new(q(6, 11), q(51, 11), q(54, 11));
            let b = Vec3::new(q(9, 11), q(54, 11), q(54, 11));
            assert_eq!(*contact, Contact::Segment(a, b));
        }
        other => panic!("{other:?}"),
    }
    // The plate is inside out: its near face (polygon 3) winds counter-clockwise about
    // (-1, 1, 1), away from the tetrahedron, like the face 3 of the tetrahedron it covers.
    let near = mesh.area_vector(3);
    assert!(near[0].is_negative() && near[1].is_positive() && near[2].is_positive());
}

#[test]
fn the_bridge_mesh_is_refused_by_both_readers_for_its_repeated_vertex() {
    let text = std::fs::read_to_string(repo(BRIDGES)).unwrap();
    let mesh = parse(MeshFormat::Off, text.as_bytes()).unwrap();
    // Closed, consistently wound, connected, positive volume: what the checker checked.
    mesh.closed_and_oriented().unwrap();
    mesh.connected().unwrap();
    assert_eq!(mesh.orientation().unwrap(), Q::one());
    for bridge in [12, 13] {
        assert!(mesh.area_vector(bridge).iter().all(Q::is_zero));
    }
    assert_eq!(
        mesh.check_polygons().unwrap_err(),
        "polygon 12: vertex (-1, 7, 4) appears twice"
    );
    let e = load_object(&repo(BRIDGES)).unwrap_err();
    assert!(
        matches!(&*e.kind, MeshErrorKind::RepeatedVertex { face, .. } if face.index == 12),
        "{e}"
    );
}

#[test]
fn the_cli_refuses_the_constructions_and_their_proofs() {
    for sub in ["faces", "plan"] {
        let out = run(&[sub, repo(TUBE).to_str().unwrap()]);
        let err = stderr(&out);
        assert_eq!(code(&out), 2, "{sub}: {err}");
        assert!(
            err.contains("face 3 (line 32) and face 10 (line 41) intersect along the segment")
                && err.contains("the mesh is self-intersecting, so its inside is not defined"),
            "{sub}: {err}"
        );
        let out = run(&[sub, repo(BRIDGES).to_str().unwrap()]);
        let err = stderr(&out);
        assert_eq!(code(&out), 2, "{sub}: {err}");
        assert!(
            err.contains("face 12 (line 35): degenerate face: vertex (-1, 7, 4) appears twice"),
            "{err}"
        );
    }
    for (name, needle) in [
        (
            "inside-out-plate-tube",
            "object: polygons 3 and 10 intersect",
        ),
        (
            "inside-out-plate-bridges",
            "object: polygon 12: vertex (-1, 7, 4) appears twice",
        ),
    ] {
        let proof = repo(&format!("proofs/rejected/{name}.json"));
        let out = run(&["check", proof.to_str().unwrap()]);
        assert_eq!(code(&out), 1, "{name}: {}", stderr(&out));
        let all = stdout(&out) + &stderr(&out);
        assert!(
            all.contains("REJECTED") && all.contains(needle),
            "{name}: {all}"
        );
    }
}

/// The corpus files that the planner's reader loaded before embeddedness was checked
/// (`corpus/real/README.md` lists what it said of each real mesh), but for
/// `robosuite-handles.obj`, which is not embedded.
fn loading_corpus() -> Vec<std::path::PathBuf> {
    let mut files = Vec::new();
    for dir in ["corpus/objects", "corpus/scale"] {
        for entry in std::fs::read_dir(repo(dir)).unwrap() {
            let path = entry.unwrap().path();
            if format_of(&path).is_some() {
                files.push(path);
            }
        }
    }
    for name in [
        "robosuite-lemon.stl",
        "robosuite-lemon.obj",
        "robosuite-bread.stl",
        "robosuite-can.obj",
        "robosuite-cylinder.obj",
        "pybullet-cylinder.obj",
        "pybullet-shape_sorter.obj",
        "pybullet-torus_textured.obj",
        "pybullet-jenga.obj",
    ] {
        files.push(repo(&format!("corpus/real/{name}")));
    }
    files.sort();
    files
}

/// `robosuite-handles.obj` loaded before, and is self-intersecting: on the plane
/// z = 0.085075 the tip (-0.141356, -0.044689) of triangle 88 lies inside triangle 81,
/// whose edge is at y = -0.044654 (3.5e-5 higher; the hypotenuse is at x = -0.0998), so
/// the two overlap. Both readers refuse it for those two polygons.
#[test]
fn the_real_handles_mesh_is_refused_for_its_overlapping_triangles() {
    let path = repo("corpus/real/robosuite-handles.obj");
    let e = load_object(&path).unwrap_err();
    match &*e.kind {
        MeshErrorKind::SelfIntersecting { faces, contact } => {
            assert_eq!((faces.0.index, faces.1.index), (81, 88), "{e}");
            assert!(matches!(contact, Contact::Overlap(_)), "{e}");
        }
        other => panic!("{other:?}"),
    }
    let mesh = parse(MeshFormat::Obj, &std::fs::read(&path).unwrap()).unwrap();
    mesh.check_polygons().unwrap();
    let e = mesh.embedded().unwrap_err();
    assert!(
        e.starts_with("polygons 81 and 88 overlap in their common plane"),
        "{e}"
    );
}

#[test]
fn every_corpus_object_that_loaded_still_loads_in_both_readers() {
    let files = loading_corpus();
    assert!(files.len() >= 35, "{}", files.len());
    for path in files {
        load_object(&path).unwrap_or_else(|e| panic!("planner: {e}"));
        let bytes = std::fs::read(&path).unwrap();
        let format = format_of(&path).unwrap();
        let mesh = parse(format, &bytes).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let facts = mesh
            .check_polygons()
            .and_then(|()| mesh.closed_and_oriented())
            .and_then(|()| mesh.connected())
            .and_then(|()| mesh.orientation().map(|_| ()))
            .and_then(|()| mesh.embedded());
        facts.unwrap_or_else(|e| panic!("checker: {}: {e}", path.display()));
    }
}

/// The regular tetrahedron (0,0,0), (k,0,0), (0,k,0), (0,0,k) with each edge cut into k
/// pieces: four faces of 3k corners, 3(k - 1) of them straight; the neighbours share the
/// pieces. Embedded, and every contact at a straight corner is allowed.
#[test]
fn straight_corners_and_their_shared_pieces_are_embedded() {
    for k in [2i64, 3, 5] {
        let corners = [[0, 0, 0], [k, 0, 0], [0, k, 0], [0, 0, k]];
        let mut vertices: Vec<Vec3> = Vec::new();
        let mut point = |a: usize, b: usize, t: i64| {
            let p: [i64; 3] =
                std::array::from_fn(|c| (corners[a][c] * (k - t) + corners[b][c] * t) / k);
            let p = Vec3::from_ints(p[0], p[1], p[2]);
            vertices.iter().position(|x| *x == p).unwrap_or_else(|| {
                vertices.push(p);
                vertices.len() - 1
            })
        };
        let mut polygons = Vec::new();
        for [a, b, c] in [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]] {
            let mut cycle = Vec::new();
            for (x, y) in [(a, b), (b, c), (c, a)] {
                for t in 0..k {
                    cycle.push(point(x, y, t));
                }
            }
            polygons.push(cycle);
        }
        assert_eq!(check(&vertices, &polygons), Ok(()), "k = {k}");
        assert_eq!(check_all_pairs(&vertices, &polygons), Ok(()), "k = {k}");
        object_from_polygons(vertices.clone(), polygons.clone()).unwrap();
        checker_verdict(&off_text(&vertices, &polygons)).unwrap();
    }
}

/// A non-convex polygon is cut exactly, not into its hull: a triangle through the notch of
/// an L misses it, one through the L's arm does not (both readers).
#[test]
fn a_triangle_through_the_notch_of_a_non_convex_polygon_misses_it() {
    let l = [(0, 0), (4, 0), (4, 2), (2, 2), (2, 4), (0, 4)];
    for ((x, y), hits) in [
        ((3, 3), false),
        ((1, 3), true),
        ((3, 1), true),
        ((2, 2), true),
    ] {
        let mut vertices: Vec<Vec3> = l.iter().map(|&(a, b)| Vec3::from_ints(a, b, 0)).collect();
        vertices.push(Vec3::from_ints(x, y, -1));
        vertices.push(Vec3::from_ints(x, y, 1));
        vertices.push(Vec3::from_ints(x + 5, y + 7, 0));
        let polygons = vec![(0..6).collect(), vec![6, 7, 8]];
        let planner = check(&vertices, &polygons);
        assert_eq!(planner.is_err(), hits, "({x}, {y}): {planner:?}");
        assert_eq!(planner, check_all_pairs(&vertices, &polygons));
        same_verdict_in_checker(&vertices, &polygons).unwrap();
    }
}

fn off_text(vertices: &[Vec3], polygons: &[Vec<usize>]) -> String {
    let mut text = format!("OFF\n{} {} 0\n", vertices.len(), polygons.len());
    for v in vertices {
        text.push_str(&format!("{} {} {}\n", v.0[0], v.0[1], v.0[2]));
    }
    for p in polygons {
        let ids: Vec<String> = p.iter().map(ToString::to_string).collect();
        text.push_str(&format!("{} {}\n", p.len(), ids.join(" ")));
    }
    text
}

/// A vertex index for the point, welding equal points.
fn index_of(vertices: &mut Vec<Vec3>, p: Vec3) -> usize {
    vertices.iter().position(|x| *x == p).unwrap_or_else(|| {
        vertices.push(p);
        vertices.len() - 1
    })
}

/// A triangle's three grid points, and whether the midpoint of its first edge is a straight
/// corner.
type Shape = ([(i64, i64, i64); 3], bool);

/// Polygons over grid points: triangles, some with the midpoint of their first edge as a
/// straight corner; degenerate ones dropped.
fn soup(shapes: &[Shape]) -> (Vec<Vec3>, Vec<Vec<usize>>) {
    let mut vertices = Vec::new();
    let mut polygons = Vec::new();
    for (corners, midpoint) in shapes {
        let p = corners.map(|(x, y, z)| Vec3::from_ints(2 * x, 2 * y, 2 * z));
        if p[1].sub(&p[0]).cross(&p[2].sub(&p[0])).is_zero() {
            continue;
        }
        let mut polygon = vec![index_of(&mut vertices, p[0].clone())];
        if *midpoint {
            let m = p[0].add(&p[1]).scale(&q(1, 2));
            polygon.push(index_of(&mut vertices, m));
        }
        polygon.push(index_of(&mut vertices, p[1].clone()));
        polygon.push(index_of(&mut vertices, p[2].clone()));
        polygons.push(polygon);
    }
    (vertices, polygons)
}

/// The checker names the same two polygons as the planner (or accepts with it).
fn same_verdict_in_checker(vertices: &[Vec3], polygons: &[Vec<usize>]) -> Result<(), String> {
    let planner = check(vertices, polygons);
    let text = off_text(vertices, polygons);
    let mesh = parse(MeshFormat::Off, text.as_bytes())?;
    mesh.check_polygons()?;
    match (planner, mesh.embedded()) {
        (Ok(()), Ok(())) => Ok(()),
        (Err(e), Err(message))
            if message.starts_with(&format!("polygons {} and {} ", e.first, e.second)) =>
        {
            Ok(())
        }
        (planner, checker) => Err(format!("planner {planner:?}, checker {checker:?}")),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1500))]

    #[test]
    fn swept_equals_all_pairs_and_the_checker_agrees_on_random_soups(
        shapes in proptest::collection::vec(
            (proptest::array::uniform3((0i64..3, 0i64..3, 0i64..3)), proptest::bool::weighted(0.3)),
            2..7,
        ),
    ) {
        let (vertices, polygons) = soup(&shapes);
        prop_assume!(!polygons.is_empty());
        let swept = check(&vertices, &polygons);
        prop_assert_eq!(&swept, &check_all_pairs(&vertices, &polygons));
        let agreed = same_verdict_in_checker(&vertices, &polygons);
        prop_assert!(agreed.is_ok(), "{}", agreed.unwrap_err());
    }

    /// Closed meshes: an octahedron and a triangulated cube with every vertex anywhere on
    /// a small grid. Both readers accept the same meshes, and where the planner's finds
    /// two polygons intersecting, the checker's names the same two.
    #[test]
    fn both_readers_accept_the_same_random_closed_meshes(
        cube in proptest::bool::ANY,
        points in proptest::collection::vec((-3i64..4, -3i64..4, -3i64..4), 8),
    ) {
        let (faces, count): (&[[usize; 3]], usize) = if cube {
            (&[
                [0, 3, 2], [0, 2, 1], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4],
                [1, 2, 6], [1, 6, 5], [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7],
            ], 8)
        } else {
            (&[
                [0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4],
                [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5],
            ], 6)
        };
        let vertices: Vec<Vec3> = points[..count]
            .iter()
            .map(|&(x, y, z)| Vec3::from_ints(x, y, z))
            .collect();
        let polygons: Vec<Vec<usize>> = faces.iter().map(|f| f.to_vec()).collect();
        let planner = object_from_polygons(vertices.clone(), polygons.clone());
        let checker = checker_verdict(&off_text(&vertices, &polygons));
        prop_assert_eq!(planner.is_ok(), checker.is_ok(), "{:?} / {:?}", planner.as_ref().err().map(ToString::to_string), checker.as_ref().err());
        if let Err(e) = &planner {
            if let MeshErrorKind::SelfIntersecting { faces, .. } = &*e.kind {
                let message = checker.unwrap_err();
                let named = format!("polygons {} and {} ", faces.0.index, faces.1.index);
                prop_assert!(message.starts_with(&named), "{} / {}", e, message);
            }
        }
    }
}

/// Attacks on the test itself, each decided alike by the swept and all-pairs searches and
/// by the checker: degenerate contacts that a test with a tolerance, or one that looked at
/// edges only, would miss or invent.
#[test]
fn degenerate_contacts_are_decided_exactly_by_both_readers() {
    let v = |x: i64, y: i64, z: i64| Vec3::from_ints(x, y, z);
    let big = Q::from_int(3).pow(80);
    // (what, vertices, polygons, whether they intersect)
    type Case = (&'static str, Vec<Vec3>, Vec<Vec<usize>>, bool);
    let cases: Vec<Case> = vec![
        // An edge through a corner of the other triangle (not shared): a point contact.
        (
            "edge through a corner",
            vec![
                v(0, 0, 0),
                v(4, 0, 0),
                v(0, 4, 0),
                v(-1, -1, -1),
                v(1, 1, 1),
                v(-3, 5, 2),
            ],
            vec![vec![0, 1, 2], vec![3, 4, 5]],
            true,
        ),
        // The same edge moved off by 1/3^80 in z at the corner: apart.
        (
            "edge just beside a corner",
            vec![
                v(0, 0, 0),
                v(4, 0, 0),
                v(0, 4, 0),
                v(-1, -1, -1),
                Vec3::new(Q::one(), Q::one(), Q::one() + Q::one() / big.clone()),
                v(-3, 5, 2),
            ],
            vec![vec![0, 1, 2], vec![3, 4, 5]],
            false,
        ),
        // Two quads sharing two opposite corners and crossing along their diagonals (each
        // quad's edges touch the other only at those corners).
        (
            "diagonals crossing",
            vec![
                v(0, 0, 0),
                v(2, 2, 0),
                v(2, 0, 1),
                v(0, 2, -1),
                v(0, 2, 1),
                v(2, 0, -1),
            ],
            vec![vec![0, 2, 1, 3], vec![0, 5, 1, 4]],
            true,
        ),
        // Touching along a segment that is no edge of either: a wall standing on a floor.
        (
            "wall on a floor",
            vec![
                v(0, 0, 0),
                v(4, 0, 0),
                v(4, 4, 0),
                v(0, 4, 0),
                v(1, 1, 0),
                v(3, 3, 0),
                v(2, 2, 3),
            ],
            vec![vec![0, 1, 2, 3], vec![4, 5, 6]],
            true,
        ),
        // Sharing a vertex, on opposite sides of a ray from it, along which they touch:
        // (0,0,0)-(1,1,0) is an edge of the second, part of an edge of the first.
        (
            "wedges along a ray",
            vec![v(0, 0, 0), v(4, 0, 0), v(2, 2, 0), v(1, 1, 0), v(-3, 1, 0)],
            vec![vec![0, 1, 2], vec![0, 3, 4]],
            true,
        ),
        // The same across a shared edge: allowed.
        (
            "across a shared edge",
            vec![v(0, 0, 0), v(4, 0, 0), v(2, 2, 0), v(-3, 1, 0)],
            vec![vec![0, 1, 2], vec![0, 2, 3]],
            false,
        ),
        // Huge and tiny coordinates in one mesh: a needle 3^80 long through a triangle
        // 3^-80 wide.
        (
            "huge needle through a tiny triangle",
            vec![
                Vec3::new(Q::zero(), Q::zero(), Q::zero()),
                Vec3::new(Q::one() / big.clone(), Q::zero(), Q::zero()),
                Vec3::new(Q::zero(), Q::one() / big.clone(), Q::zero()),
                Vec3::new(
                    Q::one() / (big.clone() * Q::from_int(4)),
                    Q::one() / (big.clone() * Q::from_int(4)),
                    -big.clone(),
                ),
                Vec3::new(
                    Q::one() / (big.clone() * Q::from_int(4)),
                    Q::one() / (big.clone() * Q::from_int(4)),
                    big.clone(),
                ),
                Vec3::new(big.clone(), big.clone(), Q::zero()),
            ],
            vec![vec![0, 1, 2], vec![3, 4, 5]],
            true,
        ),
    ];
    for (name, vertices, polygons, intersecting) in cases {
        let swept = check(&vertices, &polygons);
        assert_eq!(swept.is_err(), intersecting, "{name}: {swept:?}");
        assert_eq!(swept, check_all_pairs(&vertices, &polygons), "{name}");
        same_verdict_in_checker(&vertices, &polygons).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
}
