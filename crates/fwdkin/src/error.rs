//! fwdkin's one error type.
//!
//! Every error prints as one line that says what is wrong and where: the file,
//! line and column of a syntax or schema error, the offending token, the joint
//! names expected.

use std::fmt;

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

/// Everything that can go wrong in fwdkin.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// A syntax or schema error in a model file or string, at a location.
    Parse {
        /// Where.
        location: Location,
        /// What was found and what was expected.
        message: String,
    },
    /// A model that is well-formed text but not a valid robot (a zero axis,
    /// a cycle, a duplicate name, ...).
    InvalidModel(String),
    /// A file that could not be read.
    Io {
        /// The path as given.
        path: String,
        /// The system's reason.
        message: String,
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
    /// A result (a pose, a Jacobian, a workspace measure) or a composed
    /// constant that is NaN or infinite: says where it overflowed.
    NotFinite(String),
    /// An operation that the model does not support (e.g. a planar
    /// representation of a non-planar chain), with the reason.
    Unsupported(String),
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

fn list(names: &[String]) -> String {
    const MAX: usize = 40;
    if names.len() <= MAX {
        names.join(", ")
    } else {
        format!("{}, ... ({} in all)", names[..MAX].join(", "), names.len())
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Parse { location, message } => write!(f, "{location}: {message}"),
            Error::InvalidModel(m) => write!(f, "invalid model: {m}"),
            Error::Io { path, message } => write!(f, "cannot read {path}: {message}"),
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
            Error::NotFinite(m) => write!(f, "{m}"),
            Error::Unsupported(m) => write!(f, "{m}"),
            Error::UnknownLink { name, known } => {
                write!(f, "unknown link '{name}' (links: {})", list(known))
            }
            Error::ForeignId { kind, index } => write!(
                f,
                "{kind} #{index} is an id from another model: look it up in this one by name"
            ),
            Error::DataMismatch => write!(
                f,
                "this Data was made for another model (or before with_frame/with_base): \
                 make it with model.data()"
            ),
        }
    }
}

impl std::error::Error for Error {}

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
