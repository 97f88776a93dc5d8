//! Orientation representations: unit quaternion, roll-pitch-yaw, Euler
//! Z-Y-Z, axis-angle and rotation vector, each to and from a rotation matrix.
//!
//! Conventions (all angles in radians, matrices row-major as [`Rotation`]):
//! - [`Quaternion`] `(w, x, y, z)`, `R = I + 2w [v]× + 2 [v]×²` with `v = (x, y, z)`.
//!   `q` and `−q` are the same rotation; fwdkin returns the canonical one,
//!   `w ≥ 0`, and at `w = 0` the first non-zero of `x, y, z` positive.
//! - [`Rpy`] URDF / ROS: `R = Rz(yaw) · Ry(pitch) · Rx(roll)` (equivalently, roll
//!   about the fixed x axis, then pitch about fixed y, then yaw about fixed z);
//!   roll and yaw in (−π, π], pitch in [−π/2, π/2].
//!   Singular at pitch = ±π/2: only yaw − roll (pitch = π/2) or yaw + roll
//!   (pitch = −π/2) is determined; fwdkin sets roll = 0.
//! - [`Zyz`] Euler angles: `R = Rz(α) · Ry(β) · Rz(γ)`; α and γ in (−π, π],
//!   β in [0, π]. Singular at β = 0 (only α + γ determined) and β = π
//!   (only α − γ); fwdkin sets γ = 0.
//! - [`AxisAngle`]: unit axis, angle in [0, π]. Singular at angle 0 (any axis:
//!   fwdkin returns `(1, 0, 0)`) and at π (axis and its opposite: fwdkin
//!   returns the axis whose first non-zero component is positive).
//! - [`RotationVector`]: axis · angle, norm in [0, π]. Unique except at norm π,
//!   where `r` and `−r` are the same rotation (fwdkin picks as for axis-angle).
//!
//! A set is flagged `singular` when it lies within [`SINGULAR_TOL`] of a
//! singularity; the returned values still reproduce the rotation to about
//! that tolerance. Every extraction works from matrix entries of size ~1
//! (two-step Euler extraction, Shepperd's method for quaternions), so
//! accuracy holds up to and at the singularities and near angle π.
//!
//! ```
//! use fwdkin::orientation::{Quaternion, Rpy};
//! use fwdkin::Pose;
//! let r = Pose::rot_z(std::f64::consts::FRAC_PI_2).rotation;
//! let q = Quaternion::from_rotation(&r);
//! assert!((q.w - 0.5f64.sqrt()).abs() < 1e-15 && (q.z - 0.5f64.sqrt()).abs() < 1e-15);
//! let rpy = Rpy::from_rotation(&Pose::from_rpy(0.1, 0.2, 0.3).rotation);
//! assert!((rpy.yaw - 0.3).abs() < 1e-15 && !rpy.singular);
//! ```

use crate::error::{Error, Result};
use crate::pose::{mat_mul, transpose, Pose, Rotation, Vec3};
use std::f64::consts::PI;
use std::str::FromStr;

/// Distance from a singularity (|cos pitch|, sin β, angle or π − angle)
/// below which a set is reported as not unique.
pub const SINGULAR_TOL: f64 = 1e-12;

/// Maps an angle from `atan2` ([−π, π]) into (−π, π], and −0 to 0.
fn wrap(a: f64) -> f64 {
    if a <= -PI {
        a + 2.0 * PI
    } else if a == 0.0 {
        0.0
    } else {
        a
    }
}

// The elementary rotations are the pose module's (exact at right angles).
fn rx(a: f64) -> Rotation {
    Pose::rot_x(a).rotation
}

fn ry(a: f64) -> Rotation {
    Pose::rot_y(a).rotation
}

fn rz(a: f64) -> Rotation {
    Pose::rot_z(a).rotation
}

/// A unit quaternion `w + x i + y j + z k`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quaternion {
    /// Scalar part, cos(angle / 2).
    pub w: f64,
    /// i component.
    pub x: f64,
    /// j component.
    pub y: f64,
    /// k component.
    pub z: f64,
}

impl Quaternion {
    /// The quaternion of a rotation matrix, canonical sign (see the module docs).
    ///
    /// Shepperd's method: of `4w², 4x², 4y², 4z²` (all computable from the
    /// trace and the diagonal) the largest is taken with a square root and
    /// the others from off-diagonal sums and differences divided by it, so
    /// no division by a small number, near angle π included.
    pub fn from_rotation(r: &Rotation) -> Quaternion {
        let t = r[0][0] + r[1][1] + r[2][2];
        let cand = [
            1.0 + t,
            1.0 + 2.0 * r[0][0] - t,
            1.0 + 2.0 * r[1][1] - t,
            1.0 + 2.0 * r[2][2] - t,
        ];
        let mut k = 0;
        for i in 1..4 {
            if cand[i] > cand[k] {
                k = i;
            }
        }
        let s = cand[k].max(0.0).sqrt() * 2.0; // 4·|component|
        let q = match k {
            0 => Quaternion {
                w: s / 4.0,
                x: (r[2][1] - r[1][2]) / s,
                y: (r[0][2] - r[2][0]) / s,
                z: (r[1][0] - r[0][1]) / s,
            },
            1 => Quaternion {
                w: (r[2][1] - r[1][2]) / s,
                x: s / 4.0,
                y: (r[0][1] + r[1][0]) / s,
                z: (r[0][2] + r[2][0]) / s,
            },
            2 => Quaternion {
                w: (r[0][2] - r[2][0]) / s,
                x: (r[0][1] + r[1][0]) / s,
                y: s / 4.0,
                z: (r[1][2] + r[2][1]) / s,
            },
            _ => Quaternion {
                w: (r[1][0] - r[0][1]) / s,
                x: (r[0][2] + r[2][0]) / s,
                y: (r[1][2] + r[2][1]) / s,
                z: s / 4.0,
            },
        };
        q.normalized().canonical()
    }

    /// The rotation matrix (the quaternion is normalised first).
    pub fn to_rotation(&self) -> Rotation {
        let Quaternion { w, x, y, z } = self.normalized();
        [
            [
                1.0 - 2.0 * (y * y + z * z),
                2.0 * (x * y - w * z),
                2.0 * (x * z + w * y),
            ],
            [
                2.0 * (x * y + w * z),
                1.0 - 2.0 * (x * x + z * z),
                2.0 * (y * z - w * x),
            ],
            [
                2.0 * (x * z - w * y),
                2.0 * (y * z + w * x),
                1.0 - 2.0 * (x * x + y * y),
            ],
        ]
    }

    /// The same quaternion scaled to unit norm.
    pub fn normalized(&self) -> Quaternion {
        let n = (self.w * self.w + self.x * self.x + self.y * self.y + self.z * self.z).sqrt();
        Quaternion {
            w: self.w / n,
            x: self.x / n,
            y: self.y / n,
            z: self.z / n,
        }
    }

    /// `q` or `−q`, whichever has `w > 0`, or at `w = 0` the first non-zero
    /// of `x, y, z` positive. Zero components are returned as `+0.0`.
    pub fn canonical(&self) -> Quaternion {
        let c = [self.w, self.x, self.y, self.z];
        let first = c.iter().copied().find(|v| *v != 0.0).unwrap_or(0.0);
        let s = if first < 0.0 { -1.0 } else { 1.0 };
        let f = |v: f64| if v == 0.0 { 0.0 } else { s * v };
        Quaternion {
            w: f(self.w),
            x: f(self.x),
            y: f(self.y),
            z: f(self.z),
        }
    }

    /// `[w, x, y, z]`.
    pub fn to_array(&self) -> [f64; 4] {
        [self.w, self.x, self.y, self.z]
    }
}

/// Roll-pitch-yaw angles, URDF convention `R = Rz(yaw) · Ry(pitch) · Rx(roll)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rpy {
    /// Rotation about x, in (−π, π].
    pub roll: f64,
    /// Rotation about y, in [−π/2, π/2].
    pub pitch: f64,
    /// Rotation about z, in (−π, π].
    pub yaw: f64,
    /// Pitch is within [`SINGULAR_TOL`] of ±π/2: the set is not unique, roll was set to 0.
    pub singular: bool,
}

impl Rpy {
    /// Angles of a rotation matrix.
    ///
    /// Two steps: yaw from the first column, then roll and pitch from
    /// `Rz(yaw)ᵀ R = Ry(pitch) Rx(roll)`, whose entries are all of size ~1,
    /// so the set reproduces `R` to rounding even close to pitch = ±π/2.
    pub fn from_rotation(r: &Rotation) -> Rpy {
        let cp = r[0][0].hypot(r[1][0]);
        if cp < SINGULAR_TOL {
            // R ≈ Rz(yaw ∓ roll) Ry(±π/2): r01 = −sin(yaw'), r11 = cos(yaw').
            return Rpy {
                roll: 0.0,
                pitch: (-r[2][0]).atan2(cp),
                yaw: wrap((-r[0][1]).atan2(r[1][1])),
                singular: true,
            };
        }
        let yaw = r[1][0].atan2(r[0][0]);
        let m = mat_mul(&transpose(&rz(yaw)), r);
        Rpy {
            roll: wrap((-m[1][2]).atan2(m[1][1])),
            pitch: (-m[2][0]).atan2(m[0][0]),
            yaw: wrap(yaw),
            singular: false,
        }
    }

    /// `Rz(yaw) · Ry(pitch) · Rx(roll)`.
    pub fn to_rotation(&self) -> Rotation {
        mat_mul(&mat_mul(&rz(self.yaw), &ry(self.pitch)), &rx(self.roll))
    }

    /// `[roll, pitch, yaw]`.
    pub fn to_array(&self) -> [f64; 3] {
        [self.roll, self.pitch, self.yaw]
    }

    /// `T(φ)` with `ω = T(φ) · [roll˙, pitch˙, yaw˙]` (ω in the world frame):
    /// columns `Rz(yaw) Ry(pitch) x`, `Rz(yaw) y`, `z`; `det T = cos pitch`.
    pub fn rate_matrix(&self) -> Rotation {
        let (sp, cp) = self.pitch.sin_cos();
        let (sy, cy) = self.yaw.sin_cos();
        [[cy * cp, -sy, 0.0], [sy * cp, cy, 0.0], [-sp, 0.0, 1.0]]
    }
}

/// Euler Z-Y-Z angles, `R = Rz(α) · Ry(β) · Rz(γ)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Zyz {
    /// First rotation, about z, in (−π, π].
    pub alpha: f64,
    /// Second, about the new y, in [0, π].
    pub beta: f64,
    /// Third, about the new z, in (−π, π].
    pub gamma: f64,
    /// β is within [`SINGULAR_TOL`] of 0 or π: the set is not unique, γ was set to 0.
    pub singular: bool,
}

impl Zyz {
    /// Angles of a rotation matrix (two steps, as [`Rpy::from_rotation`]).
    pub fn from_rotation(r: &Rotation) -> Zyz {
        let sb = r[0][2].hypot(r[1][2]);
        if sb < SINGULAR_TOL {
            // R ≈ Rz(α ± γ) diag(±1, 1, ±1): r01 = −sin α', r11 = cos α'.
            return Zyz {
                alpha: wrap((-r[0][1]).atan2(r[1][1])),
                beta: sb.atan2(r[2][2]),
                gamma: 0.0,
                singular: true,
            };
        }
        let alpha = r[1][2].atan2(r[0][2]);
        // Rz(α)ᵀ R = Ry(β) Rz(γ) = [[cβcγ, −cβsγ, sβ], [sγ, cγ, 0], [−sβcγ, sβsγ, cβ]].
        let m = mat_mul(&transpose(&rz(alpha)), r);
        Zyz {
            alpha: wrap(alpha),
            beta: m[0][2].atan2(m[2][2]),
            gamma: wrap(m[1][0].atan2(m[1][1])),
            singular: false,
        }
    }

    /// `Rz(α) · Ry(β) · Rz(γ)`.
    pub fn to_rotation(&self) -> Rotation {
        mat_mul(&mat_mul(&rz(self.alpha), &ry(self.beta)), &rz(self.gamma))
    }

    /// `[α, β, γ]`.
    pub fn to_array(&self) -> [f64; 3] {
        [self.alpha, self.beta, self.gamma]
    }

    /// `T(φ)` with `ω = T(φ) · [α˙, β˙, γ˙]` (ω in the world frame):
    /// columns `z`, `Rz(α) y`, `Rz(α) Ry(β) z`; `det T = −sin β`.
    pub fn rate_matrix(&self) -> Rotation {
        let (sa, ca) = self.alpha.sin_cos();
        let (sb, cb) = self.beta.sin_cos();
        [[0.0, -sa, ca * sb], [0.0, ca, sa * sb], [1.0, 0.0, cb]]
    }
}

/// A rotation by `angle` about a unit `axis`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisAngle {
    /// Unit axis.
    pub axis: Vec3,
    /// Angle in [0, π].
    pub angle: f64,
    /// The angle is within [`SINGULAR_TOL`] of 0 (axis arbitrary) or π (axis
    /// sign arbitrary): the set is not unique.
    pub singular: bool,
}

/// Axis whose first non-zero component is positive.
fn positive_first(a: Vec3) -> Vec3 {
    let first = a.iter().copied().find(|v| *v != 0.0).unwrap_or(0.0);
    if first < 0.0 {
        [-a[0], -a[1], -a[2]].map(|v| if v == 0.0 { 0.0 } else { v })
    } else {
        a
    }
}

impl AxisAngle {
    /// Axis and angle of a rotation matrix, through the canonical quaternion
    /// (`angle = 2 atan2(|v|, w)`, accurate at both ends of [0, π]).
    pub fn from_rotation(r: &Rotation) -> AxisAngle {
        let q = Quaternion::from_rotation(r);
        let s = (q.x * q.x + q.y * q.y + q.z * q.z).sqrt();
        let angle = 2.0 * s.atan2(q.w);
        if angle < SINGULAR_TOL || s == 0.0 {
            return AxisAngle {
                axis: [1.0, 0.0, 0.0],
                angle: 0.0,
                singular: true,
            };
        }
        let mut axis = [q.x / s, q.y / s, q.z / s];
        if angle >= PI {
            axis = positive_first(axis);
        }
        AxisAngle {
            axis,
            angle: angle.min(PI),
            singular: PI - angle < SINGULAR_TOL,
        }
    }

    /// Rodrigues' formula.
    pub fn to_rotation(&self) -> Rotation {
        let n = crate::pose::norm(self.axis);
        let a = [self.axis[0] / n, self.axis[1] / n, self.axis[2] / n];
        crate::pose::rodrigues(a, self.angle.sin(), self.angle.cos())
    }

    /// `[ax, ay, az, angle]`.
    pub fn to_array(&self) -> [f64; 4] {
        [self.axis[0], self.axis[1], self.axis[2], self.angle]
    }
}

/// A rotation vector `r = axis · angle` (the exponential coordinates of the rotation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RotationVector {
    /// `axis · angle`, norm in [0, π].
    pub vector: Vec3,
    /// The norm is within [`SINGULAR_TOL`] of π: `r` and `−r` are the same rotation.
    pub singular: bool,
}

impl RotationVector {
    /// The rotation vector of a rotation matrix (from the canonical quaternion:
    /// `r = v · 2 atan2(|v|, w) / |v|`, which tends to `2 v / w` at small angles,
    /// so small rotations keep their full relative accuracy).
    pub fn from_rotation(r: &Rotation) -> RotationVector {
        let q = Quaternion::from_rotation(r);
        let s = (q.x * q.x + q.y * q.y + q.z * q.z).sqrt();
        let angle = 2.0 * s.atan2(q.w);
        let k = if s < 1e-8 {
            // 2 atan(s/w)/s = (2/w)(1 − s²/(3w²) + …); w ≈ 1 here.
            2.0 / q.w * (1.0 - s * s / (3.0 * q.w * q.w))
        } else {
            angle / s
        };
        let mut v = [q.x * k, q.y * k, q.z * k];
        if angle >= PI {
            v = positive_first(v);
        }
        RotationVector {
            vector: v,
            singular: PI - angle < SINGULAR_TOL,
        }
    }

    /// The rotation matrix, `exp([r]×)`.
    pub fn to_rotation(&self) -> Rotation {
        let angle = crate::pose::norm(self.vector);
        if angle == 0.0 {
            return crate::pose::IDENTITY_ROTATION;
        }
        let a = self.vector.map(|v| v / angle);
        crate::pose::rodrigues(a, angle.sin(), angle.cos())
    }
}

/// How the orientation part φ of `x = [p; φ]` is written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Representation {
    /// The 3×3 rotation matrix (9 numbers, row-major).
    Matrix,
    /// Unit quaternion `[w, x, y, z]`.
    Quaternion,
    /// Roll-pitch-yaw `[roll, pitch, yaw]`.
    Rpy,
    /// Euler Z-Y-Z `[α, β, γ]`.
    Zyz,
    /// Axis-angle `[ax, ay, az, angle]`.
    AxisAngle,
    /// Rotation vector `[rx, ry, rz]`.
    RotationVector,
}

impl Representation {
    /// Every representation, in CLI order.
    pub const ALL: [Representation; 6] = [
        Representation::Matrix,
        Representation::Quaternion,
        Representation::Rpy,
        Representation::Zyz,
        Representation::AxisAngle,
        Representation::RotationVector,
    ];

    /// The name on the command line (`matrix`, `quat`, `rpy`, `zyz`, `axis-angle`, `rotvec`).
    pub fn name(self) -> &'static str {
        match self {
            Representation::Matrix => "matrix",
            Representation::Quaternion => "quat",
            Representation::Rpy => "rpy",
            Representation::Zyz => "zyz",
            Representation::AxisAngle => "axis-angle",
            Representation::RotationVector => "rotvec",
        }
    }

    /// The JSON key (`matrix`, `quat`, `rpy`, `zyz`, `axis_angle`, `rotvec`).
    pub fn key(self) -> &'static str {
        match self {
            Representation::AxisAngle => "axis_angle",
            r => r.name(),
        }
    }

    /// Labels of the components, in order.
    pub fn labels(self) -> &'static [&'static str] {
        match self {
            Representation::Matrix => &[
                "r00", "r01", "r02", "r10", "r11", "r12", "r20", "r21", "r22",
            ],
            Representation::Quaternion => &["w", "x", "y", "z"],
            Representation::Rpy => &["roll", "pitch", "yaw"],
            Representation::Zyz => &["alpha", "beta", "gamma"],
            Representation::AxisAngle => &["ax", "ay", "az", "angle"],
            Representation::RotationVector => &["rx", "ry", "rz"],
        }
    }

    /// The components of `r` in this representation, and whether the set is
    /// not unique (a representation singularity; never for matrix and quaternion).
    pub fn components(self, r: &Rotation) -> (Vec<f64>, bool) {
        match self {
            Representation::Matrix => (r.iter().flatten().copied().collect(), false),
            Representation::Quaternion => (Quaternion::from_rotation(r).to_array().to_vec(), false),
            Representation::Rpy => {
                let a = Rpy::from_rotation(r);
                (a.to_array().to_vec(), a.singular)
            }
            Representation::Zyz => {
                let a = Zyz::from_rotation(r);
                (a.to_array().to_vec(), a.singular)
            }
            Representation::AxisAngle => {
                let a = AxisAngle::from_rotation(r);
                (a.to_array().to_vec(), a.singular)
            }
            Representation::RotationVector => {
                let a = RotationVector::from_rotation(r);
                (a.vector.to_vec(), a.singular)
            }
        }
    }

    /// The rotation matrix from components (as [`Representation::components`] returns them).
    pub fn to_rotation(self, c: &[f64]) -> Result<Rotation> {
        let want = self.labels().len();
        if c.len() != want || c.iter().any(|v| !v.is_finite()) {
            return Err(Error::InvalidArgument {
                argument: format!(
                    "{} needs {want} finite numbers ({})",
                    self.name(),
                    self.labels().join(", ")
                ),
                reason: format!("got {c:?}"),
            });
        }
        Ok(match self {
            Representation::Matrix => {
                let r = [[c[0], c[1], c[2]], [c[3], c[4], c[5]], [c[6], c[7], c[8]]];
                let e = crate::pose::orthonormality_error(&r);
                if e > 1e-6 {
                    return Err(Error::InvalidArgument {
                        argument: "matrix".into(),
                        reason: format!("not a rotation (orthonormal, det +1): error {e:.1e}"),
                    });
                }
                r
            }
            Representation::Quaternion => Quaternion {
                w: c[0],
                x: c[1],
                y: c[2],
                z: c[3],
            }
            .to_rotation(),
            Representation::Rpy => Rpy {
                roll: c[0],
                pitch: c[1],
                yaw: c[2],
                singular: false,
            }
            .to_rotation(),
            Representation::Zyz => Zyz {
                alpha: c[0],
                beta: c[1],
                gamma: c[2],
                singular: false,
            }
            .to_rotation(),
            Representation::AxisAngle => AxisAngle {
                axis: [c[0], c[1], c[2]],
                angle: c[3],
                singular: false,
            }
            .to_rotation(),
            Representation::RotationVector => RotationVector {
                vector: [c[0], c[1], c[2]],
                singular: false,
            }
            .to_rotation(),
        })
    }
}

impl FromStr for Representation {
    type Err = Error;
    fn from_str(s: &str) -> Result<Representation> {
        Representation::ALL
            .iter()
            .copied()
            .find(|r| r.name() == s || r.key() == s)
            .ok_or_else(|| Error::UnknownName {
                kind: "orientation representation",
                name: s.to_string(),
                expected: Representation::ALL.map(|r| r.name().to_string()).to_vec(),
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    fn max_diff(a: &Rotation, b: &Rotation) -> f64 {
        a.iter()
            .flatten()
            .zip(b.iter().flatten())
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    }

    #[test]
    fn quarter_turn_about_z_is_the_textbook_quaternion() {
        let q = Quaternion::from_rotation(&rz(FRAC_PI_2));
        let h = 0.5f64.sqrt();
        assert!((q.w - h).abs() < 1e-15 && q.x == 0.0 && q.y == 0.0 && (q.z - h).abs() < 1e-15);
    }

    #[test]
    fn half_turn_quaternion_has_canonical_sign() {
        // Rx(π): w = 0, so x must be positive; Ry(π) likewise y.
        let q = Quaternion::from_rotation(&[[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]);
        assert_eq!(q.to_array(), [0.0, 1.0, 0.0, 0.0]);
        let q = Quaternion {
            w: 0.0,
            x: 0.0,
            y: -0.6,
            z: 0.8,
        }
        .canonical();
        assert_eq!(q.to_array(), [0.0, 0.0, 0.6, -0.8]);
    }

    #[test]
    fn rpy_singular_sets_roll_to_zero_and_reproduces() {
        let r = mat_mul(&mat_mul(&rz(0.7), &ry(FRAC_PI_2)), &rx(0.3));
        let a = Rpy::from_rotation(&r);
        assert!(a.singular && a.roll == 0.0);
        assert!((a.yaw - 0.4).abs() < 1e-12, "{a:?}");
        assert!(max_diff(&a.to_rotation(), &r) < 1e-12);
    }

    #[test]
    fn zyz_singular_beta_pi() {
        let r = mat_mul(&mat_mul(&rz(0.5), &ry(PI)), &rz(0.2));
        let a = Zyz::from_rotation(&r);
        assert!(
            a.singular && a.gamma == 0.0 && (a.beta - PI).abs() < 1e-12,
            "{a:?}"
        );
        assert!(max_diff(&a.to_rotation(), &r) < 1e-12);
    }

    #[test]
    fn axis_angle_identity_and_half_turn() {
        let a = AxisAngle::from_rotation(&crate::pose::IDENTITY_ROTATION);
        assert_eq!((a.axis, a.angle, a.singular), ([1.0, 0.0, 0.0], 0.0, true));
        let h = 0.5f64.sqrt();
        let r = crate::pose::rodrigues([0.0, -h, h], 0.0, -1.0);
        let a = AxisAngle::from_rotation(&r);
        assert!(a.singular && a.angle == PI);
        assert!(a.axis[0] == 0.0 && (a.axis[1] - h).abs() < 1e-15 && (a.axis[2] + h).abs() < 1e-15);
    }

    #[test]
    fn representation_names_parse() {
        for r in Representation::ALL {
            assert_eq!(r.name().parse::<Representation>().unwrap(), r);
        }
        assert!("euler".parse::<Representation>().is_err());
    }
}
