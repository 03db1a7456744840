//! The facet tests of tuple elimination with and without the float LP's proposals
//! (`polytope::projection::lifted_facets`): the same quadruples planned twice in one run, with
//! the default options (`--pyramids best`, m = 4), on a shipped mesh with 6-decimal
//! coordinates (a 32-sided cylinder from a robotics package, planned with tilted pyramids),
//! the perturbed icosahedron and the irregular object (mu = 1/2), and the tetrahedron at
//! mu = 1/4. It prints the time of each and their ratio, and exits with status 1 when a
//! record differs between the two runs (the proposals must never change an answer).
//!
//! `cargo bench --bench facet_hints [-- QUADRUPLES]` (per object, 24 by default: every
//! k-th quadruple in index order).

use certify_grasp::grasp::faces::load_object;
use certify_grasp::num::Q;
use certify_grasp::plan::pipeline::{plan_quadruple, PlanOptions};
use certify_grasp::plan::pyramids::PyramidMode;
use certify_grasp::plan::quadruples::quadruples;
use certify_grasp::plan::record::QuadrupleRecord;
use certify_grasp::polytope::projection::lifted_facets::set_float_hints;
use certify_grasp::polytope::projection::Method;
use certify_grasp::regions::box_lp::{VertexRows, Weights};
use certify_grasp::regions::solve::Hint;
use std::path::Path;
use std::time::{Duration, Instant};

const OBJECTS: &[(&str, &str)] = &[
    ("corpus/real/pybullet-cylinder.obj", "1/2"),
    ("corpus/objects/perturbed-icosahedron.off", "1/2"),
    ("corpus/objects/irregular.off", "1/2"),
    ("corpus/objects/tetrahedron.off", "1/4"),
];

fn options(mu: &str) -> PlanOptions {
    PlanOptions {
        mu: Q::parse(mu).expect("a rational mu"),
        cone: 4,
        weights: Weights::default(),
        method: Method::Tuple,
        pyramids: PyramidMode::Best,
        rows: VertexRows::All,
        hint: Hint::Float,
    }
}

/// Plans `sample` and returns the records and the time taken.
fn plan_all(
    object: &certify_grasp::grasp::Object,
    sample: &[(u64, [usize; 4])],
    options: &PlanOptions,
) -> (Vec<QuadrupleRecord>, Duration) {
    let started = Instant::now();
    let records = sample
        .iter()
        .map(|&(index, faces)| {
            plan_quadruple(object, index, faces, options)
                .unwrap_or_else(|e| panic!("quadruple {faces:?}: {e:?}"))
                .record
        })
        .collect();
    (records, started.elapsed())
}

fn main() {
    let per_object: usize = std::env::args()
        .skip(1)
        .find(|a| !a.starts_with('-'))
        .and_then(|a| a.parse().ok())
        .unwrap_or(24);
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut failed = false;
    println!(
        "{:<46} {:>6} {:>12} {:>12} {:>7}",
        "object", "quads", "exact only", "with hints", "ratio"
    );
    for &(file, mu) in OBJECTS {
        let object = load_object(&root.join(file)).expect("a corpus object");
        let all: Vec<(u64, [usize; 4])> = quadruples(object.faces.len())
            .enumerate()
            .map(|(i, q)| (i as u64, q))
            .collect();
        let step = (all.len() / per_object).max(1);
        let sample: Vec<(u64, [usize; 4])> =
            all.into_iter().step_by(step).take(per_object).collect();
        let options = options(mu);
        set_float_hints(false);
        let (exact, exact_time) = plan_all(&object, &sample, &options);
        set_float_hints(true);
        let (hinted, hinted_time) = plan_all(&object, &sample, &options);
        let same = exact == hinted;
        println!(
            "{:<46} {:>6} {:>10.2} s {:>10.2} s {:>6.2}x{}",
            format!("{file} (mu = {mu})"),
            sample.len(),
            exact_time.as_secs_f64(),
            hinted_time.as_secs_f64(),
            exact_time.as_secs_f64() / hinted_time.as_secs_f64().max(1e-9),
            if same { "" } else { "  RECORDS DIFFER" }
        );
        failed |= !same;
    }
    if failed {
        eprintln!("facet_hints: the float proposals changed a record");
        std::process::exit(1);
    }
}
