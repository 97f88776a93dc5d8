//! Helpers shared by the front-end integration tests.
#![allow(dead_code)]

use fwdkin::Pose;
use serde_json::Value;

/// A reference file under `tests/data/reference/`.
pub fn reference(path: &str) -> Value {
    let full = format!("{}/tests/data/reference/{path}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&full).unwrap_or_else(|e| panic!("{full}: {e}"));
    serde_json::from_str(&text).unwrap()
}

/// A JSON 4x4 as a pose (unchecked: reference values are exact rotations).
pub fn pose(v: &Value) -> Pose {
    let m: Vec<Vec<f64>> = serde_json::from_value(v.clone()).unwrap();
    let mut a = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            a[i][j] = m[i][j];
        }
    }
    Pose::from_matrix(&a).unwrap()
}

/// A JSON list of numbers.
pub fn floats(v: &Value) -> Vec<f64> {
    serde_json::from_value(v.clone()).unwrap()
}

/// A JSON 3-vector.
pub fn vec3(v: &Value) -> [f64; 3] {
    let f = floats(v);
    [f[0], f[1], f[2]]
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

/// A tiny deterministic random-number generator (SplitMix64), so tests need no extra crates.
pub struct Rng(u64);

impl Rng {
    /// Seeded generator.
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }
    /// Uniform in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }
    /// A configuration within the model's limits (±π, or ±1 m, where it has none).
    pub fn config(&mut self, model: &fwdkin::Model) -> Vec<f64> {
        model
            .variables()
            .iter()
            .map(|v| match v.limits {
                Some(l) => self.uniform(l.lower, l.upper),
                None if v.angular => self.uniform(-std::f64::consts::PI, std::f64::consts::PI),
                None => self.uniform(-1.0, 1.0),
            })
            .collect()
    }
}
