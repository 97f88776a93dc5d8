//! DH tables derived from joint geometry reproduce the original chains' FK.

mod support;

use fwdkin::derive::{AxisRelation, DeriveOptions, SerialChain};
use fwdkin::elementary::ConstTransform;
use fwdkin::frontend::dh::{Convention, DhTable};
use fwdkin::model::{JointSpec, ModelBuilder};
use fwdkin::{JointType, Model, Pose};
use std::f64::consts::{FRAC_PI_2, PI};

use support::models::{assert_dh_params, dh_params, dh_robot, DH_ROBOTS, PUMA560_TEXTBOOK_DH};
use support::pose as pose4;

/// Largest tool-pose difference between the original chain (end frame `end`)
/// and the derived model (frame `tool`) over random configurations, with the
/// joints matched by name.
fn max_fk_diff(original: &Model, end: &str, derived: &Model, cases: usize) -> f64 {
    let mut rng = support::Rng::new(7);
    let mut worst: f64 = 0.0;
    for case in 0..cases {
        let q: Vec<f64> = original
            .variables()
            .iter()
            .map(|v| {
                if case == 0 {
                    0.0
                } else if v.angular {
                    rng.uniform(-PI, PI)
                } else {
                    rng.uniform(-0.5, 0.5)
                }
            })
            .collect();
        let qd: Vec<f64> = derived
            .variable_names()
            .iter()
            .map(|n| q[original.variable_id(n).unwrap().index()])
            .collect();
        let a = original.frame_pose(&q, end).unwrap();
        let b = derived.frame_pose(&qd, "tool").unwrap();
        worst = worst.max(a.max_abs_diff(&b));
    }
    worst
}

fn derive(model: &Model, end: Option<&str>, convention: Convention) -> (Model, DhTable) {
    let chain = SerialChain::extract(model, end).unwrap();
    let d = chain.dh(convention, &DeriveOptions::default()).unwrap();
    (d.table.to_model().unwrap(), d.table)
}

#[test]
fn dh_references_rederived_in_both_conventions_reproduce_fk() {
    for name in DH_ROBOTS {
        let (model, v) = dh_robot(name);
        // The front end matches the independent reference first.
        let case = &v["cases"][3];
        let q = support::floats(&case["q"]);
        let fk = model.frame_pose(&q, "tool").unwrap();
        assert!(fk.max_abs_diff(&pose4(&case["fkine"])) < 1e-9, "{name}");
        for conv in [Convention::Standard, Convention::Modified] {
            let (derived, table) = derive(&model, None, conv);
            let d = max_fk_diff(&model, "tool", &derived, 40);
            assert!(d < 1e-9, "{name} {conv:?}: {d:e}");
            // Names, limits and flips are kept.
            for (row, orig) in table.rows.iter().zip(model.joints()) {
                assert_eq!(row.name.as_deref(), Some(orig.name.as_str()));
                assert_eq!(row.limits, orig.limits, "{name}");
                assert_eq!(row.flip, orig.flip, "{name}");
            }
        }
    }
}

#[test]
fn puma560_gives_its_textbook_table() {
    // Corke's Puma: d1 = 0.6718 with the world frame at the floor. The world z
    // axis lies on joint 1's axis, so frame 0 is the world frame and d1 stays.
    let (model, _) = dh_robot("puma560");
    let (_, t) = derive(&model, None, Convention::Standard);
    assert_dh_params(&t, &PUMA560_TEXTBOOK_DH);
    assert_eq!(t.base.value, Pose::IDENTITY);
    assert!(t.tool.value.max_abs_diff(&Pose::IDENTITY) < 1e-12);
}

#[test]
fn ur5_gives_corkes_table_with_its_negative_a() {
    // The sign rule (x within 90° of the previous x) keeps every θ offset 0,
    // so the lengths a2, a3 come out negative, as Corke writes them.
    let (model, v) = dh_robot("ur5");
    let (_, t) = derive(&model, None, Convention::Standard);
    for (got, l) in dh_params(&t).iter().zip(v["links"].as_array().unwrap()) {
        let w = [
            l["offset"].as_f64().unwrap(),
            l["d"].as_f64().unwrap(),
            l["a"].as_f64().unwrap(),
            l["alpha"].as_f64().unwrap(),
        ];
        for k in 0..4 {
            assert!((got[k] - w[k]).abs() < 1e-12, "{got:?} vs {w:?}");
        }
    }
}

#[test]
fn puma560_standard_to_modified_gives_craigs_table() {
    // Craig's Puma 560 (Introduction to Robotics, 3rd ed., Fig. 3.21):
    // α_{i-1} = 0, −π/2, 0, −π/2, π/2, −π/2; a_{i-1} = 0, 0, a2, a3, 0, 0;
    // d = 0, 0, d3, d4, 0, 0 — up to the signs of Corke's alphas, which the
    // modified table inherits (his standard α are +π/2, 0, −π/2, π/2, −π/2).
    let (model, _) = dh_robot("puma560");
    let (_, t) = derive(&model, None, Convention::Modified);
    let p = dh_params(&t);
    let a: Vec<f64> = p.iter().map(|r| r[2]).collect();
    let alpha: Vec<f64> = p.iter().map(|r| r[3]).collect();
    let d: Vec<f64> = p.iter().map(|r| r[1]).collect();
    let close = |x: &[f64], y: &[f64]| x.iter().zip(y).all(|(a, b)| (a - b).abs() < 1e-12);
    assert!(close(&a, &[0.0, 0.0, 0.4318, 0.0203, 0.0, 0.0]), "{a:?}");
    assert!(
        close(
            &alpha,
            &[0.0, FRAC_PI_2, 0.0, -FRAC_PI_2, FRAC_PI_2, -FRAC_PI_2]
        ),
        "{alpha:?}"
    );
    assert!(
        close(&d, &[0.67183, 0.0, 0.15005, 0.4318, 0.0, 0.0]),
        "{d:?}"
    );
}

/// A chain of revolute/prismatic joints, each given by its joint frame in
/// the previous one and its local axis.
fn hand_chain(joints: &[(JointType, Pose, [f64; 3])], tool: Pose) -> Model {
    let mut b = ModelBuilder::new("hand");
    b.add_named_link("l0");
    for (i, (t, origin, axis)) in joints.iter().enumerate() {
        b.add_named_link(format!("l{}", i + 1));
        b.add_joint(
            JointSpec::of_type(format!("j{}", i + 1), *t)
                .between(format!("l{i}"), format!("l{}", i + 1))
                .origin(ConstTransform::from_pose(*origin))
                .axis(*axis),
        );
    }
    b.add_frame(
        "tool",
        format!("l{}", joints.len()),
        ConstTransform::from_pose(tool),
    );
    b.build().unwrap()
}

fn relations_and_fk(model: &Model, tol: f64) -> Vec<AxisRelation> {
    let chain = SerialChain::extract(model, None).unwrap();
    let opts = DeriveOptions { tolerance: tol };
    let mut rel = Vec::new();
    for conv in [Convention::Standard, Convention::Modified] {
        let d = chain.dh(conv, &opts).unwrap();
        let derived = d.table.to_model().unwrap();
        let diff = max_fk_diff(model, "tool", &derived, 40);
        assert!(diff < 1e-9, "{conv:?}: {diff:e}");
        rel = d.relations;
    }
    rel
}

const R: JointType = JointType::Revolute;
const P: JointType = JointType::Prismatic;

#[test]
fn each_axis_relation_is_found_and_reproduces_fk() {
    let rpy = Pose::from_rpy;
    let t = Pose::trans;
    // skew, parallel, intersecting, coincident, then the end frame.
    let m = hand_chain(
        &[
            (R, t(0.1, -0.2, 0.3) * rpy(0.2, 0.1, -0.4), [0.0, 0.0, 1.0]),
            (R, t(0.3, 0.2, 0.1) * rpy(1.1, 0.0, 0.0), [0.0, 0.0, 1.0]),
            (R, t(0.0, 0.4, 0.0), [0.0, 0.0, 1.0]),
            (R, t(0.0, 0.0, 0.2) * rpy(0.0, 0.7, 0.0), [0.0, 0.0, 1.0]),
            (R, t(0.0, 0.0, 0.35), [0.0, 0.0, 1.0]),
        ],
        t(0.05, 0.0, 0.1) * rpy(0.3, -0.2, 0.1),
    );
    let rel = relations_and_fk(&m, 1e-9);
    use AxisRelation::*;
    assert_eq!(&rel[..4], &[Skew, Parallel, Intersecting, Coincident]);
}

#[test]
fn general_axes_and_flips_and_offsets_reproduce_fk() {
    let mut m = hand_chain(
        &[
            (R, Pose::trans(0.2, 0.0, 0.1), [0.3, -0.5, 0.8]),
            (P, Pose::from_rpy(0.4, 0.2, 0.0), [0.0, 1.0, 1.0]),
            (R, Pose::trans(0.1, 0.1, 0.4), [-1.0, 0.0, 0.0]),
            (R, Pose::trans(0.0, -0.3, 0.0), [0.0, -1.0, 0.0]),
        ],
        Pose::trans(0.0, 0.0, 0.12),
    );
    // Build again with offsets and flips on two joints.
    let mut b = ModelBuilder::new("flip");
    b.add_named_link("l0");
    for (i, j) in m.joints().iter().enumerate() {
        b.add_named_link(format!("l{}", i + 1));
        let mut s = JointSpec::of_type(j.name.clone(), j.joint_type)
            .between(format!("l{i}"), format!("l{}", i + 1))
            .origin(j.origin.clone())
            .axis(j.axis);
        s.flip = i % 2 == 0;
        s.offset = 0.3 * (i as f64 + 1.0);
        b.add_joint(s.with_limits(-1.0, 1.0));
    }
    b.add_frame(
        "tool",
        "l4",
        ConstTransform::from_pose(Pose::trans(0.0, 0.0, 0.12)),
    );
    m = b.build().unwrap();
    relations_and_fk(&m, 1e-9);
}

#[test]
fn prismatic_axes_are_placed_to_zero_the_lengths() {
    // Stanford-like: R (z), R (y, off the first axis), P along the new z
    // placed far off, then a wrist R on a line parallel to the slide.
    let m = hand_chain(
        &[
            (R, Pose::trans(0.0, 0.0, 0.4), [0.0, 0.0, 1.0]),
            (
                R,
                Pose::trans(0.0, 0.15, 0.0) * Pose::rot_x(-FRAC_PI_2),
                [0.0, 0.0, 1.0],
            ),
            (P, Pose::trans(0.3, 0.3, 0.0), [1.0, 0.0, 0.0]),
            (R, Pose::trans(-0.3, -0.3, 0.2), [1.0, 0.0, 0.0]),
        ],
        Pose::trans(0.0, 0.0, 0.1),
    );
    let chain = SerialChain::extract(&m, None).unwrap();
    let d = chain
        .dh(Convention::Standard, &DeriveOptions::default())
        .unwrap();
    let p = dh_params(&d.table);
    // The slide's line coincides with the wrist axis and meets joint 2's axis:
    // a2 = 0 (intersecting), a3 = 0 and α3 = 0 (coincident).
    assert_eq!(d.relations[1], AxisRelation::Intersecting);
    assert_eq!(d.relations[2], AxisRelation::Coincident);
    assert_eq!((p[1][2], p[2][2], p[2][3]), (0.0, 0.0, 0.0));
    relations_and_fk(&m, 1e-9);
}

#[test]
fn nearly_parallel_axes_within_tolerance_still_reproduce_fk() {
    let m = hand_chain(
        &[
            (R, Pose::IDENTITY, [0.0, 0.0, 1.0]),
            (
                R,
                Pose::trans(0.5, 0.0, 0.0) * Pose::rot_y(1e-11),
                [0.0, 0.0, 1.0],
            ),
            (R, Pose::trans(0.4, 1e-12, 0.0), [0.0, 0.0, 1.0]),
        ],
        Pose::trans(0.3, 0.0, 0.0),
    );
    let rel = relations_and_fk(&m, 1e-9);
    assert_eq!(rel[0], AxisRelation::Parallel);
    // Nearly intersecting (1e-11 apart): intersecting, a = 0, FK still matches.
    let near = hand_chain(
        &[
            (R, Pose::IDENTITY, [0.0, 0.0, 1.0]),
            (
                R,
                Pose::trans(1e-11, 0.0, 0.3) * Pose::rot_x(FRAC_PI_2),
                [0.0, 0.0, 1.0],
            ),
            (R, Pose::trans(0.4, 0.0, 0.0), [0.0, 0.0, 1.0]),
        ],
        Pose::trans(0.3, 0.0, 0.0),
    );
    let rel = relations_and_fk(&near, 1e-9);
    assert_eq!(rel[0], AxisRelation::Intersecting);
    let chain = SerialChain::extract(&near, None).unwrap();
    let bad = chain.dh(
        Convention::Standard,
        &DeriveOptions {
            tolerance: f64::NAN,
        },
    );
    assert!(bad.unwrap_err().to_string().contains("tolerance"));
    // With a tighter tolerance the first two axes meet 5e10 m away: the
    // tolerance is what keeps such tables usable.
    let chain = SerialChain::extract(&m, None).unwrap();
    let d = chain
        .dh(Convention::Standard, &DeriveOptions { tolerance: 1e-13 })
        .unwrap();
    assert_eq!(d.relations[0], AxisRelation::Intersecting);
    assert!(dh_params(&d.table)[0][1].abs() > 1e10);
}

#[test]
fn planar2r_with_the_lectures_tool_frame_keeps_a2_in_the_table() {
    // The tool frame's z (approach) runs along link 2, across the last axis:
    // the last link's length stays a2 and the tool is the lecture's rotation
    // (n = z0, a along link 2), T_be(0) = [[0, 0, 1, 2], [0, -1, 0, 0], [1, 0, 0, 0]].
    let m = fwdkin::builtin::load("planar2r").unwrap();
    let (derived, t) = derive(&m, None, Convention::Standard);
    assert_eq!(dh_params(&t), [[0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 1.0, 0.0]]);
    let want = Pose::new(
        [[0.0, 0.0, 1.0], [0.0, -1.0, 0.0], [1.0, 0.0, 0.0]],
        [0.0; 3],
    );
    assert!(
        t.tool.value.max_abs_diff(&want) < 1e-15,
        "{:?}",
        t.tool.value
    );
    assert!(max_fk_diff(&m, "tool", &derived, 20) < 1e-12);
}
