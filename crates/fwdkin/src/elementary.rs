//! Elementary transforms and the constant transforms built from them.
//!
//! Every constant transform in a model (a joint's origin, a frame's
//! placement, the base) keeps the sequence of elementary transforms it came
//! from, with their parameters, beside its numeric value: the numeric back
//! ends use the value, the symbolic back end and the exporters the sequence.

use crate::expr::{Expr, Params};
use crate::pose::Pose;
use std::fmt;

/// A coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Axis {
    /// x.
    X,
    /// y.
    Y,
    /// z.
    Z,
}

impl Axis {
    /// The unit vector along this axis.
    pub fn unit(self) -> [f64; 3] {
        match self {
            Axis::X => [1.0, 0.0, 0.0],
            Axis::Y => [0.0, 1.0, 0.0],
            Axis::Z => [0.0, 0.0, 1.0],
        }
    }

    /// `x`, `y` or `z`.
    pub fn name(self) -> char {
        match self {
            Axis::X => 'x',
            Axis::Y => 'y',
            Axis::Z => 'z',
        }
    }
}

/// One elementary transform: a rotation about or translation along a
/// coordinate axis by a constant expression, or a numeric pose.
#[derive(Clone, Debug, PartialEq)]
pub enum Elementary {
    /// Rotation about a coordinate axis (rad).
    Rot(Axis, Expr),
    /// Translation along a coordinate axis.
    Trans(Axis, Expr),
    /// A numeric pose that came as a whole (a 4×4 matrix, a rotation about an
    /// arbitrary axis, a screw's home pose).
    Pose(Pose),
}

impl Elementary {
    /// `Rx(e)`.
    pub fn rx(e: impl Into<Expr>) -> Self {
        Elementary::Rot(Axis::X, e.into())
    }
    /// `Ry(e)`.
    pub fn ry(e: impl Into<Expr>) -> Self {
        Elementary::Rot(Axis::Y, e.into())
    }
    /// `Rz(e)`.
    pub fn rz(e: impl Into<Expr>) -> Self {
        Elementary::Rot(Axis::Z, e.into())
    }
    /// `Tx(e)`.
    pub fn tx(e: impl Into<Expr>) -> Self {
        Elementary::Trans(Axis::X, e.into())
    }
    /// `Ty(e)`.
    pub fn ty(e: impl Into<Expr>) -> Self {
        Elementary::Trans(Axis::Y, e.into())
    }
    /// `Tz(e)`.
    pub fn tz(e: impl Into<Expr>) -> Self {
        Elementary::Trans(Axis::Z, e.into())
    }

    /// The numeric value. Right angles are exact (see [`crate::pose::exact_sin_cos`]).
    pub fn eval(&self, params: &Params) -> Result<Pose, crate::expr::UnboundParam> {
        Ok(match self {
            Elementary::Rot(axis, e) => {
                let a = e.eval(params)?;
                match axis {
                    Axis::X => Pose::rot_x(a),
                    Axis::Y => Pose::rot_y(a),
                    Axis::Z => Pose::rot_z(a),
                }
            }
            Elementary::Trans(axis, e) => {
                let v = e.eval(params)?;
                let u = axis.unit();
                Pose::trans(u[0] * v, u[1] * v, u[2] * v)
            }
            Elementary::Pose(p) => *p,
        })
    }

    /// Whether this transform is the identity whatever its parameters are
    /// (a literal zero angle or length).
    pub fn is_identity(&self) -> bool {
        match self {
            Elementary::Rot(_, e) | Elementary::Trans(_, e) => e.as_number() == Some(0.0),
            Elementary::Pose(p) => *p == Pose::IDENTITY,
        }
    }
}

impl fmt::Display for Elementary {
    /// `Rz(pi/2)`, `Tx(l1)`; a numeric pose prints as `SE3(...)` with its 12 entries.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Elementary::Rot(a, e) => write!(f, "R{}({e})", a.name()),
            Elementary::Trans(a, e) => write!(f, "T{}({e})", a.name()),
            Elementary::Pose(p) => {
                let m = p.to_matrix();
                write!(f, "SE3(")?;
                for (i, v) in m.iter().take(3).flatten().enumerate() {
                    if i > 0 {
                        write!(f, ", ")?;
                    }
                    write!(f, "{v:?}")?;
                }
                write!(f, ")")
            }
        }
    }
}

/// Elementary transforms a composed placement keeps before
/// [`ConstTransform::then_folded`] folds it into one pose.
pub(crate) const MAX_SEQUENCE: usize = 64;

/// A constant transform: the elementary sequence it came from and its value.
#[derive(Clone, Debug, PartialEq)]
pub struct ConstTransform {
    /// The elementary transforms, composed left to right.
    pub sequence: Vec<Elementary>,
    /// Their product, with the model's parameter values (unbound parameters
    /// count as 0 here; a model with unbound parameters refuses numeric work).
    pub value: Pose,
}

impl Default for ConstTransform {
    fn default() -> Self {
        ConstTransform::identity()
    }
}

impl ConstTransform {
    /// The identity, with an empty sequence.
    pub fn identity() -> Self {
        ConstTransform {
            sequence: Vec::new(),
            value: Pose::IDENTITY,
        }
    }

    /// A numeric pose as a one-element sequence (or an empty one for the identity).
    pub fn from_pose(p: Pose) -> Self {
        let sequence = if p == Pose::IDENTITY {
            Vec::new()
        } else {
            vec![Elementary::Pose(p)]
        };
        ConstTransform { sequence, value: p }
    }

    /// The product of a sequence, valued with `params`. Unbound parameters are
    /// taken as 0 and their names returned beside the transform.
    pub fn from_sequence(sequence: Vec<Elementary>, params: &Params) -> (Self, Vec<String>) {
        let mut unbound = Vec::new();
        let mut value = Pose::IDENTITY;
        for e in &sequence {
            let p = match e.eval(params) {
                Ok(p) => p,
                Err(_) => {
                    let mut with_zero = params.clone();
                    for name in elementary_params(e) {
                        if !params.contains_key(name) {
                            if !unbound.iter().any(|u| u == name) {
                                unbound.push(name.to_string());
                            }
                            with_zero.insert(name.to_string(), 0.0);
                        }
                    }
                    e.eval(&with_zero).unwrap_or(Pose::IDENTITY)
                }
            };
            value = value * p;
        }
        let sequence = sequence.into_iter().filter(|e| !e.is_identity()).collect();
        (ConstTransform { sequence, value }, unbound)
    }

    /// `self · other`, sequences concatenated.
    pub fn then(&self, other: &ConstTransform) -> ConstTransform {
        let mut sequence = self.sequence.clone();
        sequence.extend(other.sequence.iter().cloned());
        ConstTransform {
            sequence,
            value: self.value * other.value,
        }
    }

    /// `self · other` as [`ConstTransform::then`], folded into its pose when
    /// the joined sequence would be longer than [`MAX_SEQUENCE`] and no
    /// element names a parameter (exact: every value is a number). A frame
    /// on a frame gets its parent's sequence in front of its own, so a chain
    /// of n frames would otherwise hold n² elementary transforms.
    pub(crate) fn then_folded(&self, other: &ConstTransform) -> ConstTransform {
        let joined = self.then(other);
        let numbers_only = || {
            joined
                .sequence
                .iter()
                .all(|e| elementary_params(e).is_empty())
        };
        if joined.sequence.len() > MAX_SEQUENCE && numbers_only() {
            ConstTransform::from_pose(joined.value)
        } else {
            joined
        }
    }

    /// Whether this is the identity (empty sequence or identity value with no parameters).
    pub fn is_identity(&self) -> bool {
        self.sequence.is_empty()
    }
}

fn elementary_params(e: &Elementary) -> Vec<&str> {
    match e {
        Elementary::Rot(_, x) | Elementary::Trans(_, x) => x.param_names(),
        Elementary::Pose(_) => Vec::new(),
    }
}

impl fmt::Display for ConstTransform {
    /// The sequence in ETS notation, `Tz(0.3) Rx(pi/2)`; the identity prints as `I`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.sequence.is_empty() {
            return write!(f, "I");
        }
        for (i, e) in self.sequence.iter().enumerate() {
            if i > 0 {
                write!(f, " ")?;
            }
            write!(f, "{e}")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sequence_value_and_unbound_parameters() {
        let mut params = Params::new();
        params.insert("l1".into(), 2.0);
        let (t, unbound) = ConstTransform::from_sequence(
            vec![
                Elementary::tx(Expr::param("l1")),
                Elementary::rz(Expr::Div(Box::new(Expr::Pi), Box::new(Expr::Num(2.0)))),
                Elementary::tx(Expr::param("l2")),
                Elementary::ty(0.0),
            ],
            &params,
        );
        assert_eq!(unbound, vec!["l2".to_string()]);
        assert_eq!(t.sequence.len(), 3, "the literal Ty(0) is dropped");
        assert_eq!(t.value.translation, [2.0, 0.0, 0.0]);
        assert_eq!(t.to_string(), "Tx(l1) Rz(pi/2.0) Tx(l2)");
    }
}
