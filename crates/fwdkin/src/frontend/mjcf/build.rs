//! The body tree into a [`Model`].
//!
//! Each body is a link named after it (`world` is the root). MuJoCo moves a
//! body with joints `J1..Jn` (anchors `p_i`, in the body frame) as
//! `parent_t_body · T(p1)·M1·T(−p1) · … · T(pn)·Mn·T(−pn)`; fwdkin encodes
//! exactly that: joint `i` has origin `T(−p_{i−1})·T(p_i)` (the body's
//! placement in front of the first), its child is an internal link, and a
//! fixed joint `T(−pn)` ends on the body's link (left out when `pn = 0`).
//! A body without joints is welded to its parent by a fixed joint, its frame
//! kept. A hinge's variable is MuJoCo's qpos: the motion is `qpos − ref`.
//! A ball joint is the model's [`JointType::Ball`] at its anchor (its qpos a
//! quaternion); a free joint, only on a body of the world, is
//! [`JointType::Free`] with an identity origin: its qpos is the body's world
//! pose, the body's own `pos` and `quat` are only qpos0, as in MuJoCo.

use super::bodies::{JointKind, RawBody, RawJoint};
use super::source::{At, Files};
use crate::elementary::ConstTransform;
use crate::error::{Error, Result};
use crate::model::{JointSpec, JointType, Link, ModelBuilder};
use crate::pose::Pose;
use crate::Model;
use std::collections::{HashMap, HashSet};

/// Names taken so far in one namespace of the model.
#[derive(Default)]
struct Names(HashSet<String>);

impl Names {
    /// `base`, or `base_2`, `base_3`, ... whichever is free first.
    fn fresh(&mut self, base: &str) -> String {
        let mut n = base.to_string();
        let mut k = 2;
        while self.0.contains(&n) {
            n = format!("{base}_{k}");
            k += 1;
        }
        self.0.insert(n.clone());
        n
    }
}

/// The model and its qpos0 (the joints' `ref`).
pub(super) fn build(files: &Files, name: &str, world: &RawBody) -> Result<(Model, Vec<f64>)> {
    // MuJoCo's ids: bodies, joints, sites and cameras numbered depth first in file order.
    let mut bodies: Vec<(&RawBody, Option<usize>)> = Vec::new();
    collect(world, None, &mut bodies);
    // MuJoCo refuses two bodies, two sites or two cameras of one name.
    let mut seen: HashMap<(&str, &str), super::source::At> = HashMap::new();
    for (b, _) in &bodies {
        let named = b.name.iter().map(|n| ("body", n.as_str(), b.at));
        let sites = b
            .sites
            .iter()
            .filter_map(|s| s.name.as_deref().map(|n| ("site", n, s.at)));
        let cameras = b
            .cameras
            .iter()
            .filter_map(|c| c.name.as_deref().map(|n| ("camera", n, c.at)));
        for (kind, n, at) in named.chain(sites).chain(cameras) {
            if let Some(&first) = seen.get(&(kind, n)) {
                files.report(files.error(
                    at,
                    format!(
                        "duplicate {kind} name '{n}' (first at {})",
                        files.location(first)
                    ),
                ))?;
            } else {
                seen.insert((kind, n), at);
            }
        }
    }
    // Frame names: bare when the name is unique across bodies, sites and
    // cameras, else prefixed by the kind (MuJoCo keeps one namespace per kind).
    let mut count: HashMap<&str, usize> = HashMap::new();
    for (b, _) in &bodies {
        for n in b
            .name
            .iter()
            .chain(b.sites.iter().filter_map(|s| s.name.as_ref()))
            .chain(b.cameras.iter().filter_map(|c| c.name.as_ref()))
        {
            *count.entry(n.as_str()).or_default() += 1;
        }
    }
    let mut frame_names = Names::default();
    for (n, c) in &count {
        if *c == 1 {
            frame_names.0.insert(n.to_string());
        }
    }
    let mut frame_name = |kind: &str, name: &Option<String>, id: usize| -> String {
        match name {
            Some(n) if count.get(n.as_str()) == Some(&1) => n.clone(),
            Some(n) => frame_names.fresh(&format!("{kind}:{n}")),
            None => frame_names.fresh(&format!("{kind}_{id}")),
        }
    };
    let link_names: Vec<String> = bodies
        .iter()
        .enumerate()
        .map(|(i, (b, _))| frame_name("body", &b.name, i))
        .collect();
    // `body:NAME`, `site:NAME`, `camera:NAME` always address the frame, also
    // where the bare name does (added to the model after it is built).
    let mut aliases: Vec<(String, String)> = Vec::new();
    for (i, (b, _)) in bodies.iter().enumerate() {
        if let Some(n) = &b.name {
            aliases.push((format!("body:{n}"), link_names[i].clone()));
        }
    }
    let mut site_id = 0;
    let mut camera_id = 0;
    let mut frames = Vec::new();
    // Each frame's element (a body's, a site's, a camera's), to place builder errors.
    let mut frame_at: HashMap<String, At> = link_names
        .iter()
        .zip(&bodies)
        .map(|(n, (b, _))| (n.clone(), b.at))
        .collect();
    for (i, (b, _)) in bodies.iter().enumerate() {
        for s in &b.sites {
            let f = frame_name("site", &s.name, site_id);
            if let Some(n) = &s.name {
                aliases.push((format!("site:{n}"), f.clone()));
            }
            frame_at.insert(f.clone(), s.at);
            frames.push((f, i, s.body_t_frame));
            site_id += 1;
        }
        for c in &b.cameras {
            let f = frame_name("camera", &c.name, camera_id);
            if let Some(n) = &c.name {
                aliases.push((format!("camera:{n}"), f.clone()));
            }
            frame_at.insert(f.clone(), c.at);
            frames.push((f, i, c.body_t_frame));
            camera_id += 1;
        }
    }
    // Joint names: MuJoCo's where given, generated ones that cannot clash.
    let mut joint_names = Names::default();
    for (b, _) in &bodies {
        for j in &b.joints {
            if let Some(n) = &j.name {
                if !joint_names.0.insert(n.clone()) {
                    // Reported here, at the element; the builder's own
                    // DuplicateJoint is left out below.
                    files.report(files.error(j.at, format!("duplicate joint name '{n}'")))?;
                }
            }
        }
    }
    let mut builder = ModelBuilder::new(name);
    let mut internal = Names(link_names.iter().cloned().collect());
    let mut qpos0 = Vec::new();
    let mut joint_id = 0;
    // Each builder joint's element (a weld's: its body), to place builder errors.
    let mut joint_at: Vec<At> = Vec::new();
    for (i, (b, parent)) in bodies.iter().enumerate() {
        builder.add_link(
            Link {
                name: link_names[i].clone(),
                visuals: b.geoms.clone(),
                ..Default::default()
            },
            true,
        );
        let Some(parent) = *parent else { continue };
        let mut prev = link_names[parent].clone();
        let mut pending = b.parent_t_body;
        if let Some(free) = b.joints.iter().find(|j| j.kind == JointKind::Free) {
            // MuJoCo: a free joint only on a body of the world, alone; its
            // qpos is the body's world pose (the body's pos and quat only
            // give qpos0).
            if parent != 0 {
                return Err(files.error(
                    free.at,
                    format!(
                        "free joint in body '{}', which is not a child of the world (MuJoCo allows free joints only in top-level bodies)",
                        link_names[i]
                    ),
                ));
            }
            if b.joints.len() > 1 {
                return Err(files.error(
                    free.at,
                    format!(
                        "body '{}' has a free joint and other joints (MuJoCo allows a free joint only alone)",
                        link_names[i]
                    ),
                ));
            }
            pending = Pose::IDENTITY;
        }
        for (k, j) in b.joints.iter().enumerate() {
            let jname = match &j.name {
                Some(n) => n.clone(),
                None => joint_names.fresh(&format!("joint_{joint_id}")),
            };
            joint_id += 1;
            let last = k + 1 == b.joints.len();
            let anchor = if matches!(j.kind, JointKind::Slide | JointKind::Free) {
                [0.0; 3]
            } else {
                j.pos
            };
            let child = if last && anchor == [0.0; 3] {
                link_names[i].clone()
            } else {
                let l = internal.fresh(&format!("{}#{}", link_names[i], jname));
                builder.add_link(
                    Link {
                        name: l.clone(),
                        ..Default::default()
                    },
                    false,
                );
                l
            };
            let origin = pending * Pose::from_translation(anchor);
            let spec = joint_spec(
                j,
                jname,
                &prev,
                &child,
                origin,
                &b.parent_t_body,
                &mut qpos0,
            );
            builder.add_joint(spec);
            joint_at.push(j.at);
            pending = Pose::from_translation(anchor.map(|v| -v));
            prev = child;
        }
        if prev != link_names[i] {
            let weld = joint_names.fresh(&format!("{}_fixed", link_names[i]));
            builder.add_joint(
                JointSpec::of_type(weld, JointType::Fixed)
                    .between(prev, link_names[i].clone())
                    .origin(ConstTransform::from_pose(pending))
                    .axis([1.0, 0.0, 0.0]),
            );
            joint_at.push(b.at);
        }
    }
    for (n, link, placement) in frames {
        builder.add_frame(
            n,
            link_names[link].clone(),
            ConstTransform::from_pose(placement),
        );
    }
    // Every builder problem at its element (in check mode, all of them).
    let place = |error: crate::error::ModelError| -> Error {
        use crate::error::{ModelError, Subject};
        let at = match &error {
            ModelError::FrameReachOverflow { frame }
            | ModelError::NotFinite {
                subject: Subject::Frame(frame),
                ..
            } => frame_at.get(frame).copied(),
            other => other.joint().and_then(|j| joint_at.get(j.index)).copied(),
        };
        Error::Model {
            location: Some(files.location(at.unwrap_or(world.at))),
            error: Box::new(error),
        }
    };
    let model = builder
        .build_reporting(&mut |e| match e {
            crate::error::ModelError::DuplicateJoint { .. } if files.checking.is_some() => Ok(()),
            e => files.report(place(e)),
        })
        .map_err(|e| match e {
            Error::Model {
                location: None,
                error,
            } => place(*error),
            other => other,
        })?;
    // An alias that is the frame's own name, or (a body called `site:x`)
    // another frame's, is left out: the real name wins.
    let aliases: Vec<(String, crate::FrameId)> = aliases
        .into_iter()
        .filter(|(alias, _)| !model.has_frame(alias))
        .filter_map(|(alias, f)| model.frame_id(&f).ok().map(|i| (alias, i)))
        .collect();
    let model = model.with_frame_aliases(aliases)?;
    Ok((model, qpos0))
}

fn collect<'a>(b: &'a RawBody, parent: Option<usize>, out: &mut Vec<(&'a RawBody, Option<usize>)>) {
    let me = out.len();
    out.push((b, parent));
    for c in &b.children {
        collect(c, Some(me), out);
    }
}

/// The model joint of one MuJoCo joint, and its qpos0 entries.
fn joint_spec(
    j: &RawJoint,
    name: String,
    parent: &str,
    child: &str,
    origin: Pose,
    parent_t_body: &Pose,
    qpos0: &mut Vec<f64>,
) -> JointSpec {
    let origin = ConstTransform::from_pose(origin);
    let joint_type = match j.kind {
        JointKind::Hinge if j.limits.is_some() => JointType::Revolute,
        JointKind::Hinge => JointType::Continuous,
        JointKind::Slide => JointType::Prismatic,
        JointKind::Ball => JointType::Ball,
        JointKind::Free => JointType::Free,
    };
    let mut spec = JointSpec::of_type(name, joint_type)
        .between(parent, child)
        .origin(origin)
        .axis(j.axis);
    match joint_type {
        // qpos0: no rotation (ball); the body's declared pose (free).
        JointType::Ball => qpos0.extend([1.0, 0.0, 0.0, 0.0]),
        JointType::Free => {
            let q = crate::orientation::Quaternion::from_rotation(&parent_t_body.rotation);
            qpos0.extend(parent_t_body.translation);
            qpos0.extend([q.w, q.x, q.y, q.z]);
        }
        _ => {
            if let Some([lo, hi]) = j.limits {
                spec = spec.with_limits(lo, hi);
            }
            // MuJoCo moves the body by qpos − ref (qpos0 = ref).
            spec.offset = -j.reference;
            qpos0.push(j.reference);
        }
    }
    spec
}
