//! `fwdkin view` over plain HTTP, without a browser: the URL comes first,
//! the JSON API gives the textbook poses, and nothing outside the served
//! files is served. (The page itself is tested in headless Chromium:
//! `tests/browser/`.)

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::process::{Child, Command, Stdio};

/// A running `fwdkin view`, stopped when dropped.
struct Viewer {
    child: Child,
    address: String,
}

impl Drop for Viewer {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn start(model: &str, extra: &[&str]) -> Viewer {
    let mut child = Command::new(env!("CARGO_BIN_EXE_fwdkin"))
        .args(["view", model, "--port", "0", "--no-open"])
        .args(extra)
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let mut line = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut line)
        .unwrap();
    let url = line.trim();
    assert!(url.starts_with("http://127.0.0.1:"), "first line: {url}");
    let address = url
        .trim_start_matches("http://")
        .split('/')
        .next()
        .unwrap()
        .to_string();
    Viewer { child, address }
}

/// Sends `request` as is; returns (status, body).
fn raw(viewer: &Viewer, request: &str) -> (u16, String) {
    let mut s = TcpStream::connect(&viewer.address).unwrap();
    s.write_all(request.as_bytes()).unwrap();
    let mut bytes = Vec::new();
    s.read_to_end(&mut bytes).unwrap();
    let response = String::from_utf8_lossy(&bytes).to_string();
    let status = response[9..12].parse().unwrap();
    let body = response
        .split_once("\r\n\r\n")
        .map(|(_, b)| b.to_string())
        .unwrap_or_default();
    (status, body)
}

fn get(viewer: &Viewer, path: &str) -> (u16, String) {
    raw(viewer, &format!("GET {path} HTTP/1.1\r\nHost: x\r\n\r\n"))
}

#[test]
fn pose_api_gives_the_planar2r_closed_form() {
    // Siciliano's planar 2R, a1 = a2 = 1: link 2's frame at p = (c1 + c12, s1 + s12, 0), turned by φ = q1 + q2.
    let v = start("builtin:planar2r", &[]);
    let (status, body) = get(&v, "/api/pose?q=0.3,-0.9&frame=link2");
    assert_eq!(status, 200, "{body}");
    let json: serde_json::Value = serde_json::from_str(&body).unwrap();
    let p = &json["readout"]["p"];
    let (q1, q12) = (0.3f64, -0.6f64);
    assert!((p[0].as_f64().unwrap() - (q1.cos() + q12.cos())).abs() < 1e-12);
    assert!((p[1].as_f64().unwrap() - (q1.sin() + q12.sin())).abs() < 1e-12);
    assert!((json["readout"]["rpy"][2].as_f64().unwrap() - q12).abs() < 1e-12);
    // Joint 2 sits at the end of link 1, its axis along z.
    let j2 = &json["joints"][1];
    assert!((j2["origin"][0].as_f64().unwrap() - q1.cos()).abs() < 1e-12);
    assert!((j2["axis"][2].as_f64().unwrap().abs() - 1.0).abs() < 1e-12);
    let (status, body) = get(&v, "/api/model");
    assert_eq!(status, 200);
    let model: serde_json::Value = serde_json::from_str(&body).unwrap();
    assert_eq!(model["variables"].as_array().unwrap().len(), 2);
    assert_eq!(model["has_visuals"], false);
}

#[test]
fn nothing_outside_the_served_files_and_no_writes() {
    let urdf = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/viewer/viewer_test/urdf/meshes.urdf"
    );
    let v = start(urdf, &[]);
    assert_eq!(get(&v, "/").0, 200);
    assert_eq!(get(&v, "/mesh/0/cube_binary.stl").0, 200);
    for path in [
        "/../Cargo.toml",
        "/%2e%2e/Cargo.toml",
        "/mesh/0/../../package.xml",
        "/mesh/0/..%2f..%2fpackage.xml",
        "/mesh/0//etc/passwd",
        "/mesh/x/cube.obj",
        "/api/../../Cargo.toml",
    ] {
        assert_eq!(get(&v, path).0, 404, "{path}");
    }
    let post = "POST /api/model HTTP/1.1\r\nContent-Length: 2\r\n\r\n{}";
    assert_eq!(raw(&v, post).0, 405);
    let huge = format!("GET /{} HTTP/1.1\r\n\r\n", "a".repeat(20_000));
    assert_eq!(raw(&v, &huge).0, 431);
    let (status, body) = get(&v, "/api/pose?q=1,2");
    assert_eq!(status, 400);
    assert!(body.contains("error"), "{body}");
}

#[test]
fn bad_model_is_a_one_line_error() {
    let out = Command::new(env!("CARGO_BIN_EXE_fwdkin"))
        .args(["view", "no/such/robot.urdf", "--no-open"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("no/such/robot.urdf") && err.lines().count() == 1,
        "{err}"
    );
}
