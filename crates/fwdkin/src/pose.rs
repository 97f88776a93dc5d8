//! Rigid-body poses: fwdkin's own small transform type.
//!
//! A [`Pose`] named `a_T_b` maps coordinates in frame `b` to frame `a`:
//! `p_a = R p_b + t`. The columns of `R` are `b`'s axes expressed in `a`, and
//! `t` is `b`'s origin expressed in `a`. Composition follows the frames:
//! `a_T_c = a_T_b * b_T_c`, so a wrong composition shows in the names.

use std::ops::Mul;

/// A 3×3 rotation matrix, row-major: `r[row][col]`.
pub type Rotation = [[f64; 3]; 3];

/// A 3-vector.
pub type Vec3 = [f64; 3];

/// A rigid transform `a_T_b` (rotation + translation, f64).
///
/// ```
/// use fwdkin::Pose;
/// let a_t_b = Pose::trans(1.0, 0.0, 0.0) * Pose::rot_z(std::f64::consts::FRAC_PI_2);
/// let p_a = a_t_b.transform_point([1.0, 0.0, 0.0]);
/// assert!((p_a[0] - 1.0).abs() < 1e-15 && (p_a[1] - 1.0).abs() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Rotation part `R` (row-major).
    pub rotation: Rotation,
    /// Translation part `t`.
    pub translation: Vec3,
}

impl Default for Pose {
    fn default() -> Self {
        Self::IDENTITY
    }
}

/// The 3×3 identity matrix.
pub const IDENTITY_ROTATION: Rotation = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

impl Pose {
    /// The identity transform.
    pub const IDENTITY: Pose = Pose {
        rotation: IDENTITY_ROTATION,
        translation: [0.0; 3],
    };

    /// A pose from its rotation and translation.
    pub const fn new(rotation: Rotation, translation: Vec3) -> Pose {
        Pose {
            rotation,
            translation,
        }
    }

    /// A pure translation.
    pub const fn trans(x: f64, y: f64, z: f64) -> Pose {
        Pose::new(IDENTITY_ROTATION, [x, y, z])
    }

    /// A pure translation by a vector.
    pub const fn from_translation(t: Vec3) -> Pose {
        Pose::new(IDENTITY_ROTATION, t)
    }

    /// A pure rotation.
    pub const fn from_rotation(r: Rotation) -> Pose {
        Pose::new(r, [0.0; 3])
    }

    /// Rotation by `angle` (rad) about the x axis.
    pub fn rot_x(angle: f64) -> Pose {
        let (s, c) = exact_sin_cos(angle);
        Pose::from_rotation([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
    }

    /// Rotation by `angle` (rad) about the y axis.
    pub fn rot_y(angle: f64) -> Pose {
        let (s, c) = exact_sin_cos(angle);
        Pose::from_rotation([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
    }

    /// Rotation by `angle` (rad) about the z axis.
    pub fn rot_z(angle: f64) -> Pose {
        let (s, c) = exact_sin_cos(angle);
        Pose::from_rotation([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    }

    /// Rotation by `angle` about a unit `axis` (Rodrigues' formula, closed form).
    ///
    /// The axis must be a unit vector; it is not normalised here.
    pub fn rot_axis(axis: Vec3, angle: f64) -> Pose {
        Pose::from_rotation(rodrigues(axis, angle.sin(), angle.cos()))
    }

    /// URDF / ROS roll-pitch-yaw: `R = Rz(yaw) · Ry(pitch) · Rx(roll)`.
    pub fn from_rpy(roll: f64, pitch: f64, yaw: f64) -> Pose {
        let rz = Pose::rot_z(yaw);
        let ry = Pose::rot_y(pitch);
        let rx = Pose::rot_x(roll);
        rz * ry * rx
    }

    /// The pose as a 4×4 homogeneous matrix, row-major.
    pub fn to_matrix(&self) -> [[f64; 4]; 4] {
        let r = &self.rotation;
        let t = &self.translation;
        [
            [r[0][0], r[0][1], r[0][2], t[0]],
            [r[1][0], r[1][1], r[1][2], t[1]],
            [r[2][0], r[2][1], r[2][2], t[2]],
            [0.0, 0.0, 0.0, 1.0],
        ]
    }

    /// A pose from a 4×4 homogeneous matrix, row-major, checked: every entry
    /// finite, last row `[0, 0, 0, 1]`, rotation orthonormal with det +1 (to `1e-6`).
    pub fn from_matrix(m: &[[f64; 4]; 4]) -> Result<Pose, MatrixError> {
        if m.iter().flatten().any(|v| !v.is_finite()) {
            return Err(MatrixError::NotFinite);
        }
        let last = m[3];
        if last != [0.0, 0.0, 0.0, 1.0] {
            return Err(MatrixError::LastRow(last));
        }
        let rotation = [
            [m[0][0], m[0][1], m[0][2]],
            [m[1][0], m[1][1], m[1][2]],
            [m[2][0], m[2][1], m[2][2]],
        ];
        let err = orthonormality_error(&rotation);
        if err > 1e-6 {
            return Err(MatrixError::NotRotation { error: err });
        }
        Ok(Pose::new(rotation, [m[0][3], m[1][3], m[2][3]]))
    }

    /// The inverse `b_T_a` of `a_T_b`.
    pub fn inverse(&self) -> Pose {
        let r = transpose(&self.rotation);
        let t = mat_vec(&r, self.translation);
        Pose::new(r, [-t[0], -t[1], -t[2]])
    }

    /// `p_a = R p_b + t`.
    pub fn transform_point(&self, p: Vec3) -> Vec3 {
        let v = mat_vec(&self.rotation, p);
        [
            v[0] + self.translation[0],
            v[1] + self.translation[1],
            v[2] + self.translation[2],
        ]
    }

    /// `v_a = R v_b` (a direction: no translation).
    pub fn transform_vector(&self, v: Vec3) -> Vec3 {
        mat_vec(&self.rotation, v)
    }

    /// Largest entry-wise difference from another pose (rotation and translation).
    pub fn max_abs_diff(&self, other: &Pose) -> f64 {
        let a = self.to_matrix();
        let b = other.to_matrix();
        a.iter()
            .flatten()
            .zip(b.iter().flatten())
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    }

    /// Whether every entry is finite.
    pub fn is_finite(&self) -> bool {
        self.rotation.iter().flatten().all(|v| v.is_finite())
            && self.translation.iter().all(|v| v.is_finite())
    }
}

impl Mul for Pose {
    type Output = Pose;
    /// `a_T_c = a_T_b * b_T_c`.
    #[inline]
    fn mul(self, rhs: Pose) -> Pose {
        compose(&self, &rhs)
    }
}

impl Mul<&Pose> for &Pose {
    type Output = Pose;
    #[inline]
    fn mul(self, rhs: &Pose) -> Pose {
        compose(self, rhs)
    }
}

/// `a_T_c = a_T_b * b_T_c`, written out.
#[inline]
pub fn compose(a: &Pose, b: &Pose) -> Pose {
    let rotation = mat_mul(&a.rotation, &b.rotation);
    let t = mat_vec(&a.rotation, b.translation);
    Pose::new(
        rotation,
        [
            t[0] + a.translation[0],
            t[1] + a.translation[1],
            t[2] + a.translation[2],
        ],
    )
}

/// `A · B` for 3×3 matrices.
#[inline]
pub fn mat_mul(a: &Rotation, b: &Rotation) -> Rotation {
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    r
}

/// `A · v` for a 3×3 matrix.
#[inline]
pub fn mat_vec(a: &Rotation, v: Vec3) -> Vec3 {
    [
        a[0][0] * v[0] + a[0][1] * v[1] + a[0][2] * v[2],
        a[1][0] * v[0] + a[1][1] * v[1] + a[1][2] * v[2],
        a[2][0] * v[0] + a[2][1] * v[1] + a[2][2] * v[2],
    ]
}

/// `Aᵀ`.
#[inline]
pub fn transpose(a: &Rotation) -> Rotation {
    [
        [a[0][0], a[1][0], a[2][0]],
        [a[0][1], a[1][1], a[2][1]],
        [a[0][2], a[1][2], a[2][2]],
    ]
}

/// Cross product `a × b`.
#[inline]
pub fn cross(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Dot product.
#[inline]
pub fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Euclidean norm.
#[inline]
pub fn norm(a: Vec3) -> f64 {
    dot(a, a).sqrt()
}

/// Rodrigues' rotation `I + s ĥ + (1 − c) ĥ²` about a unit axis `h`, given
/// `s = sin θ` and `c = cos θ`.
#[inline]
pub fn rodrigues(h: Vec3, s: f64, c: f64) -> Rotation {
    let v = 1.0 - c;
    let [x, y, z] = h;
    [
        [c + x * x * v, x * y * v - z * s, x * z * v + y * s],
        [y * x * v + z * s, c + y * y * v, y * z * v - x * s],
        [z * x * v - y * s, z * y * v + x * s, c + z * z * v],
    ]
}

/// `‖RᵀR − I‖_max` plus `|det R − 1|`: zero for a proper rotation.
pub fn orthonormality_error(r: &Rotation) -> f64 {
    let rtr = mat_mul(&transpose(r), r);
    let mut e: f64 = 0.0;
    for (i, row) in rtr.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            let want = if i == j { 1.0 } else { 0.0 };
            e = e.max((v - want).abs());
        }
    }
    e + (det3(r) - 1.0).abs()
}

/// Determinant of a 3×3 matrix.
pub fn det3(r: &Rotation) -> f64 {
    r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1])
        - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0])
        + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0])
}

/// `(sin θ, cos θ)` for constant transforms, exact at multiples of π/2.
///
/// A table that says `alpha = pi/2` means a right angle: `cos(π/2)` is 0 there,
/// not 6e-17. Angles within 1e-12 of a multiple of π/2 snap to it; any other
/// angle is computed as it is. Joint motions never go through this.
pub fn exact_sin_cos(angle: f64) -> (f64, f64) {
    let quarter = angle / std::f64::consts::FRAC_PI_2;
    let k = quarter.round();
    if (angle - k * std::f64::consts::FRAC_PI_2).abs() < 1e-12 && k.abs() < 1e6 {
        match (k as i64).rem_euclid(4) {
            0 => (0.0, 1.0),
            1 => (1.0, 0.0),
            2 => (0.0, -1.0),
            _ => (-1.0, 0.0),
        }
    } else {
        angle.sin_cos()
    }
}

/// Why a 4×4 matrix is not a pose (see [`Pose::from_matrix`]).
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum MatrixError {
    /// An entry is NaN or infinite.
    NotFinite,
    /// The last row is not `[0, 0, 0, 1]`; it holds this.
    LastRow([f64; 4]),
    /// The rotation part is not orthonormal with det +1.
    NotRotation {
        /// `max |RᵀR − I|` or `|det R − 1|`, whichever is larger.
        error: f64,
    },
}

impl std::fmt::Display for MatrixError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MatrixError::NotFinite => write!(f, "matrix has a non-finite entry"),
            MatrixError::LastRow(last) => write!(
                f,
                "last row of a homogeneous matrix must be [0, 0, 0, 1], got {last:?}"
            ),
            MatrixError::NotRotation { error } => write!(
                f,
                "rotation part is not orthonormal with det +1 (error {error:.1e})"
            ),
        }
    }
}

impl std::error::Error for MatrixError {}

impl From<MatrixError> for crate::Error {
    fn from(e: MatrixError) -> crate::Error {
        crate::Error::InvalidArgument {
            argument: "homogeneous matrix".into(),
            reason: e.to_string(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn rot_z_quarter_turn_maps_x_to_y() {
        let p = Pose::rot_z(FRAC_PI_2).transform_point([1.0, 0.0, 0.0]);
        assert_eq!(p, [0.0, 1.0, 0.0]);
    }

    #[test]
    fn inverse_composes_to_identity() {
        let a = Pose::trans(0.3, -0.2, 1.1) * Pose::from_rpy(0.4, -1.1, 2.9);
        let id = a * a.inverse();
        assert!(id.max_abs_diff(&Pose::IDENTITY) < 1e-15);
    }

    #[test]
    fn rpy_matches_urdf_convention() {
        // R = Rz(yaw) Ry(pitch) Rx(roll): a pure yaw of 90° turns x into y.
        let r = Pose::from_rpy(0.0, 0.0, FRAC_PI_2);
        assert_eq!(r.transform_vector([1.0, 0.0, 0.0]), [0.0, 1.0, 0.0]);
        // A pure roll of 90° turns y into z.
        let r = Pose::from_rpy(FRAC_PI_2, 0.0, 0.0);
        assert_eq!(r.transform_vector([0.0, 1.0, 0.0]), [0.0, 0.0, 1.0]);
    }

    #[test]
    fn rodrigues_about_z_equals_rot_z() {
        let a = Pose::rot_axis([0.0, 0.0, 1.0], 0.7);
        let b = Pose::rot_z(0.7);
        assert!(a.max_abs_diff(&b) < 1e-16);
    }

    #[test]
    fn from_matrix_rejects_bad_last_row_and_non_rotation() {
        let mut m = Pose::IDENTITY.to_matrix();
        m[3][0] = 1.0;
        assert!(Pose::from_matrix(&m).is_err());
        let mut m = Pose::IDENTITY.to_matrix();
        m[0][0] = 2.0;
        assert!(Pose::from_matrix(&m).is_err());
        let mut m = Pose::IDENTITY.to_matrix();
        m[1][3] = f64::NAN;
        assert!(Pose::from_matrix(&m).is_err());
    }

    #[test]
    fn exact_sin_cos_snaps_only_near_right_angles() {
        assert_eq!(exact_sin_cos(FRAC_PI_2), (1.0, 0.0));
        assert_eq!(exact_sin_cos(-FRAC_PI_2), (-1.0, 0.0));
        assert_eq!(exact_sin_cos(std::f64::consts::PI), (0.0, -1.0));
        assert_eq!(exact_sin_cos(0.3), 0.3f64.sin_cos());
    }
}
