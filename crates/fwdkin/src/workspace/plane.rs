//! The best-fit plane of a point cloud (least squares), to tell a planar
//! arm's workspace, an area, from a spatial one, a volume.

use crate::pose::{cross, norm, Vec3};

/// Eigenvalues (ascending) and unit eigenvectors of a symmetric 3×3 matrix,
/// by cyclic Jacobi rotations.
pub fn symmetric_eigen(mut a: [[f64; 3]; 3]) -> ([f64; 3], [Vec3; 3]) {
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for _sweep in 0..50 {
        let off = a[0][1].abs() + a[0][2].abs() + a[1][2].abs();
        let scale = a[0][0].abs() + a[1][1].abs() + a[2][2].abs();
        if off <= 1e-300 || off <= 1e-17 * scale {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][q] == 0.0 {
                continue;
            }
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let t = if theta == 0.0 { 1.0 } else { t };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            // a ← Jᵀ a J, v ← v J with the rotation J in the (p, q) plane.
            for row in a.iter_mut() {
                let (akp, akq) = (row[p], row[q]);
                row[p] = c * akp - s * akq;
                row[q] = s * akp + c * akq;
            }
            let (rp, rq) = (a[p], a[q]);
            for (k, (&apk, &aqk)) in rp.iter().zip(&rq).enumerate() {
                a[p][k] = c * apk - s * aqk;
                a[q][k] = s * apk + c * aqk;
            }
            for row in v.iter_mut() {
                let (vp, vq) = (row[p], row[q]);
                row[p] = c * vp - s * vq;
                row[q] = s * vp + c * vq;
            }
        }
    }
    let mut idx = [0, 1, 2];
    idx.sort_by(|&i, &j| a[i][i].total_cmp(&a[j][j]));
    let vals = idx.map(|i| a[i][i]);
    let vecs = idx.map(|i| [v[0][i], v[1][i], v[2][i]]);
    (vals, vecs)
}

/// A plane through `centroid` with orthonormal in-plane axes `u`, `w` and
/// normal `normal = u × w`, and the largest distance of a point from it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plane {
    /// The points' centroid.
    pub centroid: Vec3,
    /// First in-plane axis (largest spread).
    pub u: Vec3,
    /// Second in-plane axis.
    pub w: Vec3,
    /// Unit normal (smallest spread).
    pub normal: Vec3,
    /// Largest |distance| of a point from the plane.
    pub max_distance: f64,
}

/// The least-squares plane of `points` (at least one).
pub fn fit(points: &[Vec3]) -> Plane {
    let n = points.len() as f64;
    let mut c = [0.0; 3];
    for p in points {
        for a in 0..3 {
            c[a] += p[a];
        }
    }
    c = c.map(|x| x / n);
    let mut cov = [[0.0; 3]; 3];
    for p in points {
        let d = [p[0] - c[0], p[1] - c[1], p[2] - c[2]];
        for i in 0..3 {
            for j in 0..3 {
                cov[i][j] += d[i] * d[j];
            }
        }
    }
    let (_, vecs) = symmetric_eigen(cov);
    let u = vecs[2];
    let normal = vecs[0];
    let w = cross(normal, u);
    let wn = norm(w);
    let w = w.map(|x| x / wn);
    let max_distance = points
        .iter()
        .map(|p| {
            ((p[0] - c[0]) * normal[0] + (p[1] - c[1]) * normal[1] + (p[2] - c[2]) * normal[2])
                .abs()
        })
        .fold(0.0, f64::max);
    Plane {
        centroid: c,
        u,
        w,
        normal,
        max_distance,
    }
}

/// Two in-plane axes `(u, w)` for drawing a planar workspace of plane normal
/// `normal`, and their names: the world's own axes when the plane is a
/// coordinate plane (`x, y` for normal ±z, `x, z` for ±y, `y, z` for ±x),
/// else the orthonormal [`crate::model::planar_basis`] named `u, w`.
pub fn drawing_axes(normal: Vec3) -> (Vec3, Vec3, [&'static str; 2]) {
    let tol = 1e-9;
    let n = normal;
    if (n[2].abs() - 1.0).abs() < tol {
        ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], ["x", "y"])
    } else if (n[1].abs() - 1.0).abs() < tol {
        ([1.0, 0.0, 0.0], [0.0, 0.0, 1.0], ["x", "z"])
    } else if (n[0].abs() - 1.0).abs() < tol {
        ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0], ["y", "z"])
    } else {
        let (u, w) = crate::model::planar_basis(n);
        (u, w, ["u", "w"])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn drawing_axes_are_the_world_axes_of_coordinate_planes_else_orthonormal() {
        assert_eq!(drawing_axes([0.0, 0.0, -1.0]).2, ["x", "y"]);
        assert_eq!(drawing_axes([0.0, 1.0, 0.0]).1, [0.0, 0.0, 1.0]);
        assert_eq!(drawing_axes([1.0, 0.0, 0.0]).2, ["y", "z"]);
        let n = [0.0, -(0.5f64.sqrt()), 0.5f64.sqrt()];
        let (u, w, names) = drawing_axes(n);
        assert_eq!(names, ["u", "w"]);
        let dot = |a: Vec3, b: Vec3| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        for (a, b) in [(u, n), (w, n), (u, w)] {
            assert!(dot(a, b).abs() < 1e-15);
        }
        assert!((norm(u) - 1.0).abs() < 1e-15 && (norm(w) - 1.0).abs() < 1e-15);
        // Right-handed: u × w = n.
        let c = cross(u, w);
        assert!((0..3).all(|i| (c[i] - n[i]).abs() < 1e-15), "{c:?}");
    }

    #[test]
    fn eigen_of_a_rotated_diagonal_matrix() {
        // R diag(1, 4, 9) Rᵀ with R a rotation about z by 30°.
        let (s, c) = (0.5f64, 3f64.sqrt() / 2.0);
        let r = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]];
        let d = [1.0, 4.0, 9.0];
        let mut a = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] = (0..3).map(|k| r[i][k] * d[k] * r[j][k]).sum();
            }
        }
        let (vals, vecs) = symmetric_eigen(a);
        for k in 0..3 {
            assert!((vals[k] - d[k]).abs() < 1e-12, "{vals:?}");
        }
        // Eigenvector of 1 is R's first column (up to sign).
        assert!((vecs[0][0].abs() - c).abs() < 1e-12 && (vecs[0][1].abs() - s).abs() < 1e-12);
    }

    #[test]
    fn points_of_a_tilted_plane_fit_with_zero_distance() {
        let n = [0.0, -(0.5f64.sqrt()), 0.5f64.sqrt()];
        let pts: Vec<Vec3> = (0..50)
            .map(|i| {
                let (a, b) = ((i % 7) as f64, (i / 7) as f64 * 0.3);
                [a, b * 0.5f64.sqrt(), b * 0.5f64.sqrt() + 1.0]
            })
            .collect();
        let p = fit(&pts);
        assert!(p.max_distance < 1e-12, "{p:?}");
        let d = (p.normal[0] * n[0] + p.normal[1] * n[1] + p.normal[2] * n[2]).abs();
        assert!((d - 1.0).abs() < 1e-12);
    }
}
