//! Ball and free joints (a quaternion in q, nq ≠ nv) through every back end:
//! poses against hand-computed rotations, Jacobians against central finite
//! differences along each velocity DOF (the quaternion perturbed by
//! `q ⊗ exp(h e_k / 2)`, MuJoCo's qvel convention), batch = single, and the
//! back ends that refuse them by name.

// Index loops over the 3 components read like the vector algebra.
#![allow(clippy::needless_range_loop)]

use fwdkin::elementary::ConstTransform;
use fwdkin::jacobian::Reference;
use fwdkin::model::{JointSpec, ModelBuilder};
use fwdkin::pose::{mat_mul, transpose, Pose, Rotation};
use fwdkin::{JointType, Model};

const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/mjcf");

/// world → (free) torso → (ball at (0, −0.02, 0)) arm → (hinge z) forearm, site `hand`.
fn humanoid_ball() -> Model {
    fwdkin::frontend::mjcf::load_file(&format!("{DATA}/humanoid_ball.xml")).unwrap()
}

/// One ball joint between `base` and `arm`, `arm` at (0, 0, 1) and a tip 1 m along its x.
fn one_ball() -> Model {
    let mut b = ModelBuilder::new("ball");
    b.add_named_link("base").add_named_link("arm");
    b.add_joint(
        JointSpec::of_type("shoulder", JointType::Ball)
            .between("base", "arm")
            .origin(ConstTransform::from_pose(Pose::trans(0.0, 0.0, 1.0)))
            .axis([0.0, 0.0, 1.0]),
    );
    b.add_frame(
        "tip",
        "arm",
        ConstTransform::from_pose(Pose::trans(1.0, 0.0, 0.0)),
    );
    b.build().unwrap()
}

fn close(a: &Pose, b: &Pose, tol: f64) {
    assert!(a.max_abs_diff(b) < tol, "{a:?}\nvs\n{b:?}");
}

#[test]
fn ball_joint_q_is_a_quaternion_with_three_velocity_dof() {
    let m = one_ball();
    assert_eq!((m.nq(), m.nv(), m.dof()), (4, 3, 4));
    assert_eq!(
        m.variable_names(),
        ["shoulder/qw", "shoulder/qx", "shoulder/qy", "shoulder/qz"]
    );
    assert_eq!(
        m.velocity_names(),
        ["shoulder/wx", "shoulder/wy", "shoulder/wz"]
    );
    assert_eq!(m.neutral_q(), [1.0, 0.0, 0.0, 0.0]);
}

#[test]
fn ball_joint_turns_by_its_quaternion_normalised_first() {
    let m = one_ball();
    // 90° about z, scaled by 3 (normalised before use): the tip at (0, 1, 1).
    let h = std::f64::consts::FRAC_PI_4;
    let p = m
        .frame_pose(&[3.0 * h.cos(), 0.0, 0.0, 3.0 * h.sin()], "tip")
        .unwrap();
    assert!((p.translation[0]).abs() < 1e-15 && (p.translation[1] - 1.0).abs() < 1e-15);
    // (1, 1, 1, 1)/2: 120° about (1, 1, 1), x → y → z → x, by hand.
    let p = m.frame_pose(&[5.0, 5.0, 5.0, 5.0], "arm").unwrap();
    let r: Rotation = [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
    close(&p, &Pose::new(r, [0.0, 0.0, 1.0]), 1e-15);
    // Tiny and huge quaternions normalise as well (no underflow or overflow).
    let tiny = m.frame_pose(&[1e-200, 1e-200, 1e-200, 1e-200], "arm");
    let huge = m.frame_pose(&[1e200, 1e200, 1e200, 1e200], "arm");
    close(&tiny.unwrap(), &p, 1e-15);
    close(&huge.unwrap(), &p, 1e-15);
}

#[test]
fn zero_quaternion_is_an_error_naming_the_joint() {
    let m = one_ball();
    let e = m
        .frame_pose(&[0.0, 0.0, 0.0, 0.0], "tip")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("joint 'shoulder'")
            && e.contains("ball joint")
            && e.contains("quaternion is zero"),
        "{e}"
    );
    let e = m
        .frame_pose(&[1.0, f64::NAN, 0.0, 0.0], "tip")
        .unwrap_err()
        .to_string();
    assert!(e.contains("shoulder/qx"), "{e}");
    // The batch path refuses it too, naming the configuration.
    let tip = m.frame_id("tip").unwrap();
    let qs = fwdkin::batch::to_soa(&m, &[vec![1.0, 0.0, 0.0, 0.0], vec![0.0; 4]]).unwrap();
    let mut out = vec![Pose::IDENTITY; 2];
    let e = fwdkin::batch::fk_batch(&m, &[tip], &qs, &mut out)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("configuration 2") && e.contains("'shoulder'"),
        "{e}"
    );
}

#[test]
fn free_joint_q_is_position_then_quaternion() {
    let m = humanoid_ball();
    assert_eq!((m.nq(), m.nv()), (17, 14));
    // torso at (1, 2, 3), turned 90° about x: q = (cos 45°, sin 45°, 0, 0).
    let mut q = m.neutral_q();
    let h = std::f64::consts::FRAC_PI_4;
    q[..7].copy_from_slice(&[1.0, 2.0, 3.0, h.cos(), h.sin(), 0.0, 0.0]);
    let torso = m.frame_pose(&q, "torso").unwrap();
    close(
        &torso,
        &(Pose::trans(1.0, 2.0, 3.0) * Pose::rot_x(2.0 * h)),
        1e-15,
    );
    // The chest site 0.2 up the torso's z, now along world −y.
    let chest = m.frame_pose(&q, "chest").unwrap();
    assert!((chest.translation[1] - 1.8).abs() < 1e-15, "{chest:?}");
}

#[test]
fn reference_walk_and_compiled_plan_agree() {
    let m = humanoid_ball();
    let mut a = m.data();
    let mut b = m.data();
    for q in random_configurations(&m, 20, 3) {
        m.forward_kinematics(&q, &mut a).unwrap();
        m.forward_kinematics_reference(&q, &mut b).unwrap();
        for (x, y) in a.o_m_frame.iter().zip(&b.o_m_frame) {
            close(x, y, 1e-12);
        }
    }
}

/// Random q: positions and angles in [−1, 1], quaternions not normalised
/// (components in [−1, 1]), so the normalisation is exercised too.
fn random_configurations(m: &Model, n: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = fwdkin::random::Rng::new(seed);
    (0..n)
        .map(|_| {
            (0..m.nq())
                .map(|_| 2.0 * rng.next_f64() - 1.0)
                .collect::<Vec<f64>>()
        })
        .collect()
}

/// `q` moved by `h` along velocity DOF `k`: a scalar variable by `h`; a ball
/// joint's (or a free joint's rotation) `quat ⊗ exp(h e_k / 2)` (body-frame
/// angular velocity); a free joint's position by `h` along axis `k`.
fn step(m: &Model, q: &[f64], k: usize, h: f64) -> Vec<f64> {
    let mut q = q.to_vec();
    for s in m.q_layout() {
        if !s.v.contains(&k) {
            continue;
        }
        let joint = m.joint(s.joint()).unwrap();
        let c = k - s.v.start;
        let rot_at = match joint.joint_type {
            JointType::Ball => Some((s.q.start, c)),
            JointType::Free if c >= 3 => Some((s.q.start + 3, c - 3)),
            JointType::Free => {
                q[s.q.start + c] += h;
                None
            }
            _ => {
                q[s.q.start + c] += h;
                None
            }
        };
        if let Some((at, axis)) = rot_at {
            let n: f64 = q[at..at + 4].iter().map(|x| x * x).sum::<f64>().sqrt();
            let a: Vec<f64> = q[at..at + 4].iter().map(|x| x / n).collect();
            let mut b = [(h / 2.0).cos(), 0.0, 0.0, 0.0];
            b[1 + axis] = (h / 2.0).sin();
            // Hamilton product a ⊗ b.
            let p = [
                a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
                a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
                a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
                a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
            ];
            q[at..at + 4].copy_from_slice(&p);
        }
    }
    q
}

#[test]
fn jacobian_columns_match_finite_differences_along_each_velocity_dof() {
    let m = humanoid_ball();
    let h = 1e-6;
    for frame in ["hand", "foot", "chest"] {
        let f = m.frame_id(frame).unwrap();
        for q in random_configurations(&m, 5, 17) {
            let jac = m.jacobian(&q, f, Reference::WorldAligned).unwrap();
            assert_eq!(jac.ncols(), 14);
            for k in 0..m.nv() {
                let plus = m.frame_pose(&step(&m, &q, k, h), f).unwrap();
                let minus = m.frame_pose(&step(&m, &q, k, -h), f).unwrap();
                let col = jac.column(k);
                for i in 0..3 {
                    let v = (plus.translation[i] - minus.translation[i]) / (2.0 * h);
                    assert!(
                        (v - col[i]).abs() < 1e-7,
                        "{frame} v{i} col {k}: {v} vs {}",
                        col[i]
                    );
                }
                // ω from R(+h) R(−h)ᵀ ≈ I + 2h [ω]×.
                let d = mat_mul(&plus.rotation, &transpose(&minus.rotation));
                let w = [
                    (d[2][1] - d[1][2]) / (4.0 * h),
                    (d[0][2] - d[2][0]) / (4.0 * h),
                    (d[1][0] - d[0][1]) / (4.0 * h),
                ];
                for i in 0..3 {
                    assert!(
                        (w[i] - col[3 + i]).abs() < 1e-7,
                        "{frame} w{i} col {k}: {} vs {}",
                        w[i],
                        col[3 + i]
                    );
                }
            }
        }
    }
}

#[test]
fn batch_equals_single_fk_with_quaternions() {
    let m = humanoid_ball();
    let frames: Vec<fwdkin::FrameId> = m.frame_ids().collect();
    let configs = random_configurations(&m, 37, 5);
    let qs = fwdkin::batch::to_soa(&m, &configs).unwrap();
    let mut out = vec![Pose::IDENTITY; configs.len() * frames.len()];
    fwdkin::batch::fk_batch(&m, &frames, &qs, &mut out).unwrap();
    for (i, q) in configs.iter().enumerate() {
        for (k, &f) in frames.iter().enumerate() {
            close(
                &out[i * frames.len() + k],
                &m.frame_pose(q, f).unwrap(),
                1e-12,
            );
        }
    }
}

#[test]
fn analysis_counts_velocity_dof() {
    use fwdkin::analysis::{analyze, AnalysisOptions};
    let m = humanoid_ball();
    let opts = AnalysisOptions {
        frame: Some(m.frame_id("hand").unwrap()),
        singularities: true,
        ..Default::default()
    };
    let a = analyze(&m, &opts).unwrap();
    // free (6) + shoulder ball (3) + elbow (1) move the hand.
    assert_eq!((a.n, a.m, a.jacobian_rank, a.degree), (10, 6, 6, 4));
    assert_eq!(a.variables[..3], ["root/vx", "root/vy", "root/vz"]);
}

#[test]
fn symbolic_dh_and_urdf_refuse_a_ball_joint_by_name() {
    let m = one_ball();
    let e = fwdkin::symbolic::forward_kinematics(&m, "tip", &Default::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("ball joint 'shoulder'"), "{e}");
    let e = fwdkin::derive::SerialChain::extract(&m, Some("tip"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("joint 'shoulder'") && e.contains("ball joint"),
        "{e}"
    );
    let e = fwdkin::export::urdf::to_urdf(&m).unwrap_err().to_string();
    assert!(e.contains("joint 'shoulder' is a ball joint"), "{e}");
}

#[test]
fn mjcf_export_writes_ball_and_free_joints_back() {
    let m = humanoid_ball();
    let xml = fwdkin::export::mjcf::to_mjcf(&m).unwrap();
    assert!(
        xml.contains("<joint name=\"root\" type=\"free\"/>"),
        "{xml}"
    );
    assert!(
        xml.contains("<joint name=\"shoulder\" type=\"ball\"/>"),
        "{xml}"
    );
    let back = fwdkin::frontend::mjcf::load_str(&xml, None).unwrap();
    for q in random_configurations(&m, 10, 9) {
        let qpos = fwdkin::export::mjcf::qpos_from_q(&m, &q);
        assert_eq!(qpos.len(), 17);
        for f in ["hand", "foot", "chest", "shin"] {
            close(
                &m.frame_pose(&q, f).unwrap(),
                &back.frame_pose(&qpos, f).unwrap(),
                1e-12,
            );
        }
    }
    // A free joint not on the world at the identity: three slides and a ball.
    let mut b = ModelBuilder::new("offset_free");
    b.add_named_link("base").add_named_link("box");
    b.set_base(ConstTransform::from_pose(Pose::trans(0.0, 0.0, 0.5)));
    b.add_joint(
        JointSpec::of_type("float", JointType::Free)
            .between("base", "box")
            .origin(ConstTransform::from_pose(Pose::rot_z(0.3)))
            .axis([0.0, 0.0, 1.0]),
    );
    let m = b.build().unwrap();
    let xml = fwdkin::export::mjcf::to_mjcf(&m).unwrap();
    assert!(xml.contains("\"float/rotation\" type=\"ball\""), "{xml}");
    let back = fwdkin::frontend::mjcf::load_str(&xml, None).unwrap();
    let q = [0.1, -0.2, 0.3, 0.5, 0.1, -0.7, 0.2];
    let qpos = fwdkin::export::mjcf::qpos_from_q(&m, &q);
    close(
        &m.frame_pose(&q, "box").unwrap(),
        &back.frame_pose(&qpos, "box").unwrap(),
        1e-12,
    );
}

#[test]
fn mjcf_free_joint_off_the_world_is_a_located_error() {
    let xml = r#"<mujoco><worldbody><body name="a"><joint/><body name="b">
        <freejoint name="f"/></body></body></worldbody></mujoco>"#;
    let e = fwdkin::frontend::mjcf::load_str(xml, Some("m.xml"))
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("m.xml:2:") && e.contains("free joint in body 'b'"),
        "{e}"
    );
}

#[test]
fn mjcf_frames_answer_to_kind_prefixed_names() {
    let m = humanoid_ball();
    // MuJoCo's world body is called `world`, so `body:world` is it too.
    for (alias, name) in [
        ("site:hand", "hand"),
        ("body:torso", "torso"),
        ("body:world", "world"),
    ] {
        assert_eq!(m.frame_id(alias).unwrap(), m.frame_id(name).unwrap());
    }
    assert!(m.frame_id("camera:hand").is_err());
}

#[test]
fn mjcf_keyframes_are_named_configurations_of_the_model() {
    let m = fwdkin::frontend::mjcf::load_file(&format!("{DATA}/go1.xml")).unwrap();
    let home = m.configuration("home").unwrap();
    assert_eq!(home.len(), 19);
    assert_eq!(home[..7], [0.0, 0.0, 0.27, 1.0, 0.0, 0.0, 0.0]);
    let e = m.configuration("away").unwrap_err().to_string();
    assert!(e.contains("'away'") && e.contains("home"), "{e}");
    let trunk = m.frame_pose(home, "trunk").unwrap();
    assert!((trunk.translation[2] - 0.27).abs() < 1e-15);
}

#[test]
fn mjcf_keyframe_with_a_zero_quaternion_is_a_located_error() {
    let xml = r#"<mujoco><worldbody><body name="a"><joint type="ball"/></body></worldbody>
<keyframe><key name="k" qpos="0 0 0 0"/></keyframe></mujoco>"#;
    let e = fwdkin::frontend::mjcf::load_str(xml, Some("m.xml"))
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("m.xml:2:") && e.contains("<key 'k'>") && e.contains("zero"),
        "{e}"
    );
}

/// Two hinges tied by a linear joint equality (MuJoCo: `y − y0 = a0 + a1 (x − x0)`,
/// y0 and x0 the joints' qpos0, i.e. their `ref`), and a weld.
const COUPLED: &str = r#"<mujoco><compiler angle="radian"/><worldbody>
<body name="a" pos="0 0 1"><joint name="j2" axis="0 0 1" ref="0.2"/>
  <body name="b" pos="1 0 0"><joint name="j1" axis="0 1 0" ref="0.1"/>
    <site name="tip" pos="0 0 0.5"/></body></body>
<body name="c"/></worldbody>
<equality><joint name="tie" joint1="j1" joint2="j2" polycoef="0.05 2 0 0 0"/>
<weld body1="c" body2="a"/></equality></mujoco>"#;

#[test]
fn a_linear_joint_equality_becomes_a_urdf_mimic() {
    let m = fwdkin::frontend::mjcf::load_str(COUPLED, None).unwrap();
    assert_eq!(m.equalities().len(), 2);
    let written = fwdkin::export::urdf::to_urdf(&m).unwrap();
    let (urdf, warnings) = (written.text, written.diagnostics);
    assert!(
        warnings.len() == 1
            && warnings[0].severity == fwdkin::Severity::Warning
            && warnings[0].location.is_none()
            && warnings[0].subject.contains("weld")
            && warnings[0].message.contains("weld"),
        "{warnings:?}"
    );
    let back = fwdkin::frontend::urdf::load_str(&urdf, None).unwrap();
    assert_eq!(back.variable_names(), ["j2"]);
    for x in [-0.7, 0.0, 0.4] {
        // MuJoCo's constraint, by hand: qpos1 = 0.1 + 0.05 + 2 (x − 0.2).
        let y = 0.1 + 0.05 + 2.0 * (x - 0.2);
        close(
            &m.frame_pose(&[x, y], "tip").unwrap(),
            &back.frame_pose(&[x], "tip").unwrap(),
            1e-12,
        );
    }
}

#[test]
fn mjcf_export_writes_equalities_back() {
    let m = fwdkin::frontend::mjcf::load_str(COUPLED, None).unwrap();
    let xml = fwdkin::export::mjcf::to_mjcf(&m).unwrap();
    let back = fwdkin::frontend::mjcf::read_str(&xml, None).unwrap();
    assert_eq!(back.equalities, m.equalities(), "{xml}");
    assert_eq!(
        back.equalities[0].linear_joint_coupling(),
        Some(("j1".into(), "j2".into(), 0.05, 2.0))
    );
}
