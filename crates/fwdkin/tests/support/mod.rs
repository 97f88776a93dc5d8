//! Shared by the fast-FK tests and the benches: the benchmark robots.
#![allow(dead_code)]

use fwdkin::Model;

/// Path of a file under `crates/fwdkin/tests/data`.
pub fn data(rel: &str) -> String {
    format!("{}/tests/data/{rel}", env!("CARGO_MANIFEST_DIR"))
}

/// The benchmark robots: (name, URDF path).
pub fn robots() -> Vec<(&'static str, String)> {
    vec![
        ("panda", data("robots/panda.urdf")),
        ("ur5", data("robots/ur5.urdf")),
        ("humanoid32", data("urdf/humanoid32.urdf")),
    ]
}

/// Loads a URDF with fwdkin's loader.
pub fn load_urdf(path: &str) -> Model {
    fwdkin::load(path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// `n` random configurations within the limits (±π where there are none),
/// structure of arrays, from a fixed seed.
pub fn random_soa(model: &Model, n: usize, seed: u64) -> Vec<f64> {
    let mut s = seed;
    let mut qs = vec![0.0; model.dof() * n];
    for (v, var) in model.variables().iter().enumerate() {
        let (lo, hi) = var
            .limits
            .map_or((-std::f64::consts::PI, std::f64::consts::PI), |l| {
                (l.lower, l.upper)
            });
        for i in 0..n {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let u = (s >> 11) as f64 / (1u64 << 53) as f64;
            qs[v * n + i] = lo + u * (hi - lo);
        }
    }
    qs
}

/// Configuration `i` of a structure-of-arrays batch.
pub fn config(qs: &[f64], dof: usize, i: usize) -> Vec<f64> {
    let n = qs.len() / dof.max(1);
    (0..dof).map(|v| qs[v * n + i]).collect()
}
