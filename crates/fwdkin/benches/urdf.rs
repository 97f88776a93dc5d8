//! URDF loading and all-link FK: fwdkin against the `k` crate (0.32, which
//! parses with urdf-rs) on the same files, in the same run.
//!
//! `cargo bench -p fwdkin --bench urdf -- --warm-up-time 1 --measurement-time 3`
//!
//! - `load`: file to model (`fwdkin::frontend::urdf::load_file`, which also
//!   validates the tree) vs `k::Chain::from_urdf_file`, on the three robots
//!   of the performance figures (Panda without its mimic tag, UR5, the
//!   32-DOF humanoid: `fwdkin bench`'s `load_us`, beside Pinocchio's
//!   `buildModelFromUrdf` in `report.sh`) and the Solo 12;
//! - `fk all links`: the world pose of every link for one configuration,
//!   fwdkin `forward_kinematics` into a reused `Data` (which checks `q`'s
//!   length and finiteness) vs k `set_joint_positions_unchecked` +
//!   `update_transforms` (k's fastest path: its checked `set_joint_positions`
//!   also rejects values outside the limits; `update_transforms` returns a
//!   new `Vec`).
//! - `load chain`: generated serial chains of 1 000 to 64 000 links; the
//!   time per link (criterion's `thrpt`) stays flat but for one step where
//!   the model outgrows the caches: loading is linear.
//! - `huge name`: a URDF whose one link name has 10⁴ to 10⁵ characters and
//!   whose joint misspells it: the "did you mean" search is linear in the
//!   name's length (it was quadratic: 2.6 s of CPU for such a file).

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

const ROBOTS: &[&str] = &["panda", "solo12"];
/// The files `load` times, under `tests/data`, named as in the figures.
const LOAD_ROBOTS: &[(&str, &str)] = &[
    ("panda", "urdf/panda_nomimic.urdf"),
    ("ur5", "robots/ur5.urdf"),
    ("humanoid32", "urdf/humanoid32.urdf"),
    ("solo12", "robots/solo12.urdf"),
];
const CONFIGS: usize = 256;

fn path(robot: &str) -> String {
    format!(
        "{}/tests/data/robots/{robot}.urdf",
        env!("CARGO_MANIFEST_DIR")
    )
}

/// Deterministic joint values in [-1, 1].
fn configs(n: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut s = seed;
    (0..CONFIGS)
        .map(|_| {
            (0..n)
                .map(|_| {
                    s = s
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    (s >> 11) as f64 / (1u64 << 52) as f64 - 1.0
                })
                .collect()
        })
        .collect()
}

fn load(c: &mut Criterion) {
    let mut g = c.benchmark_group("load");
    for (robot, file) in LOAD_ROBOTS {
        let p = format!("{}/tests/data/{file}", env!("CARGO_MANIFEST_DIR"));
        g.bench_function(format!("{robot}/fwdkin"), |b| {
            b.iter(|| fwdkin::frontend::urdf::load_file(black_box(&p)).unwrap())
        });
        g.bench_function(format!("{robot}/k"), |b| {
            b.iter(|| k::Chain::<f64>::from_urdf_file(black_box(&p)).unwrap())
        });
    }
    g.finish();
}

fn fk_all_links(c: &mut Criterion) {
    let mut g = c.benchmark_group("fk all links");
    for robot in ROBOTS {
        let p = path(robot);
        let model = fwdkin::frontend::urdf::load_file(&p).unwrap();
        let qs = configs(model.dof(), 42);
        let mut data = model.data();
        let mut i = 0;
        g.bench_function(format!("{robot}/fwdkin"), |b| {
            b.iter(|| {
                i = (i + 1) % CONFIGS;
                model
                    .forward_kinematics(black_box(&qs[i]), &mut data)
                    .unwrap();
                black_box(&data.o_m_link);
            })
        });
        let chain = k::Chain::<f64>::from_urdf_file(&p).unwrap();
        // k counts mimic joints as its own variables (Panda: 9 for fwdkin's 8).
        let kq = configs(chain.dof(), 42);
        g.bench_function(format!("{robot}/k"), |b| {
            b.iter(|| {
                i = (i + 1) % CONFIGS;
                chain.set_joint_positions_unchecked(black_box(&kq[i]));
                black_box(chain.update_transforms());
            })
        });
    }
    g.finish();
}

/// A serial chain of `n` revolute links, for loading time against file size.
fn chain_urdf(n: usize) -> String {
    let mut s = String::from("<robot name=\"chain\">\n<link name=\"l0\"/>\n");
    for i in 1..=n {
        s.push_str(&format!(
            "<link name=\"l{i}\"/><joint name=\"j{i}\" type=\"revolute\"><parent link=\"l{}\"/>\
             <child link=\"l{i}\"/><origin xyz=\"0.1 0 0\" rpy=\"0 0.2 0\"/><axis xyz=\"0 0 1\"/>\
             <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n",
            i - 1
        ));
    }
    s.push_str("</robot>\n");
    s
}

/// Loading time per link against the number of links (linear in size, up
/// to a step where the model outgrows the caches).
fn load_scaling(c: &mut Criterion) {
    let mut g = c.benchmark_group("load chain");
    g.sample_size(10);
    for n in [1_000, 4_000, 16_000, 64_000] {
        let text = chain_urdf(n);
        g.throughput(criterion::Throughput::Elements(n as u64));
        g.bench_function(format!("{n} links"), |b| {
            b.iter(|| fwdkin::frontend::urdf::load_str(black_box(&text), None).unwrap())
        });
    }
    g.finish();
}

/// A URDF whose one link name has `n` characters, misspelt (one character
/// more) by the joint that names it.
fn huge_name_urdf(n: usize) -> String {
    let name = "a".repeat(n);
    format!(
        "<robot name=\"r\"><link name=\"base\"/><link name=\"{name}\"/>\
         <joint name=\"j\" type=\"fixed\"><parent link=\"base\"/><child link=\"{name}b\"/></joint></robot>"
    )
}

/// Refusing a file with a huge misspelt name, suggestion included: the time
/// per character stays flat.
fn huge_name(c: &mut Criterion) {
    let mut g = c.benchmark_group("huge name");
    g.sample_size(10);
    for n in [10_000, 100_000] {
        let text = huge_name_urdf(n);
        g.throughput(criterion::Throughput::Bytes(n as u64));
        g.bench_function(format!("{n} characters"), |b| {
            b.iter(|| fwdkin::frontend::urdf::load_str(black_box(&text), None).unwrap_err())
        });
    }
    g.finish();
}

criterion_group!(benches, load, fk_all_links, load_scaling, huge_name);
criterion_main!(benches);
