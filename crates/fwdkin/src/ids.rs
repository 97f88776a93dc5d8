//! Typed handles for a model's frames, links, joints and joint variables.
//!
//! A handle is looked up once by name ([`Model::frame_id`], [`Model::link_id`],
//! [`Model::joint_id`], [`Model::variable_id`], each a `Result` that lists the
//! known names on a miss) and then passed to every back end. It cannot be
//! confused with another kind of index, and it remembers the model it came
//! from: a handle of another model is an [`Error::ForeignId`], never a panic
//! and never another model's frame. Handles stay valid in the models derived
//! from theirs by `with_frame`, `with_base` and the other `with_*` (those
//! only add frames).
//!
//! Where a user names a frame, a [`FrameId`] and a name (`&str`, `String`)
//! are accepted alike ([`IntoFrameId`]).
//!
//! The model's items hand out ids too, never bare indices: a joint's
//! [`parent`](crate::Joint::parent) and [`child`](crate::Joint::child)
//! links and its [`variable`](crate::Joint::variable), a link's
//! [`parent_joint`](crate::Link::parent_joint), a frame's
//! [`link`](crate::Frame::link), a variable's
//! [`joint`](crate::Variable::joint), a mimic's
//! [`joint`](crate::model::Mimic::joint); [`Model::chain_to_link`],
//! [`Model::leaf_links`], [`Model::child_joints`] and
//! [`Model::mimic_order`] list ids. An id such an item hands out is valid in
//! the model the item entered and in that model's descendants.
//! [`FrameId::index`] and the others give the position for indexing a
//! model's slices and a [`crate::Data`]'s pose vectors.
//!
//! ```
//! # fn main() -> fwdkin::Result<()> {
//! let m = fwdkin::load("builtin:planar2r")?;
//! // Walk the tree: every joint's parent and child link.
//! for j in m.joints() {
//!     let parent = m.link(j.parent())?;
//!     let child = m.link(j.child())?;
//!     println!("{} → {} → {}", parent.name, j.name, child.name);
//!     // The child's parent joint is this one.
//!     assert_eq!(m.joint(child.parent_joint().unwrap())?.name, j.name);
//! }
//! // Up from the tool: its link, then the joints from the root to it.
//! let link = m.frame("tool")?.link();
//! let chain: Vec<&str> = m
//!     .chain_to_link(link)?
//!     .into_iter()
//!     .map(|j| m.joint(j).map(|j| j.name.as_str()))
//!     .collect::<fwdkin::Result<_>>()?;
//! assert_eq!(chain, ["q1", "q2"]);
//! # Ok(())
//! # }
//! ```
//!
//! ```
//! let m = fwdkin::load("builtin:planar2r").unwrap();
//! let tool = m.frame_id("tool").unwrap();
//! assert_eq!(m.frames()[tool.index()].name, "tool");
//! // A name and its id give the same pose.
//! let q = [0.3, -0.2];
//! assert_eq!(m.frame_pose(&q, tool).unwrap(), m.frame_pose(&q, "tool").unwrap());
//! // Unknown names list the known ones.
//! let e = m.link_id("elbow").unwrap_err().to_string();
//! assert!(e.contains("link1"), "{e}");
//! ```

use crate::error::{Error, Result};
use crate::model::Model;
use std::sync::atomic::{AtomicU64, Ordering};

/// A number unique to one revision of one model (see [`Lineage`]).
pub(crate) fn fresh_revision() -> u64 {
    static NEXT: AtomicU64 = AtomicU64::new(1);
    NEXT.fetch_add(1, Ordering::Relaxed)
}

/// Which model revisions a model descends from, its own last: a handle made
/// by any of them is valid in it (derived models only add frames). Identity,
/// not value: two lineages always compare equal, so equal models compare
/// equal whichever way they were built.
#[derive(Clone, Debug)]
pub(crate) struct Lineage(Vec<u64>);

impl Lineage {
    /// A new model's lineage.
    pub(crate) fn new() -> Lineage {
        Lineage(vec![fresh_revision()])
    }
    /// The revision of this model (what a [`crate::Data`] is checked against).
    #[inline]
    pub(crate) fn current(&self) -> u64 {
        *self.0.last().unwrap_or(&0)
    }
    /// The lineage of a model derived from this one.
    pub(crate) fn derive(&mut self) {
        self.0.push(fresh_revision());
    }
    /// Whether a handle made by revision `r` belongs here: one compare for
    /// a handle of this revision, a scan of the ancestors otherwise.
    #[inline]
    pub(crate) fn knows(&self, r: u64) -> bool {
        self.0.last() == Some(&r) || self.0.contains(&r)
    }
}

impl Default for Lineage {
    fn default() -> Lineage {
        Lineage::new()
    }
}

impl PartialEq for Lineage {
    fn eq(&self, _: &Lineage) -> bool {
        true
    }
}

/// The revision that was current when an item (a link, joint, frame,
/// variable, mimic) entered its model: what the ids its accessors hand out
/// ([`crate::Joint::parent`], [`crate::Frame::link`], ...) carry, so that
/// they are valid in that model and its descendants and refused by a
/// sibling. As [`Lineage`], identity and not value: any two compare equal,
/// so equal models built separately still compare equal.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Rev(pub(crate) u64);

impl PartialEq for Rev {
    fn eq(&self, _: &Rev) -> bool {
        true
    }
}

impl Eq for Rev {}

macro_rules! handle {
    ($(#[$doc:meta])* $name:ident, $kind:literal) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub struct $name {
            index: usize,
            revision: u64,
        }

        impl $name {
            /// A handle of the entry at `index` of a model whose current
            /// revision is `revision` (the caller checked the index).
            #[inline]
            pub(crate) fn new(index: usize, revision: u64) -> $name {
                $name { index, revision }
            }

            /// Its position in the model's list (for indexing the model's
            /// slices and a [`crate::Data`]'s pose vectors).
            #[inline]
            #[must_use]
            pub fn index(self) -> usize {
                self.index
            }

            /// The index, checked to belong to a model of `lineage` with `len` entries.
            #[inline]
            pub(crate) fn checked(self, lineage: &Lineage, len: usize) -> Result<usize> {
                if self.index < len && lineage.knows(self.revision) {
                    Ok(self.index)
                } else {
                    Err(Error::ForeignId {
                        kind: $kind,
                        index: self.index,
                    })
                }
            }
        }

        impl std::fmt::Display for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                write!(f, concat!($kind, " #{}"), self.index)
            }
        }
    };
}

handle!(
    /// A frame of a model ([`Model::frames`]), from [`Model::frame_id`].
    FrameId,
    "frame"
);
handle!(
    /// A link of a model ([`Model::links`]), from [`Model::link_id`].
    LinkId,
    "link"
);
handle!(
    /// A joint of a model ([`Model::joints`]), from [`Model::joint_id`].
    JointId,
    "joint"
);
handle!(
    /// A joint variable, an entry of `q` ([`Model::variables`]), from [`Model::variable_id`].
    VarId,
    "variable"
);

/// A frame given by id or by name: what every function that takes a frame
/// accepts. Implemented for [`FrameId`] and names (`&str`, `&String`,
/// `String`), not for bare indices.
pub trait IntoFrameId {
    /// The frame's id in `model`: an [`Error::UnknownFrame`] for a name the
    /// model lacks, an [`Error::ForeignId`] for an id of another model.
    fn into_frame_id(self, model: &Model) -> Result<FrameId>;
}

impl IntoFrameId for FrameId {
    #[inline]
    fn into_frame_id(self, model: &Model) -> Result<FrameId> {
        self.checked(&model.lineage, model.frames().len())?;
        Ok(self)
    }
}

impl IntoFrameId for &FrameId {
    #[inline]
    fn into_frame_id(self, model: &Model) -> Result<FrameId> {
        (*self).into_frame_id(model)
    }
}

impl IntoFrameId for &str {
    fn into_frame_id(self, model: &Model) -> Result<FrameId> {
        model.frame_id(self)
    }
}

impl IntoFrameId for &String {
    fn into_frame_id(self, model: &Model) -> Result<FrameId> {
        model.frame_id(self)
    }
}

impl IntoFrameId for String {
    fn into_frame_id(self, model: &Model) -> Result<FrameId> {
        model.frame_id(&self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_id_from_another_model_is_an_error() {
        let a = crate::load("builtin:planar2r").unwrap();
        let b = crate::load("builtin:planar2r").unwrap();
        let tool = a.frame_id("tool").unwrap();
        assert_eq!(
            b.frame_pose(&[0.0, 0.0], tool).unwrap_err(),
            Error::ForeignId {
                kind: "frame",
                index: tool.index()
            }
        );
        // Its clone is the same model: the id is valid there.
        let c = a.clone();
        assert!(c.frame_pose(&[0.0, 0.0], tool).is_ok());
    }

    #[test]
    fn ids_survive_with_frame_but_not_into_a_sibling() {
        use crate::elementary::ConstTransform;
        let m = crate::load("builtin:planar2r").unwrap();
        let tool = m.frame_id("tool").unwrap();
        let x = ConstTransform::from_pose(crate::Pose::trans(0.0, 0.0, 0.1));
        let a = m.clone().with_frame("a", "tool", x.clone()).unwrap();
        let b = m.with_frame("b", "tool", x).unwrap();
        // The parent's id still names the same frame in the derived model.
        assert_eq!(a.frames()[tool.index()].name, "tool");
        assert!(a.frame_pose(&[0.1, 0.2], tool).is_ok());
        // Frame "a" has the index frame "b" has in the sibling: refused there.
        let fa = a.frame_id("a").unwrap();
        assert_eq!(fa.index(), b.frame_id("b").unwrap().index());
        assert!(matches!(
            b.frame_pose(&[0.1, 0.2], fa),
            Err(Error::ForeignId { kind: "frame", .. })
        ));
    }

    #[test]
    fn check_planar_with_a_frame_of_another_model_is_an_error() {
        // Once a panic (analysis.rs: `model.frames()[frame]` out of range).
        let m = crate::load("builtin:planar2r").unwrap();
        let puma = crate::load("builtin:puma560").unwrap();
        let far = puma.frame_ids().last().unwrap();
        assert!(matches!(
            crate::analysis::check_planar(&m, Some(far)),
            Err(Error::ForeignId { kind: "frame", .. })
        ));
        let opts = crate::analysis::AnalysisOptions {
            frame: Some(far),
            ..Default::default()
        };
        assert!(matches!(
            crate::analysis::analyze(&m, &opts),
            Err(Error::ForeignId { .. })
        ));
        // The model's own frame: planar.
        let tool = m.frame_id("tool").unwrap();
        assert!(crate::analysis::check_planar(&m, Some(tool)).is_ok());
    }

    #[test]
    fn lookups_are_results_that_list_the_known_names() {
        let m = crate::load("builtin:planar2r").unwrap();
        assert_eq!(m.link_id("link2").unwrap().index(), 2);
        assert_eq!(m.joint_id("q2").unwrap().index(), 1);
        assert_eq!(m.variable_id("q2").unwrap().index(), 1);
        assert_eq!(m.variable(m.variable_id("q1").unwrap()).unwrap().name, "q1");
        match m.joint_id("elbow") {
            Err(Error::UnknownJoint { known, .. }) => assert_eq!(known, ["q1", "q2"]),
            other => panic!("{other:?}"),
        }
        match m.link_id("elbow") {
            Err(Error::UnknownLink { known, .. }) => assert!(known.contains(&"link0".into())),
            other => panic!("{other:?}"),
        }
        assert!(matches!(
            m.frame_id("elbow"),
            Err(Error::UnknownFrame { .. })
        ));
        let puma = crate::load("builtin:puma560").unwrap();
        let j = puma.joint_ids().last().unwrap();
        assert!(matches!(
            m.joint(j),
            Err(Error::ForeignId { kind: "joint", .. })
        ));
    }

    #[test]
    fn ids_order_and_print_by_index() {
        let m = crate::load("builtin:puma560").unwrap();
        let ids: Vec<FrameId> = m.frame_ids().collect();
        assert!(ids.windows(2).all(|w| w[0] < w[1]));
        assert_eq!(ids[2].to_string(), "frame #2");
        assert_eq!(m.link_id("link1").unwrap().to_string(), "link #1");
    }
}
