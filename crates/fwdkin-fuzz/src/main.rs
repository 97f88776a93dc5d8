//! `fwdkin-fuzz`: a seeded mutation fuzzer for fwdkin's parsers.
//!
//! ```text
//! fwdkin-fuzz urdf|mjcf|xacro|model-file|ets|expr|all --inputs N --seed S
//!             [--corpus DIR] [--crashes DIR] [--jobs J] [--max-nesting D]
//! fwdkin-fuzz TARGET --seed S --index I      run (and save) one input again
//! fwdkin-fuzz TARGET --replay FILE           run a saved input
//! fwdkin-fuzz TARGET|all --write-seeds DIR    write the seeds to DIR/TARGET/
//! ```
//!
//! Input `I` of a run depends only on the target, the seed `S`, the seed
//! files and `--max-nesting`, so a crash is reproduced from the numbers it
//! prints. The inputs run in worker processes (this program with
//! `--worker`), which announce each input before running it: a panic is
//! caught in the worker, and an abort that no `catch_unwind` can catch (a
//! stack overflow) kills only the worker, which the supervisor restarts after
//! the input it last announced. Either way the input is written to
//! `--crashes DIR` (default `fuzz-crashes`; the first few of each kind of
//! failure) and the exit status is 1. See docs/fuzzing.md.

use fwdkin_fuzz::targets::{self, Outcome, Target};
use fwdkin_fuzz::{mutate, seeds};
use std::collections::BTreeMap;
use std::io::{BufRead, BufReader, Write};
use std::panic::{self, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// An input slower than this (wall clock, `--slow SECONDS` to change) is
/// reported: a parser must stay about linear.
const SLOW_SECONDS: u64 = 2;

/// Inputs saved per kind of failure (a kind: its message without numbers).
const SAVED_PER_KIND: usize = 3;

/// The command line.
#[derive(Clone, Debug)]
struct Args {
    targets: Vec<Target>,
    inputs: u64,
    seed: u64,
    corpus: Option<PathBuf>,
    /// Failures already reported, `TARGET<tab>text of the message` per line: counted, not failing.
    known: Vec<(String, String)>,
    crashes: PathBuf,
    jobs: usize,
    max_nesting: usize,
    slow: Duration,
    index: Option<u64>,
    replay: Option<PathBuf>,
    /// Write the seeds of each target into `DIR/TARGET/` and stop.
    write_seeds: Option<PathBuf>,
    /// Worker mode: run inputs `from..inputs` in this process.
    worker: bool,
    from: u64,
}

const USAGE: &str = "usage: fwdkin-fuzz urdf|mjcf|xacro|model-file|ets|expr|all \
[--inputs N] [--seed S] [--corpus DIR] [--crashes DIR] [--jobs J] [--max-nesting D] \
[--known FILE] [--slow SECONDS] [--index I] [--replay FILE] [--write-seeds DIR]";

/// The known failures of `path`: lines `TARGET<tab>text of the message`; `#` comments.
fn read_known(path: &str) -> Result<Vec<(String, String)>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("--known: {path}: {e}"))?;
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        if line.trim().is_empty() || line.starts_with('#') {
            continue;
        }
        let (t, m) = line
            .split_once('\t')
            .ok_or_else(|| format!("{path}:{}: expected TARGET<tab>message", n + 1))?;
        if Target::from_name(t).is_none() {
            return Err(format!("{path}:{}: unknown target '{t}'", n + 1));
        }
        out.push((t.to_string(), m.to_string()));
    }
    Ok(out)
}

/// A count or seed: decimal, `0x` hexadecimal, `1e7`, `10_000`.
fn number(flag: &str, value: &str) -> Result<u64, String> {
    let v = value.replace('_', "");
    let parsed = if let Some(h) = v.strip_prefix("0x") {
        u64::from_str_radix(h, 16).ok()
    } else if let Some((m, e)) = v.split_once(['e', 'E']) {
        match (m.parse::<u64>(), e.parse::<u32>()) {
            (Ok(m), Ok(e)) => 10u64.checked_pow(e).and_then(|p| m.checked_mul(p)),
            _ => None,
        }
    } else {
        v.parse().ok()
    };
    parsed.ok_or_else(|| format!("{flag}: not a number: '{value}'"))
}

fn parse_args() -> Result<Args, String> {
    let mut it = std::env::args().skip(1);
    let target = it.next().ok_or_else(|| USAGE.to_string())?;
    let targets = if target == "all" {
        Target::ALL.to_vec()
    } else {
        vec![Target::from_name(&target)
            .ok_or_else(|| format!("unknown target '{target}'\n{USAGE}"))?]
    };
    let mut args = Args {
        targets,
        inputs: 10_000,
        seed: 1,
        corpus: None,
        known: Vec::new(),
        crashes: PathBuf::from("fuzz-crashes"),
        jobs: 1,
        max_nesting: mutate::MAX_NESTING,
        slow: Duration::from_secs(SLOW_SECONDS),
        index: None,
        replay: None,
        write_seeds: None,
        worker: false,
        from: 0,
    };
    while let Some(flag) = it.next() {
        if flag == "--worker" {
            args.worker = true;
            continue;
        }
        let value = it
            .next()
            .ok_or_else(|| format!("{flag} needs a value\n{USAGE}"))?;
        match flag.as_str() {
            "--inputs" => args.inputs = number(&flag, &value)?,
            "--seed" => args.seed = number(&flag, &value)?,
            "--corpus" => args.corpus = Some(value.into()),
            "--known" => args.known = read_known(&value)?,
            "--crashes" => args.crashes = value.into(),
            "--jobs" => args.jobs = (number(&flag, &value)? as usize).max(1),
            "--max-nesting" => args.max_nesting = number(&flag, &value)? as usize,
            "--slow" => args.slow = Duration::from_secs(number(&flag, &value)?),
            "--index" => args.index = Some(number(&flag, &value)?),
            "--replay" => args.replay = Some(value.into()),
            "--write-seeds" => args.write_seeds = Some(value.into()),
            "--from" => args.from = number(&flag, &value)?,
            _ => return Err(format!("unknown option '{flag}'\n{USAGE}")),
        }
    }
    Ok(args)
}

fn main() -> ExitCode {
    let args = match parse_args() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("fwdkin-fuzz: {e}");
            return ExitCode::from(2);
        }
    };
    install_panic_hook();
    let ok = if let Some(dir) = &args.write_seeds {
        args.targets.iter().all(|&t| {
            let to = dir.join(t.name());
            match seeds::write_seeds(t, args.corpus.as_deref(), &to) {
                Ok(n) => {
                    println!("{}: {n} seeds in {}", t.name(), to.display());
                    true
                }
                Err(e) => {
                    eprintln!("fwdkin-fuzz: {}: {e}", to.display());
                    false
                }
            }
        })
    } else if let Some(file) = &args.replay {
        replay(&args, file)
    } else if let Some(index) = args.index {
        args.targets.iter().all(|&t| reproduce(&args, t, index))
    } else if args.worker {
        worker(&args, args.targets[0]);
        true
    } else {
        let mut ok = true;
        for &t in &args.targets {
            ok &= supervise(&args, t);
        }
        ok
    };
    if ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}

thread_local! {
    /// The message and place of the last panic on this thread.
    static LAST_PANIC: std::cell::RefCell<String> = const { std::cell::RefCell::new(String::new()) };
    /// Whether this thread is running an input (whose panic is caught and reported).
    static IN_INPUT: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// A panic of an input is caught and reported by the worker: the hook only
/// records it. A panic of the harness itself is printed as usual.
fn install_panic_hook() {
    let default = panic::take_hook();
    panic::set_hook(Box::new(move |info| {
        if !IN_INPUT.with(|f| f.get()) {
            return default(info);
        }
        let message = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "(no message)".into());
        let place = info
            .location()
            .map(|l| format!(" at {}:{}:{}", l.file(), l.line(), l.column()))
            .unwrap_or_default();
        LAST_PANIC.with(|p| *p.borrow_mut() = format!("panicked{place}: {message}"));
    }));
}

/// Runs one input, catching a panic: `None` when it is fine, else what went wrong.
fn check_one(
    args: &Args,
    target: Target,
    input: &str,
    seed_path: &str,
) -> (Option<String>, Outcome, Duration) {
    let start = Instant::now();
    IN_INPUT.with(|f| f.set(true));
    let r = panic::catch_unwind(AssertUnwindSafe(|| targets::run(target, input, seed_path)));
    IN_INPUT.with(|f| f.set(false));
    let took = start.elapsed();
    match r {
        Ok(Outcome::Finding(f)) => (Some(format!("finding: {f}")), Outcome::Rejected, took),
        Ok(o) if took > args.slow => (Some(format!("slow: {:.1} s", took.as_secs_f64())), o, took),
        Ok(o) => (None, o, took),
        Err(_) => (
            Some(LAST_PANIC.with(|p| p.borrow().clone())),
            Outcome::Rejected,
            took,
        ),
    }
}

/// Worker mode: runs inputs `from..inputs`. Each input is announced
/// (`@I`, flushed: if it aborts the process, the supervisor knows which it
/// was), and its outcome follows: `L` loaded and `R` rejected, written
/// before the next announcement on the same line (one write per input), or a
/// line `BAD I message`; `done` at the end.
fn worker(args: &Args, target: Target) {
    let seeds = seeds::seeds(target, args.corpus.as_deref());
    let out = std::io::stdout();
    let mut out = out.lock();
    for index in args.from..args.inputs {
        let (input, which) = mutate::input(target, &seeds, args.seed, index, args.max_nesting);
        let _ = writeln!(out, "@{index}");
        let (problem, outcome, _) = check_one(args, target, &input, &seeds[which].path);
        let _ = match (problem, outcome) {
            (Some(p), _) => writeln!(out, "BAD {index} {}", p.replace('\n', " ")),
            (None, Outcome::Loaded) => write!(out, "L"),
            (None, _) => write!(out, "R"),
        };
    }
    let _ = writeln!(out, "done");
}

/// Writes a bad input to the crash folder; returns its path.
fn save(args: &Args, target: Target, index: u64, input: &str) -> String {
    let name = format!(
        "{}-seed{}-index{}.{}",
        target.name(),
        args.seed,
        index,
        target.extension()
    );
    let path = args.crashes.join(name);
    let written = std::fs::create_dir_all(&args.crashes).and_then(|_| std::fs::write(&path, input));
    match written {
        Ok(()) => path.display().to_string(),
        Err(e) => format!("(not written: {}: {e})", path.display()),
    }
}

/// Runs input `index` again in this process, prints what it did and saves it.
fn reproduce(args: &Args, target: Target, index: u64) -> bool {
    let seeds = seeds::seeds(target, args.corpus.as_deref());
    if seeds.is_empty() {
        eprintln!("fwdkin-fuzz: no seed inputs for {}", target.name());
        return false;
    }
    let (input, which) = mutate::input(target, &seeds, args.seed, index, args.max_nesting);
    let file = save(args, target, index, &input);
    println!(
        "{} --seed {} --index {index}: {} bytes from {}, saved as {file}",
        target.name(),
        args.seed,
        input.len(),
        seeds[which].path
    );
    let (problem, outcome, took) = check_one(args, target, &input, &seeds[which].path);
    let what = problem.clone().unwrap_or_else(|| format!("{outcome:?}"));
    println!("{what} ({:.3} s)", took.as_secs_f64());
    problem.is_none()
}

/// Runs a saved input.
fn replay(args: &Args, file: &Path) -> bool {
    let Ok(bytes) = std::fs::read(file) else {
        eprintln!("fwdkin-fuzz: cannot read {}", file.display());
        return false;
    };
    let input = String::from_utf8_lossy(&bytes);
    let path = file.to_string_lossy();
    let mut ok = true;
    for &t in &args.targets {
        let (problem, outcome, took) = check_one(args, t, &input, &path);
        ok &= problem.is_none();
        let what = problem.unwrap_or_else(|| format!("{outcome:?}"));
        println!("{} {path}: {what} ({:.3} s)", t.name(), took.as_secs_f64());
    }
    ok
}

/// The figures of a target's run, shared by its worker threads.
#[derive(Default)]
struct Tally {
    loaded: u64,
    rejected: u64,
    bad: u64,
    /// Bad inputs of a known kind (`--known`), among `bad`.
    known: u64,
    /// Bad inputs by kind (message without digits): how many, and one message.
    kinds: BTreeMap<String, (u64, String)>,
}

/// The kind of a failure: a panic's place (`panicked at FILE:LINE:COL`),
/// else its message up to the first quoted text, without numbers.
fn kind_of(message: &str) -> String {
    if let Some(rest) = message.strip_prefix("panicked at ") {
        if let Some(end) = rest.find(": ") {
            return format!("panicked at {}", &rest[..end]);
        }
    }
    let head = message.split(['\'', '"', '`']).next().unwrap_or(message);
    let mut k: String = head.chars().filter(|c| !c.is_ascii_digit()).collect();
    k.truncate(160);
    k
}

/// `message`, cut to 300 characters (an error may quote a megabyte of input).
fn shorten(message: &str) -> String {
    match message.char_indices().nth(300) {
        Some((at, _)) => format!("{}… ({} bytes)", &message[..at], message.len()),
        None => message.to_string(),
    }
}

/// The worker's report of a bad input: counts it and saves the first few of its kind.
fn bad_input(
    args: &Args,
    target: Target,
    seeds: &[seeds::Seed],
    tally: &Mutex<Tally>,
    index: u64,
    message: &str,
) {
    let mut t = tally.lock().unwrap_or_else(|e| e.into_inner());
    t.bad += 1;
    if is_known(args, target, message) {
        t.known += 1;
    }
    let entry = t
        .kinds
        .entry(kind_of(message))
        .or_insert_with(|| (0, shorten(message)));
    entry.0 += 1;
    if entry.0 as usize <= SAVED_PER_KIND {
        let (input, _) = mutate::input(target, seeds, args.seed, index, args.max_nesting);
        let file = save(args, target, index, &input);
        println!(
            "BAD {} --seed {} --index {index}{}: {} (input: {file})",
            target.name(),
            args.seed,
            nesting_flag(args),
            shorten(message)
        );
    }
}

/// Whether `message` is a failure of `target` listed with `--known`.
fn is_known(args: &Args, target: Target, message: &str) -> bool {
    args.known
        .iter()
        .any(|(t, m)| t == target.name() && message.contains(m.as_str()))
}

/// `--max-nesting D` when the run used a bound other than the default.
fn nesting_flag(args: &Args) -> String {
    if args.max_nesting == mutate::MAX_NESTING {
        String::new()
    } else {
        format!(" --max-nesting {}", args.max_nesting)
    }
}

/// Runs inputs `from..to` in worker processes, restarting after an input
/// that kills one; every bad input goes to the tally.
fn run_range(
    args: &Args,
    target: Target,
    seeds: &[seeds::Seed],
    tally: &Mutex<Tally>,
    mut from: u64,
    to: u64,
) -> Result<(), String> {
    let exe = std::env::current_exe().map_err(|e| format!("cannot find this program: {e}"))?;
    while from < to {
        let mut cmd = Command::new(&exe);
        cmd.arg(target.name())
            .args(["--seed", &args.seed.to_string()])
            .args(["--from", &from.to_string()])
            .args(["--inputs", &to.to_string()])
            .args(["--max-nesting", &args.max_nesting.to_string()])
            .args(["--slow", &args.slow.as_secs().to_string()])
            .arg("--worker")
            .stdout(Stdio::piped())
            .stderr(Stdio::piped());
        if let Some(c) = &args.corpus {
            cmd.arg("--corpus").arg(c);
        }
        let mut child = cmd
            .spawn()
            .map_err(|e| format!("cannot start a worker: {e}"))?;
        let (mut current, mut finished) = (None, false);
        if let Some(stdout) = child.stdout.take() {
            for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                let rest = line.trim_start_matches(['L', 'R']);
                let outcomes = &line[..line.len() - rest.len()];
                if !outcomes.is_empty() {
                    let loaded = outcomes.bytes().filter(|&b| b == b'L').count() as u64;
                    let mut t = tally.lock().unwrap_or_else(|e| e.into_inner());
                    t.loaded += loaded;
                    t.rejected += outcomes.len() as u64 - loaded;
                }
                if let Some(i) = rest.strip_prefix('@') {
                    current = i.parse::<u64>().ok();
                } else if let Some(rest) = rest.strip_prefix("BAD ") {
                    let (i, message) = rest.split_once(' ').unwrap_or((rest, ""));
                    let i = i.parse().unwrap_or(from);
                    bad_input(args, target, seeds, tally, i, message);
                } else if rest == "done" {
                    finished = true;
                }
            }
        }
        let mut stderr = String::new();
        if let Some(mut e) = child.stderr.take() {
            let _ = std::io::Read::read_to_string(&mut e, &mut stderr);
        }
        let status = child.wait().map_err(|e| format!("worker: {e}"))?;
        if finished {
            return Ok(());
        }
        let Some(i) = current else {
            return Err(format!(
                "a worker died before its first input ({status}): {stderr}"
            ));
        };
        let last = stderr
            .lines()
            .rev()
            .find(|l| !l.trim().is_empty())
            .unwrap_or("no message");
        bad_input(
            args,
            target,
            seeds,
            tally,
            i,
            &format!("the process died ({status}): {last}"),
        );
        from = i + 1;
    }
    Ok(())
}

/// Runs `args.inputs` inputs of `target` on `args.jobs` worker processes and
/// prints the figures.
fn supervise(args: &Args, target: Target) -> bool {
    let n = args.inputs;
    let chunk = (n.saturating_sub(args.from) / (args.jobs as u64 * 16)).clamp(1_000, 500_000);
    let next = AtomicU64::new(args.from);
    let tally = Mutex::new(Tally::default());
    let start = Instant::now();
    let seeds = seeds::seeds(target, args.corpus.as_deref());
    eprintln!(
        "{}: inputs {}..{n} from {} seeds, seed {}, {} job(s)",
        target.name(),
        args.from,
        seeds.len(),
        args.seed,
        args.jobs
    );
    let errors = Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..args.jobs {
            s.spawn(|| loop {
                let from = next.fetch_add(chunk, Ordering::SeqCst);
                if from >= n {
                    break;
                }
                let to = (from + chunk).min(n);
                if let Err(e) = run_range(args, target, &seeds, &tally, from, to) {
                    errors.lock().unwrap_or_else(|e| e.into_inner()).push(e);
                    break;
                }
                let t = tally.lock().unwrap_or_else(|e| e.into_inner());
                let done = t.loaded + t.rejected + t.bad;
                eprintln!(
                    "  {}: {done}/{n} ({:.0}/s)",
                    target.name(),
                    done as f64 / start.elapsed().as_secs_f64().max(1e-9)
                );
            });
        }
    });
    let errors = errors.into_inner().unwrap_or_else(|e| e.into_inner());
    for e in &errors {
        eprintln!("fwdkin-fuzz: {}: {e}", target.name());
    }
    let t = tally.into_inner().unwrap_or_else(|e| e.into_inner());
    let secs = start.elapsed().as_secs_f64();
    let count = n.saturating_sub(args.from);
    println!(
        "{}: {count} inputs ({}..{n}) in {secs:.1} s ({:.0} inputs/s, {} job(s)), seed {}{}: {} loaded, {} rejected, {} bad ({} of a known kind)",
        target.name(),
        args.from,
        count as f64 / secs.max(1e-9),
        args.jobs,
        args.seed,
        nesting_flag(args),
        t.loaded,
        t.rejected,
        t.bad,
        t.known
    );
    for (count, message) in t.kinds.values() {
        let known = if is_known(args, target, message) {
            "known: "
        } else {
            ""
        };
        println!("  {count} × {known}{message}");
    }
    t.bad == t.known && errors.is_empty()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn failures_of_one_kind_share_a_kind() {
        let a = "panicked at crates/fwdkin/src/frontend/ets.rs:256:25: start byte index 1 is not a char boundary; it is inside 'é'";
        let b = "panicked at crates/fwdkin/src/frontend/ets.rs:256:25: start byte index 12 is not a char boundary; it is inside '²'";
        assert_eq!(kind_of(a), kind_of(b));
        assert_eq!(
            kind_of(a),
            "panicked at crates/fwdkin/src/frontend/ets.rs:256:25"
        );
        let c = "finding: exported URDF does not load back: exported.urdf:8:49: link 'b'";
        let d = "finding: exported URDF does not load back: exported.urdf:83:50: link 'foot'";
        assert_eq!(kind_of(c), kind_of(d));
    }

    #[test]
    fn counts_are_read_in_every_notation() {
        assert_eq!(number("--inputs", "1e7"), Ok(10_000_000));
        assert_eq!(number("--inputs", "10_000"), Ok(10_000));
        assert_eq!(number("--seed", "0x10"), Ok(16));
        assert!(number("--inputs", "1e99").is_err());
        assert!(number("--inputs", "ten").is_err());
    }
}
