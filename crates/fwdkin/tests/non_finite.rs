//! At the library's API: a result that is not finite is an
//! `Error::NotFinite` naming where it overflowed, in fk, batch, Jacobian,
//! workspace and symbolic evaluation; loading refuses constants whose
//! composition cannot be finite; generated variable names never collide.

use fwdkin::elementary::ConstTransform;
use fwdkin::model::{JointSpec, JointType, ModelBuilder};
use fwdkin::{Error, Pose};

fn data(rel: &str) -> String {
    format!("{}/tests/data/hostile/{rel}", env!("CARGO_MANIFEST_DIR"))
}

/// base → j1 (revolute z) → m0 (mimics j1 ×a) → m1 (mimics m0 ×b, offset 0.5).
fn mimic_chain(a: f64, b: f64) -> Result<fwdkin::Model, Error> {
    let mut builder = ModelBuilder::new("mimic");
    for l in ["base", "l1", "l2", "tool"] {
        builder.add_named_link(l);
    }
    let rev = |name: &str, parent: &str, child: &str| {
        JointSpec::of_type(name, JointType::Revolute)
            .between(parent, child)
            .origin(ConstTransform::identity())
            .axis([0.0, 0.0, 1.0])
    };
    builder.add_joint(rev("j1", "base", "l1"));
    let mut m0 = rev("m0", "l1", "l2");
    m0.mimic = Some(("j1".into(), a, 0.0));
    builder.add_joint(m0);
    let mut m1 = rev("m1", "l2", "tool");
    m1.mimic = Some(("m0".into(), b, 0.5));
    builder.add_joint(m1);
    builder.build()
}

#[test]
fn mimic_multipliers_1e200_times_1e200_are_refused_at_load() {
    let e = mimic_chain(1e200, 1e200).unwrap_err();
    assert!(
        matches!(&e, Error::Model { error, .. }
            if matches!(**error, fwdkin::error::ModelError::MimicOverflow { .. })),
        "{e:?}"
    );
    let text = e.to_string();
    assert!(
        text.contains("joint 'm1'") && text.contains("m1 → m0 → j1"),
        "{text}"
    );
}

#[test]
fn mimic_chain_with_a_finite_product_keeps_the_exact_pose_rz_half() {
    // 1e100 · 1e100 = 1e200 is an f64: at q = 0 the pose is exactly Rz(0.5).
    let m = mimic_chain(1e100, 1e100).unwrap();
    let tool = m.frame_id("tool").unwrap();
    let pose = m.frame_pose(&[0.0], tool).unwrap();
    let want = Pose::rot_axis([0.0, 0.0, 1.0], 0.5);
    assert!(pose.max_abs_diff(&want) < 1e-15, "{pose:?}");
    // At q = 1 the value 1e200 rad still has a sine: finite, no error.
    assert!(m.frame_pose(&[1.0], tool).unwrap().is_finite());
}

#[test]
fn two_origins_of_1e308_in_a_row_are_refused_at_load_naming_the_joint() {
    let e = fwdkin::load(&data("origins_1e308.urdf")).unwrap_err();
    let text = e.to_string();
    assert!(text.contains("joint 'j2'"), "{text}");
    assert!(text.contains("origins_1e308.urdf:"), "{text}");
}

#[test]
fn floating_joint_variable_float_x_colliding_with_a_joint_float_x_is_refused() {
    let e = fwdkin::load(&data("float_collision.urdf")).unwrap_err();
    let text = e.to_string();
    assert!(
        text.contains("'float/x'") && text.contains("floating joint 'float'"),
        "{text}"
    );
}

fn slide() -> fwdkin::Model {
    fwdkin::load(&data("slide_1e308.toml")).unwrap()
}

#[test]
fn fk_overflow_at_run_time_is_not_finite_error_in_every_checked_path() {
    let m = slide();
    let q = [1e308, 0.0];
    let mut d = m.data();
    for e in [
        m.forward_kinematics(&q, &mut d).unwrap_err(),
        m.forward_kinematics_reference(&q, &mut d).unwrap_err(),
        m.frame_pose(&q, "tool").unwrap_err(),
        m.jacobian(
            &q,
            m.frame_id("tool").unwrap(),
            fwdkin::jacobian::Reference::WorldAligned,
        )
        .unwrap_err(),
    ] {
        assert!(matches!(e, Error::NotFinite { .. }), "{e:?}");
        assert!(e.to_string().contains("'tool'"), "{e}");
    }
    // The unchecked path stays unchecked (and fast): it computes what it computes.
    m.forward_kinematics_unchecked(&q, &mut d);
}

#[test]
fn link_pose_overflow_names_the_joint_and_its_value() {
    // Two prismatic joints of 1e308 each: finite constants, overflowing sum.
    let m = fwdkin::frontend::ets::EtsChain::parse("two", "Tx(q1) Tx(q2)")
        .unwrap()
        .to_model()
        .unwrap();
    let mut d = m.data();
    let e = m.forward_kinematics(&[1e308, 1e308], &mut d).unwrap_err();
    let text = e.to_string();
    assert!(
        text.contains("joint 'q2'") && text.contains("value 1e308"),
        "{text}"
    );
}

#[test]
fn batch_positions_overflow_names_the_configuration() {
    let m = slide();
    let tool = m.frame_id("tool").unwrap();
    let qs = fwdkin::batch::to_soa(&m, &[vec![0.0, 0.0], vec![1e308, 0.0]]).unwrap();
    let mut out = vec![[0.0; 3]; 2];
    let e = fwdkin::batch::positions(&m, tool, &qs, &mut out).unwrap_err();
    let text = e.to_string();
    assert!(text.contains("configuration 2"), "{text}");
    let mut poses = vec![Pose::IDENTITY; 2];
    let e = fwdkin::batch::fk_batch(&m, &[tool], &qs, &mut poses).unwrap_err();
    assert!(matches!(e, Error::NotFinite { .. }), "{e:?}");
    // Finite configurations pass, with the real value.
    let qs = fwdkin::batch::to_soa(&m, &[vec![0.0, 0.0]]).unwrap();
    fwdkin::batch::positions(&m, tool, &qs, &mut out[..1]).unwrap();
    assert_eq!(out[0], [1e308, 0.0, 0.0]);
}

#[test]
fn symbolic_evaluation_that_overflows_is_an_error() {
    let m = slide();
    let fk = fwdkin::symbolic::forward_kinematics(&m, "tool", &Default::default()).unwrap();
    let params = fwdkin::expr::Params::new();
    let e = fk.eval(&[1e308, 0.0], &params).unwrap_err();
    assert!(matches!(e, Error::NotFinite { .. }), "{e:?}");
    let e = fk.eval_jacobian(&[0.0, 0.0], &params);
    // ∂y/∂q2 = 1e308 is finite: the Jacobian evaluates.
    assert_eq!(e.unwrap()[1][1], 1e308);
}

#[test]
fn workspace_whose_extent_overflows_is_an_error_not_a_planar_nan() {
    // Limits ±1e308 are refused at load: their width overflows.
    let e = fwdkin::load(&data("prismatic_1e308.toml")).unwrap_err();
    assert!(
        e.to_string()
            .contains("joint 'q1': limits [-1e308, 1e308] are wider than the range of f64"),
        "{e}"
    );
    // ±8e307 load, and the workspace they span overflows when measured.
    let text = std::fs::read_to_string(data("prismatic_1e308.toml"))
        .unwrap()
        .replace("[-1e308, 1e308]", "[-8e307, 8e307]");
    let m = fwdkin::frontend::model_file::load_str(&text, "narrower.toml").unwrap();
    let options = fwdkin::workspace::Options {
        samples: 2000,
        ..Default::default()
    };
    let e = fwdkin::workspace::sample(&m, &options, None).unwrap_err();
    assert!(e.to_string().contains("too large to measure"), "{e}");
}

// Non-finite and overflowing input, refused at the door: one test per case,
// each a one-line error at `file:line:column` of the offending token (found
// here by searching the text, not by fwdkin), never a model with a NaN.

/// `FILE:LINE:COL` of the first `needle` in `text`.
fn at(file: &str, text: &str, needle: &str) -> String {
    let i = text
        .find(needle)
        .unwrap_or_else(|| panic!("{needle} not in {text}"));
    let before = &text[..i];
    let line = before.matches('\n').count() + 1;
    let column = before[before.rfind('\n').map_or(0, |n| n + 1)..]
        .chars()
        .count()
        + 1;
    format!("{file}:{line}:{column}")
}

/// Asserts that `result` is an error of one line that starts at `needle`'s
/// place in `text` and says `what`.
fn refused(result: Result<fwdkin::Model, Error>, file: &str, text: &str, needle: &str, what: &str) {
    let e = result
        .map(|m| m.name().to_string())
        .unwrap_err()
        .to_string();
    assert!(!e.contains('\n'), "{e}");
    let place = format!("{}: ", at(file, text, needle));
    assert!(e.starts_with(&place), "{e}\nwanted it at {place}");
    assert!(e.contains(what), "{e}\nwanted: {what}");
}

fn toml(text: &str, needle: &str, what: &str) {
    refused(
        fwdkin::frontend::model_file::load_str(text, "m.toml"),
        "m.toml",
        text,
        needle,
        what,
    );
}

fn urdf(origin: &str, axis: &str, limit: &str, needle: &str, what: &str) {
    let text = format!(
        r#"<robot name="r"><link name="a"/><link name="b"/>
<joint name="j" type="prismatic"><parent link="a"/><child link="b"/>
<origin {origin}/><axis xyz="{axis}"/><limit {limit} effort="1" velocity="1"/></joint></robot>"#
    );
    refused(
        fwdkin::frontend::urdf::load_str(&text, Some("r.urdf")),
        "r.urdf",
        &text,
        needle,
        what,
    );
}

fn mjcf(body: &str, joint: &str, site: &str, needle: &str, what: &str) {
    let text = format!(
        "<mujoco><worldbody>\n<body name=\"b\" {body}>\n<joint name=\"j\" {joint}/>\n<site name=\"s\" {site}/>\n</body></worldbody></mujoco>"
    );
    refused(
        fwdkin::frontend::mjcf::load_str(&text, Some("m.xml")),
        "m.xml",
        &text,
        needle,
        what,
    );
}

fn ets(text: &str, needle: &str, what: &str) {
    let e = fwdkin::frontend::ets::EtsChain::parse("e", text)
        .and_then(|c| c.to_model())
        .map(|_| ())
        .unwrap_err()
        .to_string();
    let col = text.find(needle).unwrap() + 1;
    assert!(
        e.starts_with(&format!("1:{col}: ")),
        "{e}\nwanted column {col}"
    );
    assert!(e.contains(what), "{e}\nwanted: {what}");
}

const ETS_L1: &str = "ets = \"Rz(q1) Tx(l1)\"\n[params]\n";

#[test]
fn toml_param_nan_is_refused() {
    toml(
        &format!("{ETS_L1}l1 = nan"),
        "nan",
        "NaN is not a finite number",
    );
}

#[test]
fn toml_param_inf_is_refused() {
    toml(
        &format!("{ETS_L1}l1 = -inf"),
        "-inf",
        "-inf is not a finite number",
    );
}

#[test]
fn toml_param_1e309_is_refused() {
    toml(&format!("{ETS_L1}l1 = 1e309"), "1e309", "overflowed");
}

#[test]
fn toml_param_expression_1e308_times_10_is_refused_at_the_operator() {
    toml(
        &format!("{ETS_L1}l1 = \"1e308*10\""),
        "*10",
        "gives inf, not a finite number",
    );
}

#[test]
fn toml_param_expression_0_over_0_is_refused_at_the_operator() {
    toml(
        &format!("{ETS_L1}l1 = \"0/0\""),
        "/0",
        "gives NaN, not a finite number",
    );
}

#[test]
fn toml_param_expression_sqrt_of_minus_1_is_refused_as_a_function_call() {
    toml(
        &format!("{ETS_L1}l1 = \"sqrt(-1)\""),
        "sqrt",
        "'sqrt(' is a function call",
    );
}

#[test]
fn toml_param_expression_log_of_0_is_refused_as_a_function_call() {
    toml(
        &format!("{ETS_L1}l1 = \"log(0)\""),
        "log",
        "'log(' is a function call",
    );
}

#[test]
fn toml_param_product_of_params_that_overflows_is_refused() {
    toml(
        &format!("{ETS_L1}l1 = \"k*k\"\nk = 1e200"),
        "\"k*k\"",
        "parameter l1 evaluates to inf",
    );
}

#[test]
fn toml_base_xyz_nan_is_refused() {
    toml(
        "ets = \"Rz(q1)\"\n[base]\nxyz = [0, nan, 0]",
        "nan",
        "NaN is not a finite number",
    );
}

#[test]
fn toml_tool_rpy_inf_is_refused() {
    toml(
        "ets = \"Rz(q1)\"\n[tool]\nrpy = [0, 0, inf]",
        "inf",
        "inf is not a finite number",
    );
}

#[test]
fn toml_base_matrix_nan_is_refused() {
    toml(
        "ets = \"Rz(q1)\"\n[base]\nmatrix = [[1,0,0,nan],[0,1,0,0],[0,0,1,0],[0,0,0,1]]",
        "[[",
        "non-finite entry",
    );
}

#[test]
fn toml_tool_matrix_1e309_is_refused() {
    toml(
        "ets = \"Rz(q1)\"\n[tool]\nmatrix = [[1,0,0,1e309],[0,1,0,0],[0,0,1,0],[0,0,0,1]]",
        "1e309",
        "overflowed",
    );
}

#[test]
fn toml_frame_xyz_expression_that_overflows_is_refused() {
    toml(
        "ets = \"Rz(q1)\"\n[[frames]]\nname = \"cam\"\nparent = \"tool\"\nxyz = [0, \"-1e308 - 1e308\", 0]",
        "- 1e308\"",
        "gives -inf",
    );
}

#[test]
fn toml_poe_axis_nan_is_refused() {
    toml(
        "[poe]\naxes = [[0, nan, 1]]\noffsets = [[0, 0, 1]]\ntypes = [\"revolute\"]",
        "[0, nan",
        "axis h_1 [0.0, NaN, 1.0] is not finite",
    );
}

#[test]
fn toml_screw_axis_inf_is_refused() {
    toml(
        "[screw]\nframe = \"space\"\naxes = [[0,0,1, inf,0,0]]\nhome = [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]",
        "[0,0,1, inf",
        "not finite",
    );
}

#[test]
fn toml_dh_a_inf_is_refused() {
    toml(
        "[dh]\njoints = [ { type = \"revolute\", a = inf } ]",
        "inf",
        "inf is not a finite number",
    );
}

#[test]
fn toml_dh_d_product_that_overflows_is_refused() {
    toml(
        "[dh]\njoints = [ { type = \"revolute\", d = \"1e200*1e200\" } ]",
        "*1e200",
        "gives inf",
    );
}

#[test]
fn toml_dh_offset_nan_is_refused() {
    toml(
        "[dh]\njoints = [ { type = \"revolute\", offset = nan } ]",
        "nan",
        "NaN is not a finite number",
    );
}

#[test]
fn toml_dh_alpha_of_params_that_overflows_is_refused() {
    toml(
        "[dh]\njoints = [ { type = \"revolute\", alpha = \"k*k\" } ]\n[params]\nk = 1e300",
        "\"k*k\"",
        "evaluates to inf",
    );
}

#[test]
fn toml_poe_offset_nan_is_refused() {
    toml(
        "[poe]\naxes = [[0, 0, 1]]\noffsets = [[0, nan, 1]]\ntypes = [\"revolute\"]",
        "nan",
        "NaN is not a finite number",
    );
}

#[test]
fn toml_ets_number_nan_is_refused_in_the_string() {
    toml(
        "ets = \"Rz(q1) Tx(nan)\"",
        "nan",
        "'nan' is not a finite number",
    );
}

#[test]
fn toml_ets_number_1e309_is_refused_in_the_string() {
    toml("ets = \"Rz(q1) Tx(1e309)\"", "1e309", "out of range");
}

#[test]
fn toml_ets_expression_1e308_times_10_is_refused_in_the_string() {
    toml("ets = \"Rz(q1) Tx(1e308*10)\"", "*10", "gives inf");
}

#[test]
fn toml_ets_param_product_that_overflows_is_refused_at_the_joint() {
    // Known only with the value: the origin of q1 overflows, placed at its term.
    toml(
        "ets = \"Tx(k*k) Rz(q1)\"\n[params]\nk = 1e200",
        "Rz(q1)",
        "joint 'q1'",
    );
}

#[test]
fn toml_limit_nan_is_refused() {
    toml(
        "ets = \"Tz(q1)\"\nlimits = [[nan, 1]]",
        "nan",
        "NaN is not a finite number",
    );
}

#[test]
fn toml_limit_inf_is_refused() {
    toml(
        "[dh]\njoints = [ { type = \"prismatic\", limits = [0, inf] } ]",
        "inf",
        "inf is not a finite number",
    );
}

#[test]
fn toml_limits_whose_width_overflows_are_refused_at_the_limits() {
    toml(
        "ets = \"Tz(q1)\"\nlimits = [[-1e308, 1e308]]",
        "[-1e308",
        "wider than the range of f64",
    );
}

#[test]
fn urdf_origin_xyz_nan_is_refused() {
    urdf(
        r#"xyz="nan 0 0""#,
        "0 0 1",
        r#"lower="0" upper="1""#,
        "nan 0 0",
        "'nan' is not a finite number",
    );
}

#[test]
fn urdf_origin_xyz_1e309_is_refused() {
    urdf(
        r#"xyz="1e309 0 0""#,
        "0 0 1",
        r#"lower="0" upper="1""#,
        "1e309",
        "'1e309' is not a finite number",
    );
}

#[test]
fn urdf_origin_rpy_inf_is_refused() {
    urdf(
        r#"rpy="0 inf 0""#,
        "0 0 1",
        r#"lower="0" upper="1""#,
        "inf 0",
        "'inf' is not a finite number",
    );
}

#[test]
fn urdf_axis_nan_is_refused() {
    urdf(
        "",
        "0 nan 1",
        r#"lower="0" upper="1""#,
        "nan 1",
        "'nan' is not a finite number",
    );
}

#[test]
fn urdf_limit_nan_is_refused() {
    urdf(
        "",
        "0 0 1",
        r#"lower="nan" upper="1""#,
        "nan\" upper",
        "'nan' is not a finite number",
    );
}

#[test]
fn urdf_limits_whose_width_overflows_are_refused() {
    // Located at the <limit> element that holds the two numbers.
    urdf(
        "",
        "0 0 1",
        r#"lower="-1e308" upper="1e308""#,
        "<limit",
        "wider than the range of f64",
    );
}

#[test]
fn mjcf_body_pos_nan_is_refused() {
    mjcf(
        r#"pos="nan 0 0""#,
        "",
        "",
        "nan 0 0",
        "'nan' is not a finite number",
    );
}

#[test]
fn mjcf_body_pos_1e309_is_refused() {
    mjcf(
        r#"pos="1e309 0 0""#,
        "",
        "",
        "1e309",
        "'1e309' is not a finite number",
    );
}

#[test]
fn mjcf_body_euler_inf_is_refused() {
    mjcf(
        r#"euler="0 inf 0""#,
        "",
        "",
        "inf",
        "'inf' is not a finite number",
    );
}

#[test]
fn mjcf_joint_axis_nan_is_refused() {
    mjcf(
        "",
        r#"axis="0 nan 1""#,
        "",
        "nan",
        "'nan' is not a finite number",
    );
}

#[test]
fn mjcf_joint_range_nan_is_refused() {
    mjcf(
        "",
        r#"range="nan 1""#,
        "",
        "nan",
        "'nan' is not a finite number",
    );
}

#[test]
fn mjcf_joint_range_whose_width_overflows_is_refused_at_the_joint() {
    mjcf(
        "",
        r#"type="slide" range="-1e308 1e308""#,
        "",
        "<joint",
        "wider than the range of f64",
    );
}

#[test]
fn mjcf_site_whose_placement_overflows_is_refused_at_the_site() {
    mjcf(
        r#"pos="1e308 0 0""#,
        "",
        r#"pos="1e308 0 0""#,
        "<site",
        "frame 's': its placement puts it out of the range of f64",
    );
}

#[test]
fn ets_string_nan_is_refused() {
    ets("Rz(q1) Tx(nan)", "nan", "'nan' is not a finite number");
}

#[test]
fn ets_string_inf_is_refused() {
    ets("Rz(q1) Ty(-inf)", "inf", "'inf' is not a finite number");
}

#[test]
fn ets_string_1e309_is_refused() {
    ets("Rz(q1) Tz(1e309)", "1e309", "out of range");
}

#[test]
fn ets_string_0_over_0_is_refused() {
    ets("Rz(q1) Tx(0/0)", "/0", "gives NaN");
}

#[test]
fn ets_string_sqrt_is_refused_as_a_function_call() {
    ets("Rz(q1) Tx(sqrt(2))", "sqrt", "'sqrt(' is a function call");
}

#[test]
fn fk_joint_value_nan_or_inf_is_refused_naming_the_joint() {
    let m = fwdkin::frontend::ets::EtsChain::parse("e", "Rz(q1) Tx(1) Rz(q2)")
        .unwrap()
        .to_model()
        .unwrap();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let e = m.frame_pose(&[0.0, bad], "tool").unwrap_err();
        assert!(
            matches!(&e, Error::NonFinite { joint, value } if joint == "q2" && (value.is_nan() == bad.is_nan())),
            "{e:?}"
        );
        assert!(e.to_string().starts_with("joint q2: value "), "{e}");
        let mut d = m.data();
        assert!(m.forward_kinematics(&[bad, 0.0], &mut d).is_err());
    }
}
