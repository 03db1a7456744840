//! Planning with the float proposals of the facet tests gives the same records as planning
//! without them, on quadruples of a shipped 6-decimal mesh (a 32-sided cylinder) that the
//! default `--pyramids best` plans with tilted pyramids and that have regions.

use certify_grasp::grasp::faces::load_object;
use certify_grasp::num::Q;
use certify_grasp::plan::pipeline::{plan_quadruple, PlanOptions};
use certify_grasp::plan::pyramids::PyramidMode;
use certify_grasp::plan::quadruples::quadruple_index;
use certify_grasp::plan::record::PatternOutcome;
use certify_grasp::polytope::projection::lifted_facets::set_float_hints;
use certify_grasp::polytope::projection::Method;
use certify_grasp::regions::box_lp::{VertexRows, Weights};
use certify_grasp::regions::solve::Hint;
use std::path::Path;

#[test]
fn cylinder_quadruples_plan_the_same_without_float_hints() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus/real/pybullet-cylinder.obj");
    let object = load_object(&path).unwrap();
    let options = PlanOptions {
        mu: Q::new(1, 2).unwrap(),
        cone: 4,
        weights: Weights::default(),
        method: Method::Tuple,
        pyramids: PyramidMode::Best,
        rows: VertexRows::All,
        hint: Hint::Float,
    };
    let mut regions = 0;
    for faces in [[0, 14, 18, 33], [2, 16, 30, 32]] {
        let index = quadruple_index(&faces, object.faces.len()).unwrap() as u64;
        set_float_hints(false);
        let exact = plan_quadruple(&object, index, faces, &options)
            .unwrap()
            .record;
        set_float_hints(true);
        let hinted = plan_quadruple(&object, index, faces, &options)
            .unwrap()
            .record;
        assert_eq!(exact, hinted, "quadruple {faces:?}");
        regions += hinted
            .patterns
            .iter()
            .filter(|p| matches!(p.outcome, PatternOutcome::Region(_)))
            .count();
    }
    assert!(
        regions > 0,
        "the quadruples have regions (the comparison is not vacuous)"
    );
}
