//! `fwdkin symbolic`: formats, options and errors.

mod support;

use support::{err, example, fwdkin, ok};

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
