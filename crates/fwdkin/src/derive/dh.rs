//! DH tables (standard and modified) derived from a serial chain's joint axes.
//!
//! The joint axes at q = 0 are lines in space; the DH frames follow from the
//! common normals between consecutive axes (`line::dh_step`, which documents the
//! choices for skew, parallel, intersecting and coincident axes and the sign
//! of x). Both conventions walk the same frames `K_0 … K_n`, where `K_{i-1}`
//! has its z on joint `i`'s axis and `K_i = K_{i-1} · Rz(θ_i) Tz(d_i) Tx(a_i) Rx(α_i)`;
//! the end frame's z axis plays the axis after the last joint. The standard
//! table (Spong, Siciliano) is `(θ_i, d_i, a_i, α_i)` with base `K_0` and
//! tool `K_n⁻¹ · E`; the modified one (Craig) pairs `θ_i, d_i` with the
//! previous `a_{i-1}, α_{i-1}`.
//!
//! The free choices (documented so that a table can be compared with a
//! textbook's):
//! - each joint's z points along the joint's own axis, and its `flip` is
//!   kept, so the same `q` (by name) gives the same pose in both models;
//!   its limits are kept as they are;
//! - the joint's value at q = 0 (the model's offset, and where the geometry
//!   puts it) becomes the row's offset: θ for a revolute joint, d for a
//!   prismatic one (the table's `theta`/`d` column there is 0);
//! - standard frame 0 is the world frame when the world z axis lies on joint
//!   1's axis (then `T_b0 = I`), otherwise it sits where `θ_1 = d_1 = 0`;
//!   modified frame 0 is the world frame when the world x axis is a normal
//!   of joint 1's axis (`α_0, a_0` then place joint 1), otherwise it is frame 1
//!   at q = 0 (`α_0 = a_0 = θ_1 = d_1 = 0`, Craig's choice);
//! - a prismatic joint fixes only a direction: its axis line is placed to
//!   coincide with the next (or else the previous) axis when parallel to it,
//!   or else to meet both neighbouring axes, so that `a` vanishes where it can;
//! - the last frame: when the end frame's z axis is parallel to the last
//!   joint's axis, it is the line after the last axis; otherwise the parallel
//!   to the last axis through the end frame's origin is (`α_n = 0`, the last
//!   link's length in `a_n`, as textbooks write a planar arm). The standard
//!   frame `n` then sits at the end frame's origin, so its tool transform is
//!   a pure rotation (`Rz` alone when the z axes are parallel); the modified
//!   table keeps Craig's `d_n = 0` and its tool holds the rest.

use super::chain::SerialChain;
use super::line::{dh_step, snap_angle, snap_length, AxisRelation, DhStep, Line};
use crate::description::{Convention, DhRow, DhTable};
use crate::elementary::ConstTransform;
use crate::error::Result;
use crate::expr::Expr;
use crate::model::{planar_basis, JointType};
use crate::pose::{cross, dot, norm, Pose};

/// Options of the derivation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DeriveOptions {
    /// Axes closer than this to parallel (sine of the angle), or lines closer
    /// than this (m) to meeting, are treated as parallel or meeting.
    pub tolerance: f64,
}

impl Default for DeriveOptions {
    fn default() -> Self {
        DeriveOptions { tolerance: 1e-9 }
    }
}

/// A derived DH table with what the derivation found.
#[derive(Clone, Debug, PartialEq)]
pub struct DhDerivation {
    /// The table, with base `T_b0` and tool `T_ne`, joint names and limits kept.
    pub table: DhTable,
    /// How axis `i` lies relative to axis `i + 1` (the last entry: the last
    /// joint's axis relative to the line after it, see the module docs).
    pub relations: Vec<AxisRelation>,
    /// The axis lines used, in world coordinates at q = 0 (prismatic ones placed).
    pub axes: Vec<Line>,
    /// Ill-conditioning found in the table ([`super::conditioning`]): one
    /// warning each, naming the joints (its subject the DH row); empty for a
    /// well-conditioned table.
    pub warnings: Vec<crate::Diagnostic>,
}

impl SerialChain {
    /// The chain's DH table in `convention`.
    ///
    /// ```
    /// use fwdkin::derive::{DeriveOptions, SerialChain};
    /// use fwdkin::description::Convention;
    /// let m = fwdkin::builtin::load("planar2r").unwrap();
    /// let chain = SerialChain::extract(&m, None).unwrap();
    /// let dh = chain.dh(Convention::Standard, &DeriveOptions::default()).unwrap();
    /// let a: Vec<f64> = dh.table.rows.iter().map(|r| r.a.as_number().unwrap()).collect();
    /// assert_eq!(a, [1.0, 1.0]);
    /// ```
    pub fn dh(&self, convention: Convention, options: &DeriveOptions) -> Result<DhDerivation> {
        let tol = options.tolerance;
        if !(tol.is_finite() && tol >= 0.0) {
            return Err(crate::Error::InvalidArgument {
                argument: format!("derivation tolerance {tol}"),
                reason: "expected a finite number ≥ 0".into(),
            });
        }
        let axes = place_axes(self, tol);
        let n = axes.len();
        // The line after the last axis: the end frame's z axis where it is
        // parallel to the last axis, else the parallel to the last axis
        // through the end frame's origin (so the last link's length is a_n,
        // as textbooks write it, and the tool is a pure rotation).
        let end_z = Line::z_axis_of(&self.o_m_end);
        let last = axes[n - 1].direction;
        let end_line = if norm(cross(end_z.direction, last)) <= tol {
            end_z
        } else {
            Line::new(self.o_m_end.translation, last)
        };
        let next = |i: usize| if i + 1 < n { axes[i + 1] } else { end_line };
        // K_0 on joint 1's axis, and the modified convention's frame 0 with its α_0, a_0.
        let (k0, mdh_base, a0, alpha0) = match convention {
            Convention::Standard => {
                let world_on_axis = norm(cross([0.0, 0.0, 1.0], axes[0].direction)) <= tol
                    && axes[0].direction[2] > 0.0
                    && axes[0].distance_to([0.0; 3]) <= tol;
                let k0 = if world_on_axis {
                    Pose::IDENTITY
                } else {
                    zeroed_first_frame(&axes[0], &next(0), tol)
                };
                (k0, k0, 0.0, 0.0)
            }
            Convention::Modified => match world_x_normal(&axes[0], tol) {
                Some((a0, alpha0)) => (
                    Pose::rot_x(alpha0) * Pose::trans(a0, 0.0, 0.0),
                    Pose::IDENTITY,
                    a0,
                    alpha0,
                ),
                None => {
                    let k0 = zeroed_first_frame(&axes[0], &next(0), tol);
                    (k0, k0, 0.0, 0.0)
                }
            },
        };
        let mut k = k0;
        let mut steps: Vec<DhStep> = Vec::with_capacity(n);
        for i in 0..n {
            // The standard convention's frame n sits at the end frame where free.
            let anchor = (i + 1 == n && convention == Convention::Standard)
                .then_some(self.o_m_end.translation);
            let s = dh_step(&k, &next(i), tol, anchor);
            k = k * s.transform();
            steps.push(s);
        }
        let o_m_n = k;
        let mut rows = Vec::with_capacity(n);
        for (i, (joint, s)) in self.joints.iter().zip(&steps).enumerate() {
            let (a, alpha) = match convention {
                Convention::Standard => (s.a, s.alpha),
                Convention::Modified if i == 0 => (a0, alpha0),
                Convention::Modified => (steps[i - 1].a, steps[i - 1].alpha),
            };
            let prismatic = joint.is_prismatic();
            rows.push(DhRow {
                name: Some(joint.name.clone()),
                joint_type: if prismatic {
                    JointType::Prismatic
                } else {
                    JointType::Revolute
                },
                theta: Expr::Num(if prismatic { s.theta } else { 0.0 }),
                d: Expr::Num(if prismatic { 0.0 } else { s.d }),
                a: Expr::Num(a),
                alpha: Expr::Num(alpha),
                offset: if prismatic { s.d } else { s.theta },
                limits: joint.limits,
                flip: joint.flip,
            });
        }
        let (base, tool) = match convention {
            Convention::Standard => (k0, o_m_n.inverse() * self.o_m_end),
            Convention::Modified => {
                let last = steps[n - 1];
                let n_t_k = Pose::trans(last.a, 0.0, 0.0) * Pose::rot_x(last.alpha);
                (mdh_base, n_t_k * o_m_n.inverse() * self.o_m_end)
            }
        };
        let mut table = DhTable::new(self.name.clone(), convention, rows);
        table.base = ConstTransform::from_pose(clean_pose(base));
        table.tool = ConstTransform::from_pose(clean_pose(tool));
        let mut derived = DhDerivation {
            table,
            relations: steps.iter().map(|s| s.relation).collect(),
            axes,
            warnings: Vec::new(),
        };
        derived.warnings = super::conditioning::warnings(self, &derived, tol);
        Ok(derived)
    }
}

/// The frame on `axis` where the first step has `θ = d = 0`: origin and x are
/// the first common normal's foot and direction.
fn zeroed_first_frame(axis: &Line, next: &Line, tol: f64) -> Pose {
    let u = axis.direction;
    // A reference x ⊥ u: the world axis least aligned with u, made orthogonal.
    let (x, _) = planar_basis(u);
    let y = cross(u, x);
    let p = Pose::new(
        [[x[0], y[0], u[0]], [x[1], y[1], u[1]], [x[2], y[2], u[2]]],
        axis.project([0.0; 3]),
    );
    let s = dh_step(&p, next, tol, None);
    p * Pose::rot_z(s.theta) * Pose::trans(0.0, 0.0, s.d)
}

/// `(a_0, α_0)` when the world x axis is a common normal of the world z axis
/// and `axis` (perpendicular to it and meeting it); `None` otherwise.
fn world_x_normal(axis: &Line, tol: f64) -> Option<(f64, f64)> {
    let u = axis.direction;
    if u[0].abs() > tol {
        return None;
    }
    // u ⊥ x: seen along x the line is a 2D line in the y-z plane; its point
    // nearest the x axis is where the two lines meet, if they do.
    let p = axis.point;
    let t = -(p[1] * u[1] + p[2] * u[2]);
    let q = [p[0] + t * u[0], p[1] + t * u[1], p[2] + t * u[2]];
    if q[1].hypot(q[2]) > tol {
        return None;
    }
    let alpha = (cross([0.0, 0.0, 1.0], u)[0]).atan2(u[2]);
    Some((snap_length(q[0]), snap_angle(alpha)))
}

/// The axis lines used for the derivation: revolute axes as they are,
/// prismatic ones moved (along no direction of their own) to meet or
/// coincide with their neighbours.
fn place_axes(chain: &SerialChain, tol: f64) -> Vec<Line> {
    let mut lines: Vec<Line> = chain.joints.iter().map(|j| j.axis).collect();
    let n = lines.len();
    let end_z = Line::z_axis_of(&chain.o_m_end);
    for k in 0..n {
        if !chain.joints[k].is_prismatic() {
            continue;
        }
        let prev = if k == 0 {
            Line::new([0.0; 3], [0.0, 0.0, 1.0])
        } else {
            lines[k - 1]
        };
        let next = if k + 1 == n {
            Some(end_z)
        } else if chain.joints[k + 1].is_prismatic() {
            None
        } else {
            Some(lines[k + 1])
        };
        let u = lines[k].direction;
        let here = lines[k].point;
        let (e1, e2) = planar_basis(u);
        let flat = |l: &Line| -> Flat {
            let p = [dot(l.point, e1), dot(l.point, e2)];
            let d = [dot(l.direction, e1), dot(l.direction, e2)];
            let len = d[0].hypot(d[1]);
            if len <= tol {
                Flat::Point(p)
            } else {
                Flat::Line(p, [d[0] / len, d[1] / len])
            }
        };
        let h = [dot(here, e1), dot(here, e2)];
        let prev = flat(&prev);
        let next = next.as_ref().map(flat);
        let p2 = match (prev, next) {
            (_, Some(Flat::Point(q))) => q,
            (Flat::Point(p), _) => p,
            (Flat::Line(p, d), Some(Flat::Line(q, e))) => {
                let det = d[0] * e[1] - d[1] * e[0];
                if det.abs() > tol {
                    let w = [q[0] - p[0], q[1] - p[1]];
                    let t = (w[0] * e[1] - w[1] * e[0]) / det;
                    [p[0] + t * d[0], p[1] + t * d[1]]
                } else {
                    nearest_2d(p, d, h)
                }
            }
            (Flat::Line(p, d), None) => nearest_2d(p, d, h),
        };
        let along = dot(here, u);
        let point = [
            p2[0] * e1[0] + p2[1] * e2[0] + along * u[0],
            p2[0] * e1[1] + p2[1] * e2[1] + along * u[1],
            p2[0] * e1[2] + p2[1] * e2[2] + along * u[2],
        ];
        lines[k] = Line::new(point, u);
    }
    lines
}

/// A line seen along a prismatic axis: a point (parallel to it) or a 2D line.
#[derive(Clone, Copy)]
enum Flat {
    Point([f64; 2]),
    Line([f64; 2], [f64; 2]),
}

fn nearest_2d(p: [f64; 2], d: [f64; 2], h: [f64; 2]) -> [f64; 2] {
    let t = (h[0] - p[0]) * d[0] + (h[1] - p[1]) * d[1];
    [p[0] + t * d[0], p[1] + t * d[1]]
}

/// Rounding left-overs (|x| < 1e-15 next to 0 or ±1) cleaned from a pose.
fn clean_pose(p: Pose) -> Pose {
    let c = |x: f64| {
        if x.abs() < 1e-15 {
            0.0
        } else if (x.abs() - 1.0).abs() < 1e-15 {
            x.signum()
        } else {
            x
        }
    };
    let mut out = p;
    for row in out.rotation.iter_mut() {
        for v in row.iter_mut() {
            *v = c(*v);
        }
    }
    for v in out.translation.iter_mut() {
        *v = snap_length(*v);
    }
    out
}
