//! `fwdkin fk`: the pose of the end effector, or of chosen frames, for joint values q.

use crate::common::{self, CmdResult, Format, FramesOutput, Repr};
use crate::limits::{Meter, Progress, LINE};
use fwdkin::{Data, FrameId, Model, Pose};
use std::io::{self, BufRead, Read, Write};
use std::sync::Arc;

/// Which frames `--frames` prints.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum FrameSet {
    /// The end effector: the `tool` frame, or the leaf links of a tree.
    Ee,
    /// Every frame of the model, in model order.
    All,
}

/// Arguments of `fwdkin fk`.
#[derive(clap::Args)]
pub struct Args {
    /// The model: a .toml or .urdf file, or builtin:NAME.
    pub model: String,
    /// Joint values: comma-separated numbers in the model's joint order
    /// (`-0.5,1.2`; `pi/2` works too), or a JSON object from joint name to
    /// value (missing joints are 0). Omitted: all zeros.
    #[arg(
        long,
        allow_hyphen_values = true,
        value_name = "VALUES",
        conflicts_with = "q_file"
    )]
    pub q: Option<String>,
    /// Read many configurations, one per line (comma-separated; `-` for
    /// stdin; blank lines and `#` comments skipped). JSON Lines with --format json.
    #[arg(long, value_name = "FILE")]
    pub q_file: Option<String>,
    /// Which frames to print: `ee` (the tool frame, or the leaf links) or `all`.
    #[arg(long, value_enum, default_value_t = FrameSet::Ee, conflicts_with = "frame")]
    pub frames: FrameSet,
    /// Print this frame (repeatable; replaces --frames).
    #[arg(long = "frame", value_name = "NAME")]
    pub frame: Vec<String>,
    /// Express every pose in this frame of the model instead of the world (base) frame.
    #[arg(long, value_name = "FRAME")]
    pub relative_to: Option<String>,
    /// Read and print angles in degrees.
    #[arg(long)]
    pub deg: bool,
    /// Joint values outside their limits are an error, not a warning.
    #[arg(long)]
    pub strict: bool,
    /// How to write each pose.
    #[arg(long, value_enum, default_value_t = Repr::Matrix)]
    pub repr: Repr,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// No progress display (shown on a terminal while a --q-file that is a
    /// regular file is read: bytes read of its size).
    #[arg(long)]
    pub quiet: bool,
}

/// Runs `fwdkin fk`.
pub fn run(args: Args) -> CmdResult {
    let model = common::load_model(&args.model)?;
    model.require_numeric().map_err(|e| e.to_string())?;
    let frames = selected_frames(&model, &args)?;
    let reference = match &args.relative_to {
        Some(name) => Some(model.frame_id(name).map_err(|e| e.to_string())?),
        None => None,
    };
    if args.repr == Repr::Planar {
        // x = [px, py, φ] only means something for a chain moving in the x-y plane.
        for &f in frames.iter().chain(&reference) {
            fwdkin::analysis::check_planar(&model, Some(f)).map_err(|e| {
                format!(
                    "--repr planar: frame '{}': {e}",
                    model.frames()[f.index()].name
                )
            })?;
        }
    }
    let mut fk = Fk {
        model: &model,
        args: &args,
        frames,
        reference,
        data: model.data(),
    };
    let stdout = io::stdout();
    let mut out = stdout.lock();
    match &args.q_file {
        None => {
            let q = match &args.q {
                Some(text) => common::parse_q(&model, text).map_err(|e| format!("--q: {e}"))?,
                None => model.neutral_q(),
            };
            fk.print(&mut out, &q, None)
        }
        Some(path) => {
            // Buffered: a line-buffered stdout costs a system call per pose.
            // `stream` flushes whenever it waits for input.
            let mut out = io::BufWriter::with_capacity(1 << 16, out);
            if path == "-" {
                fk.stream(
                    io::stdin().lock(),
                    "<stdin>",
                    &mut out,
                    &Meter::new(0, "bytes"),
                )
            } else {
                let reason =
                    |e: io::Error| format!("cannot read {path}: {}", fwdkin::error::io_reason(&e));
                let file = std::fs::File::open(path).map_err(reason)?;
                let meta = file.metadata().map_err(reason)?;
                if meta.is_dir() {
                    return Err(format!("cannot read {path}: is a directory"));
                }
                // Progress only where the size is known: a regular file (a
                // FIFO or a device has no size to count towards).
                let meter = Arc::new(Meter::new(meta.len(), "bytes"));
                let show = meta.is_file() && crate::limits::show_progress(args.quiet);
                let _display = Progress::start(show, meter.clone());
                fk.stream(file, path, &mut out, &meter)
            }
        }
    }
}

/// The frames to print, in output order, without repeats.
fn selected_frames(model: &Model, args: &Args) -> Result<Vec<FrameId>, String> {
    let mut frames: Vec<FrameId> = Vec::new();
    if args.frame.is_empty() {
        frames = match args.frames {
            FrameSet::Ee => model.end_effector_frames(),
            FrameSet::All => model.frame_ids().collect(),
        };
    } else {
        for name in &args.frame {
            let f = model.frame_id(name).map_err(|e| e.to_string())?;
            if !frames.contains(&f) {
                frames.push(f);
            }
        }
    }
    if frames.is_empty() {
        return Err(format!(
            "model '{}' has no end-effector frame; choose one with --frame NAME or use --frames all",
            model.name()
        ));
    }
    Ok(frames)
}

/// One `fk` invocation: the model, what to print, and the scratch space
/// reused for every configuration.
struct Fk<'a> {
    model: &'a Model,
    args: &'a Args,
    frames: Vec<FrameId>,
    reference: Option<FrameId>,
    data: Data,
}

impl Fk<'_> {
    /// Computes and prints one configuration `q_user` (in the user's units);
    /// `context` (`file:line`) prefixes errors and warnings.
    fn print(&mut self, out: &mut impl Write, q_user: &[f64], context: Option<&str>) -> CmdResult {
        let prefix = |e: String| match context {
            Some(c) => format!("{c}: {e}"),
            None => e,
        };
        let model = self.model;
        let q = common::to_si(model, q_user, self.args.deg);
        model.check_q(&q).map_err(|e| prefix(e.to_string()))?;
        common::check_limits(model, &q, q_user, self.args.deg, self.args.strict, context)?;
        model
            .forward_kinematics(&q, &mut self.data)
            .map_err(|e| prefix(e.to_string()))?;
        let data = &self.data;
        // reference_T_frame, or world_T_frame: the library's placements.
        let poses: Vec<(&str, Pose)> = self
            .frames
            .iter()
            .map(|&f| {
                let pose = match self.reference {
                    Some(r) => data.relative_pose(r, f),
                    None => data.frame(f),
                };
                pose.map(|p| (model.frames()[f.index()].name.as_str(), p))
            })
            .collect::<fwdkin::Result<_>>()
            .map_err(|e| prefix(e.to_string()))?;
        let reference = match self.reference {
            Some(r) => model.frames()[r.index()].name.as_str(),
            None => "world",
        };
        let result = FramesOutput {
            model,
            q_user,
            frames: &poses,
            reference,
            repr: self.args.repr,
            deg: self.args.deg,
        };
        common::print_frames(out, &result, self.args.format).map_err(prefix)
    }

    /// Evaluates one configuration per line of `input` (named `name` in
    /// errors), printing each result as soon as it is computed.
    ///
    /// Memory is one line at most: a line longer than [`LINE`] is an error
    /// at that line (so `/dev/zero` ends at once). Ctrl-C stops between two
    /// lines, after the output so far is flushed: every line written is whole.
    fn stream(
        &mut self,
        input: impl Read,
        name: &str,
        out: &mut impl Write,
        meter: &Meter,
    ) -> CmdResult {
        let max = LINE.max()?;
        crate::limits::watch_ctrl_c();
        let mut input = io::BufReader::with_capacity(1 << 16, input);
        let mut bytes = Vec::new();
        let mut number = 0u64;
        loop {
            // About to wait for input: whoever sent the last lines gets their poses now.
            if input.buffer().is_empty() {
                out.flush().map_err(common::write_error)?;
            }
            if crate::limits::interrupted() {
                out.flush().map_err(common::write_error)?;
                return Err(format!(
                    "interrupted (Ctrl-C) after {name}:{number}; the output so far is complete"
                ));
            }
            bytes.clear();
            let read = (&mut input)
                .take(max.saturating_add(1))
                .read_until(b'\n', &mut bytes)
                .map_err(|e| {
                    format!(
                        "{name}:{}: cannot read: {}",
                        number + 1,
                        fwdkin::error::io_reason(&e)
                    )
                })?;
            if read == 0 {
                break;
            }
            meter.add(read as u64);
            number += 1;
            let context = format!("{name}:{number}");
            let body = bytes.strip_suffix(b"\n").unwrap_or(&bytes);
            if body.len() as u64 > max {
                return Err(format!(
                    "{context}: line longer than the limit of {max} bytes (set {}={} to allow longer lines)",
                    LINE.env,
                    max.saturating_mul(16)
                ));
            }
            let line = std::str::from_utf8(body).map_err(|e| {
                format!(
                    "{context}:{}: not UTF-8",
                    String::from_utf8_lossy(&body[..e.valid_up_to()])
                        .chars()
                        .count()
                        + 1
                )
            })?;
            let text = line.trim();
            // A JSON object may hold '#' in a joint name; other lines end at a comment.
            let text = if text.starts_with('{') {
                text
            } else {
                text.split('#').next().unwrap_or("").trim()
            };
            if text.is_empty() {
                continue;
            }
            let q = common::parse_q(self.model, text).map_err(|e| format!("{context}: {e}"))?;
            self.print(out, &q, Some(&context))?;
        }
        out.flush().map_err(common::write_error)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(format: Format) -> Args {
        Args {
            model: String::new(),
            q: None,
            q_file: None,
            frames: FrameSet::Ee,
            frame: Vec::new(),
            relative_to: None,
            deg: false,
            strict: false,
            repr: Repr::Matrix,
            format,
            quiet: false,
        }
    }

    /// `fk` on a tree with a mimic joint, as a URDF gives it: `ee` is the
    /// leaf links, and the mimic knee follows `r_knee = 2 · l_knee + 0.1`.
    #[test]
    fn ee_of_a_tree_is_its_leaf_links_and_mimics_follow() {
        let model = crate::common::test_tree();
        let args = args(Format::Json);
        let mut fk = Fk {
            model: &model,
            frames: selected_frames(&model, &args).unwrap(),
            args: &args,
            reference: None,
            data: model.data(),
        };
        let (l_hip, l_knee, r_hip) = (0.3, 0.2, -0.4);
        let mut out = Vec::new();
        fk.print(&mut out, &[l_hip, l_knee, r_hip], None).unwrap();
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        let frames = v["frames"].as_object().unwrap();
        assert_eq!(frames.keys().collect::<Vec<_>>(), ["l_foot", "r_shin"]);
        // r_shin: hip at (0, -0.2, 0), rotated about y by r_hip, then down -z by the knee.
        let d = 2.0 * l_knee + 0.1;
        let expected = [-d * f64::sin(r_hip), -0.2, -d * f64::cos(r_hip)];
        let p: Vec<f64> = (0..3)
            .map(|i| frames["r_shin"][i][3].as_f64().unwrap())
            .collect();
        for i in 0..3 {
            assert!((p[i] - expected[i]).abs() < 1e-15, "{p:?} vs {expected:?}");
        }
        // l_foot: 0.1 along the shin's x from the left knee.
        let expected = [
            0.1 * f64::cos(l_hip) - l_knee * f64::sin(l_hip),
            0.2,
            -0.1 * f64::sin(l_hip) - l_knee * f64::cos(l_hip),
        ];
        let p: Vec<f64> = (0..3)
            .map(|i| frames["l_foot"][i][3].as_f64().unwrap())
            .collect();
        for i in 0..3 {
            assert!((p[i] - expected[i]).abs() < 1e-15, "{p:?} vs {expected:?}");
        }
    }
}
