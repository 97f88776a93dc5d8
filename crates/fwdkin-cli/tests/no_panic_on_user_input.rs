//! Panics a user could reach (issue #11), each pinned by the command that
//! reached it: ranges whose width overflows f64, URDF limits of ±1e308 in
//! `workspace` and `bench`, output into a closed pipe (`| head -1`) or onto a
//! full device, and function names that are keywords of the target language.

mod support;

use std::io::{BufRead, BufReader};
use std::process::{Command, Stdio};
use support::*;

/// A URDF with a prismatic joint whose limits are ±1e308: their width
/// overflows f64 (the loader accepts it: every value within is finite, and
/// so is every pose).
fn urdf_with_limits_of_1e308() -> String {
    let dir = tmp_dir("limits-1e308");
    let path = dir.join("slide_1e308.urdf");
    let urdf = "<robot name=\"slide\"><link name=\"base\"/><link name=\"a\"/>\
        <joint name=\"s1\" type=\"prismatic\"><parent link=\"base\"/><child link=\"a\"/>\
        <axis xyz=\"1 0 0\"/><limit lower=\"-1e308\" upper=\"1e308\" effort=\"1\" velocity=\"1\"/>\
        </joint></robot>";
    std::fs::write(&path, urdf).unwrap();
    path.to_str().unwrap().to_string()
}

fn no_panic(what: &str, e: &str) {
    assert!(!e.contains("panicked"), "{what}: {e}");
}

#[test]
fn workspace_range_q1_minus_1e308_to_1e308_is_an_error_not_a_panic() {
    let e = err_alone(fwdkin(&[
        "workspace",
        "builtin:planar2r",
        "--samples",
        "1000",
        "--range",
        "q1=-1e308:1e308",
    ]));
    no_panic("workspace --range", &e);
    assert!(
        e.contains("joint 'q1'") && e.contains("[-1e308, 1e308]"),
        "{e}"
    );
    // The library names no flag; the CLI adds its own.
    assert!(e.contains("--range q1=LO:HI"), "{e}");
}

#[test]
fn workspace_of_urdf_limits_of_1e308_is_an_error_not_a_panic() {
    // The library refuses a limit range whose width overflows f64 when it
    // loads the model, at the joint's line: no command gets that far.
    let model = urdf_with_limits_of_1e308();
    let e = err_alone(fwdkin(&["workspace", &model, "--samples", "1000"]));
    no_panic("workspace", &e);
    assert!(
        e.contains("slide_1e308.urdf:1:") && e.contains("joint 's1'") && e.contains("overflows"),
        "{e}"
    );
}

#[test]
fn bench_of_urdf_limits_of_1e308_is_an_error_not_a_panic() {
    // The old bench drew `lo + u·(hi − lo)` = ±inf and `expect`ed FK to
    // succeed; now the load refuses the range, naming the joint.
    let model = urdf_with_limits_of_1e308();
    let e = err_alone(fwdkin(&["bench", &model, "--configs", "64", "--reps", "1"]));
    no_panic("bench", &e);
    assert!(e.contains("joint 's1'") && e.contains("overflows"), "{e}");
}

/// Runs fwdkin, reads the first line of its output as `head -1` does, then
/// closes the pipe; returns the line, the exit status and stderr.
fn head_1(args: &[&str]) -> (String, std::process::ExitStatus, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_fwdkin"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    {
        let mut out = BufReader::new(child.stdout.take().unwrap());
        out.read_line(&mut first).unwrap();
    } // the pipe closes here
    let stderr = support::read_stderr(&mut child);
    (first, child.wait().unwrap(), stderr)
}

#[test]
fn analyze_bench_jacobian_symbolic_piped_into_head_1_exit_quietly() {
    for args in [
        &["analyze", "builtin:puma560", "--singularities"][..],
        &[
            "bench",
            "builtin:planar2r",
            "--configs",
            "16",
            "--reps",
            "1",
        ][..],
        &["jacobian", "builtin:puma560"][..],
        &["symbolic", "builtin:puma560", "--format", "c"][..],
        &["symbolic", "builtin:puma560"][..],
    ] {
        let (first, status, stderr) = head_1(args);
        assert!(!first.is_empty(), "{args:?}: no first line");
        no_panic(&format!("{args:?}"), &stderr);
        assert!(status.success(), "{args:?}: {status} {stderr}");
        assert!(stderr.is_empty(), "{args:?}: {stderr}");
    }
}

#[test]
fn analyze_bench_jacobian_symbolic_onto_dev_full_fail_with_one_line() {
    for args in [
        &["analyze", "builtin:puma560"][..],
        &[
            "bench",
            "builtin:planar2r",
            "--configs",
            "16",
            "--reps",
            "1",
        ][..],
        &["jacobian", "builtin:puma560", "--format", "json"][..],
        &["symbolic", "builtin:puma560", "--format", "rust"][..],
    ] {
        let full = std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .expect("/dev/full exists on Linux");
        let out = Command::new(env!("CARGO_BIN_EXE_fwdkin"))
            .args(args)
            .stdout(full)
            .stderr(Stdio::piped())
            .output()
            .unwrap();
        let e = err_alone(out);
        no_panic(&format!("{args:?}"), &e);
        assert!(e.contains("No space left"), "{args:?}: {e}");
    }
}

#[test]
fn symbolic_name_fn_is_refused_for_rust_and_allowed_for_c() {
    let e = err_alone(fwdkin(&[
        "symbolic",
        "builtin:planar2r",
        "--format",
        "rust",
        "--name",
        "fn",
    ]));
    assert!(e.contains("--name: 'fn' is a Rust keyword"), "{e}");
    // `fn` is no C keyword, and the C compiles with it.
    let c = ok(fwdkin(&[
        "symbolic",
        "builtin:planar2r",
        "--format",
        "c",
        "--name",
        "fn",
    ]));
    assert!(c.contains("void fn("), "{c}");
    for (format, name) in [
        ("python", "lambda"),
        ("c", "int"),
        ("c", "sin"),
        ("python", "math"),
    ] {
        let e = err_alone(fwdkin(&[
            "symbolic",
            "builtin:planar2r",
            "--format",
            format,
            "--name",
            name,
        ]));
        assert!(e.contains(&format!("'{name}'")), "{format} {name}: {e}");
    }
}
