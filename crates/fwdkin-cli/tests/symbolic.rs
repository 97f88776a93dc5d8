//! `fwdkin symbolic`: formats, options and errors.

mod support;

use support::{err, example, fwdkin, json_of, ok};

#[test]
fn symbolic_text_shows_entries_planar_form_and_legend() {
    let text = ok(fwdkin(&["symbolic", "builtin:planar2r"]));
    assert!(text.contains("  px  = c1 + c12\n"), "{text}");
    assert!(text.contains("  py  = s1 + s12\n"), "{text}");
    assert!(text.contains("φ  = θ1 + θ2"), "{text}");
    assert!(
        text.contains("c12 = cos(θ1 + θ2), s12 = sin(θ1 + θ2)"),
        "{text}"
    );
    assert!(text.contains("last row = [0, 0, 0, 1]"), "{text}");
}

#[test]
fn symbolic_formats_and_function_name() {
    let tex = ok(fwdkin(&[
        "symbolic",
        "builtin:planar2r",
        "--format",
        "latex",
    ]));
    assert!(tex.starts_with("\\documentclass{article}") && tex.contains("\\begin{bmatrix}"));
    let rust = ok(fwdkin(&[
        "symbolic",
        "builtin:planar2r",
        "--format",
        "rust",
        "--name",
        "fk_2r",
    ]));
    assert!(
        rust.contains("pub fn fk_2r(q: &[f64; 2]) -> [[f64; 4]; 4] {"),
        "{rust}"
    );
    let c = ok(fwdkin(&["symbolic", "builtin:planar2r", "--format", "c"]));
    assert!(
        c.contains("void fk(const double *q, double T[4][4])"),
        "{c}"
    );
    let py = ok(fwdkin(&[
        "symbolic",
        "builtin:planar2r",
        "--format",
        "python",
    ]));
    assert!(
        py.contains("import math") && py.contains("def fk(q, **params):"),
        "{py}"
    );
    // --subs on a model without parameters changes nothing.
    assert_eq!(
        ok(fwdkin(&["symbolic", "builtin:planar2r", "--subs"])),
        ok(fwdkin(&["symbolic", "builtin:planar2r"]))
    );
    // Frames other than the tool.
    let link1 = ok(fwdkin(&[
        "symbolic",
        "builtin:planar2r",
        "--frame",
        "link1",
    ]));
    assert!(link1.contains("  px  = c1\n"), "{link1}");
}

#[test]
fn symbolic_keeps_or_substitutes_model_file_parameters() {
    let scara = example("scara.toml");
    let text = ok(fwdkin(&["symbolic", &scara]));
    assert!(text.contains("  pz  = d0 + d1 − θ3 − d3\n"), "{text}");
    assert!(
        text.contains("d0 = 1, l1 = 1, d1 = 0.2, l2 = 1, d3 = 0.2"),
        "{text}"
    );
    let subs = ok(fwdkin(&["symbolic", &scara, "--subs"]));
    assert!(subs.contains("  pz  = 1 − θ3\n"), "{subs}");
    assert!(subs.contains("  px  = −s1 − s12\n"), "{subs}");
    // Unbound parameters stay symbols, and generated code asks for them.
    let sym = example("planar2r-symbolic.toml");
    let text = ok(fwdkin(&["symbolic", &sym]));
    assert!(text.contains("  px = a1c1 + a2c12\n"), "{text}");
    assert!(text.contains("a1 (no value), a2 (no value)"), "{text}");
    let py = ok(fwdkin(&["symbolic", &sym, "--format", "python"]));
    assert!(py.contains("PARAMS = {\"a1\": None, \"a2\": None}"), "{py}");
    let rust = ok(fwdkin(&["symbolic", &sym, "--format", "rust"]));
    assert!(
        rust.contains("pub fn fk(q: &[f64; 2], a1: f64, a2: f64)"),
        "{rust}"
    );
}

#[test]
fn symbolic_bad_input_is_a_one_line_error() {
    let ur5 = format!(
        "{}/../fwdkin/tests/data/robots/ur5.urdf",
        env!("CARGO_MANIFEST_DIR")
    );
    for (args, message) in [
        (
            &["symbolic", "builtin:planar2r", "--frame", "nope"][..],
            "unknown frame 'nope'",
        ),
        (
            &[
                "symbolic",
                "builtin:planar2r",
                "--format",
                "rust",
                "--name",
                "1x",
            ][..],
            "--name: '1x' is not a Rust identifier",
        ),
        (
            &["symbolic", "builtin:nope"][..],
            "unknown built-in model 'nope'",
        ),
        (
            &["symbolic", "builtin:scara", "--snap-angles", "1"][..],
            "invalid value '1' for '--snap-angles <TOL>': expected a tolerance in [0, 0.5) rad",
        ),
        (
            &["symbolic", &ur5][..],
            "several end-effector frames (ee_link, tool0, base); choose one with --frame",
        ),
    ] {
        let out = fwdkin(args);
        // A numeric option out of its domain is a usage error (status 2,
        // clap's value parser); the others are errors of the command (1).
        let want = if args.contains(&"--snap-angles") {
            2
        } else {
            1
        };
        assert_eq!(out.status.code(), Some(want), "{args:?}");
        let e = err(out);
        assert!(e.contains(message), "{e}");
    }
}

/// Evaluates the nested JSON of `fwdkin symbolic`: each factor's text entries
/// read back by the library's parser over the model's symbols, multiplied in
/// the order of `"product"`.
fn eval_nested_json(v: &serde_json::Value, model: &fwdkin::Model, q: &[f64]) -> [[f64; 4]; 4] {
    use fwdkin::symbolic::{nested_forward_kinematics, Options};
    let frame = v["frame"].as_str().unwrap();
    let reader = &nested_forward_kinematics(model, frame, &Options::default())
        .unwrap()
        .factors[0];
    let values = reader.symbol_values(q, &Default::default()).unwrap();
    let mut t = fwdkin::Pose::IDENTITY;
    for name in v["product"].as_array().unwrap() {
        let factor = v["factors"]
            .as_array()
            .unwrap()
            .iter()
            .find(|f| &f["name"] == name)
            .unwrap();
        let entry = |i: usize, j: usize| {
            let text = factor["matrix"][i][j].as_str().unwrap();
            reader.parse(text).unwrap().eval(&values)
        };
        let r = std::array::from_fn(|i| std::array::from_fn(|j| entry(i, j)));
        t = t * fwdkin::Pose::new(r, std::array::from_fn(|i| entry(i, 3)));
    }
    t.to_matrix()
}

#[test]
fn symbolic_nested_json_of_a_20_joint_chain_and_the_planar_3r_evaluates_to_the_pose() {
    // 20 DH joints: past the expansion bound, so JSON falls back to the
    // nested form, with the warning; its factors multiply out to the FK.
    let path = support::tmp_dir("symbolic-json").join("dh20.toml");
    std::fs::write(&path, support::dh20_model_file()).unwrap();
    let path = path.to_string_lossy().into_owned();
    let out = fwdkin(&["symbolic", &path, "--format", "json"]);
    assert!(out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.ends_with("printing the nested form instead\n"),
        "{stderr}"
    );
    let v = support::json(&String::from_utf8_lossy(&out.stdout));
    assert_eq!(v["form"], "nested");
    let product: Vec<&str> = v["product"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_str().unwrap())
        .collect();
    assert_eq!(product.len(), 22);
    assert_eq!((product[0], product[1], product[21]), ("B", "A1", "F"));
    assert_eq!(v["factors"][20]["joint"], "q20");
    assert_eq!(v["symbols"].as_array().unwrap().len(), 20);
    let model = fwdkin::load(&path).unwrap();
    let tool = model.frame_id(v["frame"].as_str().unwrap()).unwrap();
    let q: Vec<f64> = (0..20).map(|i| 0.1 * i as f64 - 0.9).collect();
    let got = eval_nested_json(&v, &model, &q);
    let want = model.frame_pose(&q, tool).unwrap().to_matrix();
    for i in 0..4 {
        for j in 0..4 {
            assert!((got[i][j] - want[i][j]).abs() < 1e-12, "({i}, {j})");
        }
    }
    // The planar 3R (l = 1, 0.8, 0.4), asked for with --nested: its position
    // is the textbook x = l1c1 + l2c12 + l3c123, y = l1s1 + l2s12 + l3s123.
    let v = json_of(&[
        "symbolic",
        "builtin:planar3r",
        "--nested",
        "--format",
        "json",
    ]);
    let model = fwdkin::load("builtin:planar3r").unwrap();
    let q = [0.4, -1.1, 0.7];
    let t = eval_nested_json(&v, &model, &q);
    let (c, s) = (|x: f64| x.cos(), |x: f64| x.sin());
    let (t1, t12, t123) = (q[0], q[0] + q[1], q[0] + q[1] + q[2]);
    let x = c(t1) + 0.8 * c(t12) + 0.4 * c(t123);
    let y = s(t1) + 0.8 * s(t12) + 0.4 * s(t123);
    assert!(
        (t[0][3] - x).abs() < 1e-12 && (t[1][3] - y).abs() < 1e-12,
        "{t:?}"
    );
    // The expanded JSON says which form it is, with the same entries as before.
    let v = json_of(&["symbolic", "builtin:planar3r", "--format", "json"]);
    assert_eq!(v["form"], "expanded");
    assert_eq!(v["matrix"][0][3], "c1 + 0.8c12 + 0.4c123");
}

#[test]
fn symbolic_nested_latex_is_a_document_of_per_joint_matrices() {
    let tex = ok(fwdkin(&[
        "symbolic",
        "builtin:planar2r",
        "--nested",
        "--format",
        "latex",
    ]));
    assert!(tex.starts_with("\\documentclass{article}"), "{tex}");
    assert!(
        tex.contains("  T_{2} &= T_{1} A_{2} \\\\\n  T &= T_{2} F\n"),
        "{tex}"
    );
    assert!(
        tex.contains("  A_{1} = \\begin{bmatrix}\n    c_{1} & -s_{1} & 0 & 0 \\\\"),
        "{tex}"
    );
    assert!(tex.ends_with("\\end{document}\n"), "{tex}");
}
