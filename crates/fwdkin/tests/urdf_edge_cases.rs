//! Edge-case URDFs (tests/data/urdf/) against poses worked out by hand:
//! every joint type, non-unit and slightly-off axes, mimic chains, numbers as
//! real files write them, elements for other tools, deep and wide trees.

mod support;

use fwdkin::frontend::urdf;
use fwdkin::model::Shape;
use fwdkin::{Model, Pose};

fn load(name: &str) -> (Model, Vec<String>) {
    let path = support::data(&format!("urdf/{name}"));
    let text = std::fs::read_to_string(path).unwrap();
    let model = urdf::load_str(&text, Some(name)).unwrap();
    let warnings = model
        .diagnostics()
        .iter()
        .map(ToString::to_string)
        .collect();
    (model, warnings)
}

/// `Rz(yaw)·Ry(pitch)·Rx(roll)` written out entry by entry.
fn rpy(r: f64, p: f64, y: f64) -> [[f64; 3]; 3] {
    let (sr, cr) = r.sin_cos();
    let (sp, cp) = p.sin_cos();
    let (sy, cy) = y.sin_cos();
    [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]
}

fn assert_pose(got: &Pose, rotation: [[f64; 3]; 3], translation: [f64; 3], tol: f64, what: &str) {
    let expect = Pose::new(rotation, translation);
    let d = got.max_abs_diff(&expect);
    assert!(
        d <= tol,
        "{what}: off by {d:e}\n got {got:?}\nwant {expect:?}"
    );
}

fn pose(m: &Model, q: &[f64], frame: &str) -> Pose {
    m.frame_pose(q, frame).unwrap()
}

#[test]
fn each_joint_type_moves_as_urdf_says() {
    let (m, warnings) = load("joint_types.urdf");
    assert!(warnings.is_empty(), "{warnings:?}");
    let names = m.variable_names();
    assert_eq!(
        names,
        [
            "rev",
            "pri",
            "cont",
            "float/x",
            "float/y",
            "float/z",
            "float/roll",
            "float/pitch",
            "float/yaw",
            "planar/x",
            "planar/y",
            "planar/theta",
            "planar_x/x",
            "planar_x/y",
            "planar_x/theta"
        ]
    );
    let q = [
        0.7, 0.3, 0.4, 0.1, -0.2, 0.3, 0.4, -0.5, 0.6, 0.5, -0.7, 0.9, 0.2, 0.3, -0.4,
    ];
    let (s, c) = 0.7f64.sin_cos();
    assert_pose(
        &pose(&m, &q, "rev_link"),
        [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
        [0.1, 0.2, 0.3],
        1e-15,
        "revolute",
    );
    // Origin Rz(90°) maps the joint's x onto the world's y.
    assert_pose(
        &pose(&m, &q, "pri_link"),
        [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
        [1.0, 0.3, 0.0],
        1e-15,
        "prismatic",
    );
    let (s, c) = 0.4f64.sin_cos();
    assert_pose(
        &pose(&m, &q, "cont_link"),
        [[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]],
        [0.0; 3],
        1e-15,
        "continuous about -y",
    );
    assert_pose(
        &pose(&m, &q, "fixed_link"),
        rpy(0.1, 0.2, 0.3),
        [0.5, -0.25, 2.0],
        1e-15,
        "fixed",
    );
    assert_pose(
        &pose(&m, &q, "float_link"),
        rpy(0.4, -0.5, 0.6),
        [0.1, -0.2, 1.3],
        1e-15,
        "floating",
    );
    let (s, c) = 0.9f64.sin_cos();
    assert_pose(
        &pose(&m, &q, "planar_link"),
        [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
        [0.5, -0.7, 0.0],
        1e-15,
        "planar, normal z",
    );
    // Normal x: the plane's directions are y then z (model::planar_basis).
    let (s, c) = (-0.4f64).sin_cos();
    assert_pose(
        &pose(&m, &q, "planar_x_link"),
        [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]],
        [0.0, 0.2, 0.3],
        1e-15,
        "planar, normal x",
    );
    let limits = |n: &str| m.variables()[m.variable_id(n).unwrap().index()].limits;
    let l = limits("rev").unwrap();
    assert_eq!((l.lower, l.upper), (-1.5, 1.5));
    let l = limits("pri").unwrap();
    assert_eq!((l.lower, l.upper), (0.0, 0.5));
    assert!(limits("cont").is_none() && limits("float/x").is_none());
    assert!(!m.variables()[m.variable_id("float/x").unwrap().index()].angular);
    assert!(m.variables()[m.variable_id("planar/theta").unwrap().index()].angular);
    // The origin keeps its elementary transforms, numbers and all.
    let fixed = &m.joints()[m.joint_id("fixed").unwrap().index()];
    assert_eq!(
        fixed.origin.to_string(),
        "Tx(0.5) Ty(-0.25) Tz(2.0) Rz(0.3) Ry(0.2) Rx(0.1)"
    );
    let rev = &m.joints()[m.joint_id("rev").unwrap().index()];
    assert_eq!(rev.origin.to_string(), "Tx(0.1) Ty(0.2) Tz(0.3)");
    // Every link is a frame named after it; the root is the one link that is no child.
    assert_eq!(m.links()[0].name, "base");
    for l in m.links() {
        assert!(m.frame_id(&l.name).is_ok(), "{}", l.name);
    }
}

#[test]
fn non_unit_and_slightly_off_axes_are_normalised() {
    let (m, _) = load("axes.urdf");
    let q = [0.5, 0.5, 0.5, 0.5];
    let (s, c) = (-0.5f64).sin_cos();
    assert_pose(
        &pose(&m, &q, "a"),
        [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
        [0.0; 3],
        1e-15,
        "axis 0 0 -2",
    );
    let b = &m.joints()[m.joint_id("off_by_1e-7").unwrap().index()];
    let n = (1.0f64 + 1e-14).sqrt();
    assert!((b.axis[0] - 1e-7 / n).abs() < 1e-22 && (b.axis[2] - 1.0 / n).abs() < 1e-16);
    let (s, c) = 0.5f64.sin_cos();
    assert_pose(
        &pose(&m, &q, "b"),
        [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
        [0.0; 3],
        2e-7,
        "axis 1e-7 0 1",
    );
    assert_pose(
        &pose(&m, &q, "c"),
        [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]],
        [0.0; 3],
        1e-15,
        "default axis x",
    );
    assert_pose(
        &pose(&m, &q, "d"),
        [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        [0.3, 0.4, 0.0],
        1e-15,
        "prismatic along 3 4 0",
    );
}

#[test]
fn mimic_chains_resolve_in_any_file_order() {
    let (m, _) = load("mimic_chain.urdf");
    assert_eq!(m.variable_names(), ["j1", "free_after"]);
    let q = [0.3, 0.25];
    // j2 = 2·0.3 + 0.1 = 0.7; j3 = -0.5·0.7 + 0.2 = -0.15.
    assert_pose(
        &pose(&m, &q, "l2"),
        [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        [1.0, 0.0, 0.0],
        1e-15,
        "j1 + j2",
    );
    let (s, c) = 0.25f64.sin_cos();
    assert_pose(
        &pose(&m, &q, "l4"),
        [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
        [0.85, 0.0, 0.0],
        1e-15,
        "j1 + j2 + j3, then the free joint",
    );
    let e = m.variable_id("j3").unwrap_err().to_string();
    assert_eq!(
        e,
        "joint 'j3' mimics 'j2' and cannot be set; set 'j2' instead"
    );
}

#[test]
fn numbers_as_real_files_write_them() {
    let (m, _) = load("numbers.urdf");
    assert_pose(
        &pose(&m, &[], "tip"),
        [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        [0.649, 0.5, -1e-8],
        0.0,
        "origin",
    );
    let tip = &m.links()[m.link_id("tip").unwrap().index()];
    let i = tip.inertial.as_ref().unwrap();
    assert_eq!(i.mass, 0.5);
    assert_eq!(i.inertia, [1e-8, 0.0, 0.0, 1e-8, 0.0, 0.649]);
    assert_eq!(i.origin.translation, [0.1, 0.0, 0.0]);
}

#[test]
fn elements_for_other_tools_are_ignored_and_data_kept() {
    let (m, warnings) = load("tolerated.urdf");
    assert_eq!(
        warnings,
        [
            "tolerated.urdf:11:23: warning: link 'base' <visual>: unknown geometry <capsule>; skipped",
            "tolerated.urdf:20:3: warning: joint 'j' is revolute but has no <limit>; loaded without limits",
        ]
    );
    assert_eq!(
        m.joints().len(),
        1,
        "the <joint> inside <gazebo> is not the robot's"
    );
    assert_eq!(m.variable_names(), ["j"]);
    assert!(m.variables()[0].limits.is_none());
    let base = &m.links()[0];
    assert_eq!(base.visuals.len(), 1);
    assert_eq!(base.visuals[0].name.as_deref(), Some("v"));
    assert_eq!(base.visuals[0].origin.translation, [0.0, 0.0, 0.1]);
    assert_eq!(
        base.visuals[0].shape,
        Shape::Cylinder {
            radius: 0.05,
            length: 0.2
        }
    );
    assert_eq!(
        base.collisions
            .iter()
            .map(|g| g.shape.clone())
            .collect::<Vec<_>>(),
        [
            Shape::Box {
                size: [1.0, 2.0, 3.0]
            },
            Shape::Sphere { radius: 0.5 }
        ]
    );
    let arm = &m.links()[1];
    assert_eq!(
        arm.visuals[0].shape,
        Shape::Mesh {
            filename: "package://robot/meshes/arm.stl".into(),
            scale: [0.001; 3]
        }
    );
    assert_eq!(
        arm.collisions[0].shape,
        Shape::Mesh {
            filename: "file:///opt/robot/arm.dae".into(),
            scale: [1.0; 3]
        }
    );
    let x = &m.joints()[0].extras;
    assert_eq!((x.damping, x.friction), (Some(0.5), Some(0.25)));
    assert_eq!(
        (x.calibration_rising, x.calibration_falling),
        (Some(0.1), Some(-0.1))
    );
    assert_eq!(
        (
            x.soft_lower_limit,
            x.soft_upper_limit,
            x.k_position,
            x.k_velocity
        ),
        (Some(-1.0), Some(1.0), Some(10.0), Some(5.0))
    );
    assert_eq!((x.effort, x.velocity), (None, None));
}

/// A serial chain of `n` revolute z joints, each after `Tx(a)`.
fn chain_urdf(n: usize, a: f64) -> String {
    let mut s = String::from("<robot name=\"chain\">\n<link name=\"l0\"/>\n");
    for i in 1..=n {
        s.push_str(&format!(
            "<link name=\"l{i}\"/><joint name=\"j{i}\" type=\"continuous\"><parent link=\"l{}\"/>\
             <child link=\"l{i}\"/><origin xyz=\"{a} 0 0\"/><axis xyz=\"0 0 1\"/></joint>\n",
            i - 1
        ));
    }
    s.push_str("</robot>\n");
    s
}

#[test]
fn a_deep_chain_of_ten_thousand_links_matches_the_planar_closed_form() {
    let n = 10_000;
    let m = urdf::load_str(&chain_urdf(n, 0.001), None).unwrap();
    let theta = 1e-4;
    let q = vec![theta; n];
    // Link n: position Σ_{k<n} a·(cos kθ, sin kθ), rotation Rz(nθ).
    let (mut x, mut y) = (0.0, 0.0);
    for k in 0..n {
        let (s, c) = (k as f64 * theta).sin_cos();
        x += 0.001 * c;
        y += 0.001 * s;
    }
    let (s, c) = (n as f64 * theta).sin_cos();
    assert_pose(
        &pose(&m, &q, &format!("l{n}")),
        [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
        [x, y, 0.0],
        1e-11,
        "link n",
    );
}

#[test]
fn a_wide_binary_tree_keeps_every_leaf() {
    // Depth 12: 8191 links, 4096 leaves, declared leaves first.
    let depth = 12;
    let count = (1usize << (depth + 1)) - 1;
    let mut s = String::from("<robot name=\"tree\">\n");
    for i in (0..count).rev() {
        s.push_str(&format!("<link name=\"n{i}\"/>\n"));
        if i > 0 {
            s.push_str(&format!(
                "<joint name=\"j{i}\" type=\"prismatic\"><parent link=\"n{}\"/><child link=\"n{i}\"/>\
                 <axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n",
                (i - 1) / 2
            ));
        }
    }
    s.push_str("</robot>\n");
    let m = urdf::load_str(&s, None).unwrap();
    assert_eq!(m.links()[0].name, "n0");
    assert_eq!(m.leaf_links().len(), 1 << depth);
    assert_eq!(m.dof(), count - 1);
    // Every leaf sits at the sum of the prismatic values on its path: depth · 0.01.
    let q = vec![0.01; count - 1];
    let mut data = m.data();
    m.forward_kinematics(&q, &mut data).unwrap();
    for leaf in m.leaf_links() {
        let z = data.o_m_link[leaf.index()].translation[2];
        assert!((z - depth as f64 * 0.01).abs() < 1e-14, "{z}");
    }
}

#[test]
fn deep_xml_nesting_is_refused_before_it_can_overflow_the_stack() {
    // roxmltree 0.20 recurses once per nesting level (up to 8 KiB of stack
    // per level in a debug build) and has no limit of its own; the front end
    // refuses more than 64 levels before parsing. Run on a 1 MiB stack.
    let nest = |depth: usize, tag: &str| {
        format!(
            "<robot name=\"r\"><link name=\"a\"/><gazebo>{}{}</gazebo></robot>",
            format!("<{tag}>").repeat(depth),
            format!("</{tag}>").repeat(depth)
        )
    };
    let deep = nest(200_000, "n");
    let allowed = nest(62, "n");
    let deep_visuals = format!(
        "<robot name=\"r\"><link name=\"a\">{}{}</link></robot>",
        "<visual>".repeat(100_000),
        "</visual>".repeat(100_000)
    );
    let unclosed = format!("<robot name=\"r\">{}", "<link>".repeat(1_000_000));
    let handle = std::thread::Builder::new()
        .stack_size(1024 * 1024)
        .spawn(move || {
            let e = urdf::load_str(&deep, None).unwrap_err().to_string();
            // <robot> and <gazebo> are levels 1 and 2; the 63rd <n> is level 65.
            let col = "<robot name=\"r\"><link name=\"a\"/><gazebo>".len() + 62 * 3 + 1;
            assert_eq!(
                e,
                format!("1:{col}: elements nested more than 64 deep; a URDF needs a handful")
            );
            let m = urdf::load_str(&allowed, None).unwrap();
            assert_eq!(m.links().len(), 1);
            for text in [&deep_visuals, &unclosed] {
                let e = urdf::load_str(text, None).unwrap_err().to_string();
                assert!(e.contains("nested more than 64 deep"), "{e}");
            }
        })
        .unwrap();
    handle.join().unwrap();
}

#[test]
fn a_byte_order_mark_and_windows_line_ends_are_fine_and_columns_still_count() {
    let text = "\u{feff}<?xml version=\"1.0\"?>\r\n<robot name=\"r\">\r\n  <link name=\"a\"/>\r\n  <link name=\"b\"/>\r\n  <joint name=\"j\" type=\"fixed\">\r\n    <parent link=\"a\"/>\r\n    <child link=\"b\"/>\r\n    <origin xyz=\"1 2\"/>\r\n  </joint>\r\n</robot>\r\n";
    let e = urdf::load_str(text, Some("crlf.urdf"))
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "crlf.urdf:8:18: joint 'j' <origin>: xyz needs 3 numbers, got 2"
    );
    let fixed = text.replace("\"1 2\"", "\"1 2 3\"");
    let m = urdf::load_str(&fixed, None).unwrap();
    assert_eq!(pose(&m, &[], "b").translation, [1.0, 2.0, 3.0]);
}

/// A link name of 88 000 characters (an 88 KB file), misspelt by the joint
/// that names it: the "did you mean" search filled a table of name length ×
/// name length cells (≈ 2.6 s of CPU in a release build at this size,
/// minutes in a debug one); it is linear now. The misspelt file gets its
/// located error with the right suggestion, the correct one loads.
#[test]
fn an_88_kb_link_name_misspelt_is_refused_in_linear_time() {
    let name = "a".repeat(88_000);
    let file = |child: &str| {
        format!(
            "<robot name=\"r\">\n<link name=\"base\"/>\n<link name=\"{name}\"/>\n\
             <joint name=\"j\" type=\"prismatic\"><parent link=\"base\"/><child link=\"{child}\"/>\
             <axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n</robot>\n"
        )
    };
    let typo = format!("{name}b");
    let e = urdf::load_str(&file(&typo), Some("huge.urdf"))
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("huge.urdf:4:68: joint 'j': child link 'aaaa"),
        "{}",
        &e[..100]
    );
    assert!(
        e.ends_with(&format!("does not exist (did you mean '{name}'?)")),
        "{}",
        &e[e.len() - 100..]
    );
    assert!(!e.contains('\n'));
    let model = urdf::load_str(&file(&name), Some("huge.urdf")).unwrap();
    let p = pose(&model, &[0.25], &name);
    assert_eq!(p.translation, [0.0, 0.0, 0.25]);
}
