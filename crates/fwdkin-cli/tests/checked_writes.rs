//! Every write is checked. Output onto a full device (`/dev/full`)
//! fails with a non-zero status and one line naming the problem; a reader
//! that closes the pipe early (`| head -1`) ends the command quietly, status 0.

mod support;

use std::process::{Command, Stdio};
use support::*;

/// Runs fwdkin with stdout sent to `/dev/full`.
fn to_dev_full(args: &[&str]) -> std::process::Output {
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .expect("/dev/full exists on Linux");
    Command::new(env!("CARGO_BIN_EXE_fwdkin"))
        .args(args)
        .stdout(full)
        .stderr(Stdio::piped())
        .output()
        .unwrap()
}

#[test]
fn every_command_writing_stdout_onto_a_full_device_fails() {
    let cases: &[&[&str]] = &[
        &["fk", "builtin:planar2r"],
        &["fk", "builtin:planar2r", "--format", "json"],
        &["info", "builtin:puma560"],
        &["list"],
        &["jacobian", "builtin:planar2r"],
        &["analyze", "builtin:planar2r"],
        &["symbolic", "builtin:puma560", "--format", "python"],
        &["symbolic", "builtin:planar2r"],
        &["workspace", "builtin:planar2r", "--samples", "2000"],
    ];
    for args in cases {
        let e = err(to_dev_full(args));
        assert!(
            e.contains("cannot write the output") && e.contains("No space left"),
            "{args:?}: {e}"
        );
    }
}

/// A symlink `NAME` in a fresh folder pointing at /dev/full: an `--out`
/// path whose writes fail.
fn full_path(name: &str) -> String {
    let dir = tmp_dir("full");
    let p = dir.join(name);
    let _ = std::fs::remove_file(&p);
    std::os::unix::fs::symlink("/dev/full", &p).unwrap();
    p.to_str().unwrap().to_string()
}

#[test]
fn plot_svg_onto_a_full_device_fails() {
    // plotters' SVG writer dropped the error of its last flush: exit 0 and nothing written.
    let out = full_path("plot.svg");
    let e = err_alone(fwdkin(&["plot", "builtin:planar2r", "--out", &out]));
    assert!(e.contains("cannot write") && e.contains("plot.svg"), "{e}");
    let png = full_path("plot.png");
    err_alone(fwdkin(&["plot", "builtin:planar2r", "--out", &png]));
}

#[test]
fn workspace_out_and_plot_onto_a_full_device_fail() {
    for (flag, name) in [("--out", "points.csv"), ("--plot", "ws.svg")] {
        let out = full_path(name);
        let e = err(fwdkin(&[
            "workspace",
            "builtin:planar2r",
            "--samples",
            "2000",
            flag,
            &out,
        ]));
        assert!(e.contains("cannot write"), "{flag}: {e}");
    }
}

#[test]
fn symbolic_piped_into_head_exits_quietly_when_the_pipe_closes() {
    // `fwdkin symbolic ... | head -1`: the reader goes away after one line.
    for args in [
        &["symbolic", "builtin:puma560", "--format", "python"][..],
        &["symbolic", "builtin:puma560"][..],
        &["info", "builtin:puma560"][..],
        &["jacobian", "builtin:puma560"][..],
    ] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_fwdkin"))
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // Closed before the child writes (it is still starting): every write fails.
        drop(child.stdout.take());
        let stderr = support::read_stderr(&mut child);
        let status = child.wait().unwrap();
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
        assert!(status.success(), "{args:?}: {status} {stderr}");
        assert!(stderr.is_empty(), "{args:?}: {stderr}");
    }
}
