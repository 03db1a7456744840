//! What a user sees of a running plan on stderr: the number of quadruples and an estimate up
//! front, then progress (done/total, regions, rate, ETA): a bar on a terminal, a line every
//! few seconds otherwise (a log file, a batch scheduler's output).

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Condvar, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

/// Seconds between two progress lines when stderr is not a terminal.
pub const LINE_INTERVAL: Duration = Duration::from_secs(5);

/// The environment variable that sets another interval between progress lines (seconds).
pub const INTERVAL_VARIABLE: &str = "CERTIFY_GRASP_PROGRESS_SECONDS";

/// The interval between progress lines: [`INTERVAL_VARIABLE`] if it holds a whole number of
/// seconds from 1 to 3600, else [`LINE_INTERVAL`].
pub fn line_interval() -> Duration {
    std::env::var(INTERVAL_VARIABLE)
        .ok()
        .and_then(|text| text.trim().parse::<u64>().ok())
        .filter(|s| (1..=3600).contains(s))
        .map_or(LINE_INTERVAL, Duration::from_secs)
}

/// A duration as `1h 02m`, `3m 05s` or `12s`.
pub fn duration_text(d: Duration) -> String {
    let s = d.as_secs();
    if s >= 3600 {
        format!("{}h {:02}m", s / 3600, s % 3600 / 60)
    } else if s >= 60 {
        format!("{}m {:02}s", s / 60, s % 60)
    } else {
        format!("{s}s")
    }
}

/// The counts a progress line reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Counts {
    /// Quadruples of the run with a record (resumed ones included).
    pub done: u64,
    /// Quadruples of the run (this shard).
    pub total: u64,
    /// Of `done`, those taken from an earlier run.
    pub resumed: u64,
    /// Regions found so far.
    pub regions: u64,
}

/// The progress line: `1234/15000 quadruples (8.2%), 3 regions, 41.2 quadruples/s, ETA 5m 34s`
/// (rate and ETA from the quadruples computed in this run, over `elapsed`).
pub fn line(counts: Counts, elapsed: Duration) -> String {
    let Counts {
        done,
        total,
        resumed,
        regions,
    } = counts;
    // Integers only: tenths of a percent, tenths of a quadruple per second.
    let permille = if total == 0 {
        1000
    } else {
        u128::from(done) * 1000 / u128::from(total)
    };
    let computed = u128::from(done.saturating_sub(resumed));
    let millis = elapsed.as_millis();
    let mut text = format!(
        "{done}/{total} quadruples ({}.{}%), {regions} regions",
        permille / 10,
        permille % 10
    );
    if computed > 0 && millis > 0 {
        let rate = computed * 10_000 / millis;
        let left = u128::from(total.saturating_sub(done)) * millis / computed / 1000;
        text.push_str(&format!(
            ", {}.{} quadruples/s, ETA {}",
            rate / 10,
            rate % 10,
            duration_text(Duration::from_secs(u64::try_from(left).unwrap_or(u64::MAX)))
        ));
    } else {
        text.push_str(", ETA unknown");
    }
    text
}

/// SplitMix64: a fixed, well-mixed sequence of 64-bit numbers from a counter.
fn splitmix64(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// `count` quadruples of `faces` faces (at least 4) drawn pseudo-randomly, the same each
/// time: the sample that the up-front estimate times (uniform, so that its mean cost is
/// the mean over all quadruples).
pub fn sample_quadruples(faces: usize, count: usize) -> Vec<[usize; 4]> {
    if faces < 4 {
        return Vec::new();
    }
    let mut draw = (0u64..).map(splitmix64);
    (0..count)
        .map(|_| {
            let mut q: Vec<usize> = Vec::with_capacity(4);
            while q.len() < 4 {
                let face = (draw.next().unwrap_or(0) % faces as u64) as usize;
                if !q.contains(&face) {
                    q.push(face);
                }
            }
            q.sort_unstable();
            [q[0], q[1], q[2], q[3]]
        })
        .collect()
}

/// `n thread` or `n threads`.
fn threads_text(n: usize) -> String {
    if n == 1 {
        "1 thread".to_string()
    } else {
        format!("{n} threads")
    }
}

/// The up-front estimate: `quadruples` to plan on `threads` threads, the P3 stage timed on
/// a sample (`per_quadruple`, its mean, over `sampled` quadruples).
pub fn estimate_line(
    quadruples: u64,
    threads: usize,
    per_quadruple: Duration,
    sampled: usize,
) -> String {
    let micros = per_quadruple.as_micros();
    let seconds = micros * u128::from(quadruples) / threads.max(1) as u128 / 1_000_000;
    format!(
        "the P3 stage takes {}.{} ms a quadruple ({sampled} sampled): at least {} on {}, more \
         for each quadruple that passes P3",
        micros / 1000,
        micros % 1000 / 100,
        duration_text(Duration::from_secs(
            u64::try_from(seconds).unwrap_or(u64::MAX)
        )),
        threads_text(threads)
    )
}

/// Tells the ticker thread to stop: a flag and the condition variable it waits on.
type StopSignal = Arc<(Mutex<bool>, Condvar)>;

/// Progress of a run, updated by the workers as quadruples finish.
pub struct Progress {
    counts: Arc<Shared>,
    bar: ProgressBar,
    ticker: Option<(JoinHandle<()>, StopSignal)>,
}

struct Shared {
    done: AtomicU64,
    regions: AtomicU64,
    total: u64,
    resumed: u64,
    started: Instant,
}

impl Shared {
    fn counts(&self) -> Counts {
        Counts {
            done: self.done.load(Ordering::Relaxed),
            total: self.total,
            resumed: self.resumed,
            regions: self.regions.load(Ordering::Relaxed),
        }
    }
}

impl Progress {
    /// Starts reporting a run of `total` quadruples of which `resumed` (holding `regions`
    /// regions) are done already. Hidden unless `show`; a bar on a terminal, else a line
    /// every few seconds.
    pub fn start(counts: Counts, show: bool) -> Progress {
        let shared = Arc::new(Shared {
            done: AtomicU64::new(counts.done),
            regions: AtomicU64::new(counts.regions),
            total: counts.total,
            resumed: counts.resumed,
            started: Instant::now(),
        });
        let terminal = std::io::stderr().is_terminal();
        let bar = if show && terminal {
            bar(counts)
        } else {
            ProgressBar::hidden()
        };
        let ticker = (show && !terminal).then(|| ticker(Arc::clone(&shared), line_interval()));
        Progress {
            counts: shared,
            bar,
            ticker,
        }
    }

    /// One more quadruple done, with `regions` regions.
    pub fn record(&self, regions: u64) {
        let found = self.counts.regions.fetch_add(regions, Ordering::Relaxed) + regions;
        let done = self.counts.done.fetch_add(1, Ordering::Relaxed) + 1;
        if !self.bar.is_hidden() {
            let computed = u128::from(done.saturating_sub(self.counts.resumed));
            let millis = self.counts.started.elapsed().as_millis().max(1);
            let rate = computed * 10_000 / millis;
            self.bar.set_message(format!(
                "{found} regions, {}.{} quadruples/s",
                rate / 10,
                rate % 10
            ));
            self.bar.inc(1);
        }
    }

    /// The counts so far.
    pub fn counts(&self) -> Counts {
        self.counts.counts()
    }

    /// Stops reporting (the ticker thread ends, the bar is cleared).
    pub fn finish(self) {
        self.bar.finish_and_clear();
        if let Some((handle, stop)) = self.ticker {
            let (flag, wake) = &*stop;
            *flag.lock().unwrap_or_else(|e| e.into_inner()) = true;
            wake.notify_all();
            let _ = handle.join();
        }
    }
}

/// A progress bar on stderr.
fn bar(counts: Counts) -> ProgressBar {
    let bar = ProgressBar::with_draw_target(Some(counts.total), ProgressDrawTarget::stderr());
    if let Ok(style) = ProgressStyle::with_template(
        "{elapsed_precise} [{bar:40}] {pos}/{len} quadruples, {msg}, ETA {eta}",
    ) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.set_position(counts.done);
    bar.set_message(format!("{} regions", counts.regions));
    bar.reset_eta();
    bar
}

/// A thread printing the progress line every `interval` until told to stop.
fn ticker(shared: Arc<Shared>, interval: Duration) -> (JoinHandle<()>, StopSignal) {
    let stop = Arc::new((Mutex::new(false), Condvar::new()));
    let theirs = Arc::clone(&stop);
    let handle = std::thread::spawn(move || {
        let (flag, wake) = &*theirs;
        let mut stopped = flag.lock().unwrap_or_else(|e| e.into_inner());
        loop {
            let (guard, _) = wake
                .wait_timeout_while(stopped, interval, |stop| !*stop)
                .unwrap_or_else(|e| e.into_inner());
            stopped = guard;
            if *stopped {
                return;
            }
            eprintln!("plan: {}", line(shared.counts(), shared.started.elapsed()));
        }
    });
    (handle, stop)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_are_quadruples_of_the_object() {
        for faces in [4, 5, 8, 80, 992] {
            let sample = sample_quadruples(faces, 32);
            assert_eq!(sample.len(), 32);
            for q in &sample {
                assert!(q.windows(2).all(|w| w[0] < w[1]) && q[3] < faces, "{q:?}");
            }
            if faces >= 80 {
                // Spread: no face in more than a quarter of the sample.
                let most = (0..faces)
                    .map(|f| sample.iter().filter(|q| q.contains(&f)).count())
                    .max();
                assert!(most < Some(8), "{faces}: {most:?}");
            }
        }
        assert!(sample_quadruples(3, 8).is_empty());
        // 1000 quadruples at 4 ms on 2 threads: 2 s; on one, 4 s.
        assert_eq!(
            estimate_line(1000, 2, Duration::from_millis(4), 8),
            "the P3 stage takes 4.0 ms a quadruple (8 sampled): at least 2s on 2 threads, more \
             for each quadruple that passes P3"
        );
        assert!(estimate_line(1000, 1, Duration::from_millis(4), 8).contains("4s on 1 thread,"));
    }

    #[test]
    fn durations_read_as_hours_minutes_seconds() {
        assert_eq!(duration_text(Duration::from_secs(7)), "7s");
        assert_eq!(duration_text(Duration::from_secs(185)), "3m 05s");
        assert_eq!(duration_text(Duration::from_secs(3720)), "1h 02m");
    }

    #[test]
    fn the_line_counts_rate_and_eta_from_this_run_only() {
        let counts = Counts {
            done: 150,
            total: 1000,
            resumed: 50,
            regions: 3,
        };
        // 100 computed in 10 s: 10 per second, 850 left: 85 s.
        assert_eq!(
            line(counts, Duration::from_secs(10)),
            "150/1000 quadruples (15.0%), 3 regions, 10.0 quadruples/s, ETA 1m 25s"
        );
        let none = Counts { done: 50, ..counts };
        assert_eq!(
            line(none, Duration::from_secs(10)),
            "50/1000 quadruples (5.0%), 3 regions, ETA unknown"
        );
    }
}
