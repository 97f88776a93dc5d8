//! Structured errors: the I/O error kept as the source, builder errors typed
//! and placed by the URDF front end at the element at fault.

use fwdkin::error::ModelError;
use fwdkin::Error;
use std::error::Error as _;

const MIMIC_OVERFLOW: &str = r#"<robot name="r">
  <link name="base"/><link name="a"/><link name="b"/><link name="c"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1"/>
  </joint>
  <joint name="m0" type="revolute">
    <parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <mimic joint="j1" multiplier="1e200"/>
  </joint>
  <joint name="m1" type="revolute">
    <parent link="b"/><child link="c"/><axis xyz="0 0 1"/>
    <mimic joint="m0" multiplier="1e200"/>
  </joint>
</robot>
"#;

const REACH_OVERFLOW: &str = r#"<robot name="r">
  <link name="base"/><link name="a"/><link name="b"/>
  <joint name="far" type="fixed">
    <parent link="base"/><child link="a"/><origin xyz="1e308 0 0"/>
  </joint>
  <joint name="farther" type="fixed">
    <parent link="a"/><child link="b"/><origin xyz="1e308 0 0"/>
  </joint>
</robot>
"#;

/// 1-based line of the first line of `text` that contains `needle` after
/// the line containing `after`.
fn line_of(text: &str, after: &str, needle: &str) -> usize {
    let start = text.lines().position(|l| l.contains(after)).unwrap();
    start
        + 1
        + text
            .lines()
            .skip(start)
            .position(|l| l.contains(needle))
            .unwrap()
}

#[test]
fn urdf_overflow_error_points_at_the_joint_line() {
    // Found by the builder (the composed mimic product 1e400), placed by the
    // URDF front end at m1's <mimic>, not at <robot>.
    let e = fwdkin::frontend::urdf::load_str(MIMIC_OVERFLOW, Some("m.urdf")).unwrap_err();
    let line = line_of(MIMIC_OVERFLOW, "name=\"m1\"", "<mimic");
    let text = e.to_string();
    assert!(text.starts_with(&format!("m.urdf:{line}:5: ")), "{text}");
    assert!(
        text.contains(
            "joint 'm1' follows the mimic chain m1 → m0 → j1 with multipliers 1e200 · 1e200"
        ),
        "{text}"
    );
    // Origins that add up past f64: at the second joint's element.
    let e = fwdkin::frontend::urdf::load_str(REACH_OVERFLOW, Some("r.urdf")).unwrap_err();
    let line = line_of(REACH_OVERFLOW, "name=\"farther\"", "farther");
    let text = e.to_string();
    assert!(text.starts_with(&format!("r.urdf:{line}:3: ")), "{text}");
    assert!(
        text.contains("joint 'farther': its origin (1e308 m"),
        "{text}"
    );
}

#[test]
fn io_error_keeps_the_system_error_as_its_source() {
    let missing = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/no such file.urdf");
    let e = fwdkin::frontend::urdf::load_file(missing).unwrap_err();
    let Error::Io { path, source } = &e else {
        panic!("{e:?}")
    };
    assert_eq!(path, missing);
    assert_eq!(source.kind(), std::io::ErrorKind::NotFound);
    let io = e.source().and_then(|s| s.downcast_ref::<std::io::Error>());
    assert_eq!(io.map(|s| s.kind()), Some(std::io::ErrorKind::NotFound));
    assert_eq!(
        e.to_string(),
        format!("cannot read {missing}: No such file or directory")
    );
    // A folder is an I/O error of its own kind.
    let e = fwdkin::frontend::urdf::load_file(env!("CARGO_MANIFEST_DIR")).unwrap_err();
    assert!(
        matches!(&e, Error::Io { source, .. } if source.kind() == std::io::ErrorKind::IsADirectory),
        "{e:?}"
    );
}

#[test]
fn model_errors_are_matched_by_kind_not_by_wording() {
    let e = fwdkin::frontend::ets::EtsChain::parse("e", "Rz(q1) Tx(1)")
        .map(|mut c| {
            c.limits = Some(vec![]);
            c
        })
        .unwrap()
        .to_model()
        .unwrap_err();
    assert!(
        matches!(&e, Error::Model { error, .. } if matches!(
            **error,
            ModelError::Count {
                items: "limits",
                got: 0,
                expected: 1,
                ..
            }
        )),
        "{e:?}"
    );
    // A 4×4 matrix that is no pose is a typed error, not a string.
    let mut m = Pose::IDENTITY.to_matrix();
    m[3][3] = 2.0;
    assert_eq!(
        Pose::from_matrix(&m),
        Err(fwdkin::pose::MatrixError::LastRow([0.0, 0.0, 0.0, 2.0]))
    );
}

use fwdkin::Pose;

const WIDE_LIMITS: &str = r#"<robot name="r">
  <link name="base"/><link name="a"/>
  <joint name="slide" type="prismatic">
    <parent link="base"/><child link="a"/><axis xyz="1 0 0"/>
    <limit lower="-1e308" upper="1e308"/>
  </joint>
</robot>
"#;

#[test]
fn urdf_limits_whose_width_overflows_are_a_located_error() {
    // Each end is finite, the width 2e308 is not: workspace and bench would
    // compute with it, so the model is refused at load, at its <limit>.
    let e = fwdkin::frontend::urdf::load_str(WIDE_LIMITS, Some("w.urdf")).unwrap_err();
    assert_eq!(
        e.to_string(),
        "w.urdf:5:5: joint 'slide': limits [-1e308, 1e308] are wider than the range of f64 \
         (upper − lower overflows); give a narrower range"
    );
    // The widest finite range still loads.
    let ok = WIDE_LIMITS
        .replace("-1e308", "-8e307")
        .replace("\"1e308", "\"8e307");
    assert!(fwdkin::frontend::urdf::load_str(&ok, None).is_ok());
}

#[test]
fn mjcf_builder_errors_are_placed_at_the_joint_element() {
    let xml = "<mujoco>\n<worldbody>\n<body name=\"a\">\n<joint name=\"s\" type=\"slide\" axis=\"1 0 0\" limited=\"true\" range=\"-1e308 1e308\"/>\n</body>\n</worldbody>\n</mujoco>\n";
    let e = fwdkin::frontend::mjcf::load_str(xml, Some("t.xml")).unwrap_err();
    let Error::Model {
        location: Some(at),
        error,
    } = &e
    else {
        panic!("{e:?}")
    };
    assert_eq!((at.line, at.column), (4, 1), "{e}");
    assert!(
        matches!(**error, ModelError::LimitsTooWide { ref joint, .. } if joint.name == "s"),
        "{e:?}"
    );
}

/// `Tx(q1) Rz(q2) Tx(1e308)`: finite constants, a pose that overflows for q1 = 1e308.
fn slide() -> fwdkin::Model {
    fwdkin::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/hostile/slide_1e308.toml"
    ))
    .unwrap()
}

#[test]
fn not_finite_is_typed_with_quantity_subject_and_configuration() {
    use fwdkin::error::Quantity;
    let m = slide();
    let tool = m.frame_id("tool").unwrap();
    // A single pose: the frame, no configuration.
    match m.frame_pose(&[1e308, 0.0], tool).unwrap_err() {
        Error::NotFinite {
            quantity: Quantity::FramePose,
            subject,
            configuration: None,
            ..
        } => assert_eq!(subject, "tool"),
        other => panic!("{other:?}"),
    }
    // In a batch: the configuration too (1-based), in the message as well.
    let qs = fwdkin::batch::to_soa(&m, &[vec![0.0, 0.0], vec![1e308, 0.0]]).unwrap();
    let mut out = vec![[0.0; 3]; 2];
    let e = fwdkin::batch::positions(&m, tool, &qs, &mut out).unwrap_err();
    assert!(
        matches!(
            &e,
            Error::NotFinite {
                quantity: Quantity::FramePose,
                subject,
                configuration: Some(2),
                ..
            } if subject == "tool"
        ),
        "{e:?}"
    );
    assert!(
        e.to_string()
            .starts_with("configuration 2: the pose of frame 'tool' is not finite"),
        "{e}"
    );
}

#[test]
fn a_located_model_file_error_with_more_errors_keeps_the_first_as_its_source() {
    // Two builder problems: loading reports the first, typed and located,
    // and says that there is one more.
    let text = "ets = \"Tz(q1) Tz(q2)\"\nlimits = [[-1e308, 1e308], [-1e308, 1e308]]";
    let e = fwdkin::frontend::model_file::load_str(text, "m.toml").unwrap_err();
    let Error::MoreErrors { first, more: 1 } = &e else {
        panic!("{e:?}")
    };
    assert!(
        matches!(&**first, Error::Model { location: Some(l), error }
            if l.line == 2 && l.column == 11 && matches!(**error, ModelError::LimitsTooWide { .. })),
        "{first:?}"
    );
    assert!(e.source().is_some());
    assert!(
        e.to_string()
            .ends_with("(and 1 more error: `fwdkin check` lists them all)"),
        "{e}"
    );
}
