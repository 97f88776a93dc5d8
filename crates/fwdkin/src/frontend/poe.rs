//! Product of exponentials in the parameterisation of the classic routine
//! `fwdkin(theta, type, H, P, n)`: joint axes `h_i` and inter-link vectors
//! `p_{i-1,i}`, every frame sharing the base orientation at θ = 0.
//!
//! - revolute: `A_i = [exp(ĥ_i θ_i), p_{i-1,i}; 0 1]` (Rodrigues, closed form);
//! - prismatic: `A_i = [I, p_{i-1,i} + θ_i h_i; 0 1]`;
//! - `T = A_1 ⋯ A_n · [I, p_{n,e}; 0 1]`, with the optional tool offset `p_{n,e}`.
//!
//! In the model, joint `i`'s origin is `Trans(p_{i-1,i})` and its axis `h_i`;
//! frames `link0` (the base), `link<i>` = `A_1 ⋯ A_i` and `tool`.

pub use crate::description::PoeChain;
use crate::elementary::{Axis, ConstTransform, Elementary};
use crate::error::{AxisProblem, ModelError, Result};
use crate::expr::{Expr, Params};
use crate::model::{JointSpec, JointType, Limits, Model, ModelBuilder};
use crate::pose::{norm, Vec3};

/// How far from 1 the length of an axis may be (typed values such as
/// `0.7071` for √½ are refused: write them to full precision).
pub const UNIT_TOLERANCE: f64 = 1e-9;

impl PoeChain {
    /// A chain from numeric axes, offsets and types, with no names or limits.
    pub fn new(
        name: impl Into<String>,
        axes: Vec<Vec3>,
        offsets: Vec<Vec3>,
        types: Vec<JointType>,
    ) -> PoeChain {
        PoeChain {
            name: name.into(),
            axes,
            offsets: offsets.into_iter().map(|p| p.map(Expr::Num)).collect(),
            types,
            names: None,
            limits: None,
            params: Params::new(),
            base: ConstTransform::identity(),
            tool: ConstTransform::identity(),
        }
    }

    /// The same chain with limits.
    pub fn with_limits(mut self, limits: Vec<Limits>) -> PoeChain {
        self.limits = Some(limits);
        self
    }

    /// Compiles the chain into a [`Model`].
    ///
    /// ```
    /// use fwdkin::frontend::poe::PoeChain;
    /// use fwdkin::JointType::Revolute;
    /// let c = PoeChain::new("1r", vec![[0.0, 0.0, 1.0]],
    ///     vec![[0.0, 0.0, 1.0], [1.0, 0.0, 0.0]], vec![Revolute]);
    /// let m = c.to_model().unwrap();
    /// let p = m.frame_pose(&[std::f64::consts::FRAC_PI_2], "tool").unwrap();
    /// assert!(p.translation[0].abs() < 1e-15 && (p.translation[1] - 1.0).abs() < 1e-15);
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
        let n = self.axes.len();
        let count = |items, got, of| {
            Err(ModelError::Count {
                description: "POE",
                items,
                got,
                expected: n,
                of,
            }
            .into())
        };
        if self.types.len() != n {
            return count("joint types", self.types.len(), "axes");
        }
        if self.offsets.len() != n && self.offsets.len() != n + 1 {
            return Err(ModelError::PoeOffsets {
                got: self.offsets.len(),
                axes: n,
            }
            .into());
        }
        if let Some(names) = &self.names {
            if names.len() != n {
                return count("names", names.len(), "joints");
            }
        }
        if let Some(limits) = &self.limits {
            if limits.len() != n {
                return count("limits", limits.len(), "joints");
            }
        }
        let mut b = ModelBuilder::new(self.name.clone());
        b.set_base(self.base.clone());
        b.add_named_link("link0");
        let mut unbound = Vec::new();
        let mut trans = |p: &[Expr; 3]| {
            let seq = [Axis::X, Axis::Y, Axis::Z]
                .iter()
                .zip(p)
                .map(|(&a, e)| Elementary::Trans(a, e.clone()))
                .collect();
            let (t, u) = ConstTransform::from_sequence(seq, &self.params);
            unbound.extend(u);
            t
        };
        for (k, (&h, &t)) in self.axes.iter().zip(&self.types).enumerate() {
            let i = k + 1;
            check_unit_axis(h, &format!("POE joint {i}: axis h_{i}"))?;
            if !matches!(
                t,
                JointType::Revolute | JointType::Continuous | JointType::Prismatic
            ) {
                return Err(ModelError::JointTypeNotAllowed {
                    subject: format!("POE joint {i}"),
                    joint_type: t,
                    allowed: "revolute, continuous or prismatic",
                }
                .into());
            }
            let link = format!("link{i}");
            b.add_named_link(link.clone());
            let mut j = JointSpec::of_type(
                self.names
                    .as_ref()
                    .map(|n| n[k].clone())
                    .unwrap_or_else(|| format!("q{i}")),
                t,
            )
            .between(format!("link{k}"), link)
            .origin(trans(&self.offsets[k]))
            .axis(h);
            j.limits = self.limits.as_ref().map(|l| l[k]);
            b.add_joint(j);
        }
        let tool = match self.offsets.get(n) {
            Some(p) => trans(p),
            None => ConstTransform::identity(),
        };
        b.add_frame("tool", format!("link{n}"), tool.then(&self.tool));
        b.set_params(self.params.clone(), unbound);
        b.build_reporting(report)
    }
}

/// Errors unless `v` is finite and of unit length (to [`UNIT_TOLERANCE`]).
pub(crate) fn check_unit_axis(v: Vec3, what: &str) -> Result<()> {
    let n = norm(v);
    let bad = |problem| {
        Err(ModelError::BadAxis {
            subject: what.to_string(),
            axis: v.to_vec(),
            problem,
        }
        .into())
    };
    if !n.is_finite() {
        return bad(AxisProblem::NotFinite);
    }
    if n < UNIT_TOLERANCE {
        return bad(AxisProblem::Zero);
    }
    if (n - 1.0).abs() > UNIT_TOLERANCE {
        return bad(AxisProblem::NotUnit { length: n });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pose::Pose;

    #[test]
    fn frames_are_the_products_of_a_i() {
        let c = PoeChain::new(
            "t",
            vec![[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0]],
            vec![
                [0.0, 1.0, 0.0],
                [0.0, 0.0, 0.5],
                [0.0, 0.0, 1.0],
                [0.2, 0.0, 0.0],
            ],
            vec![
                JointType::Prismatic,
                JointType::Revolute,
                JointType::Revolute,
            ],
        );
        let m = c.to_model().unwrap();
        let q = [0.3, 0.7, -1.1];
        let a1 = Pose::trans(0.0, 1.0 + 0.3, 0.0);
        let a2 = Pose::trans(0.0, 0.0, 0.5) * Pose::rot_z(0.7);
        let a3 = Pose::trans(0.0, 0.0, 1.0) * Pose::rot_x(1.1);
        let tool = a1 * a2 * a3 * Pose::trans(0.2, 0.0, 0.0);
        for (name, want) in [
            ("link1", a1),
            ("link2", a1 * a2),
            ("link3", a1 * a2 * a3),
            ("tool", tool),
        ] {
            let got = m.frame_pose(&q, name).unwrap();
            assert!(got.max_abs_diff(&want) < 1e-15, "{name}: {got:?}");
        }
    }

    #[test]
    fn rejects_bad_axes_and_counts() {
        let mut c = PoeChain::new(
            "t",
            vec![[0.0, 0.0, 0.0]],
            vec![[0.0; 3]],
            vec![JointType::Revolute],
        );
        assert!(c.to_model().unwrap_err().to_string().contains("zero axis"));
        c.axes[0] = [0.0, 0.0, 2.0];
        assert!(c.to_model().unwrap_err().to_string().contains("length 2"));
        c.axes[0] = [0.0, f64::NAN, 1.0];
        assert!(c.to_model().unwrap_err().to_string().contains("not finite"));
        c.axes[0] = [0.0, 0.0, 1.0];
        c.offsets.clear();
        assert!(c.to_model().unwrap_err().to_string().contains("0 offsets"));
    }
}
