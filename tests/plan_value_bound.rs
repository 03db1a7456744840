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

/// `path`'s mesh with every vertex x made `scale * x + shift` (exact), as an object.
fn transformed(path: &str, scale: [&str; 3], shift: [&str; 3]) -> Object {
    let raw =
        certify_grasp::grasp::mesh::read_mesh(&Path::new(env!("CARGO_MANIFEST_DIR")).join(path))
            .unwrap();
    let vertices = raw
        .vertices
        .iter()
        .map(|v| {
            let c: [Q; 3] = std::array::from_fn(|k| &v.0[k] * &q(scale[k]) + q(shift[k]));
            certify_grasp::linalg::Vec3::new(c[0].clone(), c[1].clone(), c[2].clone())
        })
        .collect();
    certify_grasp::grasp::faces::object_from_polygons(vertices, raw.polygons).unwrap()
}

/// The bound's arithmetic (axis lengths, face erosion, the unit 1/D, rounding, the top grid
/// cell, the centring boxes) on objects away from the unit cube: scaled by 1/2, 2 and 4,
/// moved into negative coordinates, stretched unevenly (a 1 x 1 x 7/10 box, whose grasps
/// need tilted pyramids), and with a face of many edges (the 16-gon prism's caps).
#[test]
fn every_region_is_within_its_bound_on_scaled_moved_and_stretched_objects() {
    let weights = [
        Weights::default(),
        Weights {
            wu: q("1"),
            wv: q("3"),
        },
    ];
    let mut cases: Vec<(&str, Object, &str, PyramidMode)> = vec![
        (
            "irregular / 2",
            transformed("corpus/objects/irregular.off", ["1/2"; 3], ["0"; 3]),
            "1/4",
            PyramidMode::Full,
        ),
        (
            "tetrahedron * 2 - (7, 5, 3)",
            transformed(
                "corpus/objects/tetrahedron.off",
                ["2"; 3],
                ["-7", "-5", "-3"],
            ),
            "1/4",
            PyramidMode::Full,
        ),
        (
            "octahedron * 4 - (100, 100, 100)",
            transformed("corpus/objects/octahedron.off", ["4"; 3], ["-100"; 3]),
            "1/4",
            PyramidMode::Full,
        ),
        (
            "cube stretched to 1 x 1 x 7/10, moved to negative z",
            transformed(
                "corpus/objects/cube.off",
                ["1", "1", "7/10"],
                ["0", "0", "-5"],
            ),
            "1/2",
            PyramidMode::Best,
        ),
    ];
    let prism = sixteen_gon_prism();
    let caps: Vec<usize> = (0..prism.faces.len())
        .filter(|&f| prism.faces[f].edges.len() == 16)
        .collect();
    assert_eq!(caps.len(), 2);
    let with_caps: Vec<[usize; 4]> = quadruples(prism.faces.len())
        .filter(|q| caps.iter().all(|c| q.contains(c)))
        .collect();
    cases.push(("16-gon prism", prism, "1/2", PyramidMode::Best));
    for (name, object, mu, pyramids) in cases {
        let mu = q(mu);
        let all: Vec<[usize; 4]> = if name == "16-gon prism" {
            with_caps.clone()
        } else if pyramids == PyramidMode::Full {
            candidates(&object, &mu)
        } else {
            quadruples(object.faces.len()).collect()
        };
        // About 12 quadruples (6 with best pyramids, whose tilts take longer) per object.
        let (count, ws) = if pyramids == PyramidMode::Full {
            (12, &weights[..])
        } else {
            (6, &weights[..1])
        };
        let list: Vec<[usize; 4]> = all.iter().step_by(all.len() / count + 1).copied().collect();
        for w in ws {
            let (regions, _, _) = check(&object, &options(mu.clone(), w.clone(), pyramids), &list);
            assert!(regions > 0, "{name}: no region to check");
        }
    }
}

/// A prism of height 2 over 16 rational points of the unit circle ((1 - t^2, 2t) / (1 + t^2)
/// for t from -5 to 5, and (-1, 0)): caps of 16 edges, more than the bound's per-edge path
/// takes (its caps get their own bounding boxes).
fn sixteen_gon_prism() -> Object {
    let ts = [
        "-5", "-5/2", "-5/3", "-1", "-3/5", "-2/5", "-1/5", "0", "1/5", "2/5", "3/5", "1", "5/3",
        "5/2", "5",
    ];
    let mut ring: Vec<(Q, Q)> = ts
        .iter()
        .map(|t| {
            let t = q(t);
            let d = Q::one() + &t * &t;
            ((Q::one() - &t * &t) / d.clone(), (q("2") * t) / d)
        })
        .collect();
    ring.push((q("-1"), Q::zero()));
    let n = ring.len();
    let vertices: Vec<certify_grasp::linalg::Vec3> = [Q::zero(), q("2")]
        .iter()
        .flat_map(|z| {
            ring.iter().map(move |(x, y)| {
                certify_grasp::linalg::Vec3::new(x.clone(), y.clone(), z.clone())
            })
        })
        .collect();
    let mut polygons: Vec<Vec<usize>> = vec![(0..n).rev().collect(), (n..2 * n).collect()];
    for i in 0..n {
        let j = (i + 1) % n;
        polygons.push(vec![i, j, n + j, n + i]);
    }
    certify_grasp::grasp::faces::object_from_polygons(vertices, polygons).unwrap()
}
