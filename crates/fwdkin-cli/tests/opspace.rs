//! `fwdkin jacobian` and `fwdkin analyze` from the shell.

mod support;

use support::{err, fwdkin, json_of as json, ok};

#[test]
fn jacobian_json_is_the_planar_2r_closed_form() {
    let (t1, t2) = (0.3f64, 0.4f64);
    let v = json(&[
        "jacobian",
        "builtin:planar2r",
        "--q",
        "0.3,0.4",
        "--format",
        "json",
    ]);
    assert_eq!(v["frame"], "tool");
    let j = v["jacobian"].as_array().unwrap();
    assert_eq!(j.len(), 6);
    let at = |r: usize, c: usize| j[r][c].as_f64().unwrap();
    // Siciliano (3.41), a1 = a2 = 1.
    assert!((at(0, 0) + t1.sin() + (t1 + t2).sin()).abs() < 1e-14);
    assert!((at(0, 1) + (t1 + t2).sin()).abs() < 1e-14);
    assert!((at(1, 0) - t1.cos() - (t1 + t2).cos()).abs() < 1e-14);
    assert!((at(1, 1) - (t1 + t2).cos()).abs() < 1e-14);
    assert_eq!((at(5, 0), at(5, 1)), (1.0, 1.0));
    // Planar chain: manipulability over x, y is a1 a2 |sin θ2|.
    assert_eq!(v["task"], "planar-position");
    assert!((v["manipulability"].as_f64().unwrap() - t2.sin()).abs() < 1e-14);
}

#[test]
fn jacobian_in_frame_and_analytical() {
    let v = json(&[
        "jacobian",
        "builtin:planar2r",
        "--q",
        "0.5,0",
        "--in",
        "frame",
        "--format",
        "json",
    ]);
    // The tool frame is Siciliano's: n = z0, a along link 2, so s = a × n.
    // Stretched arm, unit rate of θ1: the tip moves at 2 m/s perpendicular
    // to the arm, which is −s; nothing along n or a.
    let j = v["jacobian"].as_array().unwrap();
    let at = |r: usize, c: usize| j[r][c].as_f64().unwrap();
    assert!(at(0, 0).abs() < 1e-15 && (at(1, 0) + 2.0).abs() < 1e-15 && at(2, 0).abs() < 1e-15);
    assert!((at(1, 1) + 1.0).abs() < 1e-15);
    // The rotation is about z0 = n: angular rows (1, 0, 0) in the frame.
    assert_eq!((at(3, 0), at(4, 0), at(5, 0)), (1.0, 0.0, 0.0));
    let v = json(&[
        "jacobian",
        "builtin:planar2r",
        "--q",
        "0.5,0.2",
        "--kind",
        "zyz",
        "--format",
        "json",
    ]);
    assert_eq!(v["rows"][3], "dalpha");
    // R = Rz(θ1 + θ2) Ry(π/2) Rz(π): α = θ1 + θ2, and α̇ = θ̇1 + θ̇2.
    assert!((v["zyz"][0].as_f64().unwrap() - 0.7).abs() < 1e-15);
    let j = v["jacobian"].as_array().unwrap();
    for ((a, b), g) in j[3]
        .as_array()
        .unwrap()
        .iter()
        .zip(j[4].as_array().unwrap())
        .zip(j[5].as_array().unwrap())
    {
        assert!((a.as_f64().unwrap() - 1.0).abs() < 1e-15);
        assert!(b.as_f64().unwrap().abs() < 1e-15 && g.as_f64().unwrap().abs() < 1e-15);
    }
    // x = n = z0 means pitch = −π/2 for every q: RPY is singular there.
    let e = err(fwdkin(&[
        "jacobian",
        "builtin:planar2r",
        "--q",
        "0.5,0.2",
        "--kind",
        "rpy",
    ]));
    assert!(e.contains("representation singularity of rpy"), "{e}");
}

#[test]
fn jacobian_rejects_bad_input_in_one_line() {
    let e = err(fwdkin(&["jacobian", "builtin:planar2r", "--q", "0.5"]));
    assert!(e.contains("expected 2 joint values (q1, q2), got 1"), "{e}");
    let e = err(fwdkin(&["jacobian", "builtin:planar2r", "--q", "0.5,x"]));
    assert!(e.contains("'x'"), "{e}");
    let e = err(fwdkin(&[
        "jacobian",
        "builtin:planar2r",
        "--q",
        "0,0",
        "--frame",
        "hand",
    ]));
    assert!(e.contains("unknown frame 'hand'"), "{e}");
    let e = err(fwdkin(&[
        "jacobian",
        "builtin:planar2r",
        "--q",
        "0,0",
        "--in",
        "tool",
    ]));
    assert!(e.contains("--in"), "{e}");
    assert_eq!(e.lines().count(), 1);
}

#[test]
fn analyze_planar_2r() {
    let v = json(&[
        "analyze",
        "builtin:planar2r",
        "--task",
        "planar-position",
        "--format",
        "json",
    ]);
    assert_eq!(
        (
            &v["n"],
            &v["m"],
            &v["redundant"],
            &v["degree"],
            &v["jacobian_rank"]
        ),
        (&2.into(), &2.into(), &false.into(), &0.into(), &2.into())
    );
    // --task planar adds the angle: (x, y, yaw), m = 3 > n.
    let v = json(&[
        "analyze",
        "builtin:planar2r",
        "--task",
        "planar",
        "--format",
        "json",
    ]);
    assert_eq!(v["task"], "planar");
    assert_eq!((&v["m"], &v["jacobian_rank"]), (&3.into(), &2.into()));
    // x alone: redundant of degree 1.
    let v = json(&[
        "analyze",
        "builtin:planar2r",
        "--task",
        "x",
        "--format",
        "json",
    ]);
    assert_eq!(
        (&v["m"], &v["redundant"], &v["degree"]),
        (&1.into(), &true.into(), &1.into())
    );
    let v = json(&[
        "analyze",
        "builtin:planar2r",
        "--task",
        "planar-position",
        "--singularities",
        "--format",
        "json",
    ]);
    let s = v["singularities"].as_array().unwrap();
    assert!(!s.is_empty());
    for c in s {
        assert_eq!(c["rank"], 1);
        assert!(c["q"][1].as_f64().unwrap().sin().abs() < 1e-12);
    }
    let e = err(fwdkin(&["analyze", "builtin:planar2r", "--task", "x,w"]));
    assert!(e.contains("component 'w'"), "{e}");
}

#[test]
fn fk_repr_planar_is_the_planar_3r_closed_form() {
    // builtin:planar3r: a = 1, 0.8, 0.4 m.
    let (t1, t2, t3) = (0.3f64, -0.7f64, 1.1f64);
    let v = json(&[
        "fk",
        "builtin:planar3r",
        "--q",
        "0.3,-0.7,1.1",
        "--repr",
        "planar",
        "--format",
        "json",
    ]);
    let x = v["frames"]["tool"]["planar"].as_array().unwrap();
    let (c1, c12, c123) = (t1.cos(), (t1 + t2).cos(), (t1 + t2 + t3).cos());
    let (s1, s12, s123) = (t1.sin(), (t1 + t2).sin(), (t1 + t2 + t3).sin());
    assert!((x[0].as_f64().unwrap() - (c1 + 0.8 * c12 + 0.4 * c123)).abs() < 1e-14);
    assert!((x[1].as_f64().unwrap() - (s1 + 0.8 * s12 + 0.4 * s123)).abs() < 1e-14);
    assert!((x[2].as_f64().unwrap() - (t1 + t2 + t3)).abs() < 1e-14);
    let out = ok(fwdkin(&[
        "fk",
        "builtin:planar3r",
        "--q",
        "90,0,0",
        "--deg",
        "--repr",
        "planar",
    ]));
    assert!(
        out.contains("world_T_tool: x = [px, py, φ], angles in degrees"),
        "{out}"
    );
    assert!(out.contains("90.000000"), "{out}");
    // A spatial arm is no planar chain: the error names the joint.
    let e = err(fwdkin(&["fk", "builtin:puma560", "--repr", "planar"]));
    assert!(e.contains("not a planar chain: joint 'q2'"), "{e}");
}

#[test]
fn fk_repr_orientation_keys_and_known_values() {
    let h = 0.5f64.sqrt();
    // planar3r at θ1 = π/2: the tool frame is Rz(π/2).
    let q = "1.5707963267948966,0,0";
    let repr_at = |q: &str, r: &str, deg: &[&str]| {
        let mut args = vec!["fk", "builtin:planar3r", "--q", q, "--repr", r];
        args.extend_from_slice(deg);
        json(&[&args[..], &["--format", "json"]].concat())
    };
    let repr = |r: &str| repr_at(q, r, &[]);
    let v = repr("quat");
    let t = &v["frames"]["tool"];
    let p = t["p"].as_array().unwrap();
    assert!(p[0].as_f64().unwrap().abs() < 1e-15 && (p[1].as_f64().unwrap() - 2.2).abs() < 1e-15);
    let quat: Vec<f64> = t["quat"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert!(
        (quat[0] - h).abs() < 1e-15
            && quat[1] == 0.0
            && quat[2] == 0.0
            && (quat[3] - h).abs() < 1e-15
    );
    let v = repr("rpy");
    assert_eq!(v["frames"]["tool"]["singular"], false);
    assert!(
        (v["frames"]["tool"]["rpy"][2].as_f64().unwrap() - std::f64::consts::FRAC_PI_2).abs()
            < 1e-15
    );
    let v = repr("axis-angle");
    let aa = v["frames"]["tool"]["axis_angle"].as_array().unwrap();
    assert_eq!(aa.len(), 4);
    assert!((aa[2].as_f64().unwrap() - 1.0).abs() < 1e-15);
    assert!((aa[3].as_f64().unwrap() - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    let v = repr("rotvec");
    assert!(
        (v["frames"]["tool"]["rotvec"][2].as_f64().unwrap() - std::f64::consts::FRAC_PI_2).abs()
            < 1e-15
    );
    // ZYZ of Rz(π/2) is singular (β = 0): γ = 0, α = π/2.
    let v = repr("zyz");
    assert_eq!(v["frames"]["tool"]["singular"], true);
    assert_eq!(v["frames"]["tool"]["zyz"][2], 0.0);
    let out = ok(fwdkin(&[
        "fk",
        "builtin:planar3r",
        "--q",
        q,
        "--repr",
        "zyz",
    ]));
    assert!(out.contains("γ set to 0"), "{out}");
    // --deg prints angles in degrees (the quaternion has none).
    let v = repr_at("90,0,0", "rpy", &["--deg"]);
    assert!((v["frames"]["tool"]["rpy"][2].as_f64().unwrap() - 90.0).abs() < 1e-12);
    let v = repr_at("90,0,0", "quat", &["--deg"]);
    assert!((v["frames"]["tool"]["quat"][3].as_f64().unwrap() - h).abs() < 1e-15);
    // matrix keeps the foundation's layout.
    let v = repr("matrix");
    assert_eq!(v["frames"]["tool"].as_array().unwrap().len(), 4);
}

#[test]
fn manipulability_is_of_the_geometric_jacobian_whatever_is_printed() {
    let q = "0,0.5,-0.5,0,0.3,0";
    let w = |extra: &[&str]| {
        let mut args = vec!["jacobian", "builtin:puma560", "--q", q, "--format", "json"];
        args.extend_from_slice(extra);
        json(&args)["manipulability"].as_f64().unwrap()
    };
    let base = w(&[]);
    assert!(base > 0.01);
    assert!((w(&["--kind", "zyz"]) - base).abs() < 1e-15);
    assert!((w(&["--in", "frame"]) - base).abs() < 1e-15);
}

/// Regression: `jacobian` defaulted to planar-position and `analyze` to
/// planar (m = 3), so `analyze builtin:planar2r` reported a rank deficiency
/// the arm does not have for its default task.
#[test]
fn jacobian_and_analyze_share_one_default_task() {
    for (model, m, redundant) in [
        ("builtin:planar2r", 2, false),
        ("builtin:planar3r", 2, true),
        ("builtin:puma560", 6, false),
    ] {
        let a = json(&["analyze", model, "--format", "json"]);
        let j = json(&["jacobian", model, "--format", "json"]);
        assert_eq!(a["task"], j["task"], "{model}");
        assert_eq!(a["m"], m, "{model}");
        assert_eq!(a["redundant"], redundant, "{model}");
        assert_eq!(a["full_rank"], true, "{model}");
    }
}
