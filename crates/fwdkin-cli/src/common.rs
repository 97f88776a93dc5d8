//! Shared by the subcommands: loading models, reading joint values, printing.

use fwdkin::error::number;
use fwdkin::escape::terminal_text;
use fwdkin::{Model, Pose};
use serde_json::{json, Map, Value};
use std::io::{self, Write};

/// A command's result: `Err` holds the one-line message printed on stderr.
pub type CmdResult = Result<(), String>;

static LOAD_OPTIONS: std::sync::OnceLock<fwdkin::LoadOptions> = std::sync::OnceLock::new();

/// The global `--package-path` and `--xacro-arg` options, set once by `main`.
pub fn set_load_options(options: fwdkin::LoadOptions) {
    let _ = LOAD_OPTIONS.set(options);
}

/// The global load options (`--package-path`, `--xacro-arg`).
pub fn load_options() -> &'static fwdkin::LoadOptions {
    LOAD_OPTIONS.get_or_init(Default::default)
}

/// Loads `MODEL` (a URDF, xacro, MJCF or `.toml` path, or `builtin:NAME`).
/// The front end's warnings (a URDF joint without `<limit>`) go to stderr.
pub fn load_model(spec: &str) -> Result<fwdkin::Model, String> {
    let loaded = fwdkin::load_with_options(spec, load_options()).inspect(|model| {
        model.diagnostics().iter().for_each(print_diagnostic);
    });
    loaded.map_err(|e| {
        // `fwdkin fk scara` most likely means the built-in.
        let builtin = fwdkin::builtin::BUILTINS.iter().any(|(n, _)| *n == spec);
        if builtin && matches!(e, fwdkin::Error::Io { .. }) {
            format!("{e} (did you mean builtin:{spec}?)")
        } else {
            e.to_string()
        }
    })
}

/// A model and one configuration of it: the arguments of the commands that
/// look at a single configuration (`jacobian`, `plot`), `#[command(flatten)]`ed.
#[derive(clap::Args)]
pub struct ModelAtQ {
    /// The model: a .toml or .urdf file, or builtin:NAME.
    pub model: String,
    /// Joint values: comma-separated numbers in the model's joint order, or
    /// a JSON object from joint name to value (missing joints are 0). Omitted: all zeros.
    #[arg(long, allow_hyphen_values = true, value_name = "VALUES")]
    pub q: Option<String>,
}

impl ModelAtQ {
    /// Loads the model and reads `--q` (`deg`: angles in degrees):
    /// `(model, q in SI units, q as the user wrote it)`, checked; values
    /// outside the limits are a warning, or an error when `strict`.
    pub fn load(&self, deg: bool, strict: bool) -> Result<(Model, Vec<f64>, Vec<f64>), String> {
        let model = load_model(&self.model)?;
        let q_user = match &self.q {
            Some(text) => parse_q(&model, text).map_err(|e| format!("--q: {e}"))?,
            None => model.neutral_q(),
        };
        let q = to_si(&model, &q_user, deg);
        model.check_q(&q).map_err(|e| e.to_string())?;
        check_limits(&model, &q, &q_user, deg, strict, None)?;
        Ok((model, q, q_user))
    }
}

/// Output format of a subcommand (`--format`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Aligned text for people.
    Text,
    /// JSON for scripts (one object; JSON Lines for several configurations).
    Json,
}

/// How a pose is written (`fk --repr`). Every representation goes through
/// [`pose_text`] and [`pose_json`], so a new one is a variant and two match arms.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Repr {
    /// The 4×4 homogeneous matrix `[[R, p], [0, 0, 0, 1]]`.
    Matrix,
    /// x = [p; quaternion w, x, y, z] (canonical sign, w ≥ 0).
    Quat,
    /// x = [p; roll, pitch, yaw], R = Rz(yaw) Ry(pitch) Rx(roll) (URDF).
    Rpy,
    /// x = [p; α, β, γ], R = Rz(α) Ry(β) Rz(γ).
    Zyz,
    /// x = [p; axis, angle], angle in [0, π].
    AxisAngle,
    /// x = [p; axis · angle].
    Rotvec,
    /// x = [px, py, φ] for planar chains, φ = atan2(r10, r00).
    Planar,
}

impl Repr {
    /// The library's orientation representation (`None` for matrix and planar).
    pub fn orientation(self) -> Option<fwdkin::orientation::Representation> {
        use fwdkin::orientation::Representation as R;
        match self {
            Repr::Matrix | Repr::Planar => None,
            Repr::Quat => Some(R::Quaternion),
            Repr::Rpy => Some(R::Rpy),
            Repr::Zyz => Some(R::Zyz),
            Repr::AxisAngle => Some(R::AxisAngle),
            Repr::Rotvec => Some(R::RotationVector),
        }
    }
}

/// Operational-space coordinates x = [p; φ] as printed.
pub struct Coordinates {
    /// Component labels (`x, y, z, roll, pitch, yaw`, ...).
    pub labels: Vec<&'static str>,
    /// Values (angles in degrees with `--deg`).
    pub values: Vec<f64>,
    /// At a representation singularity, what is not unique.
    pub note: Option<&'static str>,
}

/// The operational-space coordinates x = [p; φ] of a pose (angles in
/// degrees with `deg`), from [`fwdkin::opspace::Coordinates`]. Not for
/// [`Repr::Matrix`].
pub fn operational_coordinates(pose: &Pose, repr: Repr, deg: bool) -> Result<Coordinates, String> {
    let c = match repr {
        Repr::Planar => fwdkin::opspace::Coordinates::Planar,
        _ => fwdkin::opspace::Coordinates::Spatial(
            repr.orientation()
                .ok_or("the matrix representation has no coordinates")?,
        ),
    };
    let x = if deg {
        c.of_in_degrees(pose)
    } else {
        c.of(pose)
    };
    Ok(Coordinates {
        labels: c.labels(),
        values: x.values,
        note: if x.singular { c.singularity() } else { None },
    })
}

/// `{"model": NAME, …}`: a library result's JSON (its `Serialize`, feature
/// `serde` of the library) headed by the model's name, on one line.
pub fn json_with_model<T: serde::Serialize>(model: &str, result: &T) -> Result<String, String> {
    #[derive(serde::Serialize)]
    struct WithModel<'a, T> {
        model: &'a str,
        #[serde(flatten)]
        result: &'a T,
    }
    serde_json::to_string(&WithModel { model, result })
        .map_err(|e| format!("cannot write the result as JSON: {e}"))
}

/// A write error as a command error. A closed pipe (`fwdkin ... | head`)
/// is no error: the reader has what it wanted, so the command ends quietly
/// with status 0.
pub fn write_error(e: io::Error) -> String {
    if e.kind() == io::ErrorKind::BrokenPipe {
        std::process::exit(0);
    }
    format!("cannot write the output: {e}")
}

// ---------------------------------------------------------------------------
// Output: the one checked path for everything the CLI writes.

/// Writes `text` to stdout, checked (see [`write_error`]). Everything a
/// command prints goes through here or [`outln!`](crate::outln), and `main`
/// ends with [`finish_stdout`], so no write error is lost in a buffer.
///
/// No control character of a hostile name reaches the terminal: the text
/// passes [`fwdkin::escape::stdout_text`], which leaves JSON the same JSON.
pub fn out_str(text: &str) -> CmdResult {
    // Escaped as it is written: no second copy of a long text.
    let mut w = EscapedStdout::default();
    w.write_all(text.as_bytes())
        .and_then(|()| w.finish())
        .map_err(write_error)
}

/// Writes `value` as one line of JSON to stdout, serialized straight into
/// the output (no intermediate `String` or `serde_json::Value` of the whole
/// document, so a 10⁵-link model's `info` costs the model plus a buffer),
/// escaped as [`out_str`] escapes, and checked (see [`write_error`]).
pub fn out_json<T: serde::Serialize + ?Sized>(value: &T) -> CmdResult {
    let mut w = EscapedStdout::default();
    serde_json::to_writer(&mut w, value)
        .map_err(io::Error::from)
        .and_then(|()| w.write_all(b"\n"))
        .and_then(|()| w.finish())
        .map_err(write_error)
}

/// A writer to stdout that passes UTF-8 text through
/// [`fwdkin::escape::stdout_text`] as it comes, holding back at most the
/// bytes of one incomplete character between writes.
#[derive(Default)]
struct EscapedStdout {
    /// Bytes not yet written: whole text up to `PENDING_MAX`, then flushed.
    pending: Vec<u8>,
}

/// How many bytes [`EscapedStdout`] gathers before it writes them.
const PENDING_MAX: usize = 1 << 16;

impl EscapedStdout {
    /// Writes the complete characters of `pending`, keeping an incomplete tail.
    fn drain(&mut self, all: bool) -> io::Result<()> {
        let valid = match std::str::from_utf8(&self.pending) {
            Ok(_) => self.pending.len(),
            Err(e) if e.error_len().is_none() && !all => e.valid_up_to(),
            Err(_) => {
                return Err(io::Error::new(
                    io::ErrorKind::InvalidData,
                    "the output is not UTF-8",
                ))
            }
        };
        let text = std::str::from_utf8(&self.pending[..valid]).map_err(io::Error::other)?;
        io::stdout()
            .lock()
            .write_all(fwdkin::escape::stdout_text(text).as_bytes())?;
        self.pending.drain(..valid);
        Ok(())
    }
    /// Writes everything held back.
    fn finish(&mut self) -> io::Result<()> {
        self.drain(true)
    }
}

impl Write for EscapedStdout {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        // At most PENDING_MAX bytes at a time (write_all comes back for the
        // rest), so that a long text is not copied whole.
        let n = buf
            .len()
            .min(PENDING_MAX.saturating_sub(self.pending.len()).max(1));
        self.pending.extend_from_slice(&buf[..n]);
        if self.pending.len() >= PENDING_MAX {
            self.drain(false)?;
        }
        Ok(n)
    }
    fn flush(&mut self) -> io::Result<()> {
        self.drain(false)?;
        io::stdout().flush()
    }
}

/// Prints a library diagnostic on stderr, `fwdkin: file:line:column: warning:
/// MESSAGE` (escaped as [`warn`] does).
pub fn print_diagnostic(d: &fwdkin::Diagnostic) {
    eprintln!("fwdkin: {}", terminal_text(&d.to_string()));
}

/// Prints `fwdkin: warning: MESSAGE` on stderr, with control and
/// bidirectional characters escaped (messages quote names from model files).
pub fn warn(message: &str) {
    eprintln!("fwdkin: warning: {}", terminal_text(&in_cli_words(message)));
}

/// The library names its options (`LoadOptions::xacro_args`); the command
/// line has flags for them. One table, applied to every error and warning
/// the command prints, so no library message needs to know the CLI.
const LIBRARY_TO_CLI: &[(&str, &str)] = &[
    ("the xacro argument ", "--xacro-arg "),
    (" (LoadOptions::xacro_args)", ""),
    (
        "give a package path, LoadOptions::package_paths",
        "give --package-path DIR",
    ),
    ("Options::substitute_params", "--subs"),
    ("DeriveOptions::tolerance", "--tolerance"),
    ("as MJCF (export::mjcf)", "as MJCF (--to mjcf)"),
    ("notation dh:", "--notation dh:"),
    ("notation mdh:", "--notation mdh:"),
    ("notation poe:", "--notation poe:"),
    ("the check '", "--check '"),
];

/// `message` with the library's option names replaced by the CLI's flags.
pub fn in_cli_words(message: &str) -> String {
    fwdkin::error::reword(message, LIBRARY_TO_CLI)
}

/// Flushes stdout at the end of a command: a write that failed in the
/// buffer (`> /dev/full`) is reported, a closed pipe ends quietly.
pub fn finish_stdout() -> CmdResult {
    io::stdout().flush().map_err(write_error)
}

/// Writes a whole file, flushed and checked, with an error naming the file.
pub fn write_file(path: &str, bytes: &[u8]) -> CmdResult {
    std::fs::write(path, bytes).map_err(|e| format!("cannot write {path}: {e}"))
}

/// `print!` through [`out_str`]: returns the command error from the
/// enclosing function when the write fails.
#[macro_export]
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::common::out_str(&format!($($arg)*))?
    };
}

/// `println!` through [`out_str`]: returns the command error from the
/// enclosing function when the write fails.
#[macro_export]
macro_rules! outln {
    () => {
        $crate::common::out_str("\n")?
    };
    ($($arg:tt)*) => {
        $crate::common::out_str(&format!("{}\n", format_args!($($arg)*)))?
    };
}

// ---------------------------------------------------------------------------
// Joint values

/// Parses `--q VALUES` (or one line of `--q-file`) into joint values in the
/// user's units (degrees for angles with `--deg`; see [`to_si`]).
///
/// VALUES is either comma-separated numbers in the model's joint order, or
/// a JSON object from joint name to value (missing joints are 0). Empty text
/// gives no values. Every value is finite; the caller checks the count with
/// [`Model::check_q`] (after [`to_si`], which keeps surplus values).
pub fn parse_q(model: &Model, text: &str) -> Result<Vec<f64>, String> {
    let text = text.trim();
    if text.starts_with('{') {
        return parse_q_object(model, text);
    }
    if text.is_empty() {
        return Ok(Vec::new());
    }
    let names = model.variable_names();
    text.split(',')
        .enumerate()
        .map(|(i, token)| {
            let token = token.trim();
            let what = match names.get(i) {
                Some(n) => format!("value {} ({n})", i + 1),
                None => format!("value {}", i + 1),
            };
            if token.is_empty() {
                return Err(format!(
                    "{what} is empty in '{}' (expected {} comma-separated numbers: {})",
                    clip(text),
                    names.len(),
                    names.join(", ")
                ));
            }
            parse_number(token).map_err(|m| format!("{what}: {m}"))
        })
        .collect()
}

/// One finite number, or a constant expression of numbers and `pi`
/// (`pi/2`, `-3*pi/4`), with an error that quotes the token.
fn parse_number(token: &str) -> Result<f64, String> {
    // The expression parser recurses on nesting: a long token is no expression
    // a user writes, and must not exhaust the stack.
    const MAX_EXPR_LEN: usize = 200;
    let x = match token.parse::<f64>() {
        Ok(x) => x,
        Err(_) => match (token.len() <= MAX_EXPR_LEN).then(|| fwdkin::expr::Expr::parse(token)) {
            // `1/0`, `nan`: the parser refuses constants that are not finite.
            Some(Err((_, m))) if m.contains("not a finite number") => Some(f64::INFINITY),
            parsed => parsed
                .and_then(Result::ok)
                .filter(|e| e.param_names().is_empty())
                .and_then(|e| e.eval(&fwdkin::expr::Params::new()).ok()),
        }
        .ok_or_else(|| format!("'{}' is not a number", clip(token)))?,
    };
    if x.is_finite() {
        Ok(x)
    } else {
        Err(format!("'{}' is not a finite number", clip(token)))
    }
}

/// User text quoted in a message, cut short if it is long.
fn clip(text: &str) -> String {
    const MAX: usize = 60;
    match text.char_indices().nth(MAX) {
        Some((i, _)) => format!("{}...", &text[..i]),
        None => text.to_string(),
    }
}

fn parse_q_object(model: &Model, text: &str) -> Result<Vec<f64>, String> {
    let entries: Entries =
        serde_json::from_str(text).map_err(|e| format!("joint values '{}': {e}", clip(text)))?;
    // Joints left out keep their neutral value (0, unit quaternions).
    let mut q = model.neutral_q();
    let mut seen = vec![false; model.dof()];
    for (name, value) in entries.0 {
        let i = model.variable_id(&name).map_err(|e| e.to_string())?.index();
        if std::mem::replace(&mut seen[i], true) {
            return Err(format!("joint '{name}' is given twice in '{}'", clip(text)));
        }
        q[i] = match &value {
            Value::Number(n) => n.as_f64().filter(|x| x.is_finite()),
            _ => None,
        }
        .ok_or_else(|| format!("joint '{name}': {value} is not a finite number"))?;
    }
    Ok(q)
}

/// A JSON object's entries in order, duplicates kept (so that they can be
/// reported instead of silently taking the last one).
struct Entries(Vec<(String, Value)>);

impl<'de> serde::Deserialize<'de> for Entries {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = Entries;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("an object from joint name to value")
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                mut map: A,
            ) -> Result<Entries, A::Error> {
                let mut out = Vec::new();
                while let Some(entry) = map.next_entry::<String, Value>()? {
                    out.push(entry);
                }
                Ok(Entries(out))
            }
        }
        d.deserialize_map(V)
    }
}

/// Joint values in the user's units converted to SI (radians, metres):
/// with `deg`, angular variables are read in degrees.
pub fn to_si(model: &Model, user: &[f64], deg: bool) -> Vec<f64> {
    user.iter()
        .zip(model.variables())
        .map(|(&x, v)| if deg && v.angular { x.to_radians() } else { x })
        .chain(user.iter().skip(model.dof()).copied())
        .collect()
}

/// Checks `q` (SI) against the limits: a warning on stderr per joint outside
/// them, or with `strict` an error. Messages show the values as the user gave
/// them (`q_user`) and, with `deg`, angular limits in degrees; `context`
/// (e.g. `file:line`) prefixes them.
pub fn check_limits(
    model: &Model,
    q: &[f64],
    q_user: &[f64],
    deg: bool,
    strict: bool,
    context: Option<&str>,
) -> CmdResult {
    // Which values are outside is the library's call; how they are shown
    // (the user's units, the context, --strict) is the CLI's.
    for violation in model.limit_violations(q) {
        let fwdkin::Error::OutOfLimits { joint, .. } = &violation else {
            return Err(violation.to_string());
        };
        let Ok(i) = model.variable_id(joint).map(|id| id.index()) else {
            return Err(violation.to_string());
        };
        let v = &model.variables()[i];
        let Some(l) = v.limits else { continue };
        let shown = q_user.get(i).copied().unwrap_or(q[i]);
        let limits = if deg && v.angular {
            format!(
                "[{}°, {}°]",
                short(l.lower.to_degrees()),
                short(l.upper.to_degrees())
            )
        } else {
            format!("[{}, {}]", number(l.lower), number(l.upper))
        };
        let unit = if deg && v.angular { "°" } else { "" };
        let message = format!(
            "{}joint {}: value {}{unit} is outside its limits {limits}",
            context.map(|c| format!("{c}: ")).unwrap_or_default(),
            v.name,
            number(shown),
        );
        if strict {
            return Err(format!("{message} (--strict)"));
        }
        eprintln!("fwdkin: warning: {message}");
    }
    Ok(())
}

/// The joint values as a JSON object `{NAME: VALUE, ...}` in `q` order
/// (`user` in the user's units).
pub fn q_json(model: &Model, user: &[f64]) -> Value {
    let mut m = Map::new();
    for (v, &x) in model.variables().iter().zip(user) {
        m.insert(v.name.clone(), json!(x));
    }
    Value::Object(m)
}

/// The joint values as text, `q1 = 0.3, q2 = -0.5` (`user` in the user's
/// units; angles marked `°` with `deg`).
pub fn q_text(model: &Model, user: &[f64], deg: bool) -> String {
    model
        .variables()
        .iter()
        .zip(user)
        .map(|(v, &x)| {
            let unit = if deg && v.angular { "°" } else { "" };
            format!("{} = {}{unit}", terminal_text(&v.name), number(x))
        })
        .collect::<Vec<_>>()
        .join(", ")
}

// ---------------------------------------------------------------------------
// Poses

/// A pose as JSON in representation `repr` (`deg`: angles in degrees, for
/// representations that have angles).
pub fn pose_json(pose: &Pose, repr: Repr, deg: bool) -> Result<Value, String> {
    match repr {
        Repr::Matrix => Ok(json!(pose)),
        Repr::Planar => {
            let x = operational_coordinates(pose, repr, deg)?.values;
            Ok(json!({ "planar": x }))
        }
        _ => {
            let o = repr
                .orientation()
                .ok_or("the matrix representation has no coordinates")?;
            let c = operational_coordinates(pose, repr, deg)?;
            let mut obj = json!({ "p": &c.values[..3], o.key(): &c.values[3..] });
            if o != fwdkin::orientation::Representation::Quaternion {
                obj["singular"] = json!(c.note.is_some());
            }
            Ok(obj)
        }
    }
}

/// A pose as text lines in representation `repr`, titled `title`
/// (e.g. `world_T_tool`).
pub fn pose_text(title: &str, pose: &Pose, repr: Repr, deg: bool) -> Result<String, String> {
    match repr {
        Repr::Matrix => Ok(matrix_text(title, &pose.to_matrix())),
        _ => {
            let Coordinates {
                labels,
                values: x,
                note,
            } = operational_coordinates(pose, repr, deg)?;
            let what = match repr {
                Repr::Planar => "[px, py, φ]".to_string(),
                r => format!("[p; {}]", r.orientation().expect("not matrix").name()),
            };
            let unit = if deg && repr != Repr::Quat {
                ", angles in degrees"
            } else {
                ""
            };
            let rows = vec![
                labels.iter().map(|l| l.to_string()).collect(),
                x.iter().map(|&v| fixed6(v)).collect::<Vec<String>>(),
            ];
            let mut out = format!("{title}: x = {what}{unit}\n{}", table(&rows, "  "));
            if let Some(n) = note {
                out += &format!("  ({n})\n");
            }
            Ok(out)
        }
    }
}

/// `x` with 6 decimals, never `-0.000000`; from 1e15 on in exponent form (`1.000000e308`).
pub fn fixed6(x: f64) -> String {
    // Beyond 1e15 fixed digits are noise: exponent form, never 309 digits.
    if x.abs() >= 1e15 && x.is_finite() {
        return format!("{x:.6e}");
    }
    let s = format!("{x:.6}");
    if s.trim_start_matches('-')
        .bytes()
        .all(|b| b == b'0' || b == b'.')
    {
        s.trim_start_matches('-').to_string()
    } else {
        s
    }
}

/// A 4×4 homogeneous matrix with its columns labelled n, s, a, p, the
/// rotation and translation parts separated by a bar. Columns are at least
/// as wide as `-0.000000`, so that matrices printed together line up.
fn matrix_text(title: &str, m: &[[f64; 4]; 4]) -> String {
    let cells: Vec<Vec<String>> = m
        .iter()
        .map(|r| r.iter().map(|&x| fixed6(x)).collect())
        .collect();
    let w = cells
        .iter()
        .flatten()
        .map(String::len)
        .max()
        .unwrap_or(0)
        .max(9);
    let mut out = format!("{title} =\n");
    out += &format!("   {:>w$}  {:>w$}  {:>w$}   {:>w$}\n", "n", "s", "a", "p");
    for r in &cells {
        out += &format!(
            "  [{:>w$}  {:>w$}  {:>w$} | {:>w$} ]\n",
            r[0], r[1], r[2], r[3]
        );
    }
    out
}

/// One forward-kinematics result to print: a model at a configuration, and
/// the poses of the chosen frames.
pub struct FramesOutput<'a> {
    /// The model.
    pub model: &'a Model,
    /// The joint values in the user's units.
    pub q_user: &'a [f64],
    /// `(frame name, reference_T_frame)` in output order.
    pub frames: &'a [(&'a str, Pose)],
    /// The frame the poses are expressed in (`world` without `--relative-to`).
    pub reference: &'a str,
    /// How to write each pose.
    pub repr: Repr,
    /// Angles in degrees.
    pub deg: bool,
}

/// Prints one FK result: in JSON one line
/// `{"model": NAME, "q": {JOINT: VALUE, ...}, "frames": {FRAME: POSE, ...}}`,
/// in text the configuration then each frame's pose.
pub fn print_frames(out: &mut impl Write, r: &FramesOutput, format: Format) -> CmdResult {
    match format {
        Format::Json => {
            let mut frames = Map::new();
            for (name, pose) in r.frames {
                frames.insert(name.to_string(), pose_json(pose, r.repr, r.deg)?);
            }
            let obj = json!({
                "model": r.model.name(),
                "q": q_json(r.model, r.q_user),
                "frames": Value::Object(frames),
            });
            let obj = obj.to_string();
            writeln!(out, "{}", fwdkin::escape::stdout_text(&obj)).map_err(write_error)
        }
        Format::Text => {
            let q = if r.model.dof() == 0 {
                "no joint variables".to_string()
            } else {
                q_text(r.model, r.q_user, r.deg)
            };
            let mut text = format!("{}: {q}\n", terminal_text(r.model.name()));
            for (name, pose) in r.frames {
                text.push('\n');
                let title = format!("{}_T_{name}", r.reference);
                text += &pose_text(&terminal_text(&title), pose, r.repr, r.deg)?;
            }
            writeln!(out, "{}", fwdkin::escape::stdout_text(&text)).map_err(write_error)
        }
    }
}

// ---------------------------------------------------------------------------
// Text tables

/// Rows of cells as aligned columns (left-aligned, two spaces apart, no
/// trailing blanks), each line indented by `indent`.
///
/// Cells are one line each: a name's control characters are escaped
/// ([`terminal_text`]), so no name can break the table.
pub fn table(rows: &[Vec<String>], indent: &str) -> String {
    // Each cell is escaped once to measure and once to write, so that no
    // escaped copy of a long table is kept.
    let ncol = rows.iter().map(Vec::len).max().unwrap_or(0);
    let mut width = vec![0; ncol];
    for r in rows {
        for (i, c) in r.iter().enumerate() {
            width[i] = width[i].max(terminal_text(c).chars().count());
        }
    }
    let mut out = String::new();
    let mut line = String::new();
    for r in rows {
        line.clear();
        line += indent;
        for (i, c) in r.iter().enumerate() {
            let c = terminal_text(c);
            line += &c;
            if i + 1 < r.len() {
                line.extend(std::iter::repeat_n(' ', width[i] - c.chars().count() + 2));
            }
        }
        out += line.trim_end();
        out.push('\n');
    }
    out
}

/// A number in short form for people: at most 6 decimals, trailing zeros
/// dropped (`1`, `-0.5`, `2.792527`), never `-0`.
pub fn short(x: f64) -> String {
    let s = fixed6(x);
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

/// A small tree for unit tests: a body with two legs (hip revolute about y,
/// knee prismatic, limits on both), a fixed foot on one, a mimic knee on the other
/// and a TCP frame.
#[cfg(test)]
pub fn test_tree() -> Model {
    use fwdkin::elementary::ConstTransform;
    use fwdkin::model::JointSpec;
    use fwdkin::JointType::{Fixed, Prismatic, Revolute};
    let at = |x: f64, y: f64| ConstTransform::from_pose(Pose::trans(x, y, 0.0));
    let mut b = fwdkin::ModelBuilder::new("biped");
    for l in ["body", "l_thigh", "l_shin", "l_foot", "r_thigh", "r_shin"] {
        b.add_named_link(l);
    }
    let hip = |name: &str, child: &str, y: f64| {
        JointSpec::of_type(name, Revolute)
            .between("body", child)
            .origin(at(0.0, y))
            .axis([0.0, 1.0, 0.0])
            .with_limits(-1.0, 1.0)
    };
    b.add_joint(hip("l_hip", "l_thigh", 0.2));
    b.add_joint(
        JointSpec::of_type("l_knee", Prismatic)
            .between("l_thigh", "l_shin")
            .origin(at(0.0, 0.0))
            .axis([0.0, 0.0, -1.0])
            .with_limits(0.0, 0.5),
    );
    b.add_joint(
        JointSpec::of_type("l_ankle", Fixed)
            .between("l_shin", "l_foot")
            .origin(at(0.1, 0.0))
            .axis([0.0; 3]),
    );
    b.add_joint(hip("r_hip", "r_thigh", -0.2));
    let mut knee = JointSpec::of_type("r_knee", Prismatic)
        .between("r_thigh", "r_shin")
        .origin(at(0.0, 0.0))
        .axis([0.0, 0.0, -1.0]);
    knee.mimic = Some(("l_knee".into(), 2.0, 0.1));
    b.add_joint(knee);
    b.add_frame("tcp", "l_foot", at(0.05, 0.0));
    b.build().unwrap()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mimic_joint_in_q_object_names_the_joint_it_follows() {
        let m = test_tree();
        assert_eq!(m.variable_names(), ["l_hip", "l_knee", "r_hip"]);
        let e = parse_q(&m, r#"{"r_knee": 0.2}"#).unwrap_err();
        assert!(e.contains("'r_knee' mimics 'l_knee'"), "{e}");
        assert_eq!(parse_q(&m, r#"{"r_hip": 0.5}"#).unwrap(), [0.0, 0.0, 0.5]);
    }

    #[test]
    fn limits_are_an_error_with_strict_in_the_users_units() {
        let m = test_tree();
        let q = [0.5, 0.7, 1.5];
        let inside = [0.5, 0.2, -1.0];
        assert!(check_limits(&m, &inside, &inside, false, true, None).is_ok());
        let e = check_limits(&m, &q, &q, false, true, Some("q.csv:3")).unwrap_err();
        assert_eq!(
            e,
            "q.csv:3: joint l_knee: value 0.7 is outside its limits [0, 0.5] (--strict)"
        );
        let user = [120.0, 0.1, 0.0];
        let e = check_limits(&m, &to_si(&m, &user, true), &user, true, true, None).unwrap_err();
        assert_eq!(
            e,
            "joint l_hip: value 120° is outside its limits [-57.29578°, 57.29578°] (--strict)"
        );
        // Without --strict: warnings only.
        assert!(check_limits(&m, &q, &q, false, false, None).is_ok());
    }

    fn planar2r() -> Model {
        fwdkin::builtin::load("planar2r").unwrap()
    }

    #[test]
    fn parses_comma_separated_values_with_signs_and_exponents() {
        let m = planar2r();
        assert_eq!(parse_q(&m, "-0.5, 1.2e-1").unwrap(), [-0.5, 0.12]);
        assert_eq!(parse_q(&m, " ").unwrap(), Vec::<f64>::new());
        let pi = std::f64::consts::PI;
        assert_eq!(
            parse_q(&m, "pi/2, -3*pi/4").unwrap(),
            [pi / 2.0, -3.0 * pi / 4.0]
        );
    }

    #[test]
    fn malformed_values_name_the_token() {
        let m = planar2r();
        let e = parse_q(&m, "1,abc").unwrap_err();
        assert!(
            e.contains("'abc' is not a number") && e.contains("(q2)"),
            "{e}"
        );
        let e = parse_q(&m, "1,,2").unwrap_err();
        assert!(e.contains("value 2 (q2) is empty"), "{e}");
        let e = parse_q(&m, "1,inf").unwrap_err();
        assert!(e.contains("'inf' is not a finite number"), "{e}");
        let e = parse_q(&m, "1,1e999").unwrap_err();
        assert!(e.contains("not a finite number"), "{e}");
        let e = parse_q(&m, "1,1/0").unwrap_err();
        assert!(e.contains("'1/0' is not a finite number"), "{e}");
        let e = parse_q(&m, "1,l1/2").unwrap_err();
        assert!(e.contains("'l1/2' is not a number"), "{e}");
        let deep = format!("{}1{}", "(".repeat(50_000), ")".repeat(50_000));
        let e = parse_q(&m, &format!("{deep},0")).unwrap_err();
        assert!(e.ends_with("((((...' is not a number"), "{e}");
    }

    #[test]
    fn object_form_fills_missing_joints_with_zero_and_rejects_duplicates() {
        let m = planar2r();
        assert_eq!(parse_q(&m, r#"{"q2": 0.25}"#).unwrap(), [0.0, 0.25]);
        let e = parse_q(&m, r#"{"q2": 0.25, "q2": 1}"#).unwrap_err();
        assert!(e.contains("given twice"), "{e}");
        let e = parse_q(&m, r#"{"q9": 1}"#).unwrap_err();
        assert!(
            e.contains("unknown joint 'q9'") && e.contains("q1, q2"),
            "{e}"
        );
        let e = parse_q(&m, r#"{"q1": "x"}"#).unwrap_err();
        assert!(e.contains("not a finite number"), "{e}");
        let e = parse_q(&m, r#"{"q1": 1"#).unwrap_err();
        assert!(e.contains("joint values"), "{e}");
    }

    #[test]
    fn degrees_convert_only_angles() {
        let m = planar2r();
        let q = to_si(&m, &[180.0, -90.0], true);
        assert_eq!(q, [std::f64::consts::PI, -std::f64::consts::FRAC_PI_2]);
        assert_eq!(to_si(&m, &[180.0, 1.0, 7.0], false), [180.0, 1.0, 7.0]);
    }

    #[test]
    fn numbers_for_people_have_no_negative_zero() {
        assert_eq!(fixed6(-1e-9), "0.000000");
        assert_eq!(fixed6(-0.25), "-0.250000");
        assert_eq!(short(-1e-9), "0");
        assert_eq!(short(2.0), "2");
        assert_eq!(short(-2.7925268), "-2.792527");
    }

    #[test]
    fn table_aligns_columns() {
        let rows = vec![
            vec!["a".to_string(), "bb".into(), "c".into()],
            vec!["ccc".to_string(), "d".into(), "".into()],
        ];
        assert_eq!(table(&rows, " "), " a    bb  c\n ccc  d\n");
    }
}
