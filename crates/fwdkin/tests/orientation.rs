//! Orientation representations: round trips over random rotations, exactly
//! singular ones and angles near π; known values; the reference robots' poses.

mod support;

use fwdkin::orientation::{AxisAngle, Quaternion, Representation, RotationVector, Rpy, Zyz};
use fwdkin::pose::{mat_mul, Rotation};
use fwdkin::Pose;
use std::f64::consts::{FRAC_PI_2, PI};
use support::models::{dh_robot, DH_ROBOTS};
use support::{pose, reference, Rng};

fn diff(a: &Rotation, b: &Rotation) -> f64 {
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Written out here, independent of the code under test.
fn rx(a: f64) -> Rotation {
    let (s, c) = a.sin_cos();
    [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]
}
fn ry(a: f64) -> Rotation {
    let (s, c) = a.sin_cos();
    [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
}
fn rz(a: f64) -> Rotation {
    let (s, c) = a.sin_cos();
    [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
}
/// Rotation about a unit axis, from a quaternion product written out.
fn about(axis: [f64; 3], angle: f64) -> Rotation {
    let (s, w) = (angle / 2.0).sin_cos();
    let [x, y, z] = axis.map(|v| v * s);
    [
        [
            w * w + x * x - y * y - z * z,
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            w * w - x * x + y * y - z * z,
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            w * w - x * x - y * y + z * z,
        ],
    ]
}

fn random_axis(rng: &mut Rng) -> [f64; 3] {
    let z = rng.uniform(-1.0, 1.0);
    let t = rng.uniform(-PI, PI);
    let r = (1.0 - z * z).sqrt();
    [r * t.cos(), r * t.sin(), z]
}

/// Random rotations plus the hard ones: exactly singular for each
/// representation, and angles π − 1e-9, π − 1e-12, π, 1e-9, 0.
fn test_rotations() -> Vec<Rotation> {
    let mut rng = Rng::new(20261213);
    let mut out = Vec::new();
    for _ in 0..2000 {
        let a = random_axis(&mut rng);
        out.push(about(a, rng.uniform(0.0, PI)));
    }
    for _ in 0..200 {
        let a = random_axis(&mut rng);
        for angle in [PI, PI - 1e-9, PI - 1e-12, PI - 1e-15, 1e-9, 1e-14, 0.0] {
            out.push(about(a, angle));
        }
        let (y, r) = (rng.uniform(-PI, PI), rng.uniform(-PI, PI));
        for p in [FRAC_PI_2, -FRAC_PI_2, FRAC_PI_2 - 1e-9, -FRAC_PI_2 + 1e-13] {
            out.push(mat_mul(&mat_mul(&rz(y), &ry(p)), &rx(r)));
        }
        for b in [0.0, PI, 1e-9, PI - 1e-9, 1e-13] {
            out.push(mat_mul(&mat_mul(&rz(y), &ry(b)), &rz(r)));
        }
    }
    // Exact half turns about the coordinate axes and their diagonals.
    for a in [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]] {
        out.push(about(a, PI));
    }
    out.push([[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]);
    out.push([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]]);
    out
}

#[test]
fn quaternion_round_trip_with_canonical_sign() {
    for r in test_rotations() {
        let q = Quaternion::from_rotation(&r);
        let n = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
        assert!((n - 1.0).abs() < 1e-15, "{q:?}");
        assert!(q.w >= 0.0);
        if q.w == 0.0 {
            let first = [q.x, q.y, q.z].into_iter().find(|v| *v != 0.0).unwrap();
            assert!(first > 0.0, "{q:?}");
        }
        assert!(diff(&q.to_rotation(), &r) < 1e-14, "{r:?} -> {q:?}");
    }
}

#[test]
fn quaternion_near_pi_keeps_full_accuracy() {
    // Angle π − 1e-9 about a tilted axis: w = sin(5e-10) must come out with
    // full relative accuracy (a trace-only formula would lose it).
    let a = [0.6, 0.0, 0.8];
    let r = about(a, PI - 1e-9);
    let q = Quaternion::from_rotation(&r);
    // Absolute accuracy 1e-15 (a trace-based w = √(1 + tr R)/2 would be off by ~1e-8).
    assert!((q.w - 5e-10).abs() < 1e-15, "{q:?} {}", q.w - 5e-10);
    assert!((q.x - 0.6).abs() < 1e-15 && (q.z - 0.8).abs() < 1e-15);
}

#[test]
fn quaternion_known_values() {
    let h = 0.5f64.sqrt();
    let q = Quaternion::from_rotation(&Pose::rot_z(FRAC_PI_2).rotation);
    assert_eq!(q.x, 0.0);
    assert_eq!(q.y, 0.0);
    assert!((q.w - h).abs() < 2e-16 && (q.z - h).abs() < 2e-16);
    let q = Quaternion::from_rotation(&Pose::rot_x(PI).rotation);
    assert_eq!(q.to_array(), [0.0, 1.0, 0.0, 0.0]);
    // Rz(−π/2): w > 0, z < 0.
    let q = Quaternion::from_rotation(&rz(-FRAC_PI_2));
    assert!((q.w - h).abs() < 2e-16 && (q.z + h).abs() < 2e-16, "{q:?}");
}

#[test]
fn rpy_round_trip_ranges_and_singular_flag() {
    for r in test_rotations() {
        let a = Rpy::from_rotation(&r);
        assert!(diff(&a.to_rotation(), &r) < 1e-12, "{r:?} -> {a:?}");
        assert!(
            a.roll > -PI && a.roll <= PI && a.yaw > -PI && a.yaw <= PI,
            "{a:?}"
        );
        assert!(a.pitch.abs() <= FRAC_PI_2, "{a:?}");
        let cp = r[0][0].hypot(r[1][0]);
        assert_eq!(a.singular, cp < 1e-12, "{r:?}");
        if a.singular {
            assert_eq!(a.roll, 0.0);
        }
    }
    // Exactly singular: pitch π/2, only yaw − roll is fixed.
    let a = Rpy::from_rotation(&mat_mul(&mat_mul(&rz(0.9), &ry(FRAC_PI_2)), &rx(0.4)));
    assert!(a.singular && (a.yaw - 0.5).abs() < 1e-12 && (a.pitch - FRAC_PI_2).abs() < 1e-12);
    // pitch −π/2: yaw + roll.
    let a = Rpy::from_rotation(&mat_mul(&mat_mul(&rz(0.9), &ry(-FRAC_PI_2)), &rx(0.4)));
    assert!(a.singular && (a.yaw - 1.3).abs() < 1e-12, "{a:?}");
}

#[test]
fn rpy_recovers_generic_angles() {
    let mut rng = Rng::new(7);
    for _ in 0..1000 {
        let (r, p, y) = (
            rng.uniform(-3.1, 3.1),
            rng.uniform(-1.5, 1.5),
            rng.uniform(-3.1, 3.1),
        );
        let a = Rpy::from_rotation(&Pose::from_rpy(r, p, y).rotation);
        assert!(
            (a.roll - r).abs() < 1e-12 && (a.pitch - p).abs() < 1e-12 && (a.yaw - y).abs() < 1e-12
        );
        assert!(!a.singular);
    }
    // roll = π stays π (the range is (−π, π]).
    let a = Rpy::from_rotation(&rx(PI));
    assert_eq!((a.roll, a.pitch, a.yaw), (PI, 0.0, 0.0));
}

#[test]
fn zyz_round_trip_ranges_and_singular_flag() {
    for r in test_rotations() {
        let a = Zyz::from_rotation(&r);
        assert!(diff(&a.to_rotation(), &r) < 1e-12, "{r:?} -> {a:?}");
        assert!(a.alpha > -PI && a.alpha <= PI && a.gamma > -PI && a.gamma <= PI);
        assert!((0.0..=PI).contains(&a.beta), "{a:?}");
        assert_eq!(a.singular, r[0][2].hypot(r[1][2]) < 1e-12);
        if a.singular {
            assert_eq!(a.gamma, 0.0);
        }
    }
    let mut rng = Rng::new(8);
    for _ in 0..1000 {
        let (al, b, g) = (
            rng.uniform(-3.1, 3.1),
            rng.uniform(0.01, 3.1),
            rng.uniform(-3.1, 3.1),
        );
        let a = Zyz::from_rotation(&mat_mul(&mat_mul(&rz(al), &ry(b)), &rz(g)));
        assert!(
            (a.alpha - al).abs() < 1e-12
                && (a.beta - b).abs() < 1e-12
                && (a.gamma - g).abs() < 1e-12
        );
    }
    // β = 0: only α + γ.
    let a = Zyz::from_rotation(&mat_mul(&rz(0.3), &rz(0.5)));
    assert!(a.singular && (a.alpha - 0.8).abs() < 1e-15 && a.beta == 0.0);
}

#[test]
fn axis_angle_and_rotation_vector_round_trip() {
    for r in test_rotations() {
        let a = AxisAngle::from_rotation(&r);
        assert!(diff(&a.to_rotation(), &r) < 1e-12, "{r:?} -> {a:?}");
        assert!((0.0..=PI).contains(&a.angle));
        let n = a.axis.iter().map(|v| v * v).sum::<f64>();
        assert!((n - 1.0).abs() < 1e-14);
        if a.angle == PI {
            let first = a.axis.into_iter().find(|v| *v != 0.0).unwrap();
            assert!(first > 0.0, "{a:?}");
            assert!(a.singular);
        }
        if a.angle == 0.0 {
            assert_eq!(a.axis, [1.0, 0.0, 0.0]);
            assert!(a.singular);
        }
        let v = RotationVector::from_rotation(&r);
        assert!(diff(&v.to_rotation(), &r) < 1e-12, "{r:?} -> {v:?}");
        let norm = v.vector.iter().map(|x| x * x).sum::<f64>().sqrt();
        assert!(norm <= PI + 1e-15);
    }
}

#[test]
fn axis_angle_known_values() {
    let a = AxisAngle::from_rotation(&about([0.0, 0.6, -0.8], PI - 1e-9));
    assert!(!a.singular);
    assert!((a.angle - (PI - 1e-9)).abs() < 1e-15, "{a:?}");
    assert!((a.axis[1] - 0.6).abs() < 1e-12 && (a.axis[2] + 0.8).abs() < 1e-12);
    // At exactly π the axis (0, −0.6, 0.8) is reported as (0, 0.6, −0.8).
    let a = AxisAngle::from_rotation(&about([0.0, -0.6, 0.8], PI));
    assert!(a.singular && a.angle == PI);
    assert!(a.axis[0] == 0.0 && (a.axis[1] - 0.6).abs() < 1e-15 && (a.axis[2] + 0.8).abs() < 1e-15);
    // Small rotation vectors keep their relative accuracy.
    let v = RotationVector::from_rotation(&about([0.0, 0.0, 1.0], 1e-10));
    assert!((v.vector[2] - 1e-10).abs() < 1e-24, "{v:?}");
    let v = RotationVector::from_rotation(&about([1.0, 0.0, 0.0], -0.5));
    assert!((v.vector[0] + 0.5).abs() < 1e-15 && !v.singular);
}

#[test]
fn every_representation_reproduces_the_reference_robot_poses() {
    let mut checked = 0;
    for name in DH_ROBOTS {
        let (_, j) = dh_robot(name);
        for case in j["cases"].as_array().unwrap() {
            let r = pose(&case["fkine"]).rotation;
            for repr in Representation::ALL {
                let (c, _) = repr.components(&r);
                let back = repr.to_rotation(&c).unwrap();
                assert!(diff(&back, &r) < 1e-12, "{name} {}: {c:?}", repr.name());
                checked += 1;
            }
        }
    }
    for name in support::URDF_ROBOTS {
        let j = reference(&format!("{name}.json"));
        for case in j["cases"].as_array().unwrap().iter().take(10) {
            for (_, m) in case["poses"].as_object().unwrap() {
                let r = pose(m).rotation;
                for repr in Representation::ALL {
                    let (c, _) = repr.components(&r);
                    assert!(diff(&repr.to_rotation(&c).unwrap(), &r) < 1e-12);
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 3000, "{checked}");
}

#[test]
fn representation_rejects_wrong_component_counts() {
    let e = Representation::Quaternion
        .to_rotation(&[1.0, 0.0])
        .unwrap_err()
        .to_string();
    assert!(e.contains("quat needs 4"), "{e}");
    assert!(Representation::Rpy
        .to_rotation(&[f64::NAN, 0.0, 0.0])
        .is_err());
}
