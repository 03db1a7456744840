//! Stopping a run cleanly on SIGINT or SIGTERM: the first signal asks the run to stop (no
//! new quadruple is started, those in flight finish and their records are committed, an
//! incomplete `result.json` is written); a second one ends the process at once, with the
//! shell's code for the signal (the records committed so far stay in the database). A
//! quadruple can take long (Fourier-Motzkin at mu = 1/4 never ends in practice), so the
//! work in flight gets a grace ([`grace`], 2 s) to finish: after that the process ends as on
//! a second signal ([`Interrupt::watch`]).

use std::sync::atomic::{AtomicBool, AtomicU8, AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// How long the quadruples in flight may take to finish after a stop is asked for, unless
/// [`GRACE_VARIABLE`] says otherwise.
pub const GRACE: Duration = Duration::from_secs(2);

/// The environment variable that sets the grace in whole seconds (tests on slow machines).
pub const GRACE_VARIABLE: &str = "CERTIFY_GRASP_STOP_GRACE_SECONDS";

/// The grace: [`GRACE_VARIABLE`] when it is a positive number of seconds, else [`GRACE`].
pub fn grace() -> Duration {
    std::env::var(GRACE_VARIABLE)
        .ok()
        .and_then(|v| v.trim().parse::<u64>().ok())
        .filter(|&s| s > 0)
        .map_or(GRACE, Duration::from_secs)
}

/// [`Interrupt`]'s stage: quadruples may be in flight; none is; the watch ends the process.
const PLANNING: u8 = 0;
const PLANNED: u8 = 1;
const EXPIRING: u8 = 2;

/// How often the watch thread looks at the flags.
const WATCH_INTERVAL: Duration = Duration::from_millis(20);

/// SIGINT's number.
pub const SIGINT: i32 = 2;
/// SIGTERM's number.
pub const SIGTERM: i32 = 15;

/// Whether a stop was asked for, and by which signal.
#[derive(Clone, Debug, Default)]
pub struct Interrupt {
    requested: Arc<AtomicBool>,
    signal: Arc<AtomicUsize>,
    /// [`PLANNING`], then [`PLANNED`] ([`Interrupt::planning_done`]) or [`EXPIRING`] (the
    /// watch), whichever comes first.
    stage: Arc<AtomicU8>,
}

impl Interrupt {
    /// An interrupt that only [`Interrupt::request`] sets (library callers, tests).
    pub fn new() -> Interrupt {
        Interrupt::default()
    }

    /// An interrupt set by SIGINT and SIGTERM; a second signal exits at once with 128 + its
    /// number.
    #[cfg(unix)]
    pub fn on_signals() -> std::io::Result<Interrupt> {
        let interrupt = Interrupt::new();
        for signal in [SIGINT, SIGTERM] {
            // Registered first, so it sees the flag as the previous signal left it.
            signal_hook::flag::register_conditional_shutdown(
                signal,
                128 + signal,
                Arc::clone(&interrupt.requested),
            )?;
            signal_hook::flag::register_usize(
                signal,
                Arc::clone(&interrupt.signal),
                signal as usize,
            )?;
            signal_hook::flag::register(signal, Arc::clone(&interrupt.requested))?;
        }
        Ok(interrupt)
    }

    /// Without Unix signals, an interrupt nothing sets.
    #[cfg(not(unix))]
    pub fn on_signals() -> std::io::Result<Interrupt> {
        Ok(Interrupt::new())
    }

    /// Asks the run to stop, as `signal` would.
    pub fn request(&self, signal: i32) {
        self.signal.store(signal as usize, Ordering::SeqCst);
        self.requested.store(true, Ordering::SeqCst);
    }

    /// Whether a stop was asked for.
    pub fn requested(&self) -> bool {
        self.requested.load(Ordering::SeqCst)
    }

    /// Says that the quadruples are planned (none is in flight): what the run does after
    /// this (ranking, proofs, `result.json`) is not cut short by [`Interrupt::watch`]. If
    /// the watch has already begun to end the process, this waits for the end.
    pub fn planning_done(&self) {
        let claimed =
            self.stage
                .compare_exchange(PLANNING, PLANNED, Ordering::SeqCst, Ordering::SeqCst);
        if claimed == Err(EXPIRING) {
            loop {
                std::thread::park();
            }
        }
    }

    /// Starts a thread that calls `expire` with the signal once a stop was asked for and
    /// `grace` has passed, unless [`Interrupt::planning_done`] came first (the two claim the
    /// stage atomically, so exactly one of them goes on). The thread ends then.
    pub fn watch<F>(&self, grace: Duration, expire: F)
    where
        F: FnOnce(i32) + Send + 'static,
    {
        let interrupt = self.clone();
        std::thread::spawn(move || {
            let done = || interrupt.stage.load(Ordering::SeqCst) != PLANNING;
            while !interrupt.requested() {
                if done() {
                    return;
                }
                std::thread::sleep(WATCH_INTERVAL);
            }
            let asked = Instant::now();
            while asked.elapsed() < grace {
                if done() {
                    return;
                }
                std::thread::sleep(WATCH_INTERVAL);
            }
            let claimed = interrupt.stage.compare_exchange(
                PLANNING,
                EXPIRING,
                Ordering::SeqCst,
                Ordering::SeqCst,
            );
            if claimed.is_ok() {
                expire(interrupt.signal().unwrap_or(SIGTERM));
            }
        });
    }

    /// The signal that asked for the stop, if one did.
    pub fn signal(&self) -> Option<i32> {
        if !self.requested() {
            return None;
        }
        Some(self.signal.load(Ordering::SeqCst) as i32)
    }
}

/// A signal's name: `SIGINT`, `SIGTERM`, or `signal N`.
pub fn signal_name(signal: i32) -> String {
    match signal {
        SIGINT => "SIGINT".to_string(),
        SIGTERM => "SIGTERM".to_string(),
        n => format!("signal {n}"),
    }
}

/// A command line as a POSIX shell reads it back: words of safe characters as they are,
/// the others in single quotes, and words holding a non-printing character
/// (`crate::io::non_printing`: a newline, ESC, a bidirectional override) in bash's `$'...'`
/// with those characters escaped, so that the line printed is one line and sends no escape
/// sequence.
pub fn shell_words<I: IntoIterator<Item = String>>(words: I) -> String {
    use std::fmt::Write as _;
    let safe = |c: char| c.is_ascii_alphanumeric() || "-_./=:,+@%".contains(c);
    words
        .into_iter()
        .map(|w| {
            if !w.is_empty() && w.chars().all(safe) {
                w
            } else if w.chars().any(crate::io::non_printing) {
                let mut quoted = String::from("$'");
                for c in w.chars() {
                    let _ = match c {
                        '\\' => write!(quoted, "\\\\"),
                        '\'' => write!(quoted, "\\'"),
                        '\n' => write!(quoted, "\\n"),
                        '\r' => write!(quoted, "\\r"),
                        '\t' => write!(quoted, "\\t"),
                        c if !crate::io::non_printing(c) => write!(quoted, "{c}"),
                        c if c.is_ascii() => write!(quoted, "\\x{:02x}", u32::from(c)),
                        c if u32::from(c) <= 0xffff => write!(quoted, "\\u{:04x}", u32::from(c)),
                        c => write!(quoted, "\\U{:08x}", u32::from(c)),
                    };
                }
                quoted.push('\'');
                quoted
            } else {
                format!("'{}'", w.replace('\'', "'\\''"))
            }
        })
        .collect::<Vec<_>>()
        .join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_request_names_its_signal() {
        let interrupt = Interrupt::new();
        assert!(!interrupt.requested());
        assert_eq!(interrupt.signal(), None);
        let seen_by_workers = interrupt.clone();
        interrupt.request(SIGTERM);
        assert!(seen_by_workers.requested());
        assert_eq!(seen_by_workers.signal(), Some(15));
        assert_eq!(signal_name(15), "SIGTERM");
        assert_eq!(signal_name(2), "SIGINT");
    }

    #[test]
    fn the_watch_expires_only_after_the_grace_and_unless_planning_is_done() {
        use std::sync::mpsc::channel;
        let grace = Duration::from_millis(200);
        // Asked to stop while planning: expires, not before the grace.
        let (sender, expired) = channel();
        let interrupt = Interrupt::new();
        interrupt.watch(grace, move |s| sender.send(s).unwrap());
        let asked = Instant::now();
        interrupt.request(SIGINT);
        assert_eq!(expired.recv_timeout(Duration::from_secs(5)), Ok(SIGINT));
        assert!(asked.elapsed() >= grace);
        // Planning done within the grace: never expires.
        let (sender, expired) = channel();
        let interrupt = Interrupt::new();
        interrupt.watch(grace, move |s| sender.send(s).unwrap());
        interrupt.request(SIGTERM);
        interrupt.planning_done();
        assert!(expired.recv_timeout(grace * 3).is_err());
    }

    #[test]
    fn words_are_quoted_only_when_needed() {
        let words = ["plan", "my object.off", "--mu", "1/4", "it's", ""].map(String::from);
        assert_eq!(
            shell_words(words),
            "plan 'my object.off' --mu 1/4 'it'\\''s' ''"
        );
        let words = ["a\nmu = 2\x1b[31m\u{202e}'\\", "\u{e0041}"].map(String::from);
        assert_eq!(
            shell_words(words),
            "$'a\\nmu = 2\\x1b[31m\\u202e\\'\\\\' $'\\U000e0041'"
        );
    }
}
