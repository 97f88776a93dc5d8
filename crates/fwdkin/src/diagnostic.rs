//! Warnings and notes as typed diagnostics: what a front end tolerated (a
//! URDF revolute joint without `<limit>`), or what an exporter left out,
//! with where it is and what it is about.
//!
//! A loaded [`crate::Model`] carries the diagnostics of its load
//! ([`crate::Model::diagnostics`]); an export that warns returns them beside
//! its text ([`crate::export::Written`]). Each prints as one line,
//! `file:line:column: warning: message`.

use crate::error::Location;
use std::fmt;

/// How much a diagnostic matters.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Severity {
    /// Something is probably wrong, or other tools refuse it; the model loads.
    Warning,
    /// For information only.
    Note,
}

impl Severity {
    /// The word printed before the message: `warning`, `note`.
    pub fn name(self) -> &'static str {
        match self {
            Severity::Warning => "warning",
            Severity::Note => "note",
        }
    }
}

impl fmt::Display for Severity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// One warning or note, with where it is and what it is about.
///
/// ```
/// use fwdkin::{Diagnostic, Location, Severity};
/// let d = Diagnostic::warning(
///     Some(Location { file: Some("arm.urdf".into()), line: 3, column: 5 }),
///     "<joint name=\"j1\">",
///     "revolute joint 'j1' has no <limit>",
/// );
/// assert_eq!(d.severity, Severity::Warning);
/// assert_eq!(d.to_string(), "arm.urdf:3:5: warning: revolute joint 'j1' has no <limit>");
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    /// Warning or note.
    pub severity: Severity,
    /// Where in the source, when there is one (an export has none).
    pub location: Option<Location>,
    /// What it is about: the element as written (`<joint name="j1">`), a
    /// joint, an equality, or a file; empty when nothing narrower than the
    /// whole model.
    pub subject: String,
    /// What is wrong (one line, without the location).
    pub message: String,
}

impl Diagnostic {
    /// A warning.
    pub fn warning(
        location: Option<Location>,
        subject: impl Into<String>,
        message: impl Into<String>,
    ) -> Diagnostic {
        Diagnostic {
            severity: Severity::Warning,
            location,
            subject: subject.into(),
            message: message.into(),
        }
    }

    /// A note.
    pub fn note(
        location: Option<Location>,
        subject: impl Into<String>,
        message: impl Into<String>,
    ) -> Diagnostic {
        Diagnostic {
            severity: Severity::Note,
            ..Diagnostic::warning(location, subject, message)
        }
    }
}

impl fmt::Display for Diagnostic {
    /// `file:line:column: warning: message`, or `warning: message` without a location.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(l) = &self.location {
            write!(f, "{l}: ")?;
        }
        write!(f, "{}: {}", self.severity, self.message)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prints_like_a_compiler_warning_with_and_without_a_location() {
        let at = Location {
            file: None,
            line: 2,
            column: 7,
        };
        let d = Diagnostic::note(Some(at), "", "kept");
        assert_eq!(d.to_string(), "2:7: note: kept");
        let d = Diagnostic::warning(None, "joint 'j'", "left out");
        assert_eq!(d.to_string(), "warning: left out");
    }
}
