//! Generation from a [`Model`]: the chain from the root to a frame, multiplied
//! out symbolically one elementary transform at a time, folding as it goes.

use super::poly::{Angle, SymExpr};
use super::simplify::fold;
use super::{Options, Symbol, SymbolKind, Symbols};
use crate::elementary::{Axis, ConstTransform, Elementary};
use crate::error::{Error, Result};
use crate::expr::{Expr, Params};
use crate::model::{planar_basis, JointType, Model};
use crate::pose::{Pose, Vec3};
use std::collections::HashMap;

/// The running product `world_T_current`: rotation `r` and translation `p`.
pub(crate) struct Chain<'a> {
    pub symbols: Symbols,
    pub r: [[SymExpr; 3]; 3],
    pub p: [SymExpr; 3],
    /// The world angular velocity per unit rate of each joint symbol: the sum
    /// of (coefficient × world axis) over the rotations whose angle uses it.
    pub omega: HashMap<usize, [SymExpr; 3]>,
    params: &'a Params,
    options: &'a Options,
}

/// Entries of a numeric pose within this of 0 or ±1 are taken as exact.
const SNAP: f64 = 1e-14;

fn snap(v: f64) -> f64 {
    for t in [0.0, 1.0, -1.0] {
        if (v - t).abs() < SNAP {
            return t;
        }
    }
    v
}

/// `cols (i, j)` that a rotation about axis `k` mixes, in the cyclic order.
fn plane(axis: usize) -> (usize, usize) {
    ((axis + 1) % 3, (axis + 2) % 3)
}

fn axis_index(a: Axis) -> usize {
    match a {
        Axis::X => 0,
        Axis::Y => 1,
        Axis::Z => 2,
    }
}

impl<'a> Chain<'a> {
    pub fn new(params: &'a Params, options: &'a Options) -> Chain<'a> {
        let one = || SymExpr::constant(1.0);
        let zero = SymExpr::zero;
        Chain {
            symbols: Symbols::default(),
            r: [
                [one(), zero(), zero()],
                [zero(), one(), zero()],
                [zero(), zero(), one()],
            ],
            p: [zero(), zero(), zero()],
            omega: HashMap::new(),
            params,
            options,
        }
    }

    /// The symbol of joint variable `q[v]`.
    fn joint_symbol(&mut self, model: &Model, v: usize) -> usize {
        if let Some(id) = self.symbols.joint(v) {
            return id;
        }
        let var = &model.variables()[v];
        self.symbols.push(Symbol {
            name: var.name.clone(),
            kind: SymbolKind::Joint {
                variable: v,
                angular: var.angular,
            },
            value: None,
        })
    }

    /// The symbol of parameter `name`, or its value when it is substituted.
    fn param(&mut self, name: &str) -> SymExpr {
        let value = self.params.get(name).copied();
        if let (true, Some(v)) = (self.options.substitute_params, value) {
            return SymExpr::constant(v);
        }
        let id = match self.symbols.param(name) {
            Some(id) => id,
            None => self.symbols.push(Symbol {
                name: name.to_string(),
                kind: SymbolKind::Param,
                value,
            }),
        };
        SymExpr::symbol(id)
    }

    /// A constant expression as a polynomial in its parameters.
    fn poly(&mut self, e: &Expr) -> Result<SymExpr> {
        Ok(match e {
            Expr::Num(v) => SymExpr::constant(*v),
            Expr::Pi => SymExpr::constant(std::f64::consts::PI),
            Expr::Param(n) => self.param(n),
            Expr::Neg(a) => self.poly(a)?.scale(-1.0),
            Expr::Add(a, b) => &self.poly(a)? + &self.poly(b)?,
            Expr::Sub(a, b) => &self.poly(a)? - &self.poly(b)?,
            Expr::Mul(a, b) => &self.poly(a)? * &self.poly(b)?,
            Expr::Div(a, b) => {
                let d = self.poly(b)?;
                match d.as_constant() {
                    Some(v) if v != 0.0 => self.poly(a)?.scale(1.0 / v),
                    _ => {
                        return Err(Error::unsupported(
                            "symbolic FK",
                            format!("cannot divide by '{b}' in '{e}' (give its parameters values and substitute them, Options::substitute_params)"),
                        ))
                    }
                }
            }
        })
    }

    /// `a` with its constant part snapped to a multiple of π/2 when within
    /// [`Options::right_angle_tolerance`] of one.
    fn snap_angle(&self, a: Angle) -> Angle {
        use std::f64::consts::FRAC_PI_2;
        let k = (a.offset() / FRAC_PI_2).round();
        if (a.offset() - k * FRAC_PI_2).abs() < self.options.right_angle_tolerance.max(1e-12) {
            Angle::new(a.terms().collect::<Vec<_>>(), k * FRAC_PI_2)
        } else {
            a
        }
    }

    /// A constant expression used as an angle: it must be linear in its parameters.
    fn angle(&mut self, e: &Expr) -> Result<Angle> {
        let p = self.poly(e)?;
        let mut terms = Vec::new();
        let mut offset = 0.0;
        for (m, k) in p.terms() {
            match m.factors() {
                [] => offset += k,
                [(super::poly::Factor::Symbol(s), 1)] => terms.push((*s, k)),
                _ => {
                    return Err(Error::unsupported(
                        "symbolic FK",
                        format!("the angle '{e}' is not linear in its parameters"),
                    ))
                }
            }
        }
        Ok(self.snap_angle(Angle::new(terms, offset)))
    }

    /// Records that rotating about `world_axis` by `angle` turns the frame.
    fn note_rotation(&mut self, world_axis: [SymExpr; 3], angle: &Angle) {
        for (s, k) in angle.terms() {
            if !matches!(self.symbols.list()[s].kind, SymbolKind::Joint { .. }) {
                continue;
            }
            let w = self.omega.entry(s).or_default();
            for (wi, ai) in w.iter_mut().zip(&world_axis) {
                wi.add_scaled(k, ai);
                fold(wi);
            }
        }
    }

    /// `self ·= Rot(axis k, angle)`.
    fn rotate_coordinate(&mut self, k: usize, angle: &Angle) {
        let axis = [
            self.r[0][k].clone(),
            self.r[1][k].clone(),
            self.r[2][k].clone(),
        ];
        self.note_rotation(axis, angle);
        let c = SymExpr::cos(angle);
        let s = SymExpr::sin(angle);
        if s.is_zero() && c.as_constant() == Some(1.0) {
            return;
        }
        let (i, j) = plane(k);
        for row in 0..3 {
            let (a, b) = (&self.r[row][i], &self.r[row][j]);
            let mut ni = &(a * &c) + &(b * &s);
            let mut nj = &(b * &c) - &(a * &s);
            fold(&mut ni);
            fold(&mut nj);
            self.r[row][i] = ni;
            self.r[row][j] = nj;
        }
    }

    /// `self ·= Rot(axis, angle)` about a unit axis.
    fn rotate(&mut self, axis: Vec3, angle: &Angle) {
        for k in 0..3 {
            let mut e = [0.0; 3];
            e[k] = 1.0;
            if (0..3).all(|i| (axis[i] - e[i]).abs() < 1e-12) {
                return self.rotate_coordinate(k, angle);
            }
            if (0..3).all(|i| (axis[i] + e[i]).abs() < 1e-12) {
                return self.rotate_coordinate(k, &angle.neg());
            }
        }
        let world_axis: [SymExpr; 3] = std::array::from_fn(|i| {
            let mut e = SymExpr::zero();
            for (rik, ak) in self.r[i].iter().zip(axis) {
                e.add_scaled(snap(ak), rik);
            }
            fold(&mut e);
            e
        });
        self.note_rotation(world_axis, angle);
        // Rodrigues: R = (I + K²) + sin·K − cos·K², numeric coefficients.
        let kk = crate::pose::rodrigues(axis, 0.0, 1.0); // I
        let k1 = crate::pose::rodrigues(axis, 1.0, 1.0); // I + K
        let k2 = crate::pose::rodrigues(axis, 0.0, 0.0); // I + K²
        let (c, s) = (SymExpr::cos(angle), SymExpr::sin(angle));
        let mut m: [[SymExpr; 3]; 3] = Default::default();
        for i in 0..3 {
            for j in 0..3 {
                let kij = k1[i][j] - kk[i][j];
                let k2ij = k2[i][j] - kk[i][j];
                let mut e = SymExpr::constant(snap(k2[i][j]));
                e.add_scaled(snap(kij), &s);
                e.add_scaled(-snap(k2ij), &c);
                m[i][j] = e;
            }
        }
        self.rotate_by(&m);
    }

    /// `R ·= m`.
    fn rotate_by(&mut self, m: &[[SymExpr; 3]; 3]) {
        let mut out: [[SymExpr; 3]; 3] = Default::default();
        for (i, row) in out.iter_mut().enumerate() {
            for (j, e) in row.iter_mut().enumerate() {
                for (a, mk) in self.r[i].iter().zip(m) {
                    if !a.is_zero() && !mk[j].is_zero() {
                        e.add_scaled(1.0, &(a * &mk[j]));
                    }
                }
                fold(e);
            }
        }
        self.r = out;
    }

    /// `p += R · v`.
    fn translate(&mut self, v: &[SymExpr; 3]) {
        for i in 0..3 {
            let mut e = self.p[i].clone();
            for (k, vk) in v.iter().enumerate() {
                if !vk.is_zero() && !self.r[i][k].is_zero() {
                    e.add_scaled(1.0, &(&self.r[i][k] * vk));
                }
            }
            fold(&mut e);
            self.p[i] = e;
        }
    }

    fn translate_along(&mut self, dir: Vec3, d: &SymExpr) {
        let v = dir.map(|u| d.scale(snap(u)));
        self.translate(&v);
    }

    fn apply_pose(&mut self, pose: &Pose) {
        let t = pose.translation.map(|v| SymExpr::constant(snap(v)));
        self.translate(&t);
        let m = pose
            .rotation
            .map(|row| row.map(|v| SymExpr::constant(snap(v))));
        if pose.rotation != crate::pose::IDENTITY_ROTATION {
            self.rotate_by(&m);
        }
    }

    fn apply_elementary(&mut self, e: &Elementary) -> Result<()> {
        match e {
            Elementary::Rot(a, x) => {
                let angle = self.angle(x)?;
                self.rotate_coordinate(axis_index(*a), &angle);
            }
            Elementary::Trans(a, x) => {
                let d = self.poly(x)?;
                self.translate_along(a.unit(), &d);
            }
            Elementary::Pose(p) => self.apply_pose(p),
        }
        Ok(())
    }

    /// `self ·= t`, from its elementary sequence; the numeric value is used
    /// instead when the sequence does not reproduce it (a front end that kept
    /// no sequence).
    pub fn apply_const(&mut self, t: &ConstTransform) -> Result<()> {
        let mut product = Pose::IDENTITY;
        let mut checkable = true;
        for e in &t.sequence {
            match e.eval(self.params) {
                Ok(p) => product = product * p,
                Err(_) => checkable = false,
            }
        }
        if (t.sequence.is_empty() && t.value != Pose::IDENTITY)
            || (checkable && product.max_abs_diff(&t.value) > 1e-9)
        {
            self.apply_pose(&t.value);
            return Ok(());
        }
        for e in &t.sequence {
            self.apply_elementary(e)?;
        }
        Ok(())
    }

    /// Joint `j`'s raw value (before flip and offset) as `coef · q[var] + constant`.
    fn raw_value(model: &Model, j: usize) -> Option<(usize, f64, f64)> {
        let joint = &model.joints()[j];
        if let Some(v) = joint.variable {
            return Some((v, 1.0, 0.0));
        }
        let m = joint.mimic?;
        let (v, k, c) = Chain::raw_value(model, m.joint)?;
        Some((v, m.multiplier * k, m.multiplier * c + m.offset))
    }

    /// `self ·= motion of joint j`.
    pub fn apply_motion(&mut self, model: &Model, j: usize) -> Result<()> {
        let joint = &model.joints()[j];
        let axis = joint.axis;
        if joint.joint_type == JointType::Fixed {
            return Ok(());
        }
        if joint.joint_type.has_quaternion() {
            // Its rotation is a rational function of the quaternion (it is
            // normalised first): no closed form in the joint-variable algebra.
            return Err(Error::unsupported(
                "symbolic FK",
                format!(
                    "no {} joint '{}' (its q is a quaternion); \
                     use numeric FK, or replace it by three revolute joints",
                    joint.joint_type.name(),
                    joint.name
                ),
            ));
        }
        if matches!(joint.joint_type, JointType::Floating | JointType::Planar) {
            let v0 = joint.variable.expect("multi-variable joints are free");
            let s: Vec<SymExpr> = (0..joint.joint_type.dof())
                .map(|c| SymExpr::symbol(self.joint_symbol(model, v0 + c)))
                .collect();
            let angle = |c: usize, sym: &Symbols| {
                Angle::new([(sym.joint(v0 + c).expect("made above"), 1.0)], 0.0)
            };
            if joint.joint_type == JointType::Floating {
                self.translate(&[s[0].clone(), s[1].clone(), s[2].clone()]);
                let (yaw, pitch, roll) = (
                    angle(5, &self.symbols),
                    angle(4, &self.symbols),
                    angle(3, &self.symbols),
                );
                self.rotate_coordinate(2, &yaw);
                self.rotate_coordinate(1, &pitch);
                self.rotate_coordinate(0, &roll);
            } else {
                let (u, w) = planar_basis(axis);
                let v: [SymExpr; 3] =
                    std::array::from_fn(|i| &s[0].scale(snap(u[i])) + &s[1].scale(snap(w[i])));
                self.translate(&v);
                let theta = angle(2, &self.symbols);
                self.rotate(axis, &theta);
            }
            return Ok(());
        }
        let Some((v, k, c)) = Chain::raw_value(model, j) else {
            return Err(Error::unsupported(
                format!("joint '{}'", joint.name),
                "it has neither a variable nor a mimic",
            ));
        };
        let sign = if joint.flip { -1.0 } else { 1.0 };
        let (k, c) = (sign * k, sign * c + joint.offset);
        let sym = self.joint_symbol(model, v);
        let value = &SymExpr::symbol(sym).scale(k) + &SymExpr::constant(c);
        match joint.joint_type {
            JointType::Revolute | JointType::Continuous => {
                let angle = self.snap_angle(Angle::new([(sym, k)], c));
                self.rotate(axis, &angle);
            }
            JointType::Prismatic => self.translate_along(axis, &value),
            JointType::Helical { pitch } => {
                let angle = self.snap_angle(Angle::new([(sym, k)], c));
                self.rotate(axis, &angle);
                self.translate_along(axis, &value.scale(pitch));
            }
            JointType::Fixed
            | JointType::Floating
            | JointType::Planar
            | JointType::Ball
            | JointType::Free => unreachable!("handled above"),
        }
        Ok(())
    }
}

/// The chain's factors one by one, for back ends that show a derivation
/// step by step (`fwdkin explain`).
impl super::SymbolicFk {
    /// The factors of `world_T_frame`, each a symbolic 4×4 transform over one
    /// shared symbol table, in chain order: the model's base, then per joint
    /// along [`Model::chain_to_link`] its constant origin and its motion, then
    /// the frame's placement. Their product (with [`super::SymbolicFk::then`])
    /// is [`super::forward_kinematics`]'s result; `frame` of each is a label
    /// (`base`, `origin NAME`, `motion NAME`, `placement FRAME`).
    pub fn chain_factors(
        model: &Model,
        frame: &str,
        options: &Options,
    ) -> Result<Vec<super::SymbolicFk>> {
        let f = model.frame(frame)?;
        let mut chain = Chain::new(model.params(), options);
        let mut factors: Vec<(String, [[SymExpr; 3]; 3], [SymExpr; 3])> = Vec::new();
        let take = |chain: &mut Chain, label: String, out: &mut Vec<_>| {
            let fresh = Chain::new(chain.params, chain.options);
            let r = std::mem::replace(&mut chain.r, fresh.r);
            let p = std::mem::replace(&mut chain.p, fresh.p);
            out.push((label, r, p));
        };
        chain.apply_const(model.base())?;
        take(&mut chain, "base".into(), &mut factors);
        for j in model.chain_slots(f.link) {
            let name = &model.joints()[j].name;
            chain.apply_const(&model.joints()[j].origin)?;
            take(&mut chain, format!("origin {name}"), &mut factors);
            chain.apply_motion(model, j)?;
            take(&mut chain, format!("motion {name}"), &mut factors);
        }
        chain.apply_const(&f.placement)?;
        take(&mut chain, format!("placement {frame}"), &mut factors);
        let symbols = chain.symbols;
        Ok(factors
            .into_iter()
            .map(|(label, r, p)| {
                let mut fk = super::SymbolicFk {
                    model: model.name().to_string(),
                    frame: label,
                    variables: model.variable_names(),
                    symbols: symbols.clone(),
                    matrix: Default::default(),
                    omega: vec![Default::default(); model.dof()],
                };
                set_pose(&mut fk.matrix, r, p);
                fk
            })
            .collect())
    }

    /// `self · other` (both poses over the same symbol table), simplified as
    /// the chain is: angle sums folded.
    pub fn then(&self, other: &super::SymbolicFk) -> super::SymbolicFk {
        let mut out = self.clone();
        out.frame = other.frame.clone();
        for i in 0..3 {
            for j in 0..4 {
                let mut e = if j == 3 {
                    self.matrix[i][3].clone()
                } else {
                    SymExpr::zero()
                };
                for k in 0..3 {
                    let (a, b) = (&self.matrix[i][k], &other.matrix[k][j]);
                    if !a.is_zero() && !b.is_zero() {
                        e.add_scaled(1.0, &(a * b));
                    }
                }
                fold(&mut e);
                out.matrix[i][j] = e;
            }
        }
        out
    }

    /// The inverse of a pose: `[Rᵀ, −Rᵀp]`.
    #[allow(clippy::needless_range_loop)] // (i, j) index the transposed pairs
    pub fn inverse(&self) -> super::SymbolicFk {
        let mut out = self.clone();
        let m = &self.matrix;
        for i in 0..3 {
            let mut p = SymExpr::zero();
            for j in 0..3 {
                out.matrix[i][j] = m[j][i].clone();
                if !m[j][i].is_zero() && !m[j][3].is_zero() {
                    p.add_scaled(-1.0, &(&m[j][i] * &m[j][3]));
                }
            }
            fold(&mut p);
            out.matrix[i][3] = p;
        }
        out
    }
}

fn set_pose(m: &mut [[SymExpr; 4]; 4], r: [[SymExpr; 3]; 3], p: [SymExpr; 3]) {
    for (i, (row, pi)) in r.into_iter().zip(p).enumerate() {
        for (j, e) in row.into_iter().enumerate() {
            m[i][j] = e;
        }
        m[i][3] = pi;
    }
    m[3][3] = SymExpr::constant(1.0);
}
