//! Denavit–Hartenberg tables, standard (Siciliano, Spong) and modified (Craig).
//!
//! - standard: `A_i = Rz(θ_i) · Tz(d_i) · Tx(a_i) · Rx(α_i)`;
//! - modified: `A_i = Rx(α_{i-1}) · Tx(a_{i-1}) · Rz(θ_i) · Tz(d_i)`, where row
//!   `i` holds Craig's `a_{i-1}` and `α_{i-1}` with `θ_i` and `d_i` (as Corke's
//!   toolbox stores it).
//!
//! With `v = (flip ? −q : q) + offset`: a revolute joint has `θ = v` (the
//! table's `theta` adds to the offset), a prismatic one `d = v` (the table's
//! `d` adds to the offset).
//!
//! Frames: `link0` is the base frame (after the base transform), `link<i>`
//! is DH frame `i = base · A_1 ⋯ A_i` (as Corke's `fkine_all`), `tool` is
//! `link<n> · tool`. In the model, link `i`'s body frame sits at joint `i`
//! (z along its axis); for the standard convention the DH frame `i` is a
//! named frame on it placed at `Tx(a_i) · Rx(α_i)`.

pub use crate::description::{Convention, DhRow, DhTable};
use crate::elementary::{ConstTransform, Elementary};
use crate::error::Result;
use crate::expr::{Expr, Params};
use crate::model::{JointSpec, JointType, Limits, Link, Model, ModelBuilder};

impl DhRow {
    /// A revolute row with numeric `d, a, α` and θ = 0.
    pub fn revolute(d: f64, a: f64, alpha: f64) -> DhRow {
        DhRow {
            name: None,
            joint_type: JointType::Revolute,
            theta: Expr::Num(0.0),
            d: Expr::Num(d),
            a: Expr::Num(a),
            alpha: Expr::Num(alpha),
            offset: 0.0,
            limits: None,
            flip: false,
        }
    }

    /// A prismatic row with numeric `θ, a, α` and d = 0.
    pub fn prismatic(theta: f64, a: f64, alpha: f64) -> DhRow {
        DhRow {
            joint_type: JointType::Prismatic,
            theta: Expr::Num(theta),
            d: Expr::Num(0.0),
            ..DhRow::revolute(0.0, a, alpha)
        }
    }

    /// The same row with limits.
    pub fn with_limits(mut self, lower: f64, upper: f64) -> DhRow {
        self.limits = Some(Limits { lower, upper });
        self
    }

    /// The same row with an offset.
    pub fn with_offset(mut self, offset: f64) -> DhRow {
        self.offset = offset;
        self
    }
}

impl DhTable {
    /// A table with identity base and tool and no parameters.
    pub fn new(name: impl Into<String>, convention: Convention, rows: Vec<DhRow>) -> DhTable {
        DhTable {
            name: name.into(),
            convention,
            rows,
            base: ConstTransform::identity(),
            tool: ConstTransform::identity(),
            params: Params::new(),
        }
    }

    /// Compiles the table into a [`Model`].
    ///
    /// ```
    /// use fwdkin::frontend::dh::{Convention, DhRow, DhTable};
    /// let t = DhTable::new("2r", Convention::Standard,
    ///     vec![DhRow::revolute(0.0, 1.0, 0.0), DhRow::revolute(0.0, 1.0, 0.0)]);
    /// let m = t.to_model().unwrap();
    /// let p = m.frame_pose(&[std::f64::consts::FRAC_PI_2, 0.0], "tool").unwrap();
    /// assert!(p.translation[0].abs() < 1e-15 && (p.translation[1] - 2.0).abs() < 1e-15);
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
        let mut b = ModelBuilder::new(self.name.clone());
        let mut unbound = Vec::new();
        let value = |seq: Vec<Elementary>, unbound: &mut Vec<String>| {
            let (t, u) = ConstTransform::from_sequence(seq, &self.params);
            unbound.extend(u);
            t
        };
        b.set_base(self.base.clone());
        b.add_named_link("link0");
        // Constant transform left over after the previous joint's motion.
        let mut trailing: Vec<Elementary> = Vec::new();
        for (k, row) in self.rows.iter().enumerate() {
            let i = k + 1;
            let prismatic = match row.joint_type {
                JointType::Revolute => false,
                JointType::Prismatic => true,
                other => {
                    return Err(crate::error::ModelError::JointTypeNotAllowed {
                        subject: format!("DH row {i}"),
                        joint_type: other,
                        allowed: "revolute or prismatic",
                    }
                    .into())
                }
            };
            // The column that the joint variable replaces adds to the offset
            // when it is a number, and stays a constant transform otherwise.
            let (var_col, var_elem): (&Expr, fn(Expr) -> Elementary) = if prismatic {
                (&row.d, Elementary::tz)
            } else {
                (&row.theta, Elementary::rz)
            };
            let mut offset = row.offset;
            let mut symbolic_var_col = None;
            match var_col.eval(&self.params) {
                Ok(v) if var_col.param_names().is_empty() => offset += v,
                _ => symbolic_var_col = Some(var_elem(var_col.clone())),
            }
            let mut origin = std::mem::take(&mut trailing);
            if self.convention == Convention::Modified {
                origin.push(Elementary::rx(row.alpha.clone()));
                origin.push(Elementary::tx(row.a.clone()));
            }
            if prismatic {
                origin.push(Elementary::rz(row.theta.clone()));
            } else {
                origin.push(Elementary::tz(row.d.clone()));
            }
            origin.extend(symbolic_var_col);
            let link = format!("link{i}");
            let standard = self.convention == Convention::Standard;
            b.add_link(
                Link {
                    name: link.clone(),
                    ..Default::default()
                },
                !standard,
            );
            let mut joint = JointSpec::of_type(
                row.name.clone().unwrap_or_else(|| format!("q{i}")),
                row.joint_type,
            )
            .between(format!("link{}", i - 1), link.clone())
            .origin(value(origin, &mut unbound))
            .axis([0.0, 0.0, 1.0]);
            joint.limits = row.limits;
            joint.offset = offset;
            joint.flip = row.flip;
            b.add_joint(joint);
            if standard {
                trailing = vec![
                    Elementary::tx(row.a.clone()),
                    Elementary::rx(row.alpha.clone()),
                ];
                let placement = value(trailing.clone(), &mut unbound);
                b.add_frame(link, format!("link{i}"), placement);
            }
        }
        let n = self.rows.len();
        let last = value(trailing, &mut unbound);
        b.add_frame("tool", format!("link{n}"), last.then(&self.tool));
        b.set_params(self.params.clone(), unbound);
        b.build_reporting(report)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pose::Pose;
    use std::f64::consts::FRAC_PI_2;

    fn a_std(theta: f64, d: f64, a: f64, alpha: f64) -> Pose {
        Pose::rot_z(theta)
            * Pose::trans(0.0, 0.0, d)
            * Pose::trans(a, 0.0, 0.0)
            * Pose::rot_x(alpha)
    }

    fn a_mod(theta: f64, d: f64, a: f64, alpha: f64) -> Pose {
        Pose::rot_x(alpha)
            * Pose::trans(a, 0.0, 0.0)
            * Pose::rot_z(theta)
            * Pose::trans(0.0, 0.0, d)
    }

    fn table(convention: Convention) -> DhTable {
        let mut rows = vec![
            DhRow::revolute(0.3, 0.1, FRAC_PI_2).with_offset(0.2),
            DhRow::prismatic(-FRAC_PI_2, 0.05, -0.4),
            DhRow::revolute(0.0, 0.7, 0.0),
        ];
        rows[1].d = Expr::Num(0.15);
        rows[2].flip = true;
        rows[2].theta = Expr::Num(0.1);
        DhTable::new("t", convention, rows)
    }

    #[test]
    fn frames_equal_the_textbook_products() {
        let q = [0.4, 0.25, -1.3];
        for (conv, a) in [
            (
                Convention::Standard,
                a_std as fn(f64, f64, f64, f64) -> Pose,
            ),
            (Convention::Modified, a_mod),
        ] {
            let m = table(conv).to_model().unwrap();
            let a1 = a(0.4 + 0.2, 0.3, 0.1, FRAC_PI_2);
            let a2 = a(-FRAC_PI_2, 0.25 + 0.15, 0.05, -0.4);
            let a3 = a(1.3 + 0.1, 0.0, 0.7, 0.0);
            let expect = [Pose::IDENTITY, a1, a1 * a2, a1 * a2 * a3];
            for (i, e) in expect.iter().enumerate() {
                let got = m.frame_pose(&q, format!("link{i}")).unwrap();
                assert!(
                    got.max_abs_diff(e) < 1e-15,
                    "{conv:?} link{i}: {got:?} vs {e:?}"
                );
            }
            let tool = m.frame_pose(&q, "tool").unwrap();
            assert!(tool.max_abs_diff(&expect[3]) < 1e-15);
        }
    }

    #[test]
    fn symbolic_lengths_are_unbound_until_valued() {
        let mut t = table(Convention::Standard);
        t.rows[0].a = Expr::param("l1");
        let m = t.to_model().unwrap();
        assert_eq!(m.unbound_params(), ["l1"]);
        assert!(m.frame_pose(&[0.0; 3], "tool").is_err());
        t.params.insert("l1".into(), 0.1);
        let m = t.to_model().unwrap();
        let base = table(Convention::Standard).to_model().unwrap();
        let q = [0.1, 0.2, 0.3];
        let d = m
            .frame_pose(&q, "tool")
            .unwrap()
            .max_abs_diff(&base.frame_pose(&q, "tool").unwrap());
        assert!(d < 1e-15);
    }
}
