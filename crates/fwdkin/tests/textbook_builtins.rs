//! Built-in models against the textbook's closed forms, and properties over
//! random configurations.

mod support;

use fwdkin::pose::{det3, orthonormality_error};
use fwdkin::{builtin, Pose};
use support::{assert_pose, Rng};

fn tool(model: &fwdkin::Model, q: &[f64]) -> Pose {
    model.frame_pose(q, "tool").unwrap()
}

fn pose4(m: [[f64; 4]; 4]) -> Pose {
    Pose::from_matrix(&m).unwrap()
}

#[test]
fn planar2r_tool_is_sicilianos_t_be() {
    let m = builtin::load("planar2r").unwrap();
    let (a1, a2) = (1.0, 1.0);
    let mut rng = Rng::new(1);
    for _ in 0..50 {
        let q = rng.config(&m);
        let (s1, c1) = q[0].sin_cos();
        let (s12, c12) = (q[0] + q[1]).sin_cos();
        let want = pose4([
            [0.0, s12, c12, a1 * c1 + a2 * c12],
            [0.0, -c12, s12, a1 * s1 + a2 * s12],
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ]);
        assert_pose(&tool(&m, &q), &want, 1e-12, "planar2r T_be");
    }
}

#[test]
fn planar3r_tool_is_the_closed_form() {
    let m = builtin::load("planar3r").unwrap();
    let (a1, a2, a3) = (1.0, 0.8, 0.4);
    let mut rng = Rng::new(2);
    for _ in 0..50 {
        let q = rng.config(&m);
        let t = tool(&m, &q);
        let (t1, t12, t123) = (q[0], q[0] + q[1], q[0] + q[1] + q[2]);
        let x = a1 * t1.cos() + a2 * t12.cos() + a3 * t123.cos();
        let y = a1 * t1.sin() + a2 * t12.sin() + a3 * t123.sin();
        let phi = t.rotation[1][0].atan2(t.rotation[0][0]);
        let dphi = (phi - t123).sin().abs(); // angles modulo 2π
        assert!((t.translation[0] - x).abs() < 1e-12);
        assert!((t.translation[1] - y).abs() < 1e-12);
        assert!(t.translation[2].abs() < 1e-12);
        assert!(dphi < 1e-12 && (phi - t123).cos() > 0.0, "φ = θ1 + θ2 + θ3");
    }
}

/// The lecture's SCARA T04 for link lengths `l1, l2`, height `d0` and `d30 = d3 − d1`.
fn scara_t04(q: &[f64], l1: f64, l2: f64, d0: f64, d30: f64) -> Pose {
    let (s1, c1) = q[0].sin_cos();
    let (s12, c12) = (q[0] + q[1]).sin_cos();
    let (s124, c124) = (q[0] + q[1] + q[3]).sin_cos();
    pose4([
        [c124, -s124, 0.0, -l1 * s1 - l2 * s12],
        [s124, c124, 0.0, l1 * c1 + l2 * c12],
        [0.0, 0.0, 1.0, d0 - q[2] - d30],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

#[test]
fn scara_tool_is_the_lectures_t04() {
    let m = builtin::load("scara").unwrap();
    let mut rng = Rng::new(3);
    for _ in 0..50 {
        let q = rng.config(&m);
        assert_pose(
            &tool(&m, &q),
            &scara_t04(&q, 1.0, 1.0, 1.0, 0.0),
            1e-12,
            "scara",
        );
    }
}

#[test]
fn scara_t04_for_other_parameter_sets() {
    // The same ETS as the built-in, revalued with other dimensions.
    let sets = [
        (1.0, 1.0, 1.0, 0.2, 0.2),
        (0.4, 0.25, 0.6, 0.1, 0.3),
        (0.8, 1.3, 0.0, 0.5, 0.05),
        (2.0, 0.1, 1.5, 0.0, 0.0),
    ];
    let mut rng = Rng::new(4);
    for (l1, l2, d0, d1, d3) in sets {
        let mut c = fwdkin::frontend::ets::EtsChain::parse(
            "scara",
            "Tz(d0) Rz(q1) Ty(l1) Tz(d1) Rz(q2) Ty(l2) Tz(-q3) Tz(-d3) Rz(q4)",
        )
        .unwrap();
        for (k, v) in [("l1", l1), ("l2", l2), ("d0", d0), ("d1", d1), ("d3", d3)] {
            c.params.insert(k.into(), v);
        }
        let m = c.to_model().unwrap();
        for _ in 0..10 {
            let q = [
                rng.uniform(-3.0, 3.0),
                rng.uniform(-3.0, 3.0),
                rng.uniform(-0.5, 0.5),
                rng.uniform(-3.0, 3.0),
            ];
            let want = scara_t04(&q, l1, l2, d0, d3 - d1);
            assert_pose(
                &tool(&m, &q),
                &want,
                1e-12,
                &format!("scara {l1} {l2} {d0} {d1} {d3}"),
            );
        }
    }
}

#[test]
fn scara_equals_scara_poe_with_the_prismatic_joint_negated() {
    let a = builtin::load("scara").unwrap();
    let b = builtin::load("scara-poe").unwrap();
    let mut rng = Rng::new(5);
    for _ in 0..200 {
        let q = [
            rng.uniform(-4.0, 4.0),
            rng.uniform(-4.0, 4.0),
            rng.uniform(-1.0, 1.0),
            rng.uniform(-4.0, 4.0),
        ];
        let qp = [q[0], q[1], -q[2], q[3]];
        assert_pose(&tool(&a, &q), &tool(&b, &qp), 1e-12, "scara vs scara-poe");
    }
}

#[test]
fn puma560_and_puma560_mdh_agree_at_the_tool() {
    let a = builtin::load("puma560").unwrap();
    let b = builtin::load("puma560-mdh").unwrap();
    let mut rng = Rng::new(6);
    for _ in 0..200 {
        let q = rng.config(&a);
        assert_pose(&tool(&a, &q), &tool(&b, &q), 1e-12, "puma560 vs mdh");
    }
    assert_eq!(
        a.variables().iter().map(|v| v.limits).collect::<Vec<_>>(),
        b.variables().iter().map(|v| v.limits).collect::<Vec<_>>()
    );
}

#[test]
fn every_rotation_of_every_builtin_is_orthonormal() {
    let mut rng = Rng::new(7);
    for (name, _) in builtin::BUILTINS {
        let m = builtin::load(name).unwrap();
        let mut data = m.data();
        for _ in 0..100 {
            let q = rng.config(&m);
            m.forward_kinematics(&q, &mut data).unwrap();
            for (f, p) in data.o_m_frame.iter().enumerate() {
                let e = orthonormality_error(&p.rotation);
                assert!(
                    e < 1e-12,
                    "{name} frame {}: error {e:e}",
                    m.frames()[f].name
                );
                assert!((det3(&p.rotation) - 1.0).abs() < 1e-12);
            }
        }
    }
}

#[test]
fn classic_arms_match_their_closed_forms() {
    let mut rng = Rng::new(8);
    // Cartesian (Spong): joint 1 slides along z0, joint 2 along y0, joint 3 along x0.
    let cart = builtin::load("cartesian").unwrap();
    // Anthropomorphic (Siciliano 2.9.4): p = [c1(a2c2 + a3c23), s1(a2c2 + a3c23), a2s2 + a3s23].
    let anth = builtin::load("anthropomorphic").unwrap();
    // Spherical (Siciliano 2.9.3): p = [c1s2d3 − s1d2, s1s2d3 + c1d2, c2d3].
    let sph = builtin::load("spherical").unwrap();
    // Cylindrical (Spong): p = [−s1 d3, c1 d3, d1 + d2] with d1 = 0.5.
    let cyl = builtin::load("cylindrical").unwrap();
    for _ in 0..50 {
        let q = rng.config(&anth);
        let (a2, a3) = (0.5, 0.4);
        let (s1, c1) = q[0].sin_cos();
        let r = a2 * q[1].cos() + a3 * (q[1] + q[2]).cos();
        let z = a2 * q[1].sin() + a3 * (q[1] + q[2]).sin();
        let p = tool(&anth, &q).translation;
        for (g, w) in p.iter().zip([c1 * r, s1 * r, z]) {
            assert!((g - w).abs() < 1e-12, "anthropomorphic {p:?}");
        }

        let q = rng.config(&sph);
        let d2 = 0.2;
        let (s1, c1) = q[0].sin_cos();
        let (s2, c2) = q[1].sin_cos();
        let d3 = q[2];
        let p = tool(&sph, &q).translation;
        let want = [c1 * s2 * d3 - s1 * d2, s1 * s2 * d3 + c1 * d2, c2 * d3];
        for (g, w) in p.iter().zip(want) {
            assert!((g - w).abs() < 1e-12, "spherical {p:?} vs {want:?}");
        }

        // Joint 3 slides along z2 = R1·Rx(−π/2)·z = [−s1, c1, 0].
        let q = rng.config(&cyl);
        let (s1, c1) = q[0].sin_cos();
        let p = tool(&cyl, &q).translation;
        let want = [-s1 * q[2], c1 * q[2], 0.5 + q[1]];
        for (g, w) in p.iter().zip(want) {
            assert!((g - w).abs() < 1e-12, "cylindrical {p:?} vs {want:?}");
        }

        let q = rng.config(&cart);
        let p = tool(&cart, &q).translation;
        // z1 = y0 (α1 = −π/2); frame 2 = Rz(−π/2) Rx(−π/2) in frame 1, so z2 = x0.
        let want = [q[2], q[1], q[0]];
        for (g, w) in p.iter().zip(want) {
            assert!((g - w).abs() < 1e-12, "cartesian {p:?} vs {want:?}");
        }
    }
}
