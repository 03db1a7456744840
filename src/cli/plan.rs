//! `certify-grasp plan`: every face quadruple, P3 filter, the 16 sign patterns, projection,
//! the region LP, ranking; the regions written as proof files the checker accepts.

use super::{CliError, CliResult, Outcome};
use crate::float::pipeline::plan_quadruple_float;
use crate::float::plan::DEFAULT_TOLERANCE;
use crate::num::Q;
use crate::plan::best_first::run_best_first;
use crate::plan::candidates;
use crate::plan::driver::{
    run_list, run_quadruples, thread_pool, RunOutput, RunSettings, FULL_RUN_QUADRUPLES,
};
use crate::plan::interrupt::{grace, shell_words, signal_name, Interrupt};
use crate::plan::output::{
    finish, finish_interrupted, print_result, written_message, Coverage, ObjectFile,
};
use crate::plan::pipeline::{plan_quadruple, PlanOptions};
use crate::plan::pyramids::PyramidMode;
use crate::plan::quadruples::{quadruple_count, Shard};
use crate::plan::store::{self, Manifest, MANIFEST_FORMAT, MANIFEST_VERSION};
use crate::polytope::projection::Method;
use crate::quality::Metric;
use crate::regions::box_lp::{VertexRows, Weights};
use crate::regions::ranking::{PlanResult, Selection};
use crate::regions::solve::Hint;
use clap::{Args, ValueEnum};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Duration;

/// The projection method of `--method`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum MethodArg {
    /// The paper's (k+1)-tuple Gaussian elimination.
    Tuple,
    /// Fourier-Motzkin, one variable at a time.
    Fm,
    /// Contour tracking.
    Contour,
}

impl MethodArg {
    /// The projection method of this name, if this build has it.
    fn method(self) -> Result<Method, CliError> {
        Method::ALL
            .iter()
            .copied()
            .find(|m| m.name() == self.name())
            .ok_or_else(|| {
                format!("projection method '{}' is not in this build", self.name()).into()
            })
    }

    fn name(self) -> &'static str {
        match self {
            MethodArg::Tuple => "tuple",
            MethodArg::Fm => "fm",
            MethodArg::Contour => "contour",
        }
    }
}

/// The friction pyramids of `--pyramids` (`plan::pyramids`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum PyramidsArg {
    /// Per quadruple, what certifies the most: centred pyramids at the largest friction
    /// mu' <= mu that passes P3 (mu itself where it does), and tilted sub-pyramids where
    /// centred ones never pass (boxes, cylinders) or only at mu' <= mu/8.
    Best,
    /// The centred pyramids of mu only (the paper's method).
    Full,
    /// Centred pyramids at the largest mu' <= mu that passes P3.
    Shrunk,
    /// Tilted sub-pyramids of the cones of mu, for every quadruple where they are found.
    Tilted,
}

impl PyramidsArg {
    fn mode(self) -> PyramidMode {
        match self {
            PyramidsArg::Best => PyramidMode::Best,
            PyramidsArg::Full => PyramidMode::Full,
            PyramidsArg::Shrunk => PyramidMode::Shrunk,
            PyramidsArg::Tilted => PyramidMode::Tilted,
        }
    }
}

/// The older `--tilt` values, kept as aliases of `--pyramids`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum TiltArg {
    /// `--pyramids best`.
    Auto,
    /// `--pyramids full`.
    Never,
    /// `--pyramids best`.
    Failing,
    /// `--pyramids tilted`.
    Always,
}

/// Which box-vertex rows the region LP carries.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum RowsArg {
    /// Every box vertex, deduplicated (the paper's construction).
    All,
    /// Only the worst vertex of each facet (an equivalent, smaller LP).
    Worst,
}

#[derive(Args, Debug)]
pub struct PlanArgs {
    /// The object (.off, .obj, .ply, .stl).
    pub object: PathBuf,
    /// Coulomb friction coefficient (exact: 1/2, 0.5).
    #[arg(long, default_value = "1/2", allow_hyphen_values = true)]
    pub mu: String,
    /// Sides of each friction pyramid (3 to 8: the projection grows steeply in m).
    #[arg(long, default_value_t = 4)]
    pub cone: usize,
    /// Keep only the best K regions; without --shard or --float, found best first
    /// (quadruples in decreasing order of a bound of their value, stopping when no other can
    /// rank higher).
    #[arg(long)]
    pub top: Option<usize>,
    /// Drop regions whose shortest side is below LEN, in object units (a finger's
    /// placement tolerance); the output says how many were dropped.
    #[arg(long, value_name = "LEN")]
    pub min_side: Option<String>,
    /// Also compute each kept region's Ferrari-Canny quality: epsilon at the
    /// representative grasp with unit forces in the cones of mu (`l1` or `linf`, as
    /// `fc --quality`) and a proved lower bound over every grasp of the region
    /// (docs/FORMATS.md, result.json).
    #[arg(long, value_name = "METRIC", value_parser = parse_metric)]
    pub quality: Option<Metric>,
    /// Rank regions by `size` (the paper's criterion, the default) or by `quality` (the
    /// proved lower bound of --quality, larger first; computed for every region before
    /// --top keeps the best, so it does not combine with the best-first --top search).
    #[arg(long, value_enum, default_value = "size")]
    pub rank: RankBy,
    /// Write records, proofs and result.json to this directory.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print the result as JSON instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Projection method (tuple elimination is the fastest on grasp polytopes: up to 5x
    /// faster than contour tracking on the corpus).
    #[arg(long, value_enum, default_value_t = MethodArg::Tuple)]
    pub method: MethodArg,
    /// Which friction pyramids the regions may use; all lie inside the Coulomb cones of mu,
    /// so every region holds for mu (`best`: the most per quadruple; more friction never
    /// gives fewer grasps).
    #[arg(long, value_enum, default_value_t = PyramidsArg::Best)]
    pub pyramids: PyramidsArg,
    /// The same as `--pyramids shrunk` (an older name).
    #[arg(long, hide = true, conflicts_with_all = ["pyramids", "tilt"])]
    pub shrink_cone: bool,
    /// Older names of `--pyramids`: never = full, always = tilted, auto and failing = best.
    #[arg(long, value_enum, hide = true, conflicts_with = "pyramids")]
    pub tilt: Option<TiltArg>,
    /// Plan only the quadruples whose index is i modulo n.
    #[arg(long)]
    pub shard: Option<String>,
    /// Skip quadruples whose record is already in --out.
    #[arg(long)]
    pub resume: bool,
    /// Worker threads, 1 to 256 (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Use the float planner (f64 projection and minilp region LP) instead of the exact one.
    #[arg(long)]
    pub float: bool,
    /// Weight of the shortest box side u.
    #[arg(long, default_value = "1/2", allow_hyphen_values = true)]
    pub wu: String,
    /// Weight of the centring distance v.
    #[arg(long, default_value = "1/2", allow_hyphen_values = true)]
    pub wv: String,
    /// Box-vertex rows of the region LP.
    #[arg(long, value_enum, default_value_t = RowsArg::All)]
    pub rows: RowsArg,
    /// Start the exact region LP from its own basis instead of the float LP's.
    #[arg(long)]
    pub no_hint: bool,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Print the sizes and times of the paper's Table 3 (to stderr).
    #[arg(long)]
    pub timings: bool,
}

/// The most worker threads `--threads` may start.
pub const MAX_THREADS: usize = 256;

/// Checks a `--threads` argument: 1 to [`MAX_THREADS`].
fn check_threads(threads: usize) -> Result<(), CliError> {
    if (1..=MAX_THREADS).contains(&threads) {
        return Ok(());
    }
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    Err(format!(
        "--threads {threads}: give 1 to {MAX_THREADS} worker threads (this machine has {cores} \
         cores; without --threads all are used)"
    )
    .into())
}

/// What regions are ranked by.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum RankBy {
    /// The paper's value: size and centring (`w_u u - w_v v`).
    Size,
    /// The proved lower bound of the Ferrari-Canny epsilon over the region.
    Quality,
}

fn parse_metric(text: &str) -> Result<Metric, String> {
    Metric::from_name(text).ok_or_else(|| format!("'{text}' is not a metric: use l1 or linf"))
}

fn parse_q(name: &str, text: &str) -> Result<Q, CliError> {
    Q::parse(text).map_err(|e| -> CliError { format!("--{name}: {e}").into() })
}

/// The regions `--top` and `--min-side` keep (shared with `merge`).
pub fn selection(top: Option<usize>, min_side: Option<&str>) -> Result<Selection, CliError> {
    if top == Some(0) {
        return Err("--top 0 keeps no region: give K >= 1".into());
    }
    let min_side = min_side.map(|text| parse_q("min-side", text)).transpose()?;
    if let Some(len) = &min_side {
        if len.is_negative() {
            return Err(format!("--min-side must be a length, not {len}").into());
        }
    }
    Ok(Selection {
        top,
        min_side,
        ..Selection::default()
    })
}

/// The pyramid mode of `--pyramids`, or of its older names `--shrink-cone` and `--tilt`.
fn pyramid_mode(args: &PlanArgs) -> PyramidMode {
    if args.shrink_cone {
        return PyramidMode::Shrunk;
    }
    match args.tilt {
        Some(TiltArg::Never) => PyramidMode::Full,
        Some(TiltArg::Always) => PyramidMode::Tilted,
        Some(TiltArg::Auto | TiltArg::Failing) => PyramidMode::Best,
        None => args.pyramids.mode(),
    }
}

pub fn run(args: PlanArgs) -> CliResult {
    let interrupt = Interrupt::on_signals()
        .map_err(|e| -> CliError { format!("cannot handle SIGINT and SIGTERM: {e}").into() })?;
    let out = args.out.clone();
    interrupt.watch(grace(), move |signal| {
        eprintln!("{}", abandoned_message(out.as_deref(), signal));
        std::process::exit(128 + signal);
    });
    let result = plan_until(&args, Some(&interrupt));
    interrupt.planning_done();
    let result = result?;
    print_result(&result, args.json);
    let Some(signal) = interrupt.signal().filter(|_| result.interrupted.is_some()) else {
        if let Some(dir) = &args.out {
            eprintln!("{}", written_message(dir, &result));
        }
        return Ok(Outcome::Success);
    };
    eprintln!("{}", interrupted_message(&args, &result, signal));
    Ok(Outcome::Interrupted(signal))
}

/// What an interrupted run tells the user: what is saved and the command that goes on.
fn interrupted_message(args: &PlanArgs, result: &PlanResult, signal: i32) -> String {
    let head = format!(
        "plan: stopped by {}: {} of {} quadruples have records",
        signal_name(signal),
        result.summary.quadruples,
        result.manifest.quadruples
    );
    let Some(dir) = &args.out else {
        return format!("{head}; without --out nothing was saved to resume from");
    };
    format!(
        "{head} in {}; {} marks the run incomplete (\"interrupted\"); go on with:\n  {}",
        crate::io::shown(&crate::plan::store::records_path(dir)),
        crate::io::shown(&dir.join("result.json")),
        resume_command()
    )
}

/// What a run tells the user when it did not stop within the grace of `signal` (a
/// quadruple in flight, or the work before planning, took longer), and the process ends.
fn abandoned_message(out: Option<&Path>, signal: i32) -> String {
    let head = format!(
        "plan: stopped by {}: the run did not come to a clean stop within {} s (a quadruple \
         in flight takes longer), so it ends without it",
        signal_name(signal),
        grace().as_secs()
    );
    let Some(dir) = out else {
        return format!("{head}; without --out nothing was saved to resume from");
    };
    format!(
        "{head}; the records of the quadruples finished are kept in {}; go on with:\n  {}",
        crate::io::shown(&crate::plan::store::records_path(dir)),
        resume_command()
    )
}

/// This process's command line with `--resume` added (once), for a shell.
fn resume_command() -> String {
    let mut words: Vec<String> = std::env::args_os()
        .map(|w| w.to_string_lossy().into_owned())
        .collect();
    if !words.iter().any(|w| w == "--resume") {
        words.push("--resume".to_string());
    }
    shell_words(words)
}

/// Plans as `certify-grasp plan` does (records and proofs written with `--out`) and returns
/// the result instead of printing it: the entry point of library callers (Python `plan`).
pub fn plan(args: &PlanArgs) -> Result<PlanResult, CliError> {
    plan_until(args, None)
}

/// [`plan`], stopping early when `interrupt` is set: then the result is marked
/// `interrupted` and has no proofs.
pub fn plan_until(args: &PlanArgs, interrupt: Option<&Interrupt>) -> Result<PlanResult, CliError> {
    let mu = parse_q("mu", &args.mu)?;
    if !mu.is_positive() {
        return Err(format!("--mu must be positive, not {}", mu.to_short()).into());
    }
    crate::grasp::check_mu_digits(&mu).map_err(|e| format!("--mu: {e}"))?;
    crate::grasp::check_plan_sides(args.cone)?;
    if let Some(threads) = args.threads {
        check_threads(threads)?;
    }
    let wu = parse_q("wu", &args.wu)?;
    let wv = parse_q("wv", &args.wv)?;
    if wu.is_negative() || wv.is_negative() || (wu.is_zero() && wv.is_zero()) {
        return Err(format!(
            "--wu and --wv must be non-negative and not both zero, not {wu} and {wv}"
        )
        .into());
    }
    let mut selection = selection(args.top, args.min_side.as_deref())?;
    selection.quality = args.quality;
    selection.by_quality = args.rank == RankBy::Quality;
    if selection.by_quality && selection.quality.is_none() {
        return Err(
            "--rank quality ranks by the bound of --quality: give --quality l1 or linf".into(),
        );
    }
    if selection.by_quality && args.top.is_some() {
        return Err(
            "--rank quality with --top: the best-first search finds the K largest \
                    regions, not the K of best quality; rank a full run (or --shard runs \
                    merged) by quality, or drop --rank"
                .into(),
        );
    }
    let shard = match &args.shard {
        Some(text) => Shard::parse(text)?,
        None => Shard::all(),
    };
    if args.resume && args.out.is_none() {
        return Err("--resume needs --out DIR".into());
    }
    let (object, bytes) = crate::plan::stages::load_object_and_bytes(&args.object)?;
    let pyramids = pyramid_mode(args);
    let manifest = Manifest {
        format: MANIFEST_FORMAT.to_string(),
        version: MANIFEST_VERSION,
        object: args.object.to_string_lossy().into_owned(),
        object_sha256: crate::plan::stages::sha256_hex(&bytes),
        faces: object.faces.len(),
        quadruples: quadruple_count(object.faces.len()).unwrap_or(0) as u64,
        mu: mu.clone(),
        cone: args.cone,
        method: args.method.name().to_string(),
        wu: wu.clone(),
        wv: wv.clone(),
        pyramids: pyramids.name().to_string(),
        float: args.float,
    };
    let options = PlanOptions {
        mu,
        cone: args.cone,
        weights: Weights { wu, wv },
        method: args.method.method()?,
        pyramids,
        rows: match args.rows {
            RowsArg::All => VertexRows::All,
            RowsArg::Worst => VertexRows::Worst,
        },
        hint: if args.no_hint {
            Hint::None
        } else {
            Hint::Float
        },
    };
    let kind = candidates::filter_kind(&options);
    let total = quadruple_count(object.faces.len()).unwrap_or(0);
    let directions = kind
        .map(|kind| candidates::Directions::new(&object, &options.mu, options.cone, kind))
        .transpose()
        .map_err(|e| -> CliError { e.to_string().into() })?;
    // The float planner's boxes meet the faces only to its tolerance, so the value bound
    // (proved for exact regions) is not used for it: --float --top plans every quadruple.
    let best_first = args.top.filter(|_| args.shard.is_none() && !args.float);

    // A full run's quadruples (and a refusal of too many) before anything is written.
    let full_run = match (best_first, &directions) {
        (Some(_), _) => None,
        (None, Some(directions)) if total >= candidates::FILTER_FROM_QUADRUPLES => Some(
            candidates::shard_candidates(directions, &shard, FULL_RUN_QUADRUPLES).map_err(
                |found| too_many_for_a_full_run(u128::from(found), true, &shard, args.top),
            )?,
        ),
        _ => {
            let (i, m) = (u128::from(shard.index), u128::from(shard.count));
            let in_shard = (total + m - 1 - i) / m;
            if in_shard > u128::from(FULL_RUN_QUADRUPLES) {
                return Err(too_many_for_a_full_run(in_shard, false, &shard, args.top));
            }
            None
        }
    };
    let mut existing = None;
    if let Some(dir) = &args.out {
        store::prepare(dir, &manifest)?;
        if args.resume {
            let removed = store::remove_stale_temporaries(dir)?;
            if removed > 0 && !args.quiet {
                eprintln!("plan: removed {removed} temporary files of an interrupted run");
            }
            // Read once, bound to this run and decided again from the object (`plan::audit`).
            existing = Some(store::resumable_records(dir, &manifest, &object)?);
        }
    }
    let settings = RunSettings {
        dir: args.out.as_deref(),
        existing: existing.as_ref(),
        manifest: Some(&manifest),
        shard,
        threads: args.threads,
        progress: !args.quiet,
        interrupt,
    };
    let plan_one = |index: u64, faces: [usize; 4]| {
        if args.float {
            plan_quadruple_float(&object, index, faces, &options, DEFAULT_TOLERANCE)
        } else {
            plan_quadruple(&object, index, faces, &options)
        }
    };

    if !args.quiet {
        // With the candidate filter the estimate counts P3 quadruples on a sample; without
        // it (tilted sub-pyramids) every quadruple's P3 stage is timed on a few.
        match &directions {
            Some(directions) => eprint!(
                "{}",
                up_front(object.faces.len(), total, directions, best_first, &options)
            ),
            None => eprintln!(
                "{}",
                announcement(&object, &options, &manifest, shard, args.threads)
            ),
        }
    }
    let mut coverage = Coverage::default();
    let output = match (best_first, &directions) {
        (Some(k), _) => {
            let (output, summary) = run_best_first(
                &object,
                &options.weights,
                directions.as_ref(),
                &selection,
                k,
                &settings,
                plan_one,
            )?;
            coverage.filtered = summary.filtered;
            coverage.best_first = Some(summary);
            output
        }
        (None, Some(_)) if total >= candidates::FILTER_FROM_QUADRUPLES => {
            let todo = full_run.unwrap_or_default();
            let count = todo.len() as u64;
            // This shard's quadruples (indices i mod count), less its candidates.
            let (i, m) = (u128::from(shard.index), u128::from(shard.count));
            let in_shard = (total + m - 1 - i) / m;
            coverage.filtered = (in_shard - u128::from(count)) as u64;
            run_list(todo.into_iter(), count, &settings, plan_one)?
        }
        _ => run_quadruples(object.faces.len(), &settings, plan_one)?,
    };
    if let Some(interrupt) = interrupt {
        interrupt.planning_done();
    }
    if args.timings {
        eprint!("{}", timings(&output));
    }
    if let Some(signal) = output.interrupted {
        return Ok(finish_interrupted(
            &manifest,
            &output.records,
            &object,
            &selection,
            args.out.as_deref(),
            signal,
        )?);
    }
    let file = ObjectFile {
        object: &object,
        path: &args.object,
        bytes: &bytes,
    };
    let result = thread_pool(args.threads)?.install(|| {
        finish(
            &manifest,
            &output.records,
            &file,
            &selection,
            &coverage,
            args.out.as_deref(),
        )
    })?;
    Ok(result)
}

/// The refusal of a full run (or shard) of more than [`FULL_RUN_QUADRUPLES`] quadruples:
/// `count` of them (`candidates`: at least, counted until past the limit); `top` when
/// `--top` was given with `--float` or `--shard` (which plan every quadruple).
fn too_many_for_a_full_run(
    count: u128,
    candidates: bool,
    shard: &Shard,
    top: Option<usize>,
) -> CliError {
    let what = if candidates {
        format!("more than {FULL_RUN_QUADRUPLES} candidate quadruples (at least {count})")
    } else {
        format!("{count} quadruples")
    };
    let part = if shard.count > 1 {
        format!("shard {}/{}", shard.index, shard.count)
    } else {
        "a full run".to_string()
    };
    let days = count.div_ceil(4 * 86_400);
    let advice = match top {
        Some(k) => format!(
            "--top {k} with --float or --shard plans every quadruple of the run or shard and \
             keeps the best {k}; the best-first search (the first {k} regions of a full run, \
             usually far sooner) runs with neither"
        ),
        None => format!(
            "Use --top K (best first: the first K regions of a full run, usually far sooner), \
             or split the run with --shard i/n, n large enough that each shard has at most \
             {FULL_RUN_QUADRUPLES}"
        ),
    };
    format!(
        "{part} would plan {what}: at about 0.25 s each, about {days} days of CPU or more, \
         with every record held in memory until the ranking; plan plans at most \
         {FULL_RUN_QUADRUPLES} in one run. {advice}"
    )
    .into()
}

/// The line printed before a run: faces, quadruples (of the shard), and an estimate from the
/// P3 stage (the test, and where it fails the largest mu' or tilted pyramids) timed on up
/// to 32 quadruples, for at most about a second.
fn announcement(
    object: &crate::grasp::Object,
    options: &PlanOptions,
    manifest: &Manifest,
    shard: Shard,
    threads: Option<usize>,
) -> String {
    let in_shard = manifest
        .quadruples
        .saturating_sub(shard.index)
        .div_ceil(shard.count);
    let mut text = format!(
        "plan: {} faces, {} quadruples",
        manifest.faces, manifest.quadruples
    );
    if shard.count > 1 {
        let _ = write!(
            text,
            ", {in_shard} in shard {}/{}",
            shard.index, shard.count
        );
    }
    let count = usize::try_from(in_shard.min(32)).unwrap_or(32);
    let sample = crate::plan::progress::sample_quadruples(object.faces.len(), count);
    let started = std::time::Instant::now();
    // At most about a second (tilted pyramids can take a tenth of a second a quadruple).
    let timed = sample
        .iter()
        .take_while(|_| started.elapsed() < std::time::Duration::from_secs(1))
        .filter(|faces| {
            crate::plan::pipeline::plan_quadruple_p3(object, 0, **faces, options).is_ok()
        })
        .count();
    if timed > 0 {
        let threads = threads.unwrap_or_else(rayon::current_num_threads);
        let per = started.elapsed() / timed as u32;
        let _ = write!(
            text,
            "; {}",
            crate::plan::progress::estimate_line(in_shard, threads, per, timed)
        );
    }
    text
}

/// Hundredths of a CPU second a P3 quadruple takes to plan (16 patterns, projections,
/// region LPs), measured on an idle machine: 0.13 s on the 80-face icosphere at mu = 1/4,
/// 0.29 s on the perturbed icosahedron at mu = 1/8; for the estimate only.
const CENTISECONDS_PER_P3_QUADRUPLE: u128 = 25;

/// Above this estimated CPU time (seconds) a full run is called too large and `--top` is
/// suggested.
const FULL_RUN_SECONDS: u128 = 3600;

/// Quadruples sampled for the estimate.
const SAMPLE: usize = 4096;

/// What is printed before a run: the number of quadruples and an estimate of the P3 ones
/// (the filter's exact P3 on a fixed sample), and for a full run too large, the advice to
/// use `--top`. Nothing in it is proportional to the number of quadruples.
fn up_front(
    faces: usize,
    total: u128,
    directions: &candidates::Directions,
    top: Option<usize>,
    options: &PlanOptions,
) -> String {
    let mut out = format!("plan: {faces} faces, {total} quadruples");
    let sample = candidates::sample_quadruples(faces, SAMPLE.min(total as usize));
    let passing = sample.iter().filter(|&&q| directions.passes(q)).count() as u128;
    let estimate = passing * total / (sample.len().max(1) as u128);
    let seconds = estimate * CENTISECONDS_PER_P3_QUADRUPLE / 100;
    let mu = options.mu.to_short();
    let which = match options.pyramids {
        PyramidMode::Full => format!("pass P3 at mu = {mu}"),
        PyramidMode::Shrunk => {
            format!("can pass P3 at some mu' <= {mu} (their normals positively span R^3)")
        }
        PyramidMode::Best | PyramidMode::Tilted => format!(
            "are candidates (directions inside the cones of mu = {mu} can positively span R^3)"
        ),
    };
    let _ = writeln!(
        out,
        "; about {estimate} {which} ({passing} of a sample of {}); a full run would take about \
         {seconds} s of CPU (at {} s each; more with many-digit coordinates)",
        sample.len(),
        Q::new(CENTISECONDS_PER_P3_QUADRUPLE as i64, 100)
            .map_or_else(String::new, |q| q.to_decimal(2)),
    );
    if let Some(k) = top {
        let _ = writeln!(
            out,
            "--top {k}: quadruples are planned in decreasing order of a bound of their value, \
             stopping when no quadruple left can rank among the best {k}: usually far sooner \
             than a full run, by how much depends on how close the bound comes to the values"
        );
    } else if seconds > FULL_RUN_SECONDS {
        let _ = writeln!(
            out,
            "this is too large for a full run (about {} h of CPU): try --top 10, which plans \
             the quadruples best first and stops when no other can rank higher",
            seconds / 3600
        );
    }
    out
}

/// The paper's Table 3 for this run: per planned sign pattern, rows of P_s, facets of Q_s,
/// rows of the region LP, and times; then totals.
pub fn timings(output: &RunOutput) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{:>8}  {:<5} {:>8} {:>7} {:>9} {:>12} {:>12}",
        "quadr.", "signs", "P_s rows", "facets", "LP rows", "project (s)", "region LP (s)"
    );
    let mut projection = Duration::ZERO;
    let mut region = Duration::ZERO;
    for (index, stats) in &output.stats {
        for s in stats {
            projection += s.projection;
            region += s.region_lp;
            if s.facets == 0 {
                continue;
            }
            let _ = writeln!(
                out,
                "{:>8}  {:<5} {:>8} {:>7} {:>9} {:>12.4} {:>12.4}",
                index,
                crate::plan::record::signs_text(&s.signs),
                s.polytope_rows,
                s.facets,
                s.vertex_rows,
                s.projection.as_secs_f64(),
                s.region_lp.as_secs_f64()
            );
        }
    }
    let _ = writeln!(
        out,
        "total: {:.3} s ({:.3} s projection, {:.3} s region LPs), {} quadruples computed, {} resumed",
        output.elapsed.as_secs_f64(),
        projection.as_secs_f64(),
        region.as_secs_f64(),
        output.stats.len(),
        output.resumed
    );
    out
}
