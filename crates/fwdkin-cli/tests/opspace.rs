//! `fwdkin jacobian` and `fwdkin analyze` from the shell.

use serde_json::Value;
use std::process::Command;

fn fwdkin(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_fwdkin"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.success(),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

fn json(args: &[&str]) -> Value {
    let (ok, out, err) = fwdkin(args);
    assert!(ok, "{args:?}: {err}");
    serde_json::from_str(&out).unwrap()
}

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
    // In the tool's axes the stretched arm's tip moves along its y axis: (0, 2) and (0, 1).
    let j = v["jacobian"].as_array().unwrap();
    assert!(
        j[0][0].as_f64().unwrap().abs() < 1e-15 && (j[1][0].as_f64().unwrap() - 2.0).abs() < 1e-15
    );
    let v = json(&[
        "jacobian",
        "builtin:planar2r",
        "--q",
        "0.5,0.2",
        "--kind",
        "rpy",
        "--format",
        "json",
    ]);
    assert_eq!(v["rows"][5], "dyaw");
    assert!((v["rpy"][2].as_f64().unwrap() - 0.7).abs() < 1e-15);
    let (ok, _, err) = fwdkin(&[
        "jacobian",
        "builtin:planar2r",
        "--q",
        "0.5,0.2",
        "--kind",
        "zyz",
    ]);
    assert!(
        !ok && err.contains("representation singularity of zyz"),
        "{err}"
    );
}

#[test]
fn jacobian_rejects_bad_input_in_one_line() {
    let (ok, _, err) = fwdkin(&["jacobian", "builtin:planar2r", "--q", "0.5"]);
    assert!(
        !ok && err.contains("expected 2 joint values (q1, q2), got 1"),
        "{err}"
    );
    let (ok, _, err) = fwdkin(&["jacobian", "builtin:planar2r", "--q", "0.5,x"]);
    assert!(!ok && err.contains("'x'"), "{err}");
    let (ok, _, err) = fwdkin(&[
        "jacobian",
        "builtin:planar2r",
        "--q",
        "0,0",
        "--frame",
        "hand",
    ]);
    assert!(!ok && err.contains("unknown frame 'hand'"), "{err}");
    let (ok, _, err) = fwdkin(&["jacobian", "builtin:planar2r", "--q", "0,0", "--in", "tool"]);
    assert!(!ok && err.contains("--in"), "{err}");
    assert_eq!(err.lines().count(), 1);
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
    // Default task for a planar chain: planar (x, y, yaw), m = 3 > n.
    let v = json(&["analyze", "builtin:planar2r", "--format", "json"]);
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
    let (ok, _, err) = fwdkin(&["analyze", "builtin:planar2r", "--task", "x,w"]);
    assert!(!ok && err.contains("component 'w'"), "{err}");
}
