//! Operational-space coordinates `x = [p; φ]` of a pose, and the relative
//! placement `a_T_b` of two frames: what `fwdkin fk --repr` and
//! `--relative-to` print, for callers that want the numbers (the Python
//! package) rather than the text.
//!
//! ```
//! use fwdkin::opspace::{relative, Coordinates};
//! use fwdkin::orientation::Representation;
//! use fwdkin::Pose;
//! let world_T_tool = Pose::trans(1.0, 2.0, 3.0) * Pose::rot_z(0.5);
//! let x = Coordinates::Spatial(Representation::Rpy).of(&world_T_tool);
//! assert_eq!(x.values.len(), 6);
//! assert!((x.values[5] - 0.5).abs() < 1e-15 && !x.singular);
//! let tool_T_tool = relative(&world_T_tool, &world_T_tool);
//! assert!(tool_T_tool.max_abs_diff(&Pose::IDENTITY) < 1e-15);
//! ```

use crate::error::{Error, Result};
use crate::orientation::Representation;
use crate::pose::Pose;
use std::str::FromStr;

/// How a pose is written as a vector `x = [p; φ]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Coordinates {
    /// `[px, py, pz]` followed by the orientation in a representation.
    Spatial(Representation),
    /// `[px, py, φ]` for a chain moving in the world x-y plane,
    /// `φ = atan2(r10, r00)` (see [`crate::analysis::planar_coordinates`]).
    Planar,
}

/// A pose's coordinates and whether they are not unique there.
#[derive(Clone, Debug, PartialEq)]
pub struct Vector {
    /// The components, labelled by [`Coordinates::labels`].
    pub values: Vec<f64>,
    /// At a representation singularity (gimbal lock, angle 0 or π), what is
    /// printed is one of several equally valid sets.
    pub singular: bool,
}

impl Coordinates {
    /// Every choice, in CLI order (`quat`, `rpy`, `zyz`, `axis-angle`, `rotvec`, `planar`).
    pub const ALL: [Coordinates; 6] = [
        Coordinates::Spatial(Representation::Quaternion),
        Coordinates::Spatial(Representation::Rpy),
        Coordinates::Spatial(Representation::Zyz),
        Coordinates::Spatial(Representation::AxisAngle),
        Coordinates::Spatial(Representation::RotationVector),
        Coordinates::Planar,
    ];

    /// The name on the command line (`quat`, `rpy`, ..., `planar`).
    pub fn name(self) -> &'static str {
        match self {
            Coordinates::Spatial(r) => r.name(),
            Coordinates::Planar => "planar",
        }
    }

    /// Labels of the components, in order (`x, y, z, w, x, y, z` for a quaternion).
    pub fn labels(self) -> Vec<&'static str> {
        match self {
            Coordinates::Planar => vec!["px", "py", "phi"],
            Coordinates::Spatial(r) => {
                let mut labels = vec!["x", "y", "z"];
                labels.extend_from_slice(r.labels());
                labels
            }
        }
    }

    /// The number of components.
    pub fn len(self) -> usize {
        match self {
            Coordinates::Planar => 3,
            Coordinates::Spatial(r) => 3 + r.labels().len(),
        }
    }

    /// Always false: every choice has components (for clippy's `len` rule).
    pub fn is_empty(self) -> bool {
        false
    }

    /// The coordinates of `pose` (angles in radians).
    pub fn of(self, pose: &Pose) -> Vector {
        match self {
            Coordinates::Planar => Vector {
                values: crate::analysis::planar_coordinates(pose).to_vec(),
                singular: false,
            },
            Coordinates::Spatial(r) => {
                let (phi, singular) = r.components(&pose.rotation);
                let mut values = pose.translation.to_vec();
                values.extend(phi);
                Vector { values, singular }
            }
        }
    }

    /// Whether component `i` is an angle (radians; shown in degrees on
    /// request): the planar φ, and every orientation component except a
    /// quaternion's and an axis-angle's axis.
    pub fn is_angle(self, i: usize) -> bool {
        match self {
            Coordinates::Planar => i == 2,
            Coordinates::Spatial(Representation::Quaternion | Representation::Matrix) => false,
            Coordinates::Spatial(Representation::AxisAngle) => i == 6,
            Coordinates::Spatial(_) => (3..self.len()).contains(&i),
        }
    }

    /// The coordinates of `pose` with every angle ([`Coordinates::is_angle`])
    /// in degrees.
    pub fn of_in_degrees(self, pose: &Pose) -> Vector {
        let mut x = self.of(pose);
        for (i, v) in x.values.iter_mut().enumerate() {
            if self.is_angle(i) {
                *v = v.to_degrees();
            }
        }
        x
    }

    /// What is not unique where [`Vector::singular`] is set, in words, and
    /// which value fwdkin then sets (`None` for the planar coordinates,
    /// which have no singularity).
    pub fn singularity(self) -> Option<&'static str> {
        match self {
            Coordinates::Planar => None,
            Coordinates::Spatial(r) => Some(match r {
                Representation::Rpy => {
                    "pitch = ±π/2: the angles are not unique (only yaw ∓ roll is); roll set to 0"
                }
                Representation::Zyz => {
                    "β = 0 or π: the angles are not unique (only α ± γ is); γ set to 0"
                }
                Representation::AxisAngle => "angle 0 or π: the axis is not unique",
                _ => "angle π: r and −r are the same rotation",
            }),
        }
    }

    /// As [`Coordinates::of`], into `out` (of length [`Coordinates::len`]);
    /// returns whether the set is not unique.
    pub fn write(self, pose: &Pose, out: &mut [f64]) -> bool {
        let x = self.of(pose);
        out.copy_from_slice(&x.values);
        x.singular
    }
}

impl FromStr for Coordinates {
    type Err = Error;
    /// `quat`, `rpy`, `zyz`, `axis-angle` (or `axis_angle`), `rotvec` or `planar`.
    fn from_str(s: &str) -> Result<Coordinates> {
        Coordinates::ALL
            .iter()
            .copied()
            .find(|c| match c {
                Coordinates::Spatial(r) => r.name() == s || r.key() == s,
                Coordinates::Planar => s == "planar",
            })
            .ok_or_else(|| Error::UnknownName {
                kind: "representation",
                name: s.to_string(),
                expected: Coordinates::ALL.map(|c| c.name().to_string()).to_vec(),
            })
    }
}

/// `a_T_b = (world_T_a)⁻¹ · world_T_b`: frame b's pose in frame a's axes.
pub fn relative(world_t_a: &Pose, world_t_b: &Pose) -> Pose {
    crate::joint_placement::relative_pose(world_t_a, world_t_b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn degrees_convert_only_the_angles() {
        let pose = Pose::trans(0.5, -1.0, 2.0) * Pose::rot_z(std::f64::consts::FRAC_PI_2);
        let aa = Coordinates::Spatial(Representation::AxisAngle).of_in_degrees(&pose);
        // Axis z, angle 90°: the position and the axis stay as they are.
        let want = [0.5, -1.0, 2.0, 0.0, 0.0, 1.0, 90.0];
        for (g, w) in aa.values.iter().zip(want) {
            assert!((g - w).abs() < 1e-12, "{:?}", aa.values);
        }
        let q = Coordinates::Spatial(Representation::Quaternion).of_in_degrees(&pose);
        assert!(
            (q.values[3] - 0.5f64.sqrt()).abs() < 1e-15,
            "{:?}",
            q.values
        );
        let p = Coordinates::Planar.of_in_degrees(&pose);
        assert!((p.values[2] - 90.0).abs() < 1e-12 && p.values[0] == 0.5);
        let rpy = Coordinates::Spatial(Representation::Rpy).of_in_degrees(&pose);
        assert!((rpy.values[5] - 90.0).abs() < 1e-12 && rpy.values[2] == 2.0);
    }

    #[test]
    fn gimbal_lock_is_flagged_and_explained() {
        let c = Coordinates::Spatial(Representation::Rpy);
        let x = c.of(&Pose::rot_y(std::f64::consts::FRAC_PI_2));
        assert!(x.singular);
        assert!(c.singularity().unwrap().contains("roll set to 0"));
        assert_eq!(Coordinates::Planar.singularity(), None);
    }

    /// The numbers of a rotation about z by 90° and a shift, worked by hand.
    #[test]
    fn coordinates_of_a_quarter_turn_about_z() {
        let p = Pose::trans(1.0, 2.0, 3.0) * Pose::rot_z(std::f64::consts::FRAC_PI_2);
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let q = Coordinates::Spatial(Representation::Quaternion).of(&p);
        for (a, b) in q.values.iter().zip([1.0, 2.0, 3.0, h, 0.0, 0.0, h]) {
            assert!((a - b).abs() < 1e-15, "{:?}", q.values);
        }
        let planar = Coordinates::Planar.of(&p);
        assert!((planar.values[2] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        let rv = Coordinates::Spatial(Representation::RotationVector).of(&p);
        assert!((rv.values[5] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert_eq!(
            rv.values.len(),
            Coordinates::Spatial(Representation::RotationVector).len()
        );
    }

    #[test]
    fn names_parse_back_and_unknown_names_list_the_choices() {
        for c in Coordinates::ALL {
            assert_eq!(c.name().parse::<Coordinates>().unwrap(), c);
            assert_eq!(c.labels().len(), c.len());
        }
        assert_eq!(
            "axis_angle".parse::<Coordinates>().unwrap(),
            Coordinates::Spatial(Representation::AxisAngle)
        );
        let e = "euler".parse::<Coordinates>().unwrap_err().to_string();
        assert!(e.contains("'euler'") && e.contains("planar"), "{e}");
    }

    /// a_T_b maps b's coordinates to a's: with a turned 90° about z, a
    /// point 1 m along world y lies 1 m along a's x (worked by hand).
    #[test]
    fn relative_pose_is_in_the_first_frames_axes() {
        let world_t_a = Pose::rot_z(std::f64::consts::FRAC_PI_2);
        let world_t_b = Pose::trans(0.0, 1.0, 0.0);
        let a_t_b = relative(&world_t_a, &world_t_b);
        // b's origin is 1 m along world y = a's x axis.
        for (got, want) in a_t_b.translation.iter().zip([1.0, 0.0, 0.0]) {
            assert!((got - want).abs() < 1e-15, "{:?}", a_t_b.translation);
        }
    }
}
