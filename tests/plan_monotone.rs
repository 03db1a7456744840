//! More friction never certifies less (issue: the best certified pyramids per quadruple).
//!
//! A metamorphic law of the default pyramids (`--pyramids best`): for mu1 < mu2, every
//! quadruple and sign pattern with a region of centred pyramids at mu1 has one at mu2 of at
//! least the same value, exactly. The centred pyramids are nested in their scale and the
//! scale is the largest grid point below mu that passes P3, so this holds by construction;
//! the test checks it on random hulls (small integer points, fixed seed) and on the
//! tetrahedron with mu on both sides of its P3 threshold. Tilted sub-pyramids are chosen
//! afresh at each mu (their axes follow the cones), so for a region of tilted pyramids at
//! mu1 the law is measured, not proved: the test counts the patterns whose tilted region
//! is lower or gone at mu2 (none on the box; on the random hulls, a few near-degenerate
//! quadruples), and asserts that the object's best region never is.

mod hull_support;

use certify_grasp::grasp::faces::load_object;
use certify_grasp::grasp::Object;
use certify_grasp::num::Q;
use certify_grasp::plan::pipeline::{plan_quadruple, PlanOptions};
use certify_grasp::plan::pyramids::PyramidMode;
use certify_grasp::plan::quadruples;
use certify_grasp::plan::record::{P3Record, PatternOutcome, QuadrupleRecord};
use certify_grasp::polytope::projection::Method;
use certify_grasp::regions::box_lp::{VertexRows, Weights};
use certify_grasp::regions::solve::Hint;
use hull_support::{hull, off_text};
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::path::Path;

fn q(s: &str) -> Q {
    Q::parse(s).unwrap()
}

fn options(mu: &Q) -> PlanOptions {
    PlanOptions {
        mu: mu.clone(),
        cone: 4,
        weights: Weights::default(),
        method: Method::Tuple,
        pyramids: PyramidMode::Best,
        rows: VertexRows::Worst,
        hint: Hint::Float,
    }
}

/// Every quadruple's record at `mu` (all of them, or the first `limit`).
fn plan_all(object: &Object, mu: &Q, limit: usize) -> Vec<QuadrupleRecord> {
    quadruples(object.faces.len())
        .take(limit)
        .enumerate()
        .map(|(index, faces)| {
            plan_quadruple(object, index as u64, faces, &options(mu))
                .unwrap()
                .record
        })
        .collect()
}

/// The value of each pattern's region (None where there is none).
fn values(record: &QuadrupleRecord) -> Vec<Option<Q>> {
    record
        .patterns
        .iter()
        .map(|p| match &p.outcome {
            PatternOutcome::Region(r) => Some(r.optimum.clone()),
            _ => None,
        })
        .collect()
}

/// What two plans of the same quadruples at mu1 < mu2 compared.
#[derive(Default)]
struct Compared {
    /// (quadruple, pattern) pairs with a region at mu1.
    regions: usize,
    /// Of them, regions of tilted sub-pyramids at mu1.
    tilted: usize,
    /// Tilted regions whose value is lower at mu2.
    tilted_lower: usize,
}

/// Compares two plans of the same quadruples at mu1 < mu2, asserting the law.
fn assert_monotone(name: &str, low: &[QuadrupleRecord], high: &[QuadrupleRecord]) -> Compared {
    let mut compared = Compared::default();
    for (a, b) in low.iter().zip(high) {
        assert_eq!(a.faces, b.faces);
        let (va, vb) = (values(a), values(b));
        for (k, value) in va.iter().enumerate() {
            let Some(value) = value else { continue };
            compared.regions += 1;
            let higher = vb.get(k).cloned().flatten();
            let tilted = a.patterns[k].tilted || matches!(a.p3, P3Record::Tilted(_));
            if tilted {
                compared.tilted += 1;
                if higher.as_ref().is_none_or(|h| h < value) {
                    compared.tilted_lower += 1;
                }
                continue;
            }
            assert!(
                higher.as_ref().is_some_and(|h| h >= value),
                "{name}: faces {:?} pattern {k}: {value} at the lower mu ({:?}), {higher:?} at the \
                 higher ({:?})",
                a.faces,
                a.p3,
                b.p3
            );
        }
    }
    let best = |records: &[QuadrupleRecord]| records.iter().flat_map(values).flatten().max();
    assert!(best(high) >= best(low), "{name}: the best region shrank");
    compared
}

fn corpus(name: &str) -> Object {
    load_object(
        &Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("corpus/objects")
            .join(name),
    )
    .unwrap()
}

#[test]
fn the_tetrahedron_certifies_more_with_more_friction_across_its_p3_threshold() {
    // P3 of the centred pyramids holds below about 0.3661 and fails above: the scale used
    // there is the largest grid point below the threshold, never below what a smaller mu
    // gets (0.366 is just below the threshold, 0.3662 just above).
    let tetrahedron = corpus("tetrahedron.off");
    let mus = ["1/5", "1/4", "0.366", "0.3662", "0.37", "1/2", "1", "3"];
    let plans: Vec<Vec<QuadrupleRecord>> = mus
        .iter()
        .map(|mu| plan_all(&tetrahedron, &q(mu), usize::MAX))
        .collect();
    let mut regions = 0;
    for (i, pair) in plans.windows(2).enumerate() {
        let compared = assert_monotone(mus[i + 1], &pair[0], &pair[1]);
        assert_eq!(compared.tilted, 0);
        regions += compared.regions;
    }
    assert!(regions >= 30, "{regions} regions compared");
}

#[test]
fn a_box_certifies_more_with_more_friction() {
    // Every region of a box uses tilted sub-pyramids (its normals never positively span).
    let cube = corpus("cube.off");
    let mus = ["1/4", "0.3", "1/2", "1"];
    let plans: Vec<Vec<QuadrupleRecord>> =
        mus.iter().map(|mu| plan_all(&cube, &q(mu), 6)).collect();
    let (mut tilted, mut lower) = (0, 0);
    for (i, pair) in plans.windows(2).enumerate() {
        let compared = assert_monotone(mus[i + 1], &pair[0], &pair[1]);
        tilted += compared.tilted;
        lower += compared.tilted_lower;
    }
    assert!(tilted >= 20, "{tilted} tilted regions compared");
    eprintln!("box: {lower} of {tilted} tilted regions lower at the higher mu");
}

#[test]
fn random_hulls_certify_more_with_more_friction() {
    let config = Config {
        cases: 10,
        failure_persistence: None,
        ..Config::default()
    };
    let rng = TestRng::deterministic_rng(RngAlgorithm::ChaCha);
    let mut runner = TestRunner::new_with_rng(config, rng);
    let strategy = (
        proptest::collection::vec(proptest::array::uniform3(-3i64..=3), 5..=6),
        1i64..=7,
        1i64..=9,
    );
    let counts = std::cell::Cell::new((0, 0, 0));
    let result = runner.run(&strategy, |(points, low, step)| {
        let Some((vertices, polygons)) = hull(&points) else {
            return Ok(());
        };
        let dir =
            std::env::temp_dir().join(format!("certify-grasp-monotone-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("hull.off");
        std::fs::write(&path, off_text(&vertices, &polygons)).unwrap();
        let Ok(object) = load_object(&path) else {
            return Ok(());
        };
        // mu1 = low / 10, mu2 = mu1 (1 + step / 16): from a step of 6 % up to 56 %.
        let mu1 = Q::new(low, 10).unwrap();
        let mu2 = &mu1 * &Q::new(16 + step, 16).unwrap();
        let a = plan_all(&object, &mu1, 40);
        let b = plan_all(&object, &mu2, 40);
        let name = format!("hull {points:?}, mu {mu1} < {mu2}");
        let c = assert_monotone(&name, &a, &b);
        let (r, t, l) = counts.get();
        counts.set((r + c.regions - c.tilted, t + c.tilted, l + c.tilted_lower));
        Ok(())
    });
    result.unwrap();
    let (centred, tilted, lower) = counts.get();
    eprintln!("random hulls: {centred} centred regions, {lower} of {tilted} tilted lower");
    assert!(centred >= 20, "{centred} centred regions compared");
}
