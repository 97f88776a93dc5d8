//! Every malformed case the URDF front end rejects, each with its whole
//! one-line message (element, line and column), and its type: syntax and
//! schema errors are `Error::Parse`, problems of the robot the builder's
//! typed `ModelError` at the element's location. The files are in
//! tests/data/urdf/bad/.

mod support;

use fwdkin::error::{Error, JointEnd, ModelError};
use fwdkin::frontend::urdf;

fn bad(name: &str) -> String {
    support::data(&format!("urdf/bad/{name}.urdf"))
}

#[test]
fn every_malformed_file_gets_its_located_message() {
    let cases: &[(&str, &str)] = &[
        (
            "bad_number",
            r#"bad/bad_number.urdf:8:20: joint 'j' <origin>: xyz: 'abc' is not a number"#,
        ),
        (
            "child_of_two_joints",
            r#"bad/child_of_two_joints.urdf:14:18: link 'b' is the child of two joints, 'j1' and 'j2' (the first on line 6)"#,
        ),
        (
            "cycle",
            r#"bad/cycle.urdf:19:3: the joints 'j1', 'j2', 'j3' form a cycle (b -> c -> a -> b); a URDF must be a tree"#,
        ),
        (
            "duplicate_joint",
            r#"bad/duplicate_joint.urdf:12:3: duplicate joint name 'j' (first defined on line 6)"#,
        ),
        (
            "duplicate_link",
            r#"bad/duplicate_link.urdf:5:3: duplicate link name 'a' (first defined on line 3)"#,
        ),
        (
            "inverted_limits",
            r#"bad/inverted_limits.urdf:9:5: joint 'j': limits [1, -1] are not an interval (lower is above upper)"#,
        ),
        (
            "joint_without_name",
            r#"bad/joint_without_name.urdf:5:3: <joint> has no 'name' attribute"#,
        ),
        (
            "mesh_without_filename",
            r#"bad/mesh_without_filename.urdf:4:23: link 'a' <visual> <mesh> has no 'filename' attribute"#,
        ),
        (
            "mimic_cycle",
            r#"bad/mimic_cycle.urdf:10:5: mimic cycle: j1 -> j2 -> j1 (each follows the next); one of them must be a free joint"#,
        ),
        (
            "mimic_fixed",
            r#"bad/mimic_fixed.urdf:14:5: joint 'j' mimics 'f', a fixed joint, which has no single variable to follow"#,
        ),
        (
            "mimic_missing",
            r#"bad/mimic_missing.urdf:9:5: joint 'j' mimics joint 'gone', which does not exist"#,
        ),
        (
            "missing_child_link",
            r#"bad/missing_child_link.urdf:7:18: joint 'j': child link 'ghost' does not exist"#,
        ),
        (
            "missing_parent_link",
            r#"bad/missing_parent_link.urdf:6:19: joint 'j': parent link 'nowhere' does not exist"#,
        ),
        (
            "no_links",
            r#"bad/no_links.urdf:2:1: <robot> has no <link>"#,
        ),
        (
            "no_parent_element",
            r#"bad/no_parent_element.urdf:5:3: joint 'j' has no <parent> element"#,
        ),
        (
            "no_robot",
            r#"bad/no_robot.urdf:2:1: the root element is <model>, not <robot>: this is not a URDF"#,
        ),
        (
            "not_finite",
            r#"bad/not_finite.urdf:8:20: joint 'j' <origin>: rpy: 'nan' is not a finite number"#,
        ),
        (
            "not_xml",
            r#"bad/not_xml.urdf:5:1: not well-formed XML: expected 'link' tag, not 'robot'"#,
        ),
        (
            "two_roots",
            r#"bad/two_roots.urdf:5:3: two root links (links that are no joint's child): 'a', 'c'; a URDF has exactly one"#,
        ),
        (
            "unknown_type",
            r#"bad/unknown_type.urdf:5:25: joint 'j': unknown joint type 'rotational' (expected revolute, continuous, prismatic, fixed, floating or planar)"#,
        ),
        (
            "wrong_count",
            r#"bad/wrong_count.urdf:8:18: joint 'j' <origin>: xyz needs 3 numbers, got 2"#,
        ),
        (
            "xacro_element",
            r#"bad/xacro_element.urdf:3:3: <xacro:property> element: this is a xacro file, not plain URDF; expand it first (`xacro robot.urdf.xacro > robot.urdf`) and load the result"#,
        ),
        (
            "xacro_expression",
            r#"bad/xacro_expression.urdf:8:18: xyz="${l1} 0 0" has a xacro expression: this is a xacro file, not plain URDF; expand it first (`xacro robot.urdf.xacro > robot.urdf`) and load the result"#,
        ),
        (
            "xacro_undeclared",
            r#"bad/xacro_undeclared.urdf:3:4: a <xacro:...> element: this is a xacro file, not plain URDF; expand it first (`xacro robot.urdf.xacro > robot.urdf`) and load the result"#,
        ),
        (
            "zero_axis",
            r#"bad/zero_axis.urdf:8:5: joint 'j': zero axis on a moving joint (<axis xyz="0 0 0"/>)"#,
        ),
    ];
    let dir = support::data("urdf/bad");
    let on_disk = std::fs::read_dir(dir).unwrap().count();
    assert_eq!(
        on_disk,
        cases.len() + 1,
        "every file in bad/ is checked (+ not_utf8)"
    );
    for (name, expected) in cases {
        let text = std::fs::read_to_string(bad(name)).unwrap();
        let e = urdf::load_str(&text, Some(&format!("bad/{name}.urdf")))
            .expect_err(name)
            .to_string();
        assert_eq!(&e, expected, "{name}");
        assert!(!e.contains('\n'), "one line: {e}");
    }
}

#[test]
fn not_utf8_names_the_file_line_and_column() {
    let path = bad("not_utf8");
    let e = urdf::load_file(&path).unwrap_err().to_string();
    assert_eq!(e, format!("{path}:2:17: not UTF-8: invalid byte 0xe9"));
}

#[test]
fn a_missing_file_is_an_io_error_naming_it() {
    let e = urdf::load_file("no/such/robot.urdf")
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("cannot read no/such/robot.urdf: "), "{e}");
}

#[test]
fn errors_from_a_string_have_no_file_name() {
    let e = urdf::load_str("<robot name='r'><link name='a'/>", None)
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "1:33: not well-formed XML: the root node was opened but never closed"
    );
    let e = urdf::load_str("", None).unwrap_err().to_string();
    assert_eq!(
        e,
        "1:1: not well-formed XML: the document does not have a root node"
    );
}

#[test]
fn several_roots_are_all_named() {
    let text = "<robot name='r'><link name='a'/><link name='b'/><link name='c'/></robot>";
    let e = urdf::load_str(text, None).unwrap_err().to_string();
    assert_eq!(
        e,
        "1:33: several root links (links that are no joint's child): 'a', 'b', 'c'; \
         a URDF has exactly one"
    );
}

#[test]
fn a_self_mimic_and_a_self_loop_are_cycles() {
    let text = r#"<robot name="r"><link name="a"/><link name="b"/>
<joint name="j" type="continuous"><parent link="a"/><child link="b"/><mimic joint="j"/></joint></robot>"#;
    let e = urdf::load_str(text, None).unwrap_err().to_string();
    assert_eq!(
        e,
        "2:70: mimic cycle: j -> j (each follows the next); one of them must be a free joint"
    );
    let text = r#"<robot name="r"><link name="a"/><link name="b"/>
<joint name="j" type="fixed"><parent link="b"/><child link="b"/></joint></robot>"#;
    let e = urdf::load_str(text, None).unwrap_err().to_string();
    assert!(
        e.starts_with("2:1: the joints 'j' form a cycle (b -> b)"),
        "{e}"
    );
}

#[test]
fn wrong_counts_say_how_many_were_needed() {
    for (attr, expected) in [
        (r#"xyz="1 2 3 4""#, "xyz needs 3 numbers, got 4"),
        (r#"xyz="""#, "xyz needs 3 numbers, got 0"),
        (r#"rpy="  ""#, "rpy needs 3 numbers, got 0"),
    ] {
        let text = format!(
            r#"<robot name="r"><link name="a"/><link name="b"/><joint name="j" type="fixed"><parent link="a"/><child link="b"/><origin {attr}/></joint></robot>"#
        );
        let e = urdf::load_str(&text, None).unwrap_err().to_string();
        assert!(
            e.ends_with(&format!("joint 'j' <origin>: {expected}")),
            "{e}"
        );
    }
    let text =
        r#"<robot name="r"><link name="a"><inertial><mass value="1 2"/></inertial></link></robot>"#;
    let e = urdf::load_str(text, None).unwrap_err().to_string();
    assert_eq!(e, "1:55: link 'a' <mass>: value needs 1 number, got 2");
}

/// A file of bad/, where its error is (line, column), and what it must be.
type Case = (&'static str, (usize, usize), fn(&ModelError) -> bool);

/// The model problems of tests/data/urdf/bad/, as typed errors.
#[test]
fn model_problems_are_typed_builder_errors_at_their_element() {
    let cases: &[Case] = &[
        ("child_of_two_joints", (14, 18), |e| {
            matches!(e, ModelError::ChildOfTwoJoints { link, first, second }
                if link == "b" && first.name == "j1" && second.name == "j2")
        }),
        (
            "cycle",
            (19, 3),
            |e| matches!(e, ModelError::Cycle { joints, .. } if joints.len() == 3),
        ),
        (
            "duplicate_joint",
            (12, 3),
            |e| matches!(e, ModelError::DuplicateJoint { name, .. } if name == "j"),
        ),
        (
            "duplicate_link",
            (5, 3),
            |e| matches!(e, ModelError::DuplicateLink { name, .. } if name == "a"),
        ),
        ("inverted_limits", (9, 5), |e| {
            matches!(e, ModelError::BadLimits { joint, lower, upper }
                if joint.name == "j" && *lower == 1.0 && *upper == -1.0)
        }),
        (
            "mimic_cycle",
            (10, 5),
            |e| matches!(e, ModelError::MimicCycle { joints } if joints.len() == 2),
        ),
        (
            "mimic_fixed",
            (14, 5),
            |e| matches!(e, ModelError::MimicOfMultiDof { follows, .. } if follows == "f"),
        ),
        (
            "mimic_missing",
            (9, 5),
            |e| matches!(e, ModelError::MimicOfUnknown { follows, .. } if follows == "gone"),
        ),
        (
            "missing_child_link",
            (7, 18),
            |e| matches!(e, ModelError::MissingLink { end: JointEnd::Child, link, .. } if link == "ghost"),
        ),
        (
            "missing_parent_link",
            (6, 19),
            |e| matches!(e, ModelError::MissingLink { end: JointEnd::Parent, link, .. } if link == "nowhere"),
        ),
        (
            "two_roots",
            (5, 3),
            |e| matches!(e, ModelError::SeveralRoots { links } if links.len() == 2),
        ),
        (
            "zero_axis",
            (8, 5),
            |e| matches!(e, ModelError::ZeroAxis { joint } if joint.name == "j"),
        ),
    ];
    for (name, (line, column), is) in cases {
        let file = format!("bad/{name}.urdf");
        let text = std::fs::read_to_string(bad(name)).unwrap();
        match urdf::load_str(&text, Some(&file)).expect_err(name) {
            Error::Model {
                location: Some(l),
                error,
            } => {
                assert_eq!(
                    (l.file.as_deref(), l.line, l.column),
                    (Some(file.as_str()), *line, *column),
                    "{name}"
                );
                assert!(is(error.unnoted()), "{name}: {error:?}");
            }
            other => panic!("{name}: not a located model error: {other:?}"),
        }
    }
    // Syntax and schema errors stay parse errors.
    for name in [
        "bad_number",
        "no_parent_element",
        "unknown_type",
        "not_xml",
        "wrong_count",
    ] {
        let text = std::fs::read_to_string(bad(name)).unwrap();
        let e = urdf::load_str(&text, None).expect_err(name);
        assert!(matches!(e, Error::Parse { .. }), "{name}: {e:?}");
    }
}

/// A joint with a zero axis, limits in the wrong order and a parent that
/// does not exist: loading stops at the first and counts the others, each
/// a typed error of the builder.
#[test]
fn every_problem_of_one_joint_is_counted_when_loading() {
    let text = r#"<robot name="r"><link name="base"/><link name="arm"/>
<joint name="j" type="revolute"><parent link="bse"/><child link="arm"/>
<axis xyz="0 0 0"/><limit lower="1" upper="-1" effort="1" velocity="1"/></joint></robot>"#;
    let e = urdf::load_str(text, Some("j.urdf")).unwrap_err();
    assert_eq!(
        e.to_string(),
        "j.urdf:2:47: joint 'j': parent link 'bse' does not exist (did you mean 'base'?) \
         (and 2 more errors: `fwdkin check` lists them all)"
    );
    let Error::Model { error, .. } = e else {
        panic!("{e:?}")
    };
    assert!(matches!(
        error.unnoted(),
        ModelError::MissingLink { end: JointEnd::Parent, link, .. } if link == "bse"
    ));
}

/// A model problem in a xacro file's expansion is placed at the xacro
/// element that wrote it, as a syntax error is.
#[test]
fn a_model_problem_in_a_xacro_expansion_is_placed_in_the_xacro_file() {
    let xacro = r#"<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="l" value="0.5"/>
  <link name="base"/>
  <link name="arm"/>
  <joint name="j" type="revolute">
    <parent link="bse"/> <child link="arm"/>
    <origin xyz="0 0 ${l}"/> <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>"#;
    let options = fwdkin::LoadOptions::default();
    let expansion = fwdkin::frontend::xacro::expand_str(xacro, "r.xacro", &options).unwrap();
    let e = fwdkin::frontend::xacro::load_expansion(&expansion, "r.xacro").unwrap_err();
    let Error::Model {
        location: Some(l),
        error,
    } = &e
    else {
        panic!("{e:?}")
    };
    assert_eq!(l.file.as_deref(), Some("r.xacro"), "{e}");
    assert_eq!(l.line, 6, "{e}");
    assert!(matches!(error.unnoted(), ModelError::MissingLink { link, .. } if link == "bse"));
    assert!(
        e.to_string()
            .contains("parent link 'bse' does not exist (did you mean 'base'?)"),
        "{e}"
    );
}
