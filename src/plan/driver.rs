//! Running a plan for real: the quadruples of one shard in parallel (rayon), each record
//! written whole as soon as it is done, `--resume` skipping finished ones, a progress bar on
//! stderr. Records are collected and sorted by index, so the result does not depend on the
//! number of threads or the order in which quadruples finish.

use super::pipeline::{PatternStats, PlanError, QuadrupleOutput};
use super::quadruples::{quadruples, Shard};
use super::record::{PatternOutcome, QuadrupleRecord};
use super::store::{self, Manifest, StoreError};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::fmt;
use std::io::IsTerminal;
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

/// How to run.
#[derive(Clone, Debug)]
pub struct RunSettings<'a> {
    /// Where records are written (none: in memory only).
    pub dir: Option<&'a Path>,
    /// Skip quadruples whose record is already in `dir`.
    pub resume: bool,
    /// What the run plans: records found with `resume` are checked against it.
    pub manifest: Option<&'a Manifest>,
    pub shard: Shard,
    /// Worker threads (none: all cores).
    pub threads: Option<usize>,
    /// Show the progress bar (it is hidden anyway when stderr is not a terminal).
    pub progress: bool,
}

/// What a run produced.
#[derive(Clone, Debug)]
pub struct RunOutput {
    /// The records of this shard, by quadruple index.
    pub records: BTreeMap<u64, QuadrupleRecord>,
    /// Statistics of the quadruples computed in this run (not of resumed ones).
    pub stats: BTreeMap<u64, Vec<PatternStats>>,
    /// Quadruples taken from existing records.
    pub resumed: u64,
    pub elapsed: Duration,
}

/// Why a run stopped.
#[derive(Debug)]
pub enum RunError {
    Plan { quadruple: u64, error: PlanError },
    Store(StoreError),
    Threads(String),
}

impl fmt::Display for RunError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RunError::Plan { quadruple, error } => write!(f, "quadruple {quadruple}: {error}"),
            RunError::Store(e) => write!(f, "{e}"),
            RunError::Threads(e) => write!(f, "cannot start the worker threads: {e}"),
        }
    }
}

impl std::error::Error for RunError {}

impl From<StoreError> for RunError {
    fn from(e: StoreError) -> RunError {
        RunError::Store(e)
    }
}

/// The regions in a record.
fn region_count(record: &QuadrupleRecord) -> u64 {
    record
        .patterns
        .iter()
        .filter(|p| matches!(p.outcome, PatternOutcome::Region(_)))
        .count() as u64
}

/// A pool of `threads` worker threads (none: all cores). Every parallel stage of a run
/// (quadruples, sign patterns, proofs) runs inside one, so `--threads` bounds all of them.
pub fn thread_pool(threads: Option<usize>) -> Result<rayon::ThreadPool, RunError> {
    let mut builder = rayon::ThreadPoolBuilder::new();
    if let Some(n) = threads {
        builder = builder.num_threads(n);
    }
    builder
        .build()
        .map_err(|e| RunError::Threads(e.to_string()))
}

/// Plans every quadruple of the shard among `face_count` faces with `plan_one`.
pub fn run_quadruples<F>(
    face_count: usize,
    settings: &RunSettings<'_>,
    plan_one: F,
) -> Result<RunOutput, RunError>
where
    F: Fn(u64, [usize; 4]) -> Result<QuadrupleOutput, PlanError> + Sync,
{
    let total = super::quadruples::quadruple_count(face_count).unwrap_or(0);
    let share = (total as u64).div_ceil(settings.shard.count);
    let todo = quadruples(face_count)
        .enumerate()
        .map(|(i, q)| (i as u64, q))
        .filter(|(i, _)| settings.shard.contains(*i));
    run_list(todo, share, settings, plan_one)
}

/// Plans the quadruples `todo` (index and faces; `total` of them, for the progress bar)
/// with `plan_one`, streamed: only the records are kept.
pub fn run_list<I, F>(
    todo: I,
    total: u64,
    settings: &RunSettings<'_>,
    plan_one: F,
) -> Result<RunOutput, RunError>
where
    I: Iterator<Item = (u64, [usize; 4])> + Send,
    F: Fn(u64, [usize; 4]) -> Result<QuadrupleOutput, PlanError> + Sync,
{
    let started = Instant::now();
    let bar = progress_bar(total, settings.progress);
    let regions = AtomicU64::new(0);
    let pool = thread_pool(settings.threads)?;
    type Done = (u64, QuadrupleRecord, Option<Vec<PatternStats>>);
    let results: Vec<Result<Done, RunError>> = pool.install(|| {
        todo.par_bridge()
            .map(|(index, faces)| {
                let existing = match (settings.resume, settings.dir, settings.manifest) {
                    (true, Some(dir), Some(manifest)) => store::read_record(dir, index, manifest)?,
                    _ => None,
                };
                let done = match existing {
                    Some(record) => (index, record, None),
                    None => {
                        let output = plan_one(index, faces).map_err(|error| RunError::Plan {
                            quadruple: index,
                            error,
                        })?;
                        if let Some(dir) = settings.dir {
                            store::write_record(dir, &output.record)?;
                        }
                        (index, output.record, Some(output.stats))
                    }
                };
                let found = regions.fetch_add(region_count(&done.1), Ordering::Relaxed)
                    + region_count(&done.1);
                bar.set_message(format!("{found} regions"));
                bar.inc(1);
                Ok(done)
            })
            .collect()
    });
    bar.finish_and_clear();
    let mut output = RunOutput {
        records: BTreeMap::new(),
        stats: BTreeMap::new(),
        resumed: 0,
        elapsed: Duration::ZERO,
    };
    for result in results {
        let (index, record, stats) = result?;
        match stats {
            Some(stats) => {
                output.stats.insert(index, stats);
            }
            None => output.resumed += 1,
        }
        output.records.insert(index, record);
    }
    output.elapsed = started.elapsed();
    Ok(output)
}

/// A progress bar on stderr, hidden when asked or when stderr is not a terminal.
fn progress_bar(total: u64, show: bool) -> ProgressBar {
    if !show || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
    if let Ok(style) =
        ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} quadruples, {msg}")
    {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::record::P3Record;

    fn fake(index: u64, faces: [usize; 4]) -> Result<QuadrupleOutput, PlanError> {
        Ok(QuadrupleOutput {
            record: QuadrupleRecord {
                index,
                faces,
                p3: P3Record::Fails {
                    largest_mu: None,
                    reason: format!("{}", faces.iter().sum::<usize>()),
                    tilt: None,
                },
                patterns: Vec::new(),
            },
            stats: Vec::new(),
        })
    }

    fn settings(shard: Shard, threads: usize) -> RunSettings<'static> {
        RunSettings {
            dir: None,
            resume: false,
            manifest: None,
            shard,
            threads: Some(threads),
            progress: false,
        }
    }

    #[test]
    fn thread_count_does_not_change_the_records() {
        let one = run_quadruples(9, &settings(Shard::all(), 1), fake).unwrap();
        let two = run_quadruples(9, &settings(Shard::all(), 2), fake).unwrap();
        assert_eq!(one.records.len(), 126);
        assert_eq!(one.records, two.records);
    }

    #[test]
    fn shards_together_are_the_whole_run() {
        let whole = run_quadruples(8, &settings(Shard::all(), 2), fake).unwrap();
        let mut union = BTreeMap::new();
        for index in 0..3 {
            let part = run_quadruples(8, &settings(Shard { index, count: 3 }, 2), fake).unwrap();
            union.extend(part.records);
        }
        assert_eq!(union, whole.records);
    }
}
