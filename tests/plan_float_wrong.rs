//! The float planner (`plan --float`) is demonstrably wrong on the regular tetrahedron at
//! mu = 1/4, m = 4: its `++++` box has vertices at which no focus point exists, so no
//! concurrent equilibrium grasp is certified there. The exact planner's box has none.
//!
//! Focus-point existence is decided here by brute force, independently of the planner's LP:
//! the set {x0 : s_i (x0 - x_i) . n_ij >= 0} is built directly from the contact points and the
//! pyramids' facet normals; its row normals span R^3, so it is non-empty iff one of its
//! vertices (the intersection of three independent rows, by Cramer's rule) satisfies every row.

use certify_grasp::float::compare::vertices_without_focus;
use certify_grasp::float::pipeline::plan_quadruple_float;
use certify_grasp::float::plan::DEFAULT_TOLERANCE;
use certify_grasp::grasp::faces::load_object;
use certify_grasp::grasp::friction::{inscribed_pyramid, Pyramid};
use certify_grasp::grasp::Object;
use certify_grasp::linalg::Vec3;
use certify_grasp::num::Q;
use certify_grasp::plan::pipeline::{plan_quadruple, PlanOptions};
use certify_grasp::plan::pyramids::PyramidMode;
use certify_grasp::plan::{PatternOutcome, QuadrupleRecord, RegionRecord};
use certify_grasp::polytope::projection::Method;
use certify_grasp::regions::solve::Hint;
use certify_grasp::regions::{GraspBox, VertexRows, Weights};
use std::path::Path;

const FACES: [usize; 4] = [0, 1, 2, 3];
const SIGNS: [i8; 4] = [1, 1, 1, 1];

fn tetrahedron() -> Object {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus/objects/tetrahedron.off");
    load_object(&path).unwrap()
}

fn options() -> PlanOptions {
    PlanOptions {
        mu: Q::new(1, 4).unwrap(),
        cone: 4,
        weights: Weights::default(),
        method: Method::Contour,
        pyramids: PyramidMode::Full,
        rows: VertexRows::All,
        hint: Hint::Float,
    }
}

fn all_positive_region(record: &QuadrupleRecord) -> RegionRecord {
    let pattern = record
        .patterns
        .iter()
        .find(|p| p.signs == SIGNS)
        .expect("pattern ++++ planned");
    match &pattern.outcome {
        PatternOutcome::Region(region) => (**region).clone(),
        other => panic!("no ++++ region: {other:?}"),
    }
}

/// Rows `c . x0 >= r` of the focus-point set for the grasp `g` (a1, b1, ..., a4, b4).
fn focus_rows(object: &Object, pyramids: &[Pyramid], g: &[Q; 8]) -> Vec<(Vec3, Q)> {
    let mut rows = Vec::new();
    for (i, &face) in FACES.iter().enumerate() {
        let x = object.faces[face].point(&g[2 * i], &g[2 * i + 1]);
        let s = Q::from_int(i64::from(SIGNS[i]));
        for n in &pyramids[i].facet_normals {
            let c = n.scale(&s);
            let r = c.dot(&x);
            rows.push((c, r));
        }
    }
    rows
}

/// Whether some x0 satisfies every row, by enumerating the vertices of the set.
fn has_focus_point(rows: &[(Vec3, Q)]) -> bool {
    let n = rows.len();
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                let (a, b, c) = (&rows[i].0, &rows[j].0, &rows[k].0);
                let Some(inv) = Vec3::triple(a, b, c).recip() else {
                    continue;
                };
                let x = b
                    .cross(c)
                    .scale(&rows[i].1)
                    .add(&c.cross(a).scale(&rows[j].1))
                    .add(&a.cross(b).scale(&rows[k].1))
                    .scale(&inv);
                if rows.iter().all(|(c, r)| c.dot(&x) >= *r) {
                    return true;
                }
            }
        }
    }
    false
}

fn vertices_without_focus_brute(object: &Object, grasp_box: &GraspBox) -> Vec<usize> {
    let mu = Q::new(1, 4).unwrap();
    let pyramids: Vec<Pyramid> = FACES
        .iter()
        .map(|&f| inscribed_pyramid(&object.faces[f], &mu, 4).unwrap())
        .collect();
    (0..256)
        .filter(|&k| !has_focus_point(&focus_rows(object, &pyramids, &grasp_box.vertex(k))))
        .collect()
}

#[test]
fn float_planner_box_of_the_tetrahedron_has_vertices_without_equilibrium() {
    let object = tetrahedron();
    let options = options();
    let float = plan_quadruple_float(&object, 0, FACES, &options, DEFAULT_TOLERANCE)
        .unwrap()
        .record;
    let region = all_positive_region(&float);
    let float_box = region.grasp_box().expect("an 8-D box");
    let bad = vertices_without_focus_brute(&object, &float_box);
    assert!(
        !bad.is_empty(),
        "every vertex of the float box has a focus point"
    );
    // The comparison module (LP in the focus point) finds exactly the same vertices.
    let pyramids: Vec<Pyramid> = FACES
        .iter()
        .map(|&f| inscribed_pyramid(&object.faces[f], &options.mu, 4).unwrap())
        .collect();
    let by_lp = vertices_without_focus(&object, &FACES, &SIGNS, &pyramids, &region).unwrap();
    assert_eq!(bad, by_lp);
}

#[test]
fn exact_planner_box_of_the_tetrahedron_has_a_focus_point_at_every_vertex() {
    let object = tetrahedron();
    let exact = plan_quadruple(&object, 0, FACES, &options())
        .unwrap()
        .record;
    let exact_box = all_positive_region(&exact).grasp_box().expect("an 8-D box");
    assert_eq!(
        vertices_without_focus_brute(&object, &exact_box),
        Vec::<usize>::new()
    );
}
