//! `fwdkin convert MODEL --to urdf`, on the built binary: the URDF on stdout
//! loads back to the same FK for every frame; a URDF converts to an
//! equivalent URDF; bad input gets a one-line error.

mod support;

use support::{fwdkin, ok, robot, test_data};

fn converted(model: &str) -> fwdkin::Model {
    let text = ok(fwdkin(&["convert", model, "--to", "urdf"]));
    assert!(text.starts_with("<?xml version=\"1.0\"?>\n"), "{text}");
    fwdkin::frontend::urdf::load_str(&text, Some("stdout")).unwrap()
}

fn same_fk(a: &fwdkin::Model, b: &fwdkin::Model, q: &[f64]) {
    assert_eq!(a.variable_names(), b.variable_names());
    for f in a.frames() {
        let pa = a.frame_pose(q, &f.name).unwrap();
        let pb = b.frame_pose(q, &f.name).unwrap();
        let d = pa.max_abs_diff(&pb);
        assert!(d < 1e-12, "{}: off by {d:e}", f.name);
    }
}

#[test]
fn a_builtin_converts_to_urdf_with_the_same_fk() {
    let back = converted("builtin:planar2r");
    let model = fwdkin::load("builtin:planar2r").unwrap();
    same_fk(&model, &back, &[0.3, -0.5]);
    assert!(back.frame_id("tool").is_ok() && back.frame_id("link0").is_ok());
}

#[test]
fn a_urdf_converts_to_an_equivalent_urdf() {
    let path = robot("panda");
    let back = converted(&path);
    let model = fwdkin::load(&path).unwrap();
    assert_eq!(back.links().len(), model.links().len());
    same_fk(&model, &back, &[0.1, -0.2, 0.3, -1.4, 0.5, 1.6, 0.7, 0.02]);
}

#[test]
fn other_targets_and_bad_models_get_a_one_line_error() {
    let out = fwdkin(&[
        "convert",
        "builtin:planar2r",
        "--to",
        "urdf",
        "--format",
        "text",
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(
        String::from_utf8_lossy(&out.stderr),
        "fwdkin: error: --frame and --format apply to --to dh, mdh, poe and ets; \
         --to urdf writes the whole model as URDF\n"
    );
    let bad = test_data("urdf/bad/wrong_count.urdf");
    let out = fwdkin(&["convert", &bad, "--to", "urdf"]);
    assert_eq!(out.status.code(), Some(1));
    let e = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        e,
        format!("fwdkin: error: {bad}:8:18: joint 'j' <origin>: xyz needs 3 numbers, got 2\n")
    );
}

#[test]
fn urdf_warnings_go_to_stderr_and_the_command_succeeds() {
    let path = test_data("urdf/tolerated.urdf");
    let out = fwdkin(&["convert", &path, "--to", "urdf"]);
    assert!(out.status.success());
    assert_eq!(
        String::from_utf8_lossy(&out.stderr),
        format!(
            "fwdkin: {path}:11:23: warning: link 'base' <visual>: unknown geometry <capsule>; skipped\n\
             fwdkin: {path}:20:3: warning: joint 'j' is revolute but has no <limit>; loaded without limits\n"
        )
    );
}
