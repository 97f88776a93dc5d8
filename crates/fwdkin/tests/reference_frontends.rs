//! DH, modified DH, POE and screw-axis front ends (and the built-ins that
//! match them) against the reference poses in `tests/data/reference/`
//! (roboticstoolbox-python, scipy, modern_robotics).

mod support;

use fwdkin::elementary::ConstTransform;
use fwdkin::expr::Expr;
use fwdkin::frontend::dh::{Convention, DhRow, DhTable};
use fwdkin::frontend::poe::PoeChain;
use fwdkin::frontend::screw::{ScrewChain, ScrewFrame};
use fwdkin::{JointType, Limits, Model};
use serde_json::Value;
use support::{assert_pose, floats, pose, reference, vec3};

const TOL: f64 = 1e-9;

/// The reference's DH table, read from its JSON.
fn dh_table(r: &Value) -> DhTable {
    let convention = match r["convention"].as_str().unwrap() {
        "standard" => Convention::Standard,
        "modified" => Convention::Modified,
        c => panic!("convention {c}"),
    };
    let rows = r["links"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| {
            let num = |k: &str| Expr::Num(l[k].as_f64().unwrap());
            DhRow {
                name: None,
                joint_type: match l["type"].as_str().unwrap() {
                    "revolute" => JointType::Revolute,
                    "prismatic" => JointType::Prismatic,
                    t => panic!("type {t}"),
                },
                theta: num("theta"),
                d: num("d"),
                a: num("a"),
                alpha: num("alpha"),
                offset: l["offset"].as_f64().unwrap(),
                limits: qlim(&l["qlim"]),
                flip: l["flip"].as_bool().unwrap(),
            }
        })
        .collect();
    let mut t = DhTable::new("ref", convention, rows);
    t.base = ConstTransform::from_pose(pose(&r["base"]));
    t.tool = ConstTransform::from_pose(pose(&r["tool"]));
    t
}

fn qlim(v: &Value) -> Option<Limits> {
    if v.is_null() {
        return None;
    }
    let l = floats(v);
    Some(Limits {
        lower: l[0],
        upper: l[1],
    })
}

/// Every case: `fkine` at `tool`, `fkine_all[i]` at `link<i>`.
fn check_dh_cases(m: &Model, r: &Value, what: &str) {
    let cases = r["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 31);
    let mut data = m.data();
    let tool = m.frame_id("tool").unwrap();
    for (c, case) in cases.iter().enumerate() {
        let q = floats(&case["q"]);
        m.forward_kinematics(&q, &mut data).unwrap();
        assert_pose(
            &data.o_m_frame[tool.index()],
            &pose(&case["fkine"]),
            TOL,
            &format!("{what} case {c} fkine"),
        );
        let all = case["fkine_all"].as_array().unwrap();
        assert_eq!(all.len(), m.dof() + 1);
        for (i, want) in all.iter().enumerate() {
            let f = m.frame_id(&format!("link{i}")).unwrap();
            assert_pose(
                &data.o_m_frame[f.index()],
                &pose(want),
                TOL,
                &format!("{what} case {c} fkine_all[{i}]"),
            );
        }
    }
}

#[test]
fn dh_tables_from_the_reference_match_every_case() {
    for name in ["puma560", "panda", "ur5", "stanford", "cobra600"] {
        let r = reference(&format!("dh/{name}.json"));
        let m = dh_table(&r).to_model().unwrap();
        check_dh_cases(&m, &r, name);
    }
}

#[test]
fn dh_builtins_equal_corkes_models() {
    for (file, builtin) in [
        ("puma560", "puma560"),
        ("ur5", "ur5"),
        ("stanford", "stanford"),
        ("cobra600", "cobra600"),
        ("panda", "panda-mdh"),
    ] {
        let r = reference(&format!("dh/{file}.json"));
        let m = fwdkin::builtin::load(builtin).unwrap();
        check_dh_cases(&m, &r, builtin);
        // The same limits (qlim), to the last bit, and none where Corke has none.
        let links = r["links"].as_array().unwrap();
        assert_eq!(m.dof(), links.len());
        for (v, l) in m.variables().iter().zip(links) {
            assert_eq!(v.limits, qlim(&l["qlim"]), "{builtin} {}", v.name);
        }
        // The same DH rows: the reference's table and the built-in agree on
        // every joint's origin, offset and flip.
        let t = dh_table(&r).to_model().unwrap();
        for (a, b) in m.joints().iter().zip(t.joints()) {
            assert_pose(&a.origin.value, &b.origin.value, 1e-15, builtin);
            assert_eq!((a.offset, a.flip), (b.offset, b.flip), "{builtin}");
        }
    }
}

/// The reference's POE chain, read from its JSON.
fn poe_chain(r: &Value) -> PoeChain {
    let axes = r["H"].as_array().unwrap().iter().map(vec3).collect();
    let offsets = r["P"].as_array().unwrap().iter().map(vec3).collect();
    let types = r["type"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| match t.as_i64().unwrap() {
            0 => JointType::Revolute,
            1 => JointType::Prismatic,
            t => panic!("type {t}"),
        })
        .collect();
    PoeChain::new("ref", axes, offsets, types)
}

fn check_poe_cases(m: &Model, r: &Value, what: &str) {
    let mut data = m.data();
    let tool = m.frame_id("tool").unwrap();
    let cases = r["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 31);
    for (c, case) in cases.iter().enumerate() {
        let q = floats(&case["q"]);
        m.forward_kinematics(&q, &mut data).unwrap();
        assert_pose(
            &data.o_m_frame[tool.index()],
            &pose(&case["T"]),
            TOL,
            &format!("{what} {c} T"),
        );
        let link0 = m.frame_id("link0").unwrap();
        assert_pose(
            &data.o_m_frame[link0.index()],
            &fwdkin::Pose::IDENTITY,
            0.0,
            what,
        );
        for (k, want) in case["frames"].as_array().unwrap().iter().enumerate() {
            let f = m.frame_id(&format!("link{}", k + 1)).unwrap();
            assert_pose(
                &data.o_m_frame[f.index()],
                &pose(want),
                TOL,
                &format!("{what} {c} frame {k}"),
            );
        }
    }
}

#[test]
fn poe_chains_match_every_frame() {
    for (file, builtin) in [("scara_rrpr", "scara-poe"), ("rhino_prrrrr", "rhino")] {
        let r = reference(&format!("poe/{file}.json"));
        check_poe_cases(&poe_chain(&r).to_model().unwrap(), &r, file);
        check_poe_cases(&fwdkin::builtin::load(builtin).unwrap(), &r, builtin);
    }
}

#[test]
fn screw_chains_match_every_case() {
    for file in ["ur5_space", "ur5_body", "rrprrr_space"] {
        let r = reference(&format!("screw/{file}.json"));
        let frame = match r["frame"].as_str().unwrap() {
            "space" => ScrewFrame::Space,
            "body" => ScrewFrame::Body,
            f => panic!("frame {f}"),
        };
        let axes = r["axes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|a| {
                let f = floats(a);
                [f[0], f[1], f[2], f[3], f[4], f[5]]
            })
            .collect();
        let m = ScrewChain::new(file, frame, axes, pose(&r["home"]))
            .to_model()
            .unwrap();
        for (v, t) in m.variables().iter().zip(r["types"].as_array().unwrap()) {
            let j = m.joint(v.joint()).unwrap();
            assert_eq!(j.joint_type.name(), t.as_str().unwrap(), "{file}");
        }
        let mut data = m.data();
        let tool = m.frame_id("tool").unwrap();
        for (c, case) in r["cases"].as_array().unwrap().iter().enumerate() {
            m.forward_kinematics(&floats(&case["q"]), &mut data)
                .unwrap();
            assert_pose(
                &data.o_m_frame[tool.index()],
                &pose(&case["T"]),
                TOL,
                &format!("{file} {c}"),
            );
        }
        assert_eq!(m.frames().len(), 2, "only link0 and tool");
    }
}
