//! The TOML model file: the files in `examples/models/` (one scara-like arm in
//! each description, on the same `[base]`), and one test per kind of bad input.
#![allow(clippy::approx_constant)] // the example models write 1.5708 and 3.14159, not π/2 and π

mod support;

use fwdkin::frontend::model_file::load_str;
use fwdkin::{builtin, Error, Pose};
use support::{assert_pose, Rng};

fn example(name: &str) -> String {
    format!(
        "{}/../../examples/models/{name}",
        env!("CARGO_MANIFEST_DIR")
    )
}

fn load_example(name: &str) -> fwdkin::Model {
    fwdkin::load(&example(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn tool(m: &fwdkin::Model, q: &[f64]) -> Pose {
    m.frame_pose(q, "tool").unwrap()
}

/// The example models' `[base]`: `xyz = [0, 0, 0.5]`, `rpy = [0, 0, 1.5708]`.
fn example_base() -> Pose {
    Pose::trans(0.0, 0.0, 0.5) * Pose::rot_z(1.5708)
}

fn a_std(theta: f64, d: f64, a: f64, alpha: f64) -> Pose {
    Pose::rot_z(theta) * Pose::trans(0.0, 0.0, d) * Pose::trans(a, 0.0, 0.0) * Pose::rot_x(alpha)
}

fn a_mod(theta: f64, d: f64, a: f64, alpha: f64) -> Pose {
    Pose::rot_x(alpha) * Pose::trans(a, 0.0, 0.0) * Pose::rot_z(theta) * Pose::trans(0.0, 0.0, d)
}

#[test]
fn example_dh_and_mdh_tables_load_as_written() {
    for (file, a) in [
        ("dh-columns.toml", a_std as fn(f64, f64, f64, f64) -> Pose),
        ("mdh-columns.toml", a_mod),
    ] {
        let m = load_example(file);
        assert_eq!(m.name(), "scara");
        assert_eq!(m.variable_names(), ["q1", "q2", "q3"]);
        let lim: Vec<_> = m
            .variables()
            .iter()
            .map(|v| v.limits.map(|l| (l.lower, l.upper)))
            .collect();
        assert_eq!(lim, [Some((-2.6, 2.6)), Some((0.0, 0.3)), None]);
        let mut rng = Rng::new(11);
        for _ in 0..20 {
            let q = [
                rng.uniform(-2.6, 2.6),
                rng.uniform(0.0, 0.3),
                rng.uniform(-3.0, 3.0),
            ];
            // Row 2: prismatic, d = q2 + offset 0.1; row 3: flipped, θ = −q3 + 0.5.
            let a1 = a(q[0], 0.0, 1.0, 0.0);
            let a2 = a(0.0, q[1] + 0.1, 0.0, 0.0);
            let a3 = a(-q[2] + 0.5, 0.2, 0.0, 3.14159);
            let b = example_base();
            for (name, want) in [
                ("link0", b),
                ("link1", b * a1),
                ("link2", b * a1 * a2),
                ("link3", b * a1 * a2 * a3),
                ("tool", b * a1 * a2 * a3),
            ] {
                let got = m.frame_pose(&q, name).unwrap();
                assert_pose(&got, &want, 1e-14, &format!("{file} {name}"));
            }
        }
    }
}

#[test]
fn example_poe_is_the_scara_poe_builtin_on_the_base() {
    let m = load_example("poe-scara.toml");
    let b = builtin::load("scara-poe").unwrap();
    assert_eq!(m.variable_names(), ["q1", "q2", "q3", "q4"]);
    assert_eq!(m.variables()[2].limits.unwrap().upper, 0.3);
    let mut rng = Rng::new(12);
    for _ in 0..20 {
        let q = [
            rng.uniform(-2.0, 2.0),
            rng.uniform(-2.0, 2.0),
            rng.uniform(0.0, 0.3),
            rng.uniform(-3.0, 3.0),
        ];
        for f in ["link1", "link2", "link3", "link4", "tool"] {
            let want = example_base() * b.frame_pose(&q, f).unwrap();
            assert_pose(&m.frame_pose(&q, f).unwrap(), &want, 1e-14, f);
        }
    }
}

#[test]
fn example_screw_is_a_planar_2r_arm() {
    let m = load_example("screw-planar2r.toml");
    assert_eq!(m.frames().len(), 2);
    let mut rng = Rng::new(13);
    for _ in 0..20 {
        let q = [rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)];
        // Axis 1 about z through 0, axis 2 about z through (1, 0, 0); M = Trans(2, 0, 0).
        let (t1, t12) = (q[0], q[0] + q[1]);
        let want = example_base()
            * Pose::trans(t1.cos() + t12.cos(), t1.sin() + t12.sin(), 0.0)
            * Pose::rot_z(t12);
        assert_pose(&tool(&m, &q), &want, 1e-14, "screw");
    }
}

#[test]
fn example_ets_with_params_limits_and_matrix_base() {
    let m = load_example("ets-planar2r.toml");
    assert_eq!(m.variable_names(), ["q1", "q2"]);
    assert_eq!(m.variables()[1].limits.unwrap().lower, -2.0);
    assert_eq!(m.params().get("l2"), Some(&0.8));
    let q = [0.3f64, -1.1];
    let (t1, t12) = (q[0], q[0] + q[1]);
    let want =
        Pose::trans(t1.cos() + 0.8 * t12.cos(), t1.sin() + 0.8 * t12.sin(), 0.5) * Pose::rot_z(t12);
    assert_pose(&tool(&m, &q), &want, 1e-15, "ets");
    let link1 = Pose::trans(0.0, 0.0, 0.5) * Pose::rot_z(t1);
    assert_pose(&m.frame_pose(&q, "link1").unwrap(), &link1, 1e-15, "link1");
}

#[test]
fn scara_model_file_equals_the_builtin() {
    let m = load_example("scara.toml");
    let b = builtin::load("scara").unwrap();
    assert_eq!(
        m.variables().iter().map(|v| v.limits).collect::<Vec<_>>(),
        b.variables().iter().map(|v| v.limits).collect::<Vec<_>>()
    );
    let mut rng = Rng::new(14);
    for _ in 0..20 {
        let q = rng.config(&b);
        for f in ["link1", "link2", "link3", "link4", "tool"] {
            assert_pose(
                &m.frame_pose(&q, f).unwrap(),
                &b.frame_pose(&q, f).unwrap(),
                0.0,
                f,
            );
        }
    }
}

#[test]
fn symbolic_lengths_stay_unbound_until_given() {
    let m = load_example("planar2r-symbolic.toml");
    assert_eq!(m.unbound_params(), ["a1", "a2"]);
    let e = m.frame_pose(&[0.0, 0.0], "tool").unwrap_err();
    assert!(matches!(e, Error::Unbound { .. }), "{e}");
    // With values, it is the planar2r built-in, tool frame included.
    let text = std::fs::read_to_string(example("planar2r-symbolic.toml")).unwrap()
        + "\n[params]\na1 = 1\na2 = 1.0\n";
    let m = load_str(&text, "p.toml").unwrap();
    let b = builtin::load("planar2r").unwrap();
    let mut rng = Rng::new(15);
    for _ in 0..20 {
        let q = rng.config(&b);
        assert_pose(&tool(&m, &q), &tool(&b, &q), 1e-15, "planar2r");
    }
}

#[test]
fn expressions_tool_and_frames() {
    let text = r#"
name = "arm"
ets = "Tz(h) Rz(q1) Tx(2*l) Ry(-q2) Tx(l/2)"
limits = [["-pi", "pi"], [-1, 1]]
[params]
l = 0.5
h = "1/4"
[tool]
xyz = [0, 0, "l"]
[[frames]]
name = "camera"
parent = "tool"
rpy = ["pi/2", 0, 0]
[[frames]]
name = "elbow"
parent = "link1"
xyz = [0.1, 0, 0]
"#;
    let m = load_str(text, "arm.toml").unwrap();
    assert_eq!(m.name(), "arm");
    assert_eq!(m.variables()[0].limits.unwrap().upper, std::f64::consts::PI);
    let q = [0.4, 0.7];
    let l1 = Pose::trans(0.0, 0.0, 0.25) * Pose::rot_z(0.4);
    let l2 = l1 * Pose::trans(1.0, 0.0, 0.0) * Pose::rot_y(-0.7);
    let t = l2 * Pose::trans(0.25, 0.0, 0.0) * Pose::trans(0.0, 0.0, 0.5);
    assert_pose(&tool(&m, &q), &t, 1e-15, "tool");
    let cam = t * Pose::rot_x(std::f64::consts::FRAC_PI_2);
    assert_pose(&m.frame_pose(&q, "camera").unwrap(), &cam, 1e-15, "camera");
    let elbow = l1 * Pose::trans(0.1, 0.0, 0.0);
    assert_pose(&m.frame_pose(&q, "elbow").unwrap(), &elbow, 1e-15, "elbow");
    assert!(m.joints()[1].flip, "-q2 is a flipped joint");
    assert_eq!(m.joints()[1].origin.to_string(), "Tx(2.0*l)");
}

#[test]
fn poe_with_tool_offset_names_and_symbolic_offsets() {
    let text = r#"
[poe]
axes = [[0, 0, 1], [0, 1, 0]]
offsets = [[0, 0, "h"], ["l", 0, 0], [0.5, 0, 0]]
types = ["revolute", "continuous"]
names = ["yaw", "pitch"]
limits = [[-1, 1], [-2, 2]]
[params]
h = 0.3
"#;
    let m = load_str(text, "poe.toml").unwrap();
    assert_eq!(m.variable_names(), ["yaw", "pitch"]);
    assert!(
        m.variables()[1].limits.is_none(),
        "continuous joints have no limits"
    );
    assert_eq!(m.unbound_params(), ["l"]);
    let m = load_str(&text.replace("h = 0.3", "h = 0.3\nl = 0.2"), "poe.toml").unwrap();
    let q = [0.5, -0.3];
    let want = Pose::trans(0.0, 0.0, 0.3)
        * Pose::rot_z(0.5)
        * Pose::trans(0.2, 0.0, 0.0)
        * Pose::rot_y(-0.3)
        * Pose::trans(0.5, 0.0, 0.0);
    assert_pose(&tool(&m, &q), &want, 1e-15, "poe tool");
}

#[test]
fn screw_body_form_with_names_and_limits() {
    let text = r#"
[screw]
frame = "body"
axes = [[0,0,1, 0,2,0], [0,0,1, 0,1,0]]    # in the end-effector frame: through (-2, 0, 0) and (-1, 0, 0)
home = [[1,0,0,2],[0,1,0,0],[0,0,1,0],[0,0,0,1]]
names = ["shoulder", "elbow"]
limits = [[-3, 3], [-2, 2]]
"#;
    let m = load_str(text, "s.toml").unwrap();
    assert_eq!(m.variable_names(), ["shoulder", "elbow"]);
    // B_i = Ad(M⁻¹) S_i of `screw-planar2r.toml`'s space-form arm: the same robot.
    let s = load_example("screw-planar2r.toml");
    let q = [0.7, -1.2];
    let want = example_base().inverse() * tool(&s, &q);
    assert_pose(&tool(&m, &q), &want, 1e-14, "body = space");
}

/// The error message of loading `text`.
fn error(text: &str) -> String {
    load_str(text, "bad.toml").unwrap_err().to_string()
}

#[test]
fn toml_syntax_error_names_line_and_column() {
    assert_eq!(
        error("name = \"x\"\n[dh\njoints = 3"),
        "bad.toml:2:4: unclosed table, expected `]`"
    );
}

#[test]
fn unknown_key_is_an_error_at_the_key() {
    let e = error("name = \"x\"\n[dh]\njoints = [ { type = \"revolute\", d = 1, bogus = 2 } ]");
    assert!(
        e.starts_with("bad.toml:3:40: unknown field `bogus`, expected one of `type`"),
        "{e}"
    );
    let e = error("ets = \"Rz(q1)\"\n[base]\nxyzz = [0, 0, 1]");
    assert!(e.starts_with("bad.toml:3:1: unknown field `xyzz`"), "{e}");
}

#[test]
fn wrong_type_is_an_error_at_the_value() {
    assert_eq!(
        error("[dh]\njoints = [ { type = \"revolute\", d = true } ]"),
        "bad.toml:2:37: invalid type: boolean `true`, expected a number or an expression string such as \"pi/2\""
    );
}

#[test]
fn schema_errors_name_line_column_and_what_was_expected() {
    let cases = [
        ("[dh]\njoints = [ { d = 1 } ]", "bad.toml:2:12: missing field `type`"),
        (
            "[dh]\njoints = [ { type = \"revolut\" } ]",
            "bad.toml:2:21: unknown joint type \"revolut\": expected \"revolute\" or \"prismatic\"",
        ),
        ("name = \"x\"", "bad.toml:1:1: no robot described: expected one of [dh], [mdh], [poe], [screw], ets = \"...\" or urdf = \"...\""),
        (
            "ets = \"Rz(q1)\"\n[dh]\njoints = []",
            "bad.toml:2:1: [dh] given as well as ets: a model file describes its robot with exactly one of [dh], [mdh], [poe], [screw], ets = \"...\" or urdf = \"...\"",
        ),
        ("ets = \"Rz(q1)\"\nlimits = [[1, 0]]", "bad.toml:2:11: limits [1, 0]: the lower limit exceeds the upper"),
        (
            "ets = \"Rz(q1)\"\nlimits = [[0, 1], [0, 1]]",
            "bad.toml:2:10: 2 limits given for the 1 joints of the ets string: expected one [lower, upper] per joint",
        ),
        ("ets = \"Rz(q1)\"\nlimits = [[0, 1, 2]]", "bad.toml:2:11: expected limits [lower, upper], got 3 numbers"),
        ("ets = \"Rz(q1)\"\n[base]\nxyz = [0, 0]", "bad.toml:3:7: xyz: expected 3 numbers, got 2"),
        (
            "ets = \"Rz(q1)\"\n[base]\nxyz = [0, 0, 1]\nmatrix = [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]",
            "bad.toml:3:7: give either matrix or xyz/rpy, not both",
        ),
        (
            "ets = \"Rz(q1)\"\n[tool]\nmatrix = [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,2]]",
            "bad.toml:3:10: last row of a homogeneous matrix must be [0, 0, 0, 1], got [0.0, 0.0, 0.0, 2.0]",
        ),
        (
            "ets = \"Rz(q1)\"\n[tool]\nmatrix = [[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]",
            "bad.toml:3:10: rotation part is not orthonormal with det +1 (error 4.0e0)",
        ),
        (
            "ets = \"Rz(q1)\"\n[[frames]]\nname = \"cam\"\nparent = \"link7\"",
            "bad.toml:4:10: frame 'cam': parent 'link7' is neither a frame nor a link of the model (known: link0, link1, tool)",
        ),
        ("ets = \"Rz(q1)\"\n[[frames]]\nname = \"tool\"\nparent = \"link0\"", "bad.toml:3:8: frame 'tool' already exists"),
        ("ets = \"Rz(q1)\"\n[params]\n\"l 1\" = 2", "bad.toml:3:1: parameter name 'l 1': expected a name of letters, digits and _ (not pi)"),
        (
            "[dh]\njoints = [ { type = \"revolute\", offset = \"k\" } ]",
            "bad.toml:2:42: offset must be a number, but parameter 'k' has no value in [params]",
        ),
        ("limits = [[0, 1]]\n[dh]\njoints = []", "bad.toml:1:10: top-level limits belong to an ets string; for [dh] and [mdh] give limits in each joint, for [poe] and [screw] in their table"),
        ("[poe]\naxes = [[0, 0, 1]]\noffsets = [[0, 0, 1, 2]]\ntypes = [\"revolute\"]", "bad.toml:3:12: expected 3 numbers, got 4"),
        ("[poe]\naxes = [[0, 0, 1]]\noffsets = []\ntypes = [\"revolute\"]", "bad.toml:3:11: 0 offsets for 1 axes: expected 1 (p_01 … p_{n-1,n}) or 2 (with the tool offset p_ne)"),
        ("[poe]\naxes = [[0, 0, 1]]\noffsets = [[0, 0, 0]]\ntypes = [\"fixed\"]", "bad.toml:4:10: unknown joint type \"fixed\": expected \"revolute\", \"continuous\" or \"prismatic\""),
        ("[poe]\naxes = [[0, 0, 1]]\noffsets = [[0, 0, 0]]\ntypes = [\"revolute\"]\nnames = []", "bad.toml:5:9: 0 names given for the 1 joints of [poe]"),
        ("[poe]\naxes = [[0, 0, 2]]\noffsets = [[0, 0, 0]]\ntypes = [\"revolute\"]", "bad.toml:2:9: axis h_1 [0.0, 0.0, 2.0] has length 2, not 1 (give a unit vector)"),
        ("[screw]\nframe = \"world\"\naxes = []\nhome = [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]", "bad.toml:2:9: unknown screw frame \"world\": expected \"space\" or \"body\""),
        ("[screw]\nframe = \"space\"\naxes = [[0, 0, 1]]\nhome = [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]", "bad.toml:3:9: screw axis 1: expected 6 numbers (wx, wy, wz, vx, vy, vz), got 3"),
        ("[screw]\nframe = \"space\"\naxes = [[0,0,2, 0,0,0]]\nhome = [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]", "bad.toml:3:9: screw axis 1 [0.0, 0.0, 2.0, 0.0, 0.0, 0.0]: |ω| = 2; a revolute or screw joint needs |ω| = 1, a prismatic one ω = 0"),
        ("[screw]\nframe = \"space\"\naxes = [[0,0,0, 0,0,0.5]]\nhome = [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]", "bad.toml:3:9: screw axis 1 [0.0, 0.0, 0.0, 0.0, 0.0, 0.5]: a prismatic axis (ω = 0) needs |v| = 1, got |v| = 0.5"),
    ];
    for (text, want) in cases {
        assert_eq!(error(text), want, "for:\n{text}");
    }
}

#[test]
fn duplicate_joint_names_are_located() {
    let cases = [
        (
            "[dh]\njoints = [\n { type = \"revolute\" },\n { type = \"revolute\", name = \"q1\" },\n]",
            "bad.toml:4:30: duplicate joint name 'q1'",
        ),
        (
            "[poe]\naxes = [[0, 0, 1], [0, 0, 1]]\noffsets = [[0, 0, 0], [0, 0, 0]]\ntypes = [\"revolute\", \"revolute\"]\nnames = [\"a\", \"a\"]",
            "bad.toml:5:15: duplicate joint name 'a'",
        ),
    ];
    for (text, want) in cases {
        assert_eq!(error(text), want, "for:\n{text}");
    }
}

#[test]
fn zero_axis_is_an_error() {
    assert_eq!(
        error("[poe]\naxes = [[0, 0, 0]]\noffsets = [[0, 0, 1]]\ntypes = [\"revolute\"]"),
        "bad.toml:2:9: axis h_1 is a zero axis"
    );
    assert_eq!(
        error("[screw]\nframe = \"space\"\naxes = [[0,0,0, 0,0,0]]\nhome = [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]"),
        "bad.toml:3:9: screw axis 1 is a zero axis"
    );
}

#[test]
fn non_finite_numbers_are_errors() {
    assert_eq!(
        error("[poe]\naxes = [[0, 0, nan]]\noffsets = [[0, 0, 1]]\ntypes = [\"revolute\"]"),
        "bad.toml:2:9: axis h_1 [0.0, 0.0, NaN] is not finite"
    );
    assert_eq!(
        error("ets = \"Rz(q1)\"\n[base]\nxyz = [0, 0, inf]"),
        "bad.toml:3:14: inf is not a finite number"
    );
    assert_eq!(
        error("[dh]\njoints = [ { type = \"revolute\", a = -inf } ]"),
        "bad.toml:2:37: -inf is not a finite number"
    );
    assert_eq!(
        error("ets = \"Rz(q1) Tx(1/0)\""),
        "bad.toml:1:19: in ETS string: this operation on constants gives inf, not a finite number"
    );
}

#[test]
fn ets_unknown_token_is_located_in_the_file() {
    assert_eq!(
        error("name = \"x\"\nets = \"Rz(q1) Foo(1)\""),
        "bad.toml:2:15: in ETS string: unknown token 'Foo': expected Rx, Ry, Rz, Tx, Ty or Tz"
    );
    // A literal string ('...') is located the same way.
    assert_eq!(
        error("ets = 'Rz(q1)  Tx(l1 +)'"),
        "bad.toml:1:23: in ETS string: unexpected end: expected a number, a parameter name, pi or '('"
    );
    // With an escape in the string, the location falls back to the string's start.
    let e = error("ets = \"Rz(q1)\\tQx(1)\"");
    assert_eq!(
        e,
        "bad.toml:1:7: in ETS string: unknown token 'Qx': expected Rx, Ry, Rz, Tx, Ty or Tz"
    );
}

#[test]
fn expression_error_is_located_inside_the_string() {
    assert_eq!(
        error("[dh]\njoints = [ { type = \"revolute\", d = \"1 + * 2\" } ]"),
        "bad.toml:2:42: in expression \"1 + * 2\": unexpected '*': expected a number, a parameter name, pi or '('"
    );
}

#[test]
fn unreadable_file_is_an_io_error() {
    let e = fwdkin::load("/nonexistent/arm.toml")
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("cannot read /nonexistent/arm.toml: "), "{e}");
}

#[test]
fn urdf_wrapper_adds_base_tool_and_frames() {
    let dir = std::env::temp_dir().join(format!("fwdkin-urdf-wrapper-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("arm.urdf"),
        r#"<robot name="two">
  <link name="base"/><link name="upper"/><link name="fore"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/><origin xyz="0 0 0.3"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="upper"/><child link="fore"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
  </joint>
</robot>"#,
    )
    .unwrap();
    let toml = dir.join("arm.toml");
    std::fs::write(
        &toml,
        r#"name = "wrapped"
urdf = "arm.urdf"
[base]
xyz = [0, 0, 1]
[tool]
xyz = [0.5, 0, 0]
[[frames]]
name = "camera"
parent = "upper"
rpy = [0, 0, "pi/2"]
"#,
    )
    .unwrap();
    let m = fwdkin::load(toml.to_str().unwrap()).unwrap();
    assert_eq!(m.name(), "wrapped");
    let q = [0.3, -0.8];
    let upper = Pose::trans(0.0, 0.0, 1.3) * Pose::rot_z(0.3);
    let fore = upper * Pose::trans(1.0, 0.0, 0.0) * Pose::rot_z(-0.8);
    assert_pose(
        &tool(&m, &q),
        &(fore * Pose::trans(0.5, 0.0, 0.0)),
        1e-15,
        "tool",
    );
    let cam = upper * Pose::rot_z(std::f64::consts::FRAC_PI_2);
    assert_pose(&m.frame_pose(&q, "camera").unwrap(), &cam, 1e-15, "camera");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn params_may_use_each_other_in_any_order() {
    let m = load_str(
        "ets = \"Tx(a) Rz(q1) Tx(b)\"\n[params]\na = \"2*b + c\"\nb = \"c/2\"\nc = 0.5\n",
        "p.toml",
    )
    .unwrap();
    assert_eq!(m.params().get("a"), Some(&1.0));
    assert_eq!(m.params().get("b"), Some(&0.25));
    assert_eq!(
        error("ets = \"Rz(q1)\"\n[params]\na = \"b + 1\"\nb = \"2*a\"\n"),
        "bad.toml:3:5: parameter a uses parameter 'b', which depends on it in turn (a cycle)"
    );
    assert_eq!(
        error("ets = \"Rz(q1)\"\n[params]\na = \"x + 1\"\n"),
        "bad.toml:3:5: parameter a uses parameter 'x', which has no value in [params]"
    );
    assert_eq!(
        error("ets = \"Rz(q1)\"\n[params]\na = \"1/0\"\n"),
        "bad.toml:3:7: in expression \"1/0\": this operation on constants gives inf, not a finite number"
    );
    assert_eq!(
        error("ets = \"Rz(q1)\"\n[params]\na = \"b*b\"\nb = 1e200\n"),
        "bad.toml:3:5: parameter a evaluates to inf, not a finite number"
    );
}

#[test]
fn urdf_wrapper_tool_needs_one_leaf_link() {
    // The panda's hand branches into two fingers: [tool] cannot pick one.
    let urdf = support::data("robots/panda.urdf");
    let text = format!("urdf = {urdf:?}\n[tool]\nxyz = [0, 0, 0.1]\n");
    let e = load_str(&text, "panda.toml").unwrap_err().to_string();
    assert!(
        e.starts_with("panda.toml:2:1: [tool] needs one end link, but the URDF has"),
        "{e}"
    );
    let text = format!("urdf = {urdf:?}\n[[frames]]\nname = \"tool\"\nparent = \"panda_hand\"\nxyz = [0, 0, 0.1]\n");
    let m = load_str(&text, "panda.toml").unwrap();
    assert!(m.frame_id("tool").is_ok());
}

#[test]
fn mangled_model_files_give_errors_not_panics() {
    let sources: Vec<String> = [
        "dh-columns.toml",
        "poe-scara.toml",
        "screw-planar2r.toml",
        "ets-planar2r.toml",
        "scara.toml",
    ]
    .iter()
    .map(|f| std::fs::read_to_string(example(f)).unwrap())
    .collect();
    let junk = [
        '"', '\'', '[', ']', '{', '}', '=', ',', '(', ')', '-', '*', 'q', '9', '.', 'e', '\n', ' ',
        'é', '#',
    ];
    let mut rng = Rng::new(99);
    for i in 0..3000 {
        let src = &sources[i % sources.len()];
        let mut chars: Vec<char> = src.chars().collect();
        for _ in 0..1 + (rng.next_f64() * 3.0) as usize {
            if chars.is_empty() {
                break;
            }
            let at = (rng.next_f64() * chars.len() as f64) as usize;
            match (rng.next_f64() * 3.0) as usize {
                0 => {
                    chars.remove(at.min(chars.len() - 1));
                }
                1 => chars.insert(at, junk[(rng.next_f64() * junk.len() as f64) as usize]),
                _ => chars.truncate(at),
            }
        }
        let text: String = chars.into_iter().collect();
        if let Ok(m) = load_str(&text, "m.toml") {
            // Whatever loads, computes finite poses (or reports unbound parameters).
            let q = vec![0.1; m.dof()];
            if let Ok(p) = m.frame_pose(&q, "tool") {
                assert!(p.is_finite(), "{text}");
            }
        }
    }
}

#[test]
fn random_ets_strings_give_errors_not_panics() {
    let pieces = [
        "Rz(", "Tx(", "Ry", "q1", "q2", "-q3", ")", " ", "*", "pi", "/", "2", ".5", "1e", "-", "+",
        "(", "l1", "é", "Qz",
    ];
    let mut rng = Rng::new(7);
    for _ in 0..20000 {
        let n = 1 + (rng.next_f64() * 8.0) as usize;
        let s: String = (0..n)
            .map(|_| pieces[(rng.next_f64() * pieces.len() as f64) as usize])
            .collect();
        match fwdkin::frontend::ets::parse(&s) {
            Ok(_) => {}
            Err((at, m)) => assert!(at <= s.len() && !m.is_empty(), "{s}"),
        }
        let _ = fwdkin::expr::Expr::parse(&s);
    }
}

/// Regression: `with_base` and `with_frame` changed the model after its FK plan
/// was compiled, and FK ignored the new base (the URDF wrapper's tool was 1 m low).
#[test]
fn with_base_and_with_frame_recompile_the_fk_plan() {
    use fwdkin::elementary::ConstTransform;
    let b = builtin::load("planar2r").unwrap();
    let lift = ConstTransform::from_pose(Pose::trans(0.0, 0.0, 1.0));
    let m = b
        .clone()
        .with_base(&lift)
        .with_frame("tcp", "tool", lift.clone())
        .unwrap();
    let q = [0.4, -0.2];
    let mut data = m.data();
    m.forward_kinematics(&q, &mut data).unwrap();
    let want = Pose::trans(0.0, 0.0, 1.0) * tool(&b, &q);
    assert_pose(
        &data.o_m_frame[m.frame_id("tool").unwrap().index()],
        &want,
        1e-15,
        "tool",
    );
    let tcp = want * Pose::trans(0.0, 0.0, 1.0);
    assert_pose(
        &data.o_m_frame[m.frame_id("tcp").unwrap().index()],
        &tcp,
        1e-15,
        "tcp",
    );
    assert_pose(
        &m.frame_pose(&q, "tcp").unwrap(),
        &tcp,
        1e-15,
        "tcp by name",
    );
}

/// A URDF wrapped by a model file gave its loader warnings (a revolute joint
/// without `<limit>`) to nobody: they were dropped on the TOML path.
#[test]
fn urdf_wrapper_passes_on_the_urdf_warnings() {
    let dir = std::env::temp_dir().join(format!("fwdkin-urdf-warn-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("arm.urdf"),
        r#"<robot name="one">
  <link name="base"/><link name="upper"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/><axis xyz="0 0 1"/>
  </joint>
</robot>"#,
    )
    .unwrap();
    let toml = dir.join("arm.toml");
    std::fs::write(&toml, "urdf = \"arm.urdf\"\n").unwrap();
    let model = fwdkin::load(toml.to_str().unwrap()).unwrap();
    let warnings: Vec<String> = model
        .diagnostics()
        .iter()
        .map(ToString::to_string)
        .collect();
    std::fs::remove_dir_all(&dir).ok();
    assert_eq!(model.dof(), 1);
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(
        warnings[0].contains("arm.urdf:3:") && warnings[0].contains("shoulder"),
        "{}",
        warnings[0]
    );
}

/// `bad.toml:LINE:COL` of the first `needle` in `text` (counted here, not by fwdkin).
fn at(text: &str, needle: &str) -> String {
    let i = text
        .find(needle)
        .unwrap_or_else(|| panic!("{needle} not in {text}"));
    let before = &text[..i];
    let line = before.matches('\n').count() + 1;
    let column = before.len() - before.rfind('\n').map_or(0, |n| n + 1) + 1;
    format!("bad.toml:{line}:{column}")
}

/// The model error of loading `text`, checked to be the builder's `Error::Model`.
fn builder_error(text: &str) -> (fwdkin::error::ModelError, String) {
    match load_str(text, "bad.toml").unwrap_err() {
        e @ Error::Model {
            location: Some(_), ..
        } => {
            let Error::Model { error, .. } = &e else {
                unreachable!()
            };
            ((**error).clone(), e.to_string())
        }
        other => panic!("not a located model error: {other:?}"),
    }
}

#[test]
fn builder_duplicate_joint_is_at_the_second_name() {
    let text = "[poe]\naxes = [[0, 0, 1], [0, 0, 1]]\noffsets = [[0, 0, 0], [0, 0, 0]]\ntypes = [\"revolute\", \"revolute\"]\nnames = [\"a\", \"b\"]\n[[frames]]\nname = \"x\"\nparent = \"tool\"\n";
    // Default names clash too: row 2 is called q1, row 1 is q1 by default.
    let text2 =
        "[dh]\njoints = [\n { type = \"revolute\" },\n { type = \"revolute\", name = \"q1\" },\n]";
    assert!(load_str(text, "bad.toml").is_ok());
    let (e, msg) = builder_error(text2);
    assert!(
        matches!(e, fwdkin::error::ModelError::DuplicateJoint { ref name, first: 0, second: 1 } if name == "q1"),
        "{e:?}"
    );
    assert_eq!(
        msg,
        format!("{}: duplicate joint name 'q1'", at(text2, "\"q1\""))
    );
}

#[test]
fn builder_limits_too_wide_are_at_the_limits_entry_in_dh_poe_and_ets() {
    let dh = "[dh]\njoints = [\n { type = \"revolute\" },\n { type = \"prismatic\", limits = [-1e308, 1e308] },\n]";
    let poe = "[poe]\naxes = [[0, 0, 1]]\noffsets = [[0, 0, 0]]\ntypes = [\"prismatic\"]\nlimits = [[-1e308, 1e308]]";
    let ets = "ets = \"Tx(q2) Rz(q1)\"\nlimits = [[-1, 1], [-1e308, 1e308]]";
    for (text, joint) in [(dh, "q2"), (poe, "q1"), (ets, "q2")] {
        let (e, msg) = builder_error(text);
        assert!(
            matches!(e, fwdkin::error::ModelError::LimitsTooWide { ref joint, .. } if joint.name == *joint.name),
            "{e:?}"
        );
        assert_eq!(
            msg,
            format!(
                "{}: joint '{joint}': limits [-1e308, 1e308] are wider than the range of f64 (upper − lower overflows); give a narrower range",
                at(text, "[-1e308")
            ),
            "{text}"
        );
    }
}

#[test]
fn builder_reach_overflow_is_at_the_joint_entry() {
    // Two origins of 1e308 in a row: the second joint's link leaves f64.
    let dh = "[dh]\njoints = [\n { type = \"revolute\", d = 1e308 },\n { type = \"revolute\", d = 1e308 },\n]";
    let (e, msg) = builder_error(dh);
    assert!(
        matches!(e, fwdkin::error::ModelError::ReachOverflow { ref joint, .. } if joint.name == "q2"),
        "{e:?}"
    );
    assert!(
        msg.starts_with(&format!(
            "{}: joint 'q2': its origin (1e308 m",
            at(dh, "{ type = \"revolute\", d = 1e308 },\n]")
        )),
        "{msg}"
    );
    // In an ETS string, at the joint's term.
    let ets = "ets = \"Tx(1e308) Rz(q1) Tx(1e308) Rz(q2)\"";
    let (e, msg) = builder_error(ets);
    assert!(
        matches!(e, fwdkin::error::ModelError::ReachOverflow { ref joint, .. } if joint.name == "q2"),
        "{e:?}"
    );
    assert!(
        msg.starts_with(&format!("{}: joint 'q2'", at(ets, "Rz(q2)"))),
        "{msg}"
    );
}

#[test]
fn builder_frame_reach_overflow_is_at_the_dh_row_of_the_frame() {
    // Standard DH: frame link2 sits a = 1e308 past link1, itself 1e308 out.
    let text = "[dh]\njoints = [\n { type = \"revolute\", a = 1e308 },\n { type = \"revolute\", a = 1e308 },\n]";
    let (e, msg) = builder_error(text);
    assert!(
        matches!(e, fwdkin::error::ModelError::FrameReachOverflow { ref frame } if frame == "link2"),
        "{e:?}"
    );
    assert_eq!(
        msg,
        format!(
            "{}: frame 'link2': its placement puts it out of the range of f64",
            at(text, "{ type = \"revolute\", a = 1e308 },\n]")
        )
    );
}

#[test]
fn builder_not_finite_tool_is_at_the_description_or_the_tool_table() {
    // l·l = 1e400 is known only with the parameter's value.
    let ets = "ets = \"Rz(q1) Tx(l*l)\"\n[params]\nl = 1e200";
    let (e, msg) = builder_error(ets);
    assert!(
        matches!(e, fwdkin::error::ModelError::NotFinite { subject: fwdkin::error::Subject::Frame(ref f), .. } if f == "tool"),
        "{e:?}"
    );
    assert_eq!(
        msg,
        format!("{}: frame 'tool': placement is not finite", at(ets, "\"Rz"))
    );
    // A joint's origin: at the joint's term.
    let ets = "ets = \"Tx(l*l) Rz(q1)\"\n[params]\nl = 1e200";
    let (e, msg) = builder_error(ets);
    assert!(
        matches!(e, fwdkin::error::ModelError::NotFinite { subject: fwdkin::error::Subject::Joint(ref j), .. } if j.name == "q1"),
        "{e:?}"
    );
    assert!(
        msg.starts_with(&format!("{}: joint 'q1': ", at(ets, "Rz(q1)"))),
        "{msg}"
    );
    // The tool of a POE chain whose tool offset overflows with [tool]: at [tool].
    let poe = "[poe]\naxes = [[0, 0, 1]]\noffsets = [[0, 0, 0], [1e308, 0, 0]]\ntypes = [\"revolute\"]\n[tool]\nxyz = [1e308, 0, 0]";
    let (e, msg) = builder_error(poe);
    assert!(
        matches!(
            e,
            fwdkin::error::ModelError::NotFinite { .. }
                | fwdkin::error::ModelError::FrameReachOverflow { .. }
        ),
        "{e:?}"
    );
    assert!(
        msg.starts_with(&format!("{}: frame 'tool'", at(poe, "[tool]"))),
        "{msg}"
    );
}

#[test]
fn frame_on_a_frame_whose_composed_placement_overflows_is_refused_at_its_entry() {
    let text = "ets = \"Rz(q1)\"\n[tool]\nxyz = [1e308, 0, 0]\n[[frames]]\nname = \"f\"\nparent = \"tool\"\nxyz = [1e308, 0, 0]";
    let (e, msg) = builder_error(text);
    assert!(
        matches!(e, fwdkin::error::ModelError::NotFinite { subject: fwdkin::error::Subject::Frame(ref f), .. } if f == "f"),
        "{e:?}"
    );
    assert!(
        msg.starts_with(&format!("{}: frame 'f': ", at(text, "[[frames]]"))),
        "{msg}"
    );
}

/// A model file with seven problems of five kinds.
const MANY_PROBLEMS: &str = r#"[params]
l1 = "0/0"
l2 = "l3 + 1"
[dh]
joints = [
  { type = "revolute", a = "l1", limits = [1, -1] },
  { type = "revolute", a = 0.5, name = "elbow" },
  { type = "screw" },
  { type = "prismatic", name = "elbow", limits = [-1e308, 1e308] },
]
"#;

#[test]
fn check_lists_every_problem_of_a_model_file_each_located() {
    let problems = fwdkin::frontend::model_file::check_str(MANY_PROBLEMS, "bad.toml");
    let lines: Vec<String> = problems.iter().map(|p| p.to_string()).collect();
    let t = MANY_PROBLEMS;
    let want = [
        format!("{}: error: in expression \"0/0\": this operation on constants gives NaN, not a finite number", at(t, "/0\"")),
        format!("{}: error: parameter l2 uses parameter 'l3', which has no value in [params]", at(t, "\"l3")),
        format!("{}: error: limits [1, -1]: the lower limit exceeds the upper", at(t, "[1, -1]")),
        format!("{}: error: unknown joint type \"screw\": expected \"revolute\" or \"prismatic\"", at(t, "\"screw\"")),
        format!("{}: error: duplicate joint name 'elbow'", at(t, "\"elbow\", limits")),
        format!("{}: error: joint 'elbow': limits [-1e308, 1e308] are wider than the range of f64 (upper − lower overflows); give a narrower range", at(t, "[-1e308")),
    ];
    assert_eq!(lines, want);
    // Loading stops at the first and says how many more there are.
    let e = load_str(MANY_PROBLEMS, "bad.toml").unwrap_err().to_string();
    assert_eq!(
        e,
        format!(
            "{} (and 5 more errors: `fwdkin check` lists them all)",
            &want[0].replacen(": error", "", 1)
        )
    );
    // A file without problems has none; one with a single error says no more.
    assert!(fwdkin::frontend::model_file::check_str("ets = \"Rz(q1)\"", "ok.toml").is_empty());
    assert!(!error("ets = \"Rz(q1)\"\nlimits = [[1, 0]]").contains("more error"));
}

#[test]
fn check_of_a_model_file_lists_every_bad_frame() {
    let text = "ets = \"Rz(q1)\"\n[[frames]]\nname = \"a\"\nparent = \"lnk1\"\n[[frames]]\nname = \"b\"\nparent = \"link1\"\nxyz = [0, nan, 0]\n[[frames]]\nname = \"tool\"\nparent = \"link1\"\n";
    let problems = fwdkin::frontend::model_file::check_str(text, "bad.toml");
    let lines: Vec<String> = problems.iter().map(|p| p.to_string()).collect();
    assert_eq!(lines.len(), 3, "{lines:#?}");
    assert!(
        lines[0].starts_with(&format!(
            "{}: error: frame 'a': parent 'lnk1'",
            at(text, "\"lnk1\"")
        )),
        "{lines:#?}"
    );
    assert!(
        lines[1].starts_with(&format!(
            "{}: error: NaN is not a finite number",
            at(text, "nan")
        )),
        "{lines:#?}"
    );
    assert_eq!(
        lines[2],
        format!(
            "{}: error: frame 'tool' already exists",
            at(text, "\"tool\"")
        )
    );
}

#[test]
fn check_goes_on_past_an_ets_string_that_does_not_parse() {
    let text = "ets = \"Rz(q1) Tq(0.5)\"\nlimits = [[1, -1]]\n[[frames]]\nname = \"cam\"\nparent = \"link1\"\nxyz = [0, nan, 0]\n";
    let problems = fwdkin::frontend::model_file::check_str(text, "bad.toml");
    let lines: Vec<String> = problems.iter().map(|p| p.to_string()).collect();
    assert_eq!(lines.len(), 3, "{lines:#?}");
    assert!(
        lines[0].starts_with(&format!("{}: error: in ETS string: ", at(text, "Tq"))),
        "{lines:#?}"
    );
    assert_eq!(
        lines[1],
        format!(
            "{}: error: limits [1, -1]: the lower limit exceeds the upper",
            at(text, "[1, -1]")
        )
    );
    assert!(
        lines[2].starts_with(&format!("{}: error: ", at(text, "nan"))),
        "{lines:#?}"
    );
    // Loading still stops at the string, and counts the rest.
    let e = load_str(text, "bad.toml").unwrap_err().to_string();
    assert!(e.ends_with("(and 2 more errors: `fwdkin check` lists them all)"), "{e}");
}
