//! The `fwdkin` command's contract, tested on the built binary: the JSON
//! output against closed forms, the text layout, `--deg`, `--relative-to`,
//! `--q-file`, and a one-line error for every bad input.

use serde_json::Value;
use std::io::Write;
use std::process::{Command, Output, Stdio};

fn fwdkin(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fwdkin"))
        .args(args)
        .output()
        .expect("the fwdkin binary runs")
}

fn fwdkin_with_stdin(args: &[&str], input: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_fwdkin"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the fwdkin binary runs");
    let mut stdin = child.stdin.take().unwrap();
    let input = input.to_string();
    let writer = std::thread::spawn(move || {
        let _ = stdin.write_all(input.as_bytes());
    });
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    out
}

/// Stdout of a successful run (stderr must be empty: no warnings expected).
fn ok(out: Output) -> String {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "failed: {stderr}");
    assert!(stderr.is_empty(), "unexpected stderr: {stderr}");
    String::from_utf8(out.stdout).unwrap()
}

/// The error message of a failed run: exactly one line `fwdkin: error: ...`
/// on stderr, nothing on stdout, a non-zero status.
fn err(out: Output) -> String {
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert!(
        !out.status.success(),
        "succeeded, stdout: {}",
        String::from_utf8_lossy(&out.stdout)
    );
    assert!(!stderr.contains("panicked"), "panic: {stderr}");
    assert_eq!(stderr.lines().count(), 1, "not one line: {stderr:?}");
    let line = stderr.trim_end();
    assert!(line.starts_with("fwdkin: error: "), "{line}");
    line["fwdkin: error: ".len()..].to_string()
}

fn json(text: &str) -> Value {
    serde_json::from_str(text).unwrap_or_else(|e| panic!("not JSON ({e}): {text}"))
}

/// A frame's 4×4 matrix from the JSON output.
fn matrix(v: &Value) -> [[f64; 4]; 4] {
    let mut m = [[0.0; 4]; 4];
    let rows = v.as_array().expect("4 rows");
    assert_eq!(rows.len(), 4);
    for (i, r) in rows.iter().enumerate() {
        let r = r.as_array().expect("a row");
        assert_eq!(r.len(), 4);
        for (j, x) in r.iter().enumerate() {
            m[i][j] = x.as_f64().expect("a number");
        }
    }
    m
}

fn mat_mul(a: &[[f64; 4]; 4], b: &[[f64; 4]; 4]) -> [[f64; 4]; 4] {
    let mut c = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            c[i][j] = (0..4).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

/// Inverse of a homogeneous transform: [Rᵀ, −Rᵀp].
fn inverse(m: &[[f64; 4]; 4]) -> [[f64; 4]; 4] {
    let mut r = [[0.0; 4]; 4];
    for i in 0..3 {
        for j in 0..3 {
            r[i][j] = m[j][i];
        }
        r[i][3] = -(0..3).map(|k| m[k][i] * m[k][3]).sum::<f64>();
    }
    r[3][3] = 1.0;
    r
}

fn assert_close(a: &[[f64; 4]; 4], b: &[[f64; 4]; 4], tol: f64) {
    for i in 0..4 {
        for j in 0..4 {
            assert!(
                (a[i][j] - b[i][j]).abs() <= tol,
                "[{i}][{j}]: {a:?} vs {b:?}"
            );
        }
    }
}

/// Rotation orthonormal with det +1, last row [0, 0, 0, 1].
fn assert_homogeneous(m: &[[f64; 4]; 4]) {
    assert_eq!(m[3], [0.0, 0.0, 0.0, 1.0]);
    for i in 0..3 {
        for j in 0..3 {
            let d: f64 = (0..3).map(|k| m[k][i] * m[k][j]).sum();
            assert!((d - if i == j { 1.0 } else { 0.0 }).abs() < 1e-12);
        }
    }
    let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    assert!((det - 1.0).abs() < 1e-12);
}

/// The planar 2R arm's tool position (a1 = a2 = 1): (c1 + c12, s1 + s12, 0).
fn planar2r_tool_position(q1: f64, q2: f64) -> [f64; 3] {
    [q1.cos() + (q1 + q2).cos(), q1.sin() + (q1 + q2).sin(), 0.0]
}

fn assert_position(m: &[[f64; 4]; 4], p: [f64; 3]) {
    for i in 0..3 {
        assert!(
            (m[i][3] - p[i]).abs() < 1e-14,
            "p[{i}] = {} vs {}",
            m[i][3],
            p[i]
        );
    }
}

#[test]
fn json_contract_matches_the_planar2r_closed_form() {
    let out = ok(fwdkin(&[
        "fk",
        "builtin:planar2r",
        "--q",
        "0.3,-0.5",
        "--format",
        "json",
    ]));
    assert_eq!(out.lines().count(), 1, "one object on one line: {out}");
    let v = json(&out);
    let keys: Vec<&String> = v.as_object().unwrap().keys().collect();
    assert_eq!(keys, ["model", "q", "frames"]);
    assert_eq!(v["model"], "planar2r");
    assert_eq!(v["q"], json(r#"{"q1": 0.3, "q2": -0.5}"#));
    let frames = v["frames"].as_object().unwrap();
    assert_eq!(
        frames.keys().collect::<Vec<_>>(),
        ["tool"],
        "ee is the tool frame"
    );
    let m = matrix(&frames["tool"]);
    assert_homogeneous(&m);
    assert_position(&m, planar2r_tool_position(0.3, -0.5));
}

#[test]
fn json_numbers_parse_back_to_the_same_f64() {
    let q = [0.123456789012345, -2.2];
    let arg = format!("{},{}", q[0], q[1]);
    let v = json(&ok(fwdkin(&[
        "fk",
        "builtin:planar2r",
        "--q",
        &arg,
        "--format",
        "json",
    ])));
    let model = fwdkin::load("builtin:planar2r").unwrap();
    let expected = model.frame_pose_by_name(&q, "tool").unwrap().to_matrix();
    let got = matrix(&v["frames"]["tool"]);
    for i in 0..4 {
        for j in 0..4 {
            assert_eq!(got[i][j].to_bits(), expected[i][j].to_bits(), "[{i}][{j}]");
        }
    }
    assert_eq!(v["q"]["q1"].as_f64().unwrap().to_bits(), q[0].to_bits());
}

#[test]
fn frames_all_lists_every_frame_in_model_order() {
    let v = json(&ok(fwdkin(&[
        "fk",
        "builtin:planar2r",
        "--q",
        "0.7,0.4",
        "--frames",
        "all",
        "--format",
        "json",
    ])));
    let frames = v["frames"].as_object().unwrap();
    assert_eq!(
        frames.keys().collect::<Vec<_>>(),
        ["link0", "link1", "link2", "tool"]
    );
    let link1 = matrix(&frames["link1"]);
    assert_position(&link1, [0.7f64.cos(), 0.7f64.sin(), 0.0]);
    assert_position(&matrix(&frames["link2"]), planar2r_tool_position(0.7, 0.4));
}

#[test]
fn frame_option_picks_frames_in_the_given_order_without_repeats() {
    let v = json(&ok(fwdkin(&[
        "fk",
        "builtin:planar2r",
        "--frame",
        "link1",
        "--frame",
        "link0",
        "--frame",
        "link1",
        "--format",
        "json",
    ])));
    let frames = v["frames"].as_object().unwrap();
    assert_eq!(frames.keys().collect::<Vec<_>>(), ["link1", "link0"]);
    assert_position(&matrix(&frames["link1"]), [1.0, 0.0, 0.0]);
}

#[test]
fn omitted_q_is_all_zeros() {
    let v = json(&ok(fwdkin(&["fk", "builtin:planar2r", "--format", "json"])));
    assert_eq!(v["q"], json(r#"{"q1": 0.0, "q2": 0.0}"#));
    assert_position(&matrix(&v["frames"]["tool"]), [2.0, 0.0, 0.0]);
}

#[test]
fn leading_minus_in_q_is_a_value_not_an_option() {
    for q in [["--q", "-0.5,1.2"], ["--q=-0.5,1.2", "--frames=ee"]] {
        let args = [&["fk", "builtin:planar2r"], &q[..], &["--format", "json"]].concat();
        let v = json(&ok(fwdkin(&args)));
        assert_position(
            &matrix(&v["frames"]["tool"]),
            planar2r_tool_position(-0.5, 1.2),
        );
    }
}

#[test]
fn q_as_json_object_by_joint_name_missing_joints_zero() {
    let v = json(&ok(fwdkin(&[
        "fk",
        "builtin:planar2r",
        "--q",
        r#"{"q2": 0.5}"#,
        "--format",
        "json",
    ])));
    assert_eq!(v["q"], json(r#"{"q1": 0.0, "q2": 0.5}"#));
    assert_position(
        &matrix(&v["frames"]["tool"]),
        planar2r_tool_position(0.0, 0.5),
    );
}

#[test]
fn text_output_shows_the_matrix_with_n_s_a_p_columns() {
    let out = ok(fwdkin(&["fk", "builtin:planar2r", "--q", "0.3,-0.5"]));
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "planar2r: q1 = 0.3, q2 = -0.5");
    assert_eq!(lines[1], "");
    assert_eq!(lines[2], "world_T_tool =");
    let header: Vec<&str> = lines[3].split_whitespace().collect();
    assert_eq!(header, ["n", "s", "a", "p"]);
    let p = planar2r_tool_position(0.3, -0.5);
    let rows: Vec<Vec<&str>> = lines[4..8]
        .iter()
        .map(|l| {
            let l = l.trim();
            assert!(l.starts_with('[') && l.ends_with(']'), "{l}");
            l[1..l.len() - 1].split_whitespace().collect()
        })
        .collect();
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), 5, "n s a | p: {r:?}");
        assert_eq!(r[3], "|");
        let pi = if i < 3 { p[i] } else { 1.0 };
        assert_eq!(r[4], format!("{pi:.6}").replace("-0.000000", "0.000000"));
    }
    // Aligned: the bar and the closing bracket in the same column on every row.
    let bars: Vec<usize> = lines[4..8].iter().map(|l| l.find('|').unwrap()).collect();
    assert!(bars.windows(2).all(|w| w[0] == w[1]), "{out}");
    let p_col = lines[3].rfind('p').unwrap();
    let ends: Vec<usize> = lines[4..8].iter().map(|l| l.len() - 2).collect();
    assert!(
        ends.iter().all(|&e| e - 1 == p_col),
        "p header over the p column: {out}"
    );
    assert!(!out.contains("-0.000000"), "{out}");
}

#[test]
fn deg_reads_and_prints_angles_in_degrees() {
    let deg = json(&ok(fwdkin(&[
        "fk",
        "builtin:planar2r",
        "--q",
        "30,-45",
        "--deg",
        "--format",
        "json",
    ])));
    assert_eq!(
        deg["q"],
        json(r#"{"q1": 30.0, "q2": -45.0}"#),
        "q printed in degrees"
    );
    let (q1, q2) = (30f64.to_radians(), (-45f64).to_radians());
    let m = matrix(&deg["frames"]["tool"]);
    assert_position(&m, planar2r_tool_position(q1, q2));
    assert_homogeneous(&m);

    let text = ok(fwdkin(&[
        "fk",
        "builtin:planar2r",
        "--q",
        "30,-45",
        "--deg",
    ]));
    assert!(
        text.starts_with("planar2r: q1 = 30°, q2 = -45°\n"),
        "{text}"
    );
    // Matrices stay matrices: the same text as for the radian values.
    let rad = ok(fwdkin(&[
        "fk",
        "builtin:planar2r",
        "--q",
        &format!("{q1},{q2}"),
    ]));
    let body = |t: &str| t.lines().skip(1).collect::<Vec<_>>().join("\n");
    assert_eq!(body(&text), body(&rad));
}

#[test]
fn relative_to_is_the_inverse_composition() {
    let q = "0.9,-0.35";
    let world = json(&ok(fwdkin(&[
        "fk",
        "builtin:planar2r",
        "--q",
        q,
        "--frames",
        "all",
        "--format",
        "json",
    ])));
    let rel = json(&ok(fwdkin(&[
        "fk",
        "builtin:planar2r",
        "--q",
        q,
        "--frames",
        "all",
        "--relative-to",
        "link1",
        "--format",
        "json",
    ])));
    let o_m_1 = matrix(&world["frames"]["link1"]);
    for name in ["link0", "link1", "link2", "tool"] {
        let expected = mat_mul(&inverse(&o_m_1), &matrix(&world["frames"][name]));
        assert_close(&matrix(&rel["frames"][name]), &expected, 1e-15);
    }
    // Independently: link1_T_link2 of the 2R arm is Rz(q2) with p = (a2 c2, a2 s2, 0).
    let m = matrix(&rel["frames"]["link2"]);
    let (c, s) = ((-0.35f64).cos(), (-0.35f64).sin());
    assert_close(
        &m,
        &[
            [c, -s, 0.0, c],
            [s, c, 0.0, s],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ],
        1e-15,
    );
    let text = ok(fwdkin(&[
        "fk",
        "builtin:planar2r",
        "--q",
        q,
        "--relative-to",
        "link1",
    ]));
    assert!(text.contains("link1_T_tool =\n"), "{text}");
}

const Q_FILE: &str = "# q1, q2\n0.1,0.2\n\n  -0.5, 1.25   # trailing comment\n{\"q2\": 0.75}\n";
const Q_FILE_CONFIGS: [[f64; 2]; 3] = [[0.1, 0.2], [-0.5, 1.25], [0.0, 0.75]];

fn check_json_lines(out: &str) {
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), Q_FILE_CONFIGS.len(), "{out}");
    for (line, q) in lines.iter().zip(Q_FILE_CONFIGS) {
        let v = json(line);
        assert_eq!(v["q"]["q1"].as_f64(), Some(q[0]));
        assert_eq!(v["q"]["q2"].as_f64(), Some(q[1]));
        assert_position(
            &matrix(&v["frames"]["tool"]),
            planar2r_tool_position(q[0], q[1]),
        );
    }
}

#[test]
fn q_file_evaluates_one_configuration_per_line_as_json_lines() {
    let dir = std::env::temp_dir().join(format!("fwdkin-cli-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("q.csv");
    std::fs::write(&path, Q_FILE).unwrap();
    let path = path.to_str().unwrap();
    check_json_lines(&ok(fwdkin(&[
        "fk",
        "builtin:planar2r",
        "--q-file",
        path,
        "--format",
        "json",
    ])));

    let text = ok(fwdkin(&["fk", "builtin:planar2r", "--q-file", path]));
    assert_eq!(text.matches("world_T_tool =").count(), 3, "{text}");
    assert!(text.contains("planar2r: q1 = -0.5, q2 = 1.25\n"), "{text}");

    // An error names the file and line (after the lines before it were printed).
    let bad = dir.join("bad.csv");
    std::fs::write(&bad, "0,0\n# ok\n0.1,zz\n").unwrap();
    let out = fwdkin(&[
        "fk",
        "builtin:planar2r",
        "--q-file",
        bad.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(String::from_utf8_lossy(&out.stdout).lines().count(), 1);
    let e = err(out);
    assert!(
        e.starts_with(&format!("{}:3: ", bad.display())) && e.contains("'zz'"),
        "{e}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn q_file_dash_reads_stdin() {
    check_json_lines(&ok(fwdkin_with_stdin(
        &[
            "fk",
            "builtin:planar2r",
            "--q-file",
            "-",
            "--format",
            "json",
        ],
        Q_FILE,
    )));
    let e = err(fwdkin_with_stdin(
        &["fk", "builtin:planar2r", "--q-file", "-"],
        "0,0\n1,2,3\n",
    ));
    assert!(
        e.starts_with("<stdin>:2: expected 2 joint values (q1, q2), got 3"),
        "{e}"
    );
}

#[test]
fn closed_stdout_ends_quietly() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_fwdkin"))
        .args([
            "fk",
            "builtin:planar2r",
            "--q-file",
            "-",
            "--format",
            "json",
        ])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take()); // the reader goes away, as `| head` does
    let mut stdin = child.stdin.take().unwrap();
    let _ = stdin.write_all("0.1,0.2\n".repeat(20_000).as_bytes());
    drop(stdin);
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success() && stderr.is_empty(),
        "{:?} {stderr}",
        out.status
    );
}

#[test]
fn info_shows_joints_frames_mobility_and_tree() {
    let text = ok(fwdkin(&["info", "builtin:planar2r"]));
    assert!(
        text.starts_with("model: planar2r\ndegrees of mobility: 2 "),
        "{text}"
    );
    let row = |name: &str| {
        text.lines()
            .find(|l| l.split_whitespace().nth(1) == Some(name))
            .unwrap_or_else(|| panic!("no row for {name}: {text}"))
            .split_whitespace()
            .collect::<Vec<_>>()
    };
    assert_eq!(row("q1")[..4], ["1", "q1", "revolute", "z"]);
    assert_eq!(row("q2")[..4], ["2", "q2", "revolute", "z"]);
    assert!(text.contains("\ntree:\n  link0\n  └─ q1 (revolute z) → link1\n     └─ q2 (revolute z) → link2  [tool]\n"), "{text}");
    assert!(
        text.contains("end effector (fk --frames ee): tool\n"),
        "{text}"
    );

    let v = json(&ok(fwdkin(&[
        "info",
        "builtin:planar2r",
        "--format",
        "json",
    ])));
    assert_eq!(v["model"], "planar2r");
    assert_eq!(v["dof"], 2);
    let names: Vec<&str> = v["variables"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["q1", "q2"]);
    assert_eq!(v["joints"][1]["parent"], "link1");
    assert_eq!(v["joints"][1]["axis"], json("[0.0, 0.0, 1.0]"));
    let frames: Vec<&str> = v["frames"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x["name"].as_str().unwrap())
        .collect();
    assert_eq!(frames, ["link0", "link1", "link2", "tool"]);
    assert_eq!(v["end_effector_frames"], json(r#"["tool"]"#));
}

#[test]
fn list_shows_every_builtin() {
    let text = ok(fwdkin(&["list"]));
    let v = json(&ok(fwdkin(&["list", "--format", "json"])));
    let list = v["builtins"].as_array().unwrap();
    assert_eq!(list.len(), fwdkin::builtin::BUILTINS.len());
    for ((name, description), entry) in fwdkin::builtin::BUILTINS.iter().zip(list) {
        assert_eq!(entry["name"], *name);
        assert_eq!(entry["model"], format!("builtin:{name}"));
        assert_eq!(entry["description"], *description);
        let dof = fwdkin::builtin::load(name).unwrap().dof();
        assert_eq!(entry["dof"], dof);
        assert!(
            text.lines()
                .any(|l| l.starts_with(&format!("builtin:{name} ")) && l.ends_with(description)),
            "{text}"
        );
    }
}

// ---------------------------------------------------------------------------
// Bad input: one line on stderr, non-zero status, never a panic.

#[test]
fn wrong_joint_count_says_how_many_and_lists_the_joints() {
    let e = err(fwdkin(&["fk", "builtin:planar2r", "--q", "1,2,3"]));
    assert_eq!(e, "expected 2 joint values (q1, q2), got 3");
    let e = err(fwdkin(&["fk", "builtin:planar2r", "--q", "1"]));
    assert_eq!(e, "expected 2 joint values (q1, q2), got 1");
}

#[test]
fn non_finite_values_are_errors() {
    for bad in ["nan,0", "0,inf", "-inf,0", "1e999,0"] {
        let e = err(fwdkin(&["fk", "builtin:planar2r", "--q", bad]));
        assert!(e.contains("is not a finite number"), "{bad}: {e}");
    }
    let e = err(fwdkin(&[
        "fk",
        "builtin:planar2r",
        "--q",
        r#"{"q1": 1e999}"#,
    ]));
    assert!(e.contains("number out of range at line 1 column 12"), "{e}");
}

#[test]
fn malformed_values_name_the_token() {
    let e = err(fwdkin(&["fk", "builtin:planar2r", "--q", "1,,2"]));
    assert!(e.contains("value 2 (q2) is empty in '1,,2'"), "{e}");
    let e = err(fwdkin(&["fk", "builtin:planar2r", "--q", "1,abc"]));
    assert!(e.contains("'abc' is not a number"), "{e}");
    let e = err(fwdkin(&["fk", "builtin:planar2r", "--q", "0.1 0.2"]));
    assert!(e.contains("'0.1 0.2' is not a number"), "{e}");
    let e = err(fwdkin(&["fk", "builtin:planar2r", "--q", r#"{"q1": 1"#]));
    assert!(e.contains("joint values"), "{e}");
    let e = err(fwdkin(&[
        "fk",
        "builtin:planar2r",
        "--q",
        r#"{"q1": 1, "q1": 2}"#,
    ]));
    assert!(e.contains("'q1' is given twice"), "{e}");
}

#[test]
fn unknown_joint_name_lists_the_joints() {
    let e = err(fwdkin(&[
        "fk",
        "builtin:planar2r",
        "--q",
        r#"{"elbow": 1}"#,
    ]));
    assert!(e.contains("unknown joint 'elbow' (joints: q1, q2)"), "{e}");
}

#[test]
fn unknown_builtin_lists_the_available_ones() {
    for cmd in ["fk", "info"] {
        let e = err(fwdkin(&[cmd, "builtin:nope"]));
        assert!(
            e.starts_with("unknown built-in model 'nope' (available: "),
            "{e}"
        );
        for (name, _) in fwdkin::builtin::BUILTINS {
            assert!(e.contains(name), "{e}");
        }
    }
}

#[test]
fn unknown_frame_lists_the_frames() {
    let frames = "(frames: link0, link1, link2, tool)";
    let e = err(fwdkin(&["fk", "builtin:planar2r", "--frame", "flange"]));
    assert_eq!(e, format!("unknown frame 'flange' {frames}"));
    let e = err(fwdkin(&[
        "fk",
        "builtin:planar2r",
        "--relative-to",
        "camera",
    ]));
    assert_eq!(e, format!("unknown frame 'camera' {frames}"));
}

#[test]
fn unreadable_files_are_named() {
    let e = err(fwdkin(&["fk", "/nonexistent/robot.toml"]));
    assert!(
        e.starts_with("cannot read /nonexistent/robot.toml: "),
        "{e}"
    );
    let e = err(fwdkin(&["info", "/nonexistent/robot.urdf"]));
    assert!(e.contains("/nonexistent/robot.urdf"), "{e}");
    let e = err(fwdkin(&[
        "fk",
        "builtin:planar2r",
        "--q-file",
        "/nonexistent/q.csv",
    ]));
    assert!(e.starts_with("cannot read /nonexistent/q.csv: "), "{e}");
    let e = err(fwdkin(&["fk", "planar2r"]));
    assert!(e.contains("did you mean builtin:planar2r?"), "{e}");
}

#[test]
fn bad_options_get_one_line_errors_too() {
    let e = err(fwdkin(&["fk", "builtin:planar2r", "--format", "yaml"]));
    assert!(e.contains("'yaml'") && e.contains("text, json"), "{e}");
    let e = err(fwdkin(&["list", "--format", "xml"]));
    assert!(e.contains("'xml'"), "{e}");
    let e = err(fwdkin(&["fk", "builtin:planar2r", "--frames", "some"]));
    assert!(e.contains("'some'") && e.contains("ee, all"), "{e}");
    let e = err(fwdkin(&[
        "fk",
        "builtin:planar2r",
        "--q",
        "0,0",
        "--q-file",
        "-",
    ]));
    assert!(e.contains("cannot be used with"), "{e}");
    let e = err(fwdkin(&["fk"]));
    assert!(e.contains("<MODEL>"), "{e}");
}
