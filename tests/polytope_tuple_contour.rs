//! Tuple elimination (candidates from positive circuits, facets decided by face LPs in the
//! lifted space) against contour tracking (candidates from the visited vertices, facets
//! decided by the affine span of projected vertices, no LP): two independent algorithms
//! that must give the same canonical facets on the tetrahedron's concurrent-grasp
//! polytopes P_++++ for m = 3..5 (11-D onto 8-D), built as in the projection benchmark.

#[path = "../benches/common/tetra.rs"]
mod tetra;

use certify_grasp::polytope::projection::{project, Method};

#[test]
fn tuple_equals_contour_on_tetrahedron_m3_to_m5() {
    // Facet counts found by Fourier-Motzkin for m = 3 and 4 (the projection benchmark and
    // `project --method fm`, minutes each) and by contour tracking for m = 5.
    for (m, facets) in [(3, 81), (4, 164), (5, 267)] {
        let p = tetra::grasp_polytope(m);
        let tuple = project(&p, &[8, 9, 10], Method::Tuple).unwrap();
        let contour = project(&p, &[8, 9, 10], Method::Contour).unwrap();
        assert_eq!(tuple.polytope, contour.polytope, "m = {m}");
        assert!(tuple.polytope.equalities.is_empty());
        assert_eq!(tuple.polytope.inequalities.len(), facets, "m = {m}");
        assert!(
            tuple.stats.candidates > facets,
            "m = {m}: degenerate candidates expected"
        );
    }
}
