//! Limits on the sizes a command line asks for, and Ctrl-C.
//!
//! Every count that sets how much memory or time a command takes
//! (`--samples`, `--configs`, `--reps`, the length of a q-file line) is
//! checked against a [`Limit`] before anything is allocated; the error says
//! the limit and the environment variable that raises it. Long runs watch
//! for Ctrl-C ([`watch_ctrl_c`]) and stop between two units of work, so what
//! they wrote is well formed.

use std::sync::atomic::{AtomicBool, Ordering};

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

#[cfg(test)]
mod tests {
    use super::*;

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
