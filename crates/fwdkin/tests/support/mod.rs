//! Shared by the fast-FK tests and the benches: the benchmark robots.
#![allow(dead_code)]

use fwdkin::elementary::ConstTransform;
use fwdkin::model::{JointSpec, JointType, Link, ModelBuilder};
use fwdkin::{Model, Pose};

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

/// Loads a URDF with fwdkin's loader, or, while that is not on this branch
/// yet, with the small reader below (the URDF subset these files use).
pub fn load_urdf(path: &str) -> Model {
    fwdkin::load(path).unwrap_or_else(|_| read_urdf_subset(path))
}

fn nums(s: Option<&str>, default: [f64; 3]) -> [f64; 3] {
    match s {
        None => default,
        Some(s) => {
            let v: Vec<f64> = s.split_whitespace().map(|x| x.parse().unwrap()).collect();
            [v[0], v[1], v[2]]
        }
    }
}

/// Links, joints (origin, axis, limits, mimic) of a URDF: no geometry.
fn read_urdf_subset(path: &str) -> Model {
    let text = std::fs::read_to_string(path).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    let robot = doc.root_element();
    let mut b = ModelBuilder::new(robot.attribute("name").unwrap_or("robot"));
    for l in robot.children().filter(|n| n.has_tag_name("link")) {
        let link = Link {
            name: l.attribute("name").unwrap().to_string(),
            ..Default::default()
        };
        b.add_link(link, true);
    }
    for j in robot.children().filter(|n| n.has_tag_name("joint")) {
        let child = |tag: &str| j.children().find(|n| n.has_tag_name(tag));
        let kind = match j.attribute("type").unwrap() {
            "revolute" => JointType::Revolute,
            "continuous" => JointType::Continuous,
            "prismatic" => JointType::Prismatic,
            "fixed" => JointType::Fixed,
            t => panic!("joint type {t} not in the subset"),
        };
        let origin = child("origin");
        let xyz = nums(origin.and_then(|o| o.attribute("xyz")), [0.0; 3]);
        let rpy = nums(origin.and_then(|o| o.attribute("rpy")), [0.0; 3]);
        let axis = nums(
            child("axis").and_then(|a| a.attribute("xyz")),
            [1.0, 0.0, 0.0],
        );
        let pose = Pose::from_translation(xyz) * Pose::from_rpy(rpy[0], rpy[1], rpy[2]);
        let mut spec = JointSpec::new(
            j.attribute("name").unwrap(),
            kind,
            child("parent").unwrap().attribute("link").unwrap(),
            child("child").unwrap().attribute("link").unwrap(),
            ConstTransform::from_pose(pose),
            axis,
        );
        if let Some(l) = child("limit") {
            if let (Some(lo), Some(hi)) = (l.attribute("lower"), l.attribute("upper")) {
                spec = spec.with_limits(lo.parse().unwrap(), hi.parse().unwrap());
            }
        }
        if let Some(m) = child("mimic") {
            let f = |a: &str, d: f64| m.attribute(a).map_or(d, |v| v.parse().unwrap());
            spec.mimic = Some((
                m.attribute("joint").unwrap().to_string(),
                f("multiplier", 1.0),
                f("offset", 0.0),
            ));
        }
        b.add_joint(spec);
    }
    b.build().unwrap()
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
