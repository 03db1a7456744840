//! The planner decides that Q_s is lower-dimensional before projecting, from the equality
//! set of P_s (`projection_is_full_dimensional`). Contour tracking decides the same thing
//! independently, after its walk, from the affine span of the visited projected vertices
//! (`ContourError::LowerDimensional`). The two must agree on every sign pattern of the
//! corpus tetrahedron and octahedron, and both outcomes must occur.

use certify_grasp::grasp::faces::load_object;
use certify_grasp::num::Q;
use certify_grasp::plan::pipeline::{is_feasible, pattern_polytope, pyramids};
use certify_grasp::polytope::projection::contour::ContourError;
use certify_grasp::polytope::projection::lifted_facets::projection_is_full_dimensional;
use certify_grasp::polytope::projection::{project, Method, ProjectionError};
use certify_grasp::regions::focus_bound::bound_focus_point;
use std::path::Path;

const FOCUS: [usize; 3] = [8, 9, 10];

/// Contour tracking's own answer: `true` for a full-dimensional projection.
fn contour_says_full(polytope: &certify_grasp::polytope::HPolytope) -> bool {
    let outcome = match project(polytope, &FOCUS, Method::Contour) {
        Err(ProjectionError::Contour(ContourError::Unbounded)) => {
            let bounded =
                bound_focus_point(polytope, 8).expect("the grasp coordinates are bounded");
            project(&bounded, &FOCUS, Method::Contour)
        }
        other => other,
    };
    match outcome {
        Ok(_) => true,
        Err(ProjectionError::Contour(ContourError::LowerDimensional { .. })) => false,
        Err(e) => panic!("contour tracking failed: {e}"),
    }
}

fn agree_on(object: &str, faces: [usize; 4], mu: Q) -> (usize, usize) {
    let object = load_object(Path::new(object)).unwrap();
    let pyramids = pyramids(&object, &faces, &mu, 4).unwrap();
    let (mut full, mut flat) = (0, 0);
    for code in 0..16 {
        let signs: [i8; 4] = std::array::from_fn(|i| if code >> i & 1 == 0 { 1 } else { -1 });
        let polytope = pattern_polytope(&object, &faces, &signs, &pyramids).unwrap();
        if !is_feasible(&polytope) {
            assert_eq!(
                projection_is_full_dimensional(&polytope, &FOCUS).unwrap(),
                None
            );
            continue;
        }
        let ours = projection_is_full_dimensional(&polytope, &FOCUS).unwrap();
        let contour = contour_says_full(&polytope);
        assert_eq!(ours, Some(contour), "signs {signs:?}");
        if contour {
            full += 1;
        } else {
            flat += 1;
        }
    }
    (full, flat)
}

#[test]
fn equality_set_and_contour_tracking_agree_on_lower_dimensional_projections() {
    let quarter = Q::new(1, 4).unwrap();
    let (full, flat) = agree_on("corpus/objects/tetrahedron.off", [0, 1, 2, 3], quarter);
    // The paper's five patterns are full-dimensional; the two- and three-external-cone
    // patterns give a flat Q_s.
    assert!(
        full >= 5 && flat >= 6,
        "tetrahedron: {full} full, {flat} flat"
    );
    let quarter = Q::new(1, 4).unwrap();
    let (full, flat) = agree_on("corpus/objects/octahedron.off", [4, 5, 6, 7], quarter);
    assert!(full >= 5, "octahedron: {full} full, {flat} flat");
}
