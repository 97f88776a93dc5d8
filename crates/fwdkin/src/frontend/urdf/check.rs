//! `fwdkin check`: every problem of a URDF, not only the first.
//!
//! The same reader as loading runs in check mode: an element with an error
//! is reported and left out, and reading goes on, so one run lists every bad
//! element, every name that does not exist (with the closest existing name),
//! duplicate names, links that cannot be reached from the root, limits in
//! the wrong order, zero axes, mimics of missing joints; and, as warnings,
//! what loading tolerates (a revolute joint without `<limit>`) and what
//! other URDF tools refuse (a `<limit>` without `effort`/`velocity`) or
//! need (mesh files that do not exist).

use super::read;
use crate::diagnostic::Diagnostic;
use crate::error::{Error, Location};
use std::fmt;

/// How bad a problem is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    /// The file does not load.
    Error,
    /// The file loads, but something is probably wrong or other tools refuse it.
    Warning,
}

/// One problem found by [`check_str`].
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    /// Error or warning.
    pub severity: Severity,
    /// Where, when known.
    pub location: Option<Location>,
    /// What is wrong (one line).
    pub message: String,
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let kind = match self.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
        };
        match &self.location {
            Some(l) => write!(f, "{l}: {kind}: {}", self.message),
            None => write!(f, "{kind}: {}", self.message),
        }
    }
}

impl Problem {
    /// A problem from a fwdkin error.
    pub fn from_error(e: Error) -> Problem {
        match e {
            Error::Parse { location, message } => Problem {
                severity: Severity::Error,
                location: Some(location),
                message,
            },
            Error::Model { location, error } => Problem {
                severity: Severity::Error,
                location,
                message: error.to_string(),
            },
            other => Problem {
                severity: Severity::Error,
                location: None,
                message: other.to_string(),
            },
        }
    }

    /// A problem from a load diagnostic (a note is listed as a warning:
    /// neither stops the file from loading).
    pub fn from_diagnostic(d: &Diagnostic) -> Problem {
        Problem {
            severity: Severity::Warning,
            location: d.location.clone(),
            message: d.message.clone(),
        }
    }
}

/// Every problem of the URDF `text` (`file_name` is named in locations),
/// errors first in file order, then warnings.
pub fn check_str(text: &str, file_name: Option<&str>) -> Vec<Problem> {
    check_source(read::Source::for_check(text, file_name))
}

/// As [`check_str`] for xacro's output (a literal `${` is no problem).
pub(crate) fn check_expanded_str(text: &str, file_name: Option<&str>) -> Vec<Problem> {
    let mut src = read::Source::for_check(text, file_name);
    src.expanded = true;
    check_source(src)
}

fn check_source(mut src: read::Source) -> Vec<Problem> {
    let result = read::read_robot(&mut src).and_then(|robot| super::tree::build(&src, robot));
    let mut errors: Vec<Error> = src
        .collected
        .take()
        .map(|c| c.into_inner())
        .unwrap_or_default();
    if let Err(e) = result {
        if !errors.contains(&e) {
            errors.push(e);
        }
    }
    let mut problems: Vec<Problem> = errors.into_iter().map(Problem::from_error).collect();
    problems.sort_by_key(|p| p.location.as_ref().map(|l| (l.line, l.column)));
    problems.extend(src.warnings.iter().map(Problem::from_diagnostic));
    problems
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_every_missing_mimic_with_the_intended_name() {
        let urdf = r#"<robot name="hand">
  <link name="palm"/> <link name="a"/> <link name="b"/>
  <joint name="Left_index_q1" type="revolute"><parent link="palm"/><child link="a"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="Left_index_q2" type="revolute"><parent link="a"/><child link="b"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
    <mimic joint="left_index_q1"/></joint>
  <joint name="j3" type="revolute"><parent link="palm"/><child link="c"/>
    <axis xyz="0 0 0"/></joint>
  <joint name="j4" type="prismatic"><parent link="palm"/><child link="d"/>
    <limit lower="1" upper="-1"/></joint>
  <joint name="j5" type="fixed"><parent link="plam"/><child link="e"/></joint>
  <link name="d"/> <link name="e"/> <link name="a"/>
</robot>"#;
        let problems = check_str(urdf, Some("hand.urdf"));
        let errors: Vec<String> = problems
            .iter()
            .filter(|p| p.severity == Severity::Error)
            .map(|p| p.to_string())
            .collect();
        let expected = [
            "hand.urdf:7:5: error: joint 'Left_index_q2' mimics joint 'left_index_q1', which does not exist (did you mean 'Left_index_q1'?)",
            "hand.urdf:8:70: error: joint 'j3': child link 'c' does not exist",
            "hand.urdf:9:5: error: joint 'j3': zero axis on a moving joint (<axis xyz=\"0 0 0\"/>)",
            "hand.urdf:11:5: error: joint 'j4': limits [1, -1] are not an interval (lower is above upper)",
            "hand.urdf:12:47: error: joint 'j5': parent link 'plam' does not exist (did you mean 'palm'?)",
            "hand.urdf:13:37: error: duplicate link name 'a'",
        ];
        assert_eq!(errors.len(), expected.len(), "{errors:#?}");
        for (e, want) in errors.iter().zip(expected) {
            assert!(e.starts_with(want), "{e}\nwanted: {want}");
        }
        // Loading stops at the first, and says how many more there are.
        let e = crate::frontend::urdf::load_str(urdf, Some("hand.urdf")).unwrap_err();
        assert!(
            e.to_string()
                .ends_with("(and 5 more errors: `fwdkin check` lists them all)"),
            "{e}"
        );
    }

    #[test]
    fn unreachable_links_and_missing_effort_are_reported() {
        let urdf = r#"<robot name="r"><link name="base"/><link name="arm"/><link name="orphan"/>
<joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
<limit lower="-1" upper="1"/></joint></robot>"#;
        let p = check_str(urdf, Some("r.urdf"));
        let text: Vec<String> = p.iter().map(|p| p.to_string()).collect();
        assert_eq!(p.len(), 2, "{text:#?}");
        assert!(
            text[0].contains("error: two root links") && text[0].contains("'orphan'"),
            "{text:#?}"
        );
        assert!(
            text[1]
                .starts_with("r.urdf:3:1: warning: joint 'j' <limit> has no effort and velocity"),
            "{text:#?}"
        );
    }
}
