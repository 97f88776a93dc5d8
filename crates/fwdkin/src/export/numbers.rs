//! Numbers, angles and poses as the exporters write them.

use crate::pose::Pose;
use std::f64::consts::{FRAC_PI_2, PI};

/// The shortest decimal within 4 ulp of `x`: `0.4318` for the
/// `0.43179999999999996` that a product of transforms leaves. The change
/// (≤ 1e-15 relative) is far below any kinematic tolerance.
pub fn tidy(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    // Right angles stay the nearest double to kπ/2 (never a shorter neighbour).
    let k = (x / FRAC_PI_2).round();
    if k != 0.0 && k.abs() <= 4.0 && (x - k * FRAC_PI_2).abs() <= 4.0 * f64::EPSILON * x.abs() {
        return k * FRAC_PI_2;
    }
    let tol = 4.0 * f64::EPSILON * x.abs();
    for digits in 0..17 {
        if let Ok(y) = format!("{x:.digits$e}").parse::<f64>() {
            if (y - x).abs() <= tol {
                return y;
            }
        }
    }
    x
}

/// A computed number (a derived length or angle), tidied (see [`tidy`]),
/// in a form TOML reads back exactly.
pub fn toml_tidy(x: f64) -> String {
    toml_number(tidy(x))
}

/// A number in a form TOML reads back to the same f64: `1.0`, `0.089159`,
/// `1e-5`; `-0.0` is written `0.0`. Given data (limits) is written so.
pub fn toml_number(x: f64) -> String {
    if x == 0.0 {
        "0.0".into()
    } else {
        format!("{x:?}")
    }
}

/// A number (tidied) without exponent, for ETS strings (`0.00001`, `-0.425`, `1`).
pub fn plain_number(x: f64) -> String {
    let x = tidy(x);
    if x == 0.0 {
        "0".into()
    } else {
        format!("{x}")
    }
}

/// An angle as an ETS constant: `pi/2`, `-pi/2`, `pi` at right angles
/// (within 1e-12), otherwise the number.
pub fn ets_angle(a: f64) -> String {
    let k = (a / FRAC_PI_2).round();
    if (a - k * FRAC_PI_2).abs() < 1e-12 && k.abs() <= 4.0 {
        return match k as i64 {
            0 => "0".into(),
            1 => "pi/2".into(),
            -1 => "-pi/2".into(),
            2 => "pi".into(),
            -2 => "-pi".into(),
            3 => "3*pi/2".into(),
            -3 => "-3*pi/2".into(),
            4 => "2*pi".into(),
            _ => "-2*pi".into(),
        };
    }
    plain_number(a)
}

/// An angle for people: `π/2`, `-π/2`, `π`, `0`, otherwise with 6 decimals.
pub fn text_angle(a: f64) -> String {
    let k = (a / FRAC_PI_2).round();
    if (a - k * FRAC_PI_2).abs() < 1e-12 && k.abs() <= 2.0 {
        return match k as i64 {
            0 => "0".into(),
            1 => "π/2".into(),
            -1 => "-π/2".into(),
            2 => "π".into(),
            _ => "-π".into(),
        };
    }
    text_number(a)
}

/// A number for people: up to 6 decimals, trailing zeros dropped.
pub fn text_number(x: f64) -> String {
    let s = format!("{x:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    match s {
        "-0" | "" => "0".into(),
        _ => s.into(),
    }
}

/// URDF roll-pitch-yaw `[roll, pitch, yaw]` of a rotation, `R = Rz(yaw) Ry(pitch) Rx(roll)`
/// ([`super::urdf::rpy_of`]), with angles within 1e-12 of a right angle made exact.
pub fn rpy(p: &Pose) -> [f64; 3] {
    super::urdf::rpy_of(&p.rotation).map(snap)
}

fn snap(a: f64) -> f64 {
    let k = (a / FRAC_PI_2).round();
    if (a - k * FRAC_PI_2).abs() < 1e-12 {
        match k as i64 {
            0 => 0.0,
            1 => FRAC_PI_2,
            -1 => -FRAC_PI_2,
            2 | -2 => PI,
            _ => a,
        }
    } else {
        a
    }
}

/// A `[base]` or `[tool]` table: `xyz` and `rpy` when they give the pose back
/// to 1e-15, else the 4×4 `matrix`.
pub fn toml_pose_table(header: &str, p: &Pose) -> String {
    let t = p.translation;
    let [r, pi, y] = rpy(p);
    let back = Pose::trans(t[0], t[1], t[2]) * Pose::from_rpy(r, pi, y);
    let list = |v: &[f64]| {
        v.iter()
            .map(|x| toml_tidy(*x))
            .collect::<Vec<_>>()
            .join(", ")
    };
    if back.max_abs_diff(p) <= 1e-15 {
        format!(
            "[{header}]\nxyz = [{}]\nrpy = [{}]\n",
            list(&t),
            list(&[r, pi, y])
        )
    } else {
        let m = p.to_matrix();
        let rows: Vec<String> = m.iter().map(|row| format!("[{}]", list(row))).collect();
        format!("[{header}]\nmatrix = [{}]\n", rows.join(", "))
    }
}

/// A TOML basic string, quoted and escaped.
pub fn toml_string(s: &str) -> String {
    crate::escape::toml_string(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rpy_round_trips_including_gimbal_lock() {
        for (r, p, y) in [
            (0.3, -0.4, 2.0),
            (0.0, FRAC_PI_2, 0.0),
            (1.0, -FRAC_PI_2, 0.0),
        ] {
            let pose = Pose::from_rpy(r, p, y);
            let [r2, p2, y2] = rpy(&pose);
            assert!(Pose::from_rpy(r2, p2, y2).max_abs_diff(&pose) < 1e-15);
        }
        assert_eq!(rpy(&Pose::rot_z(FRAC_PI_2)), [0.0, 0.0, FRAC_PI_2]);
    }

    #[test]
    fn limits_are_written_exactly_not_tidied() {
        // Regression: tidying gave -0.785398163397448 for the Puma's
        // -0.7853981633974483 limit, so the limits did not round-trip.
        let l = -(PI / 4.0);
        assert_eq!(toml_number(l).parse::<f64>().unwrap(), l);
        assert_ne!(toml_tidy(l).parse::<f64>().unwrap(), l);
    }

    #[test]
    fn numbers_parse_back() {
        for x in [0.089159, -0.425, 1e-5, 1.0, 1e20, -0.0] {
            assert_eq!(toml_number(x).parse::<f64>().unwrap(), x, "{x}");
            assert_eq!(plain_number(x).parse::<f64>().unwrap(), x, "{x}");
        }
        assert_eq!(toml_tidy(0.43179999999999996), "0.4318");
        assert_eq!(toml_tidy(0.020299999999999985), "0.0203");
        assert_eq!(toml_tidy(PI), "3.141592653589793");
        assert_eq!(toml_tidy(FRAC_PI_2), "1.5707963267948966");
        assert_eq!(toml_number(0.7853981633974481), "0.7853981633974481");
        assert_eq!(ets_angle(-FRAC_PI_2), "-pi/2");
        assert_eq!(text_angle(PI), "π");
        assert_eq!(text_number(0.0891590000001), "0.089159");
        assert_eq!(toml_string("a\"b"), "\"a\\\"b\"");
    }
}
