//! Shared by the CLI integration tests: running the built `fwdkin` binary,
//! the output contract (clean stdout on success, one `fwdkin: error: ...`
//! line on failure), JSON matrices, and the paths of the test data. Each test
//! binary includes it with `mod support;`; not every binary uses every helper.
#![allow(dead_code)]

#[path = "../../../fwdkin/tests/support/chains.rs"]
mod chains;

use serde_json::Value;
use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Output, Stdio};

/// A short `bench` run (nine configurations, one repetition, one thread),
/// shared by the tests of `bench` and of progress displays.
pub const SHORT_BENCH: [&str; 8] = [
    "bench",
    "builtin:planar2r",
    "--configs",
    "9",
    "--reps",
    "1",
    "--threads",
    "1",
];

/// Runs the built binary.
pub fn fwdkin(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fwdkin"))
        .args(args)
        .output()
        .expect("the fwdkin binary runs")
}

/// Runs the built binary on `threads` worker threads.
pub fn fwdkin_threads(args: &[&str], threads: &str) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fwdkin"))
        .args(args)
        .env("RAYON_NUM_THREADS", threads)
        .output()
        .expect("the fwdkin binary runs")
}

/// Runs the built binary with `input` on stdin.
pub fn fwdkin_with_stdin(args: &[&str], input: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_fwdkin"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the fwdkin binary runs");
    let mut stdin = child.stdin.take().unwrap();
    let input = input.to_string();
    // Written from a thread so a child that stops reading cannot block us.
    let writer = std::thread::spawn(move || {
        let _ = stdin.write_all(input.as_bytes());
    });
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    out
}

/// Stdout of a successful run (stderr must be empty: no warnings, no
/// progress bar off a terminal).
#[track_caller]
/// Everything a running child writes to its (piped) stderr, read to the end.
pub fn read_stderr(child: &mut std::process::Child) -> String {
    use std::io::Read;
    let mut stderr = String::new();
    child
        .stderr
        .take()
        .expect("stderr is piped")
        .read_to_string(&mut stderr)
        .unwrap();
    stderr
}

pub fn ok(out: Output) -> String {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "failed: {stderr}");
    assert!(stderr.is_empty(), "unexpected stderr: {stderr}");
    String::from_utf8(out.stdout).unwrap()
}

/// The error message of a failed run: exactly one line `fwdkin: error: ...`
/// on stderr, a non-zero status. Returns the message after `fwdkin: error: `.
/// (Stdout may hold what came before the error, as with `--q-file`.)
#[track_caller]
pub fn err(out: Output) -> String {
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

/// [`err`] for a command that fails before printing anything: stdout empty.
#[track_caller]
pub fn err_alone(out: Output) -> String {
    assert!(
        out.stdout.is_empty(),
        "stdout on failure: {}",
        String::from_utf8_lossy(&out.stdout)
    );
    err(out)
}

/// Parses JSON output.
#[track_caller]
pub fn json(text: &str) -> Value {
    serde_json::from_str(text).unwrap_or_else(|e| panic!("not JSON ({e}): {text}"))
}

/// The JSON stdout of a successful run.
#[track_caller]
pub fn json_of(args: &[&str]) -> Value {
    json(&ok(fwdkin(args)))
}

/// The `name` of each object in a JSON list (frames, variables, joints).
pub fn names(list: &Value) -> Vec<&str> {
    list.as_array()
        .expect("a list")
        .iter()
        .map(|x| x["name"].as_str().expect("a name"))
        .collect()
}

/// A frame's 4×4 matrix from the JSON output.
pub fn matrix(v: &Value) -> [[f64; 4]; 4] {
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

/// A file under the library's test data (`crates/fwdkin/tests/data`).
pub fn test_data(rel: &str) -> String {
    format!("{}/../fwdkin/tests/data/{rel}", env!("CARGO_MANIFEST_DIR"))
}

/// The URDF robot `crates/fwdkin/tests/data/robots/NAME.urdf`.
pub fn robot(name: &str) -> String {
    test_data(&format!("robots/{name}.urdf"))
}

/// A model file under `examples/models/`.
pub fn example(name: &str) -> String {
    format!(
        "{}/../../examples/models/{name}",
        env!("CARGO_MANIFEST_DIR")
    )
}

/// A model file of a 20-joint DH chain (a = 0.3, d = 0.1, α alternating 0.7
/// and π/2): past the expansion bound of symbolic FK.
pub fn dh20_model_file() -> String {
    chains::skew_dh_chain_toml(20)
}

/// A fresh-per-process temporary folder `fwdkin-TAG-PID`.
pub fn tmp_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("fwdkin-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}
