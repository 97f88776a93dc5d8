//! Symbolic forward kinematics: the pose of a frame in closed form, simplified
//! as a textbook writes it, printed as text or LaTeX, and turned into code.
//!
//! Joint variables are symbols (`θ1`, `θ2`, … in text and LaTeX, `q[0]`,
//! `q[1]`, … in code); so are the model's named parameters (`l1`), unless
//! [`Options::substitute_params`] replaces those that have a value by it.
//! The result is kept in a dedicated representation ([`SymExpr`]: sums of
//! numeric coefficient × monomial in lengths and prismatic variables × sines
//! and cosines of angle sums), where the angle-sum identities fold products
//! into `c12 = cos(θ1 + θ2)`, `s123`, … as the chain is multiplied out.
//!
//! ```
//! use fwdkin::symbolic::{forward_kinematics, Options};
//! let model = fwdkin::builtin::load("planar2r").unwrap();
//! let fk = forward_kinematics(&model, "tool", &Options::default()).unwrap();
//! assert_eq!(fk.entry_text(0, 3), "c1 + c12");
//! assert_eq!(fk.entry_text(1, 3), "s1 + s12");
//! let t = fk.eval(&[0.3, -0.5], &Default::default()).unwrap();
//! let numeric = model.frame_pose(&[0.3, -0.5], "tool").unwrap();
//! assert!((t[0][3] - numeric.translation[0]).abs() < 1e-15);
//! ```
//!
//! Supported joints: revolute and continuous (about any unit axis; a general
//! axis gives numeric Rodrigues coefficients), prismatic, helical, fixed,
//! floating and planar (their variables are symbols too), with flip, offset
//! and mimic joints. Constant transforms come from each joint's
//! `origin.sequence`; an angle must be linear in its parameters, and a
//! divisor must be a number.

mod chain;
mod codegen;
mod parse;
mod poly;
mod print;
#[cfg(feature = "serde")]
mod serialize;
mod simplify;

pub use codegen::Language;
pub use poly::{Angle, Factor, Monomial, SymExpr, SymbolId, Trig};

use crate::error::{Error, Result};
use crate::expr::Params;
use crate::model::Model;
use crate::pose::Pose;
use std::collections::HashMap;

/// What a symbol stands for.
#[derive(Clone, Debug, PartialEq)]
pub enum SymbolKind {
    /// The joint variable `q[variable]`.
    Joint {
        /// Index in `q`.
        variable: usize,
        /// Whether it is an angle.
        angular: bool,
    },
    /// A named parameter of the model.
    Param,
}

/// One symbol of a symbolic result.
#[derive(Clone, Debug, PartialEq)]
pub struct Symbol {
    /// The joint variable's or parameter's name in the model.
    pub name: String,
    /// What it stands for.
    pub kind: SymbolKind,
    /// A parameter's value in the model, if it has one.
    pub value: Option<f64>,
}

/// The symbols of a result, in order of first appearance along the chain.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Symbols {
    list: Vec<Symbol>,
    joints: HashMap<usize, SymbolId>,
    params: HashMap<String, SymbolId>,
}

impl Symbols {
    /// All symbols; the index is the [`SymbolId`].
    pub fn list(&self) -> &[Symbol] {
        &self.list
    }

    /// The symbol of `q[variable]`, if the result uses it.
    pub fn joint(&self, variable: usize) -> Option<SymbolId> {
        self.joints.get(&variable).copied()
    }

    /// The symbol of parameter `name`, if the result uses it.
    pub fn param(&self, name: &str) -> Option<SymbolId> {
        self.params.get(name).copied()
    }

    /// The symbols that are parameters, in order of appearance.
    pub fn params(&self) -> impl Iterator<Item = (SymbolId, &Symbol)> {
        self.list
            .iter()
            .enumerate()
            .filter(|(_, s)| s.kind == SymbolKind::Param)
    }

    pub(crate) fn push(&mut self, s: Symbol) -> SymbolId {
        let id = self.list.len();
        match s.kind {
            SymbolKind::Joint { variable, .. } => {
                self.joints.insert(variable, id);
            }
            SymbolKind::Param => {
                self.params.insert(s.name.clone(), id);
            }
        }
        self.list.push(s);
        id
    }
}

/// Options of symbolic FK.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// Replace every named parameter that has a value in the model by that
    /// value (by default they stay symbols, printed by name). Parameters
    /// without a value stay symbols either way.
    pub substitute_params: bool,
    /// A constant angle (a rotation's argument, a joint offset) within this
    /// of a multiple of π/2 is taken as exactly that multiple. The default,
    /// 1e-12, only removes rounding; a looser value (1e-6) turns a URDF's
    /// `1.570796325` into π/2 and gives the textbook form, at the price of
    /// results that differ from the model by up to about this much.
    pub right_angle_tolerance: f64,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            substitute_params: false,
            right_angle_tolerance: 1e-12,
        }
    }
}

/// The symbolic pose `world_T_frame` of one frame of a model.
#[derive(Clone, Debug, PartialEq)]
pub struct SymbolicFk {
    /// The model's name.
    pub model: String,
    /// The frame's name.
    pub frame: String,
    /// The model's joint variable names, in `q` order.
    pub variables: Vec<String>,
    /// The symbols the entries use.
    pub symbols: Symbols,
    /// The 4×4 matrix, row-major (the last row of a pose is `[0, 0, 0, 1]`).
    pub matrix: [[SymExpr; 4]; 4],
    /// Per joint variable (in `q` order), the frame's angular velocity in
    /// world axes per unit rate of that variable: the angular rows of the
    /// geometric Jacobian (see [`SymbolicFk::jacobian`]).
    pub omega: Vec<[SymExpr; 3]>,
}

/// Whether every coefficient of `e`, and of every angle in it, is finite.
fn finite_expr(e: &SymExpr) -> bool {
    e.terms().all(|(m, k)| {
        k.is_finite()
            && m.factors().iter().all(|(f, _)| match f {
                poly::Factor::Symbol(_) => true,
                poly::Factor::Trig(a, _) => {
                    a.offset().is_finite() && a.terms().all(|(_, k)| k.is_finite())
                }
            })
    })
}

/// The symbolic pose of frame `frame` of `model`.
///
/// Errors for an unknown frame, and for constant transforms that have no
/// polynomial form (an angle that is not linear in its parameters, a division
/// by a parameter).
pub fn forward_kinematics(model: &Model, frame: &str, options: &Options) -> Result<SymbolicFk> {
    forward_kinematics_bounded(model, frame, options, MAX_TERMS)
}

/// The size the twelve entries of an expanded closed form may reach before
/// [`forward_kinematics`] stops. The size counts every term with its factors
/// and the joints in each factor's angle (so `l1·c123` is 1 + 1 + 3 + 1): the
/// work of the next joint follows it. The expansion of a general chain grows
/// about fivefold every two joints, a long planar one quadratically; this
/// bound (about a 10-joint general chain, 100 planar joints, a second or two
/// of work) keeps the wait short. [`nested_forward_kinematics`] has no such growth.
pub const MAX_TERMS: usize = 60_000;

/// The size of the rotation and position entries so far (see [`MAX_TERMS`]).
fn chain_terms(chain: &chain::Chain) -> usize {
    chain
        .r
        .iter()
        .flatten()
        .chain(chain.p.iter())
        .map(expr_size)
        .sum()
}

/// A term counts 1, each factor 1, each joint in a factor's angle 1.
fn expr_size(e: &SymExpr) -> usize {
    e.terms()
        .map(|(m, _)| {
            1 + m
                .factors()
                .iter()
                .map(|(f, _)| match f {
                    poly::Factor::Symbol(_) => 1,
                    poly::Factor::Trig(a, _) => 1 + a.terms().count(),
                })
                .sum::<usize>()
        })
        .sum()
}

/// [`forward_kinematics`] with its own bound on the terms of the expanded
/// form: past `max_terms` it stops, after the joint that crossed it (each
/// joint at most multiplies the size by a small constant), with an
/// [`Error::Unsupported`] that says where expansion stopped and points to
/// [`nested_forward_kinematics`].
pub fn forward_kinematics_bounded(
    model: &Model,
    frame: &str,
    options: &Options,
    max_terms: usize,
) -> Result<SymbolicFk> {
    let f = model.frame(frame)?;
    let joints_on_path = model.chain_slots(f.link).len();
    let mut chain = chain::Chain::new(model.params(), options);
    // After each step every coefficient must be finite: an overflow is an
    // error naming the joint, never an `inf θ1` in the result.
    let check = |chain: &chain::Chain, what: &dyn Fn() -> String| -> Result<()> {
        let finite = chain
            .r
            .iter()
            .flatten()
            .chain(chain.p.iter())
            .all(finite_expr)
            && chain.omega.values().all(|w| w.iter().all(finite_expr));
        if finite {
            Ok(())
        } else {
            Err(Error::not_finite(
                crate::error::Quantity::SymbolicPose,
                frame,
                format!("a coefficient overflowed after {}", what()),
            ))
        }
    };
    chain.apply_const(model.base())?;
    check(&chain, &|| "the base transform".into())?;
    for (k, j) in model.chain_slots(f.link).into_iter().enumerate() {
        let joint = &model.joints()[j];
        let terms = chain_terms(&chain);
        if terms > max_terms {
            return Err(Error::ClosedFormTooLarge {
                frame: frame.to_string(),
                terms,
                after: k,
                joints: joints_on_path,
                max_terms,
            });
        }
        chain.apply_const(&joint.origin)?;
        check(&chain, &|| format!("the origin of joint '{}'", joint.name))?;
        chain.apply_motion(model, j)?;
        check(&chain, &|| {
            if joint.mimic.is_some() {
                format!("joint '{}' (its mimic multiplier)", joint.name)
            } else {
                format!("the motion of joint '{}'", joint.name)
            }
        })?;
    }
    chain.apply_const(&f.placement)?;
    check(&chain, &|| format!("the placement of frame '{frame}'"))?;
    let mut matrix: [[SymExpr; 4]; 4] = Default::default();
    for (i, row) in matrix.iter_mut().take(3).enumerate() {
        for (j, e) in row.iter_mut().take(3).enumerate() {
            *e = std::mem::take(&mut chain.r[i][j]);
        }
        row[3] = std::mem::take(&mut chain.p[i]);
    }
    matrix[3][3] = SymExpr::constant(1.0);
    let omega = (0..model.dof())
        .map(|v| {
            chain
                .symbols
                .joint(v)
                .and_then(|s| chain.omega.remove(&s))
                .unwrap_or_default()
        })
        .collect();
    Ok(SymbolicFk {
        model: model.name().to_string(),
        frame: frame.to_string(),
        variables: model.variable_names(),
        symbols: chain.symbols,
        matrix,
        omega,
    })
}

impl SymbolicFk {
    /// Number of joint variables of the model (the length of `q`).
    pub fn dof(&self) -> usize {
        self.variables.len()
    }

    /// The value of every symbol: joint variables from `q`, parameters from
    /// `params`, else from the model. Errors for a wrong `q` length or a
    /// parameter without a value.
    pub fn symbol_values(&self, q: &[f64], params: &Params) -> Result<Vec<f64>> {
        if q.len() != self.dof() {
            return Err(Error::JointCount {
                expected: self.dof(),
                got: q.len(),
                names: self.variables.clone(),
            });
        }
        let mut unbound = Vec::new();
        let values = self
            .symbols
            .list
            .iter()
            .map(|s| match s.kind {
                SymbolKind::Joint { variable, .. } => q[variable],
                SymbolKind::Param => match params.get(&s.name).copied().or(s.value) {
                    Some(v) => v,
                    None => {
                        unbound.push(s.name.clone());
                        f64::NAN
                    }
                },
            })
            .collect();
        if unbound.is_empty() {
            Ok(values)
        } else {
            Err(Error::Unbound { params: unbound })
        }
    }

    /// The 4×4 matrix at `q` (parameters from `params`, else the model's).
    pub fn eval(&self, q: &[f64], params: &Params) -> Result<[[f64; 4]; 4]> {
        let v = self.symbol_values(q, params)?;
        let m = self
            .matrix
            .each_ref()
            .map(|row| row.each_ref().map(|e| e.eval(&v)));
        if let Some((i, j)) = (0..16)
            .map(|k| (k / 4, k % 4))
            .find(|&(i, j)| !m[i][j].is_finite())
        {
            return Err(Error::not_finite(
                crate::error::Quantity::SymbolicPose,
                self.frame.clone(),
                format!("entry ({}, {}) at these values", i + 1, j + 1),
            ));
        }
        Ok(m)
    }

    /// The pose at `q`, as [`SymbolicFk::eval`].
    pub fn eval_pose(&self, q: &[f64], params: &Params) -> Result<Pose> {
        let m = self.eval(q, params)?;
        Ok(Pose::new(
            [
                [m[0][0], m[0][1], m[0][2]],
                [m[1][0], m[1][1], m[1][2]],
                [m[2][0], m[2][1], m[2][2]],
            ],
            [m[0][3], m[1][3], m[2][3]],
        ))
    }

    /// `∂T/∂q[variable]`, entry by entry (its last row is 0). The result's
    /// [`SymbolicFk::omega`] is zero (it is no pose).
    pub fn diff(&self, variable: usize) -> SymbolicFk {
        let mut out = self.clone();
        out.omega = vec![Default::default(); self.dof()];
        match self.symbols.joint(variable) {
            Some(s) => {
                for row in out.matrix.iter_mut() {
                    for e in row.iter_mut() {
                        *e = e.diff(s);
                    }
                }
            }
            None => out.matrix = Default::default(),
        }
        out
    }

    /// The geometric Jacobian in closed form, in world axes: one column
    /// `[vx, vy, vz, ωx, ωy, ωz]` per joint variable, where `v = ∂p/∂q`
    /// and `ω` is [`SymbolicFk::omega`] (as [`crate::Model::jacobian`] with
    /// [`crate::jacobian::Reference::WorldAligned`]).
    pub fn jacobian(&self) -> Vec<[SymExpr; 6]> {
        (0..self.dof())
            .map(|v| {
                let d = self
                    .symbols
                    .joint(v)
                    .map(|s| [0, 1, 2].map(|i| self.matrix[i][3].diff(s)));
                let [vx, vy, vz] = d.unwrap_or_default();
                let [wx, wy, wz] = self.omega[v].clone();
                [vx, vy, vz, wx, wy, wz]
            })
            .collect()
    }

    /// The geometric Jacobian at `q`, column by column (see [`SymbolicFk::jacobian`]).
    pub fn eval_jacobian(&self, q: &[f64], params: &Params) -> Result<Vec<[f64; 6]>> {
        let v = self.symbol_values(q, params)?;
        let cols: Vec<[f64; 6]> = self
            .jacobian()
            .iter()
            .map(|col| col.each_ref().map(|e| e.eval(&v)))
            .collect();
        if let Some(c) = cols.iter().position(|c| c.iter().any(|x| !x.is_finite())) {
            return Err(Error::not_finite(
                crate::error::Quantity::SymbolicJacobian,
                self.frame.clone(),
                format!("its column of variable '{}'", self.variables[c]),
            ));
        }
        Ok(cols)
    }

    /// Entry `(row, col)` as text (`"−l1s1 − l2s12"`).
    pub fn entry_text(&self, row: usize, col: usize) -> String {
        print::expr(&self.matrix[row][col], &self.symbols, print::Style::Text)
    }

    /// Entry `(row, col)` as LaTeX.
    pub fn entry_latex(&self, row: usize, col: usize) -> String {
        print::expr(&self.matrix[row][col], &self.symbols, print::Style::Latex)
    }

    /// Any expression over this result's symbols as text.
    pub fn expr_text(&self, e: &SymExpr) -> String {
        print::expr(e, &self.symbols, print::Style::Text)
    }

    /// The whole result as text: the matrix entry by entry (preceded by
    /// `x = [p; φ]` for a planar chain) and a legend for the abbreviations.
    pub fn to_text(&self) -> String {
        print::text(self)
    }

    /// A LaTeX document with the matrix as a `bmatrix`, which compiles as is.
    pub fn to_latex(&self) -> String {
        print::latex(self)
    }

    /// Source code of one dependency-free function (Rust or C) or a Python
    /// module computing the 4×4 matrix; each sine and cosine is computed once
    /// and common subexpressions are shared. `name` is the function's name:
    /// an error if it is no identifier or a keyword of `language`
    /// ([`Language::check_function_name`]).
    pub fn to_code(&self, language: Language, name: &str) -> crate::error::Result<String> {
        codegen::generate(self, language, name)
    }

    /// The planar form, if the frame moves in a plane of the world: the
    /// rotation is a rotation by an angle φ about a fixed world axis and the
    /// position along that axis is constant.
    pub fn planar(&self) -> Option<Planar> {
        print::planar(self)
    }

    /// Parses an expression in the textbook notation this result prints
    /// (`"−l1s1 − l2s12"`, `"c1(c2c4s5 + s2c5) − s1s4s5"`, `"d0 + d1 − θ3"`):
    /// `cN…`/`sN…` are the cosine and sine of the sum of the numbered joint
    /// angles, `θN` or `qN` joint variable N, other names the parameters;
    /// juxtaposition, `*` and `·` multiply; `^n` and `²` raise. For writing
    /// textbook results down in tests.
    pub fn parse(&self, text: &str) -> Result<SymExpr> {
        parse::parse(text, &self.symbols)
    }
}

/// The nested form of symbolic FK: `world_T_frame` as the product of one
/// small matrix per joint, `T0 = base`, `Tk = Tk−1 · Ak`, `world_T_frame =
/// Tn · placement`, each `Tk` an intermediate symbol shared by the next.
/// Its size is linear in the joints, where the expanded closed form grows
/// exponentially.
#[derive(Clone, Debug, PartialEq)]
pub struct NestedFk {
    /// The model's name.
    pub model: String,
    /// The frame's name.
    pub frame: String,
    /// The model's joint variable names, in `q` order.
    pub variables: Vec<String>,
    /// The base transform, then per joint on the path (`joints[k]`) its origin
    /// times its motion, then the frame's placement; over one symbol table.
    pub factors: Vec<SymbolicFk>,
    /// The joint of each factor after the base (`None` for base and placement).
    pub joints: Vec<Option<String>>,
}

/// Joints on the path the nested form takes at most: each factor carries
/// its own copy of the symbol table, so its size is quadratic past this.
pub const MAX_NESTED_JOINTS: usize = 1_000;

/// The nested form of the pose of `frame` (see [`NestedFk`]): the chain as a
/// product of per-joint matrices, in time and size linear in the joints.
///
/// ```
/// use fwdkin::symbolic::{nested_forward_kinematics, Options};
/// let model = fwdkin::builtin::load("planar2r").unwrap();
/// let n = nested_forward_kinematics(&model, "tool", &Options::default()).unwrap();
/// let numeric = model.frame_pose(&[0.3, -0.5], "tool").unwrap();
/// let t = n.eval(&[0.3, -0.5], &Default::default()).unwrap();
/// assert!((t[0][3] - numeric.translation[0]).abs() < 1e-15);
/// assert_eq!(n.factors.len(), 4); // base, two joints, placement
/// ```
pub fn nested_forward_kinematics(
    model: &Model,
    frame: &str,
    options: &Options,
) -> Result<NestedFk> {
    let f = model.frame(frame)?;
    let joints_on_path = model.chain_slots(f.link).len();
    if joints_on_path > MAX_NESTED_JOINTS {
        return Err(Error::unsupported(
            format!("the nested form of frame '{frame}'"),
            format!(
                "it supports up to {MAX_NESTED_JOINTS} joints on the path, it has {joints_on_path}"
            ),
        ));
    }
    let mut raw = SymbolicFk::chain_factors(model, frame, options)?.into_iter();
    let mut factors = Vec::new();
    let mut joints = Vec::new();
    if let Some(base) = raw.next() {
        factors.push(base);
        joints.push(None);
    }
    for j in model.chain_slots(f.link) {
        let (Some(origin), Some(motion)) = (raw.next(), raw.next()) else {
            break;
        };
        let name = model.joints()[j].name.clone();
        let mut a = origin.then(&motion);
        a.frame = format!("joint {name}");
        factors.push(a);
        joints.push(Some(name));
    }
    if let Some(placement) = raw.next() {
        factors.push(placement);
        joints.push(None);
    }
    Ok(NestedFk {
        model: model.name().to_string(),
        frame: frame.to_string(),
        variables: model.variable_names(),
        factors,
        joints,
    })
}

impl NestedFk {
    /// The 4×4 matrix at `q`: the factors evaluated and multiplied in order.
    pub fn eval(&self, q: &[f64], params: &Params) -> Result<[[f64; 4]; 4]> {
        let mut t = [[0.0; 4]; 4];
        for (i, row) in t.iter_mut().enumerate() {
            row[i] = 1.0;
        }
        for factor in &self.factors {
            let a = factor.eval(q, params)?;
            let mut next = [[0.0; 4]; 4];
            for i in 0..4 {
                for j in 0..4 {
                    next[i][j] = (0..4).map(|k| t[i][k] * a[k][j]).sum();
                }
            }
            t = next;
        }
        Ok(t)
    }

    /// The name of factor `k` as the text, LaTeX and JSON forms use it:
    /// `B` for the base, `Ak` for the k-th joint on the path, `F` for the
    /// frame's placement.
    ///
    /// ```
    /// # let model = fwdkin::builtin::load("planar2r").unwrap();
    /// # let n = fwdkin::symbolic::nested_forward_kinematics(&model, "tool", &Default::default()).unwrap();
    /// let names: Vec<String> = (0..n.factors.len()).map(|k| n.factor_name(k)).collect();
    /// assert_eq!(names, ["B", "A1", "A2", "F"]);
    /// ```
    pub fn factor_name(&self, k: usize) -> String {
        match self.joints.get(k) {
            Some(Some(_)) => format!("A{k}"),
            _ if k == 0 => "B".to_string(),
            _ => "F".to_string(),
        }
    }

    /// The nested form as text: the product, then each factor entry by entry.
    pub fn to_text(&self) -> String {
        print::nested_text(self)
    }

    /// A LaTeX document: the product `T_k = T_{k-1} A_k`, then each factor
    /// as a `bmatrix` (as [`SymbolicFk::to_latex`] writes one).
    pub fn to_latex(&self) -> String {
        print::nested_latex(self)
    }

    /// Source code of one dependency-free function (Rust or C) or a Python
    /// module computing the 4×4 matrix as [`SymbolicFk::to_code`] does, but
    /// from the factors: each per-joint matrix is computed (every sine and
    /// cosine once, subexpressions shared across joints as locals), then the
    /// chain is multiplied out as a sequence of 3×4 products over named
    /// intermediates. Linear in the joints.
    ///
    /// ```
    /// use fwdkin::symbolic::{nested_forward_kinematics, Language, Options};
    /// let model = fwdkin::builtin::load("planar2r").unwrap();
    /// let n = nested_forward_kinematics(&model, "tool", &Options::default()).unwrap();
    /// let rust = n.to_code(Language::Rust, "fk").unwrap();
    /// assert!(rust.contains("pub fn fk(q: &[f64; 2]) -> [[f64; 4]; 4]"));
    /// assert!(rust.contains("let T2_00 = c1 * c2 - s1 * s2;"), "{rust}"); // entry (1, 1) of T2
    /// ```
    pub fn to_code(&self, language: Language, name: &str) -> Result<String> {
        codegen::generate_nested(self, language, name)
    }
}

/// A planar result `x = [p; φ]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Planar {
    /// The world axis normal to the plane (0 = x, 1 = y, 2 = z).
    pub normal: usize,
    /// The two in-plane position coordinates, in cyclic order after `normal`.
    pub position: [SymExpr; 2],
    /// The orientation angle in the plane.
    pub angle: Angle,
}
