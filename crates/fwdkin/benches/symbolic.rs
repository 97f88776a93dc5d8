//! Generated closed-form FK (benches/generated/*.rs) against the library's
//! numeric FK, for the Puma560 and the UR5; and symbolic generation itself
//! for a 7-joint arm (the Panda, `builtin:panda-mdh`); and reading an 8 KB
//! closed form back (`SymbolicFk::parse`: a long sum and a long product).

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use fwdkin::symbolic::{forward_kinematics, Options};

#[path = "generated/puma560.rs"]
mod puma560;
#[path = "generated/ur5.rs"]
mod ur5;

type Generated = fn(&[f64; 6]) -> [[f64; 4]; 4];

fn fk(c: &mut Criterion) {
    let arms: [(&str, Generated); 2] = [("puma560", puma560::fk), ("ur5", ur5::fk)];
    for (name, generated) in arms {
        let model = fwdkin::builtin::load(name).unwrap();
        let q = [0.3, -0.7, 1.1, 0.4, -0.9, 2.0];
        // Same answer, or the comparison means nothing.
        let tool = model.frame("tool").unwrap().clone();
        let want = model.frame_pose(&q, "tool").unwrap().to_matrix();
        let got = generated(&q);
        for i in 0..4 {
            for j in 0..4 {
                assert!((got[i][j] - want[i][j]).abs() < 1e-12);
            }
        }
        let mut g = c.benchmark_group(format!("fk_{name}"));
        g.bench_function("generated", |b| b.iter(|| generated(black_box(&q))));
        let mut data = model.data();
        g.bench_function("numeric_tool", |b| {
            b.iter(|| {
                model.link_poses_unchecked(black_box(&q), &mut data);
                data.o_m_link[tool.link().index()] * tool.placement.value
            })
        });
        g.bench_function("numeric_all_frames", |b| {
            b.iter(|| model.forward_kinematics(black_box(&q), &mut data).unwrap())
        });
        g.finish();
    }
}

fn generation(c: &mut Criterion) {
    let mut g = c.benchmark_group("symbolic_generation");
    for name in ["panda-mdh", "puma560"] {
        let model = fwdkin::builtin::load(name).unwrap();
        g.bench_function(name, |b| {
            b.iter(|| forward_kinematics(&model, "tool", &Options::default()).unwrap())
        });
    }
    g.finish();
}

fn parse(c: &mut Criterion) {
    let model = fwdkin::builtin::load("planar2r").unwrap();
    let fk = forward_kinematics(&model, "tool", &Options::default()).unwrap();
    // 700 distinct terms (about 8 KB), and 2000 single factors.
    let sum: String = (0..700usize)
        .map(|i| format!(" + {}θ1^{}θ2^{}c1", i + 1, i % 25, i / 25))
        .collect();
    let product = ["c1", "s2"].repeat(1000).join("*");
    let mut g = c.benchmark_group("symbolic_parse");
    g.bench_function("sum_8kb", |b| b.iter(|| fk.parse(black_box(&sum)).unwrap()));
    g.bench_function("product_6kb", |b| {
        b.iter(|| fk.parse(black_box(&product)).unwrap())
    });
    g.finish();
}

criterion_group!(benches, fk, generation, parse);
criterion_main!(benches);
