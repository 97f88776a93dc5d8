//! The TOML model file: one of `[dh]`, `[mdh]`, `[poe]`, `[screw]`,
//! `ets = "..."` or `urdf = "..."`, with optional `name`, `[params]`,
//! `[base]`, `[tool]` and `[[frames]]`.
//!
//! ```toml
//! name = "scara"
//! [dh]                              # or [mdh] for the modified convention
//! joints = [
//!   { type = "revolute",  theta = 0.0, d = 0.0, a = 1.0, alpha = 0.0, limits = [-2.6, 2.6] },
//!   { type = "prismatic", theta = 0.0, d = 0.0, a = 0.0, alpha = 0.0, offset = 0.1, limits = [0.0, 0.3] },
//!   { type = "revolute",  d = 0.2, a = 0.0, alpha = 3.14159, offset = 0.5, flip = true },
//! ]
//! [base]                            # optional, and [tool] likewise
//! xyz = [0, 0, 0.5]
//! rpy = [0, 0, 1.5708]              # R = Rz(yaw)·Ry(pitch)·Rx(roll), as URDF
//! # or: matrix = [[1,0,0,0],[0,1,0,0],[0,0,1,0.5],[0,0,0,1]]
//! ```
//!
//! Where a number is expected in a DH row (`theta`, `d`, `a`, `alpha`,
//! `offset`), a POE offset, a limit, or a base, tool or frame `xyz`/`rpy`,
//! a string holding a constant expression may stand instead (`"pi/2"`,
//! `"l1"`, `"-0.5*l1 + 0.1"`, see [`crate::expr::Expr::parse`]); its
//! parameters take their values from `[params]`. A parameter without a value
//! stays symbolic in lengths and angles of constant transforms (numeric FK
//! then reports it unbound); offsets and limits must be numbers.
//!
//! Every syntax or schema error names `file:line:column` and what was
//! expected; unknown keys are errors.

use crate::elementary::{Axis, ConstTransform, Elementary};
use crate::error::{Error, Location, Result};
use crate::expr::{Expr, Params};
use crate::frontend::dh::{Convention, DhRow, DhTable};
use crate::frontend::ets::EtsChain;
use crate::frontend::poe::PoeChain;
use crate::frontend::screw::{ScrewChain, ScrewFrame};
use crate::model::{JointType, Limits};
use crate::pose::Pose;
use crate::Model;
use serde::de::{self, Deserializer, Visitor};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::ops::Range;
use toml::Spanned;

/// Loads a TOML model file; the warnings of a wrapped URDF are in the
/// model's [`Model::diagnostics`].
pub fn load_file(path: &str) -> Result<Model> {
    let text = crate::read_text(path)?;
    load_str(&text, path)
}

/// Loads a model file's text; `file_name` names it in error messages and
/// anchors a relative `urdf = "..."` path.
///
/// ```
/// let m = fwdkin::frontend::model_file::load_str(
///     "ets = \"Rz(q1) Tx(l1)\"\n[params]\nl1 = 0.5\n", "arm.toml").unwrap();
/// assert_eq!(m.name(), "arm");
/// let e = fwdkin::frontend::model_file::load_str("ets = \"Rz(q1) Tz(l1\"", "arm.toml").unwrap_err();
/// assert_eq!(e.to_string(), "arm.toml:1:17: in ETS string: this '(' is never closed");
/// ```
pub fn load_str(text: &str, file_name: &str) -> Result<Model> {
    let warnings = std::cell::RefCell::new(Vec::new());
    let cx = Cx::new(text, file_name, &warnings, false);
    match cx.read() {
        Ok(model) => Ok(model.with_diagnostics(warnings.into_inner())),
        // Stopped at the first error: say how many more `check` finds.
        Err(e) => Err(with_more_errors(e, &check_str(text, file_name))),
    }
}

/// Every problem of a model file's text, as `fwdkin check` lists them: the
/// reading goes on past an entry with an error (a stand-in takes its place),
/// and the model builder reports every problem it finds; each at its entry
/// (`file:line:column`), errors first in file order, then warnings.
///
/// ```
/// use fwdkin::frontend::urdf::check::Severity;
/// let text = "[dh]\njoints = [\n  { type = \"revolute\", a = \"1/0\" },\n  { type = \"screw\" },\n]\n";
/// let problems = fwdkin::frontend::model_file::check_str(text, "arm.toml");
/// assert_eq!(problems.len(), 2);
/// assert!(problems.iter().all(|p| p.severity == Severity::Error));
/// assert_eq!(problems[1].location.as_ref().unwrap().line, 4);
/// ```
pub fn check_str(text: &str, file_name: &str) -> Vec<crate::frontend::urdf::check::Problem> {
    let warnings = std::cell::RefCell::new(Vec::new());
    let cx = Cx::new(text, file_name, &warnings, true);
    let result = cx.read_collecting();
    let (mut errors, model) = result;
    let mut problems: Vec<_> = errors.drain(..).map(problem_of).collect();
    problems.sort_by_key(|p| p.location.as_ref().map(|l| (l.line, l.column)));
    let mut diagnostics = warnings.into_inner();
    if let Some(m) = model {
        for d in m.diagnostics() {
            if !diagnostics.contains(d) {
                diagnostics.push(d.clone());
            }
        }
    }
    problems.extend(
        diagnostics
            .iter()
            .map(crate::frontend::urdf::check::Problem::from_diagnostic),
    );
    problems
}

/// [`check_str`] of a file; one that cannot be read is one problem.
pub fn check_file(path: &str) -> Vec<crate::frontend::urdf::check::Problem> {
    match crate::read_text(path) {
        Ok(text) => check_str(&text, path),
        Err(e) => vec![problem_of(e)],
    }
}

/// A front end's error as a `fwdkin check` problem, its location kept
/// (also a located [`crate::Error::Model`]'s).
/// (Shared with the MJCF reader.)
pub(crate) fn problem_of(e: crate::Error) -> crate::frontend::urdf::check::Problem {
    use crate::frontend::urdf::check::{Problem, Severity};
    match e {
        crate::Error::Model {
            location: Some(location),
            error,
        } => Problem {
            severity: Severity::Error,
            location: Some(location),
            message: error.to_string(),
        },
        other => Problem::from_error(other),
    }
}

/// `first` (the error loading stopped at), saying how many more errors
/// `fwdkin check` finds in the same file (`problems`, what it lists).
/// (Shared with the MJCF reader.)
pub(crate) fn with_more_errors(
    first: crate::Error,
    problems: &[crate::frontend::urdf::check::Problem],
) -> crate::Error {
    use crate::frontend::urdf::check::Severity;
    let errors = problems
        .iter()
        .filter(|p| p.severity == Severity::Error)
        .count();
    if errors <= 1 {
        return first;
    }
    let more = errors - 1;
    match first {
        crate::Error::Parse { location, message } => crate::Error::Parse {
            location,
            message: format!(
                "{message} (and {more} more error{}: `fwdkin check` lists them all)",
                if more == 1 { "" } else { "s" }
            ),
        },
        first => crate::Error::MoreErrors {
            first: Box::new(first),
            more,
        },
    }
}

/// A number, or a string holding a constant expression.
#[derive(Clone, Debug)]
enum NumOrExpr {
    Num(f64),
    Text(String),
}

impl<'de> Deserialize<'de> for NumOrExpr {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        struct V;
        impl Visitor<'_> for V {
            type Value = NumOrExpr;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                write!(f, "a number or an expression string such as \"pi/2\"")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> std::result::Result<NumOrExpr, E> {
                Ok(NumOrExpr::Num(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> std::result::Result<NumOrExpr, E> {
                Ok(NumOrExpr::Num(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> std::result::Result<NumOrExpr, E> {
                Ok(NumOrExpr::Num(v as f64))
            }
            fn visit_str<E: de::Error>(self, v: &str) -> std::result::Result<NumOrExpr, E> {
                Ok(NumOrExpr::Text(v.to_string()))
            }
        }
        d.deserialize_any(V)
    }
}

type Num = Spanned<NumOrExpr>;
type List<T> = Spanned<Vec<Spanned<T>>>;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileSpec {
    name: Option<Spanned<String>>,
    ets: Option<Spanned<String>>,
    limits: Option<List<Vec<Num>>>,
    urdf: Option<Spanned<String>>,
    dh: Option<Spanned<DhSpec>>,
    mdh: Option<Spanned<DhSpec>>,
    poe: Option<Spanned<PoeSpec>>,
    screw: Option<Spanned<ScrewSpec>>,
    params: Option<BTreeMap<Spanned<String>, Num>>,
    base: Option<Spanned<PlacementSpec>>,
    tool: Option<Spanned<PlacementSpec>>,
    frames: Option<Vec<Spanned<FrameSpec>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct DhSpec {
    joints: List<DhJointSpec>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct DhJointSpec {
    #[serde(rename = "type")]
    joint_type: Spanned<String>,
    theta: Option<Num>,
    d: Option<Num>,
    a: Option<Num>,
    alpha: Option<Num>,
    offset: Option<Num>,
    limits: Option<Spanned<Vec<Num>>>,
    flip: Option<bool>,
    name: Option<Spanned<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PoeSpec {
    axes: List<Vec<f64>>,
    offsets: List<Vec<Num>>,
    types: List<String>,
    names: Option<List<String>>,
    limits: Option<List<Vec<Num>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ScrewSpec {
    frame: Spanned<String>,
    axes: List<Vec<f64>>,
    home: Spanned<Vec<Vec<f64>>>,
    names: Option<List<String>>,
    limits: Option<List<Vec<Num>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PlacementSpec {
    xyz: Option<Spanned<Vec<Num>>>,
    rpy: Option<Spanned<Vec<Num>>>,
    matrix: Option<Spanned<Vec<Vec<f64>>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FrameSpec {
    name: Spanned<String>,
    parent: Spanned<String>,
    xyz: Option<Spanned<Vec<Num>>>,
    rpy: Option<Spanned<Vec<Num>>>,
    matrix: Option<Spanned<Vec<Vec<f64>>>>,
}

/// What the conversion needs: the text (for locations) and the parameters.
struct Cx<'a> {
    text: &'a str,
    file: &'a str,
    params: Params,
    /// Warnings of a wrapped URDF, passed on to the caller.
    warnings: &'a std::cell::RefCell<Vec<crate::Diagnostic>>,
    /// In check mode, every error found so far (reading goes on past them).
    collected: Option<std::cell::RefCell<Vec<Error>>>,
}

/// Where the entries that the builder's errors name are written: each
/// joint's entry (with its name and limits), the description, base and tool.
#[derive(Default)]
struct Places {
    /// The description (`[dh]`, `ets = "..."`, ...).
    description: Range<usize>,
    /// Per builder joint (in the order the builder received them).
    joints: Vec<JointPlace>,
    /// `[base]`, if given.
    base: Option<Range<usize>>,
    /// `[tool]`, if given.
    tool: Option<Range<usize>>,
    /// Where the constant after the last joint is written (the last DH row,
    /// POE's tool offset), if not the description.
    tail: Option<Range<usize>>,
    /// Whether the links' frames `link1`, `link2`, ... are DH rows' frames.
    link_frames: bool,
}

#[derive(Clone, Default)]
struct JointPlace {
    entry: Range<usize>,
    name: Option<Range<usize>>,
    limits: Option<Range<usize>>,
}

impl Places {
    /// Where the builder's error `e` belongs.
    fn of(&self, e: &crate::error::ModelError) -> Range<usize> {
        use crate::error::{ModelError::*, Subject};
        let joint = |i: usize| self.joints.get(i).cloned().unwrap_or_default();
        let frame = |f: &str| -> Range<usize> {
            if f == "tool" {
                return self
                    .tool
                    .clone()
                    .or_else(|| self.tail.clone())
                    .unwrap_or_else(|| self.description.clone());
            }
            match f.strip_prefix("link").and_then(|i| i.parse::<usize>().ok()) {
                Some(i) if self.link_frames && i >= 1 && i <= self.joints.len() => {
                    joint(i - 1).entry
                }
                _ => self.description.clone(),
            }
        };
        let span = match e {
            DuplicateJoint { second, .. } => {
                let j = joint(*second);
                j.name.unwrap_or(j.entry)
            }
            BadLimits { joint: j, .. } | LimitsTooWide { joint: j, .. } => {
                let j = joint(j.index);
                j.limits.unwrap_or(j.entry)
            }
            NotFinite {
                subject: Subject::Frame(f),
                ..
            }
            | FrameReachOverflow { frame: f } => frame(f),
            NotFinite {
                subject: Subject::Model,
                ..
            } => self
                .base
                .clone()
                .unwrap_or_else(|| self.description.clone()),
            other => match other.joint() {
                Some(j) => joint(j.index).entry,
                None => self.description.clone(),
            },
        };
        if span == (0..0) {
            self.description.clone()
        } else {
            span
        }
    }
}

impl<'a> Cx<'a> {
    fn new(
        text: &'a str,
        file: &'a str,
        warnings: &'a std::cell::RefCell<Vec<crate::Diagnostic>>,
        check: bool,
    ) -> Cx<'a> {
        Cx {
            text,
            file,
            params: Params::new(),
            warnings,
            collected: check.then(Default::default),
        }
    }

    /// Parses and builds the model.
    fn read(mut self) -> Result<Model> {
        self.parse_and_build()
    }

    fn parse_and_build(&mut self) -> Result<Model> {
        let spec: FileSpec = toml::from_str(self.text).map_err(|e| {
            let at = e.span().map(|s| s.start).unwrap_or(0);
            self.error(at, e.message().trim_end().to_string())
        })?;
        self.build(spec)
    }

    /// In check mode: every error, and the model if it could still be built.
    fn read_collecting(mut self) -> (Vec<Error>, Option<Model>) {
        let result = self.parse_and_build();
        let mut errors = self
            .collected
            .take()
            .map(|c| c.into_inner())
            .unwrap_or_default();
        match result {
            Ok(m) => (errors, Some(m)),
            Err(e) => {
                if !errors.contains(&e) {
                    errors.push(e);
                }
                (errors, None)
            }
        }
    }

    /// Reports `e`: in check mode it is collected and `Ok` lets the caller
    /// go on with a stand-in; when loading, it is the error.
    fn report(&self, e: Error) -> Result<()> {
        match &self.collected {
            Some(c) => {
                c.borrow_mut().push(e);
                Ok(())
            }
            None => Err(e),
        }
    }

    /// `r`'s value, or in check mode `stand_in` once its error is reported.
    fn or<T>(&self, r: Result<T>, stand_in: T) -> Result<T> {
        match r {
            Ok(v) => Ok(v),
            Err(e) => {
                self.report(e)?;
                Ok(stand_in)
            }
        }
    }

    /// A builder error placed at the entry it names.
    fn placed(&self, e: crate::error::ModelError, places: &Places) -> Error {
        Error::Model {
            location: Some(Location::from_offset(
                Some(self.file),
                self.text,
                places.of(&e).start,
            )),
            error: Box::new(e),
        }
    }

    /// A description's `to_model_reporting` result, every builder problem
    /// placed (in check mode, each one reported).
    fn built(
        &self,
        build: impl FnOnce(&mut dyn FnMut(crate::error::ModelError) -> Result<()>) -> Result<Model>,
        places: &Places,
    ) -> Result<Model> {
        let result = build(&mut |e| self.report(self.placed(e, places)));
        result.map_err(|e| match e {
            Error::Model {
                location: None,
                error,
            } => self.placed(*error, places),
            other => other,
        })
    }

    fn error(&self, at: usize, message: String) -> Error {
        Error::Parse {
            location: Location::from_offset(Some(self.file), self.text, at),
            message,
        }
    }

    fn err<T>(&self, span: Range<usize>, message: String) -> Result<T> {
        Err(self.error(span.start, message))
    }

    /// Offset in the file of byte `at` of a string value at `span`, when the
    /// string is written without escapes (else the string's start).
    fn inside_string(&self, span: &Range<usize>, value: &str, at: usize) -> usize {
        let raw = &self.text[span.clone()];
        for quote in ["\"\"\"", "'''", "\"", "'"] {
            if raw.len() >= 2 * quote.len()
                && raw.starts_with(quote)
                && raw.ends_with(quote)
                && &raw[quote.len()..raw.len() - quote.len()] == value
            {
                return span.start + quote.len() + at;
            }
        }
        span.start
    }

    /// Values the parameters in dependency order (each one once: linear in
    /// their number, however long a chain `p2 = "p1"`, `p3 = "p2"`, ... is);
    /// returns those that could not be valued (an unknown name, a cycle, an
    /// error), in their given order.
    fn value_params<'v>(&mut self, pending: Vec<(String, &'v Num)>) -> Vec<(String, &'v Num)> {
        use std::collections::HashMap;
        let index: HashMap<&str, usize> = pending
            .iter()
            .enumerate()
            .map(|(i, (n, _))| (n.as_str(), i))
            .collect();
        // waiting[i]: parameters of the file that i uses and that have no value yet;
        // blocked: i uses a name that is not a parameter, or does not parse.
        let mut waiting = vec![0usize; pending.len()];
        let mut blocked = vec![false; pending.len()];
        let mut users: Vec<Vec<usize>> = vec![Vec::new(); pending.len()];
        for (i, (_, v)) in pending.iter().enumerate() {
            match self.parse_expr(v) {
                Ok(e) => {
                    for dep in e.param_names() {
                        match index.get(dep) {
                            Some(&d) => {
                                waiting[i] += 1;
                                users[d].push(i);
                            }
                            None => blocked[i] = true,
                        }
                    }
                }
                Err(_) => blocked[i] = true,
            }
        }
        let mut ready: Vec<usize> = (0..pending.len())
            .filter(|&i| waiting[i] == 0 && !blocked[i])
            .collect();
        let mut valued = vec![false; pending.len()];
        while let Some(i) = ready.pop() {
            let (name, v) = &pending[i];
            if let Ok(x) = self.number(v, &format!("parameter {name}")) {
                self.params.insert(name.clone(), x);
                valued[i] = true;
                for &u in &users[i] {
                    waiting[u] -= 1;
                    if waiting[u] == 0 && !blocked[u] {
                        ready.push(u);
                    }
                }
            }
        }
        pending
            .into_iter()
            .zip(valued)
            .filter_map(|(p, done)| (!done).then_some(p))
            .collect()
    }

    /// The expression a number-or-string stands for; one whose value is
    /// known now must be finite.
    fn expr(&self, v: &Num) -> Result<Expr> {
        let e = self.parse_expr(v)?;
        // A value known now (`"1/0"`) must be finite, said here with its
        // location, not later about the model.
        if let (NumOrExpr::Text(t), Ok(x)) = (v.get_ref(), e.eval(&self.params)) {
            if !x.is_finite() {
                return self.err(
                    v.span(),
                    format!(
                        "expression \"{}\" evaluates to {}, not a finite number",
                        crate::error::quote(t, 0),
                        crate::error::number(x)
                    ),
                );
            }
        }
        Ok(e)
    }

    /// The expression a number-or-string stands for, unevaluated.
    fn parse_expr(&self, v: &Num) -> Result<Expr> {
        match v.get_ref() {
            NumOrExpr::Num(x) if !x.is_finite() => {
                self.err(v.span(), format!("{x} is not a finite number"))
            }
            NumOrExpr::Num(x) => Ok(Expr::Num(*x)),
            NumOrExpr::Text(t) => Expr::parse(t).map_err(|(at, m)| {
                self.error(
                    self.inside_string(&v.span(), t, at),
                    format!("in expression \"{}\": {m}", crate::error::quote(t, at)),
                )
            }),
        }
    }

    /// A number-or-string that must have a value now.
    fn number(&self, v: &Num, what: &str) -> Result<f64> {
        let e = self.parse_expr(v)?;
        match e.eval(&self.params) {
            Ok(x) if x.is_finite() => Ok(x),
            Ok(x) => self.err(
                v.span(),
                format!(
                    "{what} evaluates to {}, not a finite number",
                    crate::error::number(x)
                ),
            ),
            Err(p) => self.err(
                v.span(),
                format!(
                    "{what} must be a number, but parameter '{}' has no value in [params]",
                    p.name
                ),
            ),
        }
    }

    fn limits(&self, v: &Spanned<Vec<Num>>) -> Result<Limits> {
        if v.get_ref().len() != 2 {
            return self.err(
                v.span(),
                format!(
                    "expected limits [lower, upper], got {} numbers",
                    v.get_ref().len()
                ),
            );
        }
        let lower = self.number(&v.get_ref()[0], "a limit")?;
        let upper = self.number(&v.get_ref()[1], "a limit")?;
        if lower > upper {
            return self.err(
                v.span(),
                format!("limits [{lower}, {upper}]: the lower limit exceeds the upper"),
            );
        }
        Ok(Limits { lower, upper })
    }

    fn limits_list(&self, v: &List<Vec<Num>>, n: usize, what: &str) -> Result<Vec<Limits>> {
        if v.get_ref().len() != n {
            return self.err(
                v.span(),
                format!(
                    "{} limits given for the {n} joints of {what}: expected one [lower, upper] per joint",
                    v.get_ref().len()
                ),
            );
        }
        let stand_in = Limits {
            lower: 0.0,
            upper: 0.0,
        };
        v.get_ref()
            .iter()
            .map(|l| self.or(self.limits(l), stand_in))
            .collect()
    }

    fn names(&self, v: &List<String>, n: usize, what: &str) -> Result<Vec<String>> {
        if v.get_ref().len() != n {
            return self.err(
                v.span(),
                format!(
                    "{} names given for the {n} joints of {what}",
                    v.get_ref().len()
                ),
            );
        }
        // Two joints of one name: the builder's DuplicateJoint, placed at the second.
        Ok(v.get_ref().iter().map(|s| s.get_ref().clone()).collect())
    }

    fn vec3(&self, v: &Spanned<Vec<f64>>, what: &str) -> Result<[f64; 3]> {
        let x = v.get_ref();
        if x.len() != 3 {
            return self.err(
                v.span(),
                format!("{what}: expected 3 numbers, got {}", x.len()),
            );
        }
        if x.iter().any(|c| !c.is_finite()) {
            return self.err(v.span(), format!("{what} {x:?} is not finite"));
        }
        Ok([x[0], x[1], x[2]])
    }

    fn matrix(&self, v: &Spanned<Vec<Vec<f64>>>) -> Result<Pose> {
        let m = v.get_ref();
        if m.len() != 4 || m.iter().any(|r| r.len() != 4) {
            return self.err(
                v.span(),
                "expected a 4x4 matrix [[r00, r01, r02, x], [r10, r11, r12, y], [r20, r21, r22, z], [0, 0, 0, 1]]"
                    .into(),
            );
        }
        let mut a = [[0.0; 4]; 4];
        for (i, row) in m.iter().enumerate() {
            a[i].copy_from_slice(row);
        }
        Pose::from_matrix(&a).or_else(|e| self.err(v.span(), e.to_string()))
    }

    /// `xyz` + `rpy` (`Trans(xyz) · Rz(yaw) · Ry(pitch) · Rx(roll)`) or `matrix`.
    fn placement(
        &self,
        xyz: &Option<Spanned<Vec<Num>>>,
        rpy: &Option<Spanned<Vec<Num>>>,
        matrix: &Option<Spanned<Vec<Vec<f64>>>>,
        unbound: &mut Vec<String>,
    ) -> Result<ConstTransform> {
        if let Some(m) = matrix {
            if let Some(other) = xyz.as_ref().or(rpy.as_ref()) {
                return self.err(
                    other.span(),
                    "give either matrix or xyz/rpy, not both".into(),
                );
            }
            return Ok(ConstTransform::from_pose(self.matrix(m)?));
        }
        let three = |v: &Spanned<Vec<Num>>, what: &str| -> Result<Vec<Expr>> {
            if v.get_ref().len() != 3 {
                return self.err(
                    v.span(),
                    format!("{what}: expected 3 numbers, got {}", v.get_ref().len()),
                );
            }
            v.get_ref().iter().map(|x| self.expr(x)).collect()
        };
        let mut seq = Vec::new();
        if let Some(v) = xyz {
            for (a, e) in [Axis::X, Axis::Y, Axis::Z]
                .into_iter()
                .zip(three(v, "xyz")?)
            {
                seq.push(Elementary::Trans(a, e));
            }
        }
        if let Some(v) = rpy {
            let e = three(v, "rpy")?;
            seq.push(Elementary::Rot(Axis::Z, e[2].clone()));
            seq.push(Elementary::Rot(Axis::Y, e[1].clone()));
            seq.push(Elementary::Rot(Axis::X, e[0].clone()));
        }
        let (t, u) = ConstTransform::from_sequence(seq, &self.params);
        unbound.extend(u);
        Ok(t)
    }

    fn place(
        &self,
        p: &Option<Spanned<PlacementSpec>>,
        unbound: &mut Vec<String>,
    ) -> Result<ConstTransform> {
        match p {
            None => Ok(ConstTransform::identity()),
            Some(p) => {
                let s = p.get_ref();
                self.placement(&s.xyz, &s.rpy, &s.matrix, unbound)
            }
        }
    }

    fn build(&mut self, spec: FileSpec) -> Result<Model> {
        // Parameters first: every other value may use them. A parameter may
        // be an expression of others, in any order (valued in dependency order).
        if let Some(params) = &spec.params {
            let mut pending = Vec::new();
            for (k, v) in params {
                let name = k.get_ref();
                let ok = name.chars().next().is_some_and(crate::expr::is_ident_start)
                    && name.chars().all(crate::expr::is_ident_char)
                    && name != "pi";
                if !ok {
                    self.report(self.error(
                        k.span().start,
                        format!("parameter name '{name}': expected a name of letters, digits and _ (not pi)"),
                    ))?;
                    continue;
                }
                pending.push((name.clone(), v));
            }
            pending = self.value_params(pending);
            // Those left: each one's own error (an unknown parameter, a
            // cycle, a value that is not finite); loading stops at the first.
            // A parameter that uses one reported before it (its partner in
            // a cycle, or one without a value) is no problem of its own.
            let mut reported = std::collections::HashSet::new();
            for (name, v) in &pending {
                let consequence = self
                    .parse_expr(v)
                    .is_ok_and(|e| e.param_names().iter().any(|n| reported.contains(*n)));
                if !consequence {
                    self.report(self.param_error(name, v, &pending))?;
                }
                reported.insert(name.as_str());
            }
            // Checking goes on: a stand-in value, so that every use of the
            // parameter is not one more error.
            for (name, _) in pending {
                self.params.insert(name, 0.0);
            }
        }
        // Exactly one description.
        let kinds: Vec<(&str, Range<usize>)> = [
            ("[dh]", spec.dh.as_ref().map(|s| s.span())),
            ("[mdh]", spec.mdh.as_ref().map(|s| s.span())),
            ("[poe]", spec.poe.as_ref().map(|s| s.span())),
            ("[screw]", spec.screw.as_ref().map(|s| s.span())),
            ("ets", spec.ets.as_ref().map(|s| s.span())),
            ("urdf", spec.urdf.as_ref().map(|s| s.span())),
        ]
        .into_iter()
        .filter_map(|(k, s)| s.map(|s| (k, s)))
        .collect();
        const ONE_OF: &str = "one of [dh], [mdh], [poe], [screw], ets = \"...\" or urdf = \"...\"";
        match kinds.len() {
            0 => return Err(self.error(0, format!("no robot described: expected {ONE_OF}"))),
            1 => {}
            _ => {
                let (a, b) = (&kinds[0], &kinds[1]);
                let second = if a.1.start > b.1.start { a } else { b };
                let first = if a.1.start > b.1.start { b } else { a };
                return self.err(
                    second.1.clone(),
                    format!(
                        "{} given as well as {}: a model file describes its robot with exactly {ONE_OF}",
                        second.0, first.0
                    ),
                );
            }
        }
        if let (Some(l), None) = (&spec.limits, &spec.ets) {
            return self.err(
                l.span(),
                "top-level limits belong to an ets string; for [dh] and [mdh] give limits in each joint, for [poe] and [screw] in their table"
                    .into(),
            );
        }
        let name = match &spec.name {
            Some(n) => n.get_ref().clone(),
            None => std::path::Path::new(self.file)
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "model".into()),
        };
        let mut unbound = Vec::new();
        let mut ets_failed = false;
        let base = self.place(&spec.base, &mut unbound);
        let base = self.or(base, ConstTransform::identity())?;
        let tool = self.place(&spec.tool, &mut unbound);
        let tool = self.or(tool, ConstTransform::identity())?;
        let mut places = Places {
            base: spec.base.as_ref().map(|b| b.span()),
            tool: spec.tool.as_ref().map(|t| t.span()),
            ..Places::default()
        };
        if let Some(u) = &spec.urdf {
            return self.urdf(u, &spec, base, tool, unbound);
        }
        let model = if let Some(dh) = spec.dh.as_ref().or(spec.mdh.as_ref()) {
            let convention = if spec.dh.is_some() {
                Convention::Standard
            } else {
                Convention::Modified
            };
            let mut rows = Vec::new();
            places.description = dh.span();
            places.link_frames = convention == Convention::Standard;
            for j in dh.get_ref().joints.get_ref() {
                rows.push(self.dh_row(j)?);
                places.joints.push(JointPlace {
                    entry: j.span(),
                    name: j.get_ref().name.as_ref().map(|n| n.span()),
                    limits: j.get_ref().limits.as_ref().map(|l| l.span()),
                });
            }
            places.tail = places.joints.last().map(|j| j.entry.clone());
            let mut t = DhTable::new(name, convention, rows);
            t.base = base;
            t.tool = tool;
            t.params = self.params.clone();
            self.built(|r| t.to_model_reporting(r), &places)
        } else if let Some(p) = &spec.poe {
            places.description = p.span();
            self.poe(p.get_ref(), name, base, tool, places)
        } else if let Some(s) = &spec.screw {
            places.description = s.span();
            self.screw(s.get_ref(), name, base, tool, places)
        } else {
            let ets = spec.ets.as_ref().expect("one description is given");
            let text = ets.get_ref();
            // In check mode a string that does not parse is reported, an
            // empty chain stands in, and the rest of the file is checked
            // (limits one by one; frames but not their parents).
            let terms = match crate::frontend::ets::parse(text) {
                Ok(t) => t,
                Err((at, m)) => {
                    self.report(self.error(
                        self.inside_string(&ets.span(), text, at),
                        format!("in ETS string: {m}"),
                    ))?;
                    ets_failed = true;
                    for l in spec.limits.iter().flat_map(|l| l.get_ref()) {
                        if let Err(e) = self.limits(l) {
                            self.report(e)?;
                        }
                    }
                    Vec::new()
                }
            };
            let mut c = EtsChain {
                name,
                terms,
                params: self.params.clone(),
                limits: None,
                base,
                tool,
            };
            places.description = ets.span();
            // Builder joints in q order: q1, q2, ... each at its term.
            let mut at: Vec<(usize, usize)> = c
                .terms
                .iter()
                .filter_map(|t| match t {
                    crate::description::EtsTerm::Joint { index, offset, .. } => {
                        Some((*index, *offset))
                    }
                    _ => None,
                })
                .collect();
            at.sort();
            let limit_spans: Vec<Range<usize>> = spec
                .limits
                .iter()
                .flat_map(|l| l.get_ref().iter().map(|x| x.span()))
                .collect();
            for (k, (_, offset)) in at.iter().enumerate() {
                let start = self.inside_string(&ets.span(), text, *offset);
                places.joints.push(JointPlace {
                    entry: start..start + 1,
                    name: None,
                    limits: limit_spans.get(k).cloned(),
                });
            }
            if let (Some(l), false) = (&spec.limits, ets_failed) {
                let limits = self.limits_list(l, c.joint_count(), "the ets string");
                c.limits = self.or(limits.map(Some), None)?;
            }
            self.built(|r| c.to_model_reporting(r), &places)
        }?;
        let mut model = self.add_frames(model, &spec, &mut unbound, ets_failed)?;
        for u in unbound {
            if !model.unbound.contains(&u) {
                model.unbound.push(u);
            }
        }
        Ok(model)
    }

    /// Why parameter `name` (one of `pending`, those without a value) has none.
    fn param_error(&self, name: &str, v: &Num, pending: &[(String, &Num)]) -> Error {
        let e = match self.parse_expr(v) {
            Ok(e) => e,
            Err(e) => return e,
        };
        let missing = match e.eval(&self.params) {
            Err(p) => p.name,
            // Valued but refused (not finite): number() says why.
            Ok(_) => {
                let what = format!("parameter {name}");
                return self.number(v, &what).err().unwrap_or_else(|| {
                    self.error(v.span().start, format!("{what} cannot be valued"))
                });
            }
        };
        let why = if pending.iter().any(|(n, _)| *n == missing) {
            "which depends on it in turn (a cycle)"
        } else {
            "which has no value in [params]"
        };
        self.error(
            v.span().start,
            format!("parameter {name} uses parameter '{missing}', {why}"),
        )
    }

    fn dh_row(&self, j: &Spanned<DhJointSpec>) -> Result<DhRow> {
        let s = j.get_ref();
        let joint_type = match s.joint_type.get_ref().as_str() {
            "revolute" => JointType::Revolute,
            "prismatic" => JointType::Prismatic,
            other => {
                self.report(self.error(
                    s.joint_type.span().start,
                    format!(
                        "unknown joint type \"{other}\": expected \"revolute\" or \"prismatic\""
                    ),
                ))?;
                JointType::Revolute
            }
        };
        // In check mode an entry with an error gets a stand-in (0, no limits).
        let e = |v: &Option<Num>| -> Result<Expr> {
            let r = v.as_ref().map_or(Ok(Expr::Num(0.0)), |v| self.expr(v));
            self.or(r, Expr::Num(0.0))
        };
        Ok(DhRow {
            name: s.name.as_ref().map(|n| n.get_ref().clone()),
            joint_type,
            theta: e(&s.theta)?,
            d: e(&s.d)?,
            a: e(&s.a)?,
            alpha: e(&s.alpha)?,
            offset: match &s.offset {
                Some(o) => self.or(self.number(o, "offset"), 0.0)?,
                None => 0.0,
            },
            limits: match &s.limits {
                Some(l) => self.or(self.limits(l).map(Some), None)?,
                None => None,
            },
            flip: s.flip.unwrap_or(false),
        })
    }

    fn poe(
        &self,
        p: &PoeSpec,
        name: String,
        base: ConstTransform,
        tool: ConstTransform,
        mut places: Places,
    ) -> Result<Model> {
        let n = p.axes.get_ref().len();
        let mut axes = Vec::with_capacity(n);
        for (k, a) in p.axes.get_ref().iter().enumerate() {
            let h = self.vec3(a, &format!("axis h_{}", k + 1)).and_then(|h| {
                crate::frontend::poe::check_unit_axis(h, &format!("axis h_{}", k + 1))
                    .map_err(|e| self.located(a.span(), e))
                    .map(|()| h)
            });
            axes.push(self.or(h, [0.0, 0.0, 1.0])?);
            places.joints.push(JointPlace {
                entry: a.span(),
                name: p
                    .names
                    .iter()
                    .find_map(|v| v.get_ref().get(k))
                    .map(|s| s.span()),
                limits: p
                    .limits
                    .iter()
                    .find_map(|v| v.get_ref().get(k))
                    .map(|s| s.span()),
            });
        }
        places.tail = p.offsets.get_ref().get(n).map(|o| o.span());
        let m = p.offsets.get_ref().len();
        if m != n && m != n + 1 {
            return self.err(
                p.offsets.span(),
                format!("{m} offsets for {n} axes: expected {n} (p_01 … p_{{n-1,n}}) or {} (with the tool offset p_ne)", n + 1),
            );
        }
        let mut offsets = Vec::with_capacity(m);
        for o in p.offsets.get_ref() {
            if o.get_ref().len() != 3 {
                return self.err(
                    o.span(),
                    format!("expected 3 numbers, got {}", o.get_ref().len()),
                );
            }
            let v = o.get_ref();
            let e = |x: &Num| self.or(self.expr(x), Expr::Num(0.0));
            offsets.push([e(&v[0])?, e(&v[1])?, e(&v[2])?]);
        }
        if p.types.get_ref().len() != n {
            return self.err(
                p.types.span(),
                format!("{} types for {n} axes", p.types.get_ref().len()),
            );
        }
        let mut types = Vec::with_capacity(n);
        for t in p.types.get_ref() {
            types.push(match t.get_ref().as_str() {
                "revolute" => JointType::Revolute,
                "continuous" => JointType::Continuous,
                "prismatic" => JointType::Prismatic,
                other => {
                    self.report(self.error(
                        t.span().start,
                        format!("unknown joint type \"{other}\": expected \"revolute\", \"continuous\" or \"prismatic\""),
                    ))?;
                    JointType::Revolute
                }
            });
        }
        let chain = PoeChain {
            name,
            axes,
            offsets,
            types,
            names: p
                .names
                .as_ref()
                .map(|v| self.names(v, n, "[poe]"))
                .transpose()?,
            limits: p
                .limits
                .as_ref()
                .map(|v| self.limits_list(v, n, "[poe]"))
                .transpose()?,
            params: self.params.clone(),
            base,
            tool,
        };
        self.built(|r| chain.to_model_reporting(r), &places)
    }

    fn screw(
        &self,
        s: &ScrewSpec,
        name: String,
        base: ConstTransform,
        tool: ConstTransform,
        mut places: Places,
    ) -> Result<Model> {
        let frame = match s.frame.get_ref().as_str() {
            "space" => ScrewFrame::Space,
            "body" => ScrewFrame::Body,
            other => {
                return self.err(
                    s.frame.span(),
                    format!("unknown screw frame \"{other}\": expected \"space\" or \"body\""),
                )
            }
        };
        let n = s.axes.get_ref().len();
        let mut axes = Vec::with_capacity(n);
        for (k, a) in s.axes.get_ref().iter().enumerate() {
            let v = a.get_ref();
            if v.len() != 6 {
                return self.err(
                    a.span(),
                    format!(
                        "screw axis {}: expected 6 numbers (wx, wy, wz, vx, vy, vz), got {}",
                        k + 1,
                        v.len()
                    ),
                );
            }
            let s6 = [v[0], v[1], v[2], v[3], v[4], v[5]];
            let checked = crate::frontend::screw::check_axis(&s6, k + 1)
                .map_err(|e| self.located(a.span(), e))
                .map(|()| s6);
            axes.push(self.or(checked, [0.0, 0.0, 1.0, 0.0, 0.0, 0.0])?);
            places.joints.push(JointPlace {
                entry: a.span(),
                name: s
                    .names
                    .iter()
                    .find_map(|v| v.get_ref().get(k))
                    .map(|x| x.span()),
                limits: s
                    .limits
                    .iter()
                    .find_map(|v| v.get_ref().get(k))
                    .map(|x| x.span()),
            });
        }
        let chain = ScrewChain {
            name,
            frame,
            axes,
            home: self.matrix(&s.home)?,
            names: s
                .names
                .as_ref()
                .map(|v| self.names(v, n, "[screw]"))
                .transpose()?,
            limits: s
                .limits
                .as_ref()
                .map(|v| self.limits_list(v, n, "[screw]"))
                .transpose()?,
            base,
            tool,
        };
        self.built(|r| chain.to_model_reporting(r), &places)
    }

    /// An error from the model layer, placed at `span`.
    fn located(&self, span: Range<usize>, e: Error) -> Error {
        match e {
            Error::Model {
                location: None,
                error,
            } => Error::Model {
                location: Some(Location::from_offset(
                    Some(self.file),
                    self.text,
                    span.start,
                )),
                error,
            },
            other => self.error(span.start, other.to_string()),
        }
    }

    fn urdf(
        &self,
        u: &Spanned<String>,
        spec: &FileSpec,
        base: ConstTransform,
        tool: ConstTransform,
        mut unbound: Vec<String>,
    ) -> Result<Model> {
        let dir = std::path::Path::new(self.file)
            .parent()
            .unwrap_or(std::path::Path::new(""));
        let path = dir.join(u.get_ref());
        let path = path.to_string_lossy();
        let mut model = crate::frontend::urdf::load_file(&path).map_err(|e| match e {
            e @ (Error::Parse { .. }
            | Error::Model {
                location: Some(_), ..
            }) => e,
            other => self.located(u.span(), other),
        })?;
        self.warnings
            .borrow_mut()
            .extend(model.diagnostics().iter().cloned());
        if let Some(n) = &spec.name {
            model = model.with_name(n.get_ref().clone());
        }
        model = model.with_base(&base);
        if let Some(t) = &spec.tool {
            let leaves = model.leaf_slots();
            if leaves.len() != 1 {
                let names: Vec<&str> = leaves
                    .iter()
                    .map(|&l| model.links()[l].name.as_str())
                    .collect();
                return self.err(
                    t.span(),
                    format!(
                        "[tool] needs one end link, but the URDF has {} leaf links ({}); add a [[frames]] entry with name = \"tool\" and its parent link instead",
                        leaves.len(),
                        names.join(", ")
                    ),
                );
            }
            let leaf = model.links()[leaves[0]].name.clone();
            model = model
                .with_frame("tool", &leaf, tool)
                .map_err(|e| self.located(t.span(), e))?;
        }
        model = self.add_frames(model, spec, &mut unbound, false)?;
        for n in unbound {
            if !model.unbound.contains(&n) {
                model.unbound.push(n);
            }
        }
        Ok(model)
    }

    fn add_frames(
        &self,
        mut model: Model,
        spec: &FileSpec,
        unbound: &mut Vec<String>,
        parents_unknown: bool,
    ) -> Result<Model> {
        // In check mode a frame with an error is reported and left out;
        // with `parents_unknown` (a stand-in description) a missing parent
        // is no error of the frame's.
        for f in spec.frames.iter().flatten() {
            let s = f.get_ref();
            let placement = match self.placement(&s.xyz, &s.rpy, &s.matrix, unbound) {
                Ok(p) => p,
                Err(e) => {
                    self.report(e)?;
                    continue;
                }
            };
            let name = s.name.get_ref();
            if model.has_frame(name) {
                self.report(self.error(
                    s.name.span().start,
                    format!("frame '{name}' already exists"),
                ))?;
                continue;
            }
            let parent = s.parent.get_ref().clone();
            // What is left to go wrong is the parent, or a placement that
            // overflows (a frame on a frame composes their placements): at
            // the parent, or at the entry. On an error the model is as it
            // was, so a check goes on with it.
            if let Err(e) = model.add_frame(name.clone(), &parent, placement) {
                let parent_missing = matches!(
                    &e,
                    Error::Model { error, .. }
                        if matches!(
                            **error,
                            crate::error::ModelError::UnknownFrameParent { .. }
                                | crate::error::ModelError::UnknownFrameLink { .. }
                        )
                );
                if parent_missing && parents_unknown && self.collected.is_some() {
                    continue;
                }
                let at = if parent_missing {
                    s.parent.span()
                } else {
                    f.span()
                };
                self.report(self.located(at, e))?;
            }
        }
        Ok(model)
    }
}
