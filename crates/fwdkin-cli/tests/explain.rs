//! `fwdkin explain`: the derivation in each format, `--check` with its exit
//! status and JSON, and errors.

use std::process::Command;

fn fwdkin(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_fwdkin"))
        .args(args)
        .output()
        .unwrap()
}

fn stdout(out: &std::process::Output) -> String {
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn scara_derivation_in_the_terminal() {
    let out = fwdkin(&["explain", "builtin:scara"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = stdout(&out);
    for want in [
        "Rotational kinematics",
        "Translational kinematics",
        "Homogeneous transforms",
        "R₀₁ = e^(ĥ₁θ₁)",
        "⎡ −l1s1 − l2s12     ⎤",
        "⎣ d0 + d1 − θ3 − d3 ⎦",
        "T₀₄ = T₀₁T₁₂T₂₃T₃₄",
    ] {
        assert!(text.contains(want), "missing {want:?} in\n{text}");
    }
}

#[test]
fn every_format_with_values_at_q() {
    for (format, want) in [
        ("latex", "\\begin{bmatrix}"),
        ("markdown", "$$\n\\begin{aligned}"),
        ("html", "<math display=\"block\">"),
        ("text", "at q:"),
    ] {
        let out = fwdkin(&[
            "explain",
            "builtin:planar2r",
            "--format",
            format,
            "--q",
            "30,45",
            "--deg",
        ]);
        assert!(
            out.status.success(),
            "{format}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let s = stdout(&out);
        assert!(s.contains(want), "{format}: {s}");
        // cos 30° + cos 75° = 1.124844
        assert!(s.contains("1.124844"), "{format}: {s}");
    }
}

#[test]
fn check_equal_exits_0_and_differs_exits_1_with_a_hint() {
    let out = fwdkin(&[
        "explain",
        "builtin:scara",
        "--check",
        "px = -l1*sin(q1) - l2*s12",
        "--check",
        "r11 = cos(q1+q2+q4)",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stdout(&out));
    assert!(stdout(&out).contains("px = -l1*sin(q1) - l2*s12: equal (exact)"));
    let out = fwdkin(&["explain", "builtin:scara", "--check", "px = -l1*s1"]);
    assert_eq!(out.status.code(), Some(1));
    let s = stdout(&out);
    assert!(
        s.contains("differs (exact)") && s.contains("hint: missing term −l2s12"),
        "{s}"
    );
    assert!(s.contains("at q = q1 = "), "{s}");
    assert!(out.stderr.is_empty());
}

#[test]
fn check_json_for_graders() {
    let out = fwdkin(&[
        "explain",
        "builtin:planar3r",
        "--format",
        "json",
        "--check",
        "x = c1 + 0.8c12 + 0.4c123",
        "--check",
        "phi = q1 + q2",
    ]);
    assert_eq!(out.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["all_equal"], false);
    let checks = v["checks"].as_array().unwrap();
    assert_eq!(checks[0]["equal"], true);
    assert_eq!(checks[0]["comparison"], "exact");
    assert_eq!(checks[1]["equal"], false);
    assert_eq!(checks[1]["hint"], "missing term θ3");
    let q = &checks[1]["q"];
    let (q1, q2, q3) = (
        q["q1"].as_f64().unwrap(),
        q["q2"].as_f64().unwrap(),
        q["q3"].as_f64().unwrap(),
    );
    assert!((checks[1]["expected"].as_f64().unwrap() - (q1 + q2 + q3)).abs() < 1e-12);
    assert!((checks[1]["got"].as_f64().unwrap() - (q1 + q2)).abs() < 1e-12);
}

#[test]
fn bad_input_is_one_line_and_non_zero() {
    for (args, want) in [
        (
            vec!["explain", "builtin:scara", "--check", "px = l1 c1 +"],
            "column 13",
        ),
        (
            vec!["explain", "builtin:scara", "--check", "qq = 1"],
            "unknown entry 'qq",
        ),
        (vec!["explain", "builtin:scara", "--q", "1,2"], "--q"),
        (vec!["explain", "builtin:scara", "--frame", "nope"], "nope"),
        (
            vec!["explain", "builtin:scara", "--format", "json"],
            "--check",
        ),
    ] {
        let out = fwdkin(&args);
        assert!(!out.status.success(), "{args:?}");
        let e = String::from_utf8_lossy(&out.stderr);
        assert_eq!(e.lines().count(), 1, "{e}");
        assert!(e.contains(want), "{args:?}: {e}");
    }
}

fn data(name: &str) -> String {
    format!(
        "{}/../fwdkin/tests/data/explain/{name}",
        env!("CARGO_MANIFEST_DIR")
    )
}

#[test]
fn a_screw_model_file_is_explained_in_screw_form() {
    let out = fwdkin(&[
        "explain",
        &data("ur5_space.toml"),
        "--q",
        "0.1,0.2,0.3,0.4,0.5,0.6",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("screw axes, space form"), "{text}");
    assert!(text.contains("e^([S₁]θ₁)"), "{text}");
    // S2 = (0, 1, 0, −H1, 0, 0) with H1 = 0.089, as Lynch & Park list it.
    assert!(text.contains("−0.089"), "{text}");
    let body = fwdkin(&["explain", &data("ur5_body.toml")]);
    let body = String::from_utf8_lossy(&body.stdout);
    assert!(
        body.contains("screw axes, body form") && body.contains("e^([B₆]θ₆)"),
        "{body}"
    );
}

#[test]
fn notation_option_forces_screw_and_rejects_what_the_model_is_not() {
    let out = fwdkin(&["explain", "builtin:planar2r", "--notation", "screw"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains("T(θ) = e^([S₁]θ₁)e^([S₂]θ₂)M"));
    let bad = fwdkin(&["explain", &data("ur5_space.toml"), "--notation", "dh"]);
    assert!(!bad.status.success());
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(
        err.contains("not a standard DH table") && err.lines().count() == 1,
        "{err}"
    );
    let unknown = fwdkin(&["explain", "builtin:scara", "--notation", "craig"]);
    assert!(!unknown.status.success());
    assert!(String::from_utf8_lossy(&unknown.stderr).contains("notation 'craig'"));
}
