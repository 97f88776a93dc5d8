//! The build into a [`Model`]: the builder checks the tree and the mimics
//! and names the elements at fault; each of its errors is placed here at the
//! element's place in the file (`robot.urdf:41:9`), in URDF's words.

use super::read::{RawRobot, Source};
use crate::error::{ModelError, Result};
use crate::model::{Model, ModelBuilder};

/// Builds the model; every problem the builder finds is reported at its
/// element (in check mode, all of them).
pub(super) fn build(src: &Source, robot: RawRobot) -> Result<Model> {
    let link_names: Vec<&str> = robot.links.iter().map(|l| l.link.name.as_str()).collect();
    let joint_names: Vec<&str> = robot.joints.iter().map(|j| j.spec.name.as_str()).collect();
    let mut b = ModelBuilder::new(robot.name.clone());
    for l in &robot.links {
        b.add_link(l.link.clone(), true);
    }
    for js in &robot.joints {
        b.add_joint(js.spec.clone());
    }
    // A joint left out for an error of its own may name missing links too.
    let known_links: std::collections::HashSet<&str> = link_names.iter().copied().collect();
    for (joint, which, link, at) in &src.dropped_joint_links {
        if !known_links.contains(link.as_str()) {
            src.report(src.error(
                *at,
                format!(
                    "joint '{joint}': {which} link '{link}' does not exist{}",
                    did_you_mean(link, link_names.iter())
                ),
            ))?;
        }
    }
    // In check mode, a joint left out for an error of its own would make its
    // child look like a second root: the roots are checked only on a whole tree.
    let whole = src.collected.as_ref().is_none_or(|c| c.borrow().is_empty());
    let line = |at: usize| src.location(at).line;
    let built = b.build_reporting(&mut |e| {
        let (at, message) = match &e {
            ModelError::DuplicateLink {
                name,
                first,
                second,
            } => (
                robot.links[*second].at,
                format!(
                    "duplicate link name '{name}' (first defined on line {})",
                    line(robot.links[*first].at)
                ),
            ),
            ModelError::DuplicateJoint {
                name,
                first,
                second,
            } => (
                robot.joints[*second].at,
                format!(
                    "duplicate joint name '{name}' (first defined on line {})",
                    line(robot.joints[*first].at)
                ),
            ),
            ModelError::MissingLink { joint, end, link } => {
                let j = &robot.joints[joint.index];
                let at = match end {
                    crate::error::JointEnd::Parent => j.parent_at,
                    crate::error::JointEnd::Child => j.child_at,
                };
                (at, format!("{e}{}", did_you_mean(link, link_names.iter())))
            }
            ModelError::ChildOfTwoJoints {
                link,
                first,
                second,
            } => (
                robot.joints[second.index].child_at,
                format!(
                    "link '{link}' is the child of two joints, '{first}' (line {}) and '{second}'",
                    line(robot.joints[first.index].at)
                ),
            ),
            ModelError::Cycle { joints, .. } => (
                joints
                    .iter()
                    .map(|j| robot.joints[j.index].at)
                    .max()
                    .unwrap_or(robot.at),
                format!("{e}; a URDF must be a tree"),
            ),
            ModelError::SeveralRoots { .. } if !whole => return Ok(()),
            ModelError::SeveralRoots { links } => (
                links.get(1).map_or(robot.at, |l| robot.links[l.index].at),
                format!("{e}; a URDF has exactly one"),
            ),
            ModelError::MimicOfUnknown { follows, .. } if src.dropped_joints.contains(follows) => {
                return Ok(()); // already reported
            }
            ModelError::MimicOfUnknown { joint, follows } => (
                robot.joints[joint.index].mimic_at,
                format!("{e}{}", did_you_mean(follows, joint_names.iter())),
            ),
            ModelError::MimicOfMultiDof { joint, .. }
            | ModelError::MimicByMultiDof { joint, .. }
            | ModelError::MimicOverflow { joint, .. }
            | ModelError::MimicRangeOverflow { joint, .. } => {
                (robot.joints[joint.index].mimic_at, e.to_string())
            }
            ModelError::MimicCycle { joints } => (
                joints
                    .first()
                    .map_or(robot.at, |j| robot.joints[j.index].mimic_at),
                e.to_string(),
            ),
            other => (
                other.joint().map_or(robot.at, |j| robot.joints[j.index].at),
                other.to_string(),
            ),
        };
        src.report(src.error(at, message))
    });
    // In check mode, stop here when anything was wrong: the tree is not whole.
    if let Some(first) = src
        .collected
        .as_ref()
        .and_then(|c| c.borrow().first().cloned())
    {
        return Err(first);
    }
    built
}

/// ` (did you mean 'NAME'?)` for the closest of `known`, or nothing.
fn did_you_mean<'a>(name: &str, known: impl Iterator<Item = &'a &'a str>) -> String {
    crate::frontend::xacro::suggest(name, known)
        .map(|s| format!(" (did you mean '{s}'?)"))
        .unwrap_or_default()
}
