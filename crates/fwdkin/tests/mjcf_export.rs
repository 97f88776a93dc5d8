//! `export::mjcf`: every built-in, every reference URDF robot and the MJCF models written as
//! MJCF (a) read back by fwdkin gives the same pose of every frame, and (b)
//! loaded by MuJoCo itself gave the same poses: MuJoCo's `mj_kinematics` of
//! the exports is stored in tests/data/mjcf/exports/ (made by
//! `FWDKIN_WRITE_MJCF_EXPORTS=DIR cargo test -p fwdkin --test mjcf_export`
//! then `generate_reference.py --exports DIR`); this test needs no MuJoCo.

mod support;

use fwdkin::export::mjcf::{qpos_from_q, to_mjcf};
use fwdkin::frontend::mjcf;
use fwdkin::{Model, Pose};
use std::f64::consts::FRAC_PI_2;
use support::{data, floats, Rng};

/// The models exported: every built-in, every reference URDF robot.
fn models() -> Vec<(String, Model)> {
    let mut out: Vec<(String, Model)> = fwdkin::builtin::BUILTINS
        .iter()
        .map(|(n, _)| (format!("builtin_{n}"), fwdkin::builtin::load(n).unwrap()))
        .collect();
    for r in support::URDF_ROBOTS {
        out.push((format!("urdf_{r}"), support::robot(r)));
    }
    // Flip, offsets and a base; floating, planar, continuous and mimic joints.
    for f in ["export_flip.toml", "export_joints.urdf"] {
        let stem = f.split('.').next().unwrap();
        out.push((
            format!("file_{stem}"),
            fwdkin::load(&data(&format!("mjcf/{f}"))).unwrap(),
        ));
    }
    // MJCF models written back as MJCF (the world body is the root link).
    for r in [
        "panda",
        "ur5e",
        "leap_hand",
        "humanoid_welded",
        "features",
        "orientations",
        "include_main",
        // Ball and free joints (a quaternion in q), last so that the
        // models above keep their random q.
        "humanoid_ball",
        "go1",
        "humanoid",
    ] {
        out.push((
            format!("mjcf_{r}"),
            mjcf::load_file(&data(&format!("mjcf/{r}.xml"))).unwrap(),
        ));
    }
    out
}

/// Random q; a ball or free joint's quaternion components in [−1, 1],
/// normalised (MuJoCo normalises too, but a stored qpos is compared exactly).
fn random_q(model: &Model, rng: &mut Rng) -> Vec<f64> {
    let mut q: Vec<f64> = model
        .variables()
        .iter()
        .map(|v| match v.limits {
            Some(l) => rng.uniform(l.lower, l.upper),
            None if v.angular => rng.uniform(-3.0, 3.0),
            None => rng.uniform(-1.0, 1.0),
        })
        .collect();
    for j in model.joints() {
        if let Some(at) = j.quaternion_at().map(fwdkin::VarId::index) {
            let n = q[at..at + 4].iter().map(|x| x * x).sum::<f64>().sqrt();
            q[at..at + 4].iter_mut().for_each(|x| *x /= n);
        }
    }
    q
}

fn diff(a: &Pose, b: &Pose) -> f64 {
    a.max_abs_diff(b)
}

#[test]
fn every_builtin_and_urdf_robot_round_trips_through_the_mjcf_reader() {
    let write_to = std::env::var("FWDKIN_WRITE_MJCF_EXPORTS").ok();
    let mut rng = Rng::new(15);
    for (name, model) in models() {
        let xml = match to_mjcf(&model) {
            Ok(x) => x,
            Err(e) => {
                // Only a screw joint has no MJCF form; the error names it.
                assert!(
                    model
                        .joints()
                        .iter()
                        .any(|j| matches!(j.joint_type, fwdkin::model::JointType::Helical { .. })),
                    "{name}: {e}"
                );
                assert!(e.to_string().contains("helical"), "{name}: {e}");
                continue;
            }
        };
        let back = mjcf::load_str(&xml, None).unwrap_or_else(|e| panic!("{name}: {e}\n{xml}"));
        let qs: Vec<Vec<f64>> = (0..6).map(|_| random_q(&model, &mut rng)).collect();
        for q in &qs {
            let qpos = qpos_from_q(&model, q);
            assert_eq!(qpos.len(), back.dof(), "{name}: qpos length");
            for f in model.frames() {
                let a = model.frame_pose(q, &f.name).unwrap();
                let b = back
                    .frame_pose(&qpos, &f.name)
                    .unwrap_or_else(|e| panic!("{name}: {e}"));
                assert!(
                    diff(&a, &b) < 1e-9,
                    "{name}: frame {} differs by {:e}",
                    f.name,
                    diff(&a, &b)
                );
            }
        }
        if let Some(dir) = &write_to {
            std::fs::create_dir_all(dir).unwrap();
            std::fs::write(format!("{dir}/{name}.xml"), &xml).unwrap();
            let qpos: Vec<Vec<f64>> = qs.iter().map(|q| qpos_from_q(&model, q)).collect();
            let j = serde_json::json!({ "q": qpos, "q_model": qs });
            std::fs::write(format!("{dir}/{name}.q.json"), j.to_string()).unwrap();
        }
    }
}

#[test]
fn mujoco_loads_every_export_with_the_same_poses() {
    let mut checked = 0;
    for (name, model) in models() {
        let path = data(&format!("mjcf/exports/{name}.json"));
        let Ok(text) = std::fs::read_to_string(&path) else {
            // Only models with a helical joint have no export.
            assert!(
                to_mjcf(&model).is_err(),
                "{name}: no MuJoCo reference at {path}"
            );
            continue;
        };
        let reference: serde_json::Value = serde_json::from_str(&text).unwrap();
        for sample in reference["samples"].as_array().unwrap() {
            let q = floats(&sample["q_model"]);
            let qpos = qpos_from_q(&model, &q);
            let stored = floats(&sample["qpos"]);
            assert_eq!(stored.len(), qpos.len(), "{name}: qpos length");
            assert!(
                stored.iter().zip(&qpos).all(|(a, b)| (a - b).abs() < 1e-14),
                "{name}: qpos"
            );
            for f in model.frames() {
                let Some(m) = sample["frames"].get(&f.name) else {
                    panic!("{name}: MuJoCo has no body or site '{}'", f.name)
                };
                let m = floats(m);
                let a = model.frame_pose(&q, &f.name).unwrap();
                let mut worst: f64 = 0.0;
                for i in 0..3 {
                    for j in 0..3 {
                        worst = worst.max((a.rotation[i][j] - m[4 * i + j]).abs());
                    }
                    worst = worst.max((a.translation[i] - m[4 * i + 3]).abs());
                }
                assert!(
                    worst < 1e-9,
                    "{name}: frame {} differs from MuJoCo by {worst:e}",
                    f.name
                );
                checked += 1;
            }
        }
    }
    assert!(checked >= 900, "only {checked} poses compared");
}

#[test]
fn names_are_escaped_and_a_link_called_world_is_renamed() {
    let urdf = r#"<robot name="a&amp;b">
      <link name="base"/><link name="world"/><link name="x&lt;&quot;y"/>
      <joint name="j&amp;1" type="revolute"><parent link="base"/><child link="world"/>
        <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
      <joint name="j2" type="fixed"><parent link="world"/><child link="x&lt;&quot;y"/>
        <origin xyz="1 0 0"/></joint>
    </robot>"#;
    let model = fwdkin::frontend::urdf::load_str(urdf, None).unwrap();
    let xml = to_mjcf(&model).unwrap();
    assert!(xml.contains(r#"<mujoco model="a&amp;b">"#), "{xml}");
    assert!(xml.contains(r#"<body name="world_link">"#), "{xml}");
    assert!(
        xml.contains(r#"<body name="x&lt;&quot;y" pos="1 0 0">"#),
        "{xml}"
    );
    let back = mjcf::load_str(&xml, None).unwrap();
    assert_eq!(back.variable_names(), ["j&1"]);
    let p = back.frame_pose(&[FRAC_PI_2], "x<\"y").unwrap();
    assert!(diff(&p, &model.frame_pose(&[FRAC_PI_2], "x<\"y").unwrap()) < 1e-12);
    assert!((p.translation[1] - 1.0).abs() < 1e-12);
}
