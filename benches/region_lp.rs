//! The region LP of the regular tetrahedron (m = 4, mu = 1/4), exact against the float
//! minilp solve of the same rows, and against glpsol (exact and float) when installed.
//!
//! Run with `cargo bench --bench region_lp`.

use certify_grasp::grasp::faces::load_object;
use certify_grasp::num::Q;
use certify_grasp::polytope::projection::{project, Method};
use certify_grasp::regions::box_lp::{build_region_lp, RegionLp, VertexRows, Weights};
use certify_grasp::regions::float_plan::{float_maximise, FloatLp, FloatRow};
use certify_grasp::regions::pipeline::{is_feasible, pattern_polytope, pyramids};
use certify_grasp::regions::record::{sign_patterns, signs_text};
use certify_grasp::regions::solve::{solve_region_lp, Hint};
use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

/// Median wall-clock time of `runs` calls.
fn time<T>(runs: usize, mut f: impl FnMut() -> T) -> Duration {
    let mut times: Vec<Duration> = (0..runs)
        .map(|_| {
            let start = Instant::now();
            std::hint::black_box(f());
            start.elapsed()
        })
        .collect();
    times.sort();
    times[runs / 2]
}

fn float_rows(lp: &RegionLp) -> (Vec<f64>, Vec<FloatRow>) {
    let rows = lp
        .rows
        .iter()
        .map(|r| FloatRow {
            coeffs: r.coeffs.iter().map(Q::to_f64).collect(),
            rhs: r.rhs.to_f64(),
        })
        .collect();
    (lp.objective.iter().map(Q::to_f64).collect(), rows)
}

/// The LP in CPLEX LP format (coefficients rounded to 17 significant digits).
fn cplex_lp(lp: &RegionLp) -> String {
    let term = |c: f64, j: usize| {
        format!(
            " {} {:.17e} x{}",
            if c < 0.0 { "-" } else { "+" },
            c.abs(),
            j
        )
    };
    let mut text = String::from("Maximize\n obj:");
    for (j, c) in lp.objective.iter().enumerate() {
        if !c.is_zero() {
            text.push_str(&term(c.to_f64(), j));
        }
    }
    text.push_str("\nSubject To\n");
    for (k, row) in lp.rows.iter().enumerate() {
        text.push_str(&format!(" r{k}:"));
        for (j, c) in row.coeffs.iter().enumerate() {
            if !c.is_zero() {
                text.push_str(&term(c.to_f64(), j));
            }
        }
        text.push_str(&format!(" <= {:.17e}\n", row.rhs.to_f64()));
    }
    text.push_str("Bounds\n");
    for j in 0..lp.objective.len() {
        text.push_str(&format!(" x{j} free\n"));
    }
    text.push_str("End\n");
    text
}

fn glpsol(file: &Path, exact: bool) -> Option<Duration> {
    let mut command = Command::new("glpsol");
    command.arg("--lp").arg(file);
    if exact {
        command.arg("--exact");
    }
    let start = Instant::now();
    let output = command.output().ok()?;
    output.status.success().then(|| start.elapsed())
}

fn main() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus/objects/tetrahedron.off");
    let object = match load_object(&path) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("{}: {e}", path.display());
            return;
        }
    };
    let faces = [0, 1, 2, 3];
    let mu = Q::new(1, 4).unwrap_or_default();
    let Ok(pyramids) = pyramids(&object, &faces, &mu, 4) else {
        eprintln!("cannot build the pyramids");
        return;
    };
    let face_refs = std::array::from_fn(|i| &object.faces[faces[i]]);
    println!("region LP, regular tetrahedron, m = 4, mu = 1/4 (median of runs)");
    println!(
        "{:<6} {:>6} {:>7} {:>8} {:>11} {:>11} {:>11} {:>8} {:>11} {:>11}",
        "signs",
        "facets",
        "rows",
        "proj (s)",
        "exact (s)",
        "exact+hint",
        "minilp (s)",
        "ratio",
        "glpsol -e",
        "glpsol"
    );
    let mut glpk_missing = false;
    for signs in sign_patterns() {
        let Ok(polytope) = pattern_polytope(&object, &faces, &signs, &pyramids) else {
            continue;
        };
        if !is_feasible(&polytope) {
            continue;
        }
        let start = Instant::now();
        let Ok(projection) = project(&polytope, &[8, 9, 10], Method::Tuple) else {
            continue;
        };
        let projection_time = start.elapsed();
        let q = projection.polytope;
        let Ok(lp) = build_region_lp(
            &q,
            face_refs,
            &object.centre_of_mass,
            &Weights::default(),
            VertexRows::All,
        ) else {
            continue;
        };
        let runs = 5;
        let exact = time(runs, || solve_region_lp(&lp, Hint::None));
        let hinted = time(runs, || solve_region_lp(&lp, Hint::Float));
        let (objective, rows) = float_rows(&lp);
        let lower = vec![None; objective.len()];
        let float = time(runs, || float_maximise(&objective, &rows, &lower));
        if !matches!(
            float_maximise(&objective, &rows, &lower),
            FloatLp::Optimal { .. }
        ) {
            eprintln!("{}: minilp found no optimum", signs_text(&signs));
        }
        let file =
            std::env::temp_dir().join(format!("certify-grasp-region-{}.lp", signs_text(&signs)));
        let (glpk_exact, glpk_float) = if std::fs::write(&file, cplex_lp(&lp)).is_ok() {
            (glpsol(&file, true), glpsol(&file, false))
        } else {
            (None, None)
        };
        glpk_missing |= glpk_exact.is_none();
        let show = |d: Option<Duration>| {
            d.map(|d| format!("{:.4}", d.as_secs_f64()))
                .unwrap_or_else(|| "-".to_string())
        };
        println!(
            "{:<6} {:>6} {:>7} {:>8.3} {:>11.4} {:>11.4} {:>11.4} {:>8.2} {:>11} {:>11}",
            signs_text(&signs),
            lp.facets,
            lp.vertex_rows,
            projection_time.as_secs_f64(),
            exact.as_secs_f64(),
            hinted.as_secs_f64(),
            float.as_secs_f64(),
            hinted.as_secs_f64() / float.as_secs_f64().max(1e-9),
            show(glpk_exact),
            show(glpk_float),
        );
        let _ = std::fs::remove_file(&file);
    }
    println!(
        "ratio = exact (float-hinted start) / minilp; goal: within 3x of minilp and under 0.1 s"
    );
    if glpk_missing {
        println!(
            "glpsol not installed (apt-get install -y glpk-utils) or failed: no glpsol columns"
        );
    } else {
        println!("glpsol times include process start and reading the LP file; reference: glpsol --exact ~0.8 s, float 0.02 s");
    }
}
