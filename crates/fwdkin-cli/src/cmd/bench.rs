//! `fwdkin bench`: what FK costs for a model on this machine.
//!
//! On random configurations within the joint limits (±π rad or ±1 m where
//! there are none; fixed seed) it times, as medians over repeated runs:
//! single-configuration FK of every link and frame
//! ([`fwdkin::Model::forward_kinematics`]), and batched FK of the
//! end-effector frames' poses ([`fwdkin::batch::BatchFk`]) on one
//! thread and on `--threads` threads, the geometric Jacobian of the deepest
//! end-effector frame (alone, with FK in one pass, batched), and loading
//! the model from its file (`load_us`: the median, or minimum, of at least
//! [`LOAD_MIN_LOADS`] loads spanning at least [`LOAD_MIN_SECONDS`]).

use crate::common::{self, CmdResult, Format};
use fwdkin::batch::{BatchFk, BatchJacobian};
use fwdkin::jacobian::{Jacobian, Reference};
use fwdkin::{Model, Pose};
use std::hint::black_box;
use std::time::Instant;

/// Arguments of `fwdkin bench`.
#[derive(clap::Args)]
pub struct Args {
    /// The model: a .toml or .urdf file, or builtin:NAME.
    pub model: String,
    /// Number of random configurations (one batch).
    #[arg(long, default_value_t = 4096, value_parser = crate::values::at_least_one)]
    pub configs: usize,
    /// Threads for the parallel batch (default: all cores).
    #[arg(long, value_parser = crate::values::threads)]
    pub threads: Option<usize>,
    /// Timed repetitions per measurement (the median is reported).
    #[arg(long, default_value_t = 15, value_parser = crate::values::at_least_one)]
    pub reps: usize,
    /// Which statistic of the repetitions to report: the median (default),
    /// or the minimum (closer to the true cost on a busy, shared machine).
    #[arg(long, value_enum, default_value_t = Statistic::Median)]
    pub statistic: Statistic,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// No progress display (shown on a terminal: which measurement runs).
    #[arg(long)]
    pub quiet: bool,
}

/// The statistic reported over the repetitions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Statistic {
    /// The median.
    Median,
    /// The minimum.
    Min,
}

/// Random configurations within the limits ([`fwdkin::random`]: ±π for
/// angles and ±1 m for lengths without limits), structure of arrays
/// (`qs[v * n + i]`), from a fixed seed: the same configurations every run.
fn random_configs(model: &Model, n: usize) -> Vec<f64> {
    let mut rng = fwdkin::random::Rng::new(0x9E37_79B9_7F4A_7C15);
    fwdkin::random::random_configurations_soa(model, n, &mut rng)
}

/// Median (or minimum) over `reps` runs of `f` of the time per item, in ns;
/// each run repeats `f` (which handles `items` items) for at least 2 ms.
/// The warm-up run's error (a configuration whose FK overflows) is returned
/// before anything is timed.
fn time_ns(
    stat: Statistic,
    reps: usize,
    items: usize,
    mut f: impl FnMut() -> fwdkin::Result<()>,
) -> Result<f64, String> {
    // Warm-up, and the check that every configuration evaluates.
    f().map_err(|e| format!("a random configuration within the limits: {e}"))?;
    let start = Instant::now();
    let _ = f();
    let once = start.elapsed().as_secs_f64().max(1e-9);
    let passes = ((2e-3 / once).ceil() as usize).max(1);
    // Ctrl-C ends the repetitions early; `run` then reports the interruption.
    let mut samples: Vec<f64> = (0..reps.max(1))
        .take_while(|&i| i == 0 || !crate::limits::interrupted())
        .map(|_| {
            let t = Instant::now();
            for _ in 0..passes {
                // Same inputs as the checked warm-up: no error here.
                let _ = f();
            }
            t.elapsed().as_secs_f64() * 1e9 / (passes * items) as f64
        })
        .collect();
    samples.sort_by(f64::total_cmp);
    Ok(match stat {
        Statistic::Median => samples[samples.len() / 2],
        Statistic::Min => samples[0],
    })
}

/// At least this many timed loads for `load_us`...
const LOAD_MIN_LOADS: usize = 10;
/// ...spanning at least this many seconds...
const LOAD_MIN_SECONDS: f64 = 0.2;
/// ...but no more loads once this many seconds have passed (a huge model).
const LOAD_MAX_SECONDS: f64 = 2.0;

/// Median (or minimum) time of loading `spec` from disk into a model
/// (parse, validate, build: what the command itself did first), in µs, over
/// at least [`LOAD_MIN_LOADS`] loads and [`LOAD_MIN_SECONDS`] (at most
/// [`LOAD_MAX_SECONDS`] once one load has been timed).
fn time_load_us(spec: &str, stat: Statistic) -> Result<f64, String> {
    let start = Instant::now();
    let mut samples = Vec::new();
    loop {
        let t = Instant::now();
        let model =
            fwdkin::load_with_options(spec, common::load_options()).map_err(|e| e.to_string())?;
        samples.push(t.elapsed().as_secs_f64() * 1e6);
        drop(black_box(model));
        let elapsed = start.elapsed().as_secs_f64();
        let enough = samples.len() >= LOAD_MIN_LOADS && elapsed >= LOAD_MIN_SECONDS;
        if enough || elapsed >= LOAD_MAX_SECONDS || crate::limits::interrupted() {
            break;
        }
    }
    samples.sort_by(f64::total_cmp);
    Ok(match stat {
        Statistic::Median => samples[samples.len() / 2],
        Statistic::Min => samples[0],
    })
}

/// Checks `--configs` and `--reps` against their limits, and the memory the
/// configurations and poses take, before anything is allocated.
fn check_sizes(args: &Args, dof: usize, frames: usize) -> CmdResult {
    use crate::limits::{CONFIGS, MEMORY, REPS};
    CONFIGS.check(args.configs as u64)?;
    REPS.check(args.reps as u64)?;
    // Per configuration: q twice (batch and one Vec each), a Vec header, the poses.
    let per_config = (2 * dof * size_of::<f64>() + size_of::<Vec<f64>>())
        .saturating_add(frames.saturating_mul(size_of::<Pose>()));
    let bytes = (args.configs as u64).saturating_mul(per_config as u64);
    let max = MEMORY.max()?;
    if bytes > max {
        return Err(format!(
            "--configs {} needs about {} MB for this model, over the limit of {} MB \
             (set {}={bytes} to allow it)",
            args.configs,
            bytes >> 20,
            max >> 20,
            MEMORY.env
        ));
    }
    Ok(())
}

/// Runs `fwdkin bench`.
pub fn run(args: Args) -> CmdResult {
    let model = crate::common::load_model(&args.model)?;
    model.require_numeric().map_err(|e| e.to_string())?;
    // --configs, --reps and --threads are checked by their value parsers.
    let threads = args
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let n = args.configs;
    let dof = model.dof();
    let ee = model.end_effector_frames();
    check_sizes(&args, dof, ee.len())?;
    crate::limits::watch_ctrl_c();
    // Progress: the measurements done, of MEASUREMENTS, and the one running.
    let meter = std::sync::Arc::new(crate::limits::Meter::new(MEASUREMENTS, "measurements"));
    let display =
        crate::limits::Progress::start(crate::limits::show_progress(args.quiet), meter.clone());
    meter.phase("random configurations", 0);
    let qs = random_configs(&model, n);
    let configs: Vec<Vec<f64>> = (0..n)
        .map(|i| (0..dof).map(|v| qs[v * n + i]).collect())
        .collect();

    let mut data = model.data();
    meter.phase("single configuration, all frames", 0);
    let single = time_ns(args.statistic, args.reps, n, || {
        for q in &configs {
            model.forward_kinematics(black_box(q), &mut data)?;
        }
        black_box(&data.o_m_frame);
        Ok(())
    })?;

    let batch = BatchFk::new(&model, &ee).map_err(|e| e.to_string())?;
    let mut out = vec![Pose::IDENTITY; n * ee.len()];
    meter.phase("batch, end-effector poses, 1 thread", 1);
    let one_thread = time_ns(args.statistic, args.reps, n, || {
        batch.poses(black_box(&qs), &mut out)?;
        black_box(&out);
        Ok(())
    })?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| format!("cannot start {threads} threads: {e}"))?;
    meter.phase(&format!("batch, end-effector poses, {threads} threads"), 2);
    let all_threads = pool.install(|| {
        time_ns(args.statistic, args.reps, n, || {
            batch.par_poses(black_box(&qs), &mut out)?;
            black_box(&out);
            Ok(())
        })
    })?;

    // The geometric Jacobian (base axes) of the deepest end-effector frame:
    // alone, after FK (as a controller calls both), and batched across
    // configurations (at most JACOBIAN_BATCH of them: 6·nv numbers each).
    let jac_frame = model
        .deepest_frame(&ee)
        .ok_or("the model has no end-effector frame")?;
    let mut jac = Jacobian::zeros(model.nv());
    meter.phase("Jacobian", 3);
    let jacobian = time_ns(args.statistic, args.reps, n, || {
        for q in &configs {
            model.jacobian_into(
                black_box(q),
                jac_frame,
                Reference::WorldAligned,
                &mut data,
                &mut jac,
            )?;
        }
        black_box(&jac);
        Ok(())
    })?;
    meter.phase("FK + Jacobian", 4);
    let fk_jacobian = time_ns(args.statistic, args.reps, n, || {
        for q in &configs {
            model.forward_kinematics_jacobian(
                black_box(q),
                jac_frame,
                Reference::WorldAligned,
                &mut data,
                &mut jac,
            )?;
        }
        black_box(&jac);
        Ok(())
    })?;
    let m = n.min(JACOBIAN_BATCH);
    let batch_jac = BatchJacobian::new(&model, jac_frame).map_err(|e| e.to_string())?;
    let jac_qs = fwdkin::batch::to_soa(&model, &configs[..m]).map_err(|e| e.to_string())?;
    let mut jac_out = vec![0.0; m * 6 * model.nv()];
    meter.phase("batch Jacobian", 5);
    let batch_jacobian = time_ns(args.statistic, args.reps, m, || {
        batch_jac.jacobians(black_box(&jac_qs), &mut jac_out)?;
        black_box(&jac_out);
        Ok(())
    })?;

    meter.phase("loading the model", 6);
    let load_us = time_load_us(&args.model, args.statistic)?;

    meter.phase("", MEASUREMENTS);
    drop(display);
    if crate::limits::interrupted() {
        return Err("interrupted (Ctrl-C) before the measurements were complete".into());
    }
    let ee_names: Vec<&str> = ee
        .iter()
        .map(|&f| model.frames()[f.index()].name.as_str())
        .collect();
    match args.format {
        Format::Json => common::out_json(&Report {
            model: model.name(),
            dof,
            links: model.links().len(),
            frames: model.frames().len(),
            ee_frames: &ee_names,
            configs: n,
            reps: args.reps,
            statistic: if args.statistic == Statistic::Min {
                "min"
            } else {
                "median"
            },
            single_all_frames_ns: round2(single),
            batch_ee_ns_per_config: round2(one_thread),
            batch_ee_ns_per_config_all_threads: round2(all_threads),
            threads,
            isa: fwdkin::isa(),
            jacobian_frame: &model.frames()[jac_frame.index()].name,
            jacobian_ns: round2(jacobian),
            fk_jacobian_ns: round2(fk_jacobian),
            batch_jacobian_ns_per_config: round2(batch_jacobian),
            load_us: round2(load_us),
        })?,
        Format::Text => {
            crate::outln!(
                "model {}: {dof} joint variables, {} links, {} frames",
                model.name(),
                model.links().len(),
                model.frames().len()
            );
            crate::outln!(
                "{n} random configurations within the limits, {} of {} runs",
                if args.statistic == Statistic::Min {
                    "minimum"
                } else {
                    "median"
                },
                args.reps
            );
            let shown: Vec<&str> = ee_names.iter().take(4).copied().collect();
            let more = ee_names.len().saturating_sub(shown.len());
            crate::outln!(
                "end-effector frames: {}{}",
                shown.join(", "),
                if more > 0 {
                    format!(" and {more} more")
                } else {
                    String::new()
                }
            );
            crate::outln!("instruction set (batches):             {}", fwdkin::isa());
            crate::outln!("single configuration, all frames:      {single:9.1} ns");
            crate::outln!(
                "batch, end-effector poses, 1 thread:   {one_thread:9.1} ns per configuration"
            );
            crate::outln!(
                "batch, end-effector poses, {threads} thread{}: {all_threads:9.1} ns per configuration",
                if threads == 1 { " " } else { "s" }
            );
            crate::outln!(
                "Jacobian of {} (base axes):        {jacobian:9.1} ns",
                model.frames()[jac_frame.index()].name
            );
            crate::outln!("FK + Jacobian:                         {fk_jacobian:9.1} ns");
            crate::outln!(
                "batch Jacobian, 1 thread:              {batch_jacobian:9.1} ns per configuration"
            );
            crate::outln!("load (file to model):                  {load_us:9.1} µs");
        }
    }
    Ok(())
}

/// What `fwdkin bench --format json` prints, in this key order (scripts
/// read these keys: see the README's performance section).
#[derive(serde::Serialize)]
struct Report<'a> {
    model: &'a str,
    dof: usize,
    links: usize,
    frames: usize,
    ee_frames: &'a [&'a str],
    configs: usize,
    reps: usize,
    statistic: &'static str,
    single_all_frames_ns: f64,
    batch_ee_ns_per_config: f64,
    batch_ee_ns_per_config_all_threads: f64,
    threads: usize,
    isa: &'static str,
    jacobian_frame: &'a str,
    jacobian_ns: f64,
    fk_jacobian_ns: f64,
    batch_jacobian_ns_per_config: f64,
    /// Loading the model from its file, in µs (not ns: a URDF takes tens of them).
    load_us: f64,
}

/// How many measurements `bench` makes (its progress display counts them).
const MEASUREMENTS: u64 = 7;

/// How many configurations the batched Jacobian is timed on (its output is
/// 6·nv numbers per configuration).
const JACOBIAN_BATCH: usize = 4096;

fn round2(x: f64) -> f64 {
    (x * 100.0).round() / 100.0
}
