//! Shared by the operational-space tests: a small RNG, the DH reference
//! robots built from their JSON, and finite differences of FK.
#![allow(dead_code, clippy::needless_range_loop)]

use fwdkin::elementary::ConstTransform;
use fwdkin::expr::Expr;
use fwdkin::frontend::dh::{Convention, DhRow, DhTable};
use fwdkin::model::JointType;
use fwdkin::{Model, Pose};
use serde_json::Value;

/// SplitMix64, kept here so the tests do not depend on the code under test.
pub struct Rng(pub u64);

impl Rng {
    pub fn f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.f64()
    }
}

pub fn data_path(rel: &str) -> String {
    format!("{}/tests/data/{rel}", env!("CARGO_MANIFEST_DIR"))
}

pub fn read_json(rel: &str) -> Value {
    let text = std::fs::read_to_string(data_path(rel)).unwrap();
    serde_json::from_str(&text).unwrap()
}

pub fn matrix(v: &Value) -> [[f64; 4]; 4] {
    let mut m = [[0.0; 4]; 4];
    for (i, row) in v.as_array().unwrap().iter().enumerate() {
        for (j, x) in row.as_array().unwrap().iter().enumerate() {
            m[i][j] = x.as_f64().unwrap();
        }
    }
    m
}

pub fn pose(v: &Value) -> Pose {
    Pose::from_matrix(&matrix(v)).unwrap()
}

/// The DH reference robot `name` (tests/data/reference/dh/NAME.json) and its cases.
pub fn dh_robot(name: &str) -> (Model, Value) {
    let j = read_json(&format!("reference/dh/{name}.json"));
    let convention = match j["convention"].as_str().unwrap() {
        "standard" => Convention::Standard,
        _ => Convention::Modified,
    };
    let rows = j["links"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| {
            let f = |k: &str| l[k].as_f64().unwrap();
            let mut row = if l["type"] == "revolute" {
                DhRow::revolute(f("d"), f("a"), f("alpha"))
            } else {
                DhRow::prismatic(f("theta"), f("a"), f("alpha"))
            };
            row.theta = Expr::Num(f("theta"));
            row.d = Expr::Num(f("d"));
            row.offset = f("offset");
            row.flip = l["flip"].as_bool().unwrap();
            if let Some(q) = l["qlim"].as_array() {
                row = row.with_limits(q[0].as_f64().unwrap(), q[1].as_f64().unwrap());
            }
            row
        })
        .collect();
    let mut t = DhTable::new(name, convention, rows);
    t.base = ConstTransform::from_pose(pose(&j["base"]));
    t.tool = ConstTransform::from_pose(pose(&j["tool"]));
    (t.to_model().unwrap(), j)
}

pub const DH_ROBOTS: [&str; 5] = ["puma560", "stanford", "ur5", "panda", "cobra600"];

/// Random configuration within the sample ranges (limits, else ±π / ±1 m).
pub fn random_q(m: &Model, rng: &mut Rng) -> Vec<f64> {
    m.variables()
        .iter()
        .map(|v| match v.limits {
            Some(l) => rng.range(l.lower, l.upper),
            None if v.angular => rng.range(-3.1, 3.1),
            None => rng.range(-1.0, 1.0),
        })
        .collect()
}

/// Central differences of FK: column k = [dp/dq_k; ω_k] with [ω_k]× = (dR/dq_k) Rᵀ.
pub fn fd_jacobian(m: &Model, q: &[f64], frame: usize) -> Vec<[f64; 6]> {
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

pub fn is_joint_type(m: &Model, t: JointType) -> bool {
    m.joints().iter().any(|j| j.joint_type == t)
}
