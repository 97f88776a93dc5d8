//! Limits on the sizes a command line asks for, and Ctrl-C.
//!
//! Every count that sets how much memory or time a command takes
//! (`--samples`, `--configs`, `--reps`, the length of a q-file line) is
//! checked against a [`Limit`] before anything is allocated; the error says
//! the limit and the environment variable that raises it. Long runs watch
//! for Ctrl-C ([`watch_ctrl_c`]) and stop between two units of work, so what
//! they wrote is well formed, and show how far they got on a terminal
//! ([`Meter`], [`Progress`]).

use std::io::{self, IsTerminal, Write};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

/// A bound on a size the user asks for, raisable through an environment variable.
pub struct Limit {
    /// What is bounded, as the user wrote it: `--samples`.
    pub what: &'static str,
    /// The environment variable that sets the limit.
    pub env: &'static str,
    /// The limit when `env` is not set.
    pub default: u64,
}

/// `workspace --samples`: a billion samples take minutes; memory does not
/// follow the count (samples are streamed), time does.
pub const SAMPLES: Limit = Limit {
    what: "--samples",
    env: "FWDKIN_MAX_SAMPLES",
    default: 1_000_000_000,
};

/// `bench --configs`: the configurations and their poses are held in memory
/// (about 250 bytes each for a 6-joint arm).
pub const CONFIGS: Limit = Limit {
    what: "--configs",
    env: "FWDKIN_MAX_CONFIGS",
    default: 1_000_000,
};

/// `bench --reps`: each repetition times every configuration at least once.
pub const REPS: Limit = Limit {
    what: "--reps",
    env: "FWDKIN_MAX_REPS",
    default: 10_000,
};

/// The longest line of a `--q-file`, in bytes.
pub const LINE: Limit = Limit {
    what: "a --q-file line",
    env: "FWDKIN_MAX_LINE_LENGTH",
    default: 1 << 20,
};

/// `symbolic`: terms of the expanded closed form before the nested form is printed instead.
pub const SYMBOLIC_TERMS: Limit = Limit {
    what: "the expanded closed form's terms",
    env: "FWDKIN_MAX_SYMBOLIC_TERMS",
    default: fwdkin::symbolic::MAX_TERMS as u64,
};

/// The most memory a command may plan to hold for the sizes asked of it, in bytes.
pub const MEMORY: Limit = Limit {
    what: "the memory needed",
    env: "FWDKIN_MAX_MEMORY",
    default: 2 << 30,
};

impl Limit {
    /// The limit in force: `env` when set to a whole number, else the default.
    pub fn max(&self) -> Result<u64, String> {
        match std::env::var(self.env) {
            Ok(text) => text.trim().parse::<u64>().map_err(|_| {
                format!(
                    "{}={}: expected a whole number",
                    self.env,
                    fwdkin::escape::terminal_text(&text)
                )
            }),
            Err(_) => Ok(self.default),
        }
    }

    /// `Ok` when `value` is within the limit; otherwise the one-line error
    /// that says the limit and how to raise it.
    pub fn check(&self, value: u64) -> Result<(), String> {
        let max = self.max()?;
        if value <= max {
            return Ok(());
        }
        Err(format!(
            "{} {value} is over the limit of {max} (set {}={value} to allow it)",
            self.what, self.env
        ))
    }
}

static INTERRUPTED: AtomicBool = AtomicBool::new(false);
static WATCHING: std::sync::Once = std::sync::Once::new();

/// From now on, Ctrl-C sets the flag [`interrupted`] reads instead of
/// killing the process, so a long run can end its output cleanly; a second
/// Ctrl-C ends the process at once.
pub fn watch_ctrl_c() {
    WATCHING.call_once(|| {
        // Without a handler (none can be installed) Ctrl-C simply kills the
        // process as before: nothing to report.
        let _ = ctrlc::set_handler(|| {
            if INTERRUPTED.swap(true, Ordering::SeqCst) {
                std::process::exit(130);
            }
        });
    });
}

/// Whether Ctrl-C was pressed since [`watch_ctrl_c`].
pub fn interrupted() -> bool {
    INTERRUPTED.load(Ordering::Relaxed)
}

/// How far a long run has got: `done` of `total` units, in a named phase.
/// Workers add to it from any thread; a [`Progress`] draws it.
pub struct Meter {
    done: AtomicU64,
    total: u64,
    unit: &'static str,
    phase: Mutex<String>,
}

impl Meter {
    /// A meter at 0 of `total` `unit`s (`samples`, `bytes`, `measurements`).
    pub fn new(total: u64, unit: &'static str) -> Meter {
        Meter {
            done: AtomicU64::new(0),
            total,
            unit,
            phase: Mutex::new(String::new()),
        }
    }
    /// `n` more units done.
    pub fn add(&self, n: u64) {
        self.done.fetch_add(n, Ordering::Relaxed);
    }
    /// Units done so far.
    pub fn done(&self) -> u64 {
        self.done.load(Ordering::Relaxed)
    }
    /// Starts phase `name` (shown after the count), with `done` units done.
    pub fn phase(&self, name: &str, done: u64) {
        self.done.store(done, Ordering::Relaxed);
        *self.phase.lock().unwrap_or_else(|p| p.into_inner()) = name.to_string();
    }
    /// The line the display shows now.
    fn line(&self) -> String {
        let phase = self.phase.lock().unwrap_or_else(|p| p.into_inner());
        progress_line(self.done(), self.total, self.unit, &phase)
    }
}

/// Whether a command shows progress: only on a terminal, and not with `--quiet`.
pub fn show_progress(quiet: bool) -> bool {
    !quiet && io::stderr().is_terminal()
}

/// One line of the progress display, `[####    ]  42% 420/1000 samples`,
/// then the phase (if any); `done` is capped at `total`.
pub fn progress_line(done: u64, total: u64, unit: &str, phase: &str) -> String {
    const WIDTH: usize = 40;
    let done = done.min(total);
    let frac = done as f64 / total.max(1) as f64;
    let filled = ((frac * WIDTH as f64) as usize).min(WIDTH);
    let mut line = format!(
        "[{}{}] {:3.0}% {done}/{total} {unit}",
        "#".repeat(filled),
        " ".repeat(WIDTH - filled),
        frac * 100.0
    );
    if !phase.is_empty() {
        line.push_str(": ");
        line.push_str(&fwdkin::escape::terminal_text(phase));
    }
    line
}

/// The progress display of a long run: while it lives (and only when
/// [`show_progress`] said so), a thread redraws its [`Meter`] on stderr every
/// 100 ms; dropping it erases the line, so nothing of it is left before the
/// result or error that follows, whichever way the command returns.
pub struct Progress {
    finished: Arc<AtomicBool>,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl Progress {
    /// Starts drawing `meter` when `show`; otherwise does nothing.
    pub fn start(show: bool, meter: Arc<Meter>) -> Progress {
        let finished = Arc::new(AtomicBool::new(false));
        let thread = show.then(|| {
            let finished = finished.clone();
            std::thread::spawn(move || {
                let mut err = io::stderr();
                let mut width = 0;
                while !finished.load(Ordering::Relaxed) {
                    let line = meter.line();
                    width = width.max(line.chars().count());
                    let _ = write!(err, "\r{line}");
                    let _ = err.flush();
                    std::thread::sleep(std::time::Duration::from_millis(100));
                }
                let _ = write!(err, "\r{}\r", " ".repeat(width));
                let _ = err.flush();
            })
        });
        Progress { finished, thread }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.finished.store(true, Ordering::Relaxed);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_progress_line_shows_the_fraction_count_unit_and_phase() {
        assert_eq!(
            progress_line(0, 1000, "samples", ""),
            format!("[{}]   0% 0/1000 samples", " ".repeat(40))
        );
        assert_eq!(
            progress_line(250, 1000, "bytes", ""),
            format!("[{}{}]  25% 250/1000 bytes", "#".repeat(10), " ".repeat(30))
        );
        // Past the total (a file that grew while read) the bar stays full.
        assert_eq!(
            progress_line(7, 6, "measurements", "batch FK, 4 threads"),
            format!(
                "[{}] 100% 6/6 measurements: batch FK, 4 threads",
                "#".repeat(40)
            )
        );
        // An empty total (an empty file) is not a division by zero.
        assert!(progress_line(0, 0, "bytes", "").contains("  0% 0/0 bytes"));
        // A phase quoting a hostile name cannot move the cursor.
        assert!(!progress_line(1, 2, "x", "frame \u{1b}[2J").contains('\u{1b}'));
    }

    #[test]
    fn a_meter_counts_across_phases_and_a_hidden_display_draws_nothing() {
        let meter = Arc::new(Meter::new(10, "things"));
        let display = Progress::start(false, meter.clone());
        assert!(display.thread.is_none());
        meter.add(4);
        assert!(meter.line().contains("40% 4/10 things"));
        meter.phase("second", 6);
        assert!(meter.line().contains("60% 6/10 things: second"));
    }

    #[test]
    fn a_count_over_the_limit_says_the_limit_and_how_to_raise_it() {
        let limit = Limit {
            what: "--things",
            env: "FWDKIN_TEST_MAX_THINGS_UNSET",
            default: 10,
        };
        assert_eq!(limit.check(10), Ok(()));
        assert_eq!(
            limit.check(11).unwrap_err(),
            "--things 11 is over the limit of 10 (set FWDKIN_TEST_MAX_THINGS_UNSET=11 to allow it)"
        );
        assert!(limit.check(u64::MAX).is_err());
    }
}
