//! `<worldbody>` into a tree of bodies with their joints, sites, cameras and
//! geoms, placements already composed through `<frame>` elements and
//! default classes resolved.

use super::compiler::Compiler;
use super::defaults::{merged, Classes};
use super::numbers::{fixed, numbers};
use super::orientation::{placement, z_axis};
use super::source::{At, Attr, El, Files};
use crate::error::Result;
use crate::model::{Geometry, Material, Shape};
use crate::pose::{norm, Pose, Vec3};
use std::collections::HashMap;

/// MuJoCo's joint types.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum JointKind {
    /// Rotation about the axis through the anchor.
    Hinge,
    /// Translation along the axis.
    Slide,
    /// Free rotation about the anchor (quaternion w x y z in qpos).
    Ball,
    /// Free motion (position and quaternion in qpos).
    Free,
}

/// One `<joint>` or `<freejoint>`, classes applied, angles in radians.
#[derive(Clone, Debug)]
pub(super) struct RawJoint {
    pub name: Option<String>,
    pub kind: JointKind,
    /// Anchor in the body frame.
    pub pos: Vec3,
    pub axis: Vec3,
    /// Range when the joint is limited.
    pub limits: Option<[f64; 2]>,
    /// MuJoCo's `ref`: the qpos at which the body has its declared placement.
    pub reference: f64,
    pub at: At,
}

/// A site or camera: a named frame on its body.
#[derive(Clone, Debug)]
pub(super) struct RawFrame {
    pub name: Option<String>,
    pub body_t_frame: Pose,
    pub at: At,
}

/// One `<body>` (or the world body).
#[derive(Clone, Debug, Default)]
pub(super) struct RawBody {
    pub name: Option<String>,
    pub parent_t_body: Pose,
    pub joints: Vec<RawJoint>,
    pub sites: Vec<RawFrame>,
    pub cameras: Vec<RawFrame>,
    pub geoms: Vec<Geometry>,
    pub children: Vec<RawBody>,
    pub at: At,
}

/// What the walk needs besides the element.
pub(super) struct Context<'a> {
    pub files: &'a Files,
    pub classes: &'a Classes,
    pub compiler: &'a Compiler,
    /// Mesh asset name → file (resolved against meshdir).
    pub meshes: &'a HashMap<String, (String, Vec3)>,
    /// Material asset name → rgba.
    pub materials: &'a HashMap<String, [f64; 4]>,
}

/// Reads all `<worldbody>` children of the root into the world body.
pub(super) fn read_world(cx: &Context, root: &El) -> Result<RawBody> {
    let mut world = RawBody {
        name: Some("world".into()),
        ..Default::default()
    };
    for wb in root.children_named("worldbody") {
        for a in &wb.attrs {
            if a.name == "childclass" {
                return Err(cx.files.error(a.at, "<worldbody> cannot have a childclass"));
            }
        }
        read_contents(cx, wb, &mut world, "main", &Pose::IDENTITY, true)?;
    }
    Ok(world)
}

/// The class an element uses: its own `class`, else the enclosing childclass.
fn class_of<'e>(cx: &Context, el: &'e El, inherited: &'e str) -> Result<&'e str> {
    match el.attr("class") {
        Some(a) => {
            if !cx.classes.has(&a.value) {
                return Err(cx
                    .files
                    .error(a.at, format!("unknown default class '{}'", a.value)));
            }
            Ok(&a.value)
        }
        None => Ok(inherited),
    }
}

fn childclass<'e>(cx: &Context, el: &'e El, inherited: &'e str) -> Result<&'e str> {
    match el.attr("childclass") {
        Some(a) => {
            if !cx.classes.has(&a.value) {
                return Err(cx
                    .files
                    .error(a.at, format!("unknown default class '{}'", a.value)));
            }
            Ok(&a.value)
        }
        None => Ok(inherited),
    }
}

fn name_of(el: &El) -> Option<String> {
    el.attr("name")
        .map(|a| a.value.clone())
        .filter(|n| !n.is_empty())
}

/// The children of a body or frame `el` into `body`; `body_t_el` places `el` in the body.
fn read_contents(
    cx: &Context,
    el: &El,
    body: &mut RawBody,
    class: &str,
    body_t_el: &Pose,
    world: bool,
) -> Result<()> {
    // In check mode an element with an error is reported and left out.
    for c in &el.children {
        if let Err(e) = read_child(cx, c, body, class, body_t_el, world) {
            cx.files.report(e)?;
        }
    }
    Ok(())
}

/// One child `c` of a body or frame into `body` (see [`read_contents`]).
fn read_child(
    cx: &Context,
    c: &El,
    body: &mut RawBody,
    class: &str,
    body_t_el: &Pose,
    world: bool,
) -> Result<()> {
    {
        match c.name.as_str() {
            "body" => {
                let cc = childclass(cx, c, class)?;
                let what = format!(
                    "<body{}>",
                    name_of(c).map(|n| format!(" '{n}'")).unwrap_or_default()
                );
                let own = placement(cx.files, &c.attrs, &[], cx.compiler, &what)?;
                let mut child = RawBody {
                    name: name_of(c),
                    parent_t_body: *body_t_el * own,
                    at: c.at,
                    ..Default::default()
                };
                if child.name.as_deref() == Some("world") {
                    return Err(cx.files.error(
                        c.at,
                        "a body cannot be called 'world' (MuJoCo's world body has that name)",
                    ));
                }
                read_contents(cx, c, &mut child, cc, &Pose::IDENTITY, false)?;
                body.children.push(child);
            }
            "frame" => {
                let cc = childclass(cx, c, class)?;
                let own = placement(cx.files, &c.attrs, &[], cx.compiler, "<frame>")?;
                read_contents(cx, c, body, cc, &(*body_t_el * own), world)?;
            }
            "joint" | "freejoint" => {
                if world {
                    return Err(cx.files.error(
                        c.at,
                        format!("<{}> in <worldbody>: the world body cannot move", c.name),
                    ));
                }
                body.joints.push(read_joint(cx, c, class)?);
            }
            "site" | "camera" => {
                let cl = class_of(cx, c, class)?;
                let defaults = cx.classes.get(cx.files, cl, &c.name, c.at)?;
                let what = format!(
                    "<{}{}>",
                    c.name,
                    name_of(c).map(|n| format!(" '{n}'")).unwrap_or_default()
                );
                let p = placement(cx.files, &c.attrs, defaults, cx.compiler, &what)?;
                let f = RawFrame {
                    name: name_of(c),
                    body_t_frame: *body_t_el * p,
                    at: c.at,
                };
                if c.name == "site" {
                    body.sites.push(f);
                } else {
                    body.cameras.push(f);
                }
            }
            "geom" => {
                let cl = class_of(cx, c, class)?;
                let defaults = cx.classes.get(cx.files, cl, "geom", c.at)?;
                if let Some(g) = read_geom(cx, c, defaults)? {
                    let mut g = g;
                    g.origin = *body_t_el * g.origin;
                    body.geoms.push(g);
                }
            }
            // These generate bodies and joints; ignoring them would be a wrong tree.
            "replicate" | "attach" | "composite" | "flexcomp" => {
                return Err(cx.files.error(
                    c.at,
                    format!("<{}> is not supported (it adds bodies and joints); expand it with MuJoCo first (mj_saveLastXML)", c.name),
                ));
            }
            _ => {}
        }
    }
    Ok(())
}

fn read_joint(cx: &Context, el: &El, class: &str) -> Result<RawJoint> {
    let files = cx.files;
    let name = name_of(el);
    let what = format!(
        "<{}{}>",
        el.name,
        name.as_ref().map(|n| format!(" '{n}'")).unwrap_or_default()
    );
    if el.name == "freejoint" {
        return Ok(RawJoint {
            name,
            kind: JointKind::Free,
            pos: [0.0; 3],
            axis: [0.0, 0.0, 1.0],
            limits: None,
            reference: 0.0,
            at: el.at,
        });
    }
    let cl = class_of(cx, el, class)?;
    let attrs = merged(cx.classes.get(files, cl, "joint", el.at)?, &el.attrs);
    let get = |n: &str| attrs.iter().find(|a| a.name == n);
    let kind = match get("type").map(|a| (a.value.trim(), a.at)) {
        None | Some(("hinge", _)) => JointKind::Hinge,
        Some(("slide", _)) => JointKind::Slide,
        Some(("ball", _)) => JointKind::Ball,
        Some(("free", _)) => JointKind::Free,
        Some((t, at)) => {
            return Err(files.error(
                at,
                format!("{what}: unknown joint type '{t}' (hinge, slide, ball or free)"),
            ))
        }
    };
    let vec3 = |n: &str, d: Vec3| -> Result<Vec3> {
        match get(n) {
            Some(a) => fixed::<3>(files, a, &what),
            None => Ok(d),
        }
    };
    let pos = vec3("pos", [0.0; 3])?;
    let axis = vec3("axis", [0.0, 0.0, 1.0])?;
    if matches!(kind, JointKind::Hinge | JointKind::Slide) && norm(axis) < 1e-14 {
        let at = get("axis").map(|a| a.at).unwrap_or(el.at);
        return Err(files.error(at, format!("{what}: zero axis")));
    }
    let angular = kind == JointKind::Hinge;
    let unit = if angular {
        cx.compiler.angle_to_rad
    } else {
        1.0
    };
    let range = match get("range") {
        Some(a) => {
            let [lo, hi] = fixed::<2>(files, a, &what)?;
            Some(([lo * unit, hi * unit], a))
        }
        None => None,
    };
    let limited = match get("limited").map(|a| (a.value.trim(), a.at)) {
        None | Some(("auto", _)) => match (&range, cx.compiler.autolimits) {
            (Some((_, a)), false) => {
                // MuJoCo refuses this too: with autolimits off, `range` needs `limited`.
                return Err(files.error(
                    a.at,
                    format!("{what}: has 'range' but not 'limited', and <compiler autolimits=\"false\">; say limited=\"true\" or \"false\""),
                ));
            }
            (r, _) => r.is_some(),
        },
        Some(("true", _)) => true,
        Some(("false", _)) => false,
        Some((v, at)) => {
            return Err(files.error(
                at,
                format!("{what}: limited: '{v}' is not 'true', 'false' or 'auto'"),
            ))
        }
    };
    let limits = match (limited, range) {
        (true, Some((r, a))) => {
            if r[0] > r[1] && kind != JointKind::Ball {
                return Err(files.error(
                    a.at,
                    format!(
                        "{what}: range: lower {} must not exceed upper {}",
                        r[0] / unit,
                        r[1] / unit
                    ),
                ));
            }
            Some(r)
        }
        (true, None) => {
            return Err(files.error(el.at, format!("{what}: limited=\"true\" but no range")));
        }
        _ => None,
    };
    let reference = match get("ref") {
        Some(a) => fixed::<1>(files, a, &what)?[0] * unit,
        None => 0.0,
    };
    Ok(RawJoint {
        name,
        kind,
        pos,
        axis,
        limits,
        reference,
        at: el.at,
    })
}

/// A geom as a visual; `None` for kinds with no shape here (plane, hfield, sdf).
fn read_geom(cx: &Context, el: &El, class: &[Attr]) -> Result<Option<Geometry>> {
    let files = cx.files;
    let attrs = merged(class, &el.attrs);
    let get = |n: &str| attrs.iter().find(|a| a.name == n);
    let name = name_of(el);
    let what = format!(
        "<geom{}>",
        name.as_ref().map(|n| format!(" '{n}'")).unwrap_or_default()
    );
    let mesh = get("mesh").map(|a| a.value.clone());
    let kind = match get("type") {
        Some(a) => a.value.trim().to_string(),
        None if mesh.is_some() => "mesh".into(),
        None => "sphere".into(),
    };
    let size = match get("size") {
        Some(a) => numbers(files, a, &what, 1, 3)?,
        None => vec![],
    };
    let s = |i: usize| size.get(i).copied().unwrap_or(0.0);
    let mut origin = placement(files, &el.attrs, class, cx.compiler, &what)?;
    // fromto: centre between the points, z along them, half-length from them.
    let mut half_length = s(1);
    if let Some(a) = get("fromto") {
        let v = fixed::<6>(files, a, &what)?;
        let d = [v[3] - v[0], v[4] - v[1], v[5] - v[2]];
        half_length = 0.5 * norm(d);
        let centre = [
            0.5 * (v[0] + v[3]),
            0.5 * (v[1] + v[4]),
            0.5 * (v[2] + v[5]),
        ];
        let rotation = if half_length > 0.0 {
            z_axis(d)
        } else {
            crate::pose::IDENTITY_ROTATION
        };
        origin = Pose::new(rotation, centre);
    }
    let shape = match kind.as_str() {
        "sphere" | "ellipsoid" => Shape::Sphere { radius: s(0) },
        "capsule" | "cylinder" => Shape::Cylinder {
            radius: s(0),
            length: 2.0 * half_length,
        },
        "box" => Shape::Box {
            size: [2.0 * s(0), 2.0 * s(1), 2.0 * s(2)],
        },
        "mesh" => {
            let Some(m) = mesh else {
                return Err(files.error(
                    el.at,
                    format!("{what}: type=\"mesh\" without a 'mesh' attribute"),
                ));
            };
            let Some((file, scale)) = cx.meshes.get(&m) else {
                let at = get("mesh").map(|a| a.at).unwrap_or(el.at);
                return Err(files.error(at, format!("{what}: no <mesh> asset called '{m}'")));
            };
            Shape::Mesh {
                filename: file.clone(),
                scale: *scale,
            }
        }
        _ => return Ok(None),
    };
    // Finite numbers can make infinite sizes (a fromto 1e308 long, a size
    // of 1e308 doubled): refused here, at the attribute, not in an export.
    let dims: Vec<f64> = match &shape {
        Shape::Sphere { radius } => vec![*radius],
        Shape::Cylinder { radius, length } => vec![*radius, *length],
        Shape::Box { size } => size.to_vec(),
        _ => vec![],
    };
    if dims
        .iter()
        .chain(&origin.translation)
        .any(|x| !x.is_finite())
    {
        let attr = get("fromto").or(get("size"));
        let at = attr.map(|a| a.at).unwrap_or(el.at);
        let name = attr.map(|a| a.name.as_str()).unwrap_or("size");
        return Err(files.error(
            at,
            format!("{what}: {name}: the geom's size or centre overflows (not a finite number)"),
        ));
    }
    let rgba = match get("rgba") {
        Some(a) => Some(fixed::<4>(files, a, &what)?),
        None => get("material").and_then(|a| cx.materials.get(&a.value).copied()),
    };
    Ok(Some(Geometry {
        name,
        origin,
        shape,
        material: rgba.map(|rgba| Material {
            name: get("material").map(|a| a.value.clone()),
            rgba: Some(rgba),
            texture: None,
        }),
    }))
}
