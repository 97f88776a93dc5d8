//! `fwdkin bench`: the JSON keys scripts read, and its errors.

mod support;

use support::{fwdkin, SHORT_BENCH};

#[test]
fn bench_json_has_the_documented_keys() {
    let urdf = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../fwdkin/tests/data/robots/panda.urdf"
    );
    let out = fwdkin(&[
        "bench",
        urdf,
        "--configs",
        "40",
        "--reps",
        "1",
        "--threads",
        "2",
        "--format",
        "json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in [
        "single_all_frames_ns",
        "batch_ee_ns_per_config",
        "batch_ee_ns_per_config_all_threads",
        "jacobian_ns",
        "fk_jacobian_ns",
        "batch_jacobian_ns_per_config",
    ] {
        let ns = v[key]
            .as_f64()
            .unwrap_or_else(|| panic!("{key} missing: {v}"));
        assert!(ns > 0.0 && ns < 1e6, "{key} = {ns}");
    }
    // Loading the Panda's URDF takes tens of µs, not ns nor seconds.
    let load_us = v["load_us"]
        .as_f64()
        .unwrap_or_else(|| panic!("load_us missing: {v}"));
    assert!(load_us > 1.0 && load_us < 1e6, "load_us = {load_us}");
    assert_eq!(v["threads"], 2);
    assert!(
        ["baseline", "x86-64-v3", "avx512", "aarch64"].contains(&v["isa"].as_str().unwrap_or("")),
        "{v}"
    );
    assert_eq!(v["dof"], 8);
    assert_eq!(
        v["ee_frames"],
        serde_json::json!(["panda_hand_tcp", "panda_leftfinger", "panda_rightfinger"])
    );
}

#[test]
fn bench_text_names_each_measurement() {
    let out = fwdkin(&SHORT_BENCH);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("single configuration, all frames:"), "{text}");
    assert!(
        text.contains("batch, end-effector poses, 1 thread:"),
        "{text}"
    );
    assert!(text.contains("end-effector frames: tool"), "{text}");
    assert!(text.contains("load (file to model):"), "{text}");
}

#[test]
fn bench_rejects_zero_configs_and_threads() {
    for args in [["--configs", "0"], ["--threads", "0"]] {
        let out = fwdkin(&["bench", "builtin:planar2r", args[0], args[1]]);
        assert!(!out.status.success());
        let err = String::from_utf8(out.stderr).unwrap();
        assert!(
            err.starts_with("fwdkin: error:") && err.contains("at least 1"),
            "{err}"
        );
    }
}
