//! The `fwdkin` command's contract, tested on the built binary: the JSON
//! output against closed forms, the text layout, `--deg`, `--relative-to`,
//! `--q-file`, and a one-line error for every bad input.

mod support;

use std::io::Write;
use std::process::{Command, Stdio};
use support::{
    err, example, fwdkin, fwdkin_with_stdin, json, json_of, matrix, names, ok, test_data,
};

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
    // The textbook's T_be = [[0, s12, c12, a1c1 + a2c12], [0, -c12, s12, a1s1 + a2s12], [1, 0, 0, 0]].
    let (c1, s1, c12, s12) = (0.3f64.cos(), 0.3f64.sin(), (-0.2f64).cos(), (-0.2f64).sin());
    let expected = [
        [0.0, s12, c12, c1 + c12],
        [0.0, -c12, s12, s1 + s12],
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    assert_close(&matrix(&frames["tool"]), &expected, 1e-15);
}

/// The SCARA's T04 (d0 = l1 = l2 = 1, d30 = 0): [[c124, -s124, 0, -l1s1 - l2s12],
/// [s124, c124, 0, l1c1 + l2c12], [0, 0, 1, d0 - θ3 - d30]].
fn scara_t04(q: [f64; 4]) -> [[f64; 4]; 4] {
    let (s1, c1) = q[0].sin_cos();
    let (s12, c12) = (q[0] + q[1]).sin_cos();
    let (s124, c124) = (q[0] + q[1] + q[3]).sin_cos();
    [
        [c124, -s124, 0.0, -s1 - s12],
        [s124, c124, 0.0, c1 + c12],
        [0.0, 0.0, 1.0, 1.0 - q[2]],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

#[test]
fn scara_matches_the_textbook_t04() {
    for q in [
        [0.3, -0.5, 0.1, 0.2],
        [0.0; 4],
        [-2.5, 1.9, 0.3, 3.0],
        [1.1, 2.2, 0.05, -1.7],
    ] {
        let arg = q.map(|x| x.to_string()).join(",");
        let v = json_of(&["fk", "builtin:scara", "--q", &arg, "--format", "json"]);
        assert_eq!(v["model"], "scara");
        assert_close(&matrix(&v["frames"]["tool"]), &scara_t04(q), 1e-14);
    }
}

#[test]
fn readme_setup_command_prints_the_scara_pose() {
    let out = ok(fwdkin(&["fk", "builtin:scara", "--q", "0.3,-0.5,0.1,0.2"]));
    let t = scara_t04([0.3, -0.5, 0.1, 0.2]);
    let expected = format!(
        "scara: q1 = 0.3, q2 = -0.5, q3 = 0.1, q4 = 0.2\n\n\
         world_T_tool =\n\
         \x20          n          s          a           p\n\
         \x20 [ 1.000000   0.000000   0.000000 | {:>9.6} ]\n\
         \x20 [ 0.000000   1.000000   0.000000 | {:>9.6} ]\n\
         \x20 [ 0.000000   0.000000   1.000000 | {:>9.6} ]\n\
         \x20 [ 0.000000   0.000000   0.000000 |  1.000000 ]\n\n",
        t[0][3], t[1][3], t[2][3]
    );
    assert_eq!(out, expected);
}

#[test]
fn out_of_limit_values_warn_and_strict_makes_them_errors() {
    let out = fwdkin(&[
        "fk",
        "builtin:scara",
        "--q",
        "3,0,0.5,0",
        "--format",
        "json",
    ]);
    assert!(out.status.success());
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(
        stderr,
        "fwdkin: warning: joint q1: value 3 is outside its limits [-2.6, 2.6]\n\
         fwdkin: warning: joint q3: value 0.5 is outside its limits [0, 0.3]\n"
    );
    let v = json(&String::from_utf8(out.stdout).unwrap());
    assert_close(
        &matrix(&v["frames"]["tool"]),
        &scara_t04([3.0, 0.0, 0.5, 0.0]),
        1e-14,
    );

    let e = err(fwdkin(&[
        "fk",
        "builtin:scara",
        "--q",
        "3,0,0.5,0",
        "--strict",
    ]));
    assert_eq!(
        e,
        "joint q1: value 3 is outside its limits [-2.6, 2.6] (--strict)"
    );
    // In degrees, and naming the line of a --q-file.
    let e = err(fwdkin_with_stdin(
        &["fk", "builtin:scara", "--q-file", "-", "--deg", "--strict"],
        "0,0,0,0\n150,0,0,0\n",
    ));
    assert_eq!(
        e,
        "<stdin>:2: joint q1: value 150° is outside its limits [-148.969027°, 148.969027°] (--strict)"
    );
    // The limits are inclusive.
    ok(fwdkin(&[
        "fk",
        "builtin:scara",
        "--q",
        "-2.6,2.6,0.3,3.1",
        "--strict",
    ]));
}

#[test]
fn deg_converts_angles_only_not_lengths() {
    let v = json_of(&[
        "fk",
        "builtin:scara",
        "--q",
        "90,-30,0.1,15",
        "--deg",
        "--format",
        "json",
    ]);
    assert_eq!(
        v["q"],
        json(r#"{"q1": 90.0, "q2": -30.0, "q3": 0.1, "q4": 15.0}"#)
    );
    let q = [
        90f64.to_radians(),
        (-30f64).to_radians(),
        0.1,
        15f64.to_radians(),
    ];
    assert_close(&matrix(&v["frames"]["tool"]), &scara_t04(q), 1e-14);
}

#[test]
fn every_builtin_runs_through_fk_info_and_all_frames() {
    for (name, _) in fwdkin::builtin::BUILTINS {
        let spec = format!("builtin:{name}");
        let info = json_of(&["info", &spec, "--format", "json"]);
        let dof = info["dof"].as_u64().unwrap() as usize;
        let frames = names(&info["frames"]);
        // A configuration inside the limits: each variable's midpoint.
        let q: Vec<String> = info["variables"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| match v["limits"].as_array() {
                Some(l) => ((l[0].as_f64().unwrap() + l[1].as_f64().unwrap()) / 2.0).to_string(),
                None => "0.25".into(),
            })
            .collect();
        assert_eq!(q.len(), dof, "{name}");
        let v = json_of(&[
            "fk",
            &spec,
            "--q",
            &q.join(","),
            "--frames",
            "all",
            "--strict",
            "--format",
            "json",
        ]);
        let got = v["frames"].as_object().unwrap();
        assert_eq!(
            got.keys().map(String::as_str).collect::<Vec<_>>(),
            frames,
            "{name}"
        );
        for m in got.values() {
            assert_homogeneous(&matrix(m));
        }
        let text = ok(fwdkin(&["info", &spec]));
        assert!(
            text.contains(&format!("degrees of mobility: {dof} ")),
            "{text}"
        );
    }
}

#[test]
fn json_numbers_parse_back_to_the_same_f64() {
    let q = [0.123456789012345, -2.2];
    let arg = format!("{},{}", q[0], q[1]);
    let v = json_of(&["fk", "builtin:planar2r", "--q", &arg, "--format", "json"]);
    let model = fwdkin::load("builtin:planar2r").unwrap();
    let expected = model.frame_pose(&q, "tool").unwrap().to_matrix();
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
    let v = json_of(&[
        "fk",
        "builtin:planar2r",
        "--q",
        "0.7,0.4",
        "--frames",
        "all",
        "--format",
        "json",
    ]);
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
    let v = json_of(&[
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
    ]);
    let frames = v["frames"].as_object().unwrap();
    assert_eq!(frames.keys().collect::<Vec<_>>(), ["link1", "link0"]);
    assert_position(&matrix(&frames["link1"]), [1.0, 0.0, 0.0]);
}

#[test]
fn omitted_q_is_all_zeros() {
    let v = json_of(&["fk", "builtin:planar2r", "--format", "json"]);
    assert_eq!(v["q"], json(r#"{"q1": 0.0, "q2": 0.0}"#));
    assert_position(&matrix(&v["frames"]["tool"]), [2.0, 0.0, 0.0]);
}

#[test]
fn leading_minus_in_q_is_a_value_not_an_option() {
    for q in [["--q", "-0.5,1.2"], ["--q=-0.5,1.2", "--frames=ee"]] {
        let args = [&["fk", "builtin:planar2r"], &q[..], &["--format", "json"]].concat();
        let v = json_of(&args);
        assert_position(
            &matrix(&v["frames"]["tool"]),
            planar2r_tool_position(-0.5, 1.2),
        );
    }
}

#[test]
fn q_as_json_object_by_joint_name_missing_joints_zero() {
    let v = json_of(&[
        "fk",
        "builtin:planar2r",
        "--q",
        r#"{"q2": 0.5}"#,
        "--format",
        "json",
    ]);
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
    let deg = json_of(&[
        "fk",
        "builtin:planar2r",
        "--q",
        "30,-45",
        "--deg",
        "--format",
        "json",
    ]);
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
    let world = json_of(&[
        "fk",
        "builtin:planar2r",
        "--q",
        q,
        "--frames",
        "all",
        "--format",
        "json",
    ]);
    let rel = json_of(&[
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
    ]);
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
    let dir = support::tmp_dir("cli-test");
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

    let v = json_of(&["info", "builtin:planar2r", "--format", "json"]);
    assert_eq!(v["model"], "planar2r");
    assert_eq!(v["dof"], 2);
    assert_eq!(names(&v["variables"]), ["q1", "q2"]);
    assert_eq!(v["joints"][1]["parent"], "link1");
    assert_eq!(v["joints"][1]["axis"], json("[0.0, 0.0, 1.0]"));
    let frames = names(&v["frames"]);
    assert_eq!(frames, ["link0", "link1", "link2", "tool"]);
    assert_eq!(v["end_effector_frames"], json(r#"["tool"]"#));
}

#[test]
fn list_shows_every_builtin() {
    let text = ok(fwdkin(&["list"]));
    let v = json_of(&["list", "--format", "json"]);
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

/// The one-line error of `fwdkin fk builtin:planar2r --q Q`.
fn planar2r_q_error(q: &str) -> String {
    err(fwdkin(&["fk", "builtin:planar2r", "--q", q]))
}

#[test]
fn wrong_joint_count_says_how_many_and_lists_the_joints() {
    let e = planar2r_q_error("1,2,3");
    assert_eq!(e, "expected 2 joint values (q1, q2), got 3");
    let e = planar2r_q_error("1");
    assert_eq!(e, "expected 2 joint values (q1, q2), got 1");
}

#[test]
fn non_finite_values_are_errors() {
    for bad in ["nan,0", "0,inf", "-inf,0", "1e999,0"] {
        let e = planar2r_q_error(bad);
        assert!(e.contains("is not a finite number"), "{bad}: {e}");
    }
    let e = planar2r_q_error(r#"{"q1": 1e999}"#);
    assert!(e.contains("number out of range at line 1 column 12"), "{e}");
}

#[test]
fn malformed_values_name_the_token() {
    let e = planar2r_q_error("1,,2");
    assert!(e.contains("value 2 (q2) is empty in '1,,2'"), "{e}");
    let e = planar2r_q_error("1,abc");
    assert!(e.contains("'abc' is not a number"), "{e}");
    let e = planar2r_q_error("0.1 0.2");
    assert!(e.contains("'0.1 0.2' is not a number"), "{e}");
    let e = planar2r_q_error(r#"{"q1": 1"#);
    assert!(e.contains("joint values"), "{e}");
    let e = planar2r_q_error(r#"{"q1": 1, "q1": 2}"#);
    assert!(e.contains("'q1' is given twice"), "{e}");
}

#[test]
fn unknown_joint_name_lists_the_joints() {
    let e = planar2r_q_error(r#"{"elbow": 1}"#);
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

// ---------------------------------------------------------------------------
// URDF models: trees, file-order joints, mimics, leaf links as end effector.

#[test]
fn urdf_fk_matches_the_reference_link_poses() {
    for robot in ["ur5", "panda", "iiwa14", "kinova_j2s6s200", "solo12"] {
        let reference =
            json(&std::fs::read_to_string(test_data(&format!("reference/{robot}.json"))).unwrap());
        let urdf = test_data(&format!("robots/{robot}.urdf"));
        let joints = names(&reference["joints"]);
        for case in reference["cases"].as_array().unwrap().iter().take(3) {
            // Both forms of --q: by name, and in the model's (file) order.
            let by_name = case["q"].to_string();
            let in_order: Vec<String> = joints.iter().map(|j| case["q"][j].to_string()).collect();
            for q in [by_name, in_order.join(",")] {
                let out = fwdkin(&[
                    "fk", &urdf, "--q", &q, "--frames", "all", "--format", "json",
                ]);
                assert!(
                    out.status.success(),
                    "{robot}: {}",
                    String::from_utf8_lossy(&out.stderr)
                );
                let v = json(&String::from_utf8(out.stdout).unwrap());
                let q_keys: Vec<&String> = v["q"].as_object().unwrap().keys().collect();
                assert_eq!(q_keys, joints, "{robot}: q in file order");
                for (link, pose) in case["poses"].as_object().unwrap() {
                    let got = v["frames"]
                        .get(link)
                        .unwrap_or_else(|| panic!("{robot}: no frame {link}"));
                    assert_close(&matrix(got), &matrix(pose), 1e-9);
                }
            }
        }
    }
}

#[test]
fn urdf_end_effector_is_the_leaf_links() {
    let v = json_of(&["fk", &test_data("robots/solo12.urdf"), "--format", "json"]);
    let feet: Vec<&String> = v["frames"].as_object().unwrap().keys().collect();
    assert_eq!(feet, ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"]);
}

#[test]
fn urdf_mimic_joint_cannot_be_set() {
    let e = err(fwdkin(&[
        "fk",
        &test_data("robots/panda.urdf"),
        "--q",
        r#"{"panda_finger_joint2": 0.01}"#,
    ]));
    assert!(
        e.contains("'panda_finger_joint2' mimics 'panda_finger_joint1'"),
        "{e}"
    );
}

#[test]
fn urdf_info_shows_the_tree_and_the_file_order() {
    let text = ok(fwdkin(&["info", &test_data("robots/solo12.urdf")]));
    assert!(
        text.contains("degrees of mobility: 12 (16 joints, 17 links)"),
        "{text}"
    );
    let tree = &text[text.find("\ntree:\n").unwrap()..];
    assert!(tree.contains(
        "\n  base_link\n  ├─ FL_HAA (revolute x) → FL_SHOULDER\n  │  └─ FL_HFE (revolute y) → FL_UPPER_LEG\n"
    ), "{tree}");
    assert!(
        tree.contains("\n  └─ HR_HAA (revolute x) → HR_SHOULDER\n"),
        "{tree}"
    );
    assert!(
        tree.contains("\n           └─ HR_ANKLE (fixed) → HR_FOOT\n"),
        "{tree}"
    );
    let reference = json(&std::fs::read_to_string(test_data("reference/panda.json")).unwrap());
    let v = json_of(&["info", &test_data("robots/panda.urdf"), "--format", "json"]);
    assert_eq!(names(&v["variables"]), names(&reference["joints"]));
    let text = ok(fwdkin(&["info", &test_data("robots/panda.urdf")]));
    assert!(text.contains("mimic joints (no variable of their own):\n  panda_finger_joint2  = 1 · panda_finger_joint1 + 0"), "{text}");
}

// ---------------------------------------------------------------------------
// TOML model files.

#[test]
fn toml_model_file_gives_the_scara_t04() {
    let q = [0.4, -1.1, 0.25, 0.7];
    let arg = q.map(|x| x.to_string()).join(",");
    let v = json_of(&[
        "fk",
        &example("scara.toml"),
        "--q",
        &arg,
        "--format",
        "json",
    ]);
    assert_eq!(v["model"], "scara");
    assert_close(&matrix(&v["frames"]["tool"]), &scara_t04(q), 1e-14);
}

#[test]
fn toml_errors_name_file_line_and_column() {
    let dir = support::tmp_dir("cli-toml");
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "name = \"x\"\nets = \"Rz(q1) Tx(1) Rq(q2)\"\n").unwrap();
    let bad = bad.to_str().unwrap();
    for cmd in ["fk", "info"] {
        let e = err(fwdkin(&[cmd, bad]));
        assert!(e.starts_with(&format!("{bad}:2:")), "{e}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn symbolic_model_has_info_but_no_numeric_fk() {
    let model = example("planar2r-symbolic.toml");
    let text = ok(fwdkin(&["info", &model]));
    assert!(
        text.contains("symbolic parameters without a value: a1, a2\n"),
        "{text}"
    );
    let v = json_of(&["info", &model, "--format", "json"]);
    assert_eq!(v["unbound_params"], json(r#"["a1", "a2"]"#));
    let e = err(fwdkin(&["fk", &model, "--q", "0,0"]));
    assert!(e.starts_with("parameters without a value: a1, a2"), "{e}");
}

#[test]
fn version_names_the_instruction_set_path_of_the_batch_loops() {
    let version = |isa: Option<&str>| {
        let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_fwdkin"));
        c.arg("--version");
        match isa {
            Some(v) => c.env("FWDKIN_ISA", v),
            None => c.env_remove("FWDKIN_ISA"),
        };
        String::from_utf8(c.output().unwrap().stdout).unwrap()
    };
    let v = env!("CARGO_PKG_VERSION");
    // The portable path is on every CPU, so forcing it is always honoured.
    assert_eq!(
        version(Some("baseline")),
        format!("fwdkin {v} (baseline)\n")
    );
    let best = version(None);
    assert!(
        ["baseline", "x86-64-v3", "avx512"]
            .iter()
            .any(|isa| best == format!("fwdkin {v} ({isa})\n")),
        "{best}"
    );
}
