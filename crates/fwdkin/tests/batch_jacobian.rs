//! The batched geometric Jacobian ([`fwdkin::batch::BatchJacobian`]) against
//! the single-configuration [`fwdkin::Model::jacobian_into`] (to 1e-12, on
//! every instruction-set path this CPU runs, ±1000 rad included) and against
//! central differences of the reference tree walk (an independent derivative).

mod support;

use fwdkin::batch::{self, BatchJacobian};
use fwdkin::dispatch::{self, Isa};
use fwdkin::jacobian::{Jacobian, Reference};
use fwdkin::Model;
use support::Rng;

/// 37 configurations (not a multiple of the lane count): 20 within the
/// limits, 15 in ±1000 rad, and all +1000 / all −1000.
fn configs(m: &Model) -> Vec<Vec<f64>> {
    support::configs_to_1000_rad(m, 5, 20, 15)
}

#[test]
fn batch_jacobian_equals_jacobian_into_on_every_isa_path() {
    for rel in support::DISPATCH_MODELS {
        let m = support::load(rel);
        let qs = configs(&m);
        let soa = batch::to_soa(&m, &qs).unwrap();
        let nv = m.nv();
        let mut data = m.data();
        let mut single = Jacobian::zeros(nv);
        // The last frame and the first frame on a moving body.
        for frame in [
            m.frame_ids().last().unwrap(),
            m.frame_ids().nth(m.frames().len() / 2).unwrap(),
        ] {
            let bj = BatchJacobian::new(&m, frame).unwrap();
            for isa in Isa::supported() {
                dispatch::force(isa).unwrap();
                let mut out = vec![f64::NAN; qs.len() * 6 * nv];
                bj.jacobians(&soa, &mut out).unwrap();
                for (i, q) in qs.iter().enumerate() {
                    m.jacobian_into(q, frame, Reference::WorldAligned, &mut data, &mut single)
                        .unwrap();
                    for r in 0..6 {
                        for c in 0..nv {
                            let (got, want) = (out[i * 6 * nv + r * nv + c], single.get(r, c));
                            // Bit for bit (the Python package promises it); 1e-12 is the contract.
                            assert!(
                                got == want,
                                "{rel} frame {frame} {} config {i} J[{r}][{c}]: {got} vs {want}",
                                isa.name()
                            );
                        }
                    }
                }
            }
        }
    }
    dispatch::force(Isa::best()).unwrap();
}

#[test]
fn batch_jacobian_matches_central_differences_of_the_reference_walk() {
    // Independent of jacobian.rs: differences of the reference tree walk.
    let m = support::load("robots/panda.urdf");
    let frame = m.frame_ids().last().unwrap();
    let mut rng = Rng::new(9);
    let qs: Vec<Vec<f64>> = (0..10).map(|_| rng.config(&m)).collect();
    let soa = batch::to_soa(&m, &qs).unwrap();
    let nv = m.nv();
    let mut out = vec![0.0; qs.len() * 6 * nv];
    BatchJacobian::new(&m, frame)
        .unwrap()
        .jacobians(&soa, &mut out)
        .unwrap();
    let mut reference = m.data();
    let h = 1e-6;
    for (i, q) in qs.iter().enumerate() {
        for k in 0..nv {
            let mut pose = |d: f64| {
                let mut x = q.clone();
                x[k] += d;
                m.forward_kinematics_reference(&x, &mut reference).unwrap();
                reference.o_m_frame[frame.index()]
            };
            let (a, b) = (pose(h), pose(-h));
            for r in 0..3 {
                let fd = (a.translation[r] - b.translation[r]) / (2.0 * h);
                let got = out[i * 6 * nv + r * nv + k];
                assert!(
                    (got - fd).abs() < 1e-6,
                    "config {i} J[{r}][{k}]: {got} vs {fd}"
                );
            }
        }
    }
}

#[test]
fn batch_jacobian_rejects_bad_layout_and_non_finite_joint_values() {
    let m = support::load("robots/ur5.urdf");
    let frame = m.frame_ids().last().unwrap();
    let bj = BatchJacobian::new(&m, frame).unwrap();
    let nv = m.nv();
    let mut out = vec![0.0; 6 * nv + 1];
    let e = bj.jacobians(&vec![0.0; m.dof()], &mut out).unwrap_err();
    assert!(e.to_string().contains("multiple"), "{e}");
    let mut qs = vec![0.1; m.dof() * 2];
    qs[3] = f64::NAN;
    let mut out = vec![0.0; 2 * 6 * nv];
    let e = bj.jacobians(&qs, &mut out).unwrap_err().to_string();
    assert!(!e.contains('\n'), "{e}");
    let other = support::load("robots/ur5.urdf");
    assert!(matches!(
        BatchJacobian::new(&other, frame),
        Err(fwdkin::Error::ForeignId { .. })
    ));
}

/// A chain of every joint type the SIMD path takes: revolute (general
/// axis, offset), helical, flipped prismatic, and a mimic of the first joint.
fn helical_chain() -> Model {
    use fwdkin::elementary::ConstTransform;
    use fwdkin::model::JointSpec;
    use fwdkin::{JointType, ModelBuilder, Pose};
    let mut b = ModelBuilder::new("helical_chain");
    for l in ["base", "a", "b", "c", "d"] {
        b.add_named_link(l);
    }
    let o = |x: f64, y: f64, z: f64, r: f64| {
        let mut t = Pose::from_rpy(r, 0.2, -0.1);
        t.translation = [x, y, z];
        ConstTransform::from_pose(t)
    };
    let mut r1 = JointSpec::of_type("r1", JointType::Revolute)
        .between("base", "a")
        .origin(o(0.1, 0.0, 0.3, 0.0))
        .axis([0.0, 0.6, 0.8]);
    r1.offset = 0.3;
    let h = JointSpec::of_type("h", JointType::Helical { pitch: 0.05 })
        .between("a", "b")
        .origin(o(0.0, 0.2, 0.1, 0.4))
        .axis([1.0, 0.0, 0.0]);
    let mut p = JointSpec::of_type("p", JointType::Prismatic)
        .between("b", "c")
        .origin(o(0.3, 0.0, 0.0, -0.3))
        .axis([0.0, 0.0, 1.0]);
    p.flip = true;
    let mut m = JointSpec::of_type("m", JointType::Revolute)
        .between("c", "d")
        .origin(o(0.0, 0.0, 0.2, 0.7))
        .axis([0.0, 1.0, 0.0]);
    m.mimic = Some(("r1".into(), -1.5, 0.2));
    for s in [r1, h, p, m] {
        b.add_joint(s);
    }
    b.add_frame(
        "tool",
        "d",
        ConstTransform::from_pose(Pose::trans(0.0, 0.1, 0.05)),
    );
    b.build().unwrap()
}

#[test]
fn batch_jacobian_handles_helical_flipped_prismatic_and_mimic_joints() {
    let m = helical_chain();
    let frame = m.frame_id("tool").unwrap();
    let qs = configs(&m);
    let soa = batch::to_soa(&m, &qs).unwrap();
    let nv = m.nv();
    let mut out = vec![0.0; qs.len() * 6 * nv];
    BatchJacobian::new(&m, frame)
        .unwrap()
        .jacobians(&soa, &mut out)
        .unwrap();
    let mut data = m.data();
    let mut single = Jacobian::zeros(nv);
    for (i, q) in qs.iter().enumerate() {
        m.jacobian_into(q, frame, Reference::WorldAligned, &mut data, &mut single)
            .unwrap();
        for r in 0..6 {
            for c in 0..nv {
                let (got, want) = (out[i * 6 * nv + r * nv + c], single.get(r, c));
                assert!(
                    (got - want).abs() < 1e-12,
                    "config {i} J[{r}][{c}]: {got} vs {want}"
                );
            }
        }
        // Within the limits, also against differences of the reference walk.
        if i < 20 {
            let fd = support::fd_jacobian(&m, q, frame);
            for (k, col) in fd.iter().enumerate() {
                for r in 0..6 {
                    let got = out[i * 6 * nv + r * nv + k];
                    assert!(
                        (got - col[r]).abs() < 1e-6,
                        "config {i} J[{r}][{k}]: {got} vs {}",
                        col[r]
                    );
                }
            }
        }
    }
}

#[test]
fn copy_from_row_major_gives_back_the_single_jacobian_and_its_manipulability() {
    let m = support::load("robots/panda.urdf");
    let frame = m.frame_ids().last().unwrap();
    let qs = configs(&m);
    let soa = batch::to_soa(&m, &qs).unwrap();
    let nv = m.nv();
    let mut out = vec![0.0; qs.len() * 6 * nv];
    BatchJacobian::new(&m, frame)
        .unwrap()
        .jacobians(&soa, &mut out)
        .unwrap();
    let mut copied = Jacobian::zeros(nv);
    for (q, block) in qs.iter().zip(out.chunks_exact(6 * nv)) {
        copied.copy_from_row_major(block);
        let single = m.jacobian(q, frame, Reference::WorldAligned).unwrap();
        for k in 0..nv {
            for (a, b) in copied.column(k).iter().zip(single.column(k)) {
                assert!((a - b).abs() < 1e-12);
            }
        }
        let rows = [0, 1, 2, 3, 4, 5];
        let (a, b) = (copied.manipulability(&rows), single.manipulability(&rows));
        assert!((a - b).abs() < 1e-12 * b.max(1.0), "{a} vs {b}");
    }
}
