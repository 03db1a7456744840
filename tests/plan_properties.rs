//! Laws of the planner on random convex polyhedra (hulls of random small-integer points,
//! built by brute force over triples with exact plane tests): every reported box vertex
//! has an exact equilibrium certificate that the independent checker accepts, and every
//! box vertex lies in the exact P_s (some focus point works, by an LP of its own). The
//! random hulls come from a fixed seed and the test asserts that regions were checked.

use certify_grasp::grasp::faces::{load_object, object_from_polygons};
use certify_grasp::linalg::Vec3;
use certify_grasp::num::Q;
use certify_grasp::plan::pipeline::{
    fix_grasp, is_feasible, pattern_polytope, plan_quadruple_p3, PlanOptions,
};
use certify_grasp::plan::pyramids::PyramidMode;
use certify_grasp::plan::quadruples;
use certify_grasp::plan::record::P3Record;
use certify_grasp::polytope::projection::lifted_facets::projection_is_full_dimensional;
use certify_grasp::polytope::projection::{project, Method};
use certify_grasp::proof::types::MeshFormat;
use certify_grasp::proof::writer::{region_proof, RegionInput};
use certify_grasp::regions::box_lp::{build_region_lp, VertexRows, Weights};
use certify_grasp::regions::solve::{solve_region_lp, Hint};
use proptest::prelude::*;

mod hull_support;
use hull_support::{hull, off_text};

fn options(mu: Q) -> PlanOptions {
    PlanOptions {
        mu,
        cone: 4,
        weights: Weights::default(),
        method: Method::Tuple,
        pyramids: PyramidMode::Best,
        rows: VertexRows::Worst,
        hint: Hint::Float,
    }
}

/// For the first quadruple that P3 admits (shrinking the cone if needed) and the pattern
/// `++++`: plans the region; if there is one, checks its 256 vertices against the exact P_s
/// by an LP in the focus point alone, and builds its proof with the proof writer, which runs
/// the independent checker. Returns whether a region was checked.
fn check_first_region(path: &std::path::Path, bytes: &[u8]) -> Result<bool, TestCaseError> {
    let fail = |e: String| TestCaseError::fail(e);
    let object = load_object(path).map_err(|e| fail(e.to_string()))?;
    let mu = Q::new(1, 2).unwrap();
    let options = options(mu.clone());
    for (index, faces) in quadruples(object.faces.len()).enumerate() {
        let planned = plan_quadruple_p3(&object, index as u64, faces, &options)
            .map_err(|e| fail(e.to_string()))?;
        let Ok((p3, sets)) = planned else {
            continue;
        };
        let planned_p3 = !matches!(p3, P3Record::Fails { .. });
        prop_assert!(planned_p3, "a planned quadruple with a failing P3 record");
        // Every set chosen (centred or tilted) must give checkable regions: take the last.
        let pyramids = &sets[sets.len() - 1].pyramids;
        let signs = [1, 1, 1, 1];
        let polytope =
            pattern_polytope(&object, &faces, &signs, pyramids).map_err(|e| fail(e.to_string()))?;
        // As the planner does: an empty P_s or a flat Q_s (no box with positive sides) has
        // no region; contour tracking would report the flat one as an error.
        let full = projection_is_full_dimensional(&polytope, &[8, 9, 10])
            .map_err(|e| fail(e.to_string()))?;
        if full != Some(true) {
            return Ok(false);
        }
        let projected =
            project(&polytope, &[8, 9, 10], Method::Contour).map_err(|e| fail(e.to_string()))?;
        let face_refs = std::array::from_fn(|i| &object.faces[faces[i]]);
        let lp = build_region_lp(
            &projected.polytope,
            face_refs,
            &object.centre_of_mass,
            &options.weights,
            VertexRows::Worst,
        )
        .map_err(|e| fail(e.to_string()))?;
        let solution = solve_region_lp(&lp, Hint::Float).map_err(|e| fail(e.to_string()))?;
        if !solution.u.is_positive() {
            return Ok(false);
        }
        let grasp_box = &solution.grasp_box;
        prop_assert!(grasp_box.inside(&projected.polytope));
        for vertex in 0..256 {
            let fixed = fix_grasp(&polytope, &grasp_box.vertex(vertex));
            prop_assert!(
                is_feasible(&fixed),
                "faces {:?} vertex {}: no focus point",
                faces,
                vertex
            );
        }
        let bounds: [[Q; 4]; 4] = std::array::from_fn(|i| {
            [
                grasp_box.lower[2 * i].clone(),
                grasp_box.upper[2 * i].clone(),
                grasp_box.lower[2 * i + 1].clone(),
                grasp_box.upper[2 * i + 1].clone(),
            ]
        });
        // The pyramids P_s was built with: centred at mu_used, or tilted sub-pyramids.
        let object_path = path.to_string_lossy().into_owned();
        let input = RegionInput {
            object: &object,
            object_path: &object_path,
            object_format: MeshFormat::Off,
            object_bytes: bytes,
            mu: &mu,
            number: 1,
            faces,
            signs,
            pyramids: std::array::from_fn(|i| &pyramids[i]),
            bounds,
            quality: None,
        };
        region_proof(&input).map_err(|e| fail(format!("faces {faces:?}: {e}")))?;
        return Ok(true);
    }
    Ok(false)
}

/// Plans the first region of the hull of `points` and checks it (see
/// [`check_first_region`]); returns whether a region was checked.
fn check_hull(points: &[[i64; 3]]) -> Result<bool, TestCaseError> {
    let Some((vertices, polygons)) = hull(points) else {
        return Ok(false);
    };
    if object_from_polygons(vertices.clone(), polygons.clone()).is_err() {
        return Ok(false);
    }
    let path = std::env::temp_dir().join(format!(
        "certify-grasp-hull-{}-{}.off",
        std::process::id(),
        points
            .iter()
            .flatten()
            .map(|c| (c + 3).to_string())
            .collect::<String>()
    ));
    let text = off_text(&vertices, &polygons);
    std::fs::write(&path, &text).map_err(|e| TestCaseError::fail(e.to_string()))?;
    let result = check_first_region(&path, text.as_bytes());
    let _ = std::fs::remove_file(&path);
    result
}

/// Random hulls from a fixed seed (and the committed regressions), so that the number of
/// regions actually checked is known to be positive: degenerate hulls, hulls without a P3
/// quadruple and empty boxes check nothing, and a run of only those would prove nothing.
#[test]
fn every_box_vertex_of_random_hulls_is_certified() {
    use proptest::test_runner::{
        Config, FileFailurePersistence, RngAlgorithm, TestRng, TestRunner,
    };
    let config = Config {
        cases: 12,
        source_file: Some(file!()),
        failure_persistence: Some(Box::new(FileFailurePersistence::SourceParallel(
            "proptest-regressions",
        ))),
        ..Config::default()
    };
    let rng = TestRng::deterministic_rng(RngAlgorithm::ChaCha);
    let mut runner = TestRunner::new_with_rng(config, rng);
    let checked = std::cell::Cell::new(0);
    let points = proptest::collection::vec(proptest::array::uniform3(-3i64..=3), 5..8);
    runner
        .run(&points, |points| {
            if check_hull(&points)? {
                checked.set(checked.get() + 1);
            }
            Ok(())
        })
        .unwrap();
    assert!(
        checked.get() >= 2,
        "only {} of the hulls gave a region to check",
        checked.get()
    );
}

#[test]
fn hull_of_a_cube_with_extra_points_has_six_square_faces() {
    let mut points = Vec::new();
    for x in [0, 2] {
        for y in [0, 2] {
            for z in [0, 2] {
                points.push([x, y, z]);
            }
        }
    }
    // Face centres, edge midpoints and the centre are not hull vertices.
    points.extend([[1, 1, 0], [1, 0, 0], [1, 1, 1], [2, 1, 1]]);
    let (vertices, polygons) = hull(&points).unwrap();
    assert_eq!(vertices.len(), 8);
    assert_eq!(polygons.len(), 6);
    assert!(polygons.iter().all(|f| f.len() == 4));
    let object = object_from_polygons(vertices, polygons).unwrap();
    assert_eq!(object.faces.len(), 6);
    assert!(object.is_convex);
    // Centre of mass of the cube [0,2]^3, by hand.
    assert_eq!(object.centre_of_mass, Vec3::from_ints(1, 1, 1));
}

/// P3 of four faces by the pipeline's own exact test (the pyramids at mu, m^4 choices).
fn p3_alone(object: &certify_grasp::grasp::Object, q: [usize; 4], mu: &Q, m: usize) -> bool {
    certify_grasp::plan::pipeline::p3_at(object, &q, mu, m)
        .map(|(p3, _)| p3.holds())
        .unwrap_or(false)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]
    /// The candidate filter (triple signs as bitsets, i128 and BigInt determinants) returns
    /// exactly the quadruples that pass P3 alone, on random convex hulls with random mu and
    /// m; and with one direction per face (the normals, `--shrink-cone`) exactly those whose
    /// normals positively span R^3.
    #[test]
    fn the_candidate_filter_is_exactly_p3(
        points in proptest::collection::vec(proptest::array::uniform3(-4i64..=4), 6..11),
        mu_num in 1i64..=6,
        m in 3usize..=6,
    ) {
        use certify_grasp::plan::candidates::{all_candidates, Arithmetic, Directions, FilterKind};
        let Some((vertices, polygons)) = hull(&points) else { return Ok(()); };
        let Ok(object) = object_from_polygons(vertices, polygons) else { return Ok(()); };
        let mu = Q::new(mu_num, 8).unwrap();
        let directions = Directions::new(&object, &mu, m, FilterKind::Pyramids).unwrap();
        let expected: Vec<[usize; 4]> = quadruples(object.faces.len())
            .filter(|&q| p3_alone(&object, q, &mu, m))
            .collect();
        prop_assert_eq!(&all_candidates(&directions), &expected);
        prop_assert_eq!(&all_candidates(&directions.clone().computed_in(Arithmetic::Wide)), &expected);
        prop_assert_eq!(&all_candidates(&directions.big_only()), &expected);
        let normals = Directions::new(&object, &mu, m, FilterKind::Normals).unwrap();
        let spanning: Vec<[usize; 4]> = quadruples(object.faces.len())
            .filter(|&q| {
                let n: [&Vec3; 4] = std::array::from_fn(|i| &object.faces[q[i]].normal);
                certify_grasp::grasp::p3::positively_span(n).is_ok()
            })
            .collect();
        prop_assert_eq!(all_candidates(&normals), spanning);
    }
}

/// On the corpus objects the filter returns exactly the P3 quadruples of the pipeline's own
/// test; the regular tetrahedron passes at mu = 1/4 and not at 1/2 (SPEC section 4), and
/// the perturbed icosahedron (normals spread like a dodecahedron's vertices) has P3
/// quadruples at both mu, so the comparison is not between two empty lists.
#[test]
fn the_candidate_filter_is_exactly_p3_on_the_corpus() {
    use certify_grasp::plan::candidates::{all_candidates, Directions, FilterKind};
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus/objects");
    for (name, mu, expected_count) in [
        ("perturbed-icosahedron.off", Q::new(1, 8).unwrap(), None),
        ("perturbed-icosahedron.off", Q::new(1, 4).unwrap(), None),
        ("irregular.off", Q::new(1, 4).unwrap(), None),
        ("tetrahedron.off", Q::new(1, 4).unwrap(), Some(1)),
        ("tetrahedron.off", Q::new(1, 2).unwrap(), Some(0)),
        ("octahedron.off", Q::new(1, 4).unwrap(), None),
        ("chamfered-cube.off", Q::new(1, 4).unwrap(), None),
    ] {
        let object = load_object(&dir.join(name)).unwrap();
        let directions = Directions::new(&object, &mu, 4, FilterKind::Pyramids).unwrap();
        let expected: Vec<[usize; 4]> = quadruples(object.faces.len())
            .filter(|&q| p3_alone(&object, q, &mu, 4))
            .collect();
        assert_eq!(all_candidates(&directions), expected, "{name} at {mu}");
        match expected_count {
            Some(count) => assert_eq!(expected.len(), count, "{name} at {mu}"),
            None if name.starts_with("perturbed") => assert!(!expected.is_empty(), "{name}"),
            None => {}
        }
    }
}
