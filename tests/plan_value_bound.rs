//! The best-first search's quadruple bound (`plan::value_bound`) is an upper bound of every
//! region's value: every region the exact pipeline finds, on objects with and without
//! symmetry, centred and tilted pyramids, several weights, is checked against it. Also the
//! bound is close on face-limited regions (the icosahedron's, whose boxes fill their faces):
//! a bound that dropped the centring term would be far above there.

use certify_grasp::grasp::faces::load_object;
use certify_grasp::grasp::Object;
use certify_grasp::num::Q;
use certify_grasp::plan::candidates::{all_candidates, Directions, FilterKind};
use certify_grasp::plan::pipeline::{plan_quadruple, PlanOptions};
use certify_grasp::plan::pyramids::PyramidMode;
use certify_grasp::plan::quadruples;
use certify_grasp::plan::record::PatternOutcome;
use certify_grasp::plan::value_bound::ValueBounds;
use certify_grasp::polytope::projection::Method;
use certify_grasp::regions::box_lp::{VertexRows, Weights};
use certify_grasp::regions::solve::Hint;
use std::path::Path;

fn object(path: &str) -> Object {
    load_object(&Path::new(env!("CARGO_MANIFEST_DIR")).join(path)).unwrap()
}

fn options(mu: Q, weights: Weights, pyramids: PyramidMode) -> PlanOptions {
    PlanOptions {
        mu,
        cone: 4,
        weights,
        method: Method::Tuple,
        pyramids,
        rows: VertexRows::Worst,
        hint: Hint::Float,
    }
}

fn q(s: &str) -> Q {
    s.parse().unwrap()
}

/// Plans `list` and checks every region's value against its quadruple's bound; returns
/// (regions, the largest bound - value gap, the smallest gap).
fn check(object: &Object, options: &PlanOptions, list: &[[usize; 4]]) -> (usize, Q, Q) {
    let bounds = ValueBounds::new(object, &options.weights.wu, &options.weights.wv);
    let (mut regions, mut widest, mut closest) = (0, Q::zero(), None::<Q>);
    for faces in list {
        let bound = bounds.value(bounds.quadruple_bound(faces));
        let cap = (0..4)
            .map(|i| bounds.value(bounds.face_cap(faces[i])))
            .min()
            .unwrap();
        assert!(
            bound <= cap,
            "{faces:?}: quadruple bound above the face caps"
        );
        let output = plan_quadruple(object, 0, *faces, options).unwrap();
        for pattern in &output.record.patterns {
            if let PatternOutcome::Region(region) = &pattern.outcome {
                regions += 1;
                assert!(
                    region.optimum <= bound,
                    "{faces:?} {:?}: value {} above the bound {}",
                    pattern.signs,
                    region.optimum,
                    bound
                );
                let gap = &bound - &region.optimum;
                if gap > widest {
                    widest = gap.clone();
                }
                if closest.as_ref().is_none_or(|c| &gap < c) {
                    closest = Some(gap);
                }
            }
        }
    }
    (regions, widest, closest.unwrap_or_else(Q::zero))
}

fn candidates(object: &Object, mu: &Q) -> Vec<[usize; 4]> {
    all_candidates(&Directions::new(object, mu, 4, FilterKind::Pyramids).unwrap())
}

#[test]
fn every_region_is_within_its_bound() {
    let weights = [
        Weights::default(),
        Weights {
            wu: q("1"),
            wv: q("3"),
        },
        Weights {
            wu: q("2/3"),
            wv: q("0"),
        },
    ];
    for (path, mu) in [
        ("corpus/objects/tetrahedron.off", "1/4"),
        ("corpus/objects/irregular.off", "1/4"),
        ("corpus/objects/octahedron.off", "1/4"),
        ("corpus/objects/perturbed-icosahedron.off", "1/4"),
        ("corpus/objects/chamfered-cube.off", "1/4"),
    ] {
        let object = object(path);
        let mu = q(mu);
        // At most about 30 quadruples per object (every k-th candidate) keep the test short.
        let all = candidates(&object, &mu);
        let list: Vec<[usize; 4]> = all.iter().step_by(all.len() / 30 + 1).copied().collect();
        for w in &weights {
            let (regions, _, _) = check(
                &object,
                &options(mu.clone(), w.clone(), PyramidMode::Full),
                &list,
            );
            assert!(regions > 0, "{path}: no region to check");
        }
    }
}

#[test]
fn tilted_regions_are_within_their_bound() {
    // The cube's grasps need tilted pyramids; the bound depends on the faces only.
    let object = object("corpus/objects/cube.off");
    let list: Vec<[usize; 4]> = quadruples(object.faces.len()).collect();
    let (regions, _, _) = check(
        &object,
        &options(q("1/2"), Weights::default(), PyramidMode::Best),
        &list,
    );
    assert!(regions > 0);
}

#[test]
fn the_bound_is_close_on_face_limited_regions() {
    // The 80-face icosphere's regions fill the largest squares of their faces, so their
    // values are close to w_u umax - w_v (the centring distance's lower bound), while the face
    // caps alone are far above most values (the centring term matters). The grid step is 1/64
    // of the largest cap. With the centring distance measured along the faces' own directions
    // the bound only knows v >= |x_c - c|_inf / sqrt(3) (the module's proof, step 4), so it
    // is looser than when v was measured along the object's axes: bound - value was within
    // 4% of the largest face cap then, and is up to 25% now (measured); the test holds it
    // to a third.
    let object = object("corpus/scale/icosphere-80.off");
    let mu = q("1/4");
    let all = candidates(&object, &mu);
    let list: Vec<[usize; 4]> = all.iter().step_by(all.len() / 24 + 1).copied().collect();
    let options = options(mu, Weights::default(), PyramidMode::Full);
    let (regions, widest, closest) = check(&object, &options, &list);
    assert!(regions > 0);
    let bounds = ValueBounds::new(&object, &options.weights.wu, &options.weights.wv);
    let largest = (0..object.faces.len())
        .map(|f| bounds.value(bounds.face_cap(f)))
        .max()
        .unwrap();
    assert!(
        widest <= &largest / &Q::from_int(3),
        "bound - value up to {widest}, largest face cap {largest}"
    );
    assert!(!closest.is_negative());
    let below = list
        .iter()
        .filter(|faces| {
            let cap = (0..4).map(|i| bounds.face_cap(faces[i])).min().unwrap();
            bounds.quadruple_bound(faces) < cap - cap / 10
        })
        .count();
    assert!(
        below * 2 > list.len(),
        "{below} of {} well below their caps",
        list.len()
    );
}
