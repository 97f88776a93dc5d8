//! No non-finite or wrong result leaves with status 0, and
//! messages show honest numbers. Each reproduction is a test named after it.

mod support;

use support::*;

fn hostile(name: &str) -> String {
    test_data(&format!("hostile/{name}"))
}

#[test]
fn fk_json_with_two_origins_of_1e308_in_a_row_is_an_error_not_null() {
    let model = hostile("origins_1e308.urdf");
    let e = err_alone(fwdkin(&["fk", &model, "--format", "json"]));
    assert!(e.contains("origins_1e308.urdf:"), "no file: {e}");
    assert!(e.contains("joint 'j2'") && e.contains("1e308"), "{e}");
    assert!(!e.contains("00000000"), "digits: {e}");
}

#[test]
fn mimic_chain_with_multipliers_1e200_times_1e200_is_refused_in_fk_symbolic_and_jacobian() {
    let model = hostile("mimic_1e200.urdf");
    for cmd in ["fk", "symbolic", "jacobian", "info"] {
        let e = err_alone(fwdkin(&[cmd, &model]));
        assert!(e.contains("mimic_1e200.urdf:"), "{cmd}: {e}");
        assert!(
            e.contains("joint 'm1'") && e.contains("1e200 · 1e200"),
            "{cmd}: {e}"
        );
    }
}

#[test]
fn fk_overflowing_at_run_time_is_an_error_naming_where() {
    let model = hostile("slide_1e308.toml");
    // Finite at q = 0: a pose of 1e308, printed in exponent form.
    let v = json_of(&["fk", &model, "--format", "json"]);
    assert_eq!(matrix(&v["frames"]["tool"])[0][3], 1e308);
    let e = err_alone(fwdkin(&["fk", &model, "--q", "1e308,0"]));
    assert!(
        e.contains("frame 'tool'") && e.contains("not finite"),
        "{e}"
    );
    let e = err_alone(fwdkin(&["jacobian", &model, "--q", "1e308,0"]));
    assert!(e.contains("not finite"), "{e}");
    // A finite Jacobian whose manipulability overflows.
    let e = err_alone(fwdkin(&["jacobian", &model, "--q", "0,0"]));
    assert!(
        e.contains("manipulability") && e.contains("not finite"),
        "{e}"
    );
    let text = ok(fwdkin(&[
        "jacobian", &model, "--q", "0,0", "--task", "position",
    ]));
    assert!(text.contains("1.000000e308"), "{text}");
}

#[test]
fn workspace_of_prismatic_ets_with_limits_near_1e308_is_an_error_not_null_reach_or_planar() {
    let model = hostile("prismatic_1e308.toml");
    let e = err_alone(fwdkin(&["workspace", &model, "--samples", "2000"]));
    assert!(
        e.contains("joint 'q1'") && e.contains("[-1e308, 1e308]"),
        "{e}"
    );
    // Limits ±1e308 are refused at load (their width overflows); ±8e307 load,
    // and the workspace they span is still too large to measure.
    let narrower = std::env::temp_dir().join(format!("fwdkin-8e307-{}.toml", std::process::id()));
    std::fs::write(
        &narrower,
        std::fs::read_to_string(&model)
            .unwrap()
            .replace("[-1e308, 1e308]", "[-8e307, 8e307]"),
    )
    .unwrap();
    let e = err_alone(fwdkin(&[
        "workspace",
        narrower.to_str().unwrap(),
        "--samples",
        "2000",
        "--format",
        "json",
    ]));
    let _ = std::fs::remove_file(&narrower);
    assert!(e.contains("too large to measure"), "{e}");
}

#[test]
fn joint_named_float_x_beside_floating_joint_float_is_an_error() {
    let e = err_alone(fwdkin(&[
        "fk",
        &hostile("float_collision.urdf"),
        "--q",
        "{}",
    ]));
    assert!(
        e.contains("'float/x'") && e.contains("floating joint 'float'"),
        "{e}"
    );
}

#[test]
fn workspace_grid_with_more_joints_than_the_samples_allow_is_an_error() {
    let e = err_alone(fwdkin(&[
        "workspace",
        "builtin:puma560",
        "--method",
        "grid",
        "--samples",
        "10",
    ]));
    assert!(
        e.contains("2^6 = 64 samples") && e.contains("got 10"),
        "{e}"
    );
}

#[test]
fn workspace_range_given_twice_for_one_joint_is_an_error() {
    let e = err_alone(fwdkin(&[
        "workspace",
        "builtin:planar2r",
        "--range",
        "q1=0:1",
        "--range",
        "q1=0:2",
    ]));
    assert!(e.contains("joint 'q1' has two ranges"), "{e}");
}

#[test]
fn warning_prints_1e308_and_1e_minus_320_with_bounded_digits() {
    let out = fwdkin(&["fk", "builtin:planar2r", "--q", "1e308,1e-320"]);
    assert!(out.status.success());
    let stderr = String::from_utf8(out.stderr).unwrap();
    let stdout = String::from_utf8(out.stdout).unwrap();
    assert!(stderr.contains("value 1e308 is outside"), "{stderr}");
    assert!(
        stdout.starts_with("planar2r: q1 = 1e308, q2 = 1e-320"),
        "{stdout}"
    );
    for text in [&stderr, &stdout] {
        assert!(!text.contains("0000000000000000"), "long digits: {text}");
    }
}

#[test]
fn constant_expression_1_over_0_is_rejected_with_file_line_and_column() {
    let e = err_alone(fwdkin(&["fk", &hostile("constant_1_over_0.toml")]));
    assert!(e.contains("constant_1_over_0.toml:5:38:"), "{e}");
    assert!(e.contains("\"1/0\"") && e.contains("inf"), "{e}");
}

#[test]
fn urdf_file_without_the_urdf_extension_is_read_by_its_content() {
    let v = json_of(&[
        "info",
        &hostile("urdf_without_extension"),
        "--format",
        "json",
    ]);
    assert_eq!(v["model"], "axes");
    assert_eq!(v["dof"], 4);
}

#[test]
fn bench_threads_1000000_fails_before_any_work() {
    let start = std::time::Instant::now();
    let e = err_alone(fwdkin(&[
        "bench",
        "builtin:planar2r",
        "--threads",
        "1000000",
    ]));
    // clap's value parser refuses it as a usage error, naming the option.
    assert!(e.contains("'1000000'") && e.contains("'--threads"), "{e}");
    assert!(start.elapsed().as_secs_f64() < 5.0, "{:?}", start.elapsed());
}
