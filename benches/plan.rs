//! Whole plans: the regular tetrahedron (m = 4, mu = 1/4, all 16 sign patterns; goal under
//! 2 s) and the irregular 20-face corpus object (mu = 1/2; goal under 2 minutes on 2 cores),
//! exact and float planners side by side.
//!
//! Run with `cargo bench --bench plan` (`-- --quick` skips the 20-face object).

use certify_grasp::grasp::faces::load_object;
use certify_grasp::num::Q;
use certify_grasp::polytope::projection::Method;
use certify_grasp::regions::box_lp::{VertexRows, Weights};
use certify_grasp::regions::driver::{run_quadruples, RunOutput, RunSettings};
use certify_grasp::regions::float_pipeline::plan_quadruple_float;
use certify_grasp::regions::float_plan::DEFAULT_TOLERANCE;
use certify_grasp::regions::pipeline::{plan_quadruple, PlanOptions};
use certify_grasp::regions::quadruples::Shard;
use certify_grasp::regions::ranking::summarise;
use certify_grasp::regions::solve::Hint;
use std::path::Path;
use std::time::Duration;

fn settings(threads: usize) -> RunSettings<'static> {
    RunSettings {
        dir: None,
        resume: false,
        manifest: None,
        shard: Shard::all(),
        threads: Some(threads),
        progress: false,
    }
}

fn report(name: &str, planner: &str, threads: usize, output: &RunOutput) {
    let s = summarise(output.records.values());
    let (mut projection, mut region) = (Duration::ZERO, Duration::ZERO);
    for stats in output.stats.values() {
        for p in stats {
            projection += p.projection;
            region += p.region_lp;
        }
    }
    println!(
        "{:<22} {:<6} {:>7} {:>6} {:>6} {:>6} {:>7} {:>10.3} {:>10.3} {:>10.3}",
        name,
        planner,
        threads,
        s.quadruples,
        s.p3_holds + s.p3_shrunk,
        s.patterns,
        s.regions,
        output.elapsed.as_secs_f64(),
        projection.as_secs_f64(),
        region.as_secs_f64()
    );
}

fn bench(file: &str, mu: Q, shrink_cone: bool, threads: usize) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("corpus/objects")
        .join(file);
    let object = match load_object(&path) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("{}: {e}", path.display());
            return;
        }
    };
    let options = PlanOptions {
        mu,
        cone: 4,
        weights: Weights::default(),
        method: Method::Tuple,
        shrink_cone,
        rows: VertexRows::All,
        hint: Hint::Float,
    };
    let exact = run_quadruples(object.faces.len(), &settings(threads), |i, f| {
        plan_quadruple(&object, i, f, &options)
    });
    match exact {
        Ok(output) => report(file, "exact", threads, &output),
        Err(e) => eprintln!("{file}: {e}"),
    }
    let float = run_quadruples(object.faces.len(), &settings(threads), |i, f| {
        plan_quadruple_float(&object, i, f, &options, DEFAULT_TOLERANCE)
    });
    match float {
        Ok(output) => report(file, "float", threads, &output),
        Err(e) => eprintln!("{file}: {e}"),
    }
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    println!(
        "{:<22} {:<6} {:>7} {:>6} {:>6} {:>6} {:>7} {:>10} {:>10} {:>10}",
        "object",
        "plan",
        "threads",
        "quads",
        "P3",
        "pats",
        "regions",
        "total (s)",
        "proj (s)",
        "LP (s)"
    );
    bench(
        "tetrahedron.off",
        Q::new(1, 4).unwrap_or_default(),
        false,
        1,
    );
    if !quick {
        bench("irregular.off", Q::new(1, 2).unwrap_or_default(), false, 2);
    }
    println!("goals: tetrahedron under 2 s; irregular 20-face object under 2 minutes on 2 cores");
    println!("proj and LP columns add up the per-pattern times of all threads");
}
