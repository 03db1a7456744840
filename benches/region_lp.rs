//! The region LP of the regular tetrahedron (m = 4, mu = 1/4), exact against the float
//! minilp solve of the same rows, and against glpsol (exact and float) when installed.
//! Then the check that the region LP maximises the shortest side in object lengths: on
//! objects without symmetry, every region of a plan with `wu = 1, wv = 0` is solved again by
//! glpsol from the same LP file, and the optima must agree; the certified box's shortest
//! side is reported against that optimum. A disagreement makes the bench fail.
//!
//! Run with `cargo bench --bench region_lp` (`-- --lengths-only` for the second part).

use certify_grasp::float::plan::{float_maximise, FloatLp};
use certify_grasp::grasp::faces::load_object;
use certify_grasp::num::Q;
use certify_grasp::plan::pipeline::{
    is_feasible, p3_at, pattern_polytope, plan_quadruple, project_pattern, pyramids, PlanOptions,
};
use certify_grasp::plan::pyramids::PyramidMode;
use certify_grasp::plan::quadruples::quadruples;
use certify_grasp::plan::record::PatternOutcome;
use certify_grasp::plan::record::{sign_patterns, signs_text};
use certify_grasp::polytope::projection::{project, Method};
use certify_grasp::regions::box_lp::{build_region_lp, RegionLp, VertexRows, Weights};
use certify_grasp::regions::solve::{float_rows, solve_region_lp, Hint};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};
use std::path::Path;
use std::process::{Command, Stdio};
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

/// The largest integer every f64 holds exactly: glpsol reads numbers as doubles.
const EXACT_IN_F64: i64 = 1 << 53;

/// A positive multiple of the row `coeffs . x <= rhs` with coprime integer entries, and
/// whether every entry is exact as an f64 (then glpsol reads exactly this row).
fn integer_row(coeffs: &[Q], rhs: &Q) -> (Vec<BigInt>, BigInt, bool) {
    let scale = coeffs
        .iter()
        .chain(std::iter::once(rhs))
        .fold(BigInt::one(), |acc, c| acc.lcm(c.denom()));
    let scaled: Vec<BigInt> = coeffs
        .iter()
        .chain(std::iter::once(rhs))
        .map(|c| c.numer() * (&scale / c.denom()))
        .collect();
    let gcd = scaled
        .iter()
        .fold(BigInt::zero(), |acc, c| acc.gcd(c))
        .max(BigInt::one());
    let mut scaled: Vec<BigInt> = scaled.into_iter().map(|c| c / &gcd).collect();
    let limit = BigInt::from(EXACT_IN_F64);
    let exact = scaled.iter().all(|c| c.abs() <= limit);
    let rhs = scaled.pop().unwrap_or_default();
    (scaled, rhs, exact)
}

/// One linear form in CPLEX LP syntax with integer coefficients.
fn lp_terms(coeffs: &[BigInt]) -> String {
    let mut text = String::new();
    for (j, c) in coeffs.iter().enumerate() {
        if !c.is_zero() {
            let sign = if c.is_negative() { "-" } else { "+" };
            text.push_str(&format!(" {sign} {} x{j}", c.abs()));
        }
    }
    text
}

/// The region LP in CPLEX LP format, every row (and the objective) scaled to coprime
/// integers: the same rows and the same optimal points, the objective value multiplied by
/// the returned factor. `exact` says whether glpsol reads every number exactly.
struct LpFile {
    text: String,
    objective_scale: Q,
    exact: bool,
}

fn cplex_lp(lp: &RegionLp) -> LpFile {
    let (objective, _, mut exact) = integer_row(&lp.objective, &Q::zero());
    let objective_scale = lp
        .objective
        .iter()
        .zip(&objective)
        .find(|(q, _)| !q.is_zero())
        .map(|(q, n)| Q::from_bigint(n.clone()) / q)
        .unwrap_or_else(Q::one);
    let mut text = format!("Maximize\n obj:{}\nSubject To\n", lp_terms(&objective));
    for (k, row) in lp.rows.iter().enumerate() {
        let (coeffs, rhs, row_exact) = integer_row(&row.coeffs, &row.rhs);
        exact &= row_exact;
        text.push_str(&format!(" r{k}:{} <= {rhs}\n", lp_terms(&coeffs)));
    }
    text.push_str("Bounds\n");
    for j in 0..lp.objective.len() {
        text.push_str(&format!(" x{j} free\n"));
    }
    text.push_str("End\n");
    LpFile {
        text,
        objective_scale,
        exact,
    }
}

/// glpsol runs longer than this are stopped (its exact simplex on the 15,000-row LP).
const GLPSOL_LIMIT: Duration = Duration::from_secs(60);

/// One glpsol run: wall time and the optimum it printed (`None` if absent), or that it was
/// stopped at [`GLPSOL_LIMIT`].
struct GlpsolRun {
    wall: Duration,
    objective: Option<f64>,
    stopped: bool,
}

fn glpsol(file: &Path, mode: &str) -> Option<GlpsolRun> {
    let solution = file.with_extension(format!("{}.sol", mode.trim_start_matches('-')));
    let _ = std::fs::remove_file(&solution);
    let mut command = Command::new("glpsol");
    command
        .arg("--lp")
        .arg(file)
        .arg("-o")
        .arg(&solution)
        .stdout(Stdio::null())
        .stderr(Stdio::null());
    if !mode.is_empty() {
        command.arg(mode);
    }
    let start = Instant::now();
    let mut child = command.spawn().ok()?;
    loop {
        if let Some(status) = child.try_wait().ok()? {
            if !status.success() {
                return None;
            }
            break;
        }
        if start.elapsed() > GLPSOL_LIMIT {
            let _ = child.kill();
            let _ = child.wait();
            return Some(GlpsolRun {
                wall: start.elapsed(),
                objective: None,
                stopped: true,
            });
        }
        std::thread::sleep(Duration::from_millis(2));
    }
    let wall = start.elapsed();
    let objective = std::fs::read_to_string(&solution).ok().and_then(|text| {
        text.lines()
            .find_map(|line| line.trim().strip_prefix("Objective:"))
            .and_then(|rest| rest.split('=').nth(1))
            .and_then(|rest| rest.split_whitespace().next())
            .and_then(|value| value.parse().ok())
    });
    Some(GlpsolRun {
        wall,
        objective,
        stopped: false,
    })
}

/// Median wall time of `runs` glpsol runs (one if the first was stopped), and the optimum.
fn glpsol_median(file: &Path, mode: &str, runs: usize) -> Option<GlpsolRun> {
    let mut all = vec![glpsol(file, mode)?];
    if all[0].stopped {
        return all.pop();
    }
    for _ in 1..runs {
        all.push(glpsol(file, mode)?);
    }
    all.sort_by_key(|r| r.wall);
    let objective = all.iter().find_map(|r| r.objective);
    all.get(runs / 2).map(|r| GlpsolRun {
        wall: r.wall,
        objective,
        stopped: false,
    })
}

fn show(run: Option<&GlpsolRun>) -> String {
    match run {
        Some(r) if r.stopped => format!(">{}", GLPSOL_LIMIT.as_secs()),
        Some(r) => format!("{:.4}", r.wall.as_secs_f64()),
        None => "-".to_string(),
    }
}

fn ratio(a: Duration, b: Option<&GlpsolRun>) -> String {
    match b {
        Some(b) if b.stopped => format!("<{:.3}", a.as_secs_f64() / b.wall.as_secs_f64()),
        Some(b) => format!("{:.3}", a.as_secs_f64() / b.wall.as_secs_f64().max(1e-9)),
        None => "-".to_string(),
    }
}

fn main() {
    let lengths_only = std::env::args().any(|a| a == "--lengths-only");
    if !lengths_only {
        tetrahedron_table();
    }
    let installed = Command::new("glpsol")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !installed {
        eprintln!(
            "FAILED: glpsol is not installed (sh benches/peers/install.sh): nothing compared"
        );
        std::process::exit(1);
    }
    let mut agree = true;
    for (object, mu) in [
        ("corpus/objects/irregular.off", Q::new(1, 5)),
        ("corpus/objects/perturbed-icosahedron.off", Q::new(1, 4)),
    ] {
        agree &= world_length_check(object, &mu.unwrap_or_default());
    }
    if !agree {
        eprintln!("FAILED: an optimum differs from glpsol's");
        std::process::exit(1);
    }
}

/// Plans `object` at `mu` with `wu = 1, wv = 0` and solves every region's LP again with
/// glpsol (float simplex, the same rows scaled to coprime integers): the exact optimum is
/// the largest shortest side in object lengths, and glpsol must find the same (within its
/// printed digits). Returns whether there are regions and glpsol solved each to the same
/// optimum.
fn world_length_check(object: &str, mu: &Q) -> bool {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(object);
    let out_dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/region-lp");
    let (Ok(loaded), Ok(())) = (load_object(&path), std::fs::create_dir_all(&out_dir)) else {
        eprintln!(
            "{}: cannot read it or create {}",
            path.display(),
            out_dir.display()
        );
        return false;
    };
    let widest = Weights {
        wu: Q::one(),
        wv: Q::zero(),
    };
    let options = PlanOptions {
        mu: mu.clone(),
        cone: 4,
        weights: widest.clone(),
        method: Method::Tuple,
        pyramids: PyramidMode::Full,
        rows: VertexRows::All,
        hint: Hint::Float,
    };
    println!();
    println!(
        "shortest side in object lengths, {object}, mu = {mu}, m = 4, wu = 1, wv = 0: exact LP optimum against glpsol on the same LP"
    );
    println!(
        "{:<16} {:<5} {:>6} {:>7} {:>12} {:>12} {:>10} {:>9}",
        "faces", "signs", "facets", "LP rows", "exact", "glpsol", "certified", "agree"
    );
    let (mut regions, mut agreeing, mut worst_share) = (0, 0, f64::INFINITY);
    for (index, faces) in quadruples(loaded.faces.len()).enumerate() {
        if !matches!(p3_at(&loaded, &faces, mu, 4), Ok((p3, _)) if p3.holds()) {
            continue;
        }
        let Ok(planned) = plan_quadruple(&loaded, index as u64, faces, &options) else {
            eprintln!("{faces:?}: planning failed");
            return false;
        };
        let Ok(pyramids) = pyramids(&loaded, &faces, mu, 4) else {
            return false;
        };
        for pattern in &planned.record.patterns {
            let PatternOutcome::Region(region) = &pattern.outcome else {
                continue;
            };
            regions += 1;
            let lp = pattern_polytope(&loaded, &faces, &pattern.signs, &pyramids)
                .ok()
                .and_then(|p| project_pattern(&p, Method::Tuple).ok())
                .and_then(|q| {
                    build_region_lp(
                        &q,
                        faces.map(|f| &loaded.faces[f]),
                        &loaded.centre_of_mass,
                        &widest,
                        VertexRows::All,
                    )
                    .ok()
                });
            let Some(lp) = lp else {
                eprintln!(
                    "{faces:?} {}: cannot rebuild the LP",
                    signs_text(&pattern.signs)
                );
                return false;
            };
            let file = out_dir.join(format!(
                "lengths-{}-{}.lp",
                faces.map(|f| f.to_string()).join("-"),
                signs_text(&pattern.signs)
            ));
            let lp_file = cplex_lp(&lp);
            let theirs = std::fs::write(&file, &lp_file.text)
                .ok()
                .and_then(|_| glpsol(&file, ""))
                .and_then(|run| run.objective);
            let ours = region.lp_optimum.to_f64();
            let share = region.u.to_f64() / ours;
            worst_share = worst_share.min(share);
            let same = theirs.map(|t| {
                let t = t / lp_file.objective_scale.to_f64();
                (t - ours).abs() <= 1e-6 * ours.abs().max(1e-12)
            });
            agreeing += usize::from(same == Some(true));
            println!(
                "{:<16} {:<5} {:>6} {:>7} {:>12} {:>12} {:>10.6} {:>9}",
                format!("{} {} {} {}", faces[0], faces[1], faces[2], faces[3]),
                signs_text(&pattern.signs),
                lp.facets,
                lp.rows.len(),
                region.lp_optimum.to_decimal(8),
                theirs
                    .map(|t| format!("{:.8}", t / lp_file.objective_scale.to_f64()))
                    .unwrap_or_else(|| "-".to_string()),
                share,
                match same {
                    Some(true) => "yes",
                    Some(false) => "NO",
                    None => "NO (glpsol failed)",
                }
            );
        }
    }
    println!(
        "{regions} regions, {agreeing} agree with glpsol; certified shortest side / LP optimum >= {worst_share:.6} (the box simplification loses at most 1/1024)"
    );
    // No region, or a region glpsol did not solve, is no agreement: the bench fails.
    regions > 0 && agreeing == regions
}

/// The region LP of the regular tetrahedron against minilp and glpsol.
fn tetrahedron_table() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus/objects/tetrahedron.off");
    let out_dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/region-lp");
    let object = match load_object(&path) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("{}: {e}", path.display());
            return;
        }
    };
    if let Err(e) = std::fs::create_dir_all(&out_dir) {
        eprintln!("{}: {e}", out_dir.display());
        return;
    }
    let faces = [0, 1, 2, 3];
    let mu = Q::new(1, 4).unwrap_or_default();
    let Ok(pyramids) = pyramids(&object, &faces, &mu, 4) else {
        eprintln!("cannot build the pyramids");
        return;
    };
    let face_refs = std::array::from_fn(|i| &object.faces[faces[i]]);
    println!(
        "region LP, regular tetrahedron, m = 4, mu = 1/4, contour projection (median of runs)"
    );
    println!("rows: `all` = every box vertex, deduplicated (the paper's LP); `worst` = worst vertex per facet");
    println!(
        "{:<6} {:<5} {:>6} {:>6} {:>9} {:>9} {:>9} {:>7} {:>9} {:>9} {:>9} {:>7} {:>7} {:>6}",
        "signs",
        "rows",
        "facets",
        "LP rows",
        "exact",
        "exact+h",
        "minilp",
        "ex/mini",
        "glpk -e",
        "glpk",
        "glpk rd",
        "ex/glpk",
        "gl/mini",
        "same"
    );
    let mut glpk_missing = false;
    let mut inexact_files = false;
    let mut disagreements = 0;
    for signs in sign_patterns() {
        let Ok(polytope) = pattern_polytope(&object, &faces, &signs, &pyramids) else {
            continue;
        };
        if !is_feasible(&polytope) {
            continue;
        }
        let Ok(projection) = project(&polytope, &[8, 9, 10], Method::Contour) else {
            continue;
        };
        let q = projection.polytope;
        for rows_kind in [VertexRows::All, VertexRows::Worst] {
            let Ok(lp) = build_region_lp(
                &q,
                face_refs,
                &object.centre_of_mass,
                &Weights::default(),
                rows_kind,
            ) else {
                continue;
            };
            let runs = 3;
            let exact = time(runs, || solve_region_lp(&lp, Hint::None));
            let hinted = time(runs, || solve_region_lp(&lp, Hint::Float));
            let optimum = solve_region_lp(&lp, Hint::Float).ok().map(|s| s.optimum);
            let (objective, rows) = float_rows(&lp);
            let lower = vec![None; objective.len()];
            let float = time(runs, || float_maximise(&objective, &rows, &lower));
            if !matches!(
                float_maximise(&objective, &rows, &lower),
                FloatLp::Optimal { .. }
            ) {
                eprintln!("{}: minilp found no optimum", signs_text(&signs));
            }
            let kind = match rows_kind {
                VertexRows::All => "all",
                VertexRows::Worst => "worst",
            };
            let file = out_dir.join(format!("tetrahedron-{}-{kind}.lp", signs_text(&signs)));
            let lp_file = cplex_lp(&lp);
            inexact_files |= !lp_file.exact;
            let (glpk_exact, glpk_float, glpk_read) =
                if std::fs::write(&file, &lp_file.text).is_ok() {
                    // glpsol --exact on the 15,000-row LPs takes minutes: only for `++++`.
                    let slow = rows_kind == VertexRows::All && signs != [1, 1, 1, 1];
                    (
                        if slow {
                            None
                        } else {
                            glpsol_median(&file, "--exact", runs)
                        },
                        glpsol_median(&file, "", runs),
                        glpsol_median(&file, "--check", 1),
                    )
                } else {
                    (None, None, None)
                };
            glpk_missing |= glpk_float.is_none();
            // Whether glpsol's printed optimum (6 significant digits) is ours, scaled.
            let same = match (&optimum, glpk_exact.as_ref().and_then(|r| r.objective)) {
                (Some(ours), Some(theirs)) => {
                    let ours = (ours * &lp_file.objective_scale).to_f64();
                    if (ours - theirs).abs() <= 1e-5 * (1.0 + ours.abs()) {
                        "yes"
                    } else {
                        disagreements += 1;
                        "NO"
                    }
                }
                _ => "-",
            };
            let glpk_float_wall = glpk_float.as_ref().map(|r| r.wall);
            println!(
                "{:<6} {:<5} {:>6} {:>6} {:>9.4} {:>9.4} {:>9.4} {:>7.2} {:>9} {:>9} {:>9} {:>7} {:>7} {:>6}",
                signs_text(&signs),
                kind,
                lp.facets,
                lp.rows.len(),
                exact.as_secs_f64(),
                hinted.as_secs_f64(),
                float.as_secs_f64(),
                hinted.as_secs_f64() / float.as_secs_f64().max(1e-9),
                show(glpk_exact.as_ref()),
                show(glpk_float.as_ref()),
                show(glpk_read.as_ref()),
                ratio(hinted, glpk_exact.as_ref()),
                glpk_float_wall
                    .map(|g| format!("{:.2}", g.as_secs_f64() / float.as_secs_f64().max(1e-9)))
                    .unwrap_or_else(|| "-".to_string()),
                same,
            );
        }
    }
    println!("exact = our exact simplex (own start), exact+h = from the float basis hint; both verify the certificate against every row");
    println!("ex/mini = exact+h / minilp (goal: <= 3 and exact+h < 0.1 s); ex/glpk = exact+h / glpsol --exact; gl/mini = glpsol / minilp");
    if glpk_missing {
        println!("glpsol not installed (benches/peers/install.sh) or failed: no glpsol columns");
    } else {
        println!("glpsol wall times include process start and reading the file (`glpk rd` = glpsol --check, reading only); same = glpsol --exact's optimum equals ours");
        println!(
            "LP files (rows scaled to coprime integers): {}",
            out_dir.display()
        );
    }
    if inexact_files {
        println!("NOTE: some coefficient above 2^53: glpsol reads numbers as doubles, so glpsol --exact solved the LP rounded to doubles, not ours");
    }
    if disagreements > 0 {
        eprintln!("FAILED: {disagreements} optima differ from glpsol --exact's");
        std::process::exit(1);
    }
}
