//! `fwdkin check`: every problem in one run, errors and warnings apart,
//! did-you-mean names, exit status 1 on any error, `--format json`; and
//! `fwdkin xacro`.

use std::process::Command;

fn fwdkin(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_fwdkin"))
        .args(args)
        .output()
        .unwrap()
}

fn data(p: &str) -> String {
    format!("{}/../fwdkin/tests/data/{p}", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn check_lists_every_problem_of_a_file_in_one_run() {
    let file = data("check/many_problems.urdf");
    let out = fwdkin(&["check", &file]);
    assert_eq!(out.status.code(), Some(1));
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let expect = [
        ":4:3: error: duplicate link name 'upper'",
        ":7:19: error: joint 'shoulder': parent link 'bse' does not exist (did you mean 'base'?)",
        ":12:5: error: joint 'elbow': zero axis on a moving joint (<axis xyz=\"0 0 0\"/>)",
        ":14:29: error: joint 'wrist': unknown joint type 'revolutee'",
        ":15:40: error: joint 'wrist': child link 'hand' does not exist",
        ":18:40: error: link 'fore' is the child of two joints, 'elbow' and 'slide' (the first on line 10)",
        ":19:25: error: joint 'slide': limits [0.5, -0.5] are not an interval (lower is above upper)",
        ":22:23: warning: mesh file 'package://no_such_package/meshes/tool.stl': package 'no_such_package' not found",
    ];
    assert_eq!(lines.len(), expect.len() + 1, "{text}");
    for (line, want) in lines.iter().zip(expect) {
        assert!(
            line.starts_with(&format!("{file}{want}")),
            "{line}\nwanted {want}"
        );
    }
    assert!(text.contains("did you mean 'revolute'?"), "{text}");
    assert!(lines.last().unwrap().ends_with("7 errors, 1 warning"));
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.trim(), "fwdkin: error: 7 errors in 1 file");
}

#[test]
fn check_lists_every_problem_of_one_element_and_across_elements() {
    // One joint with a misspelt parent, two bad origin numbers, a zero axis
    // and limits in the wrong order; one with an unknown type, a misspelt
    // child and a bad limit; a link with a bad mass and a bad radius.
    let file = data("check/one_joint_many_problems.urdf");
    let out = fwdkin(&["check", &file]);
    assert_eq!(out.status.code(), Some(1));
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let expect = [
        ":6:28: error: link 'lower' <mass>: value: 'heavy' is not a number",
        ":7:41: error: link 'lower' <visual> <cylinder>: radius: '-' is not a number",
        ":10:19: error: joint 'shoulder': parent link 'bse' does not exist (did you mean 'base'?)",
        ":12:22: error: joint 'shoulder' <origin>: xyz: 'abc' is not a number",
        ":12:36: error: joint 'shoulder' <origin>: rpy: 'nan' is not a finite number",
        ":13:5: error: joint 'shoulder': zero axis on a moving joint (<axis xyz=\"0 0 0\"/>)",
        ":14:5: error: joint 'shoulder': limits [1, -1] are not an interval (lower is above upper)",
        ":16:29: error: joint 'elbow': unknown joint type 'revolutee' (expected revolute, continuous, \
         prismatic, fixed, floating or planar); did you mean 'revolute'?",
        ":18:18: error: joint 'elbow': child link 'lowr' does not exist (did you mean 'lower'?)",
        ":19:19: error: joint 'elbow' <limit>: lower: 'x' is not a number",
    ];
    assert_eq!(lines.len(), expect.len() + 1, "{text}");
    for (line, want) in lines.iter().zip(expect) {
        assert_eq!(*line, format!("{file}{want}"));
    }
    assert!(lines.last().unwrap().ends_with(": 10 errors, 0 warnings"));
    // Loading stops at the first and counts the rest.
    let out = fwdkin(&["info", &file]);
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(
        err.trim(),
        format!(
            "fwdkin: error: {file}:6:28: link 'lower' <mass>: value: 'heavy' is not a number \
             (and 9 more errors: `fwdkin check` lists them all)"
        )
    );
}

#[test]
fn check_suggests_the_intended_mimic_names_and_writes_json() {
    let file = data("check/hand_bad_mimics.urdf");
    let out = fwdkin(&["check", &file, "--format", "json"]);
    assert_eq!(out.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["ok"], false);
    let errors = v["files"][0]["errors"].as_array().unwrap();
    assert_eq!(errors.len(), 4);
    for (e, finger) in errors.iter().zip(["index", "middle", "ring", "pinky"]) {
        let msg = e["message"].as_str().unwrap();
        assert!(
            msg.ends_with(&format!("(did you mean 'Left_{finger}_q1'?)")),
            "{msg}"
        );
        assert!(e["line"].as_u64().unwrap() > 1);
    }
    // Loading stops at the first and says how many more `check` shows.
    let out = fwdkin(&["info", &file]);
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.contains("(and 3 more errors: `fwdkin check` lists them all)"),
        "{err}"
    );
}

#[test]
fn check_passes_good_files_and_builtins_with_status_0() {
    let out = fwdkin(&["check", &data("robots/ur5.urdf"), "builtin:puma560"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("ur5.urdf: 0 errors"), "{text}");
}

#[test]
fn xacro_command_prints_the_expansion_with_args() {
    let file = data("xacro/demo_description/urdf/demo.urdf.xacro");
    let out = fwdkin(&[
        "--package-path",
        &data("xacro"),
        "xacro",
        &file,
        "prefix:=r_",
        "with_gripper:=false",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("<link name=\"r_tool0\"/>"), "{text}");
    assert!(!text.contains("r_finger"), "{text}");
    // fk of the xacro file itself, no ROS or Python installed.
    let out = fwdkin(&["--package-path", &data("xacro"), "check", &file]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
}

#[test]
fn fk_reads_a_xacro_file_with_global_xacro_args() {
    let file = data("xacro/demo_description/urdf/demo.urdf.xacro");
    let pkgs = data("xacro");
    let out = fwdkin(&[
        "--package-path",
        &pkgs,
        "--xacro-arg",
        "prefix:=right_",
        "fk",
        &file,
        "--frames",
        "all",
        "--format",
        "json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    // The right arm stands at y = +0.25 (the xacro's `if prefix == 'left_'`).
    assert!(text.contains("right_base_link"), "{text}");
    let v: serde_json::Value = serde_json::from_str(text.lines().next().unwrap()).unwrap();
    let base = &v["frames"]["right_base_link"];
    let y = base[1][3].as_f64().unwrap();
    let z = base[2][3].as_f64().unwrap();
    assert!(
        (y - 0.25).abs() < 1e-12 && (z - 0.75).abs() < 1e-12,
        "{base}"
    );
}

/// `FILE:LINE:COL` of the first `needle` in the file `path` (counted here).
fn at(path: &str, needle: &str) -> String {
    let text = std::fs::read_to_string(path).unwrap();
    let i = text.find(needle).unwrap_or_else(|| panic!("{needle}"));
    let before = &text[..i];
    let line = before.matches('\n').count() + 1;
    let column = before.len() - before.rfind('\n').map_or(0, |n| n + 1) + 1;
    format!("{path}:{line}:{column}")
}

#[test]
fn check_lists_every_problem_of_an_mjcf_file_each_located() {
    let file = data("check/many_problems.xml");
    let out = fwdkin(&["check", &file]);
    assert_eq!(out.status.code(), Some(1));
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let expect = [
        format!(
            "{}: error: <joint 'shoulder'>: zero axis",
            at(&file, "0 0 0\"/>")
        ),
        format!(
            "{}: error: <joint 'elbow'>: unknown joint type 'twist' (hinge, slide, ball or free)",
            at(&file, "twist")
        ),
        format!(
            "{}: error: <site 'tip'>: pos: 'nan' is not a finite number",
            at(&file, "nan")
        ),
        format!(
            "{}: error: duplicate body name 'upper' (first at {})",
            at(&file, "<body name=\"upper\" pos=\"0 1 0\""),
            at(&file, "<body name=\"upper\"")
        ),
        format!(
            "{}: error: <joint 'shoulder'>: range: lower 1 must not exceed upper -1",
            at(&file, "1 -1")
        ),
        format!(
            "{}: error: <geom>: no <mesh> asset called 'missing'",
            at(&file, "missing")
        ),
        format!("{file}: 6 errors, 0 warnings"),
    ];
    assert_eq!(lines, expect);
    // Loading stops at the first, and says how many more `check` lists.
    let out = fwdkin(&["fk", &file]);
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(
        err.trim(),
        format!(
            "fwdkin: error: {}: <joint 'shoulder'>: zero axis (and 5 more errors: `fwdkin check` lists them all)",
            at(&file, "0 0 0\"/>")
        )
    );
}

#[test]
fn check_lists_every_problem_of_a_model_file_as_json() {
    let file = format!(
        "{}/../../examples/models/dh-arm-with-six-mistakes.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let out = fwdkin(&["check", "--format", "json", &file]);
    assert_eq!(out.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["ok"], false);
    let errors = v["files"][0]["errors"].as_array().unwrap();
    let lines: Vec<(u64, u64)> = errors
        .iter()
        .map(|e| (e["line"].as_u64().unwrap(), e["column"].as_u64().unwrap()))
        .collect();
    let want: Vec<(u64, u64)> = [
        "/0\"",
        "\"l3",
        "[1, -1]",
        "\"screw\"",
        "\"elbow\", limits",
        "[-1e308",
    ]
    .iter()
    .map(|n| {
        let a = at(&file, n);
        let mut parts = a.rsplitn(3, ':');
        let col = parts.next().unwrap().parse().unwrap();
        let line = parts.next().unwrap().parse().unwrap();
        (line, col)
    })
    .collect();
    assert_eq!(lines, want);
    assert_eq!(
        errors[4]["message"].as_str().unwrap(),
        "duplicate joint name 'elbow'"
    );
    assert!(v["files"][0]["warnings"].as_array().unwrap().is_empty());
    // A good model file: no problems, status 0.
    let good = format!(
        "{}/../../examples/models/scara.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let out = fwdkin(&["check", &good]);
    assert!(out.status.success());
    assert!(String::from_utf8(out.stdout)
        .unwrap()
        .ends_with("scara.toml: 0 errors, 0 warnings\n"));
}
