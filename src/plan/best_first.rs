//! `--top K` as a best-first search: quadruples planned in decreasing order of an upper
//! bound of their value, stopping once the K-th best certified value exceeds every bound
//! left, so the result is the first K of a full run.
//!
//! The bounds (`value_bound`, claim and proof there). A quadruple's value is at most
//! `w_u umax(f)` for each of its faces `f` (`umax` the largest square the face holds along
//! its axes), and at most its own bound, which adds what the rectangles' centres, confined
//! to the faces eroded by the shortest side, leave of the centring distance. On meshes of
//! nearly equal faces (spheres) the face sizes cannot separate quadruples, but the centring
//! term can: it is the value's main variation there.
//!
//! The order. Faces are sorted by `umax` (largest first, then index); level `t` holds the
//! quadruples whose weakest face is the `t`-th, all bounded by its cap `w_u umax(t)`. A level
//! is generated (through the candidate filter when it is sound) only when no pending
//! quadruple's bound reaches the cap of the level; its candidates go to a queue ordered by
//! their bounds, and batches are planned from the top of the queue. The search stops when
//! the K-th best kept value is strictly above both the best pending bound and the next cap:
//! every quadruple not planned has value at most that, so it ranks after the K-th (ties
//! cannot reorder, as the inequality is strict). Pending quadruples whose bound is below the
//! K-th best value are dropped.

use super::candidates::{Directions, TripleTable};
use super::driver::{run_list, RunError, RunOutput, RunSettings};
use super::interrupt::Interrupt;
use super::pipeline::{PlanError, QuadrupleOutput};
use super::quadruples::{quadruple_count, quadruple_index};
use super::record::PatternOutcome;
use super::value_bound::ValueBounds;
use crate::grasp::Object;
use crate::num::Q;
use crate::regions::box_lp::Weights;
use crate::regions::ranking::Selection;
use serde::{Deserialize, Serialize};
use std::cmp::Reverse;
use std::collections::{BTreeMap, BinaryHeap};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Condvar, Mutex};
use std::time::{Duration, Instant};

/// At least this many quadruples (or 8 per worker thread) are planned between two checks of
/// the stopping rule.
const BATCH: usize = 32;

/// What the search's progress lines report, updated by the search as it goes and printed
/// by a ticker thread every `progress::line_interval()` (5 s unless set), so that lines come
/// on time however long a batch of quadruples takes.
#[derive(Default)]
struct SearchStatus {
    /// Quadruples planned so far (counted as each finishes, within a batch too).
    finished: AtomicU64,
    /// The rest of the line: regions, level, pending, best bound left, K-th best.
    text: Mutex<String>,
    /// Set when the search ends; the ticker waits on `wake`.
    stopped: Mutex<bool>,
    wake: Condvar,
}

/// Stops the ticker when dropped.
struct StopOnDrop<'a>(&'a SearchStatus);

impl Drop for StopOnDrop<'_> {
    fn drop(&mut self) {
        self.0.stop();
    }
}

impl SearchStatus {
    fn set_text(&self, text: String) {
        *self.text.lock().unwrap_or_else(|e| e.into_inner()) = text;
    }

    fn stop(&self) {
        *self.stopped.lock().unwrap_or_else(|e| e.into_inner()) = true;
        self.wake.notify_all();
    }

    /// Prints the line every `interval` until [`SearchStatus::stop`].
    fn tick(&self, k: usize, started: Instant, interval: Duration) {
        let mut stopped = self.stopped.lock().unwrap_or_else(|e| e.into_inner());
        loop {
            let (guard, _) = self
                .wake
                .wait_timeout_while(stopped, interval, |stop| !*stop)
                .unwrap_or_else(|e| e.into_inner());
            stopped = guard;
            if *stopped {
                return;
            }
            eprintln!(
                "plan --top {k}: {} quadruples planned, {} ({:.0} s)",
                self.finished.load(Ordering::Relaxed),
                self.text.lock().unwrap_or_else(|e| e.into_inner()),
                started.elapsed().as_secs_f64()
            );
        }
    }
}

/// What the best-first search did, for the result.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct BestFirstSummary {
    pub top: usize,
    /// Quadruples planned or rejected by the candidate filter (`planned + filtered`).
    pub searched: u64,
    /// Quadruples planned exactly.
    pub planned: u64,
    /// Quadruples of the generated levels that the candidate filter rejected.
    pub filtered: u64,
    /// Quadruples of the generated levels that the filter kept (planned or skipped by
    /// their own bound).
    pub candidates: u64,
    /// Quadruples never planned because their bound (their level's cap or their own) is
    /// below the K-th best value (`searched + skipped_by_bound` is every quadruple).
    pub skipped_by_bound: u64,
    /// A bound, as a value, of every quadruple not planned (the largest of the bounds of
    /// those dropped below the K-th best, the pending ones' and the next level's cap), below
    /// the K-th best value; none when every quadruple was planned or filtered.
    #[serde(with = "super::record::q_option")]
    pub next_bound: Option<Q>,
}

/// The K-th best value among the regions of `records` that `selection` keeps (its
/// `min_side`), if there are K.
fn kth_value(
    records: &BTreeMap<u64, super::record::QuadrupleRecord>,
    selection: &Selection,
    k: usize,
) -> Option<Q> {
    let mut values: Vec<&Q> = records
        .values()
        .flat_map(|r| r.patterns.iter())
        .filter_map(|p| match &p.outcome {
            PatternOutcome::Region(region)
                if selection
                    .min_side
                    .as_ref()
                    .is_none_or(|min| &region.u >= min) =>
            {
                Some(&region.optimum)
            }
            _ => None,
        })
        .collect();
    if k == 0 || values.len() < k {
        return None;
    }
    values.sort_unstable_by(|a, b| b.cmp(a));
    Some(values[k - 1].clone())
}

/// One quadruple waiting in the queue: its bound (in `ValueBounds` units) first, then the
/// smaller index, so the queue's order is deterministic.
type Pending = (i128, Reverse<u64>, [usize; 4]);

/// Plans the best `k` regions of `object` best first: levels of decreasing cap, each
/// through `filter` when given (the candidate filter, sound for the plan's options), their
/// quadruples by decreasing bound, until the stopping rule of the module comment holds.
pub fn run_best_first<F>(
    object: &Object,
    weights: &Weights,
    filter: Option<&Directions>,
    selection: &Selection,
    k: usize,
    settings: &RunSettings<'_>,
    plan_one: F,
) -> Result<(RunOutput, BestFirstSummary), RunError>
where
    F: Fn(u64, [usize; 4]) -> Result<QuadrupleOutput, PlanError> + Sync,
{
    let started = Instant::now();
    let n = object.faces.len();
    let bounds = ValueBounds::new(object, &weights.wu, &weights.wv);
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&x, &y| bounds.face_cap(y).cmp(&bounds.face_cap(x)).then(x.cmp(&y)));
    let cap = |t: usize| (t < n).then(|| bounds.face_cap(order[t]));
    let mut table = filter.map(TripleTable::new);
    let mut output = RunOutput {
        records: BTreeMap::new(),
        stats: BTreeMap::new(),
        resumed: 0,
        elapsed: Default::default(),
        interrupted: None,
    };
    let quiet = RunSettings {
        progress: false,
        ..settings.clone()
    };
    let batch_size = BATCH.max(8 * rayon_threads(settings.threads));
    let mut queue: BinaryHeap<Pending> = BinaryHeap::new();
    let (mut generated, mut candidates, mut planned) = (0u64, 0u64, 0u64);
    // The K-th best value as a threshold in bound units (none until K regions are kept;
    // above every bound for K = 0, which needs no region).
    let mut kth: Option<i128> = (k == 0).then_some(i128::MAX);
    // The largest bound of a quadruple dropped for being below the K-th best value.
    let mut dropped: Option<i128> = None;
    let mut t = 0;
    let status = SearchStatus::default();
    let describe = |records: &BTreeMap<u64, super::record::QuadrupleRecord>,
                    queue: &BinaryHeap<Pending>,
                    t: usize| {
        format!(
            "{} regions, level {t} of {n} faces, {} pending, best bound left {}, {k}-th best {}",
            records.values().map(region_count).sum::<usize>(),
            queue.len(),
            queue
                .peek()
                .map_or("-".to_string(), |p| bounds.value(p.0).to_decimal(6)),
            kth_value(records, selection, k).map_or("-".to_string(), |v| v.to_decimal(6)),
        )
    };
    let counted = |index: u64, q: [usize; 4]| {
        let out = plan_one(index, q);
        status.finished.fetch_add(1, Ordering::Relaxed);
        out
    };
    let next_bound = std::thread::scope(|scope| {
        if settings.progress {
            let (status, interval) = (&status, super::progress::line_interval());
            scope.spawn(move || status.tick(k, started, interval));
        }
        let mut search = || -> Result<Option<Q>, RunError> {
            Ok(loop {
                let frontier = match (queue.peek().map(|p| p.0), cap(t)) {
                    (Some(a), Some(b)) => Some(a.max(b)),
                    (a, b) => a.or(b),
                };
                let Some(frontier) = frontier else {
                    break dropped.map(|b| bounds.value(b));
                };
                if kth.is_some_and(|kth| frontier < kth) {
                    break Some(bounds.value(frontier.max(dropped.unwrap_or(frontier))));
                }
                // Levels of quadruples the filter rejects plan nothing, so `run_list` would never
                // see the stop.
                if let Some(signal) = settings.interrupt.and_then(Interrupt::signal) {
                    output.interrupted = Some(signal);
                    break None;
                }
                if settings.progress {
                    status.set_text(describe(&output.records, &queue, t));
                }
                let level_first = match (queue.peek(), cap(t)) {
                    (Some(p), Some(c)) => p.0 < c,
                    (None, Some(_)) => true,
                    _ => false,
                };
                if level_first {
                    let level = match table.as_mut() {
                        Some(table) => table.add(order[t]),
                        None => level_quadruples(&order, t),
                    };
                    generated += level_size(t);
                    candidates += level.len() as u64;
                    for q in level {
                        let bound = bounds.quadruple_bound(&q);
                        if kth.is_none_or(|kth| bound >= kth) {
                            let index = quadruple_index(&q, n).unwrap_or(0) as u64;
                            queue.push((bound, Reverse(index), q));
                        } else {
                            dropped = dropped.max(Some(bound));
                        }
                    }
                    t += 1;
                    continue;
                }
                let mut batch = Vec::with_capacity(batch_size);
                while batch.len() < batch_size {
                    match queue.pop() {
                        Some((bound, _, _)) if kth.is_some_and(|kth| bound < kth) => {
                            dropped = dropped.max(Some(bound));
                            queue.clear(); // everything left is below the K-th best too
                        }
                        Some((_, Reverse(index), q)) => batch.push((index, q)),
                        None => break,
                    }
                }
                if batch.is_empty() {
                    continue;
                }
                if settings.progress {
                    // Pending without the batch about to be planned.
                    status.set_text(describe(&output.records, &queue, t));
                }
                planned += batch.len() as u64;
                let count = batch.len() as u64;
                let part = run_list(batch.into_iter(), count, &quiet, counted)?;
                output.records.extend(part.records);
                output.stats.extend(part.stats);
                output.resumed += part.resumed;
                // Quadruples taken from an earlier run count as planned, as in the summary.
                status.finished.fetch_add(part.resumed, Ordering::Relaxed);
                kth = kth_value(&output.records, selection, k).map(|v| bounds.threshold(&v));
                if part.interrupted.is_some() {
                    output.interrupted = part.interrupted;
                    break None;
                }
            })
        };
        // Stopped however the search ends, a panic included (else the scope would wait
        // for the ticker forever).
        let _stop = StopOnDrop(&status);
        search()
    })?;
    let total = quadruple_count(n).unwrap_or(0) as u64;
    let filtered = generated - candidates;
    output.elapsed = started.elapsed();
    Ok((
        output,
        BestFirstSummary {
            top: k,
            searched: planned + filtered,
            planned,
            filtered,
            candidates,
            skipped_by_bound: total - planned - filtered,
            next_bound,
        },
    ))
}

/// Regions in a record.
fn region_count(record: &super::record::QuadrupleRecord) -> usize {
    record
        .patterns
        .iter()
        .filter(|p| matches!(p.outcome, PatternOutcome::Region(_)))
        .count()
}

/// The number of worker threads `threads` stands for.
fn rayon_threads(threads: Option<usize>) -> usize {
    threads.unwrap_or_else(|| {
        std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
    })
}

/// `C(t, 3)`: the quadruples whose weakest face is at position `t`.
fn level_size(t: usize) -> u64 {
    let t = t as u64;
    if t < 3 {
        0
    } else {
        t * (t - 1) * (t - 2) / 6
    }
}

/// The quadruples whose last position in `order` is `t`, as faces (increasing).
fn level_quadruples(order: &[usize], t: usize) -> Vec<[usize; 4]> {
    let mut out = Vec::new();
    for a in 0..t {
        for b in a + 1..t {
            for c in b + 1..t {
                let mut q = [order[a], order[b], order[c], order[t]];
                q.sort_unstable();
                out.push(q);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn levels_cover_every_quadruple_once() {
        let order = vec![4, 0, 5, 2, 1, 3];
        let mut all: Vec<[usize; 4]> = (0..6).flat_map(|t| level_quadruples(&order, t)).collect();
        all.sort_unstable();
        assert_eq!(all, crate::plan::quadruples(6).collect::<Vec<_>>());
    }
}
