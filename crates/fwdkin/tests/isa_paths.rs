//! Every instruction-set path this CPU can run ([`fwdkin::dispatch`]),
//! forced one after another, against the reference tree walk (an
//! independent, unoptimised composition of every joint's transform) to
//! 1e-12, joint values of ±1000 rad included; batches (dispatched), and
//! single FK and the Jacobian (one path today, checked on each setting). One test function: forcing a path is process-wide.

mod support;

use fwdkin::batch::{self, BatchFk};
use fwdkin::dispatch::{self, Isa};
use fwdkin::jacobian::{Jacobian, Reference};
use fwdkin::{Model, Pose};
use support::Rng;

const MODELS: [&str; 6] = [
    "robots/panda.urdf",
    "robots/ur5.urdf",
    "robots/solo12.urdf",
    "urdf/humanoid32.urdf",
    "urdf/joint_types.urdf",
    "urdf/mimic_chain.urdf",
];

/// Configurations: within the limits, uniform in ±1000 rad, and all ±1000.
fn configs(m: &Model) -> Vec<Vec<f64>> {
    let mut rng = Rng::new(12);
    let mut out: Vec<Vec<f64>> = (0..20).map(|_| rng.config(m)).collect();
    out.extend((0..20).map(|_| rng.config_in(m, 1000.0)));
    let angular = |s: f64| -> Vec<f64> {
        m.variables()
            .iter()
            .map(|v| if v.angular { s } else { 0.1 * s.signum() })
            .collect()
    };
    out.push(angular(1000.0));
    out.push(angular(-1000.0));
    out
}

/// What one path computes for one model: every link and frame pose of every
/// configuration, the batch poses of the leaf frames, and the Jacobians.
struct Results {
    links: Vec<Vec<Pose>>,
    frames: Vec<Vec<Pose>>,
    batch: Vec<Pose>,
    jacobians: Vec<Jacobian>,
}

fn run(m: &Model, qs: &[Vec<f64>]) -> Results {
    let mut data = m.data();
    let (mut links, mut frames, mut jacobians) = (vec![], vec![], vec![]);
    let frame = m.frame_ids().last().unwrap();
    for q in qs {
        m.forward_kinematics(q, &mut data).unwrap();
        links.push(data.o_m_link.clone());
        frames.push(data.o_m_frame.clone());
        let mut j = Jacobian::zeros(m.nv());
        m.jacobian_into(q, frame, Reference::WorldAligned, &mut data, &mut j)
            .unwrap();
        jacobians.push(j);
    }
    let fk = BatchFk::end_effectors(m).unwrap();
    let soa = batch::to_soa(m, qs).unwrap();
    let mut out = vec![Pose::IDENTITY; qs.len() * fk.frames().len()];
    fk.poses(&soa, &mut out).unwrap();
    Results {
        links,
        frames,
        batch: out,
        jacobians,
    }
}

#[test]
fn every_supported_isa_path_matches_the_reference_walk_to_1e_12() {
    let paths = Isa::supported();
    assert!(paths.contains(&Isa::Baseline));
    for rel in MODELS {
        let m = support::load(rel);
        let qs = configs(&m);
        let mut reference = m.data();
        let mut baseline: Option<Results> = None;
        for &isa in &paths {
            dispatch::force(isa).unwrap();
            assert_eq!(fwdkin::isa(), isa.name());
            let got = run(&m, &qs);
            let leaves = BatchFk::end_effectors(&m).unwrap().frames().to_vec();
            for (c, q) in qs.iter().enumerate() {
                m.forward_kinematics_reference(q, &mut reference).unwrap();
                let what =
                    |kind: &str, i: usize| format!("{rel} {} {kind} {i} q={q:?}", isa.name());
                for (l, want) in reference.o_m_link.iter().enumerate() {
                    let d = got.links[c][l].max_abs_diff(want);
                    assert!(d < 1e-12, "{}: {d:e}", what("link", l));
                }
                for (f, want) in reference.o_m_frame.iter().enumerate() {
                    let d = got.frames[c][f].max_abs_diff(want);
                    assert!(d < 1e-12, "{}: {d:e}", what("frame", f));
                }
                for (k, &f) in leaves.iter().enumerate() {
                    let d = got.batch[c * leaves.len() + k]
                        .max_abs_diff(&reference.o_m_frame[f.index()]);
                    assert!(d < 1e-12, "{}: {d:e}", what("batch frame", f.index()));
                }
            }
            // The Jacobian against central differences of the reference
            // walk (an independent derivative), within the limits only.
            let frame = m.frame_ids().last().unwrap();
            for (c, q) in qs.iter().take(20).enumerate() {
                if m.nv() != m.dof() {
                    break; // quaternion joints: velocity ≠ position coordinates
                }
                let fd = support::fd_jacobian(&m, q, frame);
                for (k, col) in fd.iter().enumerate() {
                    let got_col = got.jacobians[c].column(k);
                    for r in 0..6 {
                        let d = (got_col[r] - col[r]).abs();
                        assert!(d < 1e-6, "{rel} {} J[{r}][{k}]: {d:e}", isa.name());
                    }
                }
            }
            // Paths differ only in instruction selection, not in arithmetic:
            // the results equal the baseline's to 1e-12 (in fact bit for bit).
            match &baseline {
                None => baseline = Some(got),
                Some(b) => {
                    for (x, y) in b.jacobians.iter().zip(&got.jacobians) {
                        for k in 0..x.ncols() {
                            for (u, v) in x.column(k).iter().zip(y.column(k)) {
                                assert!((u - v).abs() < 1e-12, "{rel} {}", isa.name());
                            }
                        }
                    }
                    for (x, y) in b.batch.iter().zip(&got.batch) {
                        assert!(x.max_abs_diff(y) < 1e-12, "{rel} {}", isa.name());
                    }
                }
            }
        }
    }
    // Back to what the environment asked for (or the best path).
    dispatch::force(Isa::best()).unwrap();
}
