//! FK speed: fwdkin's single-configuration FK (every link and frame), its
//! batch FK (end-effector poses, and one frame's positions) and the `k` crate
//! (set_joint_positions_unchecked + update_transforms) on the same URDFs.
//!
//! `cargo bench -p fwdkin --bench fk` (portable build), or with
//! `RUSTFLAGS="-C target-cpu=native"` for this machine's CPU. Batch figures
//! are per batch of 1024 configurations; criterion's `thrpt` line gives
//! configurations per second.

#[path = "../tests/support/mod.rs"]
mod support;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use fwdkin::batch::BatchFk;
use fwdkin::Pose;
use std::hint::black_box;
use std::time::Duration;

const CONFIGS: usize = 1024;

fn fk(c: &mut Criterion) {
    for support::BenchRobot {
        name,
        path,
        model,
        qs,
        configs,
        ee,
    } in support::bench_robots(CONFIGS)
    {
        let mut g = c.benchmark_group(name);
        g.warm_up_time(Duration::from_millis(500))
            .measurement_time(Duration::from_secs(2))
            .sample_size(30);

        let mut data = model.data();
        let mut i = 0;
        g.bench_function("fwdkin single all frames", |b| {
            b.iter(|| {
                i = (i + 1) & (CONFIGS - 1);
                model
                    .forward_kinematics(black_box(&configs[i]), &mut data)
                    .unwrap();
                black_box(&data.o_m_frame);
            })
        });
        g.bench_function("fwdkin single reference tree walk", |b| {
            b.iter(|| {
                i = (i + 1) & (CONFIGS - 1);
                model
                    .forward_kinematics_reference(black_box(&configs[i]), &mut data)
                    .unwrap();
                black_box(&data.o_m_frame);
            })
        });

        let leaves = BatchFk::end_effectors(&model).unwrap();
        let one = BatchFk::new(&model, &[ee]).unwrap();
        let mut poses = vec![Pose::IDENTITY; CONFIGS];
        let mut leaf_poses = vec![Pose::IDENTITY; CONFIGS * leaves.frames().len()];
        let mut positions = vec![[0.0; 3]; CONFIGS];
        g.throughput(Throughput::Elements(CONFIGS as u64));
        g.bench_function(BenchmarkId::new("fwdkin batch ee pose", CONFIGS), |b| {
            b.iter(|| one.poses(black_box(&qs), &mut poses).unwrap())
        });
        g.bench_function(
            BenchmarkId::new("fwdkin batch all leaf poses", CONFIGS),
            |b| b.iter(|| leaves.poses(black_box(&qs), &mut leaf_poses).unwrap()),
        );
        g.bench_function(
            BenchmarkId::new("fwdkin batch ee positions", CONFIGS),
            |b| b.iter(|| one.positions(black_box(&qs), &mut positions).unwrap()),
        );
        g.throughput(Throughput::Elements(1));

        let chain = k::Chain::<f64>::from_urdf_file(&path).unwrap();
        let kq: Vec<Vec<f64>> = (0..CONFIGS)
            .map(|i| {
                (0..chain.dof())
                    .map(|j| configs[i][j % model.dof()])
                    .collect()
            })
            .collect();
        g.bench_function("k set + update_transforms", |b| {
            b.iter(|| {
                i = (i + 1) & (CONFIGS - 1);
                chain.set_joint_positions_unchecked(black_box(&kq[i]));
                black_box(chain.update_transforms());
            })
        });
        g.finish();
    }
}

criterion_group!(benches, fk);
criterion_main!(benches);
