//! Names from a downloaded robot file reach generated code, model
//! files, SVG and the terminal only as data. Each way a name can escape
//! is a test named after it; the generated code is compiled or imported and
//! shown to compute the pose (against closed forms written out here) and
//! nothing else.

mod support;

use std::path::Path;
use std::process::Command;
use support::*;

fn hostile(name: &str) -> String {
    test_data(&format!("hostile/{name}"))
}

type M4 = [[f64; 4]; 4];

fn mul(a: &M4, b: &M4) -> M4 {
    let mut c = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            c[i][j] = (0..4).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

fn rz(t: f64) -> M4 {
    let (s, c) = t.sin_cos();
    [
        [c, -s, 0.0, 0.0],
        [s, c, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

fn ry(t: f64) -> M4 {
    let (s, c) = t.sin_cos();
    [
        [c, 0.0, s, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [-s, 0.0, c, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

fn rx(t: f64) -> M4 {
    let (s, c) = t.sin_cos();
    [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, c, -s, 0.0],
        [0.0, s, c, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

fn tr(x: f64, y: f64, z: f64) -> M4 {
    [
        [1.0, 0.0, 0.0, x],
        [0.0, 1.0, 0.0, y],
        [0.0, 0.0, 1.0, z],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

#[track_caller]
fn assert_close(got: &[f64], want: &M4) {
    assert_eq!(got.len(), 16, "{got:?}");
    for i in 0..16 {
        let d = (got[i] - want[i / 4][i % 4]).abs();
        assert!(d < 1e-12, "entry {i}: {} vs {}", got[i], want[i / 4][i % 4]);
    }
}

fn symbolic(model: &str, format: &str) -> String {
    ok(fwdkin(&["symbolic", model, "--format", format]))
}

/// Imports the generated module in a fresh Python, calls `fk(q)`, and
/// returns (everything it printed, the module's public names, the pose).
fn import_python(code: &str, dir: &Path, q: &[f64]) -> (String, Vec<String>, Vec<f64>) {
    std::fs::write(dir.join("generated.py"), code).unwrap();
    let q: Vec<String> = q.iter().map(|x| format!("{x:?}")).collect();
    let script = format!(
        "import sys, json\nsys.path.insert(0, {dir:?})\nimport generated\n\
         names = sorted(n for n in vars(generated) if not n.startswith('__'))\n\
         t = generated.fk([{}])\n\
         print(json.dumps({{'names': names, 't': [x for row in t for x in row]}}))\n",
        q.join(", "),
        dir = dir.to_str().unwrap()
    );
    let out = Command::new("python3")
        .args(["-c", &script])
        .output()
        .expect("python3 runs");
    assert!(
        out.status.success(),
        "import failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8(out.stdout).unwrap();
    let last = stdout.lines().last().unwrap_or("").to_string();
    let v = json(&last);
    let names = v["names"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_str().unwrap().to_string())
        .collect();
    let t = v["t"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    (stdout, names, t)
}

/// Compiles the generated C with a driver printing `fk(q)`; returns the
/// program's whole stdout.
fn run_c(code: &str, dir: &Path, q: &[f64]) -> String {
    let q: Vec<String> = q.iter().map(|x| format!("{x:?}")).collect();
    let src = format!(
        "#include <stdio.h>\n{code}\nint main(void)\n{{\n    const double q[] = {{{}}};\n    \
         double T[4][4];\n    fk(q, T);\n    for (int i = 0; i < 16; i++) printf(\"%.17g\\n\", T[i / 4][i % 4]);\n    \
         return 0;\n}}\n",
        q.join(", ")
    );
    std::fs::write(dir.join("main.c"), src).unwrap();
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let out = Command::new(cc)
        .args(["-std=c99", "-Wall", "-Werror", "-o"])
        .arg(dir.join("prog"))
        .arg(dir.join("main.c"))
        .arg("-lm")
        .output()
        .expect("cc runs");
    assert!(
        out.status.success(),
        "cc failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let run = Command::new(dir.join("prog")).output().unwrap();
    assert!(run.status.success());
    String::from_utf8(run.stdout).unwrap()
}

/// Compiles `src` with rustc; returns (success, stderr).
fn rustc(src: &str, dir: &Path, name: &str) -> (bool, String) {
    let file = dir.join(format!("{name}.rs"));
    std::fs::write(&file, src).unwrap();
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let out = Command::new(rustc)
        .args([
            "--edition",
            "2021",
            "-C",
            "opt-level=0",
            "-D",
            "warnings",
            "-o",
        ])
        .arg(dir.join(name))
        .arg(&file)
        .output()
        .expect("rustc runs");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn run_rust(code: &str, dir: &Path, q: &[f64]) -> String {
    let q: Vec<String> = q.iter().map(|x| format!("{x:?}")).collect();
    let src = format!(
        "mod generated {{\n{code}}}\nfn main() {{\n    let t = generated::fk(&[{}]);\n    \
         for x in t.iter().flatten() {{ println!(\"{{x:?}}\"); }}\n}}\n",
        q.join(", ")
    );
    let (ok, stderr) = rustc(&src, dir, "main");
    assert!(ok, "rustc failed:\n{stderr}");
    let run = Command::new(dir.join("main")).output().unwrap();
    assert!(run.status.success());
    String::from_utf8(run.stdout).unwrap()
}

fn numbers(stdout: &str) -> Vec<f64> {
    stdout
        .lines()
        .map(|l| {
            l.trim()
                .parse()
                .unwrap_or_else(|_| panic!("not a number: {l:?}"))
        })
        .collect()
}

#[test]
fn symbolic_python_model_name_closing_the_docstring_does_not_run_on_import() {
    let code = symbolic(&hostile("python_injection.urdf"), "python");
    let dir = tmp_dir("hostile-python");
    let (q1, q2) = (0.3, -0.7);
    let (stdout, names, t) = import_python(&code, &dir, &[q1, q2]);
    assert!(!stdout.contains("PWNED"), "{stdout}");
    assert_eq!(stdout.lines().count(), 1, "the import printed: {stdout}");
    assert_eq!(names, ["PARAMS", "fk", "math"], "the module defines more");
    // world_T_tool = Rz(q1) · Tx(1) · Ry(q2).
    let want = mul(&mul(&rz(q1), &tr(1.0, 0.0, 0.0)), &ry(q2));
    assert_close(&t, &want);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn symbolic_c_model_name_closing_the_comment_adds_no_constructor() {
    let code = symbolic(&hostile("c_injection.urdf"), "c");
    let dir = tmp_dir("hostile-c");
    let (q1, q2) = (1.1, 0.25);
    let stdout = run_c(&code, &dir, &[q1, q2]);
    assert!(!stdout.contains("PWNED"), "{stdout}");
    // world_T_tool = Rz(q1) · T(0.5, 0, 0.2) · Rx(0.1) · Tx(q2).
    let want = mul(
        &mul(&mul(&rz(q1), &tr(0.5, 0.0, 0.2)), &rx(0.1)),
        &tr(q2, 0.0, 0.0),
    );
    assert_close(&numbers(&stdout), &want);
    // And no `pwned` variable was declared.
    let probe = format!("{code}\nint main(void) {{ return pwned; }}\n");
    std::fs::write(dir.join("probe.c"), probe).unwrap();
    let out = Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()))
        .args(["-std=c99", "-c", "-o"])
        .arg(dir.join("probe.o"))
        .arg(dir.join("probe.c"))
        .output()
        .unwrap();
    assert!(!out.status.success(), "the joint name declared `pwned`");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn symbolic_rust_model_name_ending_the_doc_comment_adds_no_function() {
    let code = symbolic(&hostile("rust_injection.urdf"), "rust");
    let dir = tmp_dir("hostile-rust");
    let (q1, q2) = (-0.4, 2.0);
    let stdout = run_rust(&code, &dir, &[q1, q2]);
    // world_T_tool = Rz(q1) · Tx(0.3) · Rx(q2).
    let want = mul(&mul(&rz(q1), &tr(0.3, 0.0, 0.0)), &rx(q2));
    assert_close(&numbers(&stdout), &want);
    for f in ["injected", "injected2"] {
        let probe = format!("mod generated {{\n{code}}}\nfn main() {{ generated::{f}(); }}\n");
        let (ok, stderr) = rustc(&probe, &dir, "probe");
        assert!(!ok, "the model defined {f}()");
        assert!(stderr.contains("cannot find function"), "{stderr}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn symbolic_names_with_nul_line_separators_and_terminators_compile_in_every_language() {
    let model = hostile("nul_and_separators.toml");
    let q = [0.4, -1.2, 0.3];
    // Standard DH, A = Rz(θ) Tz(d) Tx(a) Rx(α): (q1, 0, 1, 0), (q2, 0, 0.5, 0.3),
    // then the prismatic joint's d = 0.2 + q3.
    let want = mul(
        &mul(
            &mul(&rz(q[0]), &tr(1.0, 0.0, 0.0)),
            &mul(&rz(q[1]), &mul(&tr(0.5, 0.0, 0.0), &rx(0.3))),
        ),
        &tr(0.0, 0.0, 0.2 + q[2]),
    );
    let fk = json_of(&["fk", &model, "--q", "0.4,-1.2,0.3", "--format", "json"]);
    let numeric = matrix(&fk["frames"]["tool"]);
    assert_close(&numeric.concat(), &want);
    let dir = tmp_dir("hostile-nul");
    let (stdout, names, t) = import_python(&symbolic(&model, "python"), &dir, &q);
    assert_eq!(names, ["PARAMS", "fk", "math"], "{stdout}");
    assert_close(&t, &want);
    assert_close(&numbers(&run_c(&symbolic(&model, "c"), &dir, &q)), &want);
    assert_close(
        &numbers(&run_rust(&symbolic(&model, "rust"), &dir, &q)),
        &want,
    );
    let latex = symbolic(&model, "latex");
    assert!(!latex.contains('\0') && !latex.contains('\u{2028}'));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn convert_joint_name_with_newlines_adds_no_limits_to_the_model_file() {
    let model = hostile("convert_limits_injection.urdf");
    let dir = tmp_dir("hostile-convert");
    let original = "j1\nlimits = [[-0.01, 0.01]]\n#";
    for to in ["dh", "mdh", "poe", "ets"] {
        let out = fwdkin(&["convert", &model, "--to", to]);
        assert!(out.status.success(), "{to}");
        let text = String::from_utf8(out.stdout).unwrap();
        assert!(
            !text.lines().any(|l| l.trim_start().starts_with("limits")),
            "{to}: a limits line appeared:\n{text}"
        );
        let file = dir.join(format!("m-{to}.toml"));
        std::fs::write(&file, &text).unwrap();
        let info = json_of(&["info", file.to_str().unwrap(), "--format", "json"]);
        let vars = info["variables"].as_array().unwrap();
        assert_eq!(vars.len(), 2, "{to}");
        assert!(vars.iter().all(|v| v["limits"].is_null()), "{to}: {info}");
        if to != "ets" {
            // The name parses back to the same name (ETS strings carry none).
            assert_eq!(names(&info["variables"])[0], original, "{to}");
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn plot_svg_with_control_characters_in_names_is_valid_xml() {
    let dir = tmp_dir("hostile-svg");
    let svg = dir.join("robot.svg");
    ok(fwdkin(&[
        "plot",
        &hostile("nul_and_separators.toml"),
        "--out",
        svg.to_str().unwrap(),
    ]));
    let text = std::fs::read_to_string(&svg).unwrap();
    let bad: Vec<char> = text
        .chars()
        .filter(|&c| c.is_control() && !matches!(c, '\n' | '\r' | '\t'))
        .collect();
    assert!(bad.is_empty(), "control characters in the SVG: {bad:?}");
    let check = format!(
        "import xml.dom.minidom as m\nd = m.parse({:?})\nprint(len(d.getElementsByTagName('text')))",
        svg.to_str().unwrap()
    );
    let out = Command::new("python3")
        .args(["-c", &check])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "not XML: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    // The title shows the name, escaped, not raw.
    assert!(text.contains("nul\\u{0}"), "the model name is missing");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn terminal_output_and_errors_carry_no_control_characters() {
    let model = hostile("nul_and_separators.toml");
    for args in [
        vec!["fk", model.as_str()],
        vec!["info", model.as_str()],
        vec!["fk", model.as_str(), "--format", "json"],
        vec!["symbolic", model.as_str()],
        vec!["jacobian", model.as_str()],
    ] {
        let out = ok(fwdkin(&args));
        let bad: Vec<char> = out
            .chars()
            .filter(|&c| {
                (c.is_control() && c != '\n' && c != '\t') || ('\u{2028}'..='\u{202e}').contains(&c)
            })
            .collect();
        assert!(bad.is_empty(), "{args:?}: {bad:?}");
    }
    // JSON stays JSON with the same names.
    let v = json_of(&["info", &model, "--format", "json"]);
    assert_eq!(names(&v["variables"])[0], "a\u{0}b\u{1}");
    assert_eq!(
        v["model"],
        "nul\u{0} \u{2028}\u{2029} \\ */ \"\"\" ''' \u{1b}[31m"
    );
    // An error quoting a hostile name: one line, escaped.
    let e = err(fwdkin(&["fk", &model, "--frame", "x\u{1b}[2J\u{202e}"]));
    assert!(e.contains("x\\u{1b}[2J\\u{202e}"), "{e}");
}

#[test]
fn plot_title_is_the_model_name_and_a_32_joint_humanoid_keeps_few_labels() {
    let dir = tmp_dir("plot-humanoid");
    let svg = dir.join("h.svg");
    let model = test_data("urdf/humanoid32.urdf");
    ok(fwdkin(&["plot", &model, "--out", svg.to_str().unwrap()]));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("humanoid32 — 3D view"), "title");
    assert!(
        !text.contains("urdf/humanoid32.urdf"),
        "the path is in the picture"
    );
    let frames = json_of(&["info", &model, "--format", "json"])["frames"]
        .as_array()
        .unwrap()
        .len();
    let texts = text.matches("<text").count();
    assert!(frames > 60, "{frames}");
    assert!(texts < 40, "{texts} texts for {frames} frames");
    let _ = std::fs::remove_dir_all(&dir);
}
