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

/// The most quadruples one full run (or shard) plans: every record is held in memory until
/// the ranking, and at a quarter of a second each a million take about three days of CPU.
/// Beyond, `plan` refuses and names `--top` and `--shard` (a shard of a million or fewer).
pub const FULL_RUN_QUADRUPLES: u64 = 1_000_000;

/// How to run.
#[derive(Clone, Debug)]
pub struct RunSettings<'a> {
    /// Where records are written (none: in memory only).
    pub dir: Option<&'a Path>,
    /// The records already in `dir` whose quadruples are skipped (`--resume`), read and
    /// decided again from the object by the caller (`store::resumable_records`).
    pub existing: Option<&'a BTreeMap<u64, QuadrupleRecord>>,
    /// What the run plans: the database of `dir` is bound to it.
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

/// Plans every quadruple of the shard among `face_count` faces with `plan_one`, streamed.
pub fn run_quadruples<F>(
    face_count: usize,
    settings: &RunSettings<'_>,
    plan_one: F,
) -> Result<RunOutput, RunError>
where
    F: Fn(u64, [usize; 4]) -> Result<QuadrupleOutput, PlanError> + Sync,
{
    let total = super::quadruples::quadruple_count(face_count).unwrap_or(0);
    let (index, count) = (
        u128::from(settings.shard.index),
        u128::from(settings.shard.count),
    );
    let share = (total + count - 1).saturating_sub(index) / count;
    let todo = quadruples(face_count)
        .enumerate()
        .map(|(i, q)| (i as u64, q))
        .filter(|(i, _)| settings.shard.contains(*i));
    run_list(todo, share as u64, settings, plan_one)
}

/// Plans the quadruples `todo` (index and faces, `total` of them, for the progress line)
/// with `plan_one`, streamed: only the records are kept. The `existing` records (of the
/// shard) are kept and their quadruples skipped.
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
    let mut existing: BTreeMap<u64, QuadrupleRecord> = settings
        .existing
        .map(|records| {
            records
                .iter()
                .filter(|(index, _)| settings.shard.contains(**index))
                .map(|(index, record)| (*index, record.clone()))
                .collect()
        })
        .unwrap_or_default();
    let writer = match (settings.dir, settings.manifest) {
        (Some(dir), Some(manifest)) => Some(Mutex::new(RecordWriter::open(dir, manifest)?)),
        (Some(dir), None) => {
            return Err(RunError::Store(StoreError::Invalid {
                path: store::records_path(dir),
                message: "no manifest to bind the records database to".to_string(),
            }))
        }
        (None, _) => None,
    };
    let resumed = existing.len() as u64;
    let progress = Progress::start(
        Counts {
            done: resumed,
            total: total.max(resumed),
            resumed,
            regions: existing.values().map(region_count).sum(),
        },
        settings.progress,
    );
    let stopped = || settings.interrupt.is_some_and(Interrupt::requested);
    // The existing records of quadruples in `todo` (a list may be a part of the shard).
    let reused = Mutex::new(Vec::new());
    let pool = thread_pool(settings.threads)?;
    type Done = Option<(u64, QuadrupleOutput)>;
    let results: Vec<Result<Done, RunError>> = pool.install(|| {
        todo.filter(|(i, _)| {
            let known = existing.contains_key(i);
            if known {
                reused.lock().unwrap_or_else(|e| e.into_inner()).push(*i);
            }
            !known
        })
        .par_bridge()
        .map(|(index, faces)| {
            // Once a stop is asked for, every finished record is committed at once: the
            // process may end at the grace without waiting for the quadruples in flight.
            if stopped() {
                if let Some(writer) = &writer {
                    writer.lock().unwrap_or_else(|e| e.into_inner()).commit()?;
                }
                return Ok(None);
            }
            let output = plan_one(index, faces).map_err(|error| RunError::Plan {
                quadruple: index,
                error,
            })?;
            if let Some(writer) = &writer {
                let mut writer = writer.lock().unwrap_or_else(|e| e.into_inner());
                writer.push(&output.record)?;
                if stopped() {
                    writer.commit()?;
                }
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
    let reused: std::collections::BTreeSet<u64> = reused
        .into_inner()
        .unwrap_or_else(|e| e.into_inner())
        .into_iter()
        .collect();
    existing.retain(|index, _| reused.contains(index));
    let mut output = RunOutput {
        resumed: existing.len() as u64,
        records: existing,
        stats: BTreeMap::new(),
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
            existing: None,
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
