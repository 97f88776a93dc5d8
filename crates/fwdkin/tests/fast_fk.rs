//! The compiled FK plan and the batch path against the reference tree walk
//! and against the independent reference poses (Pinocchio, yourdfpy, numpy).

mod support;

use fwdkin::batch::{self, BatchFk};
use fwdkin::{Model, Pose};

fn all_models() -> Vec<Model> {
    let mut v: Vec<Model> = support::URDF_ROBOTS
        .iter()
        .map(|r| support::robot(r))
        .collect();
    v.push(support::load("urdf/humanoid32.urdf"));
    v.push(support::load("urdf/panda_nomimic.urdf"));
    for b in fwdkin::builtin::names() {
        v.push(fwdkin::builtin::load(&b).unwrap());
    }
    v
}

#[test]
fn fast_fk_matches_reference_poses_of_every_urdf_robot() {
    for name in support::URDF_ROBOTS {
        let refdata = support::reference(&format!("{name}.json"));
        let m = support::robot(name);
        let mut data = m.data();
        let mut worst: f64 = 0.0;
        for case in refdata["cases"].as_array().unwrap() {
            let q = support::urdf_case_q(&m, case);
            m.forward_kinematics(&q, &mut data).unwrap();
            for (link, pose) in case["poses"].as_object().unwrap() {
                let f = m.frame_id(link).unwrap();
                worst = worst.max(data.o_m_frame[f.index()].max_abs_diff(&support::pose(pose)));
            }
        }
        assert!(worst < 1e-9, "{name}: {worst:e}");
    }
}

#[test]
fn fast_fk_equals_reference_path_to_1e_12_up_to_1000_rad() {
    for m in all_models() {
        let mut fast = m.data();
        let mut slow = m.data();
        for (k, scale) in [0.0, 1.0, 10.0, 1000.0].into_iter().enumerate() {
            let qs = support::random_soa(&m, 40, 17 + k as u64);
            for i in 0..40 {
                let mut q = support::soa_config(&qs, m.dof(), i);
                if scale != 1.0 {
                    // Angles far outside the limits: ±scale·(value in [−1, 1]).
                    let l = q.len() as f64;
                    for (j, x) in q.iter_mut().enumerate() {
                        *x = scale * ((j as f64 + 1.0) / l) * if i % 2 == 0 { 1.0 } else { -1.0 };
                    }
                }
                m.forward_kinematics(&q, &mut fast).unwrap();
                m.forward_kinematics_reference(&q, &mut slow).unwrap();
                for (f, (a, b)) in fast.o_m_frame.iter().zip(&slow.o_m_frame).enumerate() {
                    let d = a.max_abs_diff(b);
                    assert!(
                        d < 1e-12,
                        "{}: frame {} off by {d:e}",
                        m.name(),
                        m.frames()[f].name
                    );
                }
                for (a, b) in fast.o_m_link.iter().zip(&slow.o_m_link) {
                    assert!(a.max_abs_diff(b) < 1e-12, "{}", m.name());
                }
            }
        }
    }
}

#[test]
fn batch_equals_single_configuration_fk_on_every_robot() {
    for m in all_models() {
        let n = 37;
        let qs = support::random_soa(&m, n, 5);
        let all: Vec<fwdkin::FrameId> = m.frame_ids().collect();
        let fk = BatchFk::new(&m, &all).unwrap();
        let mut poses = vec![Pose::IDENTITY; n * all.len()];
        fk.poses(&qs, &mut poses).unwrap();
        let leaves = m.end_effector_frames();
        assert!(!leaves.is_empty(), "{}", m.name());
        let mut pos = vec![[0.0; 3]; n];
        batch::positions(&m, leaves[0], &qs, &mut pos).unwrap();
        let mut data = m.data();
        for i in 0..n {
            m.forward_kinematics(&support::soa_config(&qs, m.dof(), i), &mut data)
                .unwrap();
            for f in 0..all.len() {
                let d = poses[i * all.len() + f].max_abs_diff(&data.o_m_frame[f]);
                assert!(d < 1e-12, "{} config {i} frame {f}: {d:e}", m.name());
            }
            let t = data.o_m_frame[leaves[0].index()].translation;
            for r in 0..3 {
                assert!((pos[i][r] - t[r]).abs() < 1e-12);
            }
        }
    }
}

#[test]
fn benchmark_robots_have_the_documented_size() {
    let h = support::load("urdf/humanoid32.urdf");
    assert_eq!(
        (h.dof(), h.links().len(), h.data().plan().steps()),
        (32, 120, 32)
    );
    let p = support::robot("panda");
    assert_eq!(
        (
            p.dof(),
            p.data().plan().steps(),
            p.data().plan().folded_links()
        ),
        (8, 9, 3)
    );
    let names: Vec<&str> = p
        .end_effector_frames()
        .iter()
        .map(|&f| p.frames()[f.index()].name.as_str())
        .collect();
    assert_eq!(
        names,
        ["panda_hand_tcp", "panda_leftfinger", "panda_rightfinger"]
    );
}
