//! `fwdkin workspace`: sample the joint space within the limits, compute a
//! frame's position for every sample on all cores, and report the bounding
//! box, the maximum reach and the volume (or, for a planar arm, the area)
//! with an error estimate; optionally write the points and draw them.

use crate::common::{self, CmdResult, Format};
use crate::render::{self, Cloud, ImageFormat, JointSpace, PlaneAxes};
use fwdkin::workspace::{self, Chunk, Method, Options, RangeOverride, Size, Workspace, CHUNK};
use std::io::{self, Write};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;

/// Sampling method (`--method`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum MethodArg {
    /// Uniform random samples (xoshiro256**, seeded).
    Random,
    /// Sobol low-discrepancy points (Joe–Kuo, digitally shifted by the seed).
    Sobol,
    /// A regular grid, k values per joint (k^dof ≤ N), limits included.
    Grid,
}

/// Arguments of `fwdkin workspace`.
#[derive(clap::Args)]
pub struct Args {
    /// The model: a .toml or .urdf file, or builtin:NAME.
    pub model: String,
    /// The frame whose positions make the workspace (default: the end effector).
    #[arg(long, value_name = "NAME")]
    pub frame: Option<String>,
    /// Number of joint-space samples.
    #[arg(long, value_name = "N", default_value_t = 1_000_000,
          value_parser = crate::values::at_least_one_u64)]
    pub samples: u64,
    /// Seed of random and Sobol sampling (same seed, same output, any thread count).
    #[arg(long, value_name = "S", default_value_t = 0)]
    pub seed: u64,
    /// How joint space is sampled.
    #[arg(long, value_enum, default_value_t = MethodArg::Random)]
    pub method: MethodArg,
    /// Range of a joint, replacing its limits or giving one to a joint
    /// without (`q1=-3.14:3.14`, `q2=-90deg:90deg`); repeatable.
    #[arg(long = "range", value_name = "JOINT=LO:HI", allow_hyphen_values = true)]
    pub range: Vec<String>,
    /// Write every position: .csv (x,y,z) or .ply (ASCII point cloud).
    #[arg(long, value_name = "FILE")]
    pub out: Option<String>,
    /// Draw the workspace: .png or .svg.
    #[arg(long, value_name = "FILE")]
    pub plot: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// Points kept for a picture at most (every k-th sample): enough to show
/// the shape and its density; an SVG holds one element per point.
const PLOT_POINTS_PNG: u64 = 25_000;
const PLOT_POINTS_SVG: u64 = 6_000;

/// A sample kept for the picture: its index, position and first two joint values.
type Kept = (u64, [f64; 3], [f64; 2]);

/// Which kind of points file `--out` names.
#[derive(Clone, Copy, PartialEq, Eq)]
enum OutKind {
    Csv,
    Ply,
}

/// Runs `fwdkin workspace`.
pub fn run(args: Args) -> CmdResult {
    let out_kind = match &args.out {
        None => None,
        Some(p) if p.to_ascii_lowercase().ends_with(".csv") => Some(OutKind::Csv),
        Some(p) if p.to_ascii_lowercase().ends_with(".ply") => Some(OutKind::Ply),
        Some(p) => return Err(format!("--out '{p}': expected a .csv or .ply file name")),
    };
    if let Some(p) = &args.plot {
        ImageFormat::of(p)?;
        // Said now, not after minutes of sampling.
        render::check_writable(p)?;
    }
    let model = common::load_model(&args.model)?;
    let ranges = args
        .range
        .iter()
        // The library's location is within the spec; the flag is ours to name.
        .map(|r| RangeOverride::parse(r).map_err(|e| format!("--range:{e}")))
        .collect::<Result<Vec<_>, _>>()?;
    let options = Options {
        frame: args.frame.clone(),
        method: match args.method {
            MethodArg::Random => Method::Random,
            MethodArg::Sobol => Method::Sobol,
            MethodArg::Grid => Method::Grid,
        },
        samples: args.samples,
        seed: args.seed,
        ranges,
    };
    // Checks the options (frame, ranges) before any work or file is made.
    workspace::joint_ranges(&model, &options.ranges)
        .map_err(|e| with_range_hint(&e, &model, &options.ranges))?;

    crate::limits::SAMPLES.check(args.samples)?;

    let dof = model.dof();
    let most = match args.plot.as_deref().map(ImageFormat::of) {
        Some(Ok(ImageFormat::Svg)) => PLOT_POINTS_SVG,
        _ => PLOT_POINTS_PNG,
    };
    let stride = args.samples.div_ceil(most).max(1);
    // --out streams: chunks are written in sample order as they finish,
    // holding at most one wave of them.
    let points_out = match (out_kind, &args.out) {
        (Some(kind), Some(path)) => Some(Mutex::new(PointsFile::create(
            path, kind, &model, &options,
        )?)),
        _ => None,
    };
    let kept_for_plot: Mutex<Vec<Kept>> = Mutex::new(Vec::new());
    let meter = std::sync::Arc::new(crate::limits::Meter::new(args.samples, "samples"));
    let stop = AtomicBool::new(false);
    crate::limits::watch_ctrl_c();
    let observer = |c: &Chunk<'_>| {
        let n = c.positions.len();
        if crate::limits::interrupted() {
            stop.store(true, Ordering::Relaxed);
        }
        if let Some(file) = &points_out {
            let mut file = file.lock().unwrap_or_else(|p| p.into_inner());
            file.add(c.first / CHUNK as u64, c.positions);
            if file.error.is_some() {
                stop.store(true, Ordering::Relaxed);
            }
        }
        if args.plot.is_some() {
            let mut mine = Vec::new();
            for i in 0..n {
                let index = c.first + i as u64;
                if index % stride == 0 {
                    let q2 = if dof >= 2 {
                        [c.q[i], c.q[n + i]]
                    } else {
                        [0.0; 2]
                    };
                    mine.push((index, c.positions[i], q2));
                }
            }
            kept_for_plot
                .lock()
                .unwrap_or_else(|p| p.into_inner())
                .extend(mine);
        }
        meter.add(n as u64);
    };

    let display =
        crate::limits::Progress::start(crate::limits::show_progress(args.quiet), meter.clone());
    let result = workspace::sample_until(&model, &options, Some(&observer), &stop);
    drop(display);
    let written = match points_out {
        Some(file) => Some(
            file.into_inner()
                .unwrap_or_else(|p| p.into_inner())
                .finish()?,
        ),
        None => None,
    };
    let result = result.map_err(|e| {
        if !crate::limits::interrupted() {
            return with_range_hint(&e, &model, &options.ranges);
        }
        let kept = match (&args.out, written) {
            (Some(path), Some(n)) => format!("; {path} holds the first {n} points"),
            _ => String::new(),
        };
        format!("{e} (Ctrl-C){kept}; no measure was made")
    })?;

    if let Some(path) = &args.plot {
        let mut kept = kept_for_plot
            .into_inner()
            .unwrap_or_else(|p| p.into_inner());
        kept.sort_by_key(|k| k.0);
        plot(
            path,
            model.name(),
            &result,
            &kept,
            model.base().value.translation,
        )?;
    }
    print_result(&args, &model, &result)
}

/// `e` with how to give a range on this command line: the library says which
/// range is missing or unusable, the CLI names its `--range` flag.
fn with_range_hint(e: &fwdkin::Error, model: &fwdkin::Model, ranges: &[RangeOverride]) -> String {
    match workspace::range_needed(model, ranges) {
        Some(name) => format!("{e}, e.g. --range {name}=LO:HI"),
        None if matches!(e, fwdkin::Error::NotFinite { .. }) => {
            format!("{e} (with --range JOINT=LO:HI)")
        }
        None => e.to_string(),
    }
}

/// A `--out` file written while the samples are computed: chunks arrive in
/// any order within a wave and are written in sample order.
struct PointsFile {
    path: String,
    kind: OutKind,
    out: io::BufWriter<std::fs::File>,
    /// Where the PLY vertex count is, and the planned count written there:
    /// a run stopped early writes its own count over it.
    count_at: u64,
    planned: u64,
    /// The next chunk to write, and the later ones that came first.
    next: u64,
    pending: std::collections::BTreeMap<u64, Vec<[f64; 3]>>,
    written: u64,
    error: Option<String>,
}

impl PointsFile {
    fn create(
        path: &str,
        kind: OutKind,
        model: &fwdkin::Model,
        options: &Options,
    ) -> Result<PointsFile, String> {
        let file = std::fs::File::create(path)
            .map_err(|e| format!("cannot create {path}: {}", fwdkin::error::io_reason(&e)))?;
        let mut out = io::BufWriter::new(file);
        let frame = match &options.frame {
            Some(name) => name.clone(),
            None => model
                .end_effector_frames()
                .first()
                .map_or_else(String::new, |&f| model.frames()[f.index()].name.clone()),
        };
        let header = match kind {
            OutKind::Csv => "x,y,z\n".to_string(),
            OutKind::Ply => format!(
                "ply\nformat ascii 1.0\ncomment fwdkin workspace of {}, frame {} ({}, seed {})\n\
                 element vertex ",
                fwdkin::escape::comment_text(model.name()),
                fwdkin::escape::comment_text(&frame),
                options.method,
                options.seed,
            ),
        };
        let count_at = header.len() as u64;
        let planned = workspace::planned_samples(model, options).map_err(|e| e.to_string())?;
        let mut text = header;
        if kind == OutKind::Ply {
            text.push_str(&format!(
                "{planned}\nproperty double x\nproperty double y\nproperty double z\nend_header\n"
            ));
        }
        out.write_all(text.as_bytes())
            .map_err(|e| format!("cannot write {path}: {}", fwdkin::error::io_reason(&e)))?;
        Ok(PointsFile {
            path: path.to_string(),
            kind,
            out,
            count_at,
            planned,
            next: 0,
            pending: Default::default(),
            written: 0,
            error: None,
        })
    }

    /// Takes chunk number `chunk`; writes it and every waiting chunk after it
    /// once all before it are written.
    fn add(&mut self, chunk: u64, positions: &[[f64; 3]]) {
        if self.error.is_some() {
            return;
        }
        self.pending.insert(chunk, positions.to_vec());
        while let Some(points) = self.pending.remove(&self.next) {
            self.next += 1;
            let sep = if self.kind == OutKind::Csv { ',' } else { ' ' };
            for p in &points {
                if let Err(e) = writeln!(self.out, "{}{sep}{}{sep}{}", p[0], p[1], p[2]) {
                    self.error = Some(format!(
                        "cannot write {}: {}",
                        self.path,
                        fwdkin::error::io_reason(&e)
                    ));
                    return;
                }
            }
            self.written += points.len() as u64;
        }
    }

    /// Flushes the file and writes the PLY vertex count; the points written.
    fn finish(mut self) -> Result<u64, String> {
        use std::io::{Seek, SeekFrom};
        if let Some(e) = self.error {
            return Err(e);
        }
        let werr = |e: io::Error| {
            format!(
                "cannot write {}: {}",
                self.path,
                fwdkin::error::io_reason(&e)
            )
        };
        self.out.flush().map_err(werr)?;
        if self.kind == OutKind::Ply && self.written != self.planned {
            // Stopped early: the real count over the planned one, padded with
            // spaces (PLY header words are whitespace-separated).
            let width = self.planned.to_string().len();
            let file = self.out.get_mut();
            file.seek(SeekFrom::Start(self.count_at)).map_err(werr)?;
            write!(file, "{:<width$}", self.written).map_err(werr)?;
        }
        Ok(self.written)
    }
}

fn plot(path: &str, spec: &str, w: &Workspace, kept: &[Kept], base: [f64; 3]) -> CmdResult {
    let points: Vec<[f64; 3]> = kept.iter().map(|k| k.1).collect();
    let title = format!("{spec}: workspace of frame {}", w.frame);
    let subtitle = format!(
        "{} · {} of {} samples shown ({}, seed {})",
        size_text(w),
        points.len(),
        w.samples,
        w.method,
        w.seed
    );
    match &w.size {
        Size::Area { normal, .. } => {
            let values: Vec<f64> = points.iter().map(|p| dist(*p, base)).collect();
            let (u, v, names) = workspace::plane::drawing_axes(*normal);
            let cloud = Cloud {
                points: &points,
                values: &values,
                value_title: "distance from base (m)".into(),
                title,
                subtitle,
                plane: Some(PlaneAxes {
                    origin: base,
                    u,
                    w: v,
                    names,
                }),
            };
            let q: Vec<[f64; 2]> = kept.iter().map(|k| k.2).collect();
            let joints = (w.ranges.len() == 2).then(|| JointSpace {
                names: [w.ranges[0].name.clone(), w.ranges[1].name.clone()],
                ranges: [
                    (w.ranges[0].lower, w.ranges[0].upper),
                    (w.ranges[1].lower, w.ranges[1].upper),
                ],
                q: &q,
            });
            render::draw_workspace(path, &cloud, joints.as_ref())
        }
        Size::Volume { .. } => {
            let values: Vec<f64> = points.iter().map(|p| p[2]).collect();
            let cloud = Cloud {
                points: &points,
                values: &values,
                value_title: "height z (m)".into(),
                title,
                subtitle,
                plane: None,
            };
            render::draw_workspace(path, &cloud, None)
        }
    }
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

fn size_text(w: &Workspace) -> String {
    match &w.size {
        Size::Volume { m3, error } => format!("volume {} ± {} m³", sig(*m3), sig(*error)),
        Size::Area { m2, error, .. } => format!("area {} ± {} m²", sig(*m2), sig(*error)),
    }
}

/// Four significant digits.
fn sig(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let digits = (3 - x.abs().log10().floor() as i32).max(0) as usize;
    format!("{x:.digits$}")
}

fn vec_text(v: [f64; 3]) -> String {
    format!("{:>10.6} {:>10.6} {:>10.6}", v[0], v[1], v[2])
}

fn print_result(args: &Args, model: &fwdkin::Model, w: &Workspace) -> CmdResult {
    match args.format {
        Format::Json => common::out_str(&(common::json_with_model(model.name(), w)? + "\n")),
        Format::Text => {
            let (name, value, error, unit) = match &w.size {
                Size::Volume { m3, error } => ("volume", *m3, *error, "m³"),
                Size::Area { m2, error, .. } => ("area", *m2, *error, "m²"),
            };
            let text = format!(
                "workspace of {} (frame {})\n\
                 samples    {} ({}, seed {})\n\
                 bbox min   {} m\n\
                 bbox max   {} m\n\
                 max reach  {:.6} m\n\
                 {name:<10} {} ± {} {unit}\n\
                 cells      {} occupied, {:.4} m\n",
                model.name(),
                w.frame,
                w.samples,
                w.method,
                w.seed,
                vec_text(w.bbox_min),
                vec_text(w.bbox_max),
                w.max_reach,
                sig(value),
                sig(error),
                w.occupied_cells,
                w.cell[0],
            );
            common::out_str(&text)
        }
    }
}
