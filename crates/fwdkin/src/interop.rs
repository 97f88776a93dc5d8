//! Conversions between [`Pose`] and other math crates' types, each behind the
//! cargo feature of the same name, so that no user is locked to one version of
//! a math crate.
//!
//! - `nalgebra`: `Isometry3<f64>` (both ways) and `Matrix4<f64>` (to; and a
//!   checked `try_from_matrix4`).
//! - `glam`: `DAffine3` (both ways; a `DAffine3` with scale or shear is
//!   rejected by `pose_from_daffine3`).

#[allow(unused_imports)]
use crate::pose::Pose;

#[cfg(feature = "nalgebra")]
mod nalgebra_impl {
    use super::Pose;
    use nalgebra::{Isometry3, Matrix3, Matrix4, Rotation3, Translation3, UnitQuaternion};

    impl From<Pose> for Isometry3<f64> {
        fn from(p: Pose) -> Self {
            let r = p.rotation;
            let m = Matrix3::new(
                r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2],
            );
            let rot = Rotation3::from_matrix_unchecked(m);
            let t = p.translation;
            Isometry3::from_parts(
                Translation3::new(t[0], t[1], t[2]),
                UnitQuaternion::from_rotation_matrix(&rot),
            )
        }
    }

    impl From<Isometry3<f64>> for Pose {
        fn from(iso: Isometry3<f64>) -> Self {
            let m = iso.rotation.to_rotation_matrix();
            let m = m.matrix();
            let mut rotation = [[0.0; 3]; 3];
            for (i, row) in rotation.iter_mut().enumerate() {
                for (j, v) in row.iter_mut().enumerate() {
                    *v = m[(i, j)];
                }
            }
            let t = iso.translation.vector;
            Pose::new(rotation, [t[0], t[1], t[2]])
        }
    }

    impl From<Pose> for Matrix4<f64> {
        fn from(p: Pose) -> Self {
            let m = p.to_matrix();
            Matrix4::from_fn(|i, j| m[i][j])
        }
    }

    impl Pose {
        /// A pose from a homogeneous `nalgebra::Matrix4`, checked as [`Pose::from_matrix`].
        pub fn try_from_matrix4(m: &Matrix4<f64>) -> Result<Pose, crate::pose::MatrixError> {
            let mut a = [[0.0; 4]; 4];
            for (i, row) in a.iter_mut().enumerate() {
                for (j, v) in row.iter_mut().enumerate() {
                    *v = m[(i, j)];
                }
            }
            Pose::from_matrix(&a)
        }
    }
}

/// A pose from a `glam::DAffine3`, checked: the linear part must be a proper
/// rotation (no scale, shear or reflection), to 1e-6.
#[cfg(feature = "glam")]
pub fn pose_from_daffine3(a: &glam::DAffine3) -> Result<Pose, crate::pose::MatrixError> {
    let m = a.matrix3;
    // glam is column-major: x_axis is the first column.
    let rotation = [
        [m.x_axis.x, m.y_axis.x, m.z_axis.x],
        [m.x_axis.y, m.y_axis.y, m.z_axis.y],
        [m.x_axis.z, m.y_axis.z, m.z_axis.z],
    ];
    let t = a.translation;
    let mut h = Pose::new(rotation, [t.x, t.y, t.z]).to_matrix();
    h[3] = [0.0, 0.0, 0.0, 1.0];
    Pose::from_matrix(&h)
}

#[cfg(feature = "glam")]
impl From<Pose> for glam::DAffine3 {
    fn from(p: Pose) -> Self {
        let r = p.rotation;
        let t = p.translation;
        glam::DAffine3 {
            matrix3: glam::DMat3::from_cols(
                glam::DVec3::new(r[0][0], r[1][0], r[2][0]),
                glam::DVec3::new(r[0][1], r[1][1], r[2][1]),
                glam::DVec3::new(r[0][2], r[1][2], r[2][2]),
            ),
            translation: glam::DVec3::new(t[0], t[1], t[2]),
        }
    }
}

#[cfg(test)]
mod tests {
    #[allow(unused_imports)]
    use super::*;

    #[cfg(feature = "nalgebra")]
    #[test]
    fn nalgebra_round_trip_and_point_mapping() {
        use nalgebra::{Isometry3, Matrix4, Point3};
        let p = Pose::trans(0.1, -0.2, 0.3) * Pose::from_rpy(0.3, -1.2, 2.5);
        let iso: Isometry3<f64> = p.into();
        let back: Pose = iso.into();
        assert!(back.max_abs_diff(&p) < 1e-15);
        let x = iso * Point3::new(1.0, 2.0, 3.0);
        let y = p.transform_point([1.0, 2.0, 3.0]);
        for i in 0..3 {
            assert!((x[i] - y[i]).abs() < 1e-15);
        }
        let m: Matrix4<f64> = p.into();
        assert_eq!(m[(0, 3)], 0.1);
        assert!(Pose::try_from_matrix4(&m).unwrap().max_abs_diff(&p) < 1e-15);
        assert!(Pose::try_from_matrix4(&(m * 2.0)).is_err());
    }

    #[cfg(feature = "glam")]
    #[test]
    fn glam_round_trip_and_point_mapping() {
        let p = Pose::trans(0.1, -0.2, 0.3) * Pose::from_rpy(0.3, -1.2, 2.5);
        let a: glam::DAffine3 = p.into();
        let x = a.transform_point3(glam::DVec3::new(1.0, 2.0, 3.0));
        let y = p.transform_point([1.0, 2.0, 3.0]);
        assert!(
            (x.x - y[0]).abs() < 1e-15 && (x.y - y[1]).abs() < 1e-15 && (x.z - y[2]).abs() < 1e-15
        );
        assert!(pose_from_daffine3(&a).unwrap().max_abs_diff(&p) < 1e-15);
        let scaled = glam::DAffine3::from_scale(glam::DVec3::splat(2.0));
        assert!(pose_from_daffine3(&scaled).is_err());
    }
}
