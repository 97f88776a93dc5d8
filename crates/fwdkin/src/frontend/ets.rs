//! Elementary transform sequences as strings, as in Corke's
//! `trchain('Rz(q1)Tx(l1)Rz(q2)Tx(l2)')`.
//!
//! Grammar (whitespace is free between tokens):
//!
//! ```text
//! ets      := term (('*' | '⊕')? term)*    terms separated by spaces, '*', '⊕' or nothing
//! term     := op '(' argument ')'
//! op       := Rx | Ry | Rz | Tx | Ty | Tz  (either letter in either case: tx, rz, RZ)
//! argument := q<N> | -q<N>                 joint variable N (negated: the joint's flip)
//!           | expression                   a constant, see crate::expr::Expr::parse
//! ```
//!
//! A constant expression holds numbers (`1e-3`, `.5`), `pi`, named parameters
//! (valued from the model's parameters, or left symbolic), unary minus,
//! `+ - * /` and parentheses. Names `q<N>` are joint variables and may only
//! appear alone or negated.
//!
//! A number followed by `°` is in degrees (`Rx(-90°)`, rotations only).
//! This reads what Corke's Python toolbox prints, e.g.
//! `tz(0.333) ⊕ Rz(q0) ⊕ Rx(-90°) ⊕ Rz(q1)`, as it is.
//!
//! Joint variables are numbered by `N`: `q1 … qn` must each appear exactly
//! once, and `N` decides the variable's place in `q` (joint names `q<N>`).
//! A string that uses `q0` is numbered from zero, as Corke's toolbox prints
//! it: `q0 … q(n-1)` must each appear once and are read as `q1 … qn` (the
//! joint names are `q1 … qn`). A string uses one numbering or the other.
//! The constant transforms between two joints form the next joint's origin,
//! those before the first joint the first joint's origin, and those after the
//! last joint the tool transform (composed before any extra tool).
//! Frames: `link0` (the base), `link<i>` (right after the motion of the
//! `i`-th joint along the chain), and `tool`.

pub use crate::description::{EtsChain, EtsTerm};
use crate::elementary::{Axis, ConstTransform, Elementary};
use crate::error::{Error, Location, Result};
use crate::expr::{is_ident_char, Expr, Params, ParseError};
use crate::model::{JointSpec, JointType, Model, ModelBuilder};

/// Parses an ETS string into its terms, checking that the joint variables
/// are `q1 … qn`, each exactly once.
///
/// Errors give the byte offset of the offending character.
///
/// ```
/// use fwdkin::frontend::ets::{parse, EtsTerm};
/// let terms = parse("Rz(q1) Tx(l1) * Rz(q2)Tx(0.5)").unwrap();
/// assert_eq!(terms.len(), 4);
/// assert!(matches!(terms[0], EtsTerm::Joint { index: 1, .. }));
/// assert_eq!(parse("Rz(q1) Qx(2)").unwrap_err().0, 7);
/// ```
pub fn parse(text: &str) -> std::result::Result<Vec<EtsTerm>, ParseError> {
    let bytes = text.as_bytes();
    let mut pos = 0;
    let mut terms = Vec::new();
    let mut seen: Vec<(usize, usize)> = Vec::new(); // (index, offset)
    let skip = |pos: &mut usize| {
        while *pos < bytes.len() && (bytes[*pos] as char).is_ascii_whitespace() {
            *pos += 1;
        }
    };
    loop {
        skip(&mut pos);
        if pos >= bytes.len() {
            break;
        }
        let separator = if bytes[pos] == b'*' {
            Some(1)
        } else if text[pos..].starts_with('⊕') {
            Some('⊕'.len_utf8())
        } else {
            None
        };
        if let Some(len) = separator {
            if terms.is_empty() {
                return Err((pos, "'*' or '⊕' before the first term".into()));
            }
            pos += len;
            skip(&mut pos);
            if pos >= bytes.len() {
                return Err((pos, "expected a term after '*'".into()));
            }
        }
        let start = pos;
        let (rotation, axis) = match (bytes.get(pos), bytes.get(pos + 1)) {
            (
                Some(&k @ (b'R' | b'T' | b'r' | b't')),
                Some(&a @ (b'x' | b'y' | b'z' | b'X' | b'Y' | b'Z')),
            ) => {
                let axis = match a.to_ascii_lowercase() {
                    b'x' => Axis::X,
                    b'y' => Axis::Y,
                    _ => Axis::Z,
                };
                (k.eq_ignore_ascii_case(&b'R'), axis)
            }
            _ => {
                let end = token_end(text, start);
                let token = &text[start..end];
                return Err((
                    start,
                    format!("unknown token '{token}': expected Rx, Ry, Rz, Tx, Ty or Tz"),
                ));
            }
        };
        pos += 2;
        if pos < bytes.len() && is_ident_char(bytes[pos] as char) {
            let end = token_end(text, start);
            return Err((
                start,
                format!(
                    "unknown token '{}': expected Rx, Ry, Rz, Tx, Ty or Tz",
                    &text[start..end]
                ),
            ));
        }
        skip(&mut pos);
        if bytes.get(pos) != Some(&b'(') {
            return Err((
                pos,
                format!("expected '(' after {}", &text[start..start + 2]),
            ));
        }
        let open = pos;
        // The matching ')'.
        let mut depth = 0usize;
        let mut close = None;
        for (i, &b) in bytes.iter().enumerate().skip(open) {
            match b {
                b'(' => depth += 1,
                b')' => {
                    depth -= 1;
                    if depth == 0 {
                        close = Some(i);
                        break;
                    }
                }
                _ => {}
            }
        }
        let Some(close) = close else {
            return Err((open, "this '(' is never closed".into()));
        };
        let arg_start = open + 1;
        let arg = &text[arg_start..close];
        pos = close + 1;
        let term = match joint_variable(arg) {
            Some((negated, index, at)) => {
                if let Some(&(_, first)) = seen.iter().find(|(i, _)| *i == index) {
                    return Err((
                        arg_start + at,
                        format!(
                            "joint variable q{index} appears twice (first at offset {first}); \
                             each joint needs its own variable"
                        ),
                    ));
                }
                seen.push((index, arg_start + at));
                EtsTerm::Joint {
                    rotation,
                    axis,
                    index,
                    negated,
                    offset: start,
                }
            }
            None => {
                let converted;
                let arg = if arg.contains('°') {
                    if !rotation {
                        let at = arg.find('°').unwrap_or(0);
                        return Err((arg_start + at, "'°' (degrees) on a translation".into()));
                    }
                    converted = degrees_to_radians(arg).map_err(|(at, m)| (arg_start + at, m))?;
                    converted.as_str()
                } else {
                    arg
                };
                let e = Expr::parse(arg)
                    .map_err(|(at, m)| (arg_start + at.min(close - arg_start), m))?;
                if let Some(q) = e.param_names().into_iter().find(|n| is_joint_name(n)) {
                    let at = find_name(arg, q).unwrap_or(0);
                    return Err((
                        arg_start + at,
                        format!(
                            "joint variable {q} in an expression: a joint variable must \
                             stand alone (or negated, -{q}) as the argument"
                        ),
                    ));
                }
                EtsTerm::Const(if rotation {
                    Elementary::Rot(axis, e)
                } else {
                    Elementary::Trans(axis, e)
                })
            }
        };
        terms.push(term);
    }
    if terms.is_empty() {
        return Err((
            0,
            "empty ETS string: expected terms such as Rz(q1) Tx(0.5)".into(),
        ));
    }
    // Zero-based (Corke's toolbox prints q0 …): read q0 … q(n-1) as q1 … qn.
    let zero_based = seen.iter().any(|(i, _)| *i == 0);
    if zero_based {
        for (i, _) in seen.iter_mut() {
            *i += 1;
        }
        for t in terms.iter_mut() {
            if let EtsTerm::Joint { index, .. } = t {
                *index += 1;
            }
        }
    }
    // q1 … qn, no gaps.
    let n = seen.len();
    for k in 1..=n {
        if !seen.iter().any(|(i, _)| *i == k) {
            let (big, at) = seen
                .iter()
                .copied()
                .filter(|(i, _)| *i > n)
                .min()
                .expect("some index exceeds n when one is missing");
            let z = usize::from(zero_based);
            return Err((
                at,
                format!(
                    "joint variable q{} but no q{}: the {n} joint variables must be q{} … q{}",
                    big - z,
                    k - z,
                    1 - z,
                    n - z
                ),
            ));
        }
    }
    Ok(terms)
}

/// `arg` with each `NUMBER°` written as `(NUMBER*pi/180)`.
fn degrees_to_radians(arg: &str) -> std::result::Result<String, ParseError> {
    let mut out = String::with_capacity(arg.len() + 16);
    for (at, c) in arg.char_indices() {
        if c != '°' {
            out.push(c);
            continue;
        }
        // The byte after the last character that is not part of a number
        // (that character may be several bytes long: `Rx(é°)`).
        let digits = out
            .trim_end()
            .char_indices()
            .rev()
            .find(|&(_, ch)| !(ch.is_ascii_digit() || ch == '.' || ch == 'e' || ch == 'E'))
            .map_or(0, |(i, ch)| i + ch.len_utf8());
        let number = out[digits..].trim_end().to_string();
        if number.is_empty() || number.parse::<f64>().is_err() {
            return Err((at, "'°' must follow a number (as in 90°)".into()));
        }
        out.truncate(digits);
        out.push_str(&format!("({number}*pi/180)"));
    }
    Ok(out)
}

/// End of the token starting at `start` (letters, digits, `_`; at least one character).
fn token_end(text: &str, start: usize) -> usize {
    let rest = &text[start..];
    let len = rest
        .char_indices()
        .find(|&(_, c)| !is_ident_char(c))
        .map(|(i, _)| i)
        .unwrap_or(rest.len());
    start + len.max(rest.chars().next().map_or(0, char::len_utf8))
}

/// `q<digits>`.
fn is_joint_name(name: &str) -> bool {
    name.len() > 1 && name.starts_with('q') && name[1..].bytes().all(|b| b.is_ascii_digit())
}

/// `(negated, N, offset of q)` if `arg` is `qN` or `-qN` (with spaces around).
fn joint_variable(arg: &str) -> Option<(bool, usize, usize)> {
    let trimmed_start = arg.len() - arg.trim_start().len();
    let t = arg.trim();
    let (negated, rest, at) = match t.strip_prefix('-') {
        Some(r) => {
            let r2 = r.trim_start();
            (true, r2, trimmed_start + 1 + (r.len() - r2.len()))
        }
        None => (false, t, trimmed_start),
    };
    if !is_joint_name(rest) {
        return None;
    }
    rest[1..].parse().ok().map(|n| (negated, n, at))
}

/// Offset of the whole word `name` in `text`.
fn find_name(text: &str, name: &str) -> Option<usize> {
    let b = text.as_bytes();
    let mut from = 0;
    while let Some(i) = text[from..].find(name) {
        let at = from + i;
        let end = at + name.len();
        let before_ok = at == 0 || !is_ident_char(b[at - 1] as char);
        let after_ok = end >= b.len() || !is_ident_char(b[end] as char);
        if before_ok && after_ok {
            return Some(at);
        }
        from = at + 1;
    }
    None
}

impl EtsChain {
    /// Parses `text`; errors are located in the string (column = character).
    pub fn parse(name: impl Into<String>, text: &str) -> Result<EtsChain> {
        let terms = parse(text).map_err(|(at, message)| Error::Parse {
            location: Location::from_offset(None, text, at),
            message: format!("in ETS string: {message}"),
        })?;
        Ok(EtsChain {
            name: name.into(),
            terms,
            params: Params::new(),
            limits: None,
            base: ConstTransform::identity(),
            tool: ConstTransform::identity(),
        })
    }

    /// Number of joints.
    pub fn joint_count(&self) -> usize {
        self.terms
            .iter()
            .filter(|t| matches!(t, EtsTerm::Joint { .. }))
            .count()
    }

    /// Compiles the chain into a [`Model`].
    ///
    /// ```
    /// use fwdkin::frontend::ets::EtsChain;
    /// let mut c = EtsChain::parse("2r", "Rz(q1) Tx(l1) Rz(q2) Tx(0.5)").unwrap();
    /// c.params.insert("l1".into(), 1.0);
    /// let m = c.to_model().unwrap();
    /// let p = m.frame_pose(&[0.0, std::f64::consts::FRAC_PI_2], "tool").unwrap();
    /// assert!((p.translation[0] - 1.0).abs() < 1e-15 && (p.translation[1] - 0.5).abs() < 1e-15);
    /// ```
    pub fn to_model(&self) -> Result<Model> {
        self.to_model_reporting(&mut |e| Err(e.into()))
    }

    /// `to_model`, passing every builder problem to `report` (see
    /// `ModelBuilder::build_reporting`): the model file places each in its source.
    pub(crate) fn to_model_reporting(
        &self,
        report: &mut dyn FnMut(crate::error::ModelError) -> Result<()>,
    ) -> Result<Model> {
        let n = self.joint_count();
        if let Some(l) = &self.limits {
            if l.len() != n {
                return Err(crate::error::ModelError::Count {
                    description: "ETS string",
                    items: "limits",
                    got: l.len(),
                    expected: n,
                    of: "joints",
                }
                .into());
            }
        }
        let mut b = ModelBuilder::new(self.name.clone());
        b.set_base(self.base.clone());
        b.add_named_link("link0");
        let mut unbound = Vec::new();
        let mut value = |seq: Vec<Elementary>| {
            let (t, u) = ConstTransform::from_sequence(seq, &self.params);
            unbound.extend(u);
            t
        };
        // Joints in chain order; added to the builder in q order so that the
        // variables are q1 … qn.
        let mut joints: Vec<(usize, JointSpec)> = Vec::with_capacity(n);
        let mut pending: Vec<Elementary> = Vec::new();
        let mut chain_pos = 0;
        for term in &self.terms {
            match term {
                EtsTerm::Const(e) => pending.push(e.clone()),
                EtsTerm::Joint {
                    rotation,
                    axis,
                    index,
                    negated,
                    ..
                } => {
                    chain_pos += 1;
                    let link = format!("link{chain_pos}");
                    b.add_named_link(link.clone());
                    let mut j = JointSpec::of_type(
                        format!("q{index}"),
                        if *rotation {
                            JointType::Revolute
                        } else {
                            JointType::Prismatic
                        },
                    )
                    .between(format!("link{}", chain_pos - 1), link)
                    .origin(value(std::mem::take(&mut pending)))
                    .axis(axis.unit());
                    j.flip = *negated;
                    j.limits = self.limits.as_ref().map(|l| l[index - 1]);
                    joints.push((*index, j));
                }
            }
        }
        joints.sort_by_key(|(i, _)| *i);
        for (_, j) in joints {
            b.add_joint(j);
        }
        let trailing = value(pending);
        b.add_frame(
            "tool",
            format!("link{chain_pos}"),
            trailing.then(&self.tool),
        );
        b.set_params(self.params.clone(), unbound);
        b.build_reporting(report)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Limits;
    use crate::pose::Pose;

    #[test]
    fn separators_and_arguments() {
        let t = parse("Rz(q2)*Tx(-0.5*l1) Ty( pi/2 )Rx(-q1)").unwrap();
        assert_eq!(t.len(), 4);
        assert!(matches!(
            t[0],
            EtsTerm::Joint {
                rotation: true,
                axis: Axis::Z,
                index: 2,
                negated: false,
                offset: 0
            }
        ));
        assert!(matches!(
            t[3],
            EtsTerm::Joint {
                rotation: true,
                axis: Axis::X,
                index: 1,
                negated: true,
                ..
            }
        ));
        assert_eq!(
            t[1],
            EtsTerm::Const(Elementary::tx(Expr::parse("-0.5*l1").unwrap()))
        );
    }

    #[test]
    fn corke_toolbox_strings_load_as_printed() {
        // Printed by roboticstoolbox-python for a 2-link planar arm and the
        // start of the Panda: lower-case tx, '⊕', '°' and zero-based q0.
        let c = EtsChain::parse("corke", "Rz(q0) ⊕ tx(1) ⊕ Rz(q1) ⊕ tx(1)").unwrap();
        let m = c.to_model().unwrap();
        assert_eq!(m.variable_names(), ["q1", "q2"]);
        let p = m
            .frame_pose(&[std::f64::consts::FRAC_PI_2, 0.0], "tool")
            .unwrap();
        assert!(p.translation[0].abs() < 1e-15 && (p.translation[1] - 2.0).abs() < 1e-15);
        let panda = EtsChain::parse(
            "p",
            "tz(0.333) ⊕ Rz(q0) ⊕ Rx(-90°) ⊕ Rz(q1) ⊕ Rx(90°) ⊕ tz(0.316)",
        )
        .unwrap()
        .to_model()
        .unwrap();
        // At q = 0: z up 0.333, Rx(-90°) then Rx(90°) cancel, then 0.316 more along z.
        let t = panda.frame_pose(&[0.0, 0.0], "tool").unwrap();
        assert!(
            (t.translation[2] - 0.649).abs() < 1e-15,
            "{:?}",
            t.translation
        );
        // q1 = 90°: after Rx(-90°), Rz(q1) turns about the old -y... the 0.316 leaves the z axis.
        let t = panda
            .frame_pose(&[0.0, std::f64::consts::FRAC_PI_2], "tool")
            .unwrap();
        assert!(
            (t.translation[2] - 0.333).abs() < 1e-12,
            "{:?}",
            t.translation
        );
        assert!(parse("Tx(90°)").unwrap_err().1.contains("translation"));
        assert!(parse("Rx(°)")
            .unwrap_err()
            .1
            .contains("must follow a number"));
    }

    #[test]
    fn errors_point_at_the_offending_character() {
        let cases: [(&str, usize, &str); 11] = [
            ("Rz(q1) Qx(2)", 7, "unknown token 'Qx'"),
            ("Rz(q1) Rzz(2)", 7, "unknown token 'Rzz'"),
            ("Rz(q1) Tx 0.5", 10, "expected '('"),
            ("Rz(q1) Tx(0.5", 9, "never closed"),
            ("Rz(q1) Tx(0.5 $)", 14, "unexpected '$'"),
            ("Rz(q1) Rz(q1)", 10, "appears twice"),
            ("Rz(q1) Rz(q3)", 10, "no q2"),
            (
                "Rz(q0) Rz(q2)",
                10,
                "no q1: the 2 joint variables must be q0 … q1",
            ),
            ("Rz(q1) Tx(q1 + 1)", 10, "must stand alone"),
            ("", 0, "empty"),
            ("Rz(q1) *", 8, "after '*'"),
        ];
        for (text, at, msg) in cases {
            let (pos, m) = parse(text).unwrap_err();
            assert_eq!(pos, at, "{text}: {m}");
            assert!(m.contains(msg), "{text}: {m}");
        }
        let e = EtsChain::parse("x", "Rz(q1)\tTx(l1) Qz(1)").unwrap_err();
        assert_eq!(
            e.to_string(),
            "1:15: in ETS string: unknown token 'Qz': expected Rx, Ry, Rz, Tx, Ty or Tz"
        );
    }

    #[test]
    fn folds_constants_into_origins_and_tool() {
        // Tz(0.3) Rz(q2) Tx(l1) Ry(pi/2) Tx(-q1) Tz(0.1) Rx(0.2)
        let mut c = EtsChain::parse(
            "t",
            "Tz(0.3) Rz(q2) Tx(l1) Ry(pi/2) Tx(-q1) Tz(0.1) Rx(0.2)",
        )
        .unwrap();
        c.params.insert("l1".into(), 0.7);
        c.limits = Some(vec![
            Limits {
                lower: -1.0,
                upper: 1.0,
            },
            Limits {
                lower: -2.0,
                upper: 2.0,
            },
        ]);
        let m = c.to_model().unwrap();
        assert_eq!(m.variable_names(), ["q1", "q2"]);
        assert_eq!(m.variables()[0].limits.unwrap().upper, 1.0);
        assert!(!m.variables()[0].angular, "q1 is the prismatic joint");
        let (q1, q2) = (0.4, -0.9);
        let l1 = Pose::trans(0.0, 0.0, 0.3) * Pose::rot_z(q2);
        let l2 = l1
            * Pose::trans(0.7, 0.0, 0.0)
            * Pose::rot_y(std::f64::consts::FRAC_PI_2)
            * Pose::trans(-q1, 0.0, 0.0);
        let tool = l2 * Pose::trans(0.0, 0.0, 0.1) * Pose::rot_x(0.2);
        let q = [q1, q2];
        for (name, want) in [
            ("link0", Pose::IDENTITY),
            ("link1", l1),
            ("link2", l2),
            ("tool", tool),
        ] {
            let got = m.frame_pose(&q, name).unwrap();
            assert!(got.max_abs_diff(&want) < 1e-15, "{name}");
        }
        assert_eq!(m.joints()[1].origin.to_string(), "Tx(l1) Ry(pi/2.0)");
    }

    #[test]
    fn unvalued_parameters_stay_symbolic() {
        let m = EtsChain::parse("s", "Rz(q1) Tx(a1)")
            .unwrap()
            .to_model()
            .unwrap();
        assert_eq!(m.unbound_params(), ["a1"]);
        assert!(matches!(
            m.frame_pose(&[0.0], "tool"),
            Err(Error::Unbound { .. })
        ));
    }
}
