//! MJCF features one at a time, each against a pose or value worked out by
//! hand from MuJoCo's documented semantics (not from fwdkin's code).

use fwdkin::frontend::mjcf;
use fwdkin::model::Shape;
use fwdkin::Model;
use std::f64::consts::{FRAC_PI_2, PI};

const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/mjcf");

fn load(xml: &str) -> Model {
    mjcf::load_str(xml, None).unwrap_or_else(|e| panic!("{e}"))
}

fn at(m: &Model, q: &[f64], frame: &str) -> [f64; 3] {
    m.frame_pose(q, frame)
        .unwrap_or_else(|e| panic!("{e}"))
        .translation
}

fn close(a: [f64; 3], b: [f64; 3]) -> bool {
    (0..3).all(|i| (a[i] - b[i]).abs() < 1e-12)
}

#[test]
fn compiler_angle_defaults_to_degrees() {
    let deg = load(
        r#"<mujoco><worldbody><body name="b" euler="0 0 90"><site name="s" pos="1 0 0"/></body></worldbody></mujoco>"#,
    );
    assert!(
        close(at(&deg, &[], "s"), [0.0, 1.0, 0.0]),
        "{:?}",
        at(&deg, &[], "s")
    );
    let rad = load(
        r#"<mujoco><compiler angle="radian"/><worldbody><body name="b" axisangle="0 0 1 1.5707963267948966"><site name="s" pos="1 0 0"/></body></worldbody></mujoco>"#,
    );
    assert!(close(at(&rad, &[], "s"), [0.0, 1.0, 0.0]));
    // A hinge's range and ref are angles too: range="-90 90" is ±π/2.
    let m = load(
        r#"<mujoco><worldbody><body name="b"><joint name="j" range="-90 90"/></body></worldbody></mujoco>"#,
    );
    let l = m.variables()[0].limits.unwrap();
    assert!((l.lower + FRAC_PI_2).abs() < 1e-15 && (l.upper - FRAC_PI_2).abs() < 1e-15);
}

#[test]
fn class_beats_childclass_beats_main_and_nested_classes_inherit() {
    let m = load(
        r#"<mujoco><default>
             <joint axis="1 0 0"/>
             <default class="A"><joint axis="0 1 0"/>
               <default class="B"><joint range="-1 1"/></default>
             </default>
             <default class="C"><joint axis="0 0 1"/></default>
           </default>
           <worldbody>
             <body name="plain"><joint name="j_main"/></body>
             <body name="a" childclass="A">
               <joint name="j_child"/>
               <joint name="j_nested" class="B"/>
               <joint name="j_class" class="C"/>
               <joint name="j_own" class="C" axis="1 1 0"/>
             </body>
           </worldbody></mujoco>"#,
    );
    let axis = |n: &str| m.joints()[m.joint_id(n).unwrap().index()].axis;
    assert_eq!(axis("j_main"), [1.0, 0.0, 0.0]);
    assert_eq!(axis("j_child"), [0.0, 1.0, 0.0]);
    assert_eq!(axis("j_nested"), [0.0, 1.0, 0.0], "B inherits A's axis");
    assert_eq!(
        axis("j_class"),
        [0.0, 0.0, 1.0],
        "an element's class beats the childclass"
    );
    let s = 0.5f64.sqrt();
    assert!(
        close(axis("j_own"), [s, s, 0.0]),
        "own attributes beat the class"
    );
    // Only B (autolimits) is limited.
    let limited: Vec<bool> = m.variables().iter().map(|v| v.limits.is_some()).collect();
    assert_eq!(limited, [false, false, true, false, false]);
}

#[test]
fn several_joints_in_one_body_apply_in_file_order() {
    // hinge z then slide x: body = Rz(q1)·Tx(q2); at (π/2, 1) the origin is at y = 1.
    let m = load(
        r#"<mujoco><compiler angle="radian"/><worldbody><body name="b">
        <joint name="h" axis="0 0 1"/><joint name="s" type="slide" axis="1 0 0"/>
        </body></worldbody></mujoco>"#,
    );
    assert!(close(at(&m, &[FRAC_PI_2, 1.0], "b"), [0.0, 1.0, 0.0]));
    assert_eq!(m.variable_names(), ["h", "s"]);
}

#[test]
fn a_hinge_turns_about_its_anchor_and_moves_by_qpos_minus_ref() {
    // Anchor (1, 0, 0): half a turn takes the body origin to (2, 0, 0).
    let m = load(
        r#"<mujoco><compiler angle="radian"/><worldbody><body name="b">
        <joint name="h" axis="0 0 1" pos="1 0 0"/></body></worldbody></mujoco>"#,
    );
    assert!(close(at(&m, &[PI], "b"), [2.0, 0.0, 0.0]));
    assert!(close(at(&m, &[FRAC_PI_2], "b"), [1.0, -1.0, 0.0]));
    // ref="90" (degrees): the body is where it is declared at qpos = π/2.
    let m = load(
        r#"<mujoco><worldbody><body name="b"><joint name="h" axis="0 0 1" ref="90"/>
        <site name="s" pos="1 0 0"/></body></worldbody></mujoco>"#,
    );
    assert!(close(at(&m, &[FRAC_PI_2], "s"), [1.0, 0.0, 0.0]));
    assert!(close(at(&m, &[0.0], "s"), [0.0, -1.0, 0.0]));
    // A slide's anchor does not matter; its ref is a length.
    let m = load(
        r#"<mujoco><worldbody><body name="b"><joint name="s" type="slide" axis="0 1 0" pos="5 5 5" ref="0.25"/></body></worldbody></mujoco>"#,
    );
    assert!(close(at(&m, &[1.0], "b"), [0.0, 0.75, 0.0]));
}

#[test]
fn frames_compose_and_pass_their_childclass() {
    let m = load(
        r#"<mujoco><default><default class="k"><site pos="0 0 1"/></default></default>
        <worldbody><frame pos="1 0 0" euler="0 0 90" childclass="k">
          <body name="b" pos="1 0 0"><site name="s"/></body>
        </frame></worldbody></mujoco>"#,
    );
    // world_T_b = T(1,0,0)·Rz(90°)·T(1,0,0): b at (1, 1, 0); the site 1 up from it.
    assert!(close(at(&m, &[], "b"), [1.0, 1.0, 0.0]));
    assert!(close(at(&m, &[], "s"), [1.0, 1.0, 1.0]));
}

#[test]
fn names_bare_when_unique_prefixed_when_shared_generated_when_missing() {
    let m = mjcf::load_file(&format!("{DATA}/features.xml")).unwrap();
    let names: Vec<&str> = m.frames().iter().map(|f| f.name.as_str()).collect();
    for n in [
        "world", "base", "b1", "s_main", "cam", "body:tip", "site:tip", "body_4", "site_4",
    ] {
        assert!(names.contains(&n), "{n} not in {names:?}");
    }
    assert!(!names.contains(&"tip"));
    assert_eq!(
        m.variable_names(),
        ["j_main", "j_a", "j_a_ref", "j_b", "j_c", "joint_5", "slider"]
    );
}

#[test]
fn keyframes_equalities_and_welded_bodies_of_the_panda() {
    let p = mjcf::read_file(&format!("{DATA}/panda.xml")).unwrap();
    assert_eq!(p.keyframes.len(), 1);
    assert_eq!(p.keyframes[0].name, "home");
    // The file's numbers as written (1.57079 is not π/2).
    let home: Vec<f64> = "0 0 0 -1.57079 0 1.57079 -0.7853 0.04 0.04"
        .split(' ')
        .map(|t| t.parse().unwrap())
        .collect();
    assert_eq!(p.keyframes[0].qpos, home);
    assert_eq!(p.qpos0, [0.0; 9]);
    assert_eq!(p.equalities.len(), 1);
    assert_eq!(
        p.equalities[0].linear_joint_coupling(),
        Some(("finger_joint1".into(), "finger_joint2".into(), 0.0, 1.0))
    );
    assert!(
        p.model.diagnostics().iter().any(|w| w
            .to_string()
            .contains("panda.xml:108:5: warning: <equality> joint")),
        "{:?}",
        p.model.diagnostics()
    );
    // link8 and hand have no joint: welded, their frames kept (MuJoCo would fuse them).
    let m = &p.model;
    assert!(m.frame_id("link8").is_ok() && m.frame_id("hand").is_ok());
    let q = [0.0; 9];
    let link7 = m.frame_pose(&q, "link7").unwrap();
    let link8 = m.frame_pose(&q, "link8").unwrap();
    let d = link7.inverse() * link8;
    assert!(close(d.translation, [0.0, 0.0, 0.107]));
}

#[test]
fn mesh_geoms_are_visuals_resolved_against_meshdir() {
    let m = mjcf::load_str(
        r#"<mujoco><compiler meshdir="assets"/><asset><mesh file="arm.stl" scale="2 2 2"/></asset>
           <worldbody><body name="b"><geom mesh="arm" pos="0 0 1"/><geom type="box" size="1 2 3"/></body></worldbody></mujoco>"#,
        Some("robots/r.xml"),
    )
    .unwrap();
    let l = &m.links()[m.link_id("b").unwrap().index()];
    assert_eq!(l.visuals.len(), 2);
    match &l.visuals[0].shape {
        Shape::Mesh { filename, scale } => {
            assert_eq!(filename, "robots/assets/arm.stl");
            assert_eq!(*scale, [2.0; 3]);
        }
        s => panic!("{s:?}"),
    }
    assert_eq!(l.visuals[0].origin.translation, [0.0, 0.0, 1.0]);
    assert_eq!(
        l.visuals[1].shape,
        Shape::Box {
            size: [2.0, 4.0, 6.0]
        }
    );
}
