//! fwdkin's one error type.
//!
//! Every error prints as one line that says what is wrong and where: the file,
//! line and column of a syntax or schema error, the offending token, the joint
//! names expected.

use std::fmt;
use std::sync::Arc;

mod model;
pub use model::{AxisProblem, Decl, JointEnd, ModelError, Subject};

/// A place in a source text: file (if any), 1-based line and column.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Location {
    /// The file name as the user gave it, or `None` for a string.
    pub file: Option<String>,
    /// 1-based line.
    pub line: usize,
    /// 1-based column (in characters).
    pub column: usize,
}

impl Location {
    /// The location of byte offset `offset` in `text`.
    pub fn from_offset(file: Option<&str>, text: &str, offset: usize) -> Location {
        let offset = offset.min(text.len());
        let before = &text[..floor_char_boundary(text, offset)];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map(|i| i + 1).unwrap_or(0);
        let column = before[line_start..].chars().count() + 1;
        Location {
            file: file.map(str::to_string),
            line,
            column,
        }
    }
}

fn floor_char_boundary(s: &str, mut i: usize) -> usize {
    while i > 0 && !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.file {
            Some(file) => write!(f, "{file}:{}:{}", self.line, self.column),
            None => write!(f, "{}:{}", self.line, self.column),
        }
    }
}

/// The `std::io::Error` behind an [`Error::Io`], shared so that errors stay
/// `Clone`; two compare equal when their kinds do.
#[derive(Clone, Debug)]
pub struct IoSource(pub Arc<std::io::Error>);

impl IoSource {
    /// An I/O error of `kind` with a message of fwdkin's own (a folder, a
    /// file over the size limit, text that is not UTF-8).
    pub fn new(kind: std::io::ErrorKind, message: impl Into<String>) -> IoSource {
        IoSource(Arc::new(std::io::Error::new(kind, message.into())))
    }

    /// The error's kind.
    pub fn kind(&self) -> std::io::ErrorKind {
        self.0.kind()
    }
}

impl From<std::io::Error> for IoSource {
    fn from(e: std::io::Error) -> IoSource {
        IoSource(Arc::new(e))
    }
}

impl PartialEq for IoSource {
    fn eq(&self, other: &IoSource) -> bool {
        self.kind() == other.kind()
    }
}

/// Everything that can go wrong in fwdkin.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A syntax or schema error in a model file or string, at a location.
    Parse {
        /// Where.
        location: Location,
        /// What was found and what was expected.
        message: String,
    },
    /// A model that is well-formed text but not a valid robot (a zero axis,
    /// a cycle, a duplicate name, ...), at the element's place in its source
    /// where the front end knows it.
    Model {
        /// Where, if known.
        location: Option<Location>,
        /// What is wrong, naming the elements at fault (boxed: errors travel
        /// up deep recursions, and stay small).
        error: Box<ModelError>,
    },
    /// A file that could not be read.
    Io {
        /// The path as given.
        path: String,
        /// The system's error (its kind tells a missing file from a folder).
        source: IoSource,
    },
    /// The wrong number of joint values.
    JointCount {
        /// How many the model takes.
        expected: usize,
        /// How many were given.
        got: usize,
        /// The model's joint variables in order.
        names: Vec<String>,
    },
    /// A joint value that is NaN or infinite.
    NonFinite {
        /// The joint variable.
        joint: String,
        /// The value.
        value: f64,
    },
    /// A joint value outside its limits (only raised where limits are enforced).
    OutOfLimits {
        /// The joint variable.
        joint: String,
        /// The value.
        value: f64,
        /// Lower limit.
        lower: f64,
        /// Upper limit.
        upper: f64,
    },
    /// A joint name that the model does not have.
    UnknownJoint {
        /// The name asked for.
        name: String,
        /// The joint variables the model has.
        known: Vec<String>,
    },
    /// A joint that follows another (mimic) and cannot be set directly.
    MimicJoint {
        /// The mimic joint.
        name: String,
        /// The joint it follows.
        follows: String,
    },
    /// A frame name that the model does not have.
    UnknownFrame {
        /// The name asked for.
        name: String,
        /// The model's frames.
        known: Vec<String>,
    },
    /// An unknown `builtin:NAME`.
    UnknownBuiltin {
        /// The name asked for.
        name: String,
        /// The built-in models.
        available: Vec<String>,
    },
    /// Numeric work asked of a model with symbolic parameters that have no value.
    Unbound {
        /// The parameters without a value.
        params: Vec<String>,
    },
    /// A result (a pose, a Jacobian, a workspace measure) that came out NaN
    /// or infinite: what was computed, for which frame, link or joint, in
    /// which configuration of a batch, and where it overflowed.
    NotFinite {
        /// What was computed.
        quantity: Quantity,
        /// The frame, link or joint it belongs to (empty for the base).
        subject: String,
        /// The configuration of a batch or workspace sample (1-based), if any.
        configuration: Option<usize>,
        /// Where or why it overflowed, in words (may be empty).
        detail: String,
    },
    /// A name of an option's value that fwdkin does not know (a sampling
    /// method, a representation, a notation, ...).
    UnknownName {
        /// What kind of name (`sampling method`, `representation`).
        kind: &'static str,
        /// The name given.
        name: String,
        /// The names known.
        expected: Vec<String>,
    },
    /// An argument that is well-formed but not acceptable.
    InvalidArgument {
        /// The argument (`task 'x y'`, `samples`).
        argument: String,
        /// Why, and what is expected.
        reason: String,
    },
    /// An output buffer of the wrong size.
    BufferSize {
        /// The buffer (`batch output`).
        buffer: &'static str,
        /// What it must hold, in words.
        expected: String,
        /// How many values it holds.
        got: usize,
    },
    /// A request over one of fwdkin's bounds (samples, joints, terms).
    TooLarge {
        /// What is too large.
        what: String,
        /// How much was asked.
        got: u64,
        /// The bound.
        max: u64,
        /// What to do instead (may be empty).
        hint: String,
    },
    /// A symbolic closed form that grows past its bound while it is expanded.
    ClosedFormTooLarge {
        /// The frame.
        frame: String,
        /// Its size (terms with their factors) when it passed the bound.
        terms: usize,
        /// After how many joints of the path.
        after: usize,
        /// The joints on the path.
        joints: usize,
        /// The bound.
        max_terms: usize,
    },
    /// Work stopped by an interrupt.
    Interrupted {
        /// Units done.
        done: u64,
        /// Units asked for.
        total: u64,
    },
    /// A model without an end-effector frame, where one is needed.
    NoEndEffector,
    /// A chain that is not planar where a planar one is needed.
    NotPlanar {
        /// The joint that leaves the plane.
        joint: String,
        /// Its type.
        joint_type: crate::model::JointType,
        /// How it leaves the plane.
        reason: String,
    },
    /// An operation that a model, frame or joint does not support.
    Unsupported {
        /// What it is asked of (`joint 'q1'`, `frame 'tool'`, `symbolic FK`).
        subject: String,
        /// Why it is not supported, and what to do instead.
        reason: String,
    },
    /// A link name that the model does not have.
    UnknownLink {
        /// The name asked for.
        name: String,
        /// The model's links.
        known: Vec<String>,
    },
    /// A typed id ([`crate::FrameId`], [`crate::LinkId`], ...) that was looked
    /// up in another model (or a later revision of this one).
    ForeignId {
        /// `frame`, `link`, `joint` or `variable`.
        kind: &'static str,
        /// Its index in the model it came from.
        index: usize,
    },
    /// A [`crate::Data`] made by another model, or by this model before
    /// `with_frame`/`with_base` changed it.
    DataMismatch,
    /// The first error of a model file that has more: loading stops at the
    /// first, `fwdkin check` lists them all.
    MoreErrors {
        /// The first error (located).
        first: Box<Error>,
        /// How many more errors the file has.
        more: usize,
    },
}

/// What was computed when a number came out NaN or infinite (see
/// [`Error::NotFinite`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Quantity {
    /// The world pose of a frame.
    FramePose,
    /// The world pose of a link.
    LinkPose,
    /// The Jacobian of a frame.
    Jacobian,
    /// The closed-form (symbolic) pose of a frame.
    SymbolicPose,
    /// The closed-form (symbolic) Jacobian of a frame.
    SymbolicJacobian,
    /// The extent of a frame's workspace.
    Workspace,
    /// The sampling range of a joint (its width overflows).
    SamplingRange,
    /// The quaternion of a ball or free joint (zero: it gives no rotation).
    Quaternion,
    /// The model's base transform.
    Base,
}

impl Quantity {
    /// The quantity in words (`pose`, `Jacobian`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Quantity::FramePose | Quantity::LinkPose => "pose",
            Quantity::Jacobian => "Jacobian",
            Quantity::SymbolicPose => "symbolic pose",
            Quantity::SymbolicJacobian => "symbolic Jacobian",
            Quantity::Workspace => "workspace",
            Quantity::SamplingRange => "sampling range",
            Quantity::Quaternion => "quaternion",
            Quantity::Base => "base transform",
        }
    }
}

impl Error {
    /// An [`Error::NotFinite`] outside a batch.
    ///
    /// ```
    /// use fwdkin::error::{Error, Quantity};
    /// let e = Error::not_finite(Quantity::FramePose, "tool", "its placement overflowed");
    /// assert_eq!(e.to_string(), "the pose of frame 'tool' is not finite: its placement overflowed");
    /// ```
    pub fn not_finite(
        quantity: Quantity,
        subject: impl Into<String>,
        detail: impl Into<String>,
    ) -> Error {
        Error::NotFinite {
            quantity,
            subject: subject.into(),
            configuration: None,
            detail: detail.into(),
        }
    }

    /// This error, if it is an [`Error::NotFinite`], placed in configuration
    /// `configuration` (1-based) of a batch; any other error as it is.
    pub fn in_configuration(self, configuration: usize) -> Error {
        match self {
            Error::NotFinite {
                quantity,
                subject,
                detail,
                ..
            } => Error::NotFinite {
                quantity,
                subject,
                configuration: Some(configuration),
                detail,
            },
            other => other,
        }
    }

    /// A builder error without a location.
    pub fn model(error: ModelError) -> Error {
        Error::Model {
            location: None,
            error: Box::new(error),
        }
    }

    /// An error for `path` from the system's `error`.
    pub fn io(path: impl Into<String>, error: std::io::Error) -> Error {
        Error::Io {
            path: path.into(),
            source: error.into(),
        }
    }

    /// An [`Error::Unsupported`].
    pub fn unsupported(subject: impl Into<String>, reason: impl Into<String>) -> Error {
        Error::Unsupported {
            subject: subject.into(),
            reason: reason.into(),
        }
    }
}

impl From<ModelError> for Error {
    fn from(error: ModelError) -> Error {
        Error::model(error)
    }
}

/// A number for a message: at most 12 significant digits, in exponent form
/// outside `[1e-4, 1e15)`, so `1e308` prints as `1e308`, not 309 digits.
///
/// ```
/// use fwdkin::error::number;
/// assert_eq!(number(1e308), "1e308");
/// assert_eq!(number(1e-320), "1e-320");
/// assert_eq!(number(0.1 + 0.2), "0.3");
/// assert_eq!(number(-2.5), "-2.5");
/// assert_eq!(number(f64::NAN), "NaN");
/// ```
pub fn number(x: f64) -> String {
    if !x.is_finite() || x == 0.0 {
        return format!("{x}");
    }
    let plain = (1e-4..1e15).contains(&x.abs());
    // The shortest text that reads back as x, when it is short enough.
    let shortest = if plain {
        format!("{x}")
    } else {
        format!("{x:e}")
    };
    let digits = shortest
        .split('e')
        .next()
        .unwrap_or("")
        .chars()
        .filter(char::is_ascii_digit)
        .collect::<String>();
    if digits.trim_start_matches('0').len() <= 12 {
        return shortest;
    }
    let trim = |m: &str| {
        if m.contains('.') {
            m.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            m.to_string()
        }
    };
    if plain {
        let decimals = (11 - x.abs().log10().floor() as i32).max(0) as usize;
        return trim(&format!("{x:.decimals$}"));
    }
    let s = format!("{x:.11e}");
    match s.split_once('e') {
        Some((m, e)) => format!("{}e{e}", trim(m)),
        None => s,
    }
}

/// The reason of an I/O error as one clean line: the system's message
/// without the `(os error N)` tail, e.g. `No such file or directory`.
///
/// ```
/// let e = std::io::Error::from_raw_os_error(2);
/// assert_eq!(fwdkin::error::io_reason(&e), "No such file or directory");
/// ```
pub fn io_reason(e: &std::io::Error) -> String {
    let text = e.to_string();
    let clean = match text.rfind(" (os error ") {
        Some(i) if text.ends_with(')') => &text[..i],
        _ => &text,
    };
    clean.replace(['\n', '\r'], " ")
}

/// `message` in a front end's words: each `(library, front end)` pair of
/// `table` replaces the library's name of an option (`LoadOptions::xacro_args`)
/// by what the user of that front end writes (a CLI flag, a Python keyword).
/// The library's messages name only its own options; each front end keeps
/// one table and passes every error and warning it shows through here.
///
/// ```
/// let table = [("DeriveOptions::tolerance", "tolerance=")];
/// assert_eq!(
///     fwdkin::error::reword("a larger DeriveOptions::tolerance", &table),
///     "a larger tolerance="
/// );
/// ```
pub fn reword(message: &str, table: &[(&str, &str)]) -> String {
    let mut out = message.to_string();
    for (library, front_end) in table {
        if out.contains(library) {
            out = out.replace(library, front_end);
        }
    }
    out
}

/// Characters of quoted input a message shows at most.
pub const QUOTE_MAX: usize = 60;

/// `text` as a message quotes it: whole when short, else a window of about
/// [`QUOTE_MAX`] characters around byte offset `at` (the place the message
/// is about; its location keeps the real column), cut with `…`.
///
/// ```
/// use fwdkin::error::quote;
/// assert_eq!(quote("l1 + 2", 0), "l1 + 2");
/// let long = format!("{}+ )", "1 ".repeat(100_000));
/// let q = quote(&long, long.len() - 1);
/// assert!(q.starts_with('…') && q.ends_with("+ )") && q.chars().count() <= 61);
/// ```
pub fn quote(text: &str, at: usize) -> String {
    let n = text.chars().count();
    if n <= QUOTE_MAX {
        return text.to_string();
    }
    let at_char = text[..floor_char_boundary(text, at.min(text.len()))]
        .chars()
        .count();
    let start = at_char.saturating_sub(QUOTE_MAX / 2).min(n - QUOTE_MAX);
    let end = start + QUOTE_MAX;
    let mut out = String::new();
    if start > 0 {
        out.push('…');
    }
    out.extend(text.chars().skip(start).take(end - start));
    if end < n {
        out.push('…');
    }
    out
}

/// fwdkin's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;

pub(crate) fn list(names: &[String]) -> String {
    const MAX: usize = 40;
    if names.len() <= MAX {
        names.join(", ")
    } else {
        format!("{}, ... ({} in all)", names[..MAX].join(", "), names.len())
    }
}

impl fmt::Display for Error {
    /// One line, whatever the input held: a control character that reached
    /// a message (a newline inside a quoted token, an escape sequence in a
    /// name) is written as `\u{HEX}` ([`crate::escape::terminal_text`]), so
    /// no front end has to remember to escape what it quotes.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let raw = Raw(self).to_string();
        f.write_str(&crate::escape::terminal_text(&raw))
    }
}

/// The message as the variants compose it, before [`Error`]'s `Display`
/// makes it one line.
struct Raw<'a>(&'a Error);

impl fmt::Display for Raw<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            Error::Parse { location, message } => write!(f, "{location}: {message}"),
            Error::Model {
                location: Some(location),
                error,
            } => write!(f, "{location}: {error}"),
            Error::Model {
                location: None,
                error,
            } => write!(f, "invalid model: {error}"),
            Error::Io { path, source } => {
                write!(f, "cannot read {path}: {}", io_reason(&source.0))
            }
            Error::JointCount {
                expected,
                got,
                names,
            } => write!(
                f,
                "expected {expected} joint values ({}), got {got}",
                list(names)
            ),
            Error::NonFinite { joint, value } => {
                write!(f, "joint {joint}: value {} is not finite", number(*value))
            }
            Error::OutOfLimits {
                joint,
                value,
                lower,
                upper,
            } => write!(
                f,
                "joint {joint}: value {} is outside its limits [{}, {}]",
                number(*value),
                number(*lower),
                number(*upper)
            ),
            Error::UnknownJoint { name, known } => {
                write!(f, "unknown joint '{name}' (joints: {})", list(known))
            }
            Error::MimicJoint { name, follows } => write!(
                f,
                "joint '{name}' mimics '{follows}' and cannot be set; set '{follows}' instead"
            ),
            Error::UnknownFrame { name, known } => {
                write!(f, "unknown frame '{name}' (frames: {})", list(known))
            }
            Error::UnknownBuiltin { name, available } => write!(
                f,
                "unknown built-in model '{name}' (available: {})",
                list(available)
            ),
            Error::Unbound { params } => write!(
                f,
                "parameters without a value: {} (give them values in [params], or use symbolic FK)",
                list(params)
            ),
            Error::NotFinite {
                quantity,
                subject,
                configuration,
                detail,
            } => {
                if let Some(c) = configuration {
                    write!(f, "configuration {c}: ")?;
                }
                let tail = |f: &mut fmt::Formatter<'_>| {
                    if detail.is_empty() {
                        Ok(())
                    } else {
                        write!(f, ": {detail}")
                    }
                };
                match quantity {
                    Quantity::FramePose
                    | Quantity::Jacobian
                    | Quantity::SymbolicPose
                    | Quantity::SymbolicJacobian => write!(
                        f,
                        "the {} of frame '{subject}' is not finite",
                        quantity.name()
                    )?,
                    Quantity::LinkPose => {
                        write!(f, "the pose of link '{subject}' is not finite")?
                    }
                    Quantity::Workspace => write!(
                        f,
                        "the workspace of frame '{subject}' is too large to measure in f64"
                    )?,
                    Quantity::SamplingRange => write!(
                        f,
                        "joint '{subject}': its range is wider than f64 can sample"
                    )?,
                    Quantity::Quaternion => {
                        write!(f, "joint '{subject}': its quaternion is zero")?
                    }
                    Quantity::Base => write!(f, "the base transform is not finite")?,
                }
                tail(f)
            }
            Error::UnknownName {
                kind,
                name,
                expected,
            } if expected.is_empty() => write!(f, "unknown {kind} '{name}' (there are none)"),
            Error::UnknownName {
                kind,
                name,
                expected,
            } => write!(f, "unknown {kind} '{name}' (expected {})", one_of(expected)),
            Error::InvalidArgument { argument, reason } => write!(f, "{argument}: {reason}"),
            Error::BufferSize {
                buffer,
                expected,
                got,
            } => write!(f, "{buffer} holds {got} values, {expected}"),
            Error::TooLarge {
                what,
                got,
                max,
                hint,
            } => {
                write!(f, "{got} {what}: at most {max}")?;
                if !hint.is_empty() {
                    write!(f, "; {hint}")?;
                }
                Ok(())
            }
            Error::ClosedFormTooLarge {
                frame,
                terms,
                after,
                joints,
                max_terms,
            } => write!(
                f,
                "the expanded closed form of frame '{frame}' reaches size {terms} after {after} of \
                 {joints} joints, over the bound of {max_terms} (terms with their factors; \
                 it grows exponentially with the joints); use the nested form (`fwdkin symbolic --nested`), a product \
                 of per-joint matrices"
            ),
            Error::Interrupted { done, total } => {
                write!(f, "interrupted after {done} of {total} samples")
            }
            Error::NoEndEffector => write!(f, "the model has no end-effector frame; name one"),
            Error::NotPlanar {
                joint,
                joint_type,
                reason,
            } => write!(
                f,
                "not a planar chain: joint '{joint}' ({}): {reason}",
                joint_type.name()
            ),
            Error::Unsupported { subject, reason } => write!(f, "{subject}: {reason}"),
            Error::UnknownLink { name, known } => {
                write!(f, "unknown link '{name}' (links: {})", list(known))
            }
            Error::ForeignId { kind, index } => write!(
                f,
                "{kind} #{index} is an id from another model: look it up in this one by name"
            ),
            Error::MoreErrors { first, more } => write!(
                f,
                "{} (and {more} more error{}: `fwdkin check` lists them all)",
                Raw(first),
                if *more == 1 { "" } else { "s" }
            ),
            Error::DataMismatch => write!(
                f,
                "this Data was made for another model (or before with_frame/with_base): \
                 make it with model.data()"
            ),
        }
    }
}

/// `a, b or c`.
fn one_of(names: &[String]) -> String {
    match names {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} or {last}", init.join(", ")),
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Error::Io { source, .. } => Some(&*source.0),
            Error::MoreErrors { first, .. } => Some(&**first),
            Error::Model { error, .. } => match &**error {
                ModelError::Configuration { reason, .. } => Some(&**reason),
                _ => None,
            },
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn location_counts_lines_and_characters() {
        let text = "a = 1\nbé = x\n";
        let at = text.find('x').unwrap();
        let loc = Location::from_offset(Some("m.toml"), text, at);
        assert_eq!(loc.to_string(), "m.toml:2:6");
    }

    #[test]
    fn messages_show_bounded_numbers() {
        let e = Error::OutOfLimits {
            joint: "j".into(),
            value: 1e308,
            lower: -1e-320,
            upper: 1.0,
        };
        assert_eq!(
            e.to_string(),
            "joint j: value 1e308 is outside its limits [-1e-320, 1]"
        );
        assert_eq!(number(123456.789), "123456.789");
        assert_eq!(number(1.0 / 3.0), "0.333333333333");
        assert_eq!(number(2e15), "2e15");
    }

    #[test]
    fn joint_count_lists_names() {
        let e = Error::JointCount {
            expected: 2,
            got: 3,
            names: vec!["q1".into(), "q2".into()],
        };
        assert_eq!(e.to_string(), "expected 2 joint values (q1, q2), got 3");
    }
}
