//! Views: the three orthogonal projections and an oblique 3D view.

/// How a 3D scene is projected onto the picture.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum View {
    /// Oblique 3D view from the front right, above.
    Iso,
    /// Top view: x right, y up.
    Xy,
    /// Front view: x right, z up.
    Xz,
    /// Side view: y right, z up.
    Yz,
}

impl View {
    /// The picture coordinates `(u, v)` of world point `p`.
    pub fn project(self, p: [f64; 3]) -> (f64, f64) {
        match self {
            View::Xy => (p[0], p[1]),
            View::Xz => (p[0], p[2]),
            View::Yz => (p[1], p[2]),
            View::Iso => {
                let (r, u) = iso_axes();
                (dot(p, r), dot(p, u))
            }
        }
    }

    /// Distance towards the viewer: larger is nearer (drawn later).
    pub fn depth(self, p: [f64; 3]) -> f64 {
        match self {
            View::Xy => p[2],
            View::Xz => -p[1],
            View::Yz => p[0],
            View::Iso => dot(p, ISO_EYE),
        }
    }

    /// Axis titles `(horizontal, vertical)` with units.
    pub fn axis_titles(self) -> (&'static str, &'static str) {
        match self {
            View::Xy => ("x (m)", "y (m)"),
            View::Xz => ("x (m)", "z (m)"),
            View::Yz => ("y (m)", "z (m)"),
            View::Iso => ("", ""),
        }
    }

    /// A short title.
    pub fn title(self) -> &'static str {
        match self {
            View::Xy => "top view XY",
            View::Xz => "front view XZ",
            View::Yz => "side view YZ",
            View::Iso => "3D view",
        }
    }
}

/// Where the oblique view's camera looks from (unnormalised).
const ISO_EYE: [f64; 3] = [1.0, -1.0, 0.8];

/// The oblique view's unit right and up vectors.
fn iso_axes() -> ([f64; 3], [f64; 3]) {
    let h = ISO_EYE[2];
    let s2 = std::f64::consts::SQRT_2;
    let r = [1.0 / s2, 1.0 / s2, 0.0];
    let n = (2.0 * h * h + 4.0).sqrt();
    let u = [-h / n, h / n, 2.0 / n];
    (r, u)
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// A square window `(u0..u1, v0..v1)` around the projected points with equal
/// scales and a margin.
pub fn square_window(
    points: impl Iterator<Item = (f64, f64)>,
    margin: f64,
) -> ((f64, f64), (f64, f64)) {
    let (mut u0, mut u1, mut v0, mut v1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for (u, v) in points {
        u0 = u0.min(u);
        u1 = u1.max(u);
        v0 = v0.min(v);
        v1 = v1.max(v);
    }
    if !u0.is_finite() {
        return ((-1.0, 1.0), (-1.0, 1.0));
    }
    let half = ((u1 - u0).max(v1 - v0) / 2.0).max(1e-3) * (1.0 + margin);
    let (cu, cv) = ((u0 + u1) / 2.0, (v0 + v1) / 2.0);
    ((cu - half, cu + half), (cv - half, cv + half))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn iso_view_puts_z_up_and_x_y_to_either_side() {
        let (_, vz) = View::Iso.project([0.0, 0.0, 1.0]);
        let (ux, _) = View::Iso.project([1.0, 0.0, 0.0]);
        let (uy, _) = View::Iso.project([0.0, 1.0, 0.0]);
        assert!(vz > 0.5 && ux > 0.0 && uy > 0.0);
        let (r, u) = iso_axes();
        assert!((dot(r, u)).abs() < 1e-15 && (dot(u, u) - 1.0).abs() < 1e-15);
        // The eye direction is normal to the picture plane.
        assert!(dot(ISO_EYE, r).abs() < 1e-15 && dot(ISO_EYE, u).abs() < 1e-15);
    }

    #[test]
    fn window_is_square_and_contains_the_points() {
        let ((u0, u1), (v0, v1)) = square_window([(0.0, 0.0), (2.0, 1.0)].into_iter(), 0.0);
        assert_eq!((u0, u1), (0.0, 2.0));
        assert_eq!((v0, v1), (-0.5, 1.5));
    }
}
