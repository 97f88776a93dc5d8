//! Built-in models, loaded as `builtin:NAME`.
//!
//! `puma560`, `stanford`, `ur5`, `cobra600` and `panda-mdh` are exactly Corke's
//! Robotics Toolbox models (roboticstoolbox-python 1.5.0, `models.DH.*`): the
//! same DH rows, joint limits (`qlim`), base and tool. The textbook arms follow
//! Siciliano et al., *Robotics: Modelling, Planning and Control* (planar arms,
//! SCARA, spherical, anthropomorphic) and Spong et al., *Robot Modeling and
//! Control* (Cartesian, cylindrical); their dimensions and limits are given in
//! [`BUILTINS`].

use crate::elementary::{ConstTransform, Elementary};
use crate::error::{Error, Result};
use crate::expr::{Expr, Params};
use crate::frontend::dh::{Convention, DhRow, DhTable};
use crate::frontend::ets::EtsChain;
use crate::frontend::poe::PoeChain;
use crate::model::{JointType, Limits};
use crate::Model;
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

/// Names and one-line descriptions of the built-in models.
pub const BUILTINS: &[(&str, &str)] = &[
    (
        "planar2r",
        "planar 2R arm (Siciliano), a1 = a2 = 1 m, limits ±π; tool frame n = z0, a along link 2",
    ),
    (
        "planar3r",
        "planar 3R arm (Siciliano), a = 1, 0.8, 0.4 m; limits ±π, ±2.5, ±2.5 rad",
    ),
    (
        "scara",
        "SCARA RRPR, recursive formulation (d0 = l1 = l2 = 1, d1 = d3 = 0.2 m); q3 slides along -z; limits ±2.6, ±2.6 rad, [0, 0.3] m, ±3.1 rad",
    ),
    (
        "scara-poe",
        "the scara arm in POE form (h = z; p01 = [0,0,1], p12 = [0,1,0.2], p23 = [0,1,0], p34 = [0,0,-0.2]); q3 slides along +z, limits [-0.3, 0] m",
    ),
    (
        "rhino",
        "Rhino PRRRRR in POE form (h = y, z, -x, -x, -x, y; p01 = y, p23 = z, p34 = p45 = y, 1 m); limits: the reference's sampling ranges, [-1, 1] m and ±π",
    ),
    (
        "puma560",
        "Puma 560, standard DH, exactly as Corke's toolbox (links, qlim)",
    ),
    (
        "puma560-mdh",
        "Puma 560 in modified DH (the puma560 rows regrouped: same tool frame, same limits)",
    ),
    (
        "stanford",
        "Stanford arm RRPRRR, standard DH, exactly as Corke's toolbox (links, qlim)",
    ),
    (
        "ur5",
        "UR5, standard DH, exactly as Corke's toolbox; no joint limits (Corke's model has none)",
    ),
    (
        "cobra600",
        "Omron Cobra 600 SCARA RRPR, standard DH, as Corke's toolbox; joint 4 has no limits (nor has Corke's)",
    ),
    (
        "panda-mdh",
        "Franka Emika Panda, modified DH, as Corke's toolbox (qlim; tool Tz(0.103) Rz(-pi/4))",
    ),
    (
        "cartesian",
        "Cartesian PPP arm (Spong's DH table); limits [0, 1] m on each joint",
    ),
    (
        "cylindrical",
        "cylindrical RPP arm (Spong's DH table), d1 = 0.5 m; limits ±π rad, [0, 1] m, [0, 0.8] m",
    ),
    (
        "spherical",
        "spherical RRP arm (Siciliano), d2 = 0.2 m; limits ±π, ±π/2 rad, [0.2, 1] m",
    ),
    (
        "anthropomorphic",
        "anthropomorphic RRR arm (Siciliano), a2 = 0.5, a3 = 0.4 m; limits ±π, ±π/2, ±2.6 rad",
    ),
];

/// Names of the built-in models.
pub fn names() -> Vec<String> {
    BUILTINS.iter().map(|(n, _)| n.to_string()).collect()
}

/// Loads the built-in model `name`.
///
/// ```
/// let m = fwdkin::builtin::load("scara").unwrap();
/// assert_eq!(m.dof(), 4);
/// let e = fwdkin::builtin::load("scarra").unwrap_err().to_string();
/// assert!(e.contains("available: planar2r, planar3r, scara"));
/// ```
pub fn load(name: &str) -> Result<Model> {
    match name {
        "planar2r" => planar2r(),
        "planar3r" => dh(
            name,
            Convention::Standard,
            &[
                rev(0.0, 1.0, 0.0, Some((-PI, PI))),
                rev(0.0, 0.8, 0.0, Some((-2.5, 2.5))),
                rev(0.0, 0.4, 0.0, Some((-2.5, 2.5))),
            ],
        ),
        "scara" => scara(),
        "scara-poe" => {
            let z = [0.0, 0.0, 1.0];
            PoeChain::new(
                name,
                vec![z; 4],
                vec![
                    [0.0, 0.0, 1.0],
                    [0.0, 1.0, 0.2],
                    [0.0, 1.0, 0.0],
                    [0.0, 0.0, -0.2],
                ],
                vec![R, R, P, R],
            )
            .with_limits(limits(&[
                (-2.6, 2.6),
                (-2.6, 2.6),
                (-0.3, 0.0),
                (-3.1, 3.1),
            ]))
            .to_model()
        }
        "rhino" => {
            let (x, y, z) = ([-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
            PoeChain::new(
                name,
                vec![y, z, x, x, x, y],
                vec![y, [0.0; 3], z, y, y, [0.0; 3]],
                vec![P, R, R, R, R, R],
            )
            .with_limits(limits(&[
                (-1.0, 1.0),
                (-PI, PI),
                (-PI, PI),
                (-PI, PI),
                (-PI, PI),
                (-PI, PI),
            ]))
            .to_model()
        }
        "puma560" => dh(name, Convention::Standard, &puma560_rows()),
        "puma560-mdh" => {
            // Standard A_i = Rz Tz Tx(a_i) Rx(α_i); regrouped, Tx(a_i) Rx(α_i)
            // moves to the front of row i + 1 (Tx and Rx commute), which is the
            // modified convention. Puma's a_6 = α_6 = 0, so no tool is left over.
            let std = puma560_rows();
            let mut rows = Vec::with_capacity(std.len());
            for (i, r) in std.iter().enumerate() {
                let mut m = r.clone();
                if i == 0 {
                    m.a = Expr::Num(0.0);
                    m.alpha = Expr::Num(0.0);
                } else {
                    m.a = std[i - 1].a.clone();
                    m.alpha = std[i - 1].alpha.clone();
                }
                rows.push(m);
            }
            dh(name, Convention::Modified, &rows)
        }
        "stanford" => {
            let lim = 2.9670597283903604; // 170°
            dh(
                name,
                Convention::Standard,
                &[
                    rev(0.412, 0.0, -FRAC_PI_2, Some((-lim, lim))),
                    rev(0.154, 0.0, FRAC_PI_2, Some((-lim, lim))),
                    pri(-FRAC_PI_2, 0.0203, 0.0, Some((0.30479999999999996, 1.27))),
                    rev(0.0, 0.0, -FRAC_PI_2, Some((-lim, lim))),
                    rev(0.0, 0.0, FRAC_PI_2, Some((-FRAC_PI_2, FRAC_PI_2))),
                    rev(0.0, 0.0, 0.0, Some((-lim, lim))),
                ],
            )
        }
        "ur5" => dh(
            name,
            Convention::Standard,
            &[
                rev(0.089459, 0.0, FRAC_PI_2, None),
                rev(0.0, -0.425, 0.0, None),
                rev(0.0, -0.39225, 0.0, None),
                rev(0.10915, 0.0, FRAC_PI_2, None),
                rev(0.09465, 0.0, -FRAC_PI_2, None),
                rev(0.0823, 0.0, 0.0, None),
            ],
        ),
        "cobra600" => dh(
            name,
            Convention::Standard,
            &[
                rev(
                    0.387,
                    0.325,
                    0.0,
                    Some((-0.8726646259971648, 0.8726646259971648)),
                ),
                rev(0.0, 0.275, PI, Some((-1.53588974175501, 1.53588974175501))),
                pri(0.0, 0.0, 0.0, Some((0.0, 0.21))),
                rev(0.0, 0.0, 0.0, None),
            ],
        ),
        "panda-mdh" => {
            let l = 2.8973;
            let mut t = DhTable::new(
                name,
                Convention::Modified,
                vec![
                    rev(0.333, 0.0, 0.0, Some((-l, l))),
                    rev(0.0, 0.0, -FRAC_PI_2, Some((-1.7628, 1.7628))),
                    rev(0.316, 0.0, FRAC_PI_2, Some((-l, l))),
                    rev(0.0, 0.0825, FRAC_PI_2, Some((-3.0718, -0.0698))),
                    rev(0.384, -0.0825, -FRAC_PI_2, Some((-l, l))),
                    rev(0.0, 0.0, FRAC_PI_2, Some((-0.0175, 3.7525))),
                    rev(0.107, 0.088, FRAC_PI_2, Some((-l, l))),
                ],
            );
            t.tool = ConstTransform::from_sequence(
                vec![
                    Elementary::tz(0.103),
                    Elementary::rz(Expr::Neg(Box::new(Expr::Div(
                        Box::new(Expr::Pi),
                        Box::new(Expr::Num(4.0)),
                    )))),
                ],
                &Params::new(),
            )
            .0;
            t.to_model()
        }
        "cartesian" => dh(
            name,
            Convention::Standard,
            &[
                pri(0.0, 0.0, -FRAC_PI_2, Some((0.0, 1.0))),
                pri(-FRAC_PI_2, 0.0, -FRAC_PI_2, Some((0.0, 1.0))),
                pri(0.0, 0.0, 0.0, Some((0.0, 1.0))),
            ],
        ),
        "cylindrical" => dh(
            name,
            Convention::Standard,
            &[
                rev(0.5, 0.0, 0.0, Some((-PI, PI))),
                pri(0.0, 0.0, -FRAC_PI_2, Some((0.0, 1.0))),
                pri(0.0, 0.0, 0.0, Some((0.0, 0.8))),
            ],
        ),
        "spherical" => dh(
            name,
            Convention::Standard,
            &[
                rev(0.0, 0.0, -FRAC_PI_2, Some((-PI, PI))),
                rev(0.2, 0.0, FRAC_PI_2, Some((-FRAC_PI_2, FRAC_PI_2))),
                pri(0.0, 0.0, 0.0, Some((0.2, 1.0))),
            ],
        ),
        "anthropomorphic" => dh(
            name,
            Convention::Standard,
            &[
                rev(0.0, 0.0, FRAC_PI_2, Some((-PI, PI))),
                rev(0.0, 0.5, 0.0, Some((-FRAC_PI_2, FRAC_PI_2))),
                rev(0.0, 0.4, 0.0, Some((-2.6, 2.6))),
            ],
        ),
        _ => Err(Error::UnknownBuiltin {
            name: name.to_string(),
            available: names(),
        }),
    }
}

const R: JointType = JointType::Revolute;
const P: JointType = JointType::Prismatic;

/// Right angles as `pi/2`, `-pi/2`, `pi`, so that symbolic output reads as the book.
fn angle(v: f64) -> Expr {
    let half_pi = || Expr::Div(Box::new(Expr::Pi), Box::new(Expr::Num(2.0)));
    if v == FRAC_PI_2 {
        half_pi()
    } else if v == -FRAC_PI_2 {
        Expr::Neg(Box::new(half_pi()))
    } else if v == PI {
        Expr::Pi
    } else {
        Expr::Num(v)
    }
}

fn with_qlim(mut row: DhRow, qlim: Option<(f64, f64)>) -> DhRow {
    row.limits = qlim.map(|(lower, upper)| Limits { lower, upper });
    row
}

/// A revolute row `(d, a, α)` with θ = 0.
fn rev(d: f64, a: f64, alpha: f64, qlim: Option<(f64, f64)>) -> DhRow {
    let mut r = DhRow::revolute(d, a, 0.0);
    r.alpha = angle(alpha);
    with_qlim(r, qlim)
}

/// A prismatic row `(θ, a, α)` with d = 0.
fn pri(theta: f64, a: f64, alpha: f64, qlim: Option<(f64, f64)>) -> DhRow {
    let mut r = DhRow::prismatic(0.0, a, 0.0);
    r.theta = angle(theta);
    r.alpha = angle(alpha);
    with_qlim(r, qlim)
}

fn dh(name: &str, convention: Convention, rows: &[DhRow]) -> Result<Model> {
    DhTable::new(name, convention, rows.to_vec()).to_model()
}

fn limits(l: &[(f64, f64)]) -> Vec<Limits> {
    l.iter()
        .map(|&(lower, upper)| Limits { lower, upper })
        .collect()
}

fn puma560_rows() -> Vec<DhRow> {
    vec![
        rev(
            0.6718299999999999,
            0.0,
            FRAC_PI_2,
            Some((-2.792526803190927, 2.792526803190927)),
        ),
        rev(0.0, 0.4318, 0.0, Some((-FRAC_PI_4, 3.9269908169872414))),
        rev(
            0.15005,
            0.0203,
            -FRAC_PI_2,
            Some((-3.9269908169872414, FRAC_PI_4)),
        ),
        rev(
            0.4318,
            0.0,
            FRAC_PI_2,
            Some((-1.9198621771937625, 2.9670597283903604)),
        ),
        rev(
            0.0,
            0.0,
            -FRAC_PI_2,
            Some((-1.7453292519943295, 1.7453292519943295)),
        ),
        rev(0.0, 0.0, 0.0, Some((-4.642575810304916, 4.642575810304916))),
    ]
}

/// Siciliano's planar 2R arm with the tool frame of the lecture: approach
/// `a` along link 2, `n = z0`, so `R_2e = Ry(π/2) · Rz(π)`.
fn planar2r() -> Result<Model> {
    let mut t = DhTable::new(
        "planar2r",
        Convention::Standard,
        vec![
            rev(0.0, 1.0, 0.0, Some((-PI, PI))),
            rev(0.0, 1.0, 0.0, Some((-PI, PI))),
        ],
    );
    t.tool = ConstTransform::from_sequence(
        vec![Elementary::ry(angle(FRAC_PI_2)), Elementary::rz(Expr::Pi)],
        &Params::new(),
    )
    .0;
    t.to_model()
}

/// The SCARA of the recursive formulation: `T01 = Tz(d0) Rz(θ1)`,
/// `T12 = Ty(l1) Tz(d1) Rz(θ2)`, `T23 = Ty(l2) Tz(−θ3)`, `T34 = Tz(−d3) Rz(θ4)`,
/// so `T04 = [Rz(θ1+θ2+θ4), (−l1 s1 − l2 s12, l1 c1 + l2 c12, d0 − θ3 − d30)]`
/// with `d30 = d3 − d1`.
fn scara() -> Result<Model> {
    let mut c = EtsChain::parse(
        "scara",
        "Tz(d0) Rz(q1) Ty(l1) Tz(d1) Rz(q2) Ty(l2) Tz(-q3) Tz(-d3) Rz(q4)",
    )?;
    for (k, v) in [
        ("d0", 1.0),
        ("l1", 1.0),
        ("l2", 1.0),
        ("d1", 0.2),
        ("d3", 0.2),
    ] {
        c.params.insert(k.into(), v);
    }
    c.limits = Some(limits(&[(-2.6, 2.6), (-2.6, 2.6), (0.0, 0.3), (-3.1, 3.1)]));
    c.to_model()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_builtin_loads_with_its_name() {
        for (name, description) in BUILTINS {
            let m = load(name).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert_eq!(m.name(), *name);
            assert!(m.frame_id("tool").is_ok(), "{name} has a tool frame");
            assert!(!description.is_empty());
            let no_limits = m.variables().iter().any(|v| v.limits.is_none());
            assert_eq!(
                no_limits,
                description.contains("no joint limits") || description.contains("has no limits"),
                "{name}: limits or say so"
            );
        }
    }

    #[test]
    fn unknown_builtin_lists_the_available_ones() {
        let e = load("nope").unwrap_err().to_string();
        assert!(
            e.starts_with("unknown built-in model 'nope' (available: planar2r"),
            "{e}"
        );
        assert!(
            e.contains("puma560-mdh") && e.contains("anthropomorphic"),
            "{e}"
        );
    }
}
