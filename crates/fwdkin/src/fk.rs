//! Forward kinematics: the pose of every link and frame for joint values `q`.
//!
//! The model is immutable; one computation writes a [`Data`] (Pinocchio's
//! model/data split), so the hot path allocates nothing and threads share a
//! model, each with its own `Data`.

use crate::error::{Error, Result};
use crate::model::Model;
use crate::pose::Pose;

/// Scratch space and results of one forward-kinematics computation.
#[derive(Clone, Debug)]
pub struct Data {
    /// `world_T_link` for every link, in the model's link order.
    pub o_m_link: Vec<Pose>,
    /// `world_T_frame` for every frame, in the model's frame order.
    pub o_m_frame: Vec<Pose>,
    /// Each joint's first variable, mimics resolved (before flip and offset);
    /// filled by the reference path ([`Model::link_poses_reference_unchecked`]).
    pub joint_values: Vec<f64>,
}

impl Data {
    /// Scratch space sized for `model`.
    pub fn new(model: &Model) -> Data {
        Data {
            o_m_link: vec![Pose::IDENTITY; model.links().len()],
            o_m_frame: vec![Pose::IDENTITY; model.frames().len()],
            joint_values: vec![0.0; model.joints().len()],
        }
    }
}

impl Model {
    /// Scratch space for this model's computations.
    pub fn data(&self) -> Data {
        Data::new(self)
    }

    /// Computes `world_T_link` of every link (into `data.o_m_link`), checking `q`.
    /// A pose that is not finite (an overflow) is an error naming the joint.
    pub fn link_poses(&self, q: &[f64], data: &mut Data) -> Result<()> {
        self.require_numeric()?;
        self.check_q(q)?;
        self.link_poses_unchecked(q, data);
        self.check_finite_links(q, &data.o_m_link)
    }

    /// An error for the first link whose pose is not finite, naming the
    /// joint that moved it there and its value; `Ok` when all are finite.
    /// One branch-free pass over the poses: the checked entry points pay
    /// it, the `_unchecked` ones do not.
    pub fn check_finite_links(&self, q: &[f64], o_m_link: &[Pose]) -> Result<()> {
        if self.plan.surely_finite(q) || all_finite(o_m_link) {
            return Ok(());
        }
        let Some(l) = o_m_link.iter().position(|p| !p.is_finite()) else {
            return Ok(());
        };
        let link = &self.links()[l];
        let Some(j) = link.parent_joint else {
            return Err(Error::NotFinite("the base transform is not finite".into()));
        };
        let joint = &self.joints()[j];
        let mut values = vec![0.0; self.joints().len()];
        self.joint_values(q, &mut values);
        Err(Error::NotFinite(format!(
            "the pose of link '{}' is not finite: it overflowed at joint '{}' (value {}{})",
            link.name,
            joint.name,
            crate::error::number(values[j]),
            if joint.mimic.is_some() {
                ", from its mimic multiplier"
            } else {
                ""
            }
        )))
    }

    /// As [`Model::link_poses`], without checking `q` (length and finiteness
    /// are the caller's promise; a short `q` panics). Runs the compiled
    /// [`crate::plan::Plan`]: no allocation, no tree walk.
    #[inline]
    pub fn link_poses_unchecked(&self, q: &[f64], data: &mut Data) {
        self.plan.link_poses(self, q, &mut data.o_m_link);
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
        self.require_numeric()?;
        self.check_q(q)?;
        self.link_poses_reference_unchecked(q, data);
        self.check_finite_links(q, &data.o_m_link)?;
        self.update_frames(data);
        self.check_finite_frames(&data.o_m_frame)
    }

    /// Computes every link and every frame (`data.o_m_frame`), checking `q`.
    ///
    /// ```
    /// let model = fwdkin::builtin::load("planar2r").unwrap();
    /// let mut data = model.data();
    /// model.forward_kinematics(&[0.0, 0.0], &mut data).unwrap();
    /// let tool = model.frame_index("tool").unwrap();
    /// assert!((data.o_m_frame[tool].translation[0] - 2.0).abs() < 1e-12);
    /// ```
    ///
    /// A pose that is not finite (an overflow) is an error naming the joint.
    pub fn forward_kinematics(&self, q: &[f64], data: &mut Data) -> Result<()> {
        self.require_numeric()?;
        self.check_q(q)?;
        self.forward_kinematics_unchecked(q, data);
        if self.plan.surely_finite(q) {
            return Ok(());
        }
        self.check_finite_links(q, &data.o_m_link)?;
        self.check_finite_frames(&data.o_m_frame)
    }

    /// An error for the first frame whose pose is not finite (its placement
    /// overflowed); `Ok` when all are finite.
    pub fn check_finite_frames(&self, o_m_frame: &[Pose]) -> Result<()> {
        if all_finite(o_m_frame) {
            return Ok(());
        }
        match o_m_frame.iter().position(|p| !p.is_finite()) {
            Some(f) => Err(Error::NotFinite(format!(
                "the pose of frame '{}' is not finite: its placement overflowed",
                self.frames()[f].name
            ))),
            None => Ok(()),
        }
    }

    /// As [`Model::forward_kinematics`], without checking `q` (the caller's promise).
    #[inline]
    pub fn forward_kinematics_unchecked(&self, q: &[f64], data: &mut Data) {
        self.plan.link_poses(self, q, &mut data.o_m_link);
        self.plan.frame_poses(&data.o_m_link, &mut data.o_m_frame);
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

    /// `world_T_frame` of one frame (allocates a `Data`; for loops, use
    /// [`Model::forward_kinematics`] with a reused `Data`).
    pub fn frame_pose(&self, q: &[f64], frame: usize) -> Result<Pose> {
        let mut data = self.data();
        self.link_poses(q, &mut data)?;
        let f = &self.frames[frame];
        let pose = data.o_m_link[f.link] * f.placement.value;
        self.check_finite_frames(std::slice::from_ref(&pose))
            .map_err(|_| {
                Error::NotFinite(format!(
                    "the pose of frame '{}' is not finite: its placement overflowed",
                    f.name
                ))
            })?;
        Ok(pose)
    }

    /// `world_T_frame` of the frame called `name`.
    pub fn frame_pose_by_name(&self, q: &[f64], name: &str) -> Result<Pose> {
        let f = self.frame_index(name)?;
        self.frame_pose(q, f)
    }
}

/// Whether every entry of every pose is finite, in one branch-free pass
/// (`&=` of `is_finite`, no early exit, so it vectorises).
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
