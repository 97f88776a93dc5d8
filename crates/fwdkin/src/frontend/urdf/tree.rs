//! The build into a [`Model`]: the builder checks the tree, the numbers and
//! the mimics and names the elements at fault by their position; each of its
//! typed errors is placed here at the element's place in the file
//! (`robot.urdf:41:9`), with what the file adds to it (the line of the first
//! of two duplicates, the closest existing name).

use super::read::{JointPlaces, RawRobot, Source};
use crate::error::{Error, JointEnd, ModelError, Result};
use crate::model::{Model, ModelBuilder};

/// Where each link and joint is: byte offsets, by the position the builder
/// received it in.
struct Places {
    robot: usize,
    links: Vec<usize>,
    joints: Vec<JointPlaces>,
}

/// Builds the model; every problem the builder finds is reported at its
/// element (in check mode, all of them). The links and joints move into the
/// builder and on into the model (no copy); only their places stay here.
pub(super) fn build(src: &Source, robot: RawRobot) -> Result<Model> {
    let places = Places {
        robot: robot.at,
        links: robot.link_at,
        joints: robot.joint_at,
    };
    let b = ModelBuilder::from_parts(robot.name, robot.links, robot.joints);
    // The build's own unlocated copy of the first problem: in check mode it
    // is recorded (located) already; when loading, the reporter stopped the
    // build with the located one.
    let first = |e: Error| match e {
        Error::Model { location: None, .. } if src.collected.is_some() => src
            .collected
            .as_ref()
            .and_then(|c| c.borrow().first().cloned())
            .unwrap_or(e),
        other => other,
    };
    let checked = b
        .check_reporting(&mut |e| match locate(src, Some(&b), &places, e) {
            Some(e) => src.report(e),
            None => Ok(()),
        })
        .map_err(first)?;
    match b.assemble(checked) {
        // A problem of the later passes, which stop at it: placed here.
        Err(Error::Model {
            location: None,
            error,
        }) => {
            let unlocated = Error::model((*error).clone());
            if let Some(e) = locate(src, None, &places, *error) {
                src.report(e)?;
            }
            Err(first(unlocated))
        }
        other => other,
    }
}

/// The builder's error `e` at its element, in the file's words; `None` for
/// one that is no problem of its own (a consequence of one reported already).
/// `b` is the builder while it checks (its names give the did-you-means);
/// `None` once its links and joints have moved into the model.
fn locate(src: &Source, b: Option<&ModelBuilder>, places: &Places, e: ModelError) -> Option<Error> {
    let line = |at: usize| src.location(at).line;
    let joint = |i: usize| &places.joints[i];
    let (at, note) = match &e {
        ModelError::DuplicateLink { first, second, .. } => (
            places.links[*second],
            format!(" (first defined on line {})", line(places.links[*first])),
        ),
        ModelError::DuplicateJoint { first, second, .. } => (
            joint(*second).at,
            format!(" (first defined on line {})", line(joint(*first).at)),
        ),
        ModelError::MissingLink {
            joint: j,
            end,
            link,
        } => {
            let at = match end {
                JointEnd::Parent => joint(j.index).parent,
                JointEnd::Child => joint(j.index).child,
            };
            let names = b.iter().flat_map(|b| b.links()).map(|l| l.name.as_str());
            (at, did_you_mean(link, names))
        }
        ModelError::ChildOfTwoJoints { first, second, .. } => (
            joint(second.index).child,
            format!(" (the first on line {})", line(joint(first.index).at)),
        ),
        ModelError::Cycle { joints, .. } => (
            joints
                .iter()
                .map(|j| joint(j.index).at)
                .max()
                .unwrap_or(places.robot),
            "; a URDF must be a tree".to_string(),
        ),
        // A joint left out (check mode) makes its child a second root.
        ModelError::SeveralRoots { .. } if src.left_out => return None,
        ModelError::SeveralRoots { links } => (
            links.get(1).map_or(places.robot, |l| places.links[l.index]),
            "; a URDF has exactly one".to_string(),
        ),
        ModelError::MimicOfUnknown { joint: j, follows } => {
            let names = b.iter().flat_map(|b| b.joints()).map(|j| j.name.as_str());
            (joint(j.index).mimic, did_you_mean(follows, names))
        }
        // A joint whose type could not be read is built as a fixed joint:
        // its mimics are no second problem.
        ModelError::MimicOfMultiDof { follows, .. } if src.untyped_joints.contains(follows) => {
            return None
        }
        ModelError::MimicOfMultiDof { joint: j, .. }
        | ModelError::MimicByMultiDof { joint: j, .. }
        | ModelError::MimicOverflow { joint: j, .. }
        | ModelError::MimicRangeOverflow { joint: j, .. } => (joint(j.index).mimic, String::new()),
        ModelError::MimicCycle { joints } => (
            joints
                .first()
                .map_or(places.robot, |j| joint(j.index).mimic),
            String::new(),
        ),
        ModelError::ZeroAxis { joint: j } => {
            let xyz = b.map(|b| b.joints()[j.index].axis);
            (
                joint(j.index).axis,
                xyz.map(|xyz| {
                    format!(
                        " (<axis xyz=\"{}\"/>)",
                        xyz.map(crate::error::number).join(" ")
                    )
                })
                .unwrap_or_default(),
            )
        }
        ModelError::BadLimits {
            joint: j,
            lower,
            upper,
        } => (
            joint(j.index).limit,
            if lower > upper {
                " (lower is above upper)".to_string()
            } else {
                String::new()
            },
        ),
        ModelError::LimitsTooWide { joint: j, .. } => (joint(j.index).limit, String::new()),
        other => (
            other.joint().map_or(places.robot, |j| joint(j.index).at),
            String::new(),
        ),
    };
    let e = if note.is_empty() { e } else { e.noted(note) };
    Some(located(src, at, e))
}

/// `e` at byte `at` of the source.
fn located(src: &Source, at: usize, error: ModelError) -> Error {
    Error::Model {
        location: Some(src.location(at)),
        error: Box::new(error),
    }
}

/// ` (did you mean 'NAME'?)` for the closest of `known`, or nothing.
fn did_you_mean<'a>(name: &str, known: impl Iterator<Item = &'a str>) -> String {
    let known: Vec<&str> = known.collect();
    crate::frontend::xacro::suggest(name, known.iter())
        .map(|s| format!(" (did you mean '{s}'?)"))
        .unwrap_or_default()
}
