//! The viewer's JSON API. The server computes, the page draws:
//!
//! - `GET /api/model`: the model's structure, once — variables with their
//!   slider ranges, joints, links with their visuals (mesh ids), frames,
//!   mesh warnings.
//! - `GET /api/pose?q=Q1,Q2,...[&frame=F[&relative_to=R]]`: `world_T_link`
//!   of every link and `world_T_frame` of every frame (row-major 4×4, 16
//!   numbers each), each joint's world origin and axis; with `frame`, the
//!   readout of `R_T_F`: the 4×4 matrix, position + quaternion
//!   `[w, x, y, z]` and RPY, the same numbers `fwdkin fk --repr matrix|quat|rpy` prints.
//! - `GET /api/workspace?frame=F[&samples=N]`: positions of frame F over N
//!   (≤ 50 000) random samples of joint space, from `fwdkin::workspace`.
//!
//! q is in rad and m. Errors are `{"error": "..."}` with status 400.

use super::meshes::Mesh;
use crate::common::{self, Repr};
use fwdkin::model::Shape;
use fwdkin::workspace::{self, Chunk, Method, Options, RangeOverride};
use fwdkin::FrameId;
use fwdkin::{Model, Pose};
use serde_json::{json, Value};
use std::f64::consts::PI;
use std::sync::Mutex;

/// Most workspace samples one request may ask for.
pub const MAX_WORKSPACE_SAMPLES: u64 = 50_000;

/// A pose as 16 numbers, row-major.
fn flat(pose: &Pose) -> Vec<f64> {
    pose.to_matrix().iter().flatten().copied().collect()
}

/// The slider range of a variable: its limits, else ±π for an angle and
/// ±1 m for a length.
pub fn slider_range(model: &Model, variable: usize) -> (f64, f64) {
    let v = &model.variables()[variable];
    match v.limits {
        Some(l) if l.lower.is_finite() && l.upper.is_finite() && l.lower < l.upper => {
            (l.lower, l.upper)
        }
        _ if v.angular => (-PI, PI),
        _ => (-1.0, 1.0),
    }
}

fn shape_json(shape: &Shape, meshes: &[Mesh]) -> Value {
    match shape {
        Shape::Box { size } => json!({"type": "box", "size": size}),
        Shape::Cylinder { radius, length } => {
            json!({"type": "cylinder", "radius": radius, "length": length})
        }
        Shape::Sphere { radius } => json!({"type": "sphere", "radius": radius}),
        Shape::Mesh { filename, scale } => {
            let id = meshes.iter().position(|m| &m.url == filename);
            json!({"type": "mesh", "mesh": id, "scale": scale})
        }
    }
}

/// The body of `/api/model`. `title`: what the page's title shows.
pub fn model_json(model: &Model, meshes: &[Mesh], title: &str) -> Value {
    let variables: Vec<Value> = model
        .variables()
        .iter()
        .enumerate()
        .map(|(i, v)| {
            let (lo, hi) = slider_range(model, i);
            json!({
                "name": v.name,
                "joint": v.joint().index(),
                "angular": v.angular,
                "limits": v.limits.map(|l| [l.lower, l.upper]),
                "slider": [lo, hi],
            })
        })
        .collect();
    let joints: Vec<Value> = model
        .joints()
        .iter()
        .map(|j| {
            json!({
                "name": j.name,
                "type": j.joint_type.name(),
                "parent_link": j.parent().index(),
                "child_link": j.child().index(),
                "variable": j.variable().map(fwdkin::VarId::index),
                "mimic": j.mimic.map(|m| json!({
                    "joint": m.joint().index(), "multiplier": m.multiplier, "offset": m.offset
                })),
            })
        })
        .collect();
    let links: Vec<Value> = model
        .links()
        .iter()
        .map(|l| {
            let visuals: Vec<Value> = l
                .visuals
                .iter()
                .map(|g| {
                    let material = g.material.as_ref();
                    json!({
                        "name": g.name,
                        "origin": flat(&g.origin),
                        "shape": shape_json(&g.shape, meshes),
                        "rgba": material.and_then(|m| m.rgba),
                    })
                })
                .collect();
            json!({"name": l.name, "parent_joint": l.parent_joint().map(fwdkin::JointId::index), "visuals": visuals})
        })
        .collect();
    let frames: Vec<Value> = model
        .frames()
        .iter()
        .map(|f| {
            let is_link = model.links()[f.link().index()].name == f.name
                && f.placement.value.max_abs_diff(&Pose::IDENTITY) == 0.0;
            json!({"name": f.name, "link": f.link().index(), "kind": if is_link { "link" } else { "frame" }})
        })
        .collect();
    let mesh_list: Vec<Value> = meshes
        .iter()
        .map(|m| {
            let file = m
                .path
                .as_ref()
                .and_then(|p| p.file_name())
                .map(|n| n.to_string_lossy().to_string());
            json!({"url": m.url, "format": m.format, "file": file, "warning": m.warning})
        })
        .collect();
    json!({
        "name": model.name(),
        "title": title,
        "variables": variables,
        "joints": joints,
        "links": links,
        "frames": frames,
        "meshes": mesh_list,
        "has_visuals": model.links().iter().any(|l| !l.visuals.is_empty()),
        "end_effectors": model.end_effector_frames().iter().map(|f| f.index()).collect::<Vec<_>>(),
    })
}

fn bad(message: impl Into<String>) -> (u16, Value) {
    (400, json!({"error": message.into()}))
}

/// Reads `q` (comma-separated, rad and m; absent: the neutral configuration —
/// zeros, unit quaternions for ball and free joints) and checks it.
fn read_q(model: &Model, text: Option<&str>) -> Result<Vec<f64>, (u16, Value)> {
    let q = match text {
        None | Some("") => model.neutral_q(),
        Some(t) => common::parse_q(model, t).map_err(|e| bad(format!("q: {e}")))?,
    };
    model.check_q(&q).map_err(|e| bad(e.to_string()))?;
    Ok(q)
}

fn frame_index(model: &Model, name: &str) -> Result<FrameId, (u16, Value)> {
    model.frame_id(name).map_err(|e| bad(e.to_string()))
}

/// The readout of `reference_T_frame`: matrix, position + quaternion, RPY,
/// through the same functions as `fwdkin fk`.
pub fn readout(pose: &Pose) -> Result<Value, String> {
    let quat = common::pose_json(pose, Repr::Quat, false)?;
    let rpy = common::pose_json(pose, Repr::Rpy, false)?;
    Ok(json!({
        "matrix": common::pose_json(pose, Repr::Matrix, false)?,
        "p": quat["p"],
        "quat": quat["quat"],
        "rpy": rpy["rpy"],
        "rpy_singular": rpy["singular"],
    }))
}

/// The body of `/api/pose` (status, JSON).
pub fn pose(
    model: &Model,
    q: Option<&str>,
    frame: Option<&str>,
    relative_to: Option<&str>,
) -> (u16, Value) {
    let run = || -> Result<Value, (u16, Value)> {
        let q = read_q(model, q)?;
        let mut data = model.data();
        model
            .forward_kinematics(&q, &mut data)
            .map_err(|e| bad(e.to_string()))?;
        let joints: Vec<Value> = model
            .joint_placements(&data)
            .map_err(|e| bad(e.to_string()))?
            .iter()
            .map(|p| json!({"origin": p.world_T_joint.translation, "axis": p.world_axis}))
            .collect();
        let mut body = json!({
            "q": q,
            "links": data.o_m_link.iter().map(flat).collect::<Vec<_>>(),
            "frames": data.o_m_frame.iter().map(flat).collect::<Vec<_>>(),
            "joints": joints,
        });
        if let Some(name) = frame.filter(|f| !f.is_empty()) {
            let f = frame_index(model, name)?;
            let (reference, pose) = match relative_to.filter(|r| !r.is_empty() && *r != "world") {
                Some(r) => {
                    let r_index = frame_index(model, r)?;
                    let pose = data.relative_pose(r_index, f);
                    (r, pose.map_err(|e| bad(e.to_string()))?)
                }
                None => ("world", data.frame(f).map_err(|e| bad(e.to_string()))?),
            };
            let mut out = readout(&pose).map_err(bad)?;
            out["frame"] = json!(name);
            out["relative_to"] = json!(reference);
            body["readout"] = out;
        }
        Ok(body)
    };
    match run() {
        Ok(v) => (200, v),
        Err(e) => e,
    }
}

/// The body of `/api/workspace`: sampled positions of `frame`, joints
/// without limits sampled over their slider range.
pub fn workspace_points(model: &Model, frame: Option<&str>, samples: Option<&str>) -> (u16, Value) {
    let samples = match samples.map(str::parse::<u64>) {
        None => 20_000,
        Some(Ok(n)) if (1..=MAX_WORKSPACE_SAMPLES).contains(&n) => n,
        Some(_) => {
            return bad(format!(
                "samples: a whole number from 1 to {MAX_WORKSPACE_SAMPLES}"
            ))
        }
    };
    let ranges = (0..model.dof())
        .filter(|&i| model.variables()[i].limits.is_none())
        .map(|i| {
            let (lower, upper) = slider_range(model, i);
            RangeOverride {
                joint: model.variables()[i].name.clone(),
                lower,
                upper,
            }
        })
        .collect();
    let options = Options {
        frame: frame.filter(|f| !f.is_empty()).map(str::to_string),
        method: Method::Random,
        samples,
        seed: 0,
        ranges,
    };
    let points = Mutex::new(Vec::<(u64, Vec<[f64; 3]>)>::new());
    let observer = |c: &Chunk<'_>| {
        if let Ok(mut p) = points.lock() {
            p.push((c.first, c.positions.to_vec()));
        }
    };
    match workspace::sample(model, &options, Some(&observer)) {
        Ok(ws) => {
            let mut chunks = points.into_inner().unwrap_or_default();
            chunks.sort_by_key(|c| c.0);
            let flat: Vec<f64> = chunks
                .iter()
                .flat_map(|c| c.1.iter().flatten().copied())
                .collect();
            (
                200,
                json!({
                    "frame": ws.frame,
                    "samples": ws.samples,
                    "points": flat,
                    "bbox": [ws.bbox_min, ws.bbox_max],
                    "max_reach": ws.max_reach,
                }),
            )
        }
        Err(e) => bad(e.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pose_readout_matches_the_planar2r_closed_form() {
        // Siciliano planar 2R (a1 = a2 = 1): link 2 at p = (c1 + c12, s1 + s12, 0), yaw = q1 + q2.
        let model = fwdkin::load("builtin:planar2r").unwrap();
        let (status, body) = pose(&model, Some("0.3,0.4"), Some("link2"), None);
        assert_eq!(status, 200, "{body}");
        let r = &body["readout"];
        let p: Vec<f64> = serde_json::from_value(r["p"].clone()).unwrap();
        assert!((p[0] - (0.3f64.cos() + 0.7f64.cos())).abs() < 1e-12);
        assert!((p[1] - (0.3f64.sin() + 0.7f64.sin())).abs() < 1e-12);
        assert!((r["rpy"][2].as_f64().unwrap() - 0.7).abs() < 1e-12);
        let w = r["quat"][0].as_f64().unwrap();
        assert!((w - 0.35f64.cos()).abs() < 1e-12);
    }

    #[test]
    fn bad_q_and_unknown_frames_are_errors_not_panics() {
        let model = fwdkin::load("builtin:planar2r").unwrap();
        assert_eq!(pose(&model, Some("1"), None, None).0, 400);
        assert_eq!(pose(&model, Some("a,b"), None, None).0, 400);
        assert_eq!(pose(&model, Some("nan,0"), None, None).0, 400);
        let (s, b) = pose(&model, None, Some("nope"), None);
        assert_eq!(s, 400);
        assert!(b["error"].as_str().unwrap().contains("nope"));
        assert_eq!(workspace_points(&model, None, Some("0")).0, 400);
        assert_eq!(workspace_points(&model, None, Some("9999999")).0, 400);
    }

    #[test]
    fn workspace_points_stay_within_the_reach() {
        let model = fwdkin::load("builtin:planar2r").unwrap();
        let (s, b) = workspace_points(&model, Some("tool"), Some("1000"));
        assert_eq!(s, 200, "{b}");
        let pts = b["points"].as_array().unwrap();
        assert_eq!(pts.len(), 3000);
        for p in pts.chunks(3) {
            let r = (p[0].as_f64().unwrap().powi(2) + p[1].as_f64().unwrap().powi(2)).sqrt();
            assert!(r <= 2.0 + 1e-12);
        }
    }
}
