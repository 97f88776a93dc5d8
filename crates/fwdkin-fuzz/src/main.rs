//! `fwdkin-fuzz`: a seeded mutation fuzzer for fwdkin's parsers.
//!
//! ```text
//! fwdkin-fuzz urdf|mjcf|xacro|model-file|ets|expr|all --inputs N --seed S
//!             [--corpus DIR] [--crashes DIR] [--jobs J]
//! fwdkin-fuzz TARGET --seed S --index I      run (and save) one input again
//! fwdkin-fuzz TARGET --replay FILE           run a saved input
//! ```
//!
//! Input `I` of a run depends only on the target, the seed `S` and the seed
//! files, so a crash is reproduced from the two numbers it prints. The run is
//! split into chunks, each run by a worker process (this program with
//! `--worker`): a panic is caught in the worker, and an abort that no
//! `catch_unwind` can catch (a stack overflow) kills only the worker, whose
//! chunk is then bisected down to the input that did it. Either way the
//! input is written to `--crashes DIR` (default `fuzz-crashes`) and the exit
//! status is 1. See docs/fuzzing.md.

mod mutate;
mod seeds;
mod targets;

use std::io::{BufRead, BufReader, Write};
use std::panic::{self, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};
use targets::{Outcome, Target};

/// An input slower than this is reported (a parser must stay linear-ish).
const SLOW: Duration = Duration::from_secs(2);

/// The command line.
#[derive(Clone, Debug)]
struct Args {
    targets: Vec<Target>,
    inputs: u64,
    seed: u64,
    corpus: Option<PathBuf>,
    crashes: PathBuf,
    jobs: usize,
    index: Option<u64>,
    replay: Option<PathBuf>,
    /// Worker mode: run inputs `from..to` in this process.
    worker: Option<(u64, u64)>,
}

const USAGE: &str = "usage: fwdkin-fuzz urdf|mjcf|xacro|model-file|ets|expr|all \
[--inputs N] [--seed S] [--corpus DIR] [--crashes DIR] [--jobs J] [--index I] [--replay FILE]";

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
        crashes: PathBuf::from("fuzz-crashes"),
        jobs: 1,
        index: None,
        replay: None,
        worker: None,
    };
    let mut from = None;
    while let Some(flag) = it.next() {
        if flag == "--worker" {
            args.worker = Some((from.unwrap_or(0), args.inputs));
            continue;
        }
        let value = it
            .next()
            .ok_or_else(|| format!("{flag} needs a value\n{USAGE}"))?;
        let number = |v: &str| -> Result<u64, String> {
            let v = v.replace('_', "");
            // 1e7 is easier to type than 10000000.
            if let Some((m, e)) = v.split_once(['e', 'E']) {
                let (m, e): (u64, u32) = (m.parse().ok().unwrap_or(0), e.parse().unwrap_or(99));
                return m
                    .checked_mul(10u64.checked_pow(e).unwrap_or(0))
                    .filter(|&n| n > 0)
                    .ok_or_else(|| format!("{flag}: not a count: '{value}'"));
            }
            let hex = v.strip_prefix("0x");
            match hex {
                Some(h) => u64::from_str_radix(h, 16),
                None => v.parse(),
            }
            .map_err(|_| format!("{flag}: not a number: '{value}'"))
        };
        match flag.as_str() {
            "--inputs" => args.inputs = number(&value)?,
            "--seed" => args.seed = number(&value)?,
            "--corpus" => args.corpus = Some(value.into()),
            "--crashes" => args.crashes = value.into(),
            "--jobs" => args.jobs = (number(&value)? as usize).max(1),
            "--index" => args.index = Some(number(&value)?),
            "--replay" => args.replay = Some(value.into()),
            "--from" => from = Some(number(&value)?),
            _ => return Err(format!("unknown option '{flag}'\n{USAGE}")),
        }
    }
    if let Some((from, _)) = args.worker {
        args.worker = Some((from, args.inputs));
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
    let ok = if let Some(file) = &args.replay {
        replay(&args, file)
    } else if let Some(index) = args.index {
        args.targets
            .iter()
            .all(|&t| worker(&args, t, index, index + 1, true).bad == 0)
    } else if let Some((from, to)) = args.worker {
        let stats = worker(&args, args.targets[0], from, to, false);
        println!(
            "stats {} {} {} {}",
            stats.loaded, stats.rejected, stats.bad, stats.slow
        );
        stats.bad == 0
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
}

/// Panics are caught and reported by the worker: the hook only records them.
fn install_panic_hook() {
    panic::set_hook(Box::new(|info| {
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

/// What a run of inputs did.
#[derive(Clone, Copy, Debug, Default)]
struct Stats {
    loaded: u64,
    rejected: u64,
    /// Panics and findings.
    bad: u64,
    /// Inputs slower than [`SLOW`] (reported, and counted in `bad`).
    slow: u64,
}

impl Stats {
    fn add(&mut self, o: Stats) {
        self.loaded += o.loaded;
        self.rejected += o.rejected;
        self.bad += o.bad;
        self.slow += o.slow;
    }
}

/// Writes a bad input to the crash folder; returns its path.
fn save(args: &Args, target: Target, index: Option<u64>, input: &str) -> String {
    let name = match index {
        Some(i) => format!("{}-seed{}-index{}.{}", target.name(), args.seed, i, target.extension()),
        None => format!("{}-replay.{}", target.name(), target.extension()),
    };
    let path = args.crashes.join(name);
    let written = std::fs::create_dir_all(&args.crashes).and_then(|_| std::fs::write(&path, input));
    match written {
        Ok(()) => path.display().to_string(),
        Err(e) => format!("(not written: {}: {e})", path.display()),
    }
}

/// Runs one input, catching a panic; the outcome and how long it took.
fn run_one(target: Target, input: &str, seed_path: &str) -> (Result<Outcome, String>, Duration) {
    let start = Instant::now();
    let r = panic::catch_unwind(AssertUnwindSafe(|| targets::run(target, input, seed_path)));
    let took = start.elapsed();
    (r.map_err(|_| LAST_PANIC.with(|p| p.borrow().clone())), took)
}

/// Runs inputs `from..to` in this process and reports every bad one.
fn worker(args: &Args, target: Target, from: u64, to: u64, verbose: bool) -> Stats {
    let seeds = seeds::seeds(target, args.corpus.as_deref());
    let mut stats = Stats::default();
    if seeds.is_empty() {
        println!("BAD {}: no seed inputs found", target.name());
        stats.bad += 1;
        return stats;
    }
    let out = std::io::stdout();
    for index in from..to {
        let (input, which) = mutate::input(target, &seeds, args.seed, index);
        let (result, took) = run_one(target, &input, &seeds[which].path);
        let problem = match result {
            Ok(Outcome::Loaded) => {
                stats.loaded += 1;
                None
            }
            Ok(Outcome::Rejected) => {
                stats.rejected += 1;
                None
            }
            Ok(Outcome::Finding(f)) => Some(format!("finding: {f}")),
            Err(p) => Some(p),
        };
        if verbose {
            println!(
                "{} seed {} index {}: {} ({} bytes, from {}, {:.3} s)",
                target.name(),
                args.seed,
                index,
                problem.as_deref().unwrap_or("ok"),
                input.len(),
                seeds[which].path,
                took.as_secs_f64()
            );
        }
        let problem = problem.or_else(|| {
            (took > SLOW).then(|| {
                stats.slow += 1;
                format!("slow: {:.1} s", took.as_secs_f64())
            })
        });
        if let Some(p) = problem {
            stats.bad += 1;
            let file = save(args, target, Some(index), &input);
            let mut out = out.lock();
            let _ = writeln!(
                out,
                "BAD {} --seed {} --index {}: {p} (input: {file})",
                target.name(),
                args.seed,
                index
            );
            let _ = out.flush();
        }
    }
    stats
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
        let (r, took) = run_one(t, &input, &path);
        let line = match &r {
            Ok(Outcome::Finding(f)) => format!("finding: {f}"),
            Ok(o) => format!("{o:?}"),
            Err(p) => p.clone(),
        };
        ok &= matches!(r, Ok(Outcome::Loaded | Outcome::Rejected));
        println!("{} {}: {line} ({:.3} s)", t.name(), path, took.as_secs_f64());
    }
    ok
}

/// How one worker process ended.
enum Ended {
    /// It ran every input: its counts (bad inputs already reported).
    Ran(Stats),
    /// It died without reporting (an abort: a stack overflow, an allocation failure).
    Died(String),
}

/// Runs inputs `from..to` of `target` in a worker process.
fn spawn_worker(args: &Args, target: Target, from: u64, to: u64) -> Ended {
    let exe = match std::env::current_exe() {
        Ok(e) => e,
        Err(e) => return Ended::Died(format!("cannot find this program: {e}")),
    };
    let mut cmd = Command::new(exe);
    cmd.arg(target.name())
        .args(["--seed", &args.seed.to_string()])
        .args(["--inputs", &to.to_string()])
        .args(["--from", &from.to_string()])
        .arg("--crashes")
        .arg(&args.crashes)
        .arg("--worker")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    if let Some(c) = &args.corpus {
        cmd.arg("--corpus").arg(c);
    }
    let mut child = match cmd.spawn() {
        Ok(c) => c,
        Err(e) => return Ended::Died(format!("cannot start a worker: {e}")),
    };
    let mut stats = None;
    if let Some(stdout) = child.stdout.take() {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            if let Some(rest) = line.strip_prefix("stats ") {
                let n: Vec<u64> = rest.split(' ').filter_map(|x| x.parse().ok()).collect();
                if let [loaded, rejected, bad, slow] = n[..] {
                    stats = Some(Stats {
                        loaded,
                        rejected,
                        bad,
                        slow,
                    });
                }
            } else {
                println!("{line}");
            }
        }
    }
    let mut stderr = String::new();
    if let Some(mut e) = child.stderr.take() {
        let _ = std::io::Read::read_to_string(&mut e, &mut stderr);
    }
    let status = child.wait();
    match (stats, status) {
        (Some(s), Ok(st)) if st.code().is_some_and(|c| c <= 1) => Ended::Ran(s),
        (_, st) => {
            let last = stderr.lines().rev().find(|l| !l.trim().is_empty());
            Ended::Died(format!(
                "worker died ({}): {}",
                st.map(|s| s.to_string()).unwrap_or_else(|e| e.to_string()),
                last.unwrap_or("no message")
            ))
        }
    }
}

/// Runs `from..to` in workers; a range whose worker dies is halved until the
/// input that kills it is found, which is then saved and reported.
fn run_range(args: &Args, target: Target, from: u64, to: u64) -> Stats {
    match spawn_worker(args, target, from, to) {
        Ended::Ran(s) => s,
        Ended::Died(why) if to - from == 1 => {
            let seeds = seeds::seeds(target, args.corpus.as_deref());
            let (input, _) = mutate::input(target, &seeds, args.seed, from);
            let file = save(args, target, Some(from), &input);
            println!(
                "BAD {} --seed {} --index {from}: {why} (input: {file})",
                target.name(),
                args.seed
            );
            Stats {
                bad: 1,
                ..Stats::default()
            }
        }
        Ended::Died(_) => {
            let mid = from + (to - from) / 2;
            let mut s = run_range(args, target, from, mid);
            s.add(run_range(args, target, mid, to));
            s
        }
    }
}

/// Runs `args.inputs` inputs of `target` on `args.jobs` worker processes and
/// prints the figures.
fn supervise(args: &Args, target: Target) -> bool {
    let n = args.inputs;
    let chunk = (n / (args.jobs as u64 * 16)).clamp(1_000, 200_000);
    let next = AtomicU64::new(0);
    let total = Mutex::new(Stats::default());
    let start = Instant::now();
    let seeds = seeds::seeds(target, args.corpus.as_deref()).len();
    eprintln!(
        "{}: {n} inputs from {seeds} seeds, seed {}, {} job(s)",
        target.name(),
        args.seed,
        args.jobs
    );
    std::thread::scope(|s| {
        for _ in 0..args.jobs {
            s.spawn(|| loop {
                let from = next.fetch_add(chunk, Ordering::SeqCst);
                if from >= n {
                    break;
                }
                let to = (from + chunk).min(n);
                let st = run_range(args, target, from, to);
                let mut t = total.lock().unwrap_or_else(|e| e.into_inner());
                t.add(st);
                let done = t.loaded + t.rejected + t.bad;
                eprintln!(
                    "  {}: {done}/{n} ({:.0}/s)",
                    target.name(),
                    done as f64 / start.elapsed().as_secs_f64().max(1e-9)
                );
            });
        }
    });
    let t = *total.lock().unwrap_or_else(|e| e.into_inner());
    let secs = start.elapsed().as_secs_f64();
    println!(
        "{}: {n} inputs in {secs:.1} s ({:.0} inputs/s, {} job(s)), seed {}: {} loaded, {} rejected, {} bad ({} slow)",
        target.name(),
        n as f64 / secs.max(1e-9),
        args.jobs,
        args.seed,
        t.loaded,
        t.rejected,
        t.bad,
        t.slow
    );
    t.bad == 0
}
