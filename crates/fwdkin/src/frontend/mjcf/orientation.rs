//! Placement of a body, frame, site, camera or geom: `pos` and one of
//! MuJoCo's orientation forms, exactly as MuJoCo's compiler turns them into a
//! quaternion: `quat` (w x y z, normalised), `axisangle` (axis normalised,
//! angle in the compiler's unit), `euler` (three angles in the compiler's
//! unit about the axes of `eulerseq`), `xyaxes` (x, then y made orthogonal to
//! it, z = x × y) and `zaxis` (the shortest rotation taking z to it).

use super::compiler::Compiler;
use super::numbers::fixed;
use super::source::{Attr, Files};
use crate::error::Result;
use crate::orientation::Quaternion;
use crate::pose::{cross, dot, norm, Pose, Rotation, Vec3};

const FORMS: [&str; 5] = ["quat", "axisangle", "euler", "xyaxes", "zaxis"];

/// The element's `parent_T_element` from its own attributes `own` and its
/// default class's `class` attributes (used for `pos` and the orientation
/// only where the element gives none of its own).
pub(super) fn placement(
    files: &Files,
    own: &[Attr],
    class: &[Attr],
    c: &Compiler,
    what: &str,
) -> Result<Pose> {
    let get = |list: &[Attr], n: &str| list.iter().find(|a| a.name == n).cloned();
    let pos = match get(own, "pos").or_else(|| get(class, "pos")) {
        Some(a) => fixed::<3>(files, &a, what)?,
        None => [0.0; 3],
    };
    let given =
        |list: &[Attr]| -> Vec<Attr> { FORMS.iter().filter_map(|f| get(list, f)).collect() };
    let mut forms = given(own);
    if forms.is_empty() {
        forms = given(class);
    }
    if forms.len() > 1 {
        return Err(files.error(
            forms[1].at,
            format!(
                "{what}: more than one orientation ({} and {}); MuJoCo allows one",
                forms[0].name, forms[1].name
            ),
        ));
    }
    let rotation = match forms.first() {
        None => crate::pose::IDENTITY_ROTATION,
        Some(a) => rotation(files, a, c, what)?,
    };
    Ok(Pose::new(rotation, pos))
}

/// The rotation one orientation attribute gives.
pub(super) fn rotation(files: &Files, a: &Attr, c: &Compiler, what: &str) -> Result<Rotation> {
    let zero = |m: &str| files.error(a.at, format!("{what}: {}: {m}", a.name));
    match a.name.as_str() {
        "quat" => {
            let [w, x, y, z] = fixed::<4>(files, a, what)?;
            if (w * w + x * x + y * y + z * z).sqrt() < 1e-14 {
                return Err(zero("zero quaternion"));
            }
            Ok(Quaternion { w, x, y, z }.to_rotation())
        }
        "axisangle" => {
            let [x, y, z, angle] = fixed::<4>(files, a, what)?;
            let axis = [x, y, z];
            if norm(axis) < 1e-14 {
                return Err(zero("zero axis"));
            }
            Ok(axis_angle(axis, angle * c.angle_to_rad))
        }
        "euler" => {
            let e = fixed::<3>(files, a, what)?;
            Ok(euler(e.map(|v| v * c.angle_to_rad), c.eulerseq))
        }
        "xyaxes" => {
            let v = fixed::<6>(files, a, what)?;
            xy_axes([v[0], v[1], v[2]], [v[3], v[4], v[5]])
                .ok_or_else(|| zero("the axes are zero or parallel"))
        }
        "zaxis" => {
            let z = fixed::<3>(files, a, what)?;
            if norm(z) < 1e-14 {
                return Err(zero("zero axis"));
            }
            Ok(z_axis(z))
        }
        _ => Ok(crate::pose::IDENTITY_ROTATION),
    }
}

/// Rotation by `angle` about `axis` (normalised here).
pub(super) fn axis_angle(axis: Vec3, angle: f64) -> Rotation {
    let n = norm(axis);
    let (s, c) = (0.5 * angle).sin_cos();
    Quaternion {
        w: c,
        x: s * axis[0] / n,
        y: s * axis[1] / n,
        z: s * axis[2] / n,
    }
    .to_rotation()
}

/// MuJoCo's euler: for each axis of `seq` in turn, a lower-case (moving)
/// axis multiplies on the right, an upper-case (fixed) one on the left.
pub(super) fn euler(angles: [f64; 3], seq: [u8; 3]) -> Rotation {
    let mut r = Pose::IDENTITY;
    for (angle, ch) in angles.into_iter().zip(seq) {
        let axis = match ch.to_ascii_lowercase() {
            b'x' => [1.0, 0.0, 0.0],
            b'y' => [0.0, 1.0, 0.0],
            _ => [0.0, 0.0, 1.0],
        };
        let step = Pose::from_rotation(axis_angle(axis, angle));
        r = if ch.is_ascii_lowercase() {
            r * step
        } else {
            step * r
        };
    }
    r.rotation
}

/// Columns x, y (y made orthogonal to x, Gram–Schmidt) and z = x × y.
pub(super) fn xy_axes(x: Vec3, y: Vec3) -> Option<Rotation> {
    let nx = norm(x);
    if nx < 1e-14 {
        return None;
    }
    let x = x.map(|v| v / nx);
    let d = dot(x, y);
    let y = [y[0] - d * x[0], y[1] - d * x[1], y[2] - d * x[2]];
    let ny = norm(y);
    if ny < 1e-14 {
        return None;
    }
    let y = y.map(|v| v / ny);
    let z = cross(x, y);
    Some([[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]])
}

/// The shortest rotation taking (0, 0, 1) to `z`; a half turn about x when
/// `z` points down (as MuJoCo's `mju_quatZ2Vec`).
pub(super) fn z_axis(z: Vec3) -> Rotation {
    let n = norm(z);
    let v = z.map(|c| c / n);
    let axis = cross([0.0, 0.0, 1.0], v);
    let s = norm(axis);
    if s < 1e-14 {
        return if v[2] < 0.0 {
            Quaternion {
                w: 0.0,
                x: 1.0,
                y: 0.0,
                z: 0.0,
            }
            .to_rotation()
        } else {
            crate::pose::IDENTITY_ROTATION
        };
    }
    axis_angle(axis, s.atan2(v[2]))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: &Rotation, b: &Rotation) -> bool {
        (0..3).all(|i| (0..3).all(|j| (a[i][j] - b[i][j]).abs() < 1e-14))
    }

    #[test]
    fn euler_lower_case_is_intrinsic_upper_case_extrinsic() {
        let (a, b, c) = (0.3, -0.4, 1.1);
        let (rx, ry, rz) = (Pose::rot_x(a), Pose::rot_y(b), Pose::rot_z(c));
        // xyz intrinsic = Rx·Ry·Rz; XYZ extrinsic = Rz·Ry·Rx.
        assert!(close(&euler([a, b, c], *b"xyz"), &(rx * ry * rz).rotation));
        assert!(close(&euler([a, b, c], *b"XYZ"), &(rz * ry * rx).rotation));
        assert!(close(&euler([c, b, a], *b"zyx"), &(rz * ry * rx).rotation));
    }

    #[test]
    fn xyaxes_orthogonalises_y_and_zaxis_takes_z_to_the_vector() {
        let r = xy_axes([2.0, 0.0, 0.0], [1.0, 3.0, 0.0]).unwrap();
        assert!(close(&r, &crate::pose::IDENTITY_ROTATION));
        let r = z_axis([1.0, 0.0, 0.0]);
        assert!(close(
            &r,
            &Pose::rot_y(std::f64::consts::FRAC_PI_2).rotation
        ));
        let r = z_axis([0.0, 0.0, -2.0]);
        assert!(close(&r, &Pose::rot_x(std::f64::consts::PI).rotation));
    }
}
