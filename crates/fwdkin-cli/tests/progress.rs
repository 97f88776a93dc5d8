//! Progress displays (`workspace`, `bench`, `fk --q-file`) are drawn only on
//! a terminal: a piped stderr gets no byte of them, with or without
//! `--quiet`; and the streamed JSON of `bench` and `info` keeps its keys.

mod support;

use support::{fwdkin, ok, tmp_dir, SHORT_BENCH};

#[test]
fn no_progress_bytes_reach_a_stderr_that_is_not_a_terminal() {
    let qs = tmp_dir("progress").join("qs.txt");
    let lines: String = (0..2000)
        .map(|i| format!("{},0.1,0.2,0,0.3,{}\n", i as f64 * 1e-3, -(i as f64) * 1e-3))
        .collect();
    std::fs::write(&qs, lines).unwrap();
    let qs = qs.to_str().unwrap();
    for quiet in [false, true] {
        let mut runs: Vec<Vec<&str>> = vec![
            vec!["fk", "builtin:puma560", "--q-file", qs, "--format", "json"],
            SHORT_BENCH.to_vec(),
            vec!["workspace", "builtin:planar2r", "--samples", "20000"],
        ];
        for args in &mut runs {
            if quiet {
                args.push("--quiet");
            }
            // `ok` asserts that stderr is empty: no bar, no carriage return.
            let out = ok(fwdkin(args));
            assert!(!out.contains('\r'), "{args:?}");
        }
    }
    // Every configuration of the file was answered.
    let out = ok(fwdkin(&[
        "fk",
        "builtin:puma560",
        "--q-file",
        qs,
        "--format",
        "json",
    ]));
    assert_eq!(out.lines().count(), 2000);
}

#[test]
fn bench_json_keeps_its_keys_in_order() {
    let out = ok(fwdkin(&[&SHORT_BENCH[..], &["--format", "json"]].concat()));
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let keys: Vec<&str> = v.as_object().unwrap().keys().map(|k| k.as_str()).collect();
    assert_eq!(
        keys,
        [
            "model",
            "dof",
            "links",
            "frames",
            "ee_frames",
            "configs",
            "reps",
            "statistic",
            "single_all_frames_ns",
            "batch_ee_ns_per_config",
            "batch_ee_ns_per_config_all_threads",
            "threads",
            "isa",
            "jacobian_frame",
            "jacobian_ns",
            "fk_jacobian_ns",
            "batch_jacobian_ns_per_config",
            "load_us",
        ]
    );
    assert_eq!(v["model"], "planar2r");
    assert_eq!(v["dof"], 2);
    assert_eq!(v["configs"], 9);
    assert_eq!(v["statistic"], "median");
    assert_eq!(v["jacobian_frame"], "tool");
    assert_eq!(v["ee_frames"], serde_json::json!(["tool"]));
    assert!(out.ends_with("}\n") && out.lines().count() == 1, "{out}");
}

#[test]
fn info_json_streamed_is_one_line_with_control_characters_escaped() {
    // A chain long enough that the streamed output spans several writes,
    // with a hostile link name: the JSON stays valid and escaped.
    let n = 3000;
    let mut urdf = String::from("<robot name=\"chain\">\n<link name=\"l0\u{202e}\"/>\n");
    for i in 1..=n {
        let parent = if i == 1 {
            "l0\u{202e}".to_string()
        } else {
            format!("l{}", i - 1)
        };
        urdf.push_str(&format!(
            "<link name=\"l{i}\"/><joint name=\"j{i}\" type=\"continuous\"><parent link=\"{parent}\"/><child link=\"l{i}\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 0 1\"/></joint>\n"
        ));
    }
    urdf.push_str("</robot>\n");
    let path = tmp_dir("progress").join("chain.urdf");
    std::fs::write(&path, urdf).unwrap();
    let out = ok(fwdkin(&[
        "info",
        path.to_str().unwrap(),
        "--format",
        "json",
    ]));
    assert!(out.len() > 1 << 17, "several buffers: {} bytes", out.len());
    assert_eq!(out.lines().count(), 1);
    assert!(!out.contains('\u{202e}') && out.contains("l0\\u202e"));
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["dof"], n);
    assert_eq!(v["links"][0]["name"], "l0\u{202e}");
    assert_eq!(v["joints"][n - 1]["child"], format!("l{n}"));
}
