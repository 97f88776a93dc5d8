//! `fwdkin workspace` and `fwdkin plot` on the built binary: JSON against
//! closed forms, byte-identical output for a seed on any thread count,
//! points files, pictures, and one-line errors for bad input.

mod support;

use support::{err as fails, fwdkin_threads as fwdkin_env, json, ok};

/// Two worker threads unless a test asks otherwise: the seeded output must
/// not depend on the count.
fn fwdkin(args: &[&str]) -> std::process::Output {
    fwdkin_env(args, "2")
}

/// A path in this run's temporary folder.
fn tmp(name: &str) -> String {
    support::tmp_dir("ws")
        .join(name)
        .to_string_lossy()
        .into_owned()
}

#[test]
fn cartesian_builtin_volume_is_the_unit_cube() {
    let out = ok(fwdkin(&[
        "workspace",
        "builtin:cartesian",
        "--samples",
        "200000",
        "--format",
        "json",
    ]));
    let v = json(&out);
    for key in [
        "samples",
        "bbox_min",
        "bbox_max",
        "max_reach",
        "volume_m3",
        "volume_error",
        "method",
        "seed",
    ] {
        assert!(v.get(key).is_some(), "missing {key}: {out}");
    }
    assert!(v.get("area_m2").is_none());
    assert_eq!(v["samples"], 200000);
    assert_eq!(v["method"], "random");
    // Limits [0, 1] m on each joint: a unit cube, 1 m³ (within 3 %).
    let vol = v["volume_m3"].as_f64().unwrap();
    assert!((vol - 1.0).abs() < 0.03, "{vol}");
    assert!(
        (vol - 1.0).abs() <= v["volume_error"].as_f64().unwrap(),
        "the error estimate covers the error"
    );
}

#[test]
fn planar_arm_reports_an_area() {
    let out = ok(fwdkin(&[
        "workspace",
        "builtin:planar2r",
        "--samples",
        "50000",
        "--method",
        "sobol",
        "--format",
        "json",
    ]));
    let v = json(&out);
    assert!(v.get("volume_m3").is_none());
    // Limits ±π on both joints, a1 = a2 = 1: the disc of radius 2, 4π m².
    let area = v["area_m2"].as_f64().unwrap();
    let exact = 4.0 * std::f64::consts::PI;
    assert!((area - exact).abs() < 0.03 * exact, "{area}");
    assert!(v["area_error"].as_f64().unwrap() > 0.0);
    assert_eq!(v["method"], "sobol");
}

#[test]
fn a_seed_gives_byte_identical_output_on_one_and_two_threads() {
    for method in ["random", "sobol", "grid"] {
        let args = [
            "workspace",
            "builtin:spherical",
            "--samples",
            "30000",
            "--seed",
            "7",
            "--method",
            method,
        ];
        let one = ok(fwdkin_env(&args, "1"));
        let two = ok(fwdkin_env(&args, "2"));
        assert_eq!(one, two, "{method}");
        let mut json = args.to_vec();
        json.extend(["--format", "json"]);
        assert_eq!(
            ok(fwdkin_env(&json, "1")),
            ok(fwdkin_env(&json, "2")),
            "{method}"
        );
    }
    let a = ok(fwdkin(&[
        "workspace",
        "builtin:spherical",
        "--samples",
        "30000",
        "--seed",
        "1",
    ]));
    let b = ok(fwdkin(&[
        "workspace",
        "builtin:spherical",
        "--samples",
        "30000",
        "--seed",
        "2",
    ]));
    assert_ne!(a, b);
    // The points file too.
    let (c1, c2) = (tmp("t1.csv"), tmp("t2.csv"));
    let args = |c: &str| {
        [
            "workspace",
            "builtin:scara",
            "--samples",
            "10000",
            "--out",
            c,
        ]
        .map(String::from)
    };
    let run = |c: &str, t: &str| {
        let a = args(c);
        ok(fwdkin_env(
            &a.iter().map(String::as_str).collect::<Vec<_>>(),
            t,
        ))
    };
    run(&c1, "1");
    run(&c2, "2");
    assert_eq!(std::fs::read(&c1).unwrap(), std::fs::read(&c2).unwrap());
}

#[test]
fn text_output_names_the_measure() {
    let out = ok(fwdkin(&[
        "workspace",
        "builtin:cylindrical",
        "--samples",
        "20000",
    ]));
    assert!(
        out.starts_with(
            "workspace of cylindrical (frame tool)\nsamples    20000 (random, seed 0)\n"
        ),
        "{out}"
    );
    assert!(
        out.contains("\nvolume     ") && out.contains(" m³\n"),
        "{out}"
    );
}

/// `fwdkin workspace builtin:planar2r --samples 5000 --out PATH`.
fn write_points(path: &str) {
    ok(fwdkin(&[
        "workspace",
        "builtin:planar2r",
        "--samples",
        "5000",
        "--out",
        path,
    ]));
}

#[test]
fn points_files_hold_every_sample() {
    let csv = tmp("points.csv");
    write_points(&csv);
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("x,y,z"));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 5000);
    // Every point of the 2R arm lies in the disc of radius 2, in the plane z = 0.
    assert!(rows
        .iter()
        .all(|r| r.len() == 3 && r[2] == 0.0 && r[0].hypot(r[1]) <= 2.0 + 1e-12));
    let ply = tmp("points.ply");
    write_points(&ply);
    let text = std::fs::read_to_string(&ply).unwrap();
    assert!(text.starts_with("ply\nformat ascii 1.0\n"));
    assert!(text.contains("element vertex 5000\n"));
    let body = text.split("end_header\n").nth(1).unwrap();
    assert_eq!(body.lines().count(), 5000);
}

#[test]
fn pictures_are_written_as_png_and_svg() {
    let png = tmp("ws.png");
    ok(fwdkin(&[
        "workspace",
        "builtin:anthropomorphic",
        "--samples",
        "20000",
        "--plot",
        &png,
    ]));
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let svg = tmp("ws.svg");
    ok(fwdkin(&[
        "workspace",
        "builtin:planar2r",
        "--samples",
        "5000",
        "--plot",
        &svg,
    ]));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.contains("<svg") && text.contains("x (m)") && text.contains("q1 (rad)"),
        "labelled axes"
    );
    let robot = tmp("robot.svg");
    ok(fwdkin(&[
        "plot",
        "builtin:scara",
        "--q",
        "0.3,-0.5,0.1,0",
        "--out",
        &robot,
        "--view",
        "xz",
    ]));
    let text = std::fs::read_to_string(&robot).unwrap();
    assert!(
        text.contains("tool") && text.contains("z (m)"),
        "frame names and axes"
    );
    let robot = tmp("robot.png");
    ok(fwdkin(&["plot", "builtin:puma560", "--out", &robot]));
    assert_eq!(&std::fs::read(&robot).unwrap()[..4], b"\x89PNG");
}

#[test]
fn bad_inputs_are_one_line_errors() {
    for (args, wants) in [
        (
            &["workspace", "builtin:ur5", "--samples", "100"][..],
            &["joint 'q1' (revolute) has no limits", "--range q1=LO:HI"][..],
        ),
        (
            &["workspace", "builtin:planar2r", "--range", "q1=0:oops"][..],
            &["bad number 'oops'", "q1=0:oops"][..],
        ),
        (
            &["workspace", "builtin:planar2r", "--range", "q1"][..],
            &["missing '='"][..],
        ),
        (
            &["workspace", "builtin:planar2r", "--range", "elbow=0:1"][..],
            &["unknown joint 'elbow'"][..],
        ),
        (
            &[
                "workspace",
                "builtin:planar2r",
                "--frame",
                "flange",
                "--samples",
                "100",
            ][..],
            &["unknown frame 'flange'"][..],
        ),
        (
            &["workspace", "builtin:planar2r", "--out", "p.txt"][..],
            &["expected a .csv or .ply"][..],
        ),
        (
            &["workspace", "builtin:planar2r", "--plot", "p.jpg"][..],
            &["expected a .png or .svg"][..],
        ),
        (
            &["workspace", "builtin:planar2r", "--samples", "0"][..],
            &["at least 1"][..],
        ),
        (
            &["plot", "builtin:planar2r", "--q", "1", "--out", "r.png"][..],
            &["expected 2 joint values"][..],
        ),
    ] {
        let e = fails(fwdkin(args));
        for want in wants {
            assert!(e.contains(want), "{args:?}: {e}");
        }
    }
}

#[test]
fn unlimited_joint_with_a_range_is_sampled() {
    let out = ok(fwdkin(&[
        "workspace",
        "builtin:ur5",
        "--samples",
        "20000",
        "--format",
        "json",
        "--range",
        "q1=-pi:pi".replace("pi", "3.14159").as_str(),
        "--range",
        "q2=-3.14159:3.14159",
        "--range",
        "q3=-3:3",
        "--range",
        "q4=-3:3",
        "--range",
        "q5=-3:3",
        "--range",
        "q6=-90deg:90deg",
    ]));
    let v = json(&out);
    assert!(v["max_reach"].as_f64().unwrap() > 0.5);
}
