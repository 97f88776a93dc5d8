//! What a geometric Jacobian and the orientation conversions cost.
//!
//! On the URDF robots of the FK benches (`panda`, `ur5`, `humanoid32`, the
//! same 1024 random configurations): the end effector's geometric Jacobian
//! in world axes at one configuration (`jacobian_into`, reused buffers; the
//! counterpart of Pinocchio's `computeFrameJacobian`, LOCAL_WORLD_ALIGNED),
//! FK of every frame and that Jacobian in one pass
//! (`forward_kinematics_jacobian`; `computeJointJacobians` +
//! `getFrameJacobian`), and the batched Jacobian ([`BatchJacobian`], per batch
//! of 1024: criterion's `thrpt` gives configurations per second).
//! `FWDKIN_ISA=baseline|v3|avx512` picks the path ([`fwdkin::dispatch`]).

#[path = "../tests/support/mod.rs"]
mod support;

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use fwdkin::batch::BatchJacobian;
use fwdkin::jacobian::{Jacobian, Reference};
use fwdkin::orientation::{Quaternion, Rpy};
use std::time::Duration;

const CONFIGS: usize = 1024;

fn urdf_jacobians(c: &mut Criterion) {
    for support::BenchRobot {
        name,
        model,
        qs,
        configs,
        ee,
        ..
    } in support::bench_robots(CONFIGS)
    {
        let mut g = c.benchmark_group(format!("{name} jacobian"));
        g.warm_up_time(Duration::from_millis(500))
            .measurement_time(Duration::from_secs(2))
            .sample_size(30);
        let mut data = model.data();
        let mut jac = Jacobian::zeros(model.nv());
        let mut i = 0;
        g.bench_function("jacobian_into ee world", |b| {
            b.iter(|| {
                i = (i + 1) & (CONFIGS - 1);
                model
                    .jacobian_into(
                        black_box(&configs[i]),
                        ee,
                        Reference::WorldAligned,
                        &mut data,
                        &mut jac,
                    )
                    .unwrap();
                black_box(jac.get(0, 0))
            })
        });
        g.bench_function("forward_kinematics_jacobian ee world", |b| {
            b.iter(|| {
                i = (i + 1) & (CONFIGS - 1);
                model
                    .forward_kinematics_jacobian(
                        black_box(&configs[i]),
                        ee,
                        Reference::WorldAligned,
                        &mut data,
                        &mut jac,
                    )
                    .unwrap();
                black_box(data.o_m_frame[0].translation[0] + jac.get(0, 0))
            })
        });
        let bj = BatchJacobian::new(&model, ee).unwrap();
        let mut out = vec![0.0; CONFIGS * 6 * model.nv()];
        g.throughput(Throughput::Elements(CONFIGS as u64));
        g.bench_function(BenchmarkId::new("batch jacobian ee world", CONFIGS), |b| {
            b.iter(|| bj.jacobians(black_box(&qs), &mut out).unwrap())
        });
        g.finish();
    }
}

fn jacobian(c: &mut Criterion) {
    for name in ["puma560", "panda-mdh"] {
        let m = fwdkin::builtin::load(name).unwrap();
        let tool = m.frame_id("tool").unwrap();
        let mut data = m.data();
        let mut j = Jacobian::zeros(m.dof());
        let q: Vec<f64> = (0..m.dof()).map(|i| 0.1 * i as f64 - 0.3).collect();
        c.bench_function(&format!("jacobian_into {name}"), |b| {
            b.iter(|| {
                m.jacobian_into(
                    black_box(&q),
                    tool,
                    Reference::WorldAligned,
                    &mut data,
                    &mut j,
                )
                .unwrap();
                black_box(j.get(0, 0))
            })
        });
    }
}

fn orientation(c: &mut Criterion) {
    let r = fwdkin::Pose::from_rpy(0.3, -0.7, 2.1).rotation;
    c.bench_function("quaternion from rotation", |b| {
        b.iter(|| Quaternion::from_rotation(black_box(&r)))
    });
    c.bench_function("rpy from rotation", |b| {
        b.iter(|| Rpy::from_rotation(black_box(&r)))
    });
}

criterion_group!(benches, jacobian, urdf_jacobians, orientation);
criterion_main!(benches);
