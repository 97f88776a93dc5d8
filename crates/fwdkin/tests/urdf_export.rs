//! URDF export: any model written as URDF loads back to the same forward
//! kinematics for every frame, with the same variables; a URDF round-trips
//! to an equivalent URDF.

mod support;

use fwdkin::elementary::{ConstTransform, Elementary};
use fwdkin::export::urdf::to_urdf;
use fwdkin::expr::{Expr, Params};
use fwdkin::frontend::dh::{Convention, DhRow, DhTable};
use fwdkin::frontend::urdf;
use fwdkin::model::{JointSpec, JointType, Link};
use fwdkin::{Model, ModelBuilder, Pose};

/// Exports `model`, loads the text back, and checks every frame's pose at
/// the zero configuration and 20 random ones. Returns the loaded model.
fn round_trip(model: &Model, tol: f64) -> Model {
    let text = to_urdf(model).unwrap().text;
    let back = urdf::load_str(&text, Some("exported.urdf"))
        .unwrap_or_else(|e| panic!("{}: {e}\n{text}", model.name()));
    let warnings = back.diagnostics();
    assert_eq!(back.name(), model.name());
    assert_eq!(back.variable_names(), model.variable_names(), "{text}");
    // fwdkin's own output loads without a single warning.
    assert!(warnings.is_empty(), "{warnings:?}\n{text}");
    // Every <limit> carries effort and velocity; no revolute joint lacks one.
    let doc = roxmltree::Document::parse(&text).unwrap();
    for j in doc.descendants().filter(|n| n.has_tag_name("joint")) {
        let limit = j.children().find(|c| c.has_tag_name("limit"));
        if let Some(l) = limit {
            assert!(
                l.has_attribute("effort") && l.has_attribute("velocity"),
                "{text}"
            );
        }
        if matches!(j.attribute("type"), Some("revolute" | "prismatic")) {
            assert!(limit.is_some(), "{text}");
        }
    }
    let mut rng = support::Rng::new(7);
    let (mut da, mut db) = (model.data(), back.data());
    for case in 0..21 {
        let q: Vec<f64> = (0..model.dof())
            .map(|_| {
                if case == 0 {
                    0.0
                } else {
                    rng.uniform(-2.0, 2.0)
                }
            })
            .collect();
        model.forward_kinematics(&q, &mut da).unwrap();
        back.forward_kinematics(&q, &mut db).unwrap();
        for (f, frame) in model.frames().iter().enumerate() {
            let g = back.frame_id(&frame.name).unwrap();
            let d = da.o_m_frame[f].max_abs_diff(&db.o_m_frame[g.index()]);
            assert!(
                d < tol,
                "{} frame {}: off by {d:e} at {q:?}\n{text}",
                model.name(),
                frame.name
            );
        }
    }
    back
}

#[test]
fn every_builtin_model_exports_to_the_same_fk() {
    for name in fwdkin::builtin::names() {
        let model = fwdkin::builtin::load(&name).unwrap();
        round_trip(&model, 1e-12);
    }
}

#[test]
fn planar2r_exports_its_dh_frames_and_tool() {
    let model = fwdkin::load("builtin:planar2r").unwrap();
    let back = round_trip(&model, 1e-12);
    for f in model.frames() {
        assert!(back.frame_id(&f.name).is_ok(), "{}", f.name);
    }
    // The tool frame of the lecture: n = z0, a along the last link.
    let p = back
        .frame_pose(&[std::f64::consts::FRAC_PI_2, 0.0], "tool")
        .unwrap();
    assert!((p.translation[1] - 2.0).abs() < 1e-15, "{p:?}");
}

fn dh_table(convention: Convention) -> DhTable {
    let mut rows = vec![
        DhRow::revolute(0.3, 0.1, std::f64::consts::FRAC_PI_2)
            .with_offset(0.2)
            .with_limits(-2.0, 2.0),
        DhRow::prismatic(-std::f64::consts::FRAC_PI_2, 0.05, -0.4).with_limits(0.0, 0.5),
        DhRow::revolute(0.0, 0.7, 0.0),
    ];
    rows[1].d = Expr::Num(0.15);
    rows[2].flip = true;
    rows[2].theta = Expr::Num(0.1);
    rows[0].a = Expr::param("l1");
    let mut t = DhTable::new(format!("dh_{convention:?}"), convention, rows);
    t.params.insert("l1".into(), 0.25);
    t.base = ConstTransform::from_pose(Pose::trans(0.0, 0.0, 0.5) * Pose::rot_z(0.3));
    t.tool = ConstTransform::from_sequence(
        vec![Elementary::tz(0.1), Elementary::rx(Expr::Pi)],
        &Params::new(),
    )
    .0;
    t
}

#[test]
fn dh_tables_with_offsets_flips_base_and_tool_export_exactly() {
    for conv in [Convention::Standard, Convention::Modified] {
        let model = dh_table(conv).to_model().unwrap();
        let back = round_trip(&model, 1e-12);
        // Limits stay on the same variables.
        for (a, b) in model.variables().iter().zip(back.variables()) {
            assert_eq!(a.limits, b.limits, "{}", a.name);
        }
    }
}

#[test]
fn a_model_with_unbound_parameters_cannot_be_written() {
    let mut t = dh_table(Convention::Standard);
    t.params.clear();
    let model = t.to_model().unwrap();
    let e = to_urdf(&model).unwrap_err().to_string();
    assert!(e.starts_with("parameters without a value: l1"), "{e}");
}

/// A tree with every joint type, offsets, flips, mimics, internal links,
/// extra frames, a non-identity base and a name that a generated one would take.
fn everything() -> Model {
    let mut b = ModelBuilder::new("every<thing>&");
    b.add_named_link("root");
    b.add_link(Link::new("hidden"), false);
    for n in ["spun", "free", "flat", "follower", "slider", "hidden_body"] {
        b.add_named_link(n);
    }
    let (origin, _) = ConstTransform::from_sequence(
        vec![
            Elementary::rz(0.4),
            Elementary::tx(0.3),
            Elementary::ry(-1.2),
        ],
        &Params::new(),
    );
    let mut screw = JointSpec::of_type("screw", JointType::Helical { pitch: 0.05 })
        .between("hidden", "spun")
        .origin(origin.clone())
        .axis([0.0, 0.6, 0.8]);
    screw.offset = 0.3;
    screw.flip = true;
    screw.limits = Some(fwdkin::Limits {
        lower: -3.0,
        upper: 3.0,
    });
    // Declared before the joint that carries its parent (variable order ≠ tree order).
    b.add_joint(screw);
    let mut hinge = JointSpec::of_type("hinge", JointType::Revolute)
        .between("root", "hidden")
        .origin(ConstTransform::from_pose(
            Pose::trans(0.0, 0.1, 0.2) * Pose::rot_x(0.5),
        ))
        .axis([1.0, 1.0, 0.0])
        .with_limits(-1.0, 1.0);
    hinge.offset = -0.7;
    hinge.extras.effort = Some(12.0);
    hinge.extras.damping = Some(0.1);
    b.add_joint(hinge);
    b.add_joint(
        JointSpec::of_type("float", JointType::Floating)
            .between("root", "free")
            .origin(ConstTransform::from_pose(Pose::trans(1.0, 0.0, 0.0)))
            .axis([0.0; 3]),
    );
    b.add_joint(
        JointSpec::of_type("plane", JointType::Planar)
            .between("free", "flat")
            .origin(origin)
            .axis([0.0, 0.6, 0.8]),
    );
    let mut follower = JointSpec::of_type("follower", JointType::Continuous)
        .between("spun", "follower")
        .origin(ConstTransform::from_pose(Pose::trans(0.0, 0.0, 0.3)))
        .axis([0.0, 0.0, 1.0]);
    follower.mimic = Some(("hinge".into(), -1.5, 0.25));
    follower.flip = true;
    follower.offset = 0.1;
    b.add_joint(follower);
    let mut slider = JointSpec::of_type("slider", JointType::Prismatic)
        .between("follower", "slider")
        .origin(ConstTransform::identity())
        .axis([0.0, 0.0, -2.0]);
    slider.offset = 0.05;
    b.add_joint(slider);
    b.add_joint(
        JointSpec::of_type("to_hidden_body", JointType::Fixed)
            .between("slider", "hidden_body")
            .origin(ConstTransform::from_pose(Pose::rot_y(
                std::f64::consts::FRAC_PI_2,
            )))
            .axis([0.0; 3]),
    );
    b.add_frame(
        "tcp",
        "slider",
        ConstTransform::from_pose(Pose::trans(0.0, 0.0, 0.12)),
    );
    b.add_frame("alias", "slider", ConstTransform::identity());
    b.add_frame(
        "camera",
        "hidden",
        ConstTransform::from_pose(Pose::rot_z(1.0) * Pose::trans(0.1, 0.0, 0.0)),
    );
    b.set_base(ConstTransform::from_pose(
        Pose::trans(0.0, 0.0, 0.8) * Pose::rot_x(0.2),
    ));
    b.build().unwrap()
}

#[test]
fn every_joint_type_offset_flip_mimic_and_frame_exports_to_the_same_fk() {
    let model = everything();
    assert_eq!(
        model.variable_names(),
        [
            "screw",
            "hinge",
            "float/x",
            "float/y",
            "float/z",
            "float/roll",
            "float/pitch",
            "float/yaw",
            "plane/x",
            "plane/y",
            "plane/theta",
            "slider"
        ]
    );
    let back = round_trip(&model, 1e-12);
    let text = to_urdf(&model).unwrap().text;
    assert!(
        text.contains("<robot name=\"every&lt;thing&gt;&amp;\">"),
        "{text}"
    );
    // The internal link gets a generated name that does not take "hidden_body".
    assert!(text.contains("<link name=\"hidden_body_2\"/>"), "{text}");
    assert!(back.frame_id("hidden_body").is_ok());
    // Types, limits and extras survive; the helical joint is a revolute one
    // followed by a prismatic mimic.
    let j = |m: &Model, n: &str| m.joints()[m.joint_id(n).unwrap().index()].clone();
    assert_eq!(j(&back, "screw").joint_type, JointType::Revolute);
    assert_eq!(j(&back, "screw_pitch").joint_type, JointType::Prismatic);
    assert_eq!(j(&back, "float").joint_type, JointType::Floating);
    assert_eq!(j(&back, "plane").joint_type, JointType::Planar);
    assert_eq!(j(&back, "hinge").limits, j(&model, "hinge").limits);
    // The unknown velocity is written as 0 (URDF tools require it).
    let mut hinge = j(&model, "hinge").extras;
    hinge.velocity = Some(0.0);
    assert_eq!(j(&back, "hinge").extras, hinge);
    let f = j(&back, "follower").mimic.unwrap();
    assert_eq!(back.joint(f.joint()).unwrap().name, "hinge");
    assert_eq!((f.multiplier, f.offset), (-1.5, 0.25));
    assert!(back.variable_id("follower").is_err());
}

#[test]
fn every_robot_round_trips_to_an_equivalent_urdf() {
    for file in &support::urdf_files(&[
        "urdf/joint_types.urdf",
        "urdf/axes.urdf",
        "urdf/mimic_chain.urdf",
        "urdf/numbers.urdf",
        "urdf/tolerated.urdf",
    ]) {
        let model = urdf::load_file(&support::data(file)).unwrap();
        let back = round_trip(&model, 1e-12);
        // Equivalent: the same links, joints, limits, mimics and kept data;
        // no generated links (every URDF link is a frame).
        assert_eq!(back.links().len(), model.links().len(), "{file}");
        let followed = |m: &Model, j: &fwdkin::Joint| {
            j.mimic.map(|mm| {
                (
                    m.joint(mm.joint()).unwrap().name.clone(),
                    mm.multiplier,
                    mm.offset,
                )
            })
        };
        for a in model.joints() {
            let b = &back.joints()[back.joint_id(&a.name).unwrap().index()];
            // A revolute joint without limits is written as continuous.
            let expected_type = match (a.joint_type, a.limits) {
                (JointType::Revolute, None) => JointType::Continuous,
                (t, _) => t,
            };
            assert_eq!(expected_type, b.joint_type, "{file} {}", a.name);
            assert_eq!(a.limits, b.limits, "{file} {}", a.name);
            assert_eq!(followed(&model, a), followed(&back, b), "{file} {}", a.name);
            // Unknown effort and velocity are written as 0 (URDF tools require both).
            let mut extras = a.extras.clone();
            let has_limit = b.extras.effort.is_some() || b.extras.velocity.is_some();
            if has_limit {
                extras.effort = extras.effort.or(Some(0.0));
                extras.velocity = extras.velocity.or(Some(0.0));
            }
            assert_eq!(extras, b.extras, "{file} {}", a.name);
            assert_eq!(
                a.origin, b.origin,
                "{file} {}: origins keep their numbers",
                a.name
            );
            assert_eq!(
                model.link(a.parent()).unwrap().name,
                back.link(b.parent()).unwrap().name,
                "{file} {}",
                a.name
            );
            let d = (0..3)
                .map(|k| (a.axis[k] - b.axis[k]).abs())
                .fold(0.0, f64::max);
            assert!(d < 1e-15, "{file} {}", a.name);
        }
        for a in model.links() {
            let b = &back.links()[back.link_id(&a.name).unwrap().index()];
            assert_eq!(a.visuals.len(), b.visuals.len());
            assert_eq!(a.collisions.len(), b.collisions.len());
            for (ga, gb) in a
                .visuals
                .iter()
                .chain(&a.collisions)
                .zip(b.visuals.iter().chain(&b.collisions))
            {
                assert_eq!(ga.shape, gb.shape, "{file} {}", a.name);
                assert_eq!(ga.name, gb.name);
                assert!(ga.origin.max_abs_diff(&gb.origin) < 1e-15);
            }
            match (&a.inertial, &b.inertial) {
                (Some(x), Some(y)) => {
                    assert_eq!((x.mass, x.inertia), (y.mass, y.inertia));
                    assert!(x.origin.max_abs_diff(&y.origin) < 1e-15);
                }
                (None, None) => {}
                _ => panic!("{file} {}: inertial lost", a.name),
            }
        }
        // And writing the loaded-back model gives the same joints again.
        let twice = to_urdf(&back).unwrap().text;
        let again = urdf::load_str(&twice, None).unwrap();
        assert_eq!(again.joints(), back.joints(), "{file}");
    }
}

#[test]
fn names_with_markup_and_dashes_survive_and_control_characters_are_refused() {
    let mut b = ModelBuilder::new("a---b <&> \"q\" 'x'");
    b.add_named_link("l--0").add_named_link("l&1");
    b.add_joint(
        JointSpec::of_type("j<1>", JointType::Continuous)
            .between("l--0", "l&1")
            .origin(ConstTransform::identity())
            .axis([0.0, 0.0, 1.0]),
    );
    let model = b.build().unwrap();
    let back = round_trip(&model, 1e-15);
    assert_eq!(back.name(), "a---b <&> \"q\" 'x'");
    let mut b = ModelBuilder::new("bell\u{7}");
    b.add_named_link("a");
    let e = to_urdf(&b.build().unwrap()).unwrap_err().to_string();
    assert_eq!(
        e,
        "cannot write \"bell\\u{7}\" as URDF: XML cannot hold its control characters"
    );
}
