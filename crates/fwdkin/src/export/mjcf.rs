//! Any model as a MuJoCo MJCF document with the same kinematics.
//!
//! - Each link is a `<body>` named after it, nested as the tree is; the root
//!   link is a body under `<worldbody>` placed at the model's base (a root
//!   called `world`, as an MJCF model's, is MuJoCo's world body itself, its
//!   contents inside a `<frame>` at the base).
//! - A joint's origin is its child body's `pos`/`quat`; revolute and
//!   continuous joints are hinges, prismatic ones slides (the anchor is the
//!   body origin, `pos` is left out), with `range` from the limits. fwdkin's
//!   `v = (flip ? −q : q) + offset` becomes MuJoCo's `qpos − ref`: `ref = −offset`
//!   (flip: the axis negated and `ref = offset`), so qpos of a joint is its q.
//! - A fixed joint welds its child body (no `<joint>`). A floating joint is
//!   slides `J/x J/y J/z` and hinges `J/yaw J/pitch J/roll` about z, y, x in one
//!   body; a planar joint two slides `J/x J/y` in its plane and a hinge `J/theta`.
//!   A ball joint is `type="ball"` (its q is MuJoCo's qpos); a free joint is
//!   `type="free"` on a body right under the world at the identity (MuJoCo
//!   ignores such a body's `pos` and `quat`), elsewhere slides `J/x J/y J/z`
//!   and a ball `J/rotation` (the same 7 qpos numbers and motion).
//! - A mimic joint is a joint of its own tied by a joint `<equality>`
//!   (`polycoef="offset multiplier 0 0 0"`); MuJoCo's `mj_kinematics`, like
//!   fwdkin's MJCF reader, does not apply equalities, so its qpos entry must
//!   be set: [`qpos_from_q`] gives the whole qpos for a q.
//! - Named frames other than the links' own become `<site>`s; visual geometry
//!   becomes `<geom>`s (a box's `size` is half its sides, a cylinder's the
//!   radius and half its length; meshes become `<mesh>` assets with the file
//!   name as written) that take part in no contact; inertials with a mass
//!   become `<inertial>`. `<compiler angle="radian" boundmass boundinertia>`
//!   lets MuJoCo load a model without masses.
//!
//! Differences from URDF: qpos follows MuJoCo's body order (depth first),
//! not the model's variable order, and mimic joints have a qpos entry;
//! helical joints have no MJCF form (an error names the joint); joint
//! efforts, velocities and collision geometry are not written.
//!
//! ```
//! let model = fwdkin::builtin::load("planar2r").unwrap();
//! let xml = fwdkin::export::mjcf::to_mjcf(&model).unwrap();
//! let path = std::env::temp_dir().join(format!("planar2r-{}.xml", std::process::id()));
//! std::fs::write(&path, &xml).unwrap();
//! let back = fwdkin::load(path.to_str().unwrap()).unwrap(); // read back as any MJCF
//! # std::fs::remove_file(&path).unwrap();
//! let q = [0.3, -0.7];
//! let qpos = fwdkin::export::mjcf::qpos_from_q(&model, &q);
//! let a = model.frame_pose(&q, "link2").unwrap();
//! let b = back.frame_pose(&qpos, "link2").unwrap();
//! assert!(a.max_abs_diff(&b) < 1e-12);
//! ```

use crate::error::{Error, Result};
use crate::model::{planar_basis, Joint, JointType, Shape};
use crate::orientation::Quaternion;
use crate::pose::{Pose, IDENTITY_ROTATION};
use crate::Model;
use std::fmt::Write;

/// One MuJoCo joint of the export and where its qpos comes from.
enum Source {
    /// Joint `j`'s first value (mimics resolved), as [`Model::joint_values`] gives it.
    Value(usize),
    /// Variable `q[joint.variable + k]` of a floating or planar joint.
    Component(usize, usize),
}

/// The model as an MJCF document; errors for a helical joint (MuJoCo has none).
pub fn to_mjcf(model: &Model) -> Result<String> {
    Ok(write(model)?.0)
}

/// MuJoCo's qpos for the export of `model` at `q` (mimic joints included).
pub fn qpos_from_q(model: &Model, q: &[f64]) -> Vec<f64> {
    let Ok((_, sources)) = write(model) else {
        return Vec::new();
    };
    let mut values = vec![0.0; model.joints().len()];
    model.joint_values(q, &mut values);
    sources
        .iter()
        .map(|s| match *s {
            Source::Value(j) => values[j],
            Source::Component(j, k) => model.joints()[j].variable.map(|v| q[v + k]).unwrap_or(0.0),
        })
        .collect()
}

/// The shortest decimal that reads back as `x` (`1`, `0.333`, `6.9e-18`).
fn num(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if (1e-5..1e15).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

fn nums(v: &[f64]) -> String {
    v.iter().map(|&x| num(x)).collect::<Vec<_>>().join(" ")
}

/// Text escaped for XML content or an attribute value: the one escaper
/// ([`crate::escape::xml_text`]).
fn esc(s: &str) -> String {
    crate::escape::xml_text(s)
}

/// The `ref` a single-variable joint is written with (its qpos0).
fn mjcf_ref(joint: &Joint) -> f64 {
    if joint.flip {
        joint.offset
    } else {
        -joint.offset
    }
}

/// ` pos="..." quat="..."` of a pose, identity parts left out.
fn placement(p: &Pose) -> String {
    let mut s = String::new();
    if p.translation != [0.0; 3] {
        let _ = write!(s, " pos=\"{}\"", nums(&p.translation));
    }
    if p.rotation != IDENTITY_ROTATION {
        let q = Quaternion::from_rotation(&p.rotation);
        let _ = write!(s, " quat=\"{}\"", nums(&[q.w, q.x, q.y, q.z]));
    }
    s
}

struct Writer<'a> {
    model: &'a Model,
    out: String,
    meshes: Vec<(String, String, [f64; 3])>,
    sources: Vec<Source>,
    equalities: Vec<String>,
    children: Vec<Vec<usize>>,
    /// Body name of each link: its own unless a site takes that name.
    body_names: Vec<String>,
}

/// Whether frame `f` is written as a site (it is not simply its link's own frame).
fn is_site(model: &Model, f: &crate::model::Frame) -> bool {
    !(f.name == model.links()[f.link].name && f.placement.value == Pose::IDENTITY)
}

/// Link names as body names, renamed (`NAME_link`, ...) where a site has the
/// name or where a link other than the root is called `world`.
fn body_names(model: &Model) -> Vec<String> {
    let mut taken: std::collections::HashSet<String> = model
        .frames()
        .iter()
        .filter(|f| is_site(model, f))
        .map(|f| f.name.clone())
        .collect();
    let names: Vec<String> = model.links().iter().map(|l| l.name.clone()).collect();
    for n in &names {
        taken.insert(n.clone());
    }
    names
        .iter()
        .enumerate()
        .map(|(i, n)| {
            // MuJoCo reserves `world` for its world body (the root here when so named).
            let reserved = n == "world" && i != 0;
            let site = model
                .frames()
                .iter()
                .any(|f| &f.name == n && is_site(model, f));
            if !reserved && !site {
                return n.clone();
            }
            let mut k = 1;
            let mut cand = format!("{n}_link");
            while taken.contains(&cand) {
                k += 1;
                cand = format!("{n}_link{k}");
            }
            taken.insert(cand.clone());
            cand
        })
        .collect()
}

fn write(model: &Model) -> Result<(String, Vec<Source>)> {
    let mut children = vec![Vec::new(); model.links().len()];
    for (j, joint) in model.joints().iter().enumerate() {
        if let JointType::Helical { .. } = joint.joint_type {
            return Err(Error::unsupported(
                format!("joint '{}' is helical", joint.name),
                "MJCF has no screw joint",
            ));
        }
        children[joint.parent].push(j);
    }
    let mut w = Writer {
        model,
        out: String::new(),
        meshes: Vec::new(),
        sources: Vec::new(),
        equalities: Vec::new(),
        children,
        body_names: body_names(model),
    };
    let base = model.base().value;
    if model.links()[0].name == "world" {
        w.out.push_str("    <frame");
        w.out.push_str(&placement(&base));
        w.out.push_str(">\n");
        w.contents(0, 3);
        w.out.push_str("    </frame>\n");
    } else {
        w.body(0, &base, None, 2);
    }
    let mut doc = String::new();
    let _ = writeln!(doc, "<mujoco model=\"{}\">", esc(model.name()));
    doc.push_str(
        "  <!-- written by fwdkin: the kinematics of the model; qpos follows the body order -->\n",
    );
    doc.push_str("  <compiler angle=\"radian\" autolimits=\"true\" boundmass=\"1e-6\" boundinertia=\"1e-9\"/>\n");
    if !w.meshes.is_empty() {
        doc.push_str("  <asset>\n");
        for (name, file, scale) in &w.meshes {
            let _ = write!(
                doc,
                "    <mesh name=\"{}\" file=\"{}\"",
                esc(name),
                esc(file)
            );
            if *scale != [1.0; 3] {
                let _ = write!(doc, " scale=\"{}\"", nums(scale));
            }
            doc.push_str("/>\n");
        }
        doc.push_str("  </asset>\n");
    }
    doc.push_str("  <worldbody>\n");
    doc.push_str(&w.out);
    doc.push_str("  </worldbody>\n");
    // Equality constraints kept from an MJCF file, as they were written.
    for e in model.equalities() {
        let mut line = format!("    <{}", esc(&e.kind));
        // Default classes are not written: a `class` would name none.
        for (k, v) in e.attributes.iter().filter(|(k, _)| k != "class") {
            let _ = write!(line, " {}=\"{}\"", esc(k), esc(v));
        }
        line.push_str("/>\n");
        w.equalities.push(line);
    }
    if !w.equalities.is_empty() {
        doc.push_str("  <equality>\n");
        for e in &w.equalities {
            doc.push_str(e);
        }
        doc.push_str("  </equality>\n");
    }
    doc.push_str("</mujoco>\n");
    Ok((doc, w.sources))
}

impl Writer<'_> {
    /// `<body>` for `link`, placed at `parent_t_body`, moved by `joint`.
    fn body(&mut self, link: usize, parent_t_body: &Pose, joint: Option<usize>, depth: usize) {
        let pad = "  ".repeat(depth);
        let name = esc(&self.body_names[link]);
        let _ = writeln!(
            self.out,
            "{pad}<body name=\"{name}\"{}>",
            placement(parent_t_body)
        );
        if let Some(j) = joint {
            self.joint(j, depth + 1);
        }
        self.contents(link, depth + 1);
        let _ = writeln!(self.out, "{pad}</body>");
    }

    /// Inertial, geoms, sites and child bodies of `link`.
    fn contents(&mut self, link: usize, depth: usize) {
        let pad = "  ".repeat(depth);
        let model = self.model;
        let l = &model.links()[link];
        if let Some(i) = &l.inertial {
            if i.mass > 0.0 {
                let [ixx, ixy, ixz, iyy, iyz, izz] = i.inertia;
                let _ = writeln!(
                    self.out,
                    "{pad}<inertial pos=\"{}\"{} mass=\"{}\" fullinertia=\"{}\"/>",
                    nums(&i.origin.translation),
                    placement(&Pose::from_rotation(i.origin.rotation)),
                    num(i.mass),
                    nums(&[ixx, iyy, izz, ixy, ixz, iyz])
                );
            }
        }
        for g in &l.visuals {
            let (kind, size) = match &g.shape {
                Shape::Box { size } => ("box", nums(&size.map(|s| s / 2.0))),
                Shape::Cylinder { radius, length } => ("cylinder", nums(&[*radius, length / 2.0])),
                Shape::Sphere { radius } => ("sphere", num(*radius)),
                Shape::Mesh { filename, scale } => {
                    let mesh = format!("mesh{}", self.meshes.len());
                    self.meshes.push((mesh.clone(), filename.clone(), *scale));
                    ("mesh", mesh)
                }
            };
            let size = if kind == "mesh" {
                format!(" mesh=\"{}\"", esc(&size))
            } else {
                format!(" size=\"{size}\"")
            };
            let name = g
                .name
                .as_ref()
                .map(|n| format!(" name=\"{}\"", esc(n)))
                .unwrap_or_default();
            let rgba = g
                .material
                .as_ref()
                .and_then(|m| m.rgba)
                .map(|c| format!(" rgba=\"{}\"", nums(&c)))
                .unwrap_or_default();
            let _ = writeln!(
                self.out,
                "{pad}<geom{name} type=\"{kind}\"{size}{}{rgba} contype=\"0\" conaffinity=\"0\"/>",
                placement(&g.origin)
            );
        }
        for f in model.frames() {
            if f.link == link && is_site(model, f) {
                let _ = writeln!(
                    self.out,
                    "{pad}<site name=\"{}\"{}/>",
                    esc(&f.name),
                    placement(&f.placement.value)
                );
            }
        }
        for j in self.children[link].clone() {
            let joint = &model.joints()[j];
            let moving = joint.joint_type != JointType::Fixed;
            self.body(joint.child, &joint.origin.value, moving.then_some(j), depth);
        }
    }

    /// The `<joint>`s of model joint `j`, in its child body.
    fn joint(&mut self, j: usize, depth: usize) {
        let pad = "  ".repeat(depth);
        let joint: &Joint = &self.model.joints()[j];
        let name = esc(&joint.name);
        let a = joint.axis;
        match joint.joint_type {
            JointType::Revolute | JointType::Continuous | JointType::Prismatic => {
                let kind = if joint.joint_type == JointType::Prismatic {
                    "slide"
                } else {
                    "hinge"
                };
                let (axis, reference) = if joint.flip {
                    (a.map(|v| -v), joint.offset)
                } else {
                    (a, -joint.offset)
                };
                let mut s = format!(
                    "{pad}<joint name=\"{name}\" type=\"{kind}\" axis=\"{}\"",
                    nums(&axis)
                );
                if reference != 0.0 {
                    let _ = write!(s, " ref=\"{}\"", num(reference));
                }
                if let Some(l) = joint.limits {
                    let _ = write!(s, " range=\"{}\"", nums(&[l.lower, l.upper]));
                }
                s.push_str("/>\n");
                self.out.push_str(&s);
                self.sources.push(Source::Value(j));
                if let Some(m) = joint.mimic {
                    // q1 = k·q2 + b, and MuJoCo's y − y0 = a0 + a1 (x − x0)
                    // with y0, x0 the refs written here: a1 = k, a0 = b + k·x0 − y0.
                    let followed = &self.model.joints()[m.joint];
                    let a0 = m.offset + m.multiplier * mjcf_ref(followed) - reference;
                    self.equalities.push(format!(
                        "    <joint joint1=\"{name}\" joint2=\"{}\" polycoef=\"{} {} 0 0 0\"/>\n",
                        esc(&followed.name),
                        num(a0),
                        num(m.multiplier)
                    ));
                }
            }
            JointType::Floating => {
                // Trans(x, y, z) · Rz(yaw) · Ry(pitch) · Rx(roll), in MuJoCo's order of application.
                let parts = [
                    ("x", "slide", [1.0, 0.0, 0.0], 0),
                    ("y", "slide", [0.0, 1.0, 0.0], 1),
                    ("z", "slide", [0.0, 0.0, 1.0], 2),
                    ("yaw", "hinge", [0.0, 0.0, 1.0], 5),
                    ("pitch", "hinge", [0.0, 1.0, 0.0], 4),
                    ("roll", "hinge", [1.0, 0.0, 0.0], 3),
                ];
                for (suffix, kind, axis, k) in parts {
                    let _ = writeln!(
                        self.out,
                        "{pad}<joint name=\"{name}/{suffix}\" type=\"{kind}\" axis=\"{}\"/>",
                        nums(&axis)
                    );
                    self.sources.push(Source::Component(j, k));
                }
            }
            JointType::Planar => {
                let (u, w) = planar_basis(a);
                for (suffix, kind, axis, k) in [
                    ("x", "slide", u, 0),
                    ("y", "slide", w, 1),
                    ("theta", "hinge", a, 2),
                ] {
                    let _ = writeln!(
                        self.out,
                        "{pad}<joint name=\"{name}/{suffix}\" type=\"{kind}\" axis=\"{}\"/>",
                        nums(&axis)
                    );
                    self.sources.push(Source::Component(j, k));
                }
            }
            JointType::Ball => {
                let _ = writeln!(self.out, "{pad}<joint name=\"{name}\" type=\"ball\"/>");
                (0..4).for_each(|k| self.sources.push(Source::Component(j, k)));
            }
            JointType::Free => {
                // MuJoCo's free joint sets the body's world pose from qpos,
                // ignoring its pos and quat: exact only for a body on the
                // world at the identity; elsewhere three slides along the
                // joint frame's axes and a ball give the same motion and qpos.
                let top = joint.parent == 0
                    && self.model.links()[0].name == "world"
                    && self.model.base().value == Pose::IDENTITY
                    && joint.origin.value == Pose::IDENTITY;
                if top {
                    let _ = writeln!(self.out, "{pad}<joint name=\"{name}\" type=\"free\"/>");
                } else {
                    for (k, suffix) in ["x", "y", "z"].iter().enumerate() {
                        let mut axis = [0.0; 3];
                        axis[k] = 1.0;
                        let _ = writeln!(
                            self.out,
                            "{pad}<joint name=\"{name}/{suffix}\" type=\"slide\" axis=\"{}\"/>",
                            nums(&axis)
                        );
                    }
                    let _ = writeln!(
                        self.out,
                        "{pad}<joint name=\"{name}/rotation\" type=\"ball\"/>"
                    );
                }
                (0..7).for_each(|k| self.sources.push(Source::Component(j, k)));
            }
            JointType::Fixed | JointType::Helical { .. } => {}
        }
    }
}
