//! The description layer: robot descriptions as the textbooks write them —
//! DH and modified DH tables, product-of-exponentials chains, elementary
//! transform sequences — as plain data, between the front ends (which parse
//! into them and build a [`crate::Model`] from them) and the back ends that
//! write them (`export`, `derive`). Neither side imports the other.

use crate::elementary::{Axis, ConstTransform, Elementary};
use crate::expr::{Expr, Params};
use crate::model::{JointType, Limits};
use crate::pose::Vec3;

/// Which DH convention a table uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Convention {
    /// Siciliano / Spong: `Rz(θ) Tz(d) Tx(a) Rx(α)`.
    Standard,
    /// Craig: `Rx(α_{i-1}) Tx(a_{i-1}) Rz(θ) Tz(d)`.
    Modified,
}

/// One row of a DH table.
#[derive(Clone, Debug, PartialEq)]
pub struct DhRow {
    /// Joint name (default `q<i>`).
    pub name: Option<String>,
    /// Revolute or prismatic (other types are rejected).
    pub joint_type: JointType,
    /// θ (constant for prismatic joints, an offset for revolute ones).
    pub theta: Expr,
    /// d (constant for revolute joints, an offset for prismatic ones).
    pub d: Expr,
    /// a (for the modified convention, Craig's `a_{i-1}`).
    pub a: Expr,
    /// α (for the modified convention, Craig's `α_{i-1}`).
    pub alpha: Expr,
    /// Added to the (possibly flipped) joint variable.
    pub offset: f64,
    /// Limits on the joint variable.
    pub limits: Option<Limits>,
    /// Negate the joint variable.
    pub flip: bool,
}

/// A DH table with its base and tool transforms.
#[derive(Clone, Debug, PartialEq)]
pub struct DhTable {
    /// Model name.
    pub name: String,
    /// Convention of the rows.
    pub convention: Convention,
    /// One row per joint.
    pub rows: Vec<DhRow>,
    /// `T_b0`.
    pub base: ConstTransform,
    /// `T_ne`.
    pub tool: ConstTransform,
    /// Values of named parameters used in the rows.
    pub params: Params,
}

/// A POE chain in `fwdkin(theta, type, H, P, n)` form.
#[derive(Clone, Debug, PartialEq)]
pub struct PoeChain {
    /// Model name.
    pub name: String,
    /// Unit joint axes `h_1 … h_n`.
    pub axes: Vec<Vec3>,
    /// `p_{0,1} … p_{n-1,n}`, and optionally `p_{n,e}` (n + 1 entries).
    pub offsets: Vec<[Expr; 3]>,
    /// Revolute, continuous or prismatic, per joint.
    pub types: Vec<JointType>,
    /// Joint names (default `q<i>`).
    pub names: Option<Vec<String>>,
    /// Limits per joint.
    pub limits: Option<Vec<Limits>>,
    /// Parameter values for the offsets.
    pub params: Params,
    /// `T_b0`.
    pub base: ConstTransform,
    /// Extra tool transform, after `p_{n,e}`.
    pub tool: ConstTransform,
}

/// One term of an ETS string.
#[derive(Clone, Debug, PartialEq)]
pub enum EtsTerm {
    /// A constant elementary transform.
    Const(Elementary),
    /// A joint: `Rx(qN)` … `Tz(-qN)`.
    Joint {
        /// Rotation (revolute) or translation (prismatic).
        rotation: bool,
        /// The coordinate axis.
        axis: Axis,
        /// `N` of `qN` (1-based).
        index: usize,
        /// Written `-qN`: the joint variable is negated (the joint's flip).
        negated: bool,
        /// Byte offset of the term in the string.
        offset: usize,
    },
}

/// An ETS chain with what a model file adds to it.
#[derive(Clone, Debug, PartialEq)]
pub struct EtsChain {
    /// Model name.
    pub name: String,
    /// The parsed terms.
    pub terms: Vec<EtsTerm>,
    /// Parameter values (names absent here stay symbolic).
    pub params: Params,
    /// Limits in variable order (`q1 … qn`), if given.
    pub limits: Option<Vec<Limits>>,
    /// `T_b0`.
    pub base: ConstTransform,
    /// An extra tool transform, composed after the string's trailing constants.
    pub tool: ConstTransform,
}
