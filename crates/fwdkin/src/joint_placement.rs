//! Where every joint is in the world at a configuration, and relative poses
//! `a_T_b` between two frames: what a viewer draws (joint axes as arrows or
//! rails, a skeleton between joint origins) and reads out ("pose of b
//! relative to a").
//!
//! ```
//! let model = fwdkin::load("builtin:planar2r").unwrap();
//! let mut data = model.data();
//! model.forward_kinematics(&[0.5, 0.0], &mut data).unwrap();
//! let joints = model.joint_placements(&data).unwrap();
//! // The second joint sits at the end of the 1 m first link.
//! let p = joints[1].world_T_joint.translation;
//! assert!((p[0] - 0.5f64.cos()).abs() < 1e-12 && (p[1] - 0.5f64.sin()).abs() < 1e-12);
//! let q2 = model.joint_id("q2").unwrap();
//! assert_eq!(model.joint_placement(&data, q2).unwrap(), joints[1]);
//! ```
//!
//! This module is the one implementation of a joint's world placement and
//! axis (the Jacobian, the analysis and the CLI's plots call it) and of
//! `a_T_b` ([`relative_pose`]).

use crate::error::Result;
use crate::fk::Data;
use crate::ids::JointId;
use crate::model::{Joint, JointType, Model};
use crate::pose::{Pose, Vec3};

/// One joint's placement in the world at the configuration of a [`Data`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[allow(non_snake_case)] // poses are named by their frames: world_T_joint
pub struct JointPlacement {
    /// `world_T_joint`: the joint frame before the joint's own motion
    /// (`world_T_parent_link · parent_T_joint`).
    pub world_T_joint: Pose,
    /// The joint's unit axis in world coordinates (`None` for fixed and
    /// floating joints, which have none).
    pub world_axis: Option<Vec3>,
}

impl JointPlacement {
    /// The placement of `joint` from the link poses `o_m_link` of its model
    /// (the unchecked form, for loops that already hold a checked `Data`).
    #[inline]
    #[must_use]
    pub fn of(joint: &Joint, o_m_link: &[Pose]) -> JointPlacement {
        let world_t_joint = o_m_link[joint.parent] * joint.origin.value;
        let world_axis = match joint.joint_type {
            // A ball or free joint turns about no single axis.
            JointType::Fixed | JointType::Floating | JointType::Ball | JointType::Free => None,
            _ => Some(world_t_joint.transform_vector(joint.axis)),
        };
        JointPlacement {
            world_T_joint: world_t_joint,
            world_axis,
        }
    }
}

impl Model {
    /// One joint's [`JointPlacement`] at the configuration of `data` (filled
    /// by [`Model::forward_kinematics`] or [`Model::link_poses`]). A `data`
    /// or joint id of another model is an error.
    pub fn joint_placement(&self, data: &Data, joint: JointId) -> Result<JointPlacement> {
        self.check_data(data)?;
        let j = self.joint_slot(joint)?;
        Ok(JointPlacement::of(&self.joints()[j], &data.o_m_link))
    }

    /// Every joint's [`JointPlacement`], in the model's joint order, at the
    /// configuration of `data`.
    pub fn joint_placements(&self, data: &Data) -> Result<Vec<JointPlacement>> {
        self.check_data(data)?;
        Ok(self
            .joints()
            .iter()
            .map(|joint| JointPlacement::of(joint, &data.o_m_link))
            .collect())
    }
}

/// `a_T_b = (world_T_a)⁻¹ · world_T_b`: frame b's pose expressed in frame a.
#[allow(non_snake_case)]
#[inline]
#[must_use]
pub fn relative_pose(world_T_a: &Pose, world_T_b: &Pose) -> Pose {
    world_T_a.inverse() * *world_T_b
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn planar2r_joint_origins_follow_the_closed_form() {
        // Siciliano's planar 2R, a1 = a2 = 1: joint 2 at (cos q1, sin q1, 0), axes along z.
        let model = crate::load("builtin:planar2r").unwrap();
        let mut data = model.data();
        let (q1, q2) = (0.7, -1.1);
        model.forward_kinematics(&[q1, q2], &mut data).unwrap();
        let j = model.joint_placements(&data).unwrap();
        assert_eq!(j.len(), 2);
        let p0 = j[0].world_T_joint.translation;
        let p1 = j[1].world_T_joint.translation;
        assert!(p0.iter().all(|v| v.abs() < 1e-12), "{p0:?}");
        assert!((p1[0] - q1.cos()).abs() < 1e-12 && (p1[1] - q1.sin()).abs() < 1e-12);
        for jp in &j {
            let a = jp.world_axis.unwrap();
            assert!(a[0].abs() < 1e-12 && a[1].abs() < 1e-12 && (a[2].abs() - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn urdf_axis_is_rotated_into_the_world() {
        // A joint whose origin turns about z by 90°: its local x axis points along world y.
        let urdf = r#"<robot name="r"><link name="a"/><link name="b"/>
          <joint name="j" type="revolute"><parent link="a"/><child link="b"/>
            <origin xyz="1 2 3" rpy="0 0 1.5707963267948966"/><axis xyz="1 0 0"/>
            <limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>"#;
        let model = crate::frontend::urdf::load_str(urdf, None).unwrap();
        let mut data = model.data();
        model.forward_kinematics(&[0.3], &mut data).unwrap();
        let j = model.joint_placements(&data).unwrap();
        assert_eq!(j[0].world_T_joint.translation, [1.0, 2.0, 3.0]);
        let other = model
            .clone()
            .with_base(&crate::elementary::ConstTransform::from_pose(
                Pose::IDENTITY,
            ));
        assert!(other.joint_placements(&data).is_err());
        let a = j[0].world_axis.unwrap();
        assert!(a[0].abs() < 1e-12 && (a[1] - 1.0).abs() < 1e-12 && a[2].abs() < 1e-12);
    }

    #[test]
    fn relative_pose_of_a_frame_in_itself_is_identity_and_inverts() {
        let a = Pose::trans(1.0, 0.0, 0.0) * Pose::rot_z(0.4);
        let b = Pose::trans(0.0, 2.0, 0.5) * Pose::rot_x(-0.2);
        assert!(relative_pose(&a, &a).max_abs_diff(&Pose::IDENTITY) < 1e-15);
        let a_t_b = relative_pose(&a, &b);
        // world_T_a · a_T_b = world_T_b
        assert!((a * a_t_b).max_abs_diff(&b) < 1e-15);
        assert!((a_t_b * relative_pose(&b, &a)).max_abs_diff(&Pose::IDENTITY) < 1e-15);
    }
}
