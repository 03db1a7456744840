//! The proved lower bound on epsilon over a region (`quality::region`) is below the exact
//! epsilon of every grasp sampled in the region, and positive on small regions about the
//! tetrahedron's face centres, and at least the simple bound (epsilon minus the reach).

use certify_grasp::grasp::coulomb::ConeContact;
use certify_grasp::grasp::faces::load_object;
use certify_grasp::grasp::friction::inscribed_pyramid;
use certify_grasp::linalg::Vec3;
use certify_grasp::num::Q;
use certify_grasp::quality::region::{region_quality, with_forces};
use certify_grasp::quality::unit_edges::unit_edges;
use certify_grasp::quality::{epsilon, ForceContact, Metric, TorqueFrame};
use proptest::prelude::*;
use std::path::Path;

fn q(n: i64, d: i64) -> Q {
    Q::from_int(n) / Q::from_int(d)
}

/// Squares of side `2 h` (in face parameters) about each face's centroid, as corners.
fn squares(object: &certify_grasp::grasp::Object, h: &Q) -> (Vec<Vec3>, Vec<Vec<Vec3>>) {
    let mut centres = Vec::new();
    let mut rects = Vec::new();
    for face in &object.faces[..4] {
        let n = Q::from_int(face.corners.len() as i64);
        let c = face
            .corners
            .iter()
            .fold(Vec3::zero(), |acc, p| acc.add(p))
            .scale(&(Q::one() / n));
        let (u, v) = (face.u.scale(h), face.v.scale(h));
        let corners = vec![
            c.sub(&u).sub(&v),
            c.add(&u).sub(&v),
            c.add(&u).add(&v),
            c.sub(&u).add(&v),
        ];
        centres.push(c);
        rects.push(corners);
    }
    (centres, rects)
}

proptest! {
    // L1 only: an L-infinity epsilon of four contacts takes seconds (255 Minkowski points
    // at m = 3), and the bound differs only in summing the reaches instead of their
    // largest.
    #![proptest_config(ProptestConfig::with_cases(4))]
    #[test]
    fn the_bound_is_below_every_sampled_grasp_and_positive_on_small_regions(
        samples in prop::collection::vec(prop::array::uniform8(0i64..=16), 3),
        size in 0usize..3,
        corner_bits in 0u32..256,
    ) {
        let object = load_object(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/corpus/objects/tetrahedron.off"))).unwrap();
        let (mu, m) = (q(1, 2), 3);
        // Sides of about 0.014, 0.056 or 0.14 (u is a face's longest edge, 2.8 long); the
        // bound must be positive on the smallest.
        let h = q(1, [400, 100, 40][size]);
        let (centres, rects) = squares(&object, &h);
        let faces = [0, 1, 2, 3];
        let metric = Metric::L1;
        let rq = region_quality(&object, &faces, &centres, &rects, &mu, m, metric).unwrap();
        prop_assert!(size > 0 || rq.lower_bound.is_positive(), "reach {} eps^2 {}", rq.reach, rq.representative.epsilon_squared);
        prop_assert!(&rq.lower_bound * &rq.lower_bound <= rq.representative.epsilon_squared);
        // The facet bound is at least the simpler epsilon minus the reach (up to the roots'
        // precision, 1/10^6 relative).
        let simple = &rq.lower_bound + &rq.reach;
        prop_assert!(&simple * &simple * (Q::one() + q(1, 100_000)) >= rq.representative.epsilon_squared);
        let frame = TorqueFrame::reaching(object.centre_of_mass.clone(), &object.vertices).unwrap();
        // The sampled grasps and one corner grasp (where the worst case tends to be).
        let corner: [i64; 8] = std::array::from_fn(|k| if (corner_bits >> k) & 1 == 1 { 16 } else { 0 });
        for s in samples.iter().chain([&corner]) {
            let contacts: Vec<ForceContact> = (0..4)
                .map(|i| {
                    let face = &object.faces[i];
                    let (a, b) = (q(s[2 * i], 16), q(s[2 * i + 1], 16));
                    let r = &rects[i];
                    let point = r[0].add(&r[1].sub(&r[0]).scale(&a)).add(&r[3].sub(&r[0]).scale(&b));
                    let cone = ConeContact { point: point.clone(), normal: face.normal.clone(), mu: mu.clone() };
                    let pyramid = inscribed_pyramid(face, &mu, m).unwrap();
                    ForceContact { point, forces: unit_edges(&pyramid.edges, &cone).unwrap() }
                })
                .collect();
            let e2 = epsilon(&contacts, &frame, metric).unwrap().epsilon_squared;
            prop_assert!(&rq.lower_bound * &rq.lower_bound <= e2, "bound {} above a sampled epsilon^2 {}", rq.lower_bound, e2);
        }
    }
}

/// Under L-infinity (m = 3, 255 Minkowski points) the bound sums each wrench's least over
/// the corners: below the exact epsilon at a corner grasp and at an inner one. About 50 s
/// (four L-infinity hulls), so not in CI: `cargo test --release --test quality -- --ignored`.
#[test]
#[ignore = "about 50 s of L-infinity hulls; run with --ignored"]
fn the_linf_bound_is_below_a_corner_and_an_inner_grasp() {
    let object = load_object(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/corpus/objects/tetrahedron.off"
    )))
    .unwrap();
    let (mu, m) = (q(1, 2), 3);
    let (centres, rects) = squares(&object, &q(1, 100));
    let faces = [0, 1, 2, 3];
    let rq = region_quality(&object, &faces, &centres, &rects, &mu, m, Metric::LInfinity).unwrap();
    assert!(rq.lower_bound.is_positive(), "reach {}", rq.reach);
    let frame = TorqueFrame::reaching(object.centre_of_mass.clone(), &object.vertices).unwrap();
    for (corner, inner) in [(0usize, q(1, 3)), (2, q(3, 4))] {
        let points: Vec<Vec3> = (0..4)
            .map(|i| {
                let r = &rects[i];
                if i % 2 == 0 {
                    r[(corner + i) % 4].clone()
                } else {
                    r[0].add(&r[1].sub(&r[0]).scale(&inner))
                        .add(&r[3].sub(&r[0]).scale(&inner))
                }
            })
            .collect();
        let e2 = epsilon(&with_forces(&points, &rq.forces), &frame, Metric::LInfinity)
            .unwrap()
            .epsilon_squared;
        assert!(
            &rq.lower_bound * &rq.lower_bound <= e2,
            "bound {} above epsilon^2 {e2}",
            rq.lower_bound
        );
    }
}
