//! Test support shared by the integration tests: data paths, the reference
//! JSON (tests/data/reference, see its README) and its 4x4 poses, a small
//! deterministic RNG with random configurations, and finite differences of FK.
//! Each test binary includes it with `mod support;`; not every binary uses
//! every helper.
#![allow(dead_code, clippy::needless_range_loop)]

pub mod models;

use fwdkin::{Model, Pose};
use serde_json::Value;

/// A 4x4 homogeneous matrix, row-major.
pub type Matrix = [[f64; 4]; 4];

/// Path of a file under `crates/fwdkin/tests/data`.
pub fn data(rel: &str) -> String {
    format!("{}/tests/data/{rel}", env!("CARGO_MANIFEST_DIR"))
}

/// A reference file under `tests/data/reference/`, parsed.
pub fn reference(rel: &str) -> Value {
    let full = data(&format!("reference/{rel}"));
    let text = std::fs::read_to_string(&full).unwrap_or_else(|e| panic!("{full}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{full}: {e}"))
}

/// The URDF robots of `tests/data/robots` that have reference poses
/// (`tests/data/reference/NAME.json`).
pub const URDF_ROBOTS: [&str; 5] = ["ur5", "panda", "iiwa14", "kinova_j2s6s200", "solo12"];

/// The paths under `tests/data` of the [`URDF_ROBOTS`], then `more`.
pub fn urdf_files(more: &[&str]) -> Vec<String> {
    URDF_ROBOTS
        .iter()
        .map(|r| format!("robots/{r}.urdf"))
        .chain(more.iter().map(|f| f.to_string()))
        .collect()
}

/// Loads a model file under `tests/data` (`robots/panda.urdf`, …).
pub fn load(rel: &str) -> Model {
    let path = data(rel);
    fwdkin::load(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The URDF robot `tests/data/robots/NAME.urdf`.
pub fn robot(name: &str) -> Model {
    load(&format!("robots/{name}.urdf"))
}

/// A JSON 4x4 as a matrix.
pub fn matrix(v: &Value) -> Matrix {
    let mut m = [[0.0; 4]; 4];
    for (i, row) in v.as_array().unwrap().iter().enumerate() {
        for (j, x) in row.as_array().unwrap().iter().enumerate() {
            m[i][j] = x.as_f64().unwrap();
        }
    }
    m
}

/// A JSON 4x4 as a pose (reference values are exact rotations).
pub fn pose(v: &Value) -> Pose {
    Pose::from_matrix(&matrix(v)).unwrap()
}

/// A JSON list of numbers.
pub fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// A JSON 3-vector.
pub fn vec3(v: &Value) -> [f64; 3] {
    let f = floats(v);
    [f[0], f[1], f[2]]
}

/// The configuration of a URDF reference case (`q`: {joint name: value}) in
/// the model's variable order.
pub fn urdf_case_q(model: &Model, case: &Value) -> Vec<f64> {
    let mut q = vec![0.0; model.dof()];
    for (joint, v) in case["q"].as_object().unwrap() {
        q[model.variable_id(joint).unwrap().index()] = v.as_f64().unwrap();
    }
    q
}

/// Largest entry-wise difference of two 4×4 matrices.
pub fn max_diff(a: &Matrix, b: &Matrix) -> f64 {
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Asserts two poses agree entry-wise to `tol`.
#[track_caller]
pub fn assert_pose(got: &Pose, want: &Pose, tol: f64, what: &str) {
    let d = got.max_abs_diff(want);
    assert!(
        d <= tol,
        "{what}: differs by {d:e}\n got  {got:?}\n want {want:?}"
    );
}

/// The tests' seeded random numbers: fwdkin's one generator
/// ([`fwdkin::random::Rng`], xoshiro256** checked against its reference
/// vectors in the library), with the helpers the tests use.
pub struct Rng(fwdkin::random::Rng);

impl Rng {
    /// Seeded generator.
    pub fn new(seed: u64) -> Rng {
        Rng(fwdkin::random::Rng::new(seed))
    }
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0.next_u64()
    }
    /// Uniform in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        self.0.next_f64()
    }
    /// Uniform in 0..n (0 when n is 0).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n.max(1) as u64) as usize
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }
    /// A configuration within the model's limits (±π, or ±1 m, where it has none).
    pub fn config(&mut self, model: &Model) -> Vec<f64> {
        self.config_in(model, std::f64::consts::PI)
    }
    /// A configuration within the model's limits (±`max_angle`, or ±1 m,
    /// where it has none).
    pub fn config_in(&mut self, model: &Model, max_angle: f64) -> Vec<f64> {
        model
            .variables()
            .iter()
            .map(|v| match v.limits {
                Some(l) => self.uniform(l.lower, l.upper),
                None if v.angular => self.uniform(-max_angle, max_angle),
                None => self.uniform(-1.0, 1.0),
            })
            .collect()
    }
}

/// `n` random configurations within the limits
/// ([`fwdkin::random::random_configurations_soa`]), structure of arrays
/// (`qs[v * n + i]` = variable v of configuration i), from a fixed seed.
pub fn random_soa(model: &Model, n: usize, seed: u64) -> Vec<f64> {
    fwdkin::random::random_configurations_soa(model, n, &mut fwdkin::random::Rng::new(seed))
}

/// Configuration `i` of a structure-of-arrays batch.
pub fn soa_config(qs: &[f64], dof: usize, i: usize) -> Vec<f64> {
    let n = qs.len() / dof.max(1);
    (0..dof).map(|v| qs[v * n + i]).collect()
}

/// Central differences of FK: column k = [dp/dq_k; ω_k] with [ω_k]× = (dR/dq_k) Rᵀ.
pub fn fd_jacobian(m: &Model, q: &[f64], frame: fwdkin::FrameId) -> Vec<[f64; 6]> {
    let h = 1e-6;
    let r = m.frame_pose(q, frame).unwrap().rotation;
    (0..q.len())
        .map(|k| {
            let mut qp = q.to_vec();
            let mut qm = q.to_vec();
            qp[k] += h;
            qm[k] -= h;
            let a = m.frame_pose(&qp, frame).unwrap();
            let b = m.frame_pose(&qm, frame).unwrap();
            let mut c = [0.0; 6];
            for i in 0..3 {
                c[i] = (a.translation[i] - b.translation[i]) / (2.0 * h);
            }
            // S = dR Rᵀ, skew: ω = (S21, S02, S10).
            let mut s = [[0.0; 3]; 3];
            for i in 0..3 {
                for j in 0..3 {
                    s[i][j] = (0..3)
                        .map(|l| (a.rotation[i][l] - b.rotation[i][l]) / (2.0 * h) * r[j][l])
                        .sum();
                }
            }
            c[3] = s[2][1];
            c[4] = s[0][2];
            c[5] = s[1][0];
            c
        })
        .collect()
}

/// The models that the instruction-set path tests (`isa_paths`,
/// `batch_jacobian`) force every path on: arms, legs, a humanoid, every
/// joint type and a mimic chain.
pub const DISPATCH_MODELS: [&str; 6] = [
    "robots/panda.urdf",
    "robots/ur5.urdf",
    "robots/solo12.urdf",
    "urdf/humanoid32.urdf",
    "urdf/joint_types.urdf",
    "urdf/mimic_chain.urdf",
];

/// `within` random configurations within the limits, `wide` with the
/// unlimited angles uniform in ±1000 rad, then every angle at +1000 and at
/// −1000 rad (lengths ±0.1 m): the test range of the fast paths.
pub fn configs_to_1000_rad(m: &Model, seed: u64, within: usize, wide: usize) -> Vec<Vec<f64>> {
    let mut rng = Rng::new(seed);
    let mut out: Vec<Vec<f64>> = (0..within).map(|_| rng.config(m)).collect();
    out.extend((0..wide).map(|_| rng.config_in(m, 1000.0)));
    for s in [1000.0f64, -1000.0] {
        out.push(
            m.variables()
                .iter()
                .map(|v| if v.angular { s } else { 0.1 * s.signum() })
                .collect(),
        );
    }
    out
}

/// The URDF robots of the criterion benches (`fk`, `jacobian`): name and
/// path under `tests/data`.
pub const BENCH_ROBOTS: [(&str, &str); 3] = [
    ("panda", "robots/panda.urdf"),
    ("ur5", "robots/ur5.urdf"),
    ("humanoid32", "urdf/humanoid32.urdf"),
];

/// A bench robot with its inputs: `n` random configurations within the
/// limits (seed 42), as one structure-of-arrays batch and one `Vec` each,
/// and its deepest end-effector frame ([`Model::deepest_frame`]).
pub struct BenchRobot {
    pub name: &'static str,
    pub path: String,
    pub model: Model,
    pub qs: Vec<f64>,
    pub configs: Vec<Vec<f64>>,
    pub ee: fwdkin::FrameId,
}

/// The [`BENCH_ROBOTS`] with `n` configurations each.
pub fn bench_robots(n: usize) -> Vec<BenchRobot> {
    BENCH_ROBOTS
        .iter()
        .map(|&(name, rel)| {
            let model = load(rel);
            let qs = random_soa(&model, n, 42);
            let configs = (0..n).map(|i| soa_config(&qs, model.dof(), i)).collect();
            let ee = model
                .deepest_frame(&model.end_effector_frames())
                .expect("an end effector");
            BenchRobot {
                name,
                path: data(rel),
                model,
                qs,
                configs,
                ee,
            }
        })
        .collect()
}
