//! A serial chain taken out of a [`Model`]: the joints from the root to one
//! end frame, with each joint's axis as a line in world coordinates at q = 0.
//!
//! Fixed joints are absorbed (only the world poses at q = 0 are kept); a
//! mimic, helical, floating or planar joint on the chain is an error that
//! names it. Joint offsets are part of the q = 0 geometry: the chain's joint
//! `j` moves by `(flip ? −q_j : q_j)` from where it is at q = 0.

use super::line::Line;
use crate::error::{Error, Result};
use crate::model::{JointType, Limits, Model};
use crate::pose::{Pose, Vec3};

/// One moving joint of a serial chain.
#[derive(Clone, Debug, PartialEq)]
pub struct ChainJoint {
    /// The joint's name in the model.
    pub name: String,
    /// Revolute, continuous or prismatic.
    pub joint_type: JointType,
    /// The axis in world coordinates at q = 0, pointing along the joint's own
    /// axis (the positive direction of its variable before `flip`). For a
    /// prismatic joint only the direction matters; the point is the joint
    /// frame's origin.
    pub axis: Line,
    /// `world_T_joint` at q = 0: the joint frame, before the joint's motion.
    pub o_m_joint: Pose,
    /// The axis in the joint frame (unit).
    pub local_axis: Vec3,
    /// Limits on the variable.
    pub limits: Option<Limits>,
    /// Whether the variable is negated.
    pub flip: bool,
}

impl ChainJoint {
    /// Whether the joint slides rather than turns.
    pub fn is_prismatic(&self) -> bool {
        self.joint_type == JointType::Prismatic
    }

    /// The axis direction the variable `q` turns or slides along
    /// (negated for a flipped joint).
    pub fn signed_direction(&self) -> Vec3 {
        let d = self.axis.direction;
        if self.flip {
            [-d[0], -d[1], -d[2]]
        } else {
            d
        }
    }
}

/// A serial chain: moving joints root first, and the end frame.
#[derive(Clone, Debug, PartialEq)]
pub struct SerialChain {
    /// The model's name.
    pub name: String,
    /// The end frame's name.
    pub end: String,
    /// The moving joints, root first.
    pub joints: Vec<ChainJoint>,
    /// `world_T_end` at q = 0.
    pub o_m_end: Pose,
}

impl SerialChain {
    /// The chain from the model's root to the frame `end` (a link's name for
    /// a URDF; `None`: the frame `tool` if there is one, else the one leaf link).
    ///
    /// ```
    /// let m = fwdkin::builtin::load("planar2r").unwrap();
    /// let chain = fwdkin::derive::SerialChain::extract(&m, None).unwrap();
    /// assert_eq!(chain.joints.len(), 2);
    /// assert_eq!(chain.o_m_end.translation, [2.0, 0.0, 0.0]);
    /// ```
    pub fn extract(model: &Model, end: Option<&str>) -> Result<SerialChain> {
        model.require_numeric()?;
        let end = match end {
            Some(e) => e.to_string(),
            None => default_end(model)?,
        };
        let frame = model.frame(&end)?;
        let zeros = model.neutral_q();
        let mut data = model.data();
        model.link_poses(&zeros, &mut data)?;
        let mut joints = Vec::new();
        for j in model.chain_slots(frame.link) {
            let joint = &model.joints()[j];
            if let Some(m) = joint.mimic {
                return Err(Error::unsupported(
                    format!("joint '{}' on the chain to '{end}'", joint.name),
                    format!(
                        "it mimics '{}': a DH, POE or ETS chain has one independent variable \
                         per joint, so a chain with a mimic joint cannot be converted",
                        model.joints()[m.joint].name
                    ),
                ));
            }
            match joint.joint_type {
                JointType::Fixed => continue,
                JointType::Revolute | JointType::Continuous | JointType::Prismatic => {}
                JointType::Helical { pitch } => {
                    return Err(Error::unsupported(
                        format!("joint '{}' on the chain to '{end}'", joint.name),
                        format!(
                            "it is helical (pitch {pitch}): a DH table cannot express a screw \
                             motion (rotation and translation by one variable)"
                        ),
                    ))
                }
                JointType::Ball | JointType::Free => {
                    return Err(Error::unsupported(
                        format!("joint '{}' on the chain to '{end}'", joint.name),
                        format!(
                            "it is a {} joint: a DH table (like POE and ETS chains here) has one \
                             variable per joint and no quaternion; replace it by three revolute \
                             joints to convert",
                            joint.joint_type.name()
                        ),
                    ))
                }
                t => {
                    return Err(Error::unsupported(
                        format!("joint '{}' on the chain to '{end}'", joint.name),
                        format!(
                            "it is {}: only revolute, continuous, prismatic and fixed joints \
                             form a serial chain",
                            t.name()
                        ),
                    ))
                }
            }
            let o_m_joint = data.o_m_link[joint.parent] * joint.origin.value;
            joints.push(ChainJoint {
                name: joint.name.clone(),
                joint_type: joint.joint_type,
                axis: Line::new(
                    o_m_joint.translation,
                    o_m_joint.transform_vector(joint.axis),
                ),
                o_m_joint,
                local_axis: joint.axis,
                limits: joint.limits,
                flip: joint.flip,
            });
        }
        if joints.is_empty() {
            return Err(Error::unsupported(
                format!("the chain to '{end}'"),
                "it has no moving joint",
            ));
        }
        Ok(SerialChain {
            name: model.name().to_string(),
            o_m_end: data.o_m_link[frame.link] * frame.placement.value,
            end,
            joints,
        })
    }
}

/// The end frame picked when none is named: `tool` if the model has it, else
/// its one leaf link reached through a moving joint (a ROS `base` link fixed
/// to the root is no end); several such leaves are an error listing them.
pub fn default_end(model: &Model) -> Result<String> {
    if model.frame("tool").is_ok() {
        return Ok("tool".into());
    }
    let leaves: Vec<usize> = model
        .leaf_slots()
        .into_iter()
        .filter(|&l| {
            model
                .chain_slots(l)
                .iter()
                .any(|&j| model.joints()[j].joint_type != JointType::Fixed)
        })
        .collect();
    match leaves.as_slice() {
        [l] => Ok(model.links()[*l].name.clone()),
        [] => Err(Error::unsupported(
            format!("model '{}'", model.name()),
            "it has no moving joint to convert",
        )),
        _ => Err(Error::unsupported(
            format!("model '{}'", model.name()),
            format!(
                "it branches into several end links ({}); name the chain's end frame",
                leaves
                    .iter()
                    .map(|&l| model.links()[l].name.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::elementary::ConstTransform;
    use crate::model::{JointSpec, ModelBuilder};

    fn tree(second: JointType) -> ModelBuilder {
        let mut b = ModelBuilder::new("t");
        // A chain base -> a -> b -> c through j1, j2, j3.
        let links = ["base", "a", "b", "c"];
        for l in links {
            b.add_named_link(l);
        }
        let joints = [
            (
                JointType::Revolute,
                Pose::trans(0.0, 0.0, 0.5),
                [0.0, 0.0, 1.0],
            ),
            (
                second,
                Pose::trans(1.0, 0.0, 0.0) * Pose::rot_x(0.3),
                [0.0, 1.0, 0.0],
            ),
            (
                JointType::Revolute,
                Pose::trans(0.0, 1.0, 0.0),
                [1.0, 0.0, 0.0],
            ),
        ];
        for (i, (t, origin, axis)) in joints.into_iter().enumerate() {
            let origin = ConstTransform::from_pose(origin);
            b.add_joint(
                JointSpec::of_type(format!("j{}", i + 1), t)
                    .between(links[i], links[i + 1])
                    .origin(origin)
                    .axis(axis),
            );
        }
        b
    }

    #[test]
    fn fixed_joints_are_absorbed_into_world_poses() {
        let m = tree(JointType::Fixed).build().unwrap();
        let c = SerialChain::extract(&m, None).unwrap();
        assert_eq!(c.end, "c");
        let names: Vec<&str> = c.joints.iter().map(|j| j.name.as_str()).collect();
        assert_eq!(names, ["j1", "j3"]);
        let want = Pose::trans(0.0, 0.0, 0.5) * Pose::trans(1.0, 0.0, 0.0) * Pose::rot_x(0.3);
        let p = want.transform_point([0.0, 1.0, 0.0]);
        for (got, want) in c.joints[1].axis.point.iter().zip(p) {
            assert!((got - want).abs() < 1e-15);
        }
    }

    #[test]
    fn mimic_and_helical_joints_on_the_chain_are_errors() {
        let mut b = tree(JointType::Revolute);
        let mut j = JointSpec::of_type("j4", JointType::Revolute)
            .between("c", "d")
            .origin(ConstTransform::identity())
            .axis([0.0, 0.0, 1.0]);
        j.mimic = Some(("j1".into(), 1.0, 0.0));
        b.add_named_link("d").add_joint(j);
        let m = b.build().unwrap();
        let e = SerialChain::extract(&m, Some("d")).unwrap_err().to_string();
        assert!(e.contains("'j4'") && e.contains("mimics 'j1'"), "{e}");
        // The chain to c does not contain the mimic.
        assert_eq!(SerialChain::extract(&m, Some("c")).unwrap().joints.len(), 3);

        let m = tree(JointType::Helical { pitch: 0.01 }).build().unwrap();
        let e = SerialChain::extract(&m, None).unwrap_err().to_string();
        assert!(e.contains("'j2'") && e.contains("helical"), "{e}");
        assert!(e.contains("DH table cannot express a screw motion"), "{e}");
        let m = tree(JointType::Planar).build().unwrap();
        let e = SerialChain::extract(&m, None).unwrap_err().to_string();
        assert!(e.contains("'j2'") && e.contains("is planar"), "{e}");
    }

    #[test]
    fn symbolic_models_need_values_first() {
        use crate::frontend::dh::{Convention, DhRow, DhTable};
        let mut t = DhTable::new(
            "s",
            Convention::Standard,
            vec![DhRow::revolute(0.0, 1.0, 0.0)],
        );
        t.rows[0].a = crate::expr::Expr::param("l1");
        let m = t.to_model().unwrap();
        let e = SerialChain::extract(&m, None).unwrap_err().to_string();
        assert!(e.contains("l1"), "{e}");
    }

    #[test]
    fn several_leaves_need_a_named_end() {
        let mut b = tree(JointType::Revolute);
        b.add_named_link("other").add_joint(
            JointSpec::of_type("j5", JointType::Revolute)
                .between("a", "other")
                .origin(ConstTransform::identity())
                .axis([0.0, 0.0, 1.0]),
        );
        let m = b.build().unwrap();
        let e = SerialChain::extract(&m, None).unwrap_err().to_string();
        assert!(e.contains("c, other"), "{e}");
        let e = SerialChain::extract(&m, Some("nope"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("unknown frame 'nope'"), "{e}");
    }
}
