//! Forward kinematics: the pose of every link and frame for joint values `q`.
//!
//! The model is immutable; one computation writes a [`Data`] (Pinocchio's
//! model/data split), so the hot path allocates nothing and threads share a
//! model, each with its own `Data`. The model owns no compiled code: a
//! `Data` holds the [`Plan`] compiled for it when it is made
//! ([`Model::data`]), shared by its clones, and remembers the model's
//! revision, so that every checked entry point refuses a `Data` of another
//! model (or of this one before `with_frame`/`with_base`) with
//! [`Error::DataMismatch`] at the cost of one integer compare.
//!
//! ```
//! let model = fwdkin::load("builtin:planar2r").unwrap();
//! let mut data = model.data();
//! model.forward_kinematics(&[0.0, std::f64::consts::FRAC_PI_2], &mut data).unwrap();
//! let tool = model.frame_id("tool").unwrap();
//! let link1 = model.frame_id("link1").unwrap();
//! // world_T_tool, and the tool seen from link 1: one metre along its y.
//! assert!((data.frame(tool).unwrap().translation[1] - 1.0).abs() < 1e-12);
//! let link1_t_tool = data.relative_pose(link1, tool).unwrap();
//! assert!((link1_t_tool.translation[1] - 1.0).abs() < 1e-12);
//! ```

use crate::error::{Error, Result};
use crate::ids::{FrameId, IntoFrameId, LinkId};
use crate::model::Model;
use crate::plan::Plan;
use crate::pose::Pose;
use std::sync::Arc;

/// Scratch space and results of one forward-kinematics computation, with
/// the compiled [`Plan`] of the model it was made for.
#[derive(Clone, Debug)]
pub struct Data {
    /// `world_T_link` for every link, in the model's link order.
    pub o_m_link: Vec<Pose>,
    /// `world_T_frame` for every frame, in the model's frame order (filled
    /// by [`Model::forward_kinematics`], not by [`Model::link_poses`]; see
    /// [`Data::frame`], right after either).
    pub o_m_frame: Vec<Pose>,
    /// Each joint's first variable, mimics resolved (scratch of the
    /// reference path; [`Model::joint_values`] computes them for any `q`).
    pub(crate) joint_values: Vec<f64>,
    /// The model's FK compiled when this data was made.
    pub(crate) plan: Arc<Plan>,
    /// The model revision the plan was compiled from.
    pub(crate) revision: u64,
}

impl Data {
    /// Scratch space sized for `model`, with its compiled FK plan.
    #[must_use]
    pub fn new(model: &Model) -> Data {
        Data {
            o_m_link: vec![Pose::IDENTITY; model.links().len()],
            o_m_frame: vec![Pose::IDENTITY; model.frames().len()],
            joint_values: vec![0.0; model.joints().len()],
            plan: Arc::new(Plan::compile(model)),
            revision: model.revision(),
        }
    }

    /// The compiled FK plan this data runs: how many moving-joint steps
    /// and folded fixed links FK costs ([`Plan::steps`], [`Plan::folded_links`]).
    pub fn plan(&self) -> &Plan {
        &self.plan
    }

    /// `world_T_frame` at the configuration of the last FK computed into
    /// this data ([`Model::forward_kinematics`] or [`Model::link_poses`]):
    /// placed from its link's pose, so it is right after either.
    pub fn frame(&self, frame: FrameId) -> Result<Pose> {
        let f = frame.checked(&self.plan.lineage, self.plan.frames.len())?;
        let source = &self.plan.frames[f];
        Ok(source.x.place(&self.o_m_link[source.body]))
    }

    /// `world_T_link` at the configuration of the last FK computed into this data.
    pub fn link(&self, link: LinkId) -> Result<Pose> {
        Ok(self.o_m_link[link.checked(&self.plan.lineage, self.o_m_link.len())?])
    }

    /// `a_T_b = (world_T_a)⁻¹ · world_T_b`, frame b's pose in frame a, at
    /// the configuration of the last FK computed into this data.
    pub fn relative_pose(&self, a: FrameId, b: FrameId) -> Result<Pose> {
        Ok(crate::joint_placement::relative_pose(
            &self.frame(a)?,
            &self.frame(b)?,
        ))
    }
}

impl Model {
    /// Scratch space for this model's computations, with the model's FK
    /// compiled into it (make it once, reuse it; clone it for more threads).
    #[must_use]
    pub fn data(&self) -> Data {
        Data::new(self)
    }

    /// Refuses a `Data` made for another model or revision.
    #[inline]
    pub(crate) fn check_data(&self, data: &Data) -> Result<()> {
        if data.revision == self.revision() {
            Ok(())
        } else {
            Err(Error::DataMismatch)
        }
    }

    /// Computes `world_T_link` of every link (into `data.o_m_link`), checking
    /// `q` and that `data` is this model's.
    /// A pose that is not finite (an overflow) is an error naming the joint.
    pub fn link_poses(&self, q: &[f64], data: &mut Data) -> Result<()> {
        self.check_data(data)?;
        self.require_numeric()?;
        self.check_q(q)?;
        self.link_poses_unchecked(q, data);
        self.check_finite_links(q, data)
    }

    /// An error for the first link whose pose is not finite, naming the
    /// joint that moved it there and its value; `Ok` when all are finite.
    /// One branch-free pass over the poses: the checked entry points pay
    /// it, the `_unchecked` ones do not.
    pub(crate) fn check_finite_links(&self, q: &[f64], data: &Data) -> Result<()> {
        let o_m_link = &data.o_m_link;
        if data.plan.surely_finite(q) || all_finite(o_m_link) {
            return Ok(());
        }
        let Some(l) = o_m_link.iter().position(|p| !p.is_finite()) else {
            return Ok(());
        };
        let link = &self.links()[l];
        let Some(j) = link.parent_joint else {
            return Err(Error::not_finite(crate::error::Quantity::Base, "", ""));
        };
        let joint = &self.joints()[j];
        let mut values = vec![0.0; self.joints().len()];
        self.joint_values(q, &mut values);
        Err(Error::not_finite(
            crate::error::Quantity::LinkPose,
            link.name.clone(),
            format!(
                "it overflowed at joint '{}' (value {}{})",
                joint.name,
                crate::error::number(values[j]),
                if joint.mimic.is_some() {
                    ", from its mimic multiplier"
                } else {
                    ""
                }
            ),
        ))
    }

    /// As [`Model::link_poses`], without checking `q` or `data` (length and
    /// finiteness of `q`, and a `data` of this model, are the caller's
    /// promise; a short `q` panics). Runs the compiled [`Plan`]: no
    /// allocation, no tree walk.
    #[inline]
    pub fn link_poses_unchecked(&self, q: &[f64], data: &mut Data) {
        data.plan.link_poses(self, q, &mut data.o_m_link);
    }

    /// The straightforward tree walk `world_T_C = world_T_P · origin · motion(v)`,
    /// joint by joint with std's `sin`/`cos`: the scalar reference the compiled
    /// plan is tested against. Fills `data.o_m_link` and `data.joint_values`.
    pub fn link_poses_reference_unchecked(&self, q: &[f64], data: &mut Data) {
        self.joint_values(q, &mut data.joint_values);
        data.o_m_link[0] = self.base.value;
        let mut buf = [0.0f64; 7];
        for (j, joint) in self.joints.iter().enumerate() {
            let dof = joint.joint_type.dof().max(1);
            buf[0] = data.joint_values[j];
            if dof > 1 {
                let v = joint.variable.expect("multi-variable joints are free");
                buf[1..dof].copy_from_slice(&q[v + 1..v + dof]);
            }
            let motion = joint.motion(&buf[..dof]);
            let parent = data.o_m_link[joint.parent];
            data.o_m_link[joint.child] = parent * joint.origin.value * motion;
        }
    }

    /// [`Model::forward_kinematics`] by the reference tree walk (for tests and
    /// cross-checks; [`Model::forward_kinematics`] is faster and agrees to 1e-12).
    pub fn forward_kinematics_reference(&self, q: &[f64], data: &mut Data) -> Result<()> {
        self.check_data(data)?;
        self.require_numeric()?;
        self.check_q(q)?;
        self.link_poses_reference_unchecked(q, data);
        self.check_finite_links(q, data)?;
        self.update_frames(data);
        self.check_finite_frames(&data.o_m_frame)
    }

    /// Computes every link and every frame (`data.o_m_frame`), checking `q`.
    ///
    /// ```
    /// let model = fwdkin::builtin::load("planar2r").unwrap();
    /// let mut data = model.data();
    /// model.forward_kinematics(&[0.0, 0.0], &mut data).unwrap();
    /// let tool = model.frame_id("tool").unwrap();
    /// assert!((data.o_m_frame[tool.index()].translation[0] - 2.0).abs() < 1e-12);
    /// ```
    ///
    /// A pose that is not finite (an overflow) is an error naming the joint;
    /// a `data` of another model is [`Error::DataMismatch`].
    pub fn forward_kinematics(&self, q: &[f64], data: &mut Data) -> Result<()> {
        self.check_data(data)?;
        self.require_numeric()?;
        self.check_q(q)?;
        self.forward_kinematics_unchecked(q, data);
        if data.plan.surely_finite(q) {
            return Ok(());
        }
        self.check_finite_links(q, data)?;
        self.check_finite_frames(&data.o_m_frame)
    }

    /// An error for the first frame whose pose is not finite (its placement
    /// overflowed); `Ok` when all are finite.
    pub(crate) fn check_finite_frames(&self, o_m_frame: &[Pose]) -> Result<()> {
        if all_finite(o_m_frame) {
            return Ok(());
        }
        match o_m_frame.iter().position(|p| !p.is_finite()) {
            Some(f) => Err(Error::not_finite(
                crate::error::Quantity::FramePose,
                self.frames()[f].name.clone(),
                "its placement overflowed",
            )),
            None => Ok(()),
        }
    }

    /// As [`Model::forward_kinematics`], without checking `q` or `data` (the
    /// caller's promise).
    #[inline]
    pub fn forward_kinematics_unchecked(&self, q: &[f64], data: &mut Data) {
        data.plan
            .forward_kinematics(self, q, &mut data.o_m_link, &mut data.o_m_frame);
    }

    /// Recomputes `data.o_m_frame` from `data.o_m_link`, frame by frame from the
    /// model (the reference path's frame step; the compiled plan has its own,
    /// faster one, which this one checks in the tests).
    pub fn update_frames(&self, data: &mut Data) {
        for (f, frame) in self.frames.iter().enumerate() {
            data.o_m_frame[f] = if frame.placement.is_identity() {
                data.o_m_link[frame.link]
            } else {
                data.o_m_link[frame.link] * frame.placement.value
            };
        }
    }

    /// `world_T_frame` of one frame, given by id or name (allocates a
    /// scratch; for loops, use [`Model::forward_kinematics`] with a reused
    /// [`Data`]).
    pub fn frame_pose(&self, q: &[f64], frame: impl IntoFrameId) -> Result<Pose> {
        let f = frame.into_frame_id(self)?;
        let mut data = self.data();
        self.link_poses(q, &mut data)?;
        let pose = data.frame(f)?;
        let frame = &self.frames[f.index()];
        if !pose.is_finite() {
            return Err(Error::not_finite(
                crate::error::Quantity::FramePose,
                frame.name.clone(),
                "its placement overflowed",
            ));
        }
        Ok(pose)
    }

    /// `a_T_b = (world_T_a)⁻¹ · world_T_b` at `q`: frame b's pose in frame
    /// a, each given by id or name (the one-call form of [`Data::relative_pose`]).
    ///
    /// ```
    /// let m = fwdkin::load("builtin:planar2r").unwrap();
    /// // At q2 = 90° the tool is 1 m along link 1's y axis, whatever q1.
    /// let p = m.relative_pose(&[0.4, std::f64::consts::FRAC_PI_2], "link1", "tool").unwrap();
    /// assert!(p.translation[0].abs() < 1e-12 && (p.translation[1] - 1.0).abs() < 1e-12);
    /// ```
    pub fn relative_pose(
        &self,
        q: &[f64],
        a: impl IntoFrameId,
        b: impl IntoFrameId,
    ) -> Result<Pose> {
        let a = a.into_frame_id(self)?;
        let b = b.into_frame_id(self)?;
        let mut data = self.data();
        self.link_poses(q, &mut data)?;
        data.relative_pose(a, b)
    }
}

/// Whether every entry of every pose is finite, in one branch-free pass
/// (`&=` of `is_finite`, no early exit, so it vectorises).
#[must_use]
pub fn all_finite(poses: &[Pose]) -> bool {
    let mut ok = true;
    for p in poses {
        for row in &p.rotation {
            ok &= row[0].is_finite() & row[1].is_finite() & row[2].is_finite();
        }
        let t = &p.translation;
        ok &= t[0].is_finite() & t[1].is_finite() & t[2].is_finite();
    }
    ok
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::elementary::ConstTransform;
    use crate::jacobian::{Jacobian, Reference};

    fn planar2r() -> Model {
        crate::load("builtin:planar2r").unwrap()
    }

    #[test]
    fn data_from_another_model_is_an_error() {
        // Once a panic (index out of bounds in the plan): a puma's Data in
        // a planar arm's checked entry points.
        let m = planar2r();
        let mut puma_data = crate::load("builtin:puma560").unwrap().data();
        let q = [0.1, 0.2];
        assert_eq!(
            m.forward_kinematics(&q, &mut puma_data),
            Err(Error::DataMismatch)
        );
        assert_eq!(m.link_poses(&q, &mut puma_data), Err(Error::DataMismatch));
        assert_eq!(
            m.forward_kinematics_reference(&q, &mut puma_data),
            Err(Error::DataMismatch)
        );
        let mut j = Jacobian::zeros(2);
        assert_eq!(
            m.jacobian_into(&q, "tool", Reference::WorldAligned, &mut puma_data, &mut j),
            Err(Error::DataMismatch)
        );
        assert!(m.joint_placements(&puma_data).is_err());
        // Even an equal model loaded again is another model.
        let mut twin_data = planar2r().data();
        assert_eq!(
            m.forward_kinematics(&q, &mut twin_data),
            Err(Error::DataMismatch)
        );
        // A clone is the same model.
        let mut data = m.data();
        assert!(m.clone().forward_kinematics(&q, &mut data).is_ok());
    }

    #[test]
    fn data_from_before_with_frame_is_an_error() {
        // Once a panic: the new frame had no slot in the old Data.
        let m = planar2r();
        let mut old = m.data();
        let x = ConstTransform::from_pose(Pose::trans(0.0, 0.0, 0.1));
        let m = m.with_frame("tcp", "link2", x).unwrap();
        assert_eq!(
            m.forward_kinematics(&[0.0, 0.0], &mut old),
            Err(Error::DataMismatch)
        );
        let mut data = m.data();
        m.forward_kinematics(&[0.0, 0.0], &mut data).unwrap();
        let tcp = m.frame_id("tcp").unwrap();
        assert_eq!(data.frame(tcp).unwrap().translation, [2.0, 0.0, 0.1]);
    }

    #[test]
    fn data_from_before_with_base_is_an_error_not_the_old_base() {
        // Once a wrong answer in waiting: the old plan folds in the old base.
        let m = planar2r();
        let mut old = m.data();
        let m = m.with_base(&ConstTransform::from_pose(Pose::trans(0.0, 0.0, 1.0)));
        assert_eq!(
            m.forward_kinematics(&[0.0, 0.0], &mut old),
            Err(Error::DataMismatch)
        );
        let tool = m.frame_id("tool").unwrap();
        assert_eq!(
            m.frame_pose(&[0.0, 0.0], tool).unwrap().translation,
            [2.0, 0.0, 1.0]
        );
    }

    #[test]
    fn frame_pose_with_a_frame_of_another_model_is_an_error() {
        // Once a panic (fk.rs: `self.frames[frame]` with a bad index).
        let m = planar2r();
        let puma = crate::load("builtin:puma560").unwrap();
        let far = puma.frame_ids().last().unwrap();
        assert!(far.index() >= m.frames().len());
        assert_eq!(
            m.frame_pose(&[0.0, 0.0], far),
            Err(Error::ForeignId {
                kind: "frame",
                index: far.index()
            })
        );
        let mut data = puma.data();
        puma.forward_kinematics(&[0.0; 6], &mut data).unwrap();
        let tool = m.frame_id("tool").unwrap();
        assert!(matches!(data.frame(tool), Err(Error::ForeignId { .. })));
        let link = m.link_id("link2").unwrap();
        assert!(matches!(data.link(link), Err(Error::ForeignId { .. })));
    }

    #[test]
    fn relative_pose_of_planar_2r_is_the_closed_form() {
        // Frame link1 sits at the elbow turned by q1; the tool is a2 = 1 m
        // from it along the direction q2: link1_T_tool = Rz(q2) · Trans(1, 0, 0)
        // in the plane, whatever q1 is.
        let m = planar2r();
        let (q1, q2) = (0.9f64, -0.6f64);
        let mut data = m.data();
        m.forward_kinematics(&[q1, q2], &mut data).unwrap();
        let (a, b) = (m.frame_id("link1").unwrap(), m.frame_id("link2").unwrap());
        let p = data.relative_pose(a, b).unwrap();
        assert!((p.translation[0] - q2.cos()).abs() < 1e-12, "{p:?}");
        assert!((p.translation[1] - q2.sin()).abs() < 1e-12, "{p:?}");
        assert!((p.rotation[0][0] - q2.cos()).abs() < 1e-12);
        // The one-call form agrees, and a frame in itself is the identity.
        let one = m.relative_pose(&[q1, q2], "link1", "link2").unwrap();
        assert!(one.max_abs_diff(&p) < 1e-15);
        assert!(
            data.relative_pose(b, b)
                .unwrap()
                .max_abs_diff(&Pose::IDENTITY)
                < 1e-15
        );
        // data.frame agrees with the fast path's o_m_frame bit for bit.
        assert_eq!(data.frame(b).unwrap(), data.o_m_frame[b.index()]);
    }
}
