use fwdkin::batch::BatchFk;
use fwdkin::Pose;
use std::hint::black_box;
use std::time::Instant;
fn t(name: &str, items: usize, mut f: impl FnMut()) {
    f();
    let mut best = f64::MAX;
    for _ in 0..200 {
        let s = Instant::now();
        f();
        best = best.min(s.elapsed().as_secs_f64() * 1e9 / items as f64);
    }
    println!("{name:40} {best:8.2} ns");
}
fn main() {
    let path = std::env::args().nth(1).unwrap();
    let m = fwdkin::load(&path).unwrap();
    let n = 1024;
    let mut qs = vec![0.0; m.dof() * n];
    for (i, q) in qs.iter_mut().enumerate() {
        *q = ((i * 7919) % 1000) as f64 / 400.0 - 1.2;
    }
    let x: Vec<[f64; 8]> = (0..n).map(|i| [i as f64 * 0.001; 8]).collect();
    t("sin_cos_lanes x8 (per lane)", n * 8, || {
        for v in &x {
            black_box(fwdkin::sincos::sin_cos_lanes(black_box(v)));
        }
    });
    t("sin_cos scalar", n * 8, || {
        for v in &x {
            for a in v {
                black_box(fwdkin::sincos::sin_cos(black_box(*a)));
            }
        }
    });
    t("std sin_cos", n * 8, || {
        for v in &x {
            for a in v {
                black_box(black_box(*a).sin_cos());
            }
        }
    });
    let leaves = fwdkin::batch::leaf_frames(&m);
    let one = BatchFk::new(&m, &leaves[..1]).unwrap();
    let all = BatchFk::new(&m, &leaves).unwrap();
    let mut p1 = vec![Pose::IDENTITY; n];
    let mut pa = vec![Pose::IDENTITY; n * leaves.len()];
    let mut pos = vec![[0.0; 3]; n];
    if std::env::args().nth(2).is_some() {
        for _ in 0..20 {
            one.positions(black_box(&qs), &mut pos).unwrap();
            t("batch 1 ee position", n, || {
                one.positions(black_box(&qs), &mut pos).unwrap()
            });
        }
        return;
    }
    t("batch 1 ee pose", n, || {
        one.poses(black_box(&qs), &mut p1).unwrap()
    });
    t("batch 1 ee position", n, || {
        one.positions(black_box(&qs), &mut pos).unwrap()
    });
    t("batch all leaf poses", n, || {
        all.poses(black_box(&qs), &mut pa).unwrap()
    });
    let mut d = m.data();
    let cf: Vec<Vec<f64>> = (0..n)
        .map(|i| (0..m.dof()).map(|v| qs[v * n + i]).collect())
        .collect();
    t("single forward_kinematics", n, || {
        for q in &cf {
            m.forward_kinematics(black_box(q), &mut d).unwrap();
            black_box(&d);
        }
    });
    t("single link_poses_unchecked", n, || {
        for q in &cf {
            m.link_poses_unchecked(black_box(q), &mut d);
            black_box(&d);
        }
    });
    t("reference", n, || {
        for q in &cf {
            m.forward_kinematics_reference(black_box(q), &mut d)
                .unwrap();
            black_box(&d);
        }
    });
}
