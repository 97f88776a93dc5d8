//! The geometric and analytical Jacobians against central finite differences
//! of FK and textbook closed forms; redundancy analysis of arms and
//! degenerate chains.

#![allow(clippy::needless_range_loop)] // index loops read as the formulas

mod support;

use fwdkin::analysis::{analyze, check_planar, planar_coordinates, AnalysisOptions, Task};
use fwdkin::elementary::ConstTransform;
use fwdkin::frontend::dh::{Convention, DhRow, DhTable};
use fwdkin::jacobian::{Jacobian, Reference};
use fwdkin::model::{JointSpec, JointType, ModelBuilder};
use fwdkin::orientation::{Representation, Rpy, Zyz};
use fwdkin::{Model, Pose};
use support::models::{dh_robot, DH_ROBOTS};
use support::{fd_jacobian, Rng, URDF_ROBOTS};

fn assert_close_to_fd(m: &Model, q: &[f64], frame: fwdkin::FrameId, what: &str) {
    let j = m.jacobian(q, frame, Reference::WorldAligned).unwrap();
    let fd = fd_jacobian(m, q, frame);
    for (k, c) in fd.iter().enumerate() {
        for r in 0..6 {
            let d = (j.get(r, k) - c[r]).abs();
            assert!(
                d < 1e-6,
                "{what}: J[{r}][{k}] = {} vs finite differences {} at q = {q:?}",
                j.get(r, k),
                c[r]
            );
        }
    }
}

#[test]
fn jacobian_matches_finite_differences_on_the_dh_reference_robots() {
    let mut rng = Rng::new(11);
    for name in DH_ROBOTS {
        let (m, _) = dh_robot(name);
        for f in m.frame_ids() {
            for _ in 0..10 {
                let q = rng.config_in(&m, 3.1);
                assert_close_to_fd(
                    &m,
                    &q,
                    f,
                    &format!("{name} frame {}", m.frames()[f.index()].name),
                );
            }
        }
    }
}

/// One chain with every joint type: a tilted revolute, a helical joint, a
/// flipped prismatic one with an offset, a floating joint, a tilted planar
/// joint and a revolute mimic of the first joint; a branch; a tool frame.
fn every_joint_type() -> Model {
    let mut b = ModelBuilder::new("all");
    for l in ["base", "l1", "l2", "l3", "l4", "l5", "l6", "side"] {
        b.add_named_link(l);
    }
    let at = |x: f64, y: f64, z: f64, r: f64, p: f64, yw: f64| {
        ConstTransform::from_pose(Pose::trans(x, y, z) * Pose::from_rpy(r, p, yw))
    };
    b.add_joint(
        JointSpec::of_type("j1", JointType::Revolute)
            .between("base", "l1")
            .origin(at(0.0, 0.0, 0.3, 0.2, 0.0, 0.0))
            .axis([0.3, 0.4, 1.0]),
    );
    b.add_joint(
        JointSpec::of_type("j2", JointType::Helical { pitch: 0.05 })
            .between("l1", "l2")
            .origin(at(0.2, 0.1, 0.0, 0.0, 0.7, 0.0))
            .axis([0.0, 1.0, 0.0]),
    );
    let mut j3 = JointSpec::of_type("j3", JointType::Prismatic)
        .between("l2", "l3")
        .origin(at(0.0, 0.3, 0.1, 0.1, 0.2, 0.3))
        .axis([1.0, 0.0, 1.0]);
    j3.flip = true;
    j3.offset = 0.1;
    b.add_joint(j3);
    b.add_joint(
        JointSpec::of_type("j4", JointType::Floating)
            .between("l3", "l4")
            .origin(at(0.1, 0.0, 0.0, 0.0, 0.0, 0.4))
            .axis([0.0; 3]),
    );
    b.add_joint(
        JointSpec::of_type("j5", JointType::Planar)
            .between("l4", "l5")
            .origin(at(0.0, 0.0, 0.2, 0.3, 0.0, 0.0))
            .axis([0.0, 0.6, 0.8]),
    );
    let mut j6 = JointSpec::of_type("j6", JointType::Revolute)
        .between("l5", "l6")
        .origin(at(0.25, 0.0, 0.0, 0.0, 0.0, 0.0))
        .axis([0.0, 0.0, 1.0]);
    j6.mimic = Some(("j1".into(), -1.5, 0.2));
    j6.flip = true;
    b.add_joint(j6);
    b.add_joint(
        JointSpec::of_type("js", JointType::Continuous)
            .between("l1", "side")
            .origin(at(0.0, 0.5, 0.0, 0.0, 0.0, 0.0))
            .axis([1.0, 0.0, 0.0]),
    );
    b.add_frame("tool", "l6", at(0.1, 0.05, 0.2, 0.5, -0.3, 0.8));
    b.build().unwrap()
}

#[test]
fn jacobian_matches_finite_differences_for_every_joint_type_and_mimic() {
    let m = every_joint_type();
    assert_eq!(m.dof(), 1 + 1 + 1 + 6 + 3 + 1);
    let mut rng = Rng::new(12);
    for _ in 0..30 {
        let q: Vec<f64> = (0..m.dof()).map(|_| rng.uniform(-1.2, 1.2)).collect();
        for f in m.frame_ids() {
            assert_close_to_fd(&m, &q, f, &format!("frame {}", m.frames()[f.index()].name));
        }
    }
    // The side branch's variable does not move the tool.
    let tool = m.frame_id("tool").unwrap();
    let j = m
        .jacobian(&[0.3; 13], tool, Reference::WorldAligned)
        .unwrap();
    let side = m.variable_id("js").unwrap().index();
    assert_eq!(j.column(side), [0.0; 6]);
}

#[test]
fn jacobian_in_the_frame_is_the_world_one_rotated() {
    let (m, _) = dh_robot("puma560");
    let tool = m.frame_id("tool").unwrap();
    let q = [0.1, 0.5, -0.7, 0.3, 0.9, -0.4];
    let jw = m.jacobian(&q, tool, Reference::WorldAligned).unwrap();
    let jf = m.jacobian(&q, tool, Reference::Local).unwrap();
    let r = m.frame_pose(&q, tool).unwrap().rotation;
    for k in 0..6 {
        let (w, f) = (jw.column(k), jf.column(k));
        for part in [0, 3] {
            for i in 0..3 {
                // R · J_frame = J_world.
                let v: f64 = (0..3).map(|l| r[i][l] * f[part + l]).sum();
                assert!((v - w[part + i]).abs() < 1e-14);
            }
        }
    }
}

#[test]
fn allocation_free_variant_reuses_buffers_and_checks_them() {
    let (m, _) = dh_robot("stanford");
    let tool = m.frame_id("tool").unwrap();
    let mut data = m.data();
    let mut j = Jacobian::zeros(6);
    let q = [0.2, -0.3, 0.4, 0.5, -0.6, 0.7];
    let p = m
        .jacobian_into(&q, tool, Reference::WorldAligned, &mut data, &mut j)
        .unwrap();
    assert!(p.max_abs_diff(&m.frame_pose(&q, tool).unwrap()) < 1e-15);
    assert_eq!(j, m.jacobian(&q, tool, Reference::WorldAligned).unwrap());
    let mut wrong = Jacobian::zeros(5);
    assert!(m
        .jacobian_into(&q, tool, Reference::WorldAligned, &mut data, &mut wrong)
        .is_err());
    let e = m
        .jacobian(&[0.0; 5], tool, Reference::WorldAligned)
        .unwrap_err()
        .to_string();
    assert!(e.contains("expected 6 joint values"), "{e}");
    let e = m
        .jacobian(
            &[0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0],
            tool,
            Reference::WorldAligned,
        )
        .unwrap_err();
    assert!(e.to_string().contains("not finite"));
}

fn planar3(a: [f64; 3]) -> Model {
    let rows = a.iter().map(|&ai| DhRow::revolute(0.0, ai, 0.0)).collect();
    DhTable::new("planar3r", Convention::Standard, rows)
        .to_model()
        .unwrap()
}

#[test]
fn planar_three_link_matches_the_closed_form() {
    let a = [0.5, 0.4, 0.3];
    let m = planar3(a);
    check_planar(&m, None).unwrap();
    let tool = m.frame_id("tool").unwrap();
    let mut rng = Rng::new(13);
    for _ in 0..100 {
        let t: Vec<f64> = (0..3).map(|_| rng.uniform(-3.1, 3.1)).collect();
        let (t1, t12, t123) = (t[0], t[0] + t[1], t[0] + t[1] + t[2]);
        let x = planar_coordinates(&m.frame_pose(&t, tool).unwrap());
        let px = a[0] * t1.cos() + a[1] * t12.cos() + a[2] * t123.cos();
        let py = a[0] * t1.sin() + a[1] * t12.sin() + a[2] * t123.sin();
        let phi = (t123.sin()).atan2(t123.cos());
        assert!(
            (x[0] - px).abs() < 1e-14 && (x[1] - py).abs() < 1e-14,
            "{x:?}"
        );
        assert!(
            (x[2] - phi).abs() < 1e-13
                || ((x[2] - phi).abs() - 2.0 * std::f64::consts::PI).abs() < 1e-13
        );
        // Siciliano (3.35)-style planar Jacobian rows x, y, φ.
        let j = m.jacobian(&t, tool, Reference::WorldAligned).unwrap();
        let jx = [
            -a[0] * t1.sin() - a[1] * t12.sin() - a[2] * t123.sin(),
            -a[1] * t12.sin() - a[2] * t123.sin(),
            -a[2] * t123.sin(),
        ];
        let jy = [
            a[0] * t1.cos() + a[1] * t12.cos() + a[2] * t123.cos(),
            a[1] * t12.cos() + a[2] * t123.cos(),
            a[2] * t123.cos(),
        ];
        for k in 0..3 {
            assert!((j.get(0, k) - jx[k]).abs() < 1e-14 && (j.get(1, k) - jy[k]).abs() < 1e-14);
            assert!((j.get(5, k) - 1.0).abs() < 1e-15);
            for r in 2..5 {
                assert!(j.get(r, k).abs() < 1e-15);
            }
        }
    }
}

#[test]
fn planar_check_names_the_offending_joint() {
    let (m, _) = dh_robot("puma560");
    let e = check_planar(&m, None).unwrap_err().to_string();
    assert!(
        e.contains("not a planar chain: joint 'q2'") && e.contains("not parallel"),
        "{e}"
    );
    // A prismatic joint along z moves out of the plane.
    let mut rows = vec![
        DhRow::revolute(0.0, 1.0, 0.0),
        DhRow::prismatic(0.0, 0.0, 0.0),
    ];
    rows[1].joint_type = JointType::Prismatic;
    let m = DhTable::new("rp", Convention::Standard, rows)
        .to_model()
        .unwrap();
    let e = check_planar(&m, None).unwrap_err().to_string();
    assert!(
        e.contains("joint 'q2' (prismatic)") && e.contains("not perpendicular"),
        "{e}"
    );
    // SCARA (cobra600): revolute axes along ±z, but the prismatic joint is along z.
    let (m, _) = dh_robot("cobra600");
    assert!(check_planar(&m, None)
        .unwrap_err()
        .to_string()
        .contains("'q3' (prismatic)"));
}

#[test]
fn analytical_jacobian_matches_finite_differences_of_the_angles() {
    let (m, _) = dh_robot("puma560");
    let tool = m.frame_id("tool").unwrap();
    let mut rng = Rng::new(14);
    let h = 1e-6;
    let angles = |repr: Representation, q: &[f64]| -> [f64; 3] {
        let r = m.frame_pose(q, tool).unwrap().rotation;
        match repr {
            Representation::Rpy => Rpy::from_rotation(&r).to_array(),
            _ => Zyz::from_rotation(&r).to_array(),
        }
    };
    for repr in [Representation::Rpy, Representation::Zyz] {
        let mut done = 0;
        while done < 20 {
            let q = rng.config_in(&m, 3.1);
            let (ja, phi) = m.analytical_jacobian(&q, tool, repr).unwrap();
            assert_eq!(phi, angles(repr, &q));
            let jg = m.jacobian(&q, tool, Reference::WorldAligned).unwrap();
            let mut ok = true;
            for k in 0..6 {
                let mut qp = q.clone();
                let mut qm = q.clone();
                qp[k] += h;
                qm[k] -= h;
                let (a, b) = (angles(repr, &qp), angles(repr, &qm));
                for i in 0..3 {
                    let d = a[i] - b[i];
                    if d.abs() > 1.0 {
                        ok = false; // wrapped across ±π: skip this sample
                    }
                    let fd = d / (2.0 * h);
                    if ok {
                        assert!(
                            (ja.get(3 + i, k) - fd).abs() < 1e-5,
                            "{repr:?} q = {q:?}: {} vs {fd}",
                            ja.get(3 + i, k)
                        );
                    }
                }
                for i in 0..3 {
                    assert_eq!(ja.get(i, k), jg.get(i, k));
                }
            }
            done += ok as usize;
        }
    }
    // At a representation singularity the analytical Jacobian is an error.
    let m = planar3([1.0, 1.0, 1.0]);
    let tool = m.frame_id("tool").unwrap();
    let e = m
        .analytical_jacobian(&[0.1, 0.2, 0.3], tool, Representation::Zyz)
        .unwrap_err();
    assert!(
        e.to_string().contains("representation singularity of zyz"),
        "{e}"
    );
    assert!(m
        .analytical_jacobian(&[0.1, 0.2, 0.3], tool, Representation::Rpy)
        .is_ok());
    assert!(m
        .analytical_jacobian(&[0.1, 0.2, 0.3], tool, Representation::Quaternion)
        .is_err());
}

fn opts(task: &str) -> AnalysisOptions {
    AnalysisOptions {
        task: Some(Task::parse(task).unwrap()),
        ..Default::default()
    }
}

#[test]
fn six_axis_arms_have_n_6_m_6_rank_6() {
    for name in ["puma560", "stanford", "ur5"] {
        let (m, _) = dh_robot(name);
        let a = analyze(&m, &AnalysisOptions::default()).unwrap();
        assert_eq!(
            (a.n, a.m, a.redundant, a.degree, a.jacobian_rank),
            (6, 6, false, 0, 6),
            "{name}"
        );
        assert_eq!(a.task.name, "pose");
        assert!(!a.planar);
        // For the position task alone a 6R arm is redundant of degree 3.
        let a = analyze(&m, &opts("position")).unwrap();
        assert_eq!(
            (a.m, a.redundant, a.degree, a.jacobian_rank),
            (3, true, 3, 3),
            "{name}"
        );
    }
    let (m, _) = dh_robot("panda");
    let a = analyze(&m, &AnalysisOptions::default()).unwrap();
    assert_eq!(
        (a.n, a.m, a.redundant, a.degree, a.jacobian_rank),
        (7, 6, true, 1, 6)
    );
    // SCARA: 4 joints, but only x, y, z and yaw can move: rank 4 for pose.
    let (m, _) = dh_robot("cobra600");
    let a = analyze(&m, &AnalysisOptions::default()).unwrap();
    assert_eq!((a.n, a.m, a.jacobian_rank), (4, 6, 4));
    let a = analyze(&m, &opts("x,y,z,yaw")).unwrap();
    assert_eq!((a.m, a.redundant, a.jacobian_rank), (4, false, 4));
}

#[test]
fn planar_3r_arm_is_redundant_for_a_planar_position_task() {
    let m = planar3([1.0, 1.0, 1.0]);
    let a = analyze(&m, &opts("planar")).unwrap();
    assert!(a.planar);
    assert_eq!(a.task.name, "planar");
    assert_eq!((a.n, a.m, a.redundant, a.jacobian_rank), (3, 3, false, 3));
    // The default task of a planar chain is the position in the plane.
    let a = analyze(&m, &AnalysisOptions::default()).unwrap();
    assert_eq!(a.task.name, "planar-position");
    assert_eq!(
        (a.n, a.m, a.redundant, a.degree, a.jacobian_rank),
        (3, 2, true, 1, 2)
    );
}

#[test]
fn two_parallel_prismatic_joints_lose_rank() {
    // P along x, then P along x again, then R about z: n = 3, m = 3 (planar),
    // but only 2 independent motions.
    let mut b = ModelBuilder::new("ppr");
    for l in ["base", "a", "b", "c"] {
        b.add_named_link(l);
    }
    let id = ConstTransform::identity;
    b.add_joint(
        JointSpec::of_type("p1", JointType::Prismatic)
            .between("base", "a")
            .origin(id())
            .axis([1.0, 0.0, 0.0]),
    );
    b.add_joint(
        JointSpec::of_type("p2", JointType::Prismatic)
            .between("a", "b")
            .origin(ConstTransform::from_pose(Pose::trans(0.0, 0.3, 0.0)))
            .axis([1.0, 0.0, 0.0]),
    );
    b.add_joint(
        JointSpec::of_type("r3", JointType::Revolute)
            .between("b", "c")
            .origin(id())
            .axis([0.0, 0.0, 1.0]),
    );
    b.add_frame(
        "tool",
        "c",
        ConstTransform::from_pose(Pose::trans(0.5, 0.0, 0.0)),
    );
    let m = b.build().unwrap();
    let mut o = opts("planar");
    o.singularities = true;
    let a = analyze(&m, &o).unwrap();
    assert!(a.planar);
    assert_eq!((a.n, a.m, a.redundant, a.jacobian_rank), (3, 3, false, 2));
    // For the 2-D position task the generic rank is 2; it drops to 1 where
    // the link r3 → tool is along y (r3 = ±π/2), so that turning it moves
    // the tool along x, as the prismatic joints do.
    let mut o = opts("planar-position");
    o.singularities = true;
    let a = analyze(&m, &o).unwrap();
    assert_eq!(
        (a.m, a.redundant, a.degree, a.jacobian_rank),
        (2, true, 1, 2)
    );
    assert!(!a.singularities.is_empty());
    for s in &a.singularities {
        assert_eq!(s.rank, 1);
        assert!(s.q[2].cos().abs() < 1e-9, "{s:?}");
    }
}

#[test]
fn singularity_search_finds_the_puma_wrist_and_elbow() {
    let (m, _) = dh_robot("puma560");
    let o = AnalysisOptions {
        singularities: true,
        ..Default::default()
    };
    let a = analyze(&m, &o).unwrap();
    assert!(!a.singularities.is_empty());
    let tool = m.frame_id("tool").unwrap();
    let (mut wrist, mut elbow) = (false, false);
    for s in &a.singularities {
        assert!(s.rank < 6);
        // Independent check: the 6×6 Jacobian's determinant vanishes there.
        let j = m.jacobian(&s.q, tool, Reference::WorldAligned).unwrap();
        assert!(j.manipulability(&[0, 1, 2, 3, 4, 5]) < 1e-9, "{s:?}");
        wrist |= s.q[4].sin().abs() < 1e-9;
        // Elbow: the wrist centre on the line of links 2-3, d4 c3 + a3 s3 = 0.
        elbow |= (0.4318 * s.q[2].cos() + 0.0203 * s.q[2].sin()).abs() < 1e-9;
    }
    assert!(
        wrist,
        "the wrist singularity θ5 = 0 was not found: {:?}",
        a.singularities
    );
    assert!(
        elbow,
        "the elbow singularity was not found: {:?}",
        a.singularities
    );
}

#[test]
fn jacobian_matches_finite_differences_on_the_urdf_robots() {
    let mut rng = Rng::new(15);
    for name in URDF_ROBOTS {
        let m = support::robot(name);
        for f in m.frame_ids() {
            for _ in 0..4 {
                let q = rng.config_in(&m, 3.1);
                assert_close_to_fd(
                    &m,
                    &q,
                    f,
                    &format!("{name} frame {}", m.frames()[f.index()].name),
                );
            }
        }
    }
}

#[test]
fn panda_mimic_finger_moves_with_the_followed_variable() {
    // panda_finger_joint2 mimics panda_finger_joint1 (multiplier 1): the
    // right finger's column is that of finger joint 1, along its own axis.
    let m = support::robot("panda");
    assert_eq!(m.dof(), 8);
    let right = m.frame_id("panda_rightfinger").unwrap();
    let left = m.frame_id("panda_leftfinger").unwrap();
    let f1 = m.variable_id("panda_finger_joint1").unwrap().index();
    let q = [0.1, -0.4, 0.2, -2.0, 0.3, 1.6, 0.5, 0.02];
    let jr = m.jacobian(&q, right, Reference::WorldAligned).unwrap();
    let jl = m.jacobian(&q, left, Reference::WorldAligned).unwrap();
    let (cr, cl) = (jr.column(f1), jl.column(f1));
    // The fingers open in opposite directions, at unit speed, without turning.
    for i in 0..3 {
        assert!((cr[i] + cl[i]).abs() < 1e-15);
        assert_eq!((cr[i + 3], cl[i + 3]), (0.0, 0.0));
    }
    assert!((cr[..3].iter().map(|v| v * v).sum::<f64>() - 1.0).abs() < 1e-15);
    let a = analyze(
        &m,
        &AnalysisOptions {
            frame: Some(right),
            ..Default::default()
        },
    )
    .unwrap();
    // 7 arm joints + the finger (through the mimic) move the right finger.
    assert_eq!(
        (a.n, a.m, a.redundant, a.degree, a.jacobian_rank),
        (8, 6, true, 2, 6)
    );
}

#[test]
fn solo12_legs_are_separate_chains() {
    let m = support::robot("solo12");
    assert_eq!(m.dof(), 12);
    for foot in m.end_effector_frames() {
        let a = analyze(
            &m,
            &AnalysisOptions {
                frame: Some(foot),
                task: Some(Task::parse("position").unwrap()),
                ..Default::default()
            },
        )
        .unwrap();
        // Each leg: hip abduction, hip flexion, knee; full rank for the foot position.
        assert_eq!(
            (a.n, a.m, a.redundant, a.jacobian_rank),
            (3, 3, false, 3),
            "{}",
            a.frame
        );
        let j = m
            .jacobian(&[0.3; 12], foot, Reference::WorldAligned)
            .unwrap();
        let zero_cols = (0..12).filter(|&k| j.column(k) == [0.0; 6]).count();
        assert_eq!(zero_cols, 9, "{}", a.frame);
    }
}

#[test]
fn jacobian_matches_finite_differences_on_every_builtin() {
    let mut rng = Rng::new(16);
    for name in fwdkin::builtin::names() {
        let m = fwdkin::builtin::load(&name).unwrap();
        for f in m.frame_ids() {
            for _ in 0..3 {
                let q = rng.config_in(&m, 3.1);
                assert_close_to_fd(
                    &m,
                    &q,
                    f,
                    &format!("builtin {name} frame {}", m.frames()[f.index()].name),
                );
            }
        }
    }
}

#[test]
fn builtin_arms_n_m_and_rank() {
    // (model, task, n, m, redundant, degree, generic rank)
    let cases: &[(&str, &str, usize, usize, bool, usize, usize)] = &[
        ("planar2r", "planar-position", 2, 2, false, 0, 2),
        ("planar3r", "planar", 3, 3, false, 0, 3),
        ("planar3r", "planar-position", 3, 2, true, 1, 2),
        ("cartesian", "position", 3, 3, false, 0, 3),
        // PPP cannot rotate: rank 3 for the 6-DOF pose.
        ("cartesian", "pose", 3, 6, false, 0, 3),
        ("cylindrical", "position", 3, 3, false, 0, 3),
        ("spherical", "position", 3, 3, false, 0, 3),
        ("anthropomorphic", "position", 3, 3, false, 0, 3),
        ("scara", "x,y,z,yaw", 4, 4, false, 0, 4),
        ("scara", "pose", 4, 6, false, 0, 4),
        ("rhino", "pose", 6, 6, false, 0, 6),
        ("puma560", "pose", 6, 6, false, 0, 6),
        ("stanford", "pose", 6, 6, false, 0, 6),
        ("ur5", "pose", 6, 6, false, 0, 6),
        ("panda-mdh", "pose", 7, 6, true, 1, 6),
        ("panda-mdh", "position", 7, 3, true, 4, 3),
    ];
    for &(name, task, n, m, redundant, degree, rank) in cases {
        let model = fwdkin::builtin::load(name).unwrap();
        let a = analyze(&model, &opts(task)).unwrap();
        assert_eq!(
            (a.n, a.m, a.redundant, a.degree, a.jacobian_rank),
            (n, m, redundant, degree, rank),
            "{name} {task}"
        );
    }
    // The default task follows the chain: planar-position for planar3r, pose for puma560.
    let a = analyze(
        &fwdkin::builtin::load("planar3r").unwrap(),
        &AnalysisOptions::default(),
    )
    .unwrap();
    assert!(a.planar && a.task.name == "planar-position");
    let a = analyze(
        &fwdkin::builtin::load("puma560").unwrap(),
        &AnalysisOptions::default(),
    )
    .unwrap();
    assert!(!a.planar && a.task.name == "pose");
}

#[test]
fn jacobian_matches_finite_differences_on_the_screw_reference_chains() {
    let mut rng = Rng::new(17);
    for file in ["ur5_space", "ur5_body", "rrprrr_space"] {
        let (m, r) = support::models::screw_chain(file);
        // The model reproduces the reference (so the Jacobian is of the right arm).
        let case = &r["cases"].as_array().unwrap()[5];
        let q = support::floats(&case["q"]);
        let tool = m.frame_id("tool").unwrap();
        let t = m.frame_pose(&q, tool).unwrap();
        assert!(t.max_abs_diff(&support::pose(&case["T"])) < 1e-9, "{file}");
        for f in m.frame_ids() {
            for _ in 0..5 {
                let q = rng.config_in(&m, 3.1);
                assert_close_to_fd(
                    &m,
                    &q,
                    f,
                    &format!("{file} frame {}", m.frames()[f.index()].name),
                );
            }
        }
    }
}

/// FK and the Jacobian in one pass ([`Model::forward_kinematics_jacobian`],
/// which reuses FK's poses instead of computing them again) gives the poses
/// of `forward_kinematics` and the columns of `jacobian_into`, on the URDF
/// robots, every joint type and a mimic chain, in every reference.
#[test]
fn forward_kinematics_jacobian_equals_forward_kinematics_then_jacobian_into() {
    let mut models: Vec<Model> = URDF_ROBOTS.iter().map(|r| support::robot(r)).collect();
    models.push(every_joint_type());
    models.push(support::load("urdf/mimic_chain.urdf"));
    for m in &models {
        let mut rng = Rng::new(21);
        let (mut two, mut one) = (m.data(), m.data());
        let (mut j_two, mut j_one) = (Jacobian::zeros(m.nv()), Jacobian::zeros(m.nv()));
        let deepest = m.deepest_frame(&m.end_effector_frames()).unwrap();
        for frame in [deepest, m.frame_ids().last().unwrap()] {
            for reference in Reference::ALL {
                for _ in 0..10 {
                    let q: Vec<f64> = if m.nv() == m.dof() {
                        rng.config(m)
                    } else {
                        (0..m.dof()).map(|_| rng.uniform(-1.2, 1.2)).collect()
                    };
                    m.forward_kinematics(&q, &mut two).unwrap();
                    let p_two = m
                        .jacobian_into(&q, frame, reference, &mut two, &mut j_two)
                        .unwrap();
                    let p_one = m
                        .forward_kinematics_jacobian(&q, frame, reference, &mut one, &mut j_one)
                        .unwrap();
                    let what = format!("{} frame {frame} {reference:?}", m.name());
                    assert!(p_one.max_abs_diff(&p_two) < 1e-12, "{what}");
                    for (a, b) in one.o_m_frame.iter().zip(&two.o_m_frame) {
                        assert!(a.max_abs_diff(b) < 1e-12, "{what}");
                    }
                    for k in 0..m.nv() {
                        for r in 0..6 {
                            let d = (j_one.get(r, k) - j_two.get(r, k)).abs();
                            assert!(d < 1e-12, "{what} J[{r}][{k}]: {d:e}");
                        }
                    }
                }
            }
        }
    }
}

/// `jacobian_into` computes only the poses of the frame's chain: on the
/// humanoid (many branches) they and the Jacobian equal the one-pass FK +
/// Jacobian's bit for bit, for every end effector; a chain deeper than the
/// chain path's stack buffer (100 joints) takes the all-links path and
/// still matches finite differences.
#[test]
fn jacobian_into_of_one_branch_and_of_a_100_joint_chain() {
    let m = support::load("urdf/humanoid32.urdf");
    let mut rng = Rng::new(5);
    let (mut a, mut b) = (m.data(), m.data());
    let (mut ja, mut jb) = (Jacobian::zeros(m.nv()), Jacobian::zeros(m.nv()));
    let frames = m.end_effector_frames();
    assert!(frames.len() > 10);
    for frame in frames {
        let q = rng.config(&m);
        let pa = m
            .jacobian_into(&q, frame, Reference::WorldAligned, &mut a, &mut ja)
            .unwrap();
        let pb = m
            .forward_kinematics_jacobian(&q, frame, Reference::WorldAligned, &mut b, &mut jb)
            .unwrap();
        assert_eq!((pa, &ja), (pb, &jb), "frame {frame}");
        let link = m.frame(frame).unwrap().link();
        // The links the frame's moving joints carry (links on fixed
        // joints are not computed: their entries are unspecified).
        for j in m.chain_to_link(link).unwrap() {
            let joint = m.joint(j).unwrap();
            if joint.joint_type != JointType::Fixed {
                let child = joint.child().index();
                assert_eq!(a.o_m_link[child], b.o_m_link[child], "frame {frame}");
            }
        }
    }
    let mut urdf = String::from("<robot name=\"chain\"><link name=\"l0\"/>");
    for i in 1..=100 {
        urdf += &format!(
            "<link name=\"l{i}\"/><joint name=\"j{i}\" type=\"revolute\"><parent link=\"l{}\"/>\
             <child link=\"l{i}\"/><origin xyz=\"0.05 0 0\" rpy=\"0 0.2 0\"/><axis xyz=\"0 0 1\"/>\
             <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>",
            i - 1
        );
    }
    urdf += "</robot>";
    let m = fwdkin::frontend::urdf::load_str(&urdf, None).unwrap();
    let tip = m.frame_id("l100").unwrap();
    let q = rng.config(&m);
    assert_close_to_fd(&m, &q, tip, "100-joint chain");
}

/// The one-pass FK + Jacobian of planar 2R and 3R arms against the closed
/// forms: tool at `Σ a_i (cos θ_1..i, sin θ_1..i)`, and column k of the
/// linear rows `Σ_{i ≥ k} a_i (−sin θ_1..i, cos θ_1..i)` (Siciliano 3.35).
#[test]
fn forward_kinematics_jacobian_of_planar_2r_and_3r_is_the_closed_form() {
    let mut rng = Rng::new(31);
    for a in [vec![1.0, 1.0], vec![0.5, 0.4, 0.3]] {
        let m = support::models::planar(a.len(), &a);
        let tool = m.frame_id("tool").unwrap();
        let (mut data, mut j) = (m.data(), Jacobian::zeros(m.nv()));
        for scale in [3.1, 1000.0] {
            for _ in 0..50 {
                let t: Vec<f64> = (0..a.len()).map(|_| rng.uniform(-scale, scale)).collect();
                let pose = m
                    .forward_kinematics_jacobian(
                        &t,
                        tool,
                        Reference::WorldAligned,
                        &mut data,
                        &mut j,
                    )
                    .unwrap();
                // Cumulative angles θ_1..i.
                let cum: Vec<f64> = t
                    .iter()
                    .scan(0.0, |s, x| {
                        *s += x;
                        Some(*s)
                    })
                    .collect();
                let px: f64 = a.iter().zip(&cum).map(|(ai, c)| ai * c.cos()).sum();
                let py: f64 = a.iter().zip(&cum).map(|(ai, c)| ai * c.sin()).sum();
                assert!(
                    (pose.translation[0] - px).abs() < 1e-12
                        && (pose.translation[1] - py).abs() < 1e-12,
                    "{t:?}: {pose:?}"
                );
                for k in 0..a.len() {
                    let jx: f64 = (k..a.len()).map(|i| -a[i] * cum[i].sin()).sum();
                    let jy: f64 = (k..a.len()).map(|i| a[i] * cum[i].cos()).sum();
                    assert!((j.get(0, k) - jx).abs() < 1e-12, "{t:?} column {k}");
                    assert!((j.get(1, k) - jy).abs() < 1e-12, "{t:?} column {k}");
                    assert!((j.get(5, k) - 1.0).abs() < 1e-12);
                    for r in 2..5 {
                        assert!(j.get(r, k).abs() < 1e-12);
                    }
                }
            }
        }
    }
}

#[test]
fn deepest_frame_is_the_end_effector_with_the_most_moving_joints() {
    // Panda: the fingers (7 arm joints + a finger's slide) are deeper than
    // the hand's TCP (7); UR5: its 6-joint tips, the first of equals.
    let panda = support::load("urdf/panda_nomimic.urdf");
    let ee = panda.deepest_frame(&panda.end_effector_frames()).unwrap();
    assert_eq!(panda.frames()[ee.index()].name, "panda_leftfinger");
    let ur5 = support::robot("ur5");
    let ee = ur5.deepest_frame(&ur5.end_effector_frames()).unwrap();
    assert_eq!(ur5.frames()[ee.index()].name, "ee_link");
    // None for none; a frame of another model is left out.
    assert_eq!(ur5.deepest_frame(&[]), None);
    let tcp = panda.frame_id("panda_hand_tcp").unwrap();
    let base = ur5.frame_id("base_link").unwrap();
    assert_eq!(ur5.deepest_frame(&[tcp, base]), Some(base));
}
