//! Building a [`Model`]: what front ends say about links, joints and frames,
//! checked and put in topological order.

use super::index::NameIndex;
use super::index_value;
use super::*;
use crate::elementary::ConstTransform;
use crate::error::{Decl, Error, JointEnd, ModelError, Result, Subject};
use crate::expr::Params;
use crate::ids::{Lineage, Rev};
use crate::pose::{norm, Vec3};
use crate::sincos::fmadd;
use std::collections::HashMap;

/// What a front end says about one joint; see [`ModelBuilder::add_joint`].
#[derive(Clone, Debug, PartialEq)]
pub struct JointSpec {
    /// Unique name.
    pub name: String,
    /// Kind of motion.
    pub joint_type: JointType,
    /// Parent link name.
    pub parent: String,
    /// Child link name.
    pub child: String,
    /// `parent_T_joint` at zero motion.
    pub origin: ConstTransform,
    /// Axis in the joint frame; normalised by the builder (a zero axis on a moving joint is an error).
    pub axis: Vec3,
    /// Limits on the (first) variable.
    pub limits: Option<Limits>,
    /// Offset added to the (possibly flipped) variable.
    pub offset: f64,
    /// Negate the variable.
    pub flip: bool,
    /// `(followed joint name, multiplier, offset)`.
    pub mimic: Option<(String, f64, f64)>,
    /// Data for other tools.
    pub extras: SharedExtras,
}

impl JointSpec {
    /// The same joint with limits.
    pub fn with_limits(mut self, lower: f64, upper: f64) -> JointSpec {
        self.limits = Some(Limits { lower, upper });
        self
    }

    /// A revolute joint called `name`; [`JointStart::between`] names its
    /// links, parent first, and the named methods set the rest:
    ///
    /// ```
    /// use fwdkin::model::{JointSpec, JointType, ModelBuilder};
    /// use fwdkin::pose::Pose;
    /// let mut b = ModelBuilder::new("arm");
    /// b.add_named_link("base").add_named_link("upper");
    /// b.add_joint(
    ///     JointSpec::revolute("shoulder")
    ///         .between("base", "upper")
    ///         .origin_pose(Pose::trans(0.0, 0.0, 0.3))
    ///         .axis([0.0, 1.0, 0.0])
    ///         .limits(-2.0, 2.0),
    /// );
    /// let m = b.build().unwrap();
    /// assert_eq!(m.joints()[0].joint_type, JointType::Revolute);
    /// assert_eq!(m.link(m.joints()[0].parent()).unwrap().name, "base");
    /// ```
    pub fn revolute(name: impl Into<String>) -> JointStart {
        JointSpec::of_type(name, JointType::Revolute)
    }

    /// A prismatic joint called `name` (see [`JointSpec::revolute`]).
    pub fn prismatic(name: impl Into<String>) -> JointStart {
        JointSpec::of_type(name, JointType::Prismatic)
    }

    /// A continuous (unlimited revolute) joint called `name`.
    pub fn continuous(name: impl Into<String>) -> JointStart {
        JointSpec::of_type(name, JointType::Continuous)
    }

    /// A fixed joint called `name`.
    pub fn fixed(name: impl Into<String>) -> JointStart {
        JointSpec::of_type(name, JointType::Fixed)
    }

    /// A joint of any type called `name`.
    pub fn of_type(name: impl Into<String>, joint_type: JointType) -> JointStart {
        JointStart {
            name: name.into(),
            joint_type,
        }
    }

    /// The same joint with `parent_T_joint` at zero motion.
    pub fn origin(mut self, origin: ConstTransform) -> JointSpec {
        self.origin = origin;
        self
    }

    /// The same joint with a numeric `parent_T_joint`.
    pub fn origin_pose(self, origin: crate::pose::Pose) -> JointSpec {
        self.origin(ConstTransform::from_pose(origin))
    }

    /// The same joint with its axis (in the joint frame; normalised by the builder).
    pub fn axis(mut self, axis: Vec3) -> JointSpec {
        self.axis = axis;
        self
    }

    /// The same joint with limits on its (first) variable.
    pub fn limits(self, lower: f64, upper: f64) -> JointSpec {
        self.with_limits(lower, upper)
    }

    /// The same joint following `joint`: `value = multiplier · q_joint + offset`.
    pub fn mimic(mut self, joint: impl Into<String>, multiplier: f64, offset: f64) -> JointSpec {
        self.mimic = Some((joint.into(), multiplier, offset));
        self
    }

    /// The same joint with an offset added to its variable.
    pub fn offset(mut self, offset: f64) -> JointSpec {
        self.offset = offset;
        self
    }

    /// The same joint with its variable negated (or not).
    pub fn flip(mut self, flip: bool) -> JointSpec {
        self.flip = flip;
        self
    }
}

/// A joint with a name and a type and no links yet: [`JointStart::between`]
/// gives them, so parent and child are named where they are read.
#[derive(Clone, Debug, PartialEq)]
#[must_use = "a joint needs its links: call .between(parent, child)"]
pub struct JointStart {
    name: String,
    joint_type: JointType,
}

impl JointStart {
    /// The joint from link `parent` to link `child`, at the identity origin,
    /// with axis z, no limits, offset, flip or mimic.
    pub fn between(self, parent: impl Into<String>, child: impl Into<String>) -> JointSpec {
        JointSpec {
            name: self.name,
            joint_type: self.joint_type,
            parent: parent.into(),
            child: child.into(),
            origin: ConstTransform::identity(),
            axis: [0.0, 0.0, 1.0],
            limits: None,
            offset: 0.0,
            flip: false,
            mimic: None,
            extras: SharedExtras::default(),
        }
    }
}

/// Builds a [`Model`]: add links, joints and frames in any order; `build`
/// checks the tree and orders it.
#[derive(Clone, Debug, Default)]
pub struct ModelBuilder {
    name: String,
    links: Vec<Link>,
    link_frames: Vec<bool>,
    joints: Vec<JointSpec>,
    frames: Vec<(String, String, ConstTransform)>,
    base: ConstTransform,
    params: Params,
    unbound: Vec<String>,
}

impl ModelBuilder {
    /// A builder for a model called `name`.
    pub fn new(name: impl Into<String>) -> Self {
        ModelBuilder {
            name: name.into(),
            ..Default::default()
        }
    }

    /// Adds a link. With `frame`, the link's own frame is a named frame of
    /// the model (the usual case); without, the link is internal (a screw
    /// model's links, an ETS chain's intermediate bodies).
    pub fn add_link(&mut self, link: Link, frame: bool) -> &mut Self {
        self.links.push(link);
        self.link_frames.push(frame);
        self
    }

    /// Adds a link with only a name, its frame named after it.
    pub fn add_named_link(&mut self, name: impl Into<String>) -> &mut Self {
        self.add_link(
            Link {
                name: name.into(),
                ..Default::default()
            },
            true,
        )
    }

    /// The links added so far, in the order they were added (a
    /// [`crate::error::Decl`]'s index is a position here).
    pub fn links(&self) -> &[Link] {
        &self.links
    }

    /// The joints added so far, in the order they were added.
    pub fn joints(&self) -> &[JointSpec] {
        &self.joints
    }

    /// Adds a joint. Joints with variables get them in the order they are added.
    pub fn add_joint(&mut self, joint: JointSpec) -> &mut Self {
        self.joints.push(joint);
        self
    }

    /// Adds a named frame fixed to the link called `link`.
    pub fn add_frame(
        &mut self,
        name: impl Into<String>,
        link: impl Into<String>,
        placement: ConstTransform,
    ) -> &mut Self {
        self.frames.push((name.into(), link.into(), placement));
        self
    }

    /// Sets `world_T_root`.
    pub fn set_base(&mut self, base: ConstTransform) -> &mut Self {
        self.base = base;
        self
    }

    /// Records the parameter values used to value the constant transforms,
    /// and the parameters that have none.
    pub fn set_params(&mut self, params: Params, unbound: Vec<String>) -> &mut Self {
        self.params = params;
        for u in unbound {
            self.note_unbound(u);
        }
        self
    }

    /// Records a parameter that has no value.
    pub fn note_unbound(&mut self, name: impl Into<String>) -> &mut Self {
        let name = name.into();
        if !self.unbound.contains(&name) {
            self.unbound.push(name);
        }
        self
    }

    /// Checks the tree and builds the model.
    ///
    /// Errors ([`ModelError`], in [`Error::Model`]): duplicate link, joint or
    /// frame names; a joint whose parent or child link does not exist; a link
    /// that is the child of two joints; several roots; a cycle; a zero or
    /// non-finite axis on a moving joint; non-finite numbers; limits with
    /// `lower > upper`; a mimic of a missing joint, of a joint with several
    /// variables, or a mimic cycle; a mimic chain or origins that overflow.
    /// Each names the links and joints at fault, with their positions in the
    /// order they were added, so that a front end can place the error in its
    /// source.
    pub fn build(&self) -> Result<Model> {
        self.build_reporting(&mut |e| Err(Error::model(e)))
    }

    /// [`ModelBuilder::build`], passing every problem to `report`: an `Err`
    /// from it stops the build with that error; `Ok` goes on, leaving the
    /// element at fault out, so that one run finds as many problems as it can
    /// (as `fwdkin check` lists them). A build that went on past a problem
    /// fails with the first one, unlocated.
    ///
    /// Every pass is linear in the model's size and none recurses, so
    /// 10⁵-link chains and 10⁵-long mimic chains build in bounded stack.
    pub fn build_reporting(
        &self,
        report: &mut dyn FnMut(ModelError) -> Result<()>,
    ) -> Result<Model> {
        let checked = self.check_reporting(report)?;
        match self.clone().assemble(checked) {
            // The later passes stop at their first problem; it goes to the
            // reporter too, so the front end places it.
            Err(Error::Model {
                location: None,
                error,
            }) => {
                let unlocated = Error::model((*error).clone());
                report(*error)?;
                Err(unlocated)
            }
            other => other,
        }
    }

    /// A builder holding `links` (each with its frame) and `joints`, as a
    /// front end that read them all first has them: no copy.
    pub(crate) fn from_parts(
        name: impl Into<String>,
        links: Vec<Link>,
        joints: Vec<JointSpec>,
    ) -> Self {
        ModelBuilder {
            name: name.into(),
            link_frames: vec![true; links.len()],
            links,
            joints,
            ..Default::default()
        }
    }

    /// Passes 1 to 6 of [`ModelBuilder::build_reporting`]: the tree and its
    /// numbers, every problem reported; what [`ModelBuilder::assemble`] needs.
    pub(crate) fn check_reporting(
        &self,
        report: &mut dyn FnMut(ModelError) -> Result<()>,
    ) -> Result<Checked> {
        let mut problems = Problems {
            report,
            first: None,
        };
        let links = self.link_table(&mut problems)?;
        let joints = self.joint_table(&links, &mut problems)?;
        self.check_numbers(&mut problems)?;
        self.check_cycle(&joints, &mut problems)?;
        let follows = self.mimic_table(&joints, &mut problems)?;
        problems.stop()?;
        let order = self.tree_order(&joints, &mut problems)?;
        problems.stop()?;
        let frame_links = self
            .frames
            .iter()
            .map(|(_, link, _)| links.get(link.as_str()).copied())
            .collect();
        Ok(Checked {
            ends: joints.ends,
            parent_joint: joints.parent_joint,
            follows,
            order,
            frame_links,
        })
    }

    /// Passes 7 to 12, on a tree without problems: the links, joints and
    /// frames move into the model (no copy, reordered in place). A problem
    /// is returned unlocated, for the front end to place.
    pub(crate) fn assemble(self, checked: Checked) -> Result<Model> {
        let ModelBuilder {
            name,
            links,
            link_frames,
            joints: specs,
            frames: named,
            base,
            params,
            unbound,
        } = self;
        let Checked {
            ends,
            parent_joint,
            follows,
            order,
            frame_links,
        } = checked;
        // What is no longer needed goes before the next pass allocates.
        let mut model_joints = ordered_joints(specs, &ends, &follows, &order);
        drop((ends, follows));
        let model_links = ordered_links(links, &parent_joint, &order);
        drop(parent_joint);
        check_mimic_compositions(&model_joints, &order)?;
        let (variables, nv) = variables(&order, &mut model_joints);
        let frames = frames(&model_links, &link_frames, &order, named, frame_links)?;
        drop((link_frames, order.links, order.new_link, order.new_joint));
        let order = Order {
            joints: order.joints,
            ..Order::default()
        };
        let (frame_index, variable_index) = name_indexes(&frames, &variables, &model_joints)?;
        if !base.value.is_finite() {
            return Err(ModelError::NotFinite {
                subject: Subject::Model,
                what: "base transform",
            }
            .into());
        }
        check_reach(&base, &model_joints, &model_links, &frames, &order)?;
        let lineage = Lineage::new();
        let (links, joints, frames, variables) =
            stamp(&lineage, model_links, model_joints, frames, variables);
        Ok(Model {
            name,
            links,
            joints,
            frames,
            variables,
            base,
            params,
            unbound,
            frame_index,
            variable_index,
            nv,
            configurations: Vec::new(),
            equalities: Vec::new(),
            frame_aliases: Vec::new(),
            lineage,
            diagnostics: Default::default(),
        })
    }
    /// Pass 1: links by name (a duplicate is left out).
    fn link_table(&self, problems: &mut Problems<'_>) -> Result<HashMap<&str, usize>> {
        if self.links.is_empty() {
            problems.found(ModelError::NoLinks)?;
        }
        let mut by_name: HashMap<&str, usize> = HashMap::with_capacity(self.links.len());
        for (i, l) in self.links.iter().enumerate() {
            if let Some(&first) = by_name.get(l.name.as_str()) {
                problems.found(ModelError::DuplicateLink {
                    name: l.name.clone(),
                    first,
                    second: i,
                })?;
                continue;
            }
            by_name.insert(&l.name, i);
        }
        Ok(by_name)
    }

    /// Pass 2: joints by name, their links, each link's parent joint (a
    /// joint with a duplicate name or a missing link is left out).
    fn joint_table<'a>(
        &'a self,
        links: &HashMap<&str, usize>,
        problems: &mut Problems<'_>,
    ) -> Result<JointTable<'a>> {
        let mut t = JointTable {
            by_name: HashMap::with_capacity(self.joints.len()),
            ends: vec![None; self.joints.len()],
            parent_joint: vec![None; self.links.len()],
        };
        for (j, js) in self.joints.iter().enumerate() {
            if let Some(&first) = t.by_name.get(js.name.as_str()) {
                problems.found(ModelError::DuplicateJoint {
                    name: js.name.clone(),
                    first,
                    second: j,
                })?;
                continue;
            }
            t.by_name.insert(&js.name, j);
            let mut end = |end: JointEnd, link: &str| -> Result<Option<usize>> {
                match links.get(link) {
                    Some(&l) => Ok(Some(l)),
                    None => {
                        problems.found(ModelError::MissingLink {
                            joint: Decl::new(j, &js.name),
                            end,
                            link: link.to_string(),
                        })?;
                        Ok(None)
                    }
                }
            };
            let parent = end(JointEnd::Parent, &js.parent)?;
            let child = end(JointEnd::Child, &js.child)?;
            let (Some(p), Some(c)) = (parent, child) else {
                continue;
            };
            if let Some(other) = t.parent_joint[c] {
                problems.found(ModelError::ChildOfTwoJoints {
                    link: js.child.clone(),
                    first: Decl::new(other, &self.joints[other].name),
                    second: Decl::new(j, &js.name),
                })?;
                continue;
            }
            t.parent_joint[c] = Some(j);
            t.ends[j] = Some((p, c));
        }
        Ok(t)
    }

    /// Pass 3: the numbers of every joint are finite, its limits an interval,
    /// the axis of a moving joint not zero.
    fn check_numbers(&self, problems: &mut Problems<'_>) -> Result<()> {
        for (j, js) in self.joints.iter().enumerate() {
            let not_finite = |what| ModelError::NotFinite {
                subject: Subject::Joint(Decl::new(j, &js.name)),
                what,
            };
            if !js.origin.value.is_finite() {
                problems.found(not_finite("origin"))?;
            }
            if !js.offset.is_finite() {
                problems.found(not_finite("offset"))?;
            }
            if let JointType::Helical { pitch } = js.joint_type {
                if !pitch.is_finite() {
                    problems.found(not_finite("pitch"))?;
                }
            }
            let moving = !matches!(
                js.joint_type,
                JointType::Fixed | JointType::Floating | JointType::Ball | JointType::Free
            );
            if moving {
                let n = norm(js.axis);
                if !n.is_finite() || js.axis.iter().any(|v| !v.is_finite()) {
                    problems.found(not_finite("axis"))?;
                } else if n < 1e-12 {
                    problems.found(ModelError::ZeroAxis {
                        joint: Decl::new(j, &js.name),
                    })?;
                }
            }
            if let Some(l) = js.limits {
                if !l.lower.is_finite() || !l.upper.is_finite() || l.lower > l.upper {
                    problems.found(ModelError::BadLimits {
                        joint: Decl::new(j, &js.name),
                        lower: l.lower,
                        upper: l.upper,
                    })?;
                } else if !(l.upper - l.lower).is_finite() {
                    // Refused at the door: a sampler or a random q over
                    // this range would compute with an infinite width.
                    problems.found(ModelError::LimitsTooWide {
                        joint: Decl::new(j, &js.name),
                        lower: l.lower,
                        upper: l.upper,
                    })?;
                }
            }
            if let Some((_, multiplier, offset)) = &js.mimic {
                if !multiplier.is_finite() || !offset.is_finite() {
                    problems.found(not_finite("mimic multiplier or offset"))?;
                }
            }
        }
        Ok(())
    }

    /// Pass 5: the joint each mimic follows (by declaration position), and
    /// no mimic cycle.
    fn mimic_table(
        &self,
        joints: &JointTable<'_>,
        problems: &mut Problems<'_>,
    ) -> Result<Vec<Option<usize>>> {
        let mut follows = vec![None; self.joints.len()];
        for (j, js) in self.joints.iter().enumerate() {
            let Some((name, _, _)) = &js.mimic else {
                continue;
            };
            let joint = || Decl::new(j, &js.name);
            let Some(&f) = joints.by_name.get(name.as_str()) else {
                problems.found(ModelError::MimicOfUnknown {
                    joint: joint(),
                    follows: name.clone(),
                })?;
                continue;
            };
            let ft = self.joints[f].joint_type;
            if ft.dof() != 1 {
                problems.found(ModelError::MimicOfMultiDof {
                    joint: joint(),
                    follows: name.clone(),
                    follows_type: ft,
                })?;
                continue;
            }
            if js.joint_type.dof() != 1 {
                problems.found(ModelError::MimicByMultiDof {
                    joint: joint(),
                    joint_type: js.joint_type,
                })?;
                continue;
            }
            follows[j] = Some(f);
        }
        if let Some(cycle) = find_cycle(&follows) {
            problems.found(ModelError::MimicCycle {
                joints: cycle
                    .iter()
                    .map(|&j| Decl::new(j, &self.joints[j].name))
                    .collect(),
            })?;
        }
        Ok(follows)
    }

    /// Pass 4: no cycle of joints.
    fn check_cycle(&self, joints: &JointTable<'_>, problems: &mut Problems<'_>) -> Result<()> {
        let parent_link: Vec<Option<usize>> = joints
            .parent_joint
            .iter()
            .map(|pj| pj.and_then(|j| joints.ends[j]).map(|(p, _)| p))
            .collect();
        if let Some(cycle) = find_cycle(&parent_link) {
            // The walk went child to parent; show it parent to child.
            let mut links: Vec<String> = cycle
                .iter()
                .rev()
                .map(|&l| self.links[l].name.clone())
                .collect();
            links.push(links[0].clone());
            let cycle_joints = cycle
                .iter()
                .rev()
                .filter_map(|&l| joints.parent_joint[l])
                .map(|j| Decl::new(j, &self.joints[j].name))
                .collect();
            problems.found(ModelError::Cycle {
                joints: cycle_joints,
                links,
            })?;
        }
        Ok(())
    }

    /// Pass 6: one root, and links and joints in topological order
    /// (depth-first from the root, children in joint order; iterative).
    fn tree_order(&self, joints: &JointTable<'_>, problems: &mut Problems<'_>) -> Result<Order> {
        let roots: Vec<usize> = (0..self.links.len())
            .filter(|&l| joints.parent_joint[l].is_none())
            .collect();
        if roots.len() > 1 {
            problems.found(ModelError::SeveralRoots {
                links: roots
                    .iter()
                    .map(|&l| Decl::new(l, &self.links[l].name))
                    .collect(),
            })?;
            return problems.stop().map(|_| Order::default());
        }
        let Some(&root) = roots.first() else {
            return problems.stop().map(|_| Order::default());
        };
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); self.links.len()];
        for (j, e) in joints.ends.iter().enumerate() {
            if let Some((p, _)) = e {
                children[*p].push(j);
            }
        }
        let mut order = Order {
            links: Vec::with_capacity(self.links.len()),
            joints: Vec::with_capacity(self.joints.len()),
            new_link: vec![0; self.links.len()],
            new_joint: vec![0; self.joints.len()],
        };
        let mut stack = vec![(root, None::<usize>)];
        while let Some((l, via)) = stack.pop() {
            order.new_link[l] = order.links.len();
            order.links.push(l);
            if let Some(j) = via {
                order.new_joint[j] = order.joints.len();
                order.joints.push(j);
            }
            for &j in children[l].iter().rev() {
                if let Some((_, c)) = joints.ends[j] {
                    stack.push((c, Some(j)));
                }
            }
        }
        Ok(order)
    }
}

/// What the checking passes found, for [`ModelBuilder::assemble`]: by
/// declaration position, each joint's links and the joint it follows, each
/// link's parent joint, each named frame's link; the topological order.
pub(crate) struct Checked {
    ends: Vec<Option<(usize, usize)>>,
    parent_joint: Vec<Option<usize>>,
    follows: Vec<Option<usize>>,
    order: Order,
    frame_links: Vec<Option<usize>>,
}

/// Reorders `v` in place so that `v[k]` is what was at `from[k]` (`from` a
/// permutation): each cycle of it is walked once, by swaps.
fn permute<T>(v: &mut [T], from: &[usize]) {
    let mut done = vec![false; v.len()];
    for start in 0..v.len() {
        let mut k = start;
        while !done[k] {
            done[k] = true;
            let next = from[k];
            if next == start {
                break;
            }
            v.swap(k, next);
            k = next;
        }
    }
}

/// Pass 7: the model's joints in topological order, axes normalised,
/// mimics pointing at model joints. Each spec becomes its joint where it
/// lies (the vector is reused), then they are reordered in place.
fn ordered_joints(
    specs: Vec<JointSpec>,
    ends: &[Option<(usize, usize)>],
    follows: &[Option<usize>],
    order: &Order,
) -> Vec<Joint> {
    let mut out: Vec<Joint> = specs
        .into_iter()
        .enumerate()
        .map(|(j, js)| {
            let moving = !matches!(
                js.joint_type,
                JointType::Fixed | JointType::Floating | JointType::Ball | JointType::Free
            );
            // A zero or non-finite axis was refused in pass 3.
            let n = norm(js.axis);
            let axis = if moving && n.is_finite() && n >= 1e-12 {
                [js.axis[0] / n, js.axis[1] / n, js.axis[2] / n]
            } else {
                [1.0, 0.0, 0.0]
            };
            let mimic = match (&js.mimic, follows[j]) {
                (Some((_, multiplier, offset)), Some(f)) => Some(Mimic {
                    joint: order.new_joint[f],
                    multiplier: *multiplier,
                    offset: *offset,
                    rev: Rev::default(),
                }),
                _ => None,
            };
            let (p, c) = ends[j].unwrap_or_default();
            Joint {
                name: js.name,
                joint_type: js.joint_type,
                parent: order.new_link[p],
                child: order.new_link[c],
                origin: js.origin,
                axis,
                limits: if js.joint_type == JointType::Continuous {
                    None
                } else {
                    js.limits
                },
                offset: js.offset,
                flip: js.flip,
                mimic,
                variable: None,
                velocity: None,
                extras: js.extras,
                rev: Rev::default(),
            }
        })
        .collect();
    permute(&mut out, &order.joints);
    out
}

/// Pass 8: a mimic chain is composed into one `a·q + b` (as the plan
/// does): a product of multipliers, or an offset, that overflows can give
/// no finite pose, whatever q. Each joint's composition is computed once,
/// from the joint it follows, in an order where that one comes first.
fn check_mimic_compositions(joints: &[Joint], order: &Order) -> Result<()> {
    let resolved = resolve_mimics(joints);
    for (j, joint) in joints.iter().enumerate() {
        let Some((root, a, b)) = resolved[j] else {
            continue;
        };
        let decl = || Decl::new(order.joints[j], &joint.name);
        if !(a.is_finite() && b.is_finite()) {
            let mut chain = vec![joint.name.clone()];
            let mut multipliers = Vec::new();
            let mut m = joint.mimic;
            while let Some(mm) = m {
                multipliers.push(mm.multiplier);
                chain.push(joints[mm.joint].name.clone());
                m = joints[mm.joint].mimic;
            }
            return Err(ModelError::MimicOverflow {
                joint: decl(),
                chain,
                multipliers,
                product: a,
                offset: b,
            }
            .into());
        }
        if root == j {
            continue;
        }
        if let Some(l) = joints[root].limits {
            let reach = a.abs() * l.lower.abs().max(l.upper.abs()) + b.abs();
            if !reach.is_finite() {
                return Err(ModelError::MimicRangeOverflow {
                    joint: decl(),
                    follows: joints[root].name.clone(),
                    multiplier: a,
                    lower: l.lower,
                    upper: l.upper,
                }
                .into());
            }
        }
    }
    Ok(())
}

/// Pass 9: variables in declaration order.
fn variables(order: &Order, joints: &mut [Joint]) -> (Vec<Variable>, usize) {
    let moves = |j: &Joint| j.mimic.is_none() && j.joint_type.dof() > 0;
    let count = joints
        .iter()
        .filter(|j| moves(j))
        .map(|j| j.joint_type.dof())
        .sum();
    let mut variables = Vec::with_capacity(count);
    let mut nv = 0;
    for &nj in &order.new_joint {
        let js = &joints[nj];
        if !moves(js) {
            continue;
        }
        let first = variables.len();
        let mut push = |suffix: Option<&str>, component, limits, angular| {
            variables.push(Variable {
                name: match suffix {
                    Some(s) => format!("{}/{s}", js.name),
                    None => js.name.clone(),
                },
                joint: nj,
                component,
                limits,
                angular,
                rev: Rev::default(),
            })
        };
        match js.joint_type {
            JointType::Ball => {
                for (c, s) in ["qw", "qx", "qy", "qz"].iter().enumerate() {
                    push(Some(s), c, None, false);
                }
            }
            JointType::Free => {
                for (c, s) in ["x", "y", "z", "qw", "qx", "qy", "qz"].iter().enumerate() {
                    push(Some(s), c, None, false);
                }
            }
            JointType::Floating => {
                for (c, s) in ["x", "y", "z", "roll", "pitch", "yaw"].iter().enumerate() {
                    push(Some(s), c, None, c >= 3);
                }
            }
            JointType::Planar => {
                for (c, s) in ["x", "y", "theta"].iter().enumerate() {
                    push(Some(s), c, None, c == 2);
                }
            }
            t => push(None, 0, js.limits, t.is_angular()),
        }
        let joint_nv = js.joint_type.nv();
        joints[nj].variable = Some(first);
        joints[nj].velocity = Some(nv);
        nv += joint_nv;
    }
    (variables, nv)
}

/// Pass 10: links in topological order (reordered in place), with their
/// parent joints.
fn ordered_links(mut links: Vec<Link>, parent_joint: &[Option<usize>], order: &Order) -> Vec<Link> {
    for (link, pj) in links.iter_mut().zip(parent_joint) {
        link.parent_joint = pj.map(|j| order.new_joint[j]);
    }
    permute(&mut links, &order.links);
    links
}

/// Pass 11: frames, link frames first (topological order), then the named ones.
fn frames(
    links: &[Link],
    link_frames: &[bool],
    order: &Order,
    named: Vec<(String, String, ConstTransform)>,
    named_links: Vec<Option<usize>>,
) -> Result<Vec<Frame>> {
    let count = link_frames.iter().filter(|f| **f).count() + named.len();
    let mut frames = Vec::with_capacity(count);
    for (n, link) in links.iter().enumerate() {
        if link_frames[order.links[n]] {
            frames.push(Frame {
                name: link.name.clone(),
                link: n,
                placement: ConstTransform::identity(),
                rev: Rev::default(),
            });
        }
    }
    for ((name, link, placement), l) in named.into_iter().zip(named_links) {
        let Some(l) = l else {
            return Err(ModelError::UnknownFrameLink { frame: name, link }.into());
        };
        if !placement.value.is_finite() {
            return Err(ModelError::NotFinite {
                subject: Subject::Frame(name),
                what: "placement",
            }
            .into());
        }
        frames.push(Frame {
            name,
            link: order.new_link[l],
            placement,
            rev: Rev::default(),
        });
    }
    Ok(frames)
}

/// Pass 12: origins (and prismatic travel within limits) that add up past
/// the range of f64 give no finite pose: a bound on each link's distance
/// from the world origin, `|base| + Σ |origin| + Σ travel`, must stay
/// finite. The error names the first joint (or frame) where it overflows.
fn check_reach(
    base: &ConstTransform,
    joints: &[Joint],
    links: &[Link],
    frames: &[Frame],
    order: &Order,
) -> Result<()> {
    let mut reach = vec![0.0f64; links.len()];
    reach[0] = safe_norm(base.value.translation);
    for (k, j) in joints.iter().enumerate() {
        let origin = safe_norm(j.origin.value.translation);
        let travel = match (j.joint_type, j.limits) {
            (JointType::Prismatic, Some(l)) => l.lower.abs().max(l.upper.abs()),
            _ => 0.0,
        };
        let r = reach[j.parent] + origin + travel;
        if !r.is_finite() {
            return Err(ModelError::ReachOverflow {
                joint: Decl::new(order.joints[k], &j.name),
                origin,
                travel,
                link: links[j.child].name.clone(),
                before: reach[j.parent],
            }
            .into());
        }
        reach[j.child] = r;
    }
    for f in frames {
        let r = reach[f.link] + safe_norm(f.placement.value.translation);
        if !r.is_finite() {
            return Err(ModelError::FrameReachOverflow {
                frame: f.name.clone(),
            }
            .into());
        }
    }
    Ok(())
}

/// The problems found so far, and where they go.
struct Problems<'r> {
    report: &'r mut dyn FnMut(ModelError) -> Result<()>,
    first: Option<ModelError>,
}

impl Problems<'_> {
    /// Reports `e`; `Err` when the reporter stops the build.
    fn found(&mut self, e: ModelError) -> Result<()> {
        if self.first.is_none() {
            self.first = Some(e.clone());
        }
        (self.report)(e)
    }

    /// `Err` (the first problem) when any was reported.
    fn stop(&self) -> Result<()> {
        match &self.first {
            Some(e) => Err(Error::model(e.clone())),
            None => Ok(()),
        }
    }
}

/// Joints by name and the links they connect, by declaration position.
struct JointTable<'a> {
    by_name: HashMap<&'a str, usize>,
    /// `(parent, child)` of each joint; `None` for one left out.
    ends: Vec<Option<(usize, usize)>>,
    /// Each link's parent joint.
    parent_joint: Vec<Option<usize>>,
}

/// The topological order: declaration positions in model order, and back.
#[derive(Default)]
struct Order {
    links: Vec<usize>,
    joints: Vec<usize>,
    new_link: Vec<usize>,
    new_joint: Vec<usize>,
}

/// Every item tagged with the new model's revision, what the ids its
/// accessors mint carry ([`Joint::parent`], [`Frame::link`], ...).
fn stamp(
    lineage: &Lineage,
    mut links: Vec<Link>,
    mut joints: Vec<Joint>,
    mut frames: Vec<Frame>,
    mut variables: Vec<Variable>,
) -> (Vec<Link>, Vec<Joint>, Vec<Frame>, Vec<Variable>) {
    let rev = Rev(lineage.current());
    for l in &mut links {
        l.rev = rev;
    }
    for j in &mut joints {
        j.rev = rev;
        if let Some(m) = &mut j.mimic {
            m.rev = rev;
        }
    }
    for f in &mut frames {
        f.rev = rev;
    }
    for v in &mut variables {
        v.rev = rev;
    }
    (links, joints, frames, variables)
}

/// Frame and variable indexes by name; a name used twice is an error.
fn name_indexes(
    frames: &[Frame],
    variables: &[Variable],
    joints: &[Joint],
) -> Result<(NameIndex, NameIndex)> {
    let mut frame_index = NameIndex::with_capacity(frames.len());
    let frame_name = |v: u32| frames[v as usize].name.as_str();
    for (i, f) in frames.iter().enumerate() {
        if frame_index
            .insert(&f.name, index_value(i)?, frame_name)
            .is_some()
        {
            return Err(ModelError::DuplicateFrame {
                name: f.name.clone(),
            }
            .into());
        }
    }
    // A generated variable name (`float/x`) must not be another joint's.
    let mut variable_index = NameIndex::with_capacity(variables.len());
    let variable_name = |v: u32| variables[v as usize].name.as_str();
    for (i, v) in variables.iter().enumerate() {
        if let Some(other) = variable_index.insert(&v.name, index_value(i)?, variable_name) {
            let (a, b) = (&variables[other as usize], v);
            let generated = |w: &Variable| joints[w.joint].name != w.name;
            let (gen, own) = if generated(a) { (a, b) } else { (b, a) };
            return Err(ModelError::VariableNameClash {
                joint: joints[own.joint].name.clone(),
                variable: gen.name.clone(),
                owner_type: joints[gen.joint].joint_type,
                owner: joints[gen.joint].name.clone(),
                mimic: false,
            }
            .into());
        }
    }
    for j in joints {
        if j.variable.is_none() && j.mimic.is_some() {
            if let Some(i) = variable_index.get(&j.name, variable_name) {
                let i = i as usize;
                let owner = &joints[variables[i].joint];
                return Err(ModelError::VariableNameClash {
                    joint: j.name.clone(),
                    variable: variables[i].name.clone(),
                    owner_type: owner.joint_type,
                    owner: owner.name.clone(),
                    mimic: true,
                }
                .into());
            }
        }
    }
    Ok((frame_index, variable_index))
}

/// Each joint's value as `a · q[root's variable] + b` with the joint `root`
/// at the end of its mimic chain (itself for a joint that mimics nothing);
/// `None` for a joint on a mimic cycle. Linear and iterative: each joint is
/// composed once, from the joint it follows.
pub(crate) fn resolve_mimics(joints: &[Joint]) -> Vec<Option<(usize, f64, f64)>> {
    // 0: not seen, 1: on the current walk, 2: done.
    let mut state = vec![0u8; joints.len()];
    let mut out: Vec<Option<(usize, f64, f64)>> = vec![None; joints.len()];
    let mut walk = Vec::new();
    for start in 0..joints.len() {
        let mut j = start;
        walk.clear();
        // Up the chain to a joint already composed, or to its root.
        while state[j] == 0 {
            state[j] = 1;
            walk.push(j);
            match joints[j].mimic {
                Some(m) => j = m.joint,
                None => break,
            }
        }
        // Down again, composing each from the one it follows.
        while let Some(k) = walk.pop() {
            out[k] = match joints[k].mimic {
                None => Some((k, 1.0, 0.0)),
                Some(m) if state[m.joint] == 2 => out[m.joint]
                    .map(|(r, a, b)| (r, m.multiplier * a, fmadd(m.multiplier, b, m.offset))),
                Some(_) => None, // a cycle
            };
            state[k] = 2;
        }
    }
    out
}

/// Each joint's value before flip and offset as `a · q[var] + b`, mimic
/// chains followed (`None` for fixed joints and joints on a mimic cycle): what
/// the plan compiles. Linear in the number of joints.
pub(crate) fn mimic_affine(model: &Model) -> Vec<Option<(usize, f64, f64)>> {
    resolve_mimics(&model.joints)
        .into_iter()
        .map(|r| r.and_then(|(root, a, b)| Some((model.joints[root].variable?, a, b))))
        .collect()
}

/// Follows `next` pointers from every node; returns a cycle (its nodes in
/// pointer order) if there is one. Linear: each node is walked once.
pub(crate) fn find_cycle(next: &[Option<usize>]) -> Option<Vec<usize>> {
    // 0: not seen, 1: on the current walk, 2: known to end outside any cycle.
    let mut state = vec![0u8; next.len()];
    let mut on_walk = vec![usize::MAX; next.len()];
    let mut path = Vec::new();
    for start in 0..next.len() {
        path.clear();
        let mut n = start;
        loop {
            match state[n] {
                2 => break,
                1 => return Some(path[on_walk[n]..].to_vec()),
                _ => {
                    state[n] = 1;
                    on_walk[n] = path.len();
                    path.push(n);
                    match next[n] {
                        Some(m) => n = m,
                        None => break,
                    }
                }
            }
        }
        for &p in &path {
            state[p] = 2;
        }
    }
    None
}

/// The length of `v`, without overflow in the squares.
fn safe_norm(v: Vec3) -> f64 {
    let m = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    m * norm([v[0] / m, v[1] / m, v[2] / m])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_link_tree() -> ModelBuilder {
        let mut b = ModelBuilder::new("t");
        b.add_named_link("tip")
            .add_named_link("base")
            .add_named_link("mid");
        // Declared child-first, to check the topological ordering.
        b.add_joint(
            JointSpec::of_type("j2", JointType::Prismatic)
                .between("mid", "tip")
                .origin(ConstTransform::from_pose(Pose::trans(1.0, 0.0, 0.0)))
                .axis([0.0, 0.0, 2.0]),
        );
        b.add_joint(
            JointSpec::of_type("j1", JointType::Revolute)
                .between("base", "mid")
                .origin(ConstTransform::identity())
                .axis([0.0, 0.0, 1.0]),
        );
        b
    }

    #[test]
    fn orders_links_topologically_and_variables_by_declaration() {
        let m = two_link_tree().build().unwrap();
        let names: Vec<&str> = m.links().iter().map(|l| l.name.as_str()).collect();
        assert_eq!(names, ["base", "mid", "tip"]);
        assert_eq!(m.joints()[0].name, "j1");
        assert_eq!(m.variable_names(), ["j2", "j1"]);
        assert_eq!(m.joints()[1].axis, [0.0, 0.0, 1.0], "axis normalised");
        for (j, joint) in m.joints().iter().enumerate() {
            assert_eq!(joint.child, j + 1);
        }
    }

    #[test]
    fn rejects_broken_trees() {
        let mut b = two_link_tree();
        b.add_joint(
            JointSpec::of_type("j3", JointType::Fixed)
                .between("tip", "mid")
                .origin(ConstTransform::identity())
                .axis([0.0; 3]),
        );
        let e = b.build().unwrap_err().to_string();
        assert!(e.contains("child of two joints"), "{e}");

        let mut b = two_link_tree();
        b.add_named_link("orphan");
        let e = b.build().unwrap_err().to_string();
        assert!(e.contains("two root links"), "{e}");

        let mut b = ModelBuilder::new("z");
        b.add_named_link("a").add_named_link("b");
        b.add_joint(
            JointSpec::of_type("j", JointType::Revolute)
                .between("a", "b")
                .origin(ConstTransform::identity())
                .axis([0.0; 3]),
        );
        let e = b.build().unwrap_err().to_string();
        assert!(e.contains("zero axis"), "{e}");
    }

    #[test]
    fn mimic_joint_is_no_variable_and_cycles_are_errors() {
        let mut b = two_link_tree();
        b.joints[0].mimic = Some(("j1".into(), 2.0, 0.5));
        let m = b.build().unwrap();
        assert_eq!(m.variable_names(), ["j1"]);
        let e = m.variable_id("j2").unwrap_err().to_string();
        assert!(e.contains("mimics 'j1'"), "{e}");
        let mut vals = [0.0; 2];
        m.joint_values(&[0.25], &mut vals);
        assert_eq!(vals, [0.25, 1.0]);

        let mut b = two_link_tree();
        b.joints[0].mimic = Some(("j1".into(), 1.0, 0.0));
        b.joints[1].mimic = Some(("j2".into(), 1.0, 0.0));
        let e = b.build().unwrap_err().to_string();
        assert!(e.contains("mimic cycle"), "{e}");
    }

    #[test]
    fn planar_basis_is_right_handed() {
        let (u, w) = planar_basis([0.0, 0.0, 1.0]);
        assert_eq!((u, w), ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]));
        let n = [0.0, 0.6, 0.8];
        let (u, w) = planar_basis(n);
        assert!((crate::pose::dot(crate::pose::cross(u, w), n) - 1.0).abs() < 1e-15);
    }
}
