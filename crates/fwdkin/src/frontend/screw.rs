//! Product of exponentials with screw axes (Lynch & Park, *Modern Robotics*).
//!
//! - space form: `T(θ) = e^[S1]θ1 ⋯ e^[Sn]θn · M`, axes `S_i = (ω_i, v_i)` in the base frame;
//! - body form: `T(θ) = M · e^[B1]θ1 ⋯ e^[Bn]θn`, axes in the end-effector frame at home.
//!
//! A revolute joint has `|ω| = 1` and `ω·v = 0`; `|ω| = 1` with `ω·v ≠ 0` is a
//! screw joint of pitch `h = ω·v` ([`JointType::Helical`]); a prismatic joint
//! has `ω = 0` and `|v| = 1`. Any other `|ω|` (beyond 1e-9) or a zero axis is
//! an error.
//!
//! Compilation to a chain: a screw with `|ω| = 1` turns about the line through
//! `q = ω × v` (its point nearest the origin), so
//! `e^[S]θ = Trans(q) · Rot(ω, θ) · Trans(hθω) · Trans(−q)`. In the space form
//! joint `i`'s origin is `Trans(q_i − q_{i−1})` (base orientation) and the
//! tool `Trans(−q_n) · M`; in the body form joint 1's origin is `M · Trans(q_1)`,
//! joint `i`'s `Trans(q_i − q_{i−1})` and the tool `Trans(−q_n)`. (A prismatic
//! joint takes the previous `q`, so it adds no translation.) The model has
//! the frames `link0` and `tool` = `T(θ)` only: the links in between are
//! internal, since the description does not define their frames.

use crate::elementary::{ConstTransform, Elementary};
use crate::error::{AxisProblem, ModelError, Result, Subject};
use crate::model::{JointSpec, JointType, Limits, Link, Model, ModelBuilder};
use crate::pose::{cross, dot, norm, Pose, Vec3};

/// Which frame the screw axes are expressed in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ScrewFrame {
    /// Base (fixed) frame: `T = e^[S1]θ1 ⋯ e^[Sn]θn · M`.
    Space,
    /// End-effector frame at home: `T = M · e^[B1]θ1 ⋯ e^[Bn]θn`.
    Body,
}

/// How far `|ω|` may be from 0 or 1 (and `|v|` from 1 for a prismatic joint).
pub const TOLERANCE: f64 = 1e-9;

/// A screw-axis chain.
#[derive(Clone, Debug, PartialEq)]
pub struct ScrewChain {
    /// Model name.
    pub name: String,
    /// Space or body form.
    pub frame: ScrewFrame,
    /// `(ω, v)` = `[wx, wy, wz, vx, vy, vz]` per joint.
    pub axes: Vec<[f64; 6]>,
    /// The home pose `M` (end effector at θ = 0, in the base frame).
    pub home: Pose,
    /// Joint names (default `q<i>`).
    pub names: Option<Vec<String>>,
    /// Limits per joint.
    pub limits: Option<Vec<Limits>>,
    /// `T_b0` (the base frame in the world).
    pub base: ConstTransform,
    /// An extra tool transform, after `M` (or after the last exponential).
    pub tool: ConstTransform,
}

impl ScrewChain {
    /// A chain with no names, limits, base or tool.
    pub fn new(
        name: impl Into<String>,
        frame: ScrewFrame,
        axes: Vec<[f64; 6]>,
        home: Pose,
    ) -> ScrewChain {
        ScrewChain {
            name: name.into(),
            frame,
            axes,
            home,
            names: None,
            limits: None,
            base: ConstTransform::identity(),
            tool: ConstTransform::identity(),
        }
    }

    /// Compiles the chain into a [`Model`].
    ///
    /// ```
    /// use fwdkin::frontend::screw::{ScrewChain, ScrewFrame};
    /// use fwdkin::Pose;
    /// // One revolute joint about z through (1, 0, 0): v = −ω × q = (0, −1, 0).
    /// let c = ScrewChain::new("1r", ScrewFrame::Space,
    ///     vec![[0.0, 0.0, 1.0, 0.0, -1.0, 0.0]], Pose::trans(2.0, 0.0, 0.0));
    /// let m = c.to_model().unwrap();
    /// let p = m.frame_pose(&[std::f64::consts::FRAC_PI_2], "tool").unwrap();
    /// assert!((p.translation[0] - 1.0).abs() < 1e-15 && (p.translation[1] - 1.0).abs() < 1e-15);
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
        let count = |items, got| {
            Err(ModelError::Count {
                description: "screw",
                items,
                got,
                expected: n,
                of: "joints",
            }
            .into())
        };
        if let Some(names) = &self.names {
            if names.len() != n {
                return count("names", names.len());
            }
        }
        if let Some(limits) = &self.limits {
            if limits.len() != n {
                return count("limits", limits.len());
            }
        }
        if !self.home.is_finite() {
            return Err(ModelError::NotFinite {
                subject: Subject::Description("screw"),
                what: "home pose M",
            }
            .into());
        }
        let mut b = ModelBuilder::new(self.name.clone());
        b.set_base(self.base.clone());
        b.add_named_link("link0");
        let mut q_prev = [0.0; 3];
        for (k, s) in self.axes.iter().enumerate() {
            let i = k + 1;
            let (joint_type, axis, q) = classify(s, i, q_prev)?;
            let step = trans([q[0] - q_prev[0], q[1] - q_prev[1], q[2] - q_prev[2]]);
            let origin = if k == 0 && self.frame == ScrewFrame::Body {
                ConstTransform::from_pose(self.home).then(&step)
            } else {
                step
            };
            let link = format!("link{i}");
            b.add_link(
                Link {
                    name: link.clone(),
                    ..Default::default()
                },
                false,
            );
            let mut j = JointSpec::of_type(
                self.names
                    .as_ref()
                    .map(|nm| nm[k].clone())
                    .unwrap_or_else(|| format!("q{i}")),
                joint_type,
            )
            .between(format!("link{k}"), link)
            .origin(origin)
            .axis(axis);
            j.limits = self.limits.as_ref().map(|l| l[k]);
            b.add_joint(j);
            q_prev = q;
        }
        let back = trans([-q_prev[0], -q_prev[1], -q_prev[2]]);
        let tool = if self.frame == ScrewFrame::Space || n == 0 {
            back.then(&ConstTransform::from_pose(self.home))
        } else {
            back
        };
        b.add_frame("tool", format!("link{n}"), tool.then(&self.tool));
        b.build_reporting(report)
    }
}

/// Errors unless `s` is a valid screw axis of joint `i` (see the module docs).
pub(crate) fn check_axis(s: &[f64; 6], i: usize) -> Result<()> {
    classify(s, i, [0.0; 3]).map(|_| ())
}

/// `(type, unit axis, point on the axis)` of screw axis `s` of joint `i`.
fn classify(s: &[f64; 6], i: usize, q_prev: Vec3) -> Result<(JointType, Vec3, Vec3)> {
    let invalid = |problem| {
        Err(ModelError::BadAxis {
            subject: format!("screw axis {i}"),
            axis: s.to_vec(),
            problem,
        }
        .into())
    };
    if s.iter().any(|x| !x.is_finite()) {
        return invalid(AxisProblem::NotFinite);
    }
    let w = [s[0], s[1], s[2]];
    let v = [s[3], s[4], s[5]];
    let nw = norm(w);
    if nw <= TOLERANCE {
        let nv = norm(v);
        if nv <= TOLERANCE {
            return invalid(AxisProblem::Zero);
        }
        if (nv - 1.0).abs() > TOLERANCE {
            return invalid(AxisProblem::PrismaticNotUnit { length: nv });
        }
        return Ok((JointType::Prismatic, v, q_prev));
    }
    if (nw - 1.0).abs() > TOLERANCE {
        return invalid(AxisProblem::AngularNotUnit { length: nw });
    }
    let w = [w[0] / nw, w[1] / nw, w[2] / nw];
    let q = cross(w, v);
    let pitch = dot(w, v);
    let t = if pitch.abs() > TOLERANCE {
        JointType::Helical { pitch }
    } else {
        JointType::Revolute
    };
    Ok((t, w, q))
}

/// `Tx Ty Tz` of a numeric vector (zero components dropped).
fn trans(p: Vec3) -> ConstTransform {
    let seq = vec![
        Elementary::tx(p[0]),
        Elementary::ty(p[1]),
        Elementary::tz(p[2]),
    ];
    ConstTransform::from_sequence(seq, &Default::default()).0
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `e^[S]θ` for a revolute or prismatic twist, from the book's closed form
    /// (independent of the compilation above).
    fn exp_twist(s: &[f64; 6], t: f64) -> Pose {
        let w = [s[0], s[1], s[2]];
        let v = [s[3], s[4], s[5]];
        if norm(w) < 1e-12 {
            return Pose::trans(v[0] * t, v[1] * t, v[2] * t);
        }
        let r = crate::pose::rodrigues(w, t.sin(), t.cos());
        // (I t + (1 − cos t) ŵ + (t − sin t) ŵ²) v
        let wv = cross(w, v);
        let wwv = cross(w, wv);
        let (a, b) = (1.0 - t.cos(), t - t.sin());
        let p = [
            t * v[0] + a * wv[0] + b * wwv[0],
            t * v[1] + a * wv[1] + b * wwv[1],
            t * v[2] + a * wv[2] + b * wwv[2],
        ];
        Pose::new(r, p)
    }

    #[test]
    fn space_and_body_forms_match_the_exponentials() {
        let axes = vec![
            [0.0, 0.0, 1.0, 0.3, -0.2, 0.0],
            [0.0, 0.0, 0.0, 0.6, 0.0, 0.8],
            [0.6, 0.0, 0.8, 0.1, 0.5, -0.2], // a screw with pitch
        ];
        let home = Pose::trans(0.4, -0.1, 1.0) * Pose::rot_y(0.3);
        let q = [0.7, -0.4, 1.9];
        for frame in [ScrewFrame::Space, ScrewFrame::Body] {
            let m = ScrewChain::new("t", frame, axes.clone(), home)
                .to_model()
                .unwrap();
            assert!(matches!(
                m.joints()[2].joint_type,
                JointType::Helical { .. }
            ));
            let e = axes
                .iter()
                .zip(q)
                .fold(Pose::IDENTITY, |acc, (s, t)| acc * exp_twist(s, t));
            let want = match frame {
                ScrewFrame::Space => e * home,
                ScrewFrame::Body => home * e,
            };
            let got = m.frame_pose(&q, "tool").unwrap();
            assert!(
                got.max_abs_diff(&want) < 1e-14,
                "{frame:?}: {got:?} vs {want:?}"
            );
            assert!(
                m.frame_id("link1").is_err(),
                "internal links have no frames"
            );
        }
    }

    #[test]
    fn rejects_bad_axes() {
        let bad = [
            ([0.0; 6], "zero axis"),
            ([0.0, 0.0, 2.0, 0.0, 0.0, 0.0], "|ω| = 2"),
            ([0.0, 0.0, 0.0, 0.0, 0.5, 0.0], "|v| = 1"),
            ([0.0, f64::INFINITY, 0.0, 0.0, 0.0, 0.0], "not finite"),
        ];
        for (s, msg) in bad {
            let e = ScrewChain::new("t", ScrewFrame::Space, vec![s], Pose::IDENTITY)
                .to_model()
                .unwrap_err()
                .to_string();
            assert!(e.contains(msg), "{e}");
        }
    }
}
