//! Workspace throughput: end-effector positions per second on all cores.
//!
//! - `positions`: batched FK only (`batch::par_positions` on 1M random
//!   configurations within the limits, structure of arrays);
//! - `sample`: the whole `workspace::sample` (sampling, FK, occupancy grid,
//!   volume), 1M and 10M samples.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use fwdkin::workspace::{self, Options};
use std::hint::black_box;
use std::time::Duration;

const ARMS: [&str; 2] = ["puma560", "panda-mdh"];

fn random_configs(model: &fwdkin::Model, n: usize) -> Vec<f64> {
    fwdkin::random::random_configurations_soa(model, n, &mut fwdkin::random::Rng::new(1))
}

fn positions(c: &mut Criterion) {
    let mut g = c.benchmark_group("workspace/positions");
    g.sample_size(10).measurement_time(Duration::from_secs(4));
    let n = 1_000_000;
    for arm in ARMS {
        let model = fwdkin::builtin::load(arm).unwrap();
        let tool = model.frame_id("tool").unwrap();
        let qs = random_configs(&model, n);
        let mut out = vec![[0.0; 3]; n];
        g.throughput(Throughput::Elements(n as u64));
        g.bench_function(BenchmarkId::from_parameter(arm), |b| {
            b.iter(|| fwdkin::batch::par_positions(&model, tool, black_box(&qs), &mut out).unwrap())
        });
    }
    g.finish();
}

fn sample(c: &mut Criterion) {
    let mut g = c.benchmark_group("workspace/sample");
    g.sample_size(10).measurement_time(Duration::from_secs(6));
    for (arm, n) in [
        ("puma560", 1_000_000u64),
        ("panda-mdh", 1_000_000),
        ("puma560", 10_000_000),
    ] {
        let model = fwdkin::builtin::load(arm).unwrap();
        let options = Options {
            samples: n,
            ..Options::default()
        };
        g.throughput(Throughput::Elements(n));
        g.bench_function(BenchmarkId::new(arm, n), |b| {
            b.iter(|| workspace::sample(&model, black_box(&options), None).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, positions, sample);
criterion_main!(benches);
