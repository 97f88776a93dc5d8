//! `fwdkin convert`: the derived tables and exports as the command prints them.

mod support;

use support::{err_alone as err, fwdkin, json, ok, robot};

#[test]
fn text_dh_table_of_the_puma_is_the_textbook_one() {
    let out = ok(fwdkin(&[
        "convert",
        "builtin:puma560",
        "--to",
        "dh",
        "--format",
        "text",
    ]));
    assert_eq!(
        out.lines().next(),
        Some("chain: 6 joints from 'link0' to 'tool'")
    );
    let lines: Vec<&str> = out.lines().skip(1).collect();
    assert_eq!(
        lines[1],
        "i  joint  θ   d        a       α     type      offset"
    );
    assert_eq!(lines[2], "1  q1     q1  0.67183  0       π/2   revolute  0");
    assert_eq!(lines[3], "2  q2     q2  0        0.4318  0     revolute  0");
    assert_eq!(lines[4], "3  q3     q3  0.15005  0.0203  -π/2  revolute  0");
    assert_eq!(lines[5], "4  q4     q4  0.4318   0       π/2   revolute  0");
    assert!(
        out.contains("base T_b0:") && out.contains("tool T_ne:"),
        "{out}"
    );
}

#[test]
fn urdf_chain_by_frame_keeps_the_joint_names() {
    let out = ok(fwdkin(&[
        "convert",
        &robot("ur5"),
        "--to",
        "dh",
        "--frame",
        "tool0",
    ]));
    assert!(out.contains("[dh]"), "{out}");
    assert!(
        out.contains(
            "{ name = \"shoulder_pan_joint\", type = \"revolute\", theta = 0.0, d = 0.089159,"
        ),
        "{out}"
    );
    let out = ok(fwdkin(&[
        "convert",
        &robot("iiwa14"),
        "--to",
        "ets",
        "--format",
        "text",
    ]));
    // The URDF's origins (joint_a2 at x = -0.00043624, z = 0.36) and its
    // axes z, y, z, -y, ...: coordinate axes, so no alignment constants.
    assert!(
        out.starts_with(
            "Rz(q1) Tx(-0.00043624) Tz(0.36) Ry(q2) Rz(q3) Tx(0.00043624) Tz(0.42) Ry(-q4)"
        ),
        "{out}"
    );
    let out = ok(fwdkin(&[
        "convert",
        &robot("panda"),
        "--to",
        "poe",
        "--frame",
        "panda_link8",
    ]));
    assert!(out.contains("names   = [\"panda_joint1\""), "{out}");
}

#[test]
fn bad_conversions_are_one_line_errors() {
    let e = err(fwdkin(&[
        "convert",
        &robot("panda"),
        "--to",
        "mdh",
        "--frame",
        "panda_rightfinger",
    ]));
    assert!(e.contains("mimics 'panda_finger_joint1'"), "{e}");
    let e = err(fwdkin(&["convert", &robot("solo12"), "--to", "dh"]));
    assert!(e.contains("FL_FOOT, FR_FOOT, HL_FOOT, HR_FOOT"), "{e}");
    let e = err(fwdkin(&[
        "convert",
        &robot("ur5"),
        "--to",
        "dh",
        "--frame",
        "nope",
    ]));
    assert!(e.contains("unknown frame 'nope'"), "{e}");
    let e = err(fwdkin(&[
        "convert",
        "builtin:ur5",
        "--to",
        "dh",
        "--tolerance",
        "-1",
    ]));
    assert!(e.contains("--tolerance"), "{e}");
}

/// `fwdkin fk MODEL --q Q --frame FRAME --format json`: that frame's matrix.
fn fk_matrix(model: &str, q: &str, frame: &str) -> Vec<f64> {
    let out = ok(fwdkin(&[
        "fk", model, "--q", q, "--frame", frame, "--format", "json",
    ]));
    json(&out)["frames"][frame]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|r| r.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()))
        .collect()
}

#[test]
fn converted_model_files_load_back_and_give_the_same_pose() {
    let dir = support::tmp_dir("convert");
    let ur5 = robot("ur5");
    let q = r#"{"shoulder_pan_joint": 0.3, "shoulder_lift_joint": -1.1, "elbow_joint": 0.7, "wrist_1_joint": 2.0, "wrist_2_joint": -0.4, "wrist_3_joint": 1.3}"#;
    let want = fk_matrix(&ur5, q, "tool0");
    for to in ["dh", "mdh", "poe", "ets"] {
        let text = ok(fwdkin(&["convert", &ur5, "--to", to, "--frame", "tool0"]));
        let path = dir.join(format!("ur5-{to}.toml"));
        std::fs::write(&path, text).unwrap();
        // The ETS string names its joints q1 … q6; the others keep the URDF's names.
        let q = if to == "ets" {
            "0.3,-1.1,0.7,2.0,-0.4,1.3"
        } else {
            q
        };
        let got = fk_matrix(path.to_str().unwrap(), q, "tool");
        let d = got
            .iter()
            .zip(&want)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(d < 1e-9, "--to {to}: differs by {d:e}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn mjcf_export_loads_back_with_the_same_pose_of_every_link() {
    let dir = support::tmp_dir("convert-mjcf");
    let ur5 = robot("ur5");
    let q = "0.3,-1.1,0.7,2.0,-0.4,1.3";
    let text = ok(fwdkin(&["convert", &ur5, "--to", "mjcf"]));
    assert!(text.starts_with("<mujoco model=\"ur5\">"), "{text}");
    // No extension: the `<mujoco>` root decides the format.
    let path = dir.join("ur5-exported");
    std::fs::write(&path, text).unwrap();
    for frame in ["shoulder_link", "wrist_3_link", "tool0"] {
        let want = fk_matrix(&ur5, q, frame);
        let got = fk_matrix(path.to_str().unwrap(), q, frame);
        let d = got
            .iter()
            .zip(&want)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(d < 1e-9, "{frame}: differs by {d:e}");
    }
    let e = err(fwdkin(&[
        "convert", &ur5, "--to", "mjcf", "--frame", "tool0",
    ]));
    assert!(
        e.contains("--to mjcf writes the whole model as MJCF"),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
