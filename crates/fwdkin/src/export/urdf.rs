//! Writing any model as URDF.
//!
//! The URDF loads back (with the URDF front end) to the same forward
//! kinematics for every frame of the model, with the same joint variables in
//! the same order:
//! - every named frame of the model becomes a URDF link of the same name: a
//!   link's first frame with identity placement names the link itself, every
//!   other frame is a link of its own on a fixed joint at its placement;
//! - links that carry no identity-placed frame (a DH table's joint bodies, an
//!   ETS chain's intermediate bodies) and a `world` link for a non-identity
//!   base get generated names, made unique against every other name;
//! - joints keep their names, types, axes, limits (`effort` and `velocity`
//!   where known), mimics, `<dynamics>`, `<calibration>` and
//!   `<safety_controller>`; a joint's offset is folded into its origin and a
//!   flip into its axis (URDF has neither); floating and planar joints are
//!   written as such; a helical joint (no URDF type) becomes a revolute joint
//!   of the same name followed by a prismatic joint that mimics it with the
//!   pitch as multiplier; a ball or free joint (a quaternion in q) has no
//!   URDF form and is refused by name;
//! - the free joints come first, in the order of the model's variables, so
//!   that the file order (URDF's variable order) is the model's.
//!
//! An origin whose elementary sequence is already of URDF's form (`Tx Ty Tz
//! Rz Ry Rx`, any of them left out, numeric) is written with its own numbers,
//! so a URDF round-trips exactly; any other origin is written from its value
//! (`xyz` and the `rpy` of its rotation, accurate to a few 1e-16).
//! So that every URDF tool accepts the file (urdfdom's `check_urdf`,
//! roboticstoolbox, ...): a `<limit>` always carries `effort` and `velocity`
//! (the model's values, else 0 with a comment saying they are unknown); a
//! revolute (or helical) joint without position limits is written as
//! `continuous`; a prismatic joint without position limits gets
//! `lower="-1.7976931348623157e308" upper="1.7976931348623157e308"`
//! (URDF has no unlimited prismatic joint; fwdkin reads these back as no
//! limits).
//! Links keep their `<inertial>`, `<visual>` and `<collision>` data, and
//! visuals their `<material>`.

use super::Written;
use crate::diagnostic::Diagnostic;
use crate::elementary::{Axis, ConstTransform, Elementary};
use crate::error::Result;
use crate::model::{Geometry, Joint, JointExtras, JointType, Model, Shape};
use crate::pose::{Pose, Rotation, Vec3};
use std::collections::HashSet;
use std::fmt::Write;

/// The model as a URDF document, with a warning for each kept equality
/// constraint (MJCF `<equality>`) that URDF cannot hold: a linear `<joint>`
/// equality `q1 − q1₀ = a0 + a1 (q2 − q2₀)` becomes a `<mimic>` on joint1
/// (which then has no variable of its own in the URDF); any other equality is
/// left out, with a warning naming it.
///
/// Errors if the model has symbolic parameters without values
/// ([`crate::Error::Unbound`]): URDF holds numbers only.
///
/// ```
/// let model = fwdkin::load("builtin:planar2r").unwrap();
/// let text = fwdkin::export::urdf::to_urdf(&model).unwrap().text;
/// let path = std::env::temp_dir().join(format!("planar2r-{}.urdf", std::process::id()));
/// std::fs::write(&path, &text).unwrap();
/// let back = fwdkin::load(path.to_str().unwrap()).unwrap(); // read back as any URDF
/// # std::fs::remove_file(&path).unwrap();
/// let q = [0.3, -0.5];
/// let a = model.frame_pose(&q, "tool").unwrap();
/// let b = back.frame_pose(&q, "tool").unwrap();
/// assert!(a.max_abs_diff(&b) < 1e-12);
/// ```
pub fn to_urdf(model: &Model) -> Result<Written> {
    model.require_numeric()?;
    check_names(model)?;
    // URDF has no joint whose q is a quaternion: three revolute joints (or
    // `floating`'s roll-pitch-yaw) would change q and meet gimbal lock, so
    // the file would not be this model; refused by name instead.
    if let Some(j) = model
        .joints()
        .iter()
        .find(|j| j.joint_type.has_quaternion())
    {
        return Err(crate::Error::unsupported(
            format!("joint '{}' is a {} joint", j.name, j.joint_type.name()),
            "URDF has no joint with a quaternion (its q would change), \
             so the model cannot be written as URDF; write it as MJCF (export::mjcf) instead",
        ));
    }
    let (mimics, warnings) = equality_mimics(model);
    let mut w = Writer::new(model);
    w.equality_mimics = mimics;
    Ok(Written {
        text: w.write()?,
        diagnostics: warnings,
    })
}

/// MuJoCo's qpos0 of a joint's variable as the MJCF exporter writes it
/// (`ref`): the q at which the joint is at its origin.
fn reference(joint: &Joint) -> f64 {
    if joint.flip {
        joint.offset
    } else {
        -joint.offset
    }
}

/// `joint1 name → (joint2 name, multiplier, offset)`.
type Mimics = std::collections::HashMap<String, (String, f64, f64)>;

/// `<mimic>`s from the model's linear joint equalities, by joint1's name:
/// `(joint2, multiplier, offset)` with `q1 = multiplier · q2 + offset`
/// (MuJoCo's `y − y0 = a0 + a1 (x − x0)`, `y0`, `x0` the joints' qpos0), and
/// warnings for the equalities that are not written.
fn equality_mimics(model: &Model) -> (Mimics, Vec<Diagnostic>) {
    let mut out = Mimics::default();
    let mut warnings = Vec::new();
    let single = |name: &str| {
        model
            .joint_id(name)
            .ok()
            .map(|j| &model.joints()[j.index()])
            .filter(|j| j.joint_type.dof() == 1 && j.mimic.is_none() && j.variable.is_some())
    };
    for e in model.equalities() {
        let skip = |why: &str| {
            let what = e.describe();
            let message = format!("{what} is not written to URDF: {why}");
            Diagnostic::warning(None, what, message)
        };
        let Some((j1, j2, a0, a1)) = e.linear_joint_coupling() else {
            warnings.push(skip("URDF holds only linear joint couplings (as <mimic>)"));
            continue;
        };
        if j2.is_empty() {
            warnings.push(skip("a joint held at a value has no URDF form"));
            continue;
        }
        let (Some(y), Some(x)) = (single(&j1), single(&j2)) else {
            warnings.push(skip(
                "both joints must be single-variable joints of the model",
            ));
            continue;
        };
        // A joint mimics one joint; following mimics must not come back to it.
        let mut at = j2.clone();
        let mut cycle = at == j1;
        while let Some((next, _, _)) = out.get(&at) {
            at = next.clone();
            cycle |= at == j1;
        }
        if out.contains_key(&j1) || cycle {
            warnings.push(skip(
                "joint1 already follows another joint, or the couplings form a cycle",
            ));
            continue;
        }
        let offset = reference(y) + a0 - a1 * reference(x);
        out.insert(j1, (j2, a1, offset));
    }
    (out, warnings)
}

/// XML 1.0 cannot hold most control characters, not even as `&#...;`, and
/// `${`/`$(` would make the file read as xacro.
fn check_names(model: &Model) -> Result<()> {
    let bad = |s: &str| {
        s.chars().any(|c| {
            (c.is_control() && !matches!(c, '\t' | '\n' | '\r'))
                || matches!(c, '\u{fffe}' | '\u{ffff}')
        })
    };
    let names = std::iter::once(model.name())
        .chain(model.frames().iter().map(|f| f.name.as_str()))
        .chain(model.joints().iter().map(|j| j.name.as_str()))
        .chain(model.links().iter().map(|l| l.name.as_str()))
        .chain(model.links().iter().flat_map(|l| {
            l.visuals.iter().chain(&l.collisions).flat_map(|g| {
                let file = match &g.shape {
                    Shape::Mesh { filename, .. } => Some(filename.as_str()),
                    _ => None,
                };
                g.name.as_deref().into_iter().chain(file)
            })
        }));
    for n in names {
        if bad(n) {
            return Err(crate::Error::unsupported(
                format!("cannot write {n:?} as URDF"),
                "XML cannot hold its control characters",
            ));
        }
        // Plain URDF has no escape for these: fwdkin's reader (and a user's
        // tools) would take the written file for unexpanded xacro.
        if n.contains("${") || n.contains("$(") {
            return Err(crate::Error::unsupported(
                format!("cannot write {n:?} as URDF"),
                "'${' and '$(' in a URDF attribute read as a xacro expression",
            ));
        }
    }
    Ok(())
}

/// The roll, pitch and yaw of a rotation, `R = Rz(yaw)·Ry(pitch)·Rx(roll)`.
///
/// Yaw comes from the first column; roll and pitch from `Rz(yaw)ᵀ·R`, whose
/// entries stay well conditioned near pitch = ±π/2, so the angles rebuild
/// `R` to a few 1e-16 everywhere (at pitch = ±π/2 yaw is taken as 0).
pub fn rpy_of(r: &Rotation) -> [f64; 3] {
    let yaw = if r[0][0].abs() < 1e-300 && r[1][0].abs() < 1e-300 {
        0.0
    } else {
        r[1][0].atan2(r[0][0])
    };
    let (s, c) = yaw.sin_cos();
    // m = Rz(yaw)ᵀ · R = Ry(pitch) · Rx(roll).
    let row = |i: usize| {
        [
            c * r[0][i] + s * r[1][i],
            -s * r[0][i] + c * r[1][i],
            r[2][i],
        ]
    };
    let (c0, c1, c2) = (row(0), row(1), row(2));
    // Columns of m: c0 = (cp, 0, -sp), c1 = (sp sr, cr, cp sr), c2 = (sp cr, -sr, cp cr).
    let pitch = (-c0[2]).atan2(c0[0]);
    let roll = (-c2[1]).atan2(c1[1]);
    [roll, pitch, yaw]
}

/// `xyz` and `rpy` of a constant transform: its own numbers when its
/// sequence has URDF's form, else from its value.
fn xyz_rpy(t: &ConstTransform, model: &Model) -> ([f64; 3], [f64; 3]) {
    if let Some(v) = urdf_form(t, model) {
        return v;
    }
    pose_xyz_rpy(&t.value)
}

fn pose_xyz_rpy(p: &Pose) -> ([f64; 3], [f64; 3]) {
    (p.translation, rpy_of(&p.rotation))
}

/// The numbers of a sequence `Tx Ty Tz Rz Ry Rx` (each at most once, in this
/// order, numeric), if it is one.
fn urdf_form(t: &ConstTransform, model: &Model) -> Option<([f64; 3], [f64; 3])> {
    // Slots: x, y, z translations, then yaw (z), pitch (y), roll (x).
    let pattern = [
        (false, Axis::X),
        (false, Axis::Y),
        (false, Axis::Z),
        (true, Axis::Z),
        (true, Axis::Y),
        (true, Axis::X),
    ];
    let mut slots = [0.0; 6];
    let mut next = 0;
    for e in &t.sequence {
        let (rot, axis, expr) = match e {
            Elementary::Trans(a, x) => (false, *a, x),
            Elementary::Rot(a, x) => (true, *a, x),
            Elementary::Pose(_) => return None,
        };
        let k = (next..6).find(|&k| pattern[k] == (rot, axis))?;
        slots[k] = expr.eval(model.params()).ok()?;
        next = k + 1;
    }
    Some((
        [slots[0], slots[1], slots[2]],
        [slots[5], slots[4], slots[3]],
    ))
}

/// Text escaped for XML content or an attribute value: the one escaper
/// ([`crate::escape::xml_text`]).
fn esc(s: &str) -> String {
    crate::escape::xml_text(s)
}

/// Numbers print in Rust's shortest round-trip form (`0.1`, `1e-8`).
fn num(v: f64) -> String {
    format!("{v:?}")
}

fn nums(v: &[f64]) -> String {
    v.iter().map(|&x| num(x)).collect::<Vec<_>>().join(" ")
}

struct Names {
    used: HashSet<String>,
}

impl Names {
    /// `base`, or `base_2`, `base_3`, ... : the first that is not taken.
    fn fresh(&mut self, base: &str) -> String {
        let mut name = base.to_string();
        let mut k = 2;
        while self.used.contains(&name) {
            name = format!("{base}_{k}");
            k += 1;
        }
        self.used.insert(name.clone());
        name
    }
}

struct Writer<'m> {
    model: &'m Model,
    out: String,
    link_names: Names,
    joint_names: Names,
    /// `<mimic>`s from equality constraints, by joint name (see [`equality_mimics`]).
    equality_mimics: Mimics,
}

impl<'m> Writer<'m> {
    fn new(model: &'m Model) -> Self {
        Writer {
            model,
            equality_mimics: Default::default(),
            out: String::new(),
            link_names: Names {
                used: model.frames().iter().map(|f| f.name.clone()).collect(),
            },
            joint_names: Names {
                used: model.joints().iter().map(|j| j.name.clone()).collect(),
            },
        }
    }

    fn write(mut self) -> Result<String> {
        let m = self.model;
        // Each link's URDF name: its first identity-placed frame, else generated.
        let mut named_by = vec![None; m.links().len()];
        for (f, frame) in m.frames().iter().enumerate() {
            let identity = frame.placement.is_identity() || frame.placement.value == Pose::IDENTITY;
            if identity && named_by[frame.link].is_none() {
                named_by[frame.link] = Some(f);
            }
        }
        let link_name: Vec<String> = m
            .links()
            .iter()
            .enumerate()
            .map(|(l, link)| match named_by[l] {
                Some(f) => m.frames()[f].name.clone(),
                None => self.link_names.fresh(&format!("{}_body", link.name)),
            })
            .collect();
        let _ = writeln!(self.out, "<?xml version=\"1.0\"?>");
        self.out.push_str("<!-- Written by fwdkin. -->\n");
        let _ = writeln!(self.out, "<robot name=\"{}\">", esc(m.name()));
        for (l, link) in m.links().iter().enumerate() {
            self.link(&link_name[l], link);
        }
        let base = m.base();
        if !(base.is_identity() || base.value == Pose::IDENTITY) {
            let world = self.link_names.fresh("world");
            let _ = writeln!(self.out, "  <link name=\"{}\"/>", esc(&world));
            let j = self.joint_names.fresh("world_joint");
            let (xyz, rpy) = xyz_rpy(base, m);
            self.fixed_joint(&j, &world, &link_name[0], xyz, rpy);
        }
        // Free joints first, in variable order; then the others, in tree order.
        let mut order: Vec<usize> = (0..m.joints().len()).collect();
        order.sort_by_key(|&j| m.joints()[j].variable.unwrap_or(usize::MAX));
        for j in order {
            let joint = &m.joints()[j];
            let parent = &link_name[joint.parent];
            let child = &link_name[joint.child];
            self.joint(joint, parent, child);
        }
        // Frames that do not name their link: links of their own, fixed at their placement.
        for (f, frame) in m.frames().iter().enumerate() {
            if named_by[frame.link] == Some(f) {
                continue;
            }
            let _ = writeln!(self.out, "  <link name=\"{}\"/>", esc(&frame.name));
            let j = self.joint_names.fresh(&format!("{}_joint", frame.name));
            let (xyz, rpy) = xyz_rpy(&frame.placement, m);
            self.fixed_joint(&j, &link_name[frame.link], &frame.name, xyz, rpy);
        }
        self.out.push_str("</robot>\n");
        Ok(self.out)
    }

    /// `<origin>` with the attributes that are not zero (none: no element).
    fn origin(&mut self, indent: &str, xyz: [f64; 3], rpy: [f64; 3]) {
        let mut attrs = String::new();
        if xyz != [0.0; 3] {
            let _ = write!(attrs, " xyz=\"{}\"", nums(&xyz));
        }
        if rpy != [0.0; 3] {
            let _ = write!(attrs, " rpy=\"{}\"", nums(&rpy));
        }
        if !attrs.is_empty() {
            let _ = writeln!(self.out, "{indent}<origin{attrs}/>");
        }
    }

    fn link(&mut self, name: &str, link: &crate::Link) {
        if link.inertial.is_none() && link.visuals.is_empty() && link.collisions.is_empty() {
            let _ = writeln!(self.out, "  <link name=\"{}\"/>", esc(name));
            return;
        }
        let _ = writeln!(self.out, "  <link name=\"{}\">", esc(name));
        if let Some(i) = &link.inertial {
            self.out.push_str("    <inertial>\n");
            let (xyz, rpy) = pose_xyz_rpy(&i.origin);
            self.origin("      ", xyz, rpy);
            let _ = writeln!(self.out, "      <mass value=\"{}\"/>", num(i.mass));
            let t = i.inertia;
            let _ = writeln!(
                self.out,
                "      <inertia ixx=\"{}\" ixy=\"{}\" ixz=\"{}\" iyy=\"{}\" iyz=\"{}\" izz=\"{}\"/>",
                num(t[0]),
                num(t[1]),
                num(t[2]),
                num(t[3]),
                num(t[4]),
                num(t[5])
            );
            self.out.push_str("    </inertial>\n");
        }
        for g in &link.visuals {
            self.geometry("visual", g);
        }
        for g in &link.collisions {
            self.geometry("collision", g);
        }
        self.out.push_str("  </link>\n");
    }

    fn geometry(&mut self, kind: &str, g: &Geometry) {
        match &g.name {
            Some(n) => {
                let _ = writeln!(self.out, "    <{kind} name=\"{}\">", esc(n));
            }
            None => {
                let _ = writeln!(self.out, "    <{kind}>");
            }
        }
        let (xyz, rpy) = pose_xyz_rpy(&g.origin);
        self.origin("      ", xyz, rpy);
        let shape = match &g.shape {
            Shape::Box { size } => format!("<box size=\"{}\"/>", nums(size)),
            Shape::Cylinder { radius, length } => format!(
                "<cylinder radius=\"{}\" length=\"{}\"/>",
                num(*radius),
                num(*length)
            ),
            Shape::Sphere { radius } => format!("<sphere radius=\"{}\"/>", num(*radius)),
            Shape::Mesh { filename, scale } => {
                if *scale == [1.0; 3] {
                    format!("<mesh filename=\"{}\"/>", esc(filename))
                } else {
                    format!(
                        "<mesh filename=\"{}\" scale=\"{}\"/>",
                        esc(filename),
                        nums(scale)
                    )
                }
            }
        };
        let _ = writeln!(self.out, "      <geometry>{shape}</geometry>");
        if let Some(m) = &g.material {
            self.material(m);
        }
        let _ = writeln!(self.out, "    </{kind}>");
    }

    /// A visual's `<material>`: its name, colour and texture as the model has them.
    fn material(&mut self, m: &crate::model::Material) {
        // urdfdom wants a name on every material.
        let name = m.name.as_deref().unwrap_or("");
        if m.rgba.is_none() && m.texture.is_none() {
            let _ = writeln!(self.out, "      <material name=\"{}\"/>", esc(name));
            return;
        }
        let _ = writeln!(self.out, "      <material name=\"{}\">", esc(name));
        if let Some(c) = &m.rgba {
            let _ = writeln!(self.out, "        <color rgba=\"{}\"/>", nums(c));
        }
        if let Some(t) = &m.texture {
            let _ = writeln!(self.out, "        <texture filename=\"{}\"/>", esc(t));
        }
        self.out.push_str("      </material>\n");
    }

    fn fixed_joint(&mut self, name: &str, parent: &str, child: &str, xyz: Vec3, rpy: Vec3) {
        let _ = writeln!(self.out, "  <joint name=\"{}\" type=\"fixed\">", esc(name));
        let _ = writeln!(self.out, "    <parent link=\"{}\"/>", esc(parent));
        let _ = writeln!(self.out, "    <child link=\"{}\"/>", esc(child));
        self.origin("    ", xyz, rpy);
        self.out.push_str("  </joint>\n");
    }

    fn joint(&mut self, joint: &Joint, parent: &str, child: &str) {
        let m = self.model;
        let single = joint.joint_type.dof() == 1;
        // URDF has no offset or flip: fold the offset into the origin (the
        // motion at the offset) and the flip into the axis.
        let (xyz, rpy) = if single && joint.offset != 0.0 {
            let at_offset = match joint.joint_type {
                JointType::Prismatic => {
                    let (a, o) = (joint.axis, joint.offset);
                    Pose::trans(a[0] * o, a[1] * o, a[2] * o)
                }
                // Helical: the rotation part here, the translation in its prismatic joint.
                _ => Pose::rot_axis(joint.axis, joint.offset),
            };
            pose_xyz_rpy(&(joint.origin.value * at_offset))
        } else {
            xyz_rpy(&joint.origin, m)
        };
        let axis = if single && joint.flip {
            joint.axis.map(|v| -v)
        } else {
            joint.axis
        };
        let (kind, helix) = match joint.joint_type {
            JointType::Helical { pitch } if joint.limits.is_none() => ("continuous", Some(pitch)),
            JointType::Helical { pitch } => ("revolute", Some(pitch)),
            // URDF tools require <limit> on a revolute joint: without limits it is continuous.
            JointType::Revolute if joint.limits.is_none() => ("continuous", None),
            t => (t.name(), None),
        };
        // A helical joint turns here and slides in a second joint after an internal link.
        let turn_child = match helix {
            Some(_) => self.link_names.fresh(&format!("{child}_helix")),
            None => child.to_string(),
        };
        let _ = writeln!(
            self.out,
            "  <joint name=\"{}\" type=\"{kind}\">",
            esc(&joint.name)
        );
        let _ = writeln!(self.out, "    <parent link=\"{}\"/>", esc(parent));
        let _ = writeln!(self.out, "    <child link=\"{}\"/>", esc(&turn_child));
        self.origin("    ", xyz, rpy);
        if !matches!(joint.joint_type, JointType::Fixed | JointType::Floating) {
            let _ = writeln!(self.out, "    <axis xyz=\"{}\"/>", nums(&axis));
        }
        self.limit(joint);
        if let Some(mm) = joint.mimic {
            let _ = writeln!(
                self.out,
                "    <mimic joint=\"{}\" multiplier=\"{}\" offset=\"{}\"/>",
                esc(&m.joints()[mm.joint].name),
                num(mm.multiplier),
                num(mm.offset)
            );
        } else if let Some((followed, multiplier, offset)) = self.equality_mimics.get(&joint.name) {
            let _ = writeln!(
                self.out,
                "    <mimic joint=\"{}\" multiplier=\"{}\" offset=\"{}\"/>",
                esc(followed),
                num(*multiplier),
                num(*offset)
            );
        }
        self.extras(&joint.extras);
        self.out.push_str("  </joint>\n");
        if let Some(pitch) = helix {
            let _ = writeln!(self.out, "  <link name=\"{}\"/>", esc(&turn_child));
            let name = self.joint_names.fresh(&format!("{}_pitch", joint.name));
            let sign = if joint.flip { -1.0 } else { 1.0 };
            let _ = writeln!(
                self.out,
                "  <joint name=\"{}\" type=\"prismatic\">",
                esc(&name)
            );
            let _ = writeln!(self.out, "    <parent link=\"{}\"/>", esc(&turn_child));
            let _ = writeln!(self.out, "    <child link=\"{}\"/>", esc(child));
            let _ = writeln!(self.out, "    <axis xyz=\"{}\"/>", nums(&joint.axis));
            // Slides pitch · (±q + offset) along the axis, q the revolute joint's value.
            let _ = writeln!(
                self.out,
                "    <mimic joint=\"{}\" multiplier=\"{}\" offset=\"{}\"/>",
                esc(&joint.name),
                num(pitch * sign),
                num(pitch * joint.offset)
            );
            // URDF tools require <limit> on a prismatic joint, mimic or not.
            let _ = writeln!(
                self.out,
                "    <limit lower=\"{}\" upper=\"{}\" effort=\"0\" velocity=\"0\"/>",
                num(-f64::MAX),
                num(f64::MAX)
            );
            self.out.push_str("  </joint>\n");
        }
    }

    fn limit(&mut self, joint: &Joint) {
        let x = &joint.extras;
        let mut attrs = String::new();
        let (lower, upper) = match (joint.joint_type, joint.limits) {
            (JointType::Revolute | JointType::Prismatic | JointType::Helical { .. }, Some(l)) => {
                (Some(l.lower), Some(l.upper))
            }
            // URDF has no unlimited prismatic joint: the widest limits stand for none.
            (JointType::Prismatic, None) => (Some(-f64::MAX), Some(f64::MAX)),
            _ => (None, None),
        };
        let continuous = matches!(joint.joint_type, JointType::Continuous)
            || (matches!(
                joint.joint_type,
                JointType::Revolute | JointType::Helical { .. }
            ) && joint.limits.is_none());
        if lower.is_none() && !continuous && x.effort.is_none() && x.velocity.is_none() {
            return; // fixed, floating and planar joints need no <limit>
        }
        if continuous && x.effort.is_none() && x.velocity.is_none() {
            return; // optional on a continuous joint
        }
        if let (Some(lo), Some(hi)) = (lower, upper) {
            let _ = write!(attrs, " lower=\"{}\" upper=\"{}\"", num(lo), num(hi));
        }
        // urdfdom and roboticstoolbox require effort and velocity on every <limit>.
        let _ = write!(attrs, " effort=\"{}\"", num(x.effort.unwrap_or(0.0)));
        let _ = write!(attrs, " velocity=\"{}\"", num(x.velocity.unwrap_or(0.0)));
        if x.effort.is_none() || x.velocity.is_none() {
            self.out
                .push_str("    <!-- effort/velocity not in the model: 0 stands for unknown -->\n");
        }
        if joint.joint_type == JointType::Prismatic && joint.limits.is_none() {
            self.out.push_str(
                "    <!-- no position limits in the model: the widest numbers stand for none -->\n",
            );
        }
        let _ = writeln!(self.out, "    <limit{attrs}/>");
    }

    fn extras(&mut self, x: &JointExtras) {
        let element = |name: &str, attrs: &[(&str, Option<f64>)]| {
            let a: String = attrs
                .iter()
                .filter_map(|(n, v)| v.map(|v| format!(" {n}=\"{}\"", num(v))))
                .collect();
            (!a.is_empty()).then(|| format!("    <{name}{a}/>\n"))
        };
        let parts = [
            element(
                "dynamics",
                &[("damping", x.damping), ("friction", x.friction)],
            ),
            element(
                "calibration",
                &[
                    ("rising", x.calibration_rising),
                    ("falling", x.calibration_falling),
                ],
            ),
            element(
                "safety_controller",
                &[
                    ("soft_lower_limit", x.soft_lower_limit),
                    ("soft_upper_limit", x.soft_upper_limit),
                    ("k_position", x.k_position),
                    ("k_velocity", x.k_velocity),
                ],
            ),
        ];
        for p in parts.into_iter().flatten() {
            self.out.push_str(&p);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rebuild(rpy: [f64; 3]) -> Rotation {
        Pose::from_rpy(rpy[0], rpy[1], rpy[2]).rotation
    }

    #[test]
    fn rpy_rebuilds_the_rotation_even_near_gimbal_lock() {
        let half_pi = std::f64::consts::FRAC_PI_2;
        for &(r, p, y) in &[
            (0.1, 0.2, 0.3),
            (-2.0, 1.2, 3.0),
            (0.7, half_pi, 0.2),
            (0.7, -half_pi, -0.4),
            (0.3, half_pi - 1e-9, 1.1),
            (3.1, -half_pi + 1e-7, -2.9),
            (0.0, 0.0, std::f64::consts::PI),
        ] {
            let rot = Pose::from_rpy(r, p, y).rotation;
            let back = rebuild(rpy_of(&rot));
            let d = Pose::from_rotation(rot).max_abs_diff(&Pose::from_rotation(back));
            assert!(d < 1e-15, "({r}, {p}, {y}): off by {d:e}");
        }
        let a = rpy_of(&Pose::from_rpy(0.1, 0.2, 0.3).rotation);
        assert!((a[0] - 0.1).abs() < 1e-15 && (a[1] - 0.2).abs() < 1e-15);
    }

    #[test]
    fn generated_names_never_clash() {
        let mut n = Names {
            used: ["a_body", "a_body_2"]
                .iter()
                .map(|s| s.to_string())
                .collect(),
        };
        assert_eq!(n.fresh("a_body"), "a_body_3");
        assert_eq!(n.fresh("a_body"), "a_body_4");
        assert_eq!(n.fresh("b"), "b");
    }
}
