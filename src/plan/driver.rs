//! Running a plan for real: the quadruples of one shard in parallel (rayon), records
//! committed to the directory's database in batches as they finish, `--resume` skipping
//! finished ones, progress on stderr (`progress`), a clean stop on SIGINT or SIGTERM
//! (`interrupt`). Records are collected and sorted by index, so the result does not depend
//! on the number of threads or the order in which quadruples finish.

use super::interrupt::Interrupt;
use super::pipeline::{PatternStats, PlanError, QuadrupleOutput};
use super::progress::{Counts, Progress};
use super::quadruples::{quadruples, Shard};
use super::record::{PatternOutcome, QuadrupleRecord};
use super::store::{self, Manifest, RecordWriter, StoreError};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::fmt;
use std::path::Path;
use std::sync::Mutex;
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
    /// Report progress on stderr (a bar on a terminal, else a line every few seconds).
    pub progress: bool,
    /// Stop early when this is set (no new quadruple is started).
    pub interrupt: Option<&'a Interrupt>,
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
    /// The signal that stopped the run before every quadruple of the shard was planned.
    pub interrupted: Option<i32>,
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
    let started = Instant::now();
    let mut existing = match (settings.resume, settings.dir, settings.manifest) {
        (true, Some(dir), Some(manifest)) => store::resumable_records(dir, manifest)?,
        _ => BTreeMap::new(),
    };
    existing.retain(|index, _| settings.shard.contains(*index));
    let todo: Vec<(u64, [usize; 4])> = quadruples(face_count)
        .into_iter()
        .enumerate()
        .map(|(i, q)| (i as u64, q))
        .filter(|(i, _)| settings.shard.contains(*i) && !existing.contains_key(i))
        .collect();
    let writer = settings
        .dir
        .map(RecordWriter::open)
        .transpose()?
        .map(Mutex::new);
    let resumed = existing.len() as u64;
    let progress = Progress::start(
        Counts {
            done: resumed,
            total: resumed + todo.len() as u64,
            resumed,
            regions: existing.values().map(region_count).sum(),
        },
        settings.progress,
    );
    let stopped = || settings.interrupt.is_some_and(Interrupt::requested);
    let pool = thread_pool(settings.threads)?;
    type Done = Option<(u64, QuadrupleOutput)>;
    let results: Vec<Result<Done, RunError>> = pool.install(|| {
        todo.par_iter()
            .map(|&(index, faces)| {
                if stopped() {
                    return Ok(None);
                }
                let output = plan_one(index, faces).map_err(|error| RunError::Plan {
                    quadruple: index,
                    error,
                })?;
                if let Some(writer) = &writer {
                    let mut writer = writer.lock().unwrap_or_else(|e| e.into_inner());
                    writer.push(&output.record)?;
                }
                progress.record(region_count(&output.record));
                Ok(Some((index, output)))
            })
            .collect()
    });
    progress.finish();
    // Whatever happened to other quadruples, the finished ones are kept.
    if let Some(writer) = writer {
        writer
            .into_inner()
            .unwrap_or_else(|e| e.into_inner())
            .commit()?;
    }
    let mut output = RunOutput {
        records: existing,
        stats: BTreeMap::new(),
        resumed,
        elapsed: Duration::ZERO,
        interrupted: None,
    };
    let mut skipped = false;
    for result in results {
        match result? {
            Some((index, done)) => {
                output.stats.insert(index, done.stats);
                output.records.insert(index, done.record);
            }
            None => skipped = true,
        }
    }
    if skipped {
        output.interrupted = settings.interrupt.and_then(Interrupt::signal);
    }
    output.elapsed = started.elapsed();
    Ok(output)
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
            interrupt: None,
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
