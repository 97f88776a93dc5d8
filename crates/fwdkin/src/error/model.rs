//! What can be wrong with a model: the builder's findings, typed, each naming
//! the links, joints and frames at fault, so that a front end can point at
//! their place in its own source (see [`crate::Error::Model`]).

use super::number;
use crate::model::JointType;
use std::fmt;

/// An element as a front end declared it to the [`crate::model::ModelBuilder`]:
/// its position among the elements of its kind in the order they were added
/// (0-based), and its name. Front ends map the position back to the element's
/// place in their source.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Decl {
    /// Position in the order the builder received links (or joints).
    pub index: usize,
    /// The name.
    pub name: String,
}

impl Decl {
    /// A declared element.
    pub fn new(index: usize, name: impl Into<String>) -> Decl {
        Decl {
            index,
            name: name.into(),
        }
    }
}

impl fmt::Display for Decl {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name)
    }
}

/// Which end of a joint.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointEnd {
    /// The parent link.
    Parent,
    /// The child link.
    Child,
}

impl JointEnd {
    /// `parent` or `child`.
    pub fn name(self) -> &'static str {
        match self {
            JointEnd::Parent => "parent",
            JointEnd::Child => "child",
        }
    }
}

/// What a non-finite number belongs to.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Subject {
    /// A joint.
    Joint(Decl),
    /// A named frame.
    Frame(String),
    /// The model as a whole (its base transform).
    Model,
    /// A part of a description (e.g. `screw` for a screw chain's home pose).
    Description(&'static str),
}

impl fmt::Display for Subject {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Subject::Joint(j) => write!(f, "joint '{j}': "),
            Subject::Frame(n) => write!(f, "frame '{n}': "),
            Subject::Model => Ok(()),
            Subject::Description(d) => write!(f, "{d}: "),
        }
    }
}

/// Why an axis of a description (POE, screw) is refused.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AxisProblem {
    /// A component is NaN or infinite.
    NotFinite,
    /// All components (near) zero.
    Zero,
    /// Not of unit length.
    NotUnit {
        /// Its length.
        length: f64,
    },
    /// A screw axis with ω = 0 whose v is not a unit vector.
    PrismaticNotUnit {
        /// |v|.
        length: f64,
    },
    /// A screw axis whose ω is neither zero nor a unit vector.
    AngularNotUnit {
        /// |ω|.
        length: f64,
    },
}

/// Everything the [`crate::model::ModelBuilder`] (and the model's own
/// additions: frames, aliases, configurations) and the description front ends
/// refuse. Each names the elements at fault; [`crate::Error::Model`] adds
/// the source location where a front end knows it.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum ModelError {
    /// No links at all.
    NoLinks,
    /// Two links with one name.
    DuplicateLink {
        /// The name.
        name: String,
        /// Position of the first link with it.
        first: usize,
        /// Position of the second.
        second: usize,
    },
    /// Two joints with one name.
    DuplicateJoint {
        /// The name.
        name: String,
        /// Position of the first joint with it.
        first: usize,
        /// Position of the second.
        second: usize,
    },
    /// Two frames with one name.
    DuplicateFrame {
        /// The name.
        name: String,
    },
    /// A joint's parent or child link that does not exist.
    MissingLink {
        /// The joint.
        joint: Decl,
        /// Which end.
        end: JointEnd,
        /// The link name it gives.
        link: String,
    },
    /// A link that is the child of two joints.
    ChildOfTwoJoints {
        /// The link.
        link: String,
        /// The first joint that has it as child.
        first: Decl,
        /// The second.
        second: Decl,
    },
    /// Joints that form a cycle: each joint's child is the next one's parent.
    Cycle {
        /// The joints, parent to child.
        joints: Vec<Decl>,
        /// Their links, parent to child, the first repeated at the end.
        links: Vec<String>,
    },
    /// More than one link that is no joint's child.
    SeveralRoots {
        /// The root links.
        links: Vec<Decl>,
    },
    /// A number that is NaN or infinite.
    NotFinite {
        /// What it belongs to.
        subject: Subject,
        /// Which number (`origin`, `offset`, `axis`, ...).
        what: &'static str,
    },
    /// Limits that are not an interval (`lower > upper`, or not finite).
    BadLimits {
        /// The joint.
        joint: Decl,
        /// Lower limit as given.
        lower: f64,
        /// Upper limit as given.
        upper: f64,
    },
    /// Limits whose width `upper − lower` overflows f64: no range can be
    /// sampled or measured over them (each end is finite).
    LimitsTooWide {
        /// The joint.
        joint: Decl,
        /// Lower limit.
        lower: f64,
        /// Upper limit.
        upper: f64,
    },
    /// A moving joint with a zero axis.
    ZeroAxis {
        /// The joint.
        joint: Decl,
    },
    /// A mimic of a joint that does not exist.
    MimicOfUnknown {
        /// The mimic joint.
        joint: Decl,
        /// The name it follows.
        follows: String,
    },
    /// A mimic of a joint without exactly one variable.
    MimicOfMultiDof {
        /// The mimic joint.
        joint: Decl,
        /// The joint it follows.
        follows: String,
        /// That joint's type.
        follows_type: JointType,
    },
    /// A joint without exactly one variable that mimics another.
    MimicByMultiDof {
        /// The joint.
        joint: Decl,
        /// Its type.
        joint_type: JointType,
    },
    /// Mimic joints that follow each other round.
    MimicCycle {
        /// The joints, each following the next (the last follows the first).
        joints: Vec<Decl>,
    },
    /// A composed mimic chain `a·q + b` whose product or offset overflows.
    MimicOverflow {
        /// The joint at the end of the chain.
        joint: Decl,
        /// The chain's joints, from `joint` to the joint with the variable.
        chain: Vec<String>,
        /// The multipliers along the chain.
        multipliers: Vec<f64>,
        /// Their product.
        product: f64,
        /// The composed offset.
        offset: f64,
    },
    /// A mimic joint whose value within the followed joint's limits overflows.
    MimicRangeOverflow {
        /// The mimic joint.
        joint: Decl,
        /// The joint with the variable.
        follows: String,
        /// The composed multiplier.
        multiplier: f64,
        /// That joint's lower limit.
        lower: f64,
        /// Its upper limit.
        upper: f64,
    },
    /// Origins (and prismatic travel) that add up past the range of f64.
    ReachOverflow {
        /// The joint where it overflows.
        joint: Decl,
        /// Its origin's distance from its parent.
        origin: f64,
        /// Its prismatic travel (0 for others).
        travel: f64,
        /// Its child link.
        link: String,
        /// The bound on the parent's distance from the world origin.
        before: f64,
    },
    /// A frame placed past the range of f64.
    FrameReachOverflow {
        /// The frame.
        frame: String,
    },
    /// A frame on a link that does not exist.
    UnknownFrameLink {
        /// The frame.
        frame: String,
        /// The link named.
        link: String,
    },
    /// A frame whose parent is neither a frame nor a link.
    UnknownFrameParent {
        /// The frame.
        frame: String,
        /// The parent named.
        parent: String,
        /// The frames and links the model has.
        known: Vec<String>,
    },
    /// A frame alias that is another frame's name.
    AliasTaken {
        /// The alias.
        alias: String,
    },
    /// A joint (or mimic joint) with the name of a variable that another
    /// joint generates (`float/x`).
    VariableNameClash {
        /// The joint whose own name clashes.
        joint: String,
        /// The variable.
        variable: String,
        /// The type of the joint that owns the variable.
        owner_type: JointType,
        /// The joint that owns it.
        owner: String,
        /// Whether `joint` is a mimic joint.
        mimic: bool,
    },
    /// A named configuration that does not fit the model.
    Configuration {
        /// The configuration.
        name: String,
        /// Why.
        reason: Box<crate::Error>,
    },
    /// A description with the wrong number of entries of a kind.
    Count {
        /// The description (`POE`, `screw`, `ETS string`).
        description: &'static str,
        /// What was counted (`names`, `limits`, `joint types`).
        items: &'static str,
        /// How many were given.
        got: usize,
        /// How many it has of the thing they belong to.
        expected: usize,
        /// What they belong to (`joints`, `axes`).
        of: &'static str,
    },
    /// POE offsets that are neither n nor n + 1.
    PoeOffsets {
        /// How many were given.
        got: usize,
        /// The number of axes.
        axes: usize,
    },
    /// A joint type that a description cannot hold.
    JointTypeNotAllowed {
        /// The row or joint (`DH row 2`, `POE joint 1`).
        subject: String,
        /// The type given.
        joint_type: JointType,
        /// The types allowed, in words.
        allowed: &'static str,
    },
    /// An axis of a description that is refused.
    BadAxis {
        /// The axis (`POE joint 1: axis h_1`, `screw axis 2`).
        subject: String,
        /// Its components.
        axis: Vec<f64>,
        /// Why.
        problem: AxisProblem,
    },
    /// Another error as a front end words it for its source: `note` is
    /// appended to its message as written, starting with its own separator
    /// (` (first defined on line 3)`, ` (did you mean 'palm'?)`, `; a URDF
    /// must be a tree`). [`ModelError::unnoted`] gives the error itself.
    Noted {
        /// The error.
        error: Box<ModelError>,
        /// What the front end adds.
        note: String,
    },
}

impl ModelError {
    /// The error without the notes a front end added ([`ModelError::Noted`]),
    /// to match on its kind.
    pub fn unnoted(&self) -> &ModelError {
        let mut e = self;
        while let ModelError::Noted { error, .. } = e {
            e = error;
        }
        e
    }

    /// `self` with `note` appended to its message (to the notes it has).
    pub fn noted(self, note: impl Into<String>) -> ModelError {
        let note = note.into();
        match self {
            ModelError::Noted { error, note: old } => ModelError::Noted {
                error,
                note: old + &note,
            },
            error => ModelError::Noted {
                error: Box::new(error),
                note,
            },
        }
    }

    /// The joint the error is about, where it is about one joint; front ends
    /// place the error at that joint's element.
    pub fn joint(&self) -> Option<&Decl> {
        use ModelError::*;
        match self.unnoted() {
            MissingLink { joint, .. }
            | BadLimits { joint, .. }
            | LimitsTooWide { joint, .. }
            | ZeroAxis { joint }
            | MimicOfUnknown { joint, .. }
            | MimicOfMultiDof { joint, .. }
            | MimicByMultiDof { joint, .. }
            | MimicOverflow { joint, .. }
            | MimicRangeOverflow { joint, .. }
            | ReachOverflow { joint, .. } => Some(joint),
            ChildOfTwoJoints { second, .. } => Some(second),
            NotFinite {
                subject: Subject::Joint(j),
                ..
            } => Some(j),
            MimicCycle { joints } => joints.first(),
            Cycle { joints, .. } => joints.iter().max_by_key(|j| j.index),
            _ => None,
        }
    }
}

/// How many names a message lists at most.
const LIST_MAX: usize = 10;

fn quoted<'a>(names: impl ExactSizeIterator<Item = &'a str>) -> String {
    let n = names.len();
    let mut s = names
        .take(LIST_MAX)
        .map(|x| format!("'{x}'"))
        .collect::<Vec<_>>()
        .join(", ");
    if n > LIST_MAX {
        s.push_str(&format!(", ... ({n} in all)"));
    }
    s
}

fn arrows<'a>(names: impl ExactSizeIterator<Item = &'a str>, sep: &str) -> String {
    let n = names.len();
    let mut v: Vec<&str> = names.collect();
    if n > LIST_MAX + 1 {
        let last = v[n - 1];
        v.truncate(LIST_MAX);
        v.push("…");
        v.push(last);
    }
    let mut s = v.join(sep);
    if n > LIST_MAX + 1 {
        s.push_str(&format!(" ({n} in all)"));
    }
    s
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use ModelError::*;
        match self {
            NoLinks => write!(f, "the model has no links"),
            DuplicateLink { name, .. } => write!(f, "duplicate link name '{name}'"),
            DuplicateJoint { name, .. } => write!(f, "duplicate joint name '{name}'"),
            DuplicateFrame { name } => write!(f, "duplicate frame name '{name}'"),
            MissingLink { joint, end, link } => write!(
                f,
                "joint '{joint}': {} link '{link}' does not exist",
                end.name()
            ),
            ChildOfTwoJoints {
                link,
                first,
                second,
            } => write!(
                f,
                "link '{link}' is the child of two joints, '{first}' and '{second}'"
            ),
            Cycle { joints, links } => write!(
                f,
                "the joints {} form a cycle ({})",
                quoted(joints.iter().map(|j| j.name.as_str())),
                arrows(links.iter().map(String::as_str), " -> ")
            ),
            SeveralRoots { links } => write!(
                f,
                "{} root links (links that are no joint's child): {}",
                if links.len() == 2 { "two" } else { "several" },
                quoted(links.iter().map(|l| l.name.as_str()))
            ),
            NotFinite { subject, what } => write!(f, "{subject}{what} is not finite"),
            BadLimits {
                joint,
                lower,
                upper,
            } => write!(
                f,
                "joint '{joint}': limits [{}, {}] are not an interval",
                number(*lower),
                number(*upper)
            ),
            LimitsTooWide {
                joint,
                lower,
                upper,
            } => write!(
                f,
                "joint '{joint}': limits [{}, {}] are wider than the range of f64 (upper − lower overflows); give a narrower range",
                number(*lower),
                number(*upper)
            ),
            ZeroAxis { joint } => write!(f, "joint '{joint}': zero axis on a moving joint"),
            MimicOfUnknown { joint, follows } => write!(
                f,
                "joint '{joint}' mimics joint '{follows}', which does not exist"
            ),
            MimicOfMultiDof {
                joint,
                follows,
                follows_type,
            } => write!(
                f,
                "joint '{joint}' mimics '{follows}', a {} joint, which has no single variable to follow",
                follows_type.name()
            ),
            MimicByMultiDof { joint, joint_type } => write!(
                f,
                "joint '{joint}' is {} and cannot mimic another joint",
                joint_type.name()
            ),
            MimicCycle { joints } => {
                let names = joints
                    .iter()
                    .chain(joints.first())
                    .map(|j| j.name.as_str())
                    .collect::<Vec<_>>();
                write!(
                    f,
                    "mimic cycle: {} (each follows the next); one of them must be a free joint",
                    arrows(names.into_iter(), " -> ")
                )
            }
            MimicOverflow {
                joint,
                chain,
                multipliers,
                product,
                offset,
            } => write!(
                f,
                "joint '{joint}' follows the mimic chain {} with multipliers {}, \
                 whose product ({}) or offset ({}) is not finite",
                arrows(chain.iter().map(String::as_str), " → "),
                arrows(
                    multipliers.iter().map(|&m| number(m)).collect::<Vec<_>>().iter().map(String::as_str),
                    " · "
                ),
                number(*product),
                number(*offset)
            ),
            MimicRangeOverflow {
                joint,
                follows,
                multiplier,
                lower,
                upper,
            } => write!(
                f,
                "joint '{joint}' follows '{follows}' with multiplier {}: \
                 within the limits [{}, {}] its value is not finite",
                number(*multiplier),
                number(*lower),
                number(*upper)
            ),
            ReachOverflow {
                joint,
                origin,
                travel,
                link,
                before,
            } => write!(
                f,
                "joint '{joint}': its origin ({} m from its parent{}) puts link '{link}' \
                 out of the range of f64 ({} m from the world origin before it)",
                number(*origin),
                if *travel > 0.0 {
                    format!(", plus {} m of travel", number(*travel))
                } else {
                    String::new()
                },
                number(*before)
            ),
            FrameReachOverflow { frame } => write!(
                f,
                "frame '{frame}': its placement puts it out of the range of f64"
            ),
            UnknownFrameLink { frame, link } => {
                write!(f, "frame '{frame}': link '{link}' does not exist")
            }
            UnknownFrameParent {
                frame,
                parent,
                known,
            } => write!(
                f,
                "frame '{frame}': parent '{parent}' is neither a frame nor a link of the model (known: {})",
                super::list(known)
            ),
            AliasTaken { alias } => {
                write!(f, "frame alias '{alias}' is already another frame's name")
            }
            VariableNameClash {
                joint,
                variable,
                owner_type,
                owner,
                mimic,
            } => {
                if *mimic {
                    write!(
                        f,
                        "mimic joint '{joint}' has the name of variable '{variable}' of joint '{owner}'; rename one of them"
                    )
                } else {
                    write!(
                        f,
                        "joint '{joint}' has the name of variable '{variable}' of {} joint '{owner}'; rename one of them",
                        owner_type.name()
                    )
                }
            }
            Configuration { name, reason } => write!(f, "configuration '{name}': {reason}"),
            Count {
                description,
                items,
                got,
                expected,
                of,
            } => write!(f, "{description}: {got} {items} for {expected} {of}"),
            PoeOffsets { got, axes } => write!(
                f,
                "POE: {got} offsets for {axes} axes: give n = {axes} (p_01 … p_{{n-1,n}}) or n + 1 = {} (with the tool offset p_ne)",
                axes + 1
            ),
            JointTypeNotAllowed {
                subject,
                joint_type,
                allowed,
            } => write!(
                f,
                "{subject}: joint type must be {allowed}, not {}",
                joint_type.name()
            ),
            BadAxis {
                subject,
                axis,
                problem,
            } => match problem {
                AxisProblem::NotFinite => write!(f, "{subject} {axis:?} is not finite"),
                AxisProblem::Zero => write!(f, "{subject} is a zero axis"),
                AxisProblem::NotUnit { length } => write!(
                    f,
                    "{subject} {axis:?} has length {length}, not 1 (give a unit vector)"
                ),
                AxisProblem::PrismaticNotUnit { length } => write!(
                    f,
                    "{subject} {axis:?}: a prismatic axis (ω = 0) needs |v| = 1, got |v| = {length}"
                ),
                AxisProblem::AngularNotUnit { length } => write!(
                    f,
                    "{subject} {axis:?}: |ω| = {length}; a revolute or screw joint needs |ω| = 1, a prismatic one ω = 0"
                ),
            },
            Noted { error, note } => write!(f, "{error}{note}"),
        }
    }
}
