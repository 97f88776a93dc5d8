//! What a geometric Jacobian and the orientation conversions cost.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use fwdkin::jacobian::{Jacobian, Reference};
use fwdkin::orientation::{Quaternion, Rpy};

fn jacobian(c: &mut Criterion) {
    for name in ["puma560", "panda-mdh"] {
        let m = fwdkin::builtin::load(name).unwrap();
        let tool = m.frame_index("tool").unwrap();
        let mut data = m.data();
        let mut j = Jacobian::zeros(m.dof());
        let q: Vec<f64> = (0..m.dof()).map(|i| 0.1 * i as f64 - 0.3).collect();
        c.bench_function(&format!("jacobian_into {name}"), |b| {
            b.iter(|| {
                m.jacobian_into(black_box(&q), tool, Reference::World, &mut data, &mut j)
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

criterion_group!(benches, jacobian, orientation);
criterion_main!(benches);
