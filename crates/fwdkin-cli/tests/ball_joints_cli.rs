//! `fwdkin info` and `fwdkin analyze` on models with ball and free joints,
//! and `analyze`'s bounds.

mod support;

use support::{err_alone, fwdkin, json_of, ok, test_data};

#[test]
fn info_shows_the_q_layout_of_ball_and_free_joints() {
    let path = test_data("mjcf/humanoid_ball.xml");
    let t = ok(fwdkin(&["info", &path]));
    assert!(
        t.contains("degrees of mobility: 14 (6 joints, 7 links); q has 17 entries"),
        "{t}"
    );
    assert!(t.contains("  root      free      q[0..7]    0..6\n"), "{t}");
    assert!(t.contains("  shoulder  ball      q[7..11]   6..9\n"), "{t}");
    assert!(t.contains("  elbow     revolute  q[11]      9\n"), "{t}");
    assert!(t.contains("4   root/qw      free (quaternion)"), "{t}");
    assert!(
        t.contains("frame aliases: 9 frames also answer to body:NAME, site:NAME or camera:NAME\n"),
        "{t}"
    );
    let j = json_of(&["info", &path, "--format", "json"]);
    assert_eq!((j["nq"].as_u64(), j["nv"].as_u64()), (Some(17), Some(14)));
    assert_eq!(j["q_layout"][1]["joint"], "shoulder");
    assert_eq!(j["q_layout"][1]["q"], serde_json::json!([7, 11]));
    assert_eq!(j["q_layout"][1]["v"], serde_json::json!([6, 9]));
}

#[test]
fn info_lists_keyframes_and_equalities() {
    let t = ok(fwdkin(&["info", &test_data("mjcf/go1.xml")]));
    assert!(
        t.contains("named configurations (MJCF keyframes; use their q with --q):\n  home: 0 0 0.27 1 0 0 0 0 0.9 -1.8"),
        "{t}"
    );
}

#[test]
fn analyze_counts_velocity_dof_of_a_ball_joint_model() {
    let path = test_data("mjcf/humanoid_ball.xml");
    let j = json_of(&["analyze", &path, "--frame", "hand", "--format", "json"]);
    assert_eq!(j["n"], 10);
    assert_eq!(j["jacobian_rank"], 6);
}

#[test]
fn analyze_samples_1000000000_is_a_one_line_error_saying_the_limit() {
    // `fwdkin analyze MODEL --samples 1000000000` once aborted at 3 GB.
    let e = err_alone(fwdkin(&[
        "analyze",
        "builtin:puma560",
        "--samples",
        "1000000000",
    ]));
    assert!(e.contains("at most 1000000"), "{e}");
}
