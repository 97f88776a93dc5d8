//! `serde::Serialize` for fwdkin's poses and results (cargo feature `serde`).
//!
//! The shapes are the ones `fwdkin … --format json` prints, so a program
//! reading the command's JSON reads the library's the same way:
//!
//! | type | JSON |
//! |---|---|
//! | [`Pose`] | its homogeneous 4×4 matrix, row-major: `[[r00, r01, r02, px], …, [0, 0, 0, 1]]` |
//! | [`Jacobian`] | its 6 rows (linear velocity first), each with one entry per velocity DOF |
//! | [`Workspace`] | `{"frame", "samples", "method", "seed", "bbox_min", "bbox_max", "max_reach", "volume_m3", "volume_error"` (or `"area_m2", "area_error", "plane_normal"`)`, "cell_m", "occupied_cells"}` |
//! | [`Method`] | `"random"`, `"sobol"` or `"grid"` |
//! | [`Analysis`] | `{"frame", "task", "components", "planar", "n", "m", "redundant", "degree", "jacobian_rank", "full_rank", "variables", "samples", "seed"}`, with `"singularities"` and `"search_complete"` when the search ran |
//! | [`Singularity`] | `{"q", "rank", "swept"}` (`swept`: the variable's name, or null) |
//! | [`ModelSummary`] | the whole model by name, as `fwdkin info --format json` prints it |
//!
//! Every number is finite: the library refuses input that would make one
//! otherwise, so no `null` stands for a NaN.
//!
//! ```
//! # #[cfg(feature = "serde")] {
//! let model = fwdkin::load("builtin:planar2r").unwrap();
//! let tool = model.frame_id("tool").unwrap();
//! let world_t_tool = model.frame_pose(&[0.0, 0.0], tool).unwrap();
//! let json = serde_json::to_string(&world_t_tool).unwrap();
//! // Stretched out along x; the tool frame's z axis along x (as `fwdkin fk
//! // builtin:planar2r --q 0,0 --format json` prints it).
//! assert_eq!(json, "[[0.0,0.0,1.0,2.0],[0.0,-1.0,0.0,0.0],[1.0,0.0,0.0,0.0],[0.0,0.0,0.0,1.0]]");
//! # }
//! ```

use crate::analysis::{Analysis, Singularity};
use crate::jacobian::Jacobian;
use crate::model::{Joint, JointType, Limits, Model};
use crate::pose::Pose;
use crate::workspace::{Method, Size, Workspace};
use serde::ser::{Serialize, SerializeMap, SerializeStruct, Serializer};

impl Serialize for Pose {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.to_matrix().serialize(s)
    }
}

impl Serialize for Jacobian {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.rows().serialize(s)
    }
}

impl Serialize for Method {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

impl Serialize for Workspace {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("frame", &self.frame)?;
        m.serialize_entry("samples", &self.samples)?;
        m.serialize_entry("method", &self.method)?;
        m.serialize_entry("seed", &self.seed)?;
        m.serialize_entry("bbox_min", &self.bbox_min)?;
        m.serialize_entry("bbox_max", &self.bbox_max)?;
        m.serialize_entry("max_reach", &self.max_reach)?;
        match &self.size {
            Size::Volume { m3, error } => {
                m.serialize_entry("volume_m3", m3)?;
                m.serialize_entry("volume_error", error)?;
            }
            Size::Area { m2, error, normal } => {
                m.serialize_entry("area_m2", m2)?;
                m.serialize_entry("area_error", error)?;
                m.serialize_entry("plane_normal", normal)?;
            }
        }
        m.serialize_entry("cell_m", &self.cell)?;
        m.serialize_entry("occupied_cells", &self.occupied_cells)?;
        m.end()
    }
}

impl Serialize for Singularity {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_struct("Singularity", 3)?;
        m.serialize_field("q", &self.q)?;
        m.serialize_field("rank", &self.rank)?;
        m.serialize_field("swept", &self.swept_variable)?;
        m.end()
    }
}

impl Serialize for Analysis {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("frame", &self.frame)?;
        m.serialize_entry("task", &self.task.name)?;
        m.serialize_entry("components", &self.task.component_names())?;
        m.serialize_entry("planar", &self.planar)?;
        m.serialize_entry("n", &self.n)?;
        m.serialize_entry("m", &self.m)?;
        m.serialize_entry("redundant", &self.redundant)?;
        m.serialize_entry("degree", &self.degree)?;
        m.serialize_entry("jacobian_rank", &self.jacobian_rank)?;
        m.serialize_entry("full_rank", &(self.jacobian_rank == self.m))?;
        m.serialize_entry("variables", &self.variables)?;
        m.serialize_entry("samples", &self.samples)?;
        m.serialize_entry("seed", &self.seed)?;
        if self.searched {
            m.serialize_entry("singularities", &self.singularities)?;
            m.serialize_entry("search_complete", &self.search_complete)?;
        }
        m.end()
    }
}

/// A model as `fwdkin info --format json` prints it: `{"model", "dof",
/// "nq", "nv", "q_layout", "configurations", "equalities",
/// "frame_aliases", "variables", "joints", "links", "frames",
/// "end_effector_frames", "base", "unbound_params"}`, every link, joint and
/// frame by name, every placement a 4×4 matrix.
///
/// ```
/// let model = fwdkin::load("builtin:planar2r").unwrap();
/// let v = serde_json::to_value(fwdkin::serialize::ModelSummary(&model)).unwrap();
/// assert_eq!(v["dof"], 2);
/// assert_eq!(v["joints"][1]["parent"], v["links"][1]["name"]);
/// assert_eq!(v["end_effector_frames"], serde_json::json!(["tool"]));
/// ```
#[derive(Clone, Copy, Debug)]
pub struct ModelSummary<'a>(pub &'a Model);

/// A sequence serialized item by item from an iterator made on demand.
struct Seq<F>(F);

impl<F, I> Serialize for Seq<F>
where
    F: Fn() -> I,
    I: Iterator,
    I::Item: Serialize,
{
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq((self.0)())
    }
}

/// A map serialized entry by entry from an iterator made on demand.
struct Map<F>(F);

impl<F, I, K, V> Serialize for Map<F>
where
    F: Fn() -> I,
    I: Iterator<Item = (K, V)>,
    K: Serialize,
    V: Serialize,
{
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_map((self.0)())
    }
}

/// Limits as `[lower, upper]`, or null.
fn limits(l: Option<Limits>) -> Option<[f64; 2]> {
    l.map(|l| [l.lower, l.upper])
}

/// One joint of [`ModelSummary`].
struct JointEntry<'a>(&'a Model, &'a Joint);

impl Serialize for JointEntry<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let (model, j) = (self.0, self.1);
        let (joints, links) = (model.joints(), model.links());
        let has_axis = !matches!(
            j.joint_type,
            JointType::Fixed | JointType::Floating | JointType::Ball | JointType::Free
        );
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("name", &j.name)?;
        m.serialize_entry("type", j.joint_type.name())?;
        m.serialize_entry("parent", &links[j.parent].name)?;
        m.serialize_entry("child", &links[j.child].name)?;
        m.serialize_entry("axis", &has_axis.then_some(j.axis))?;
        m.serialize_entry("limits", &limits(j.limits))?;
        m.serialize_entry("offset", &j.offset)?;
        m.serialize_entry("flip", &j.flip)?;
        let mimic = j.mimic.map(|mm| {
            Map(move || {
                [
                    ("joint", MimicValue::Name(&joints[mm.joint].name)),
                    ("multiplier", MimicValue::Number(mm.multiplier)),
                    ("offset", MimicValue::Number(mm.offset)),
                ]
                .into_iter()
            })
        });
        m.serialize_entry("mimic", &mimic)?;
        m.serialize_entry("origin", &j.origin.value)?;
        if let JointType::Helical { pitch } = j.joint_type {
            m.serialize_entry("pitch", &pitch)?;
        }
        m.end()
    }
}

/// A mimic's joint name or coefficient.
enum MimicValue<'a> {
    Name(&'a str),
    Number(f64),
}

impl Serialize for MimicValue<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            MimicValue::Name(n) => s.serialize_str(n),
            MimicValue::Number(x) => s.serialize_f64(*x),
        }
    }
}

impl Serialize for ModelSummary<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let model = self.0;
        let (joints, links, frames) = (model.joints(), model.links(), model.frames());
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("model", model.name())?;
        m.serialize_entry("dof", &model.dof())?;
        m.serialize_entry("nq", &model.nq())?;
        m.serialize_entry("nv", &model.nv())?;
        let layout = model.q_layout();
        m.serialize_entry(
            "q_layout",
            &Seq(|| {
                layout.iter().map(|sl| {
                    Map(move || {
                        [
                            ("joint", Entry::Str(&joints[sl.joint].name)),
                            ("type", Entry::Str(joints[sl.joint].joint_type.name())),
                            ("q", Entry::Range(sl.q.start, sl.q.end)),
                            ("v", Entry::Range(sl.v.start, sl.v.end)),
                        ]
                        .into_iter()
                    })
                })
            }),
        )?;
        m.serialize_entry(
            "configurations",
            &Seq(|| {
                model.configurations().iter().map(|c| {
                    Map(move || {
                        [("name", Entry::Str(&c.name)), ("q", Entry::Numbers(&c.q))].into_iter()
                    })
                })
            }),
        )?;
        m.serialize_entry(
            "equalities",
            &Seq(|| {
                model.equalities().iter().map(|e| {
                    Map(move || {
                        [
                            ("kind", Entry::Str(&e.kind)),
                            ("name", Entry::OptStr(e.name.as_deref())),
                            ("attributes", Entry::Pairs(&e.attributes)),
                        ]
                        .into_iter()
                    })
                })
            }),
        )?;
        m.serialize_entry(
            "frame_aliases",
            &Map(|| {
                model
                    .frame_aliases()
                    .into_iter()
                    .map(|(a, f)| (a, frames[f.index()].name.as_str()))
            }),
        )?;
        m.serialize_entry(
            "variables",
            &Seq(|| {
                model.variables().iter().map(|v| {
                    let j = &joints[v.joint];
                    Map(move || {
                        [
                            ("name", Entry::Str(&v.name)),
                            ("joint", Entry::Str(&j.name)),
                            ("type", Entry::Str(j.joint_type.name())),
                            ("angular", Entry::Bool(v.angular)),
                            ("limits", Entry::Limits(limits(v.limits))),
                        ]
                        .into_iter()
                    })
                })
            }),
        )?;
        m.serialize_entry(
            "joints",
            &Seq(|| joints.iter().map(|j| JointEntry(model, j))),
        )?;
        m.serialize_entry(
            "links",
            &Seq(|| {
                links.iter().map(|l| {
                    Map(move || {
                        [
                            ("name", Entry::Str(&l.name)),
                            (
                                "parent_joint",
                                Entry::OptStr(l.parent_joint.map(|j| joints[j].name.as_str())),
                            ),
                        ]
                        .into_iter()
                    })
                })
            }),
        )?;
        m.serialize_entry(
            "frames",
            &Seq(|| {
                frames.iter().map(|f| {
                    Map(move || {
                        [
                            ("name", Entry::Str(&f.name)),
                            ("link", Entry::Str(&links[f.link].name)),
                            ("placement", Entry::Pose(&f.placement.value)),
                        ]
                        .into_iter()
                    })
                })
            }),
        )?;
        let ee = model.end_effector_frames();
        m.serialize_entry(
            "end_effector_frames",
            &Seq(|| ee.iter().map(|&f| frames[f.index()].name.as_str())),
        )?;
        m.serialize_entry("base", &model.base().value)?;
        m.serialize_entry("unbound_params", model.unbound_params())?;
        m.end()
    }
}

/// A value of one of [`ModelSummary`]'s small objects.
enum Entry<'a> {
    Str(&'a str),
    OptStr(Option<&'a str>),
    Bool(bool),
    Range(usize, usize),
    Numbers(&'a [f64]),
    Limits(Option<[f64; 2]>),
    Pairs(&'a [(String, String)]),
    Pose(&'a Pose),
}

impl Serialize for Entry<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Entry::Str(x) => s.serialize_str(x),
            Entry::OptStr(x) => x.serialize(s),
            Entry::Bool(b) => s.serialize_bool(*b),
            Entry::Range(a, b) => [a, b].serialize(s),
            Entry::Numbers(x) => x.serialize(s),
            Entry::Limits(l) => l.serialize(s),
            Entry::Pairs(p) => s.collect_map(p.iter().map(|(k, v)| (k, v))),
            Entry::Pose(p) => p.serialize(s),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn json<T: Serialize>(t: &T) -> serde_json::Value {
        serde_json::to_value(t).unwrap()
    }

    #[test]
    fn a_pose_is_its_row_major_matrix() {
        // Rz(90°) then 1 m along x: the rotated x axis is world y.
        let p = Pose::trans(1.0, 2.0, 3.0) * Pose::rot_z(std::f64::consts::FRAC_PI_2);
        let v = json(&p);
        assert_eq!(v[0][3], 1.0);
        assert_eq!(v[1][3], 2.0);
        assert_eq!(v[2][3], 3.0);
        assert_eq!(v[3], serde_json::json!([0.0, 0.0, 0.0, 1.0]));
        assert!((v[1][0].as_f64().unwrap() - 1.0).abs() < 1e-15); // r10 = sin 90°
        assert!((v[0][1].as_f64().unwrap() + 1.0).abs() < 1e-15); // r01 = −sin 90°
    }

    #[test]
    fn the_planar_2r_jacobian_serializes_its_closed_form_rows() {
        // Stretched out along x (q = 0, unit links): ∂px/∂q = 0,
        // ∂py/∂q = [2, 1], ωz = [1, 1].
        let m = crate::builtin::load("planar2r").unwrap();
        let tool = m.frame_id("tool").unwrap();
        let j = m
            .jacobian(&[0.0, 0.0], tool, crate::jacobian::Reference::WorldAligned)
            .unwrap();
        let v = json(&j);
        assert_eq!(v.as_array().unwrap().len(), 6);
        assert_eq!(v[1], serde_json::json!([2.0, 1.0]));
        assert_eq!(v[5], serde_json::json!([1.0, 1.0]));
    }

    #[test]
    fn an_analysis_lists_singularities_only_when_searched() {
        let m = crate::builtin::load("planar2r").unwrap();
        let mut opts = crate::analysis::AnalysisOptions::default();
        let a = crate::analysis::analyze(&m, &opts).unwrap();
        let v = json(&a);
        assert_eq!(v["n"], 2);
        assert_eq!(v["full_rank"], true);
        assert!(v.get("singularities").is_none());
        opts.singularities = true;
        let v = json(&crate::analysis::analyze(&m, &opts).unwrap());
        let s = v["singularities"].as_array().unwrap();
        // The stretched-out arm (q2 = 0) is the planar 2R's singularity.
        assert!(
            s.iter().all(|s| s["q"][1].as_f64().unwrap().abs() < 1e-6),
            "{s:?}"
        );
        assert_eq!(s[0]["swept"], serde_json::Value::Null);
    }

    #[test]
    fn a_model_summary_names_links_joints_and_frames() {
        let m = crate::builtin::load("puma560").unwrap();
        let v = json(&ModelSummary(&m));
        assert_eq!(v["dof"], 6);
        assert_eq!(v["variables"].as_array().unwrap().len(), 6);
        assert_eq!(v["end_effector_frames"], serde_json::json!(["tool"]));
        let joints = v["joints"].as_array().unwrap();
        // Each joint's child link names that joint as its parent joint.
        for j in joints {
            let child = v["links"]
                .as_array()
                .unwrap()
                .iter()
                .find(|l| l["name"] == j["child"])
                .unwrap();
            assert_eq!(child["parent_joint"], j["name"]);
        }
        // A revolute joint's origin is a rigid transform: last row 0 0 0 1.
        assert_eq!(
            joints[0]["origin"][3],
            serde_json::json!([0.0, 0.0, 0.0, 1.0])
        );
    }
}
