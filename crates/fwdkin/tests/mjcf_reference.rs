//! MJCF models against MuJoCo's own `mj_kinematics`: every body, site and
//! fixed camera (`mj_camlight`), at
//! MuJoCo's qpos0 and at random qpos, to 1e-9. The numbers were computed by
//! the `mujoco` Python package (tests/data/mjcf/generate_reference.py); this
//! test needs no MuJoCo.

use fwdkin::frontend::mjcf;
use serde_json::Value;

const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/mjcf");

/// Checks every frame of every sample of `reference/NAME.json`; returns how many poses were compared.
fn check(name: &str) -> usize {
    let path = format!("{DATA}/{name}.xml");
    let model = mjcf::load_file(&path).unwrap_or_else(|e| panic!("{e}"));
    let text = std::fs::read_to_string(format!("{DATA}/reference/{name}.json")).unwrap();
    let reference: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(
        reference["nq"].as_u64().unwrap() as usize,
        model.dof(),
        "{name}: nq"
    );
    let mut compared = 0;
    for sample in reference["samples"].as_array().unwrap() {
        let q: Vec<f64> = sample["qpos"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        for (frame, m) in sample["frames"].as_object().unwrap() {
            let m: Vec<f64> = m
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect();
            let p = model
                .frame_pose(&q, frame)
                .unwrap_or_else(|e| panic!("{name}: frame {frame}: {e}"));
            let mut worst: f64 = 0.0;
            for i in 0..3 {
                for j in 0..3 {
                    worst = worst.max((p.rotation[i][j] - m[4 * i + j]).abs());
                }
                worst = worst.max((p.translation[i] - m[4 * i + 3]).abs());
            }
            assert!(
                worst < 1e-9,
                "{name}: frame {frame} at q {q:?} differs from MuJoCo by {worst:e}"
            );
            compared += 1;
        }
    }
    compared
}

#[test]
fn panda_matches_mujoco_on_every_body() {
    // 13 bodies (world included) at 9 configurations.
    assert_eq!(check("panda"), 13 * 9);
}

#[test]
fn ur5e_matches_mujoco_on_every_body_and_site() {
    assert_eq!(check("ur5e"), 9 * 9);
}

#[test]
fn leap_hand_with_eight_joint_classes_matches_mujoco() {
    assert_eq!(check("leap_hand"), 18 * 9);
}

#[test]
fn go1_quadruped_with_a_free_joint_matches_mujoco() {
    assert_eq!(check("go1"), 20 * 9);
}

#[test]
fn mujoco_humanoid_with_its_root_welded_matches_mujoco() {
    // MuJoCo's own humanoid.xml (degrees, nested classes under a childclass,
    // two joints sharing an anchor, knee and ankle anchors) without its free joint.
    assert_eq!(check("humanoid_welded"), 18 * 9);
}

#[test]
fn mujoco_humanoid_with_its_free_root_matches_mujoco() {
    assert_eq!(check("humanoid"), 18 * 9);
}

#[test]
fn hand_written_features_match_mujoco() {
    // Orientation forms in degrees with eulerseq zyx, nested defaults,
    // childclass on bodies and frames, anchors, ref, two joints per body,
    // unnamed bodies and sites, a body and a site both called 'tip', a camera.
    assert_eq!(check("features"), 14 * 9);
}

#[test]
fn every_orientation_form_with_an_extrinsic_eulerseq_matches_mujoco() {
    // quat (not unit), axisangle, euler with eulerseq XZY, xyaxes, zaxis, nested
    // frames, three joints in one body with anchors and a ref.
    assert_eq!(check("orientations"), 8 * 9);
}

#[test]
fn included_files_match_mujoco() {
    assert_eq!(check("include_main"), 4 * 9);
    // world, part, leaf_in_main_dir: MuJoCo resolves a nested include against the main file's directory.
    assert_eq!(check("include_dirs"), 3 * 9);
}

#[test]
fn humanoid_with_ball_and_free_joints_matches_mujoco() {
    assert_eq!(check("humanoid_ball"), 9 * 9);
}
