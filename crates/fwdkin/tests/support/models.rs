//! Reference models: the textbook arms written out with symbolic
//! parameters (for the symbolic tests), and the reference models of tests/data/reference
//! (DH tables through the DH front end; POE and screw chains built with the
//! ModelBuilder exactly as their formulas read), with their stored poses.

use fwdkin::elementary::{ConstTransform, Elementary};
use fwdkin::expr::{Expr, Params};
use fwdkin::frontend::dh::{Convention, DhRow, DhTable};
use fwdkin::model::{JointSpec, ModelBuilder};
use fwdkin::{JointType, Model};
use serde_json::Value;
use std::f64::consts::FRAC_PI_2;

use super::{data, floats, matrix, pose, reference, urdf_case_q, vec3, Matrix, Rng};

/// A model with independent reference poses of one frame.
pub struct Reference {
    pub name: String,
    pub model: Model,
    pub frame: String,
    pub cases: Vec<(Vec<f64>, Matrix)>,
}

/// The DH reference robots of tests/data/reference/dh.
pub const DH_ROBOTS: [&str; 5] = ["puma560", "stanford", "ur5", "panda", "cobra600"];

/// The DH reference robot `name` (tests/data/reference/dh/NAME.json) as a
/// table (with its limits), and its JSON.
pub fn dh_table(name: &str) -> (DhTable, Value) {
    let d = reference(&format!("dh/{name}.json"));
    let convention = match d["convention"].as_str().unwrap() {
        "standard" => Convention::Standard,
        _ => Convention::Modified,
    };
    let rows = d["links"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| {
            let f = |k: &str| l[k].as_f64().unwrap();
            let mut row = if l["type"] == "revolute" {
                DhRow::revolute(f("d"), f("a"), f("alpha"))
            } else {
                DhRow::prismatic(f("theta"), f("a"), f("alpha"))
            };
            row.offset = f("offset");
            row.flip = l["flip"].as_bool().unwrap();
            if let Some(q) = l["qlim"].as_array() {
                row = row.with_limits(q[0].as_f64().unwrap(), q[1].as_f64().unwrap());
            }
            row
        })
        .collect();
    let mut t = DhTable::new(name, convention, rows);
    t.base = ConstTransform::from_pose(pose(&d["base"]));
    t.tool = ConstTransform::from_pose(pose(&d["tool"]));
    (t, d)
}

/// The parameters of a table, `[θ_or_offset, d_or_offset, a, α]` per row
/// (a revolute row's θ is its offset, a prismatic row's d).
pub fn dh_params(t: &DhTable) -> Vec<[f64; 4]> {
    t.rows
        .iter()
        .map(|r| {
            let n = |e: &Expr| e.as_number().unwrap();
            if r.joint_type == JointType::Prismatic {
                [n(&r.theta), r.offset, n(&r.a), n(&r.alpha)]
            } else {
                [r.offset, n(&r.d), n(&r.a), n(&r.alpha)]
            }
        })
        .collect()
}

/// The Puma 560's standard DH table as the textbook gives it (Corke, after
/// Paul & Zhang), rows as [`dh_params`]: d1 on the floor-mounted base,
/// a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318.
pub const PUMA560_TEXTBOOK_DH: [[f64; 4]; 6] = [
    [0.0, 0.67183, 0.0, FRAC_PI_2],
    [0.0, 0.0, 0.4318, 0.0],
    [0.0, 0.15005, 0.0203, -FRAC_PI_2],
    [0.0, 0.4318, 0.0, FRAC_PI_2],
    [0.0, 0.0, 0.0, -FRAC_PI_2],
    [0.0, 0.0, 0.0, 0.0],
];

/// Asserts a table's [`dh_params`] rows equal `want` to 1e-12.
#[track_caller]
pub fn assert_dh_params(t: &DhTable, want: &[[f64; 4]]) {
    let got = dh_params(t);
    assert_eq!(got.len(), want.len(), "rows: {got:?}");
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        for k in 0..4 {
            assert!((g[k] - w[k]).abs() < 1e-12, "row {}: {g:?} vs {w:?}", i + 1);
        }
    }
}

/// The DH reference robot `name` through the DH front end, and its JSON.
pub fn dh_robot(name: &str) -> (Model, Value) {
    let (t, d) = dh_table(name);
    (t.to_model().unwrap(), d)
}

fn trans(p: [f64; 3]) -> ConstTransform {
    ConstTransform::from_sequence(
        vec![
            Elementary::tx(p[0]),
            Elementary::ty(p[1]),
            Elementary::tz(p[2]),
        ],
        &Params::new(),
    )
    .0
}

/// A reference of the `tool` frame: the cases' `q` with their pose `key`.
fn tool_reference(name: String, model: Model, d: &Value, key: &str) -> Reference {
    let cases = d["cases"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| (floats(&c["q"]), matrix(&c[key])))
        .collect();
    Reference {
        name,
        model,
        frame: "tool".into(),
        cases,
    }
}

/// The DH tables of tests/data/reference/dh, through the DH front end.
pub fn dh_references() -> Vec<Reference> {
    ["puma560", "panda", "ur5", "stanford", "cobra600"]
        .iter()
        .map(|name| {
            let (mut t, d) = dh_table(name);
            t.name = format!("dh-{name}");
            tool_reference(format!("dh/{name}"), t.to_model().unwrap(), &d, "fkine")
        })
        .collect()
}

/// The screw reference chain `file` (tests/data/reference/screw/FILE.json)
/// through the screw front end, and its JSON.
pub fn screw_chain(file: &str) -> (Model, Value) {
    use fwdkin::frontend::screw::{ScrewChain, ScrewFrame};
    let r = reference(&format!("screw/{file}.json"));
    let frame = if r["frame"] == "space" {
        ScrewFrame::Space
    } else {
        ScrewFrame::Body
    };
    let axes: Vec<[f64; 6]> = serde_json::from_value(r["axes"].clone()).unwrap();
    let m = ScrewChain::new(file, frame, axes, pose(&r["home"]))
        .to_model()
        .unwrap();
    (m, r)
}

/// A serial chain: joint i has origin `origins[i]` and axis `axes[i]`.
pub fn serial(
    name: &str,
    base: ConstTransform,
    joints: Vec<(JointType, ConstTransform, [f64; 3])>,
    tool: ConstTransform,
    params: Params,
    unbound: Vec<String>,
) -> Model {
    let n = joints.len();
    let mut b = ModelBuilder::new(name);
    b.set_base(base);
    b.add_named_link("link0");
    for (i, (t, origin, axis)) in joints.into_iter().enumerate() {
        b.add_named_link(format!("link{}", i + 1));
        b.add_joint(
            JointSpec::of_type(format!("q{}", i + 1), t)
                .between(format!("link{i}"), format!("link{}", i + 1))
                .origin(origin)
                .axis(axis),
        );
    }
    b.add_frame("tool", format!("link{n}"), tool);
    b.set_params(params, unbound);
    b.build().unwrap()
}

/// The POE chains of tests/data/reference/poe: `A_i = [exp(ĥθ), p; 0 1]`.
pub fn poe_references() -> Vec<Reference> {
    ["scara_rrpr", "rhino_prrrrr"]
        .iter()
        .map(|name| {
            let d = reference(&format!("poe/{name}.json"));
            let types = d["type"].as_array().unwrap();
            let joints = (0..types.len())
                .map(|i| {
                    let t = if types[i].as_i64() == Some(1) {
                        JointType::Prismatic
                    } else {
                        JointType::Revolute
                    };
                    (t, trans(vec3(&d["P"][i])), vec3(&d["H"][i]))
                })
                .collect();
            let model = serial(
                name,
                ConstTransform::identity(),
                joints,
                ConstTransform::identity(),
                Params::new(),
                vec![],
            );
            tool_reference(format!("poe/{name}"), model, &d, "T")
        })
        .collect()
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The screw chains of tests/data/reference/screw: a revolute screw
/// `(ω, v)` turns about the line through `r = ω × v`, so
/// `e^[S]q = Trans(r) Rot(ω, q) Trans(−r)`; a prismatic one slides along `v`.
pub fn screw_references() -> Vec<Reference> {
    ["ur5_space", "ur5_body", "rrprrr_space"]
        .iter()
        .map(|name| {
            let d = reference(&format!("screw/{name}.json"));
            let home = pose(&d["home"]);
            let body = d["frame"] == "body";
            let mut r_prev = [0.0; 3];
            let mut joints = Vec::new();
            for axis in d["axes"].as_array().unwrap() {
                let s = floats(axis);
                let (w, v) = ([s[0], s[1], s[2]], [s[3], s[4], s[5]]);
                if w == [0.0; 3] {
                    joints.push((JointType::Prismatic, ConstTransform::identity(), v));
                } else {
                    let r = cross(w, v);
                    let step = [r[0] - r_prev[0], r[1] - r_prev[1], r[2] - r_prev[2]];
                    joints.push((JointType::Revolute, trans(step), w));
                    r_prev = r;
                }
            }
            let back = trans([-r_prev[0], -r_prev[1], -r_prev[2]]);
            let (base, tool) = if body {
                (ConstTransform::from_pose(home), back)
            } else {
                (
                    ConstTransform::identity(),
                    back.then(&ConstTransform::from_pose(home)),
                )
            };
            let model = serial(name, base, joints, tool, Params::new(), vec![]);
            tool_reference(format!("screw/{name}"), model, &d, "T")
        })
        .collect()
}

/// The URDF robots with their reference poses of every link, when the URDF
/// front end loads them (`Err` with its message otherwise).
pub fn urdf_references() -> Vec<(String, Result<Vec<Reference>, String>)> {
    super::URDF_ROBOTS
        .iter()
        .map(|name| {
            let d = reference(&format!("{name}.json"));
            let path = data(&format!("reference/{}", d["urdf"].as_str().unwrap()));
            let refs = fwdkin::load(&path).map_err(|e| e.to_string()).map(|model| {
                let links: Vec<String> = d["links"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|l| l.as_str().unwrap().to_string())
                    .collect();
                links
                    .iter()
                    .filter(|l| model.frame_id(l).is_ok())
                    .map(|link| {
                        let cases = d["cases"]
                            .as_array()
                            .unwrap()
                            .iter()
                            .map(|c| (urdf_case_q(&model, c), matrix(&c["poses"][link.as_str()])))
                            .collect();
                        Reference {
                            name: format!("{name}/{link}"),
                            model: model.clone(),
                            frame: link.clone(),
                            cases,
                        }
                    })
                    .collect()
            });
            (name.to_string(), refs)
        })
        .collect()
}

/// A planar nR arm `Rz(θ1) Tx(a1) ⋯ Rz(θn) Tx(an)` with symbolic `a1…an`
/// (valued `values`).
pub fn planar(n: usize, values: &[f64]) -> Model {
    let mut t = DhTable::new(
        format!("planar{n}r"),
        Convention::Standard,
        (1..=n)
            .map(|i| {
                let mut r = DhRow::revolute(0.0, 0.0, 0.0);
                r.a = Expr::param(format!("a{i}"));
                r
            })
            .collect(),
    );
    for (i, v) in values.iter().enumerate() {
        t.params.insert(format!("a{}", i + 1), *v);
    }
    t.to_model().unwrap()
}

fn p(name: &str) -> Expr {
    Expr::param(name)
}

/// The lecture's SCARA (RRPR, recursive formulation): `Tz(d0) Rz(θ1) Ty(l1)
/// Tz(d1) Rz(θ2) Ty(l2) T(−z θ3) Tz(−d3) Rz(θ4)`, the prismatic joint along −z.
/// `values` (d0, l1, d1, l2, d3), or all symbolic.
pub fn scara(values: Option<[f64; 5]>) -> Model {
    let names = ["d0", "l1", "d1", "l2", "d3"];
    let mut params = Params::new();
    if let Some(v) = values {
        for (n, x) in names.iter().zip(v) {
            params.insert(n.to_string(), x);
        }
    }
    let seq = |s: Vec<Elementary>| ConstTransform::from_sequence(s, &params).0;
    let joints = vec![
        (
            JointType::Revolute,
            seq(vec![Elementary::tz(p("d0"))]),
            [0.0, 0.0, 1.0],
        ),
        (
            JointType::Revolute,
            seq(vec![Elementary::ty(p("l1")), Elementary::tz(p("d1"))]),
            [0.0, 0.0, 1.0],
        ),
        (
            JointType::Prismatic,
            seq(vec![Elementary::ty(p("l2"))]),
            [0.0, 0.0, -1.0],
        ),
        (
            JointType::Revolute,
            seq(vec![Elementary::tz(Expr::Neg(Box::new(p("d3"))))]),
            [0.0, 0.0, 1.0],
        ),
    ];
    let unbound = if values.is_none() {
        names.iter().map(|s| s.to_string()).collect()
    } else {
        vec![]
    };
    serial(
        "scara",
        ConstTransform::identity(),
        joints,
        ConstTransform::identity(),
        params,
        unbound,
    )
}

/// The Stanford arm as Spong, Hutchinson & Vidyasagar tabulate it (d2, d6
/// symbolic, the prismatic joint 3 sliding by d3 = θ3).
pub fn stanford_spong(values: Option<[f64; 2]>) -> Model {
    use std::f64::consts::FRAC_PI_2;
    let mut rows = vec![
        DhRow::revolute(0.0, 0.0, -FRAC_PI_2),
        DhRow::revolute(0.0, 0.0, FRAC_PI_2),
        DhRow::prismatic(0.0, 0.0, 0.0),
        DhRow::revolute(0.0, 0.0, -FRAC_PI_2),
        DhRow::revolute(0.0, 0.0, FRAC_PI_2),
        DhRow::revolute(0.0, 0.0, 0.0),
    ];
    rows[1].d = p("d2");
    rows[5].d = p("d6");
    let mut t = DhTable::new("stanford-spong", Convention::Standard, rows);
    if let Some([d2, d6]) = values {
        t.params.insert("d2".into(), d2);
        t.params.insert("d6".into(), d6);
    }
    t.to_model().unwrap()
}

/// Every model the generated code is checked on: built-ins, references,
/// textbook arms (with values), URDF robots when they load. `(name, model, frames)`.
pub fn all_models() -> Vec<(String, Model, Vec<String>)> {
    let mut out = Vec::new();
    for (name, _) in fwdkin::builtin::BUILTINS {
        let m = fwdkin::builtin::load(name).unwrap();
        let frames = ee_frames(&m);
        out.push((format!("builtin:{name}"), m, frames));
    }
    for r in dh_references()
        .into_iter()
        .chain(poe_references())
        .chain(screw_references())
    {
        out.push((r.name, r.model, vec![r.frame]));
    }
    out.push((
        "planar3r".into(),
        planar(3, &[0.5, 0.4, 0.3]),
        vec!["tool".into()],
    ));
    out.push((
        "scara".into(),
        scara(Some([1.0, 1.0, 0.2, 1.0, 0.2])),
        vec!["tool".into()],
    ));
    out.push((
        "stanford-spong".into(),
        stanford_spong(Some([0.15, 0.2])),
        vec!["tool".into()],
    ));
    for (name, refs) in urdf_references() {
        match refs {
            Ok(refs) if !refs.is_empty() => {
                let m = refs[0].model.clone();
                let frames = ee_frames(&m);
                out.push((format!("urdf/{name}"), m, frames));
            }
            Ok(_) => {}
            Err(e) => eprintln!("note: URDF {name} skipped: {e}"),
        }
    }
    out
}

/// The end-effector frames of a model (its `tool`, else the leaf links).
pub fn ee_frames(m: &Model) -> Vec<String> {
    m.end_effector_frames()
        .into_iter()
        .map(|f| m.frames()[f.index()].name.clone())
        .collect()
}

/// Deterministic pseudo-random configurations, limits ignored: angles in
/// [−π, π), lengths in [−1, 1).
pub fn random_q(m: &Model, seed: u64, count: usize) -> Vec<Vec<f64>> {
    let mut rng = Rng::new(seed);
    (0..count)
        .map(|_| {
            m.variables()
                .iter()
                .map(|v| {
                    if v.angular {
                        rng.uniform(-std::f64::consts::PI, std::f64::consts::PI)
                    } else {
                        rng.uniform(-1.0, 1.0)
                    }
                })
                .collect()
        })
        .collect()
}
