//! Joint axes as lines in space, and the common normal between two of them.
//!
//! The one geometric step both DH conventions share: given a frame `K`
//! whose z axis lies on one joint axis (its origin and x axis already fixed)
//! and the next axis as a line, find the common normal and the four
//! parameters `θ, d, a, α` with `K' = K · Rz(θ) · Tz(d) · Tx(a) · Rx(α)`, where
//! `K'` has its x axis along the common normal and its z axis on the next line.

use crate::pose::{cross, dot, norm, Pose, Vec3};
use std::f64::consts::{FRAC_PI_2, PI};

/// A line in space: a point on it and a unit direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Line {
    /// A point on the line.
    pub point: Vec3,
    /// Unit direction.
    pub direction: Vec3,
}

impl Line {
    /// The line through `point` along `direction` (normalised here).
    pub fn new(point: Vec3, direction: Vec3) -> Line {
        let n = norm(direction);
        Line {
            point,
            direction: scale(direction, 1.0 / n),
        }
    }

    /// The z axis of a frame `o_T_k`, as a line in `o`.
    pub fn z_axis_of(k: &Pose) -> Line {
        Line {
            point: k.translation,
            direction: column(k, 2),
        }
    }

    /// The point of the line nearest to `p`.
    pub fn project(&self, p: Vec3) -> Vec3 {
        let t = dot(sub(p, self.point), self.direction);
        add(self.point, scale(self.direction, t))
    }

    /// Distance from `p` to the line.
    pub fn distance_to(&self, p: Vec3) -> f64 {
        norm(sub(p, self.project(p)))
    }
}

/// How two consecutive joint axes lie relative to each other.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AxisRelation {
    /// Neither parallel nor intersecting: one common normal.
    Skew,
    /// Parallel and distinct: a common normal anywhere along them.
    Parallel,
    /// Meeting in one point: the normal is the normal of their plane.
    Intersecting,
    /// The same line.
    Coincident,
}

impl AxisRelation {
    /// `skew`, `parallel`, `intersecting` or `coincident`.
    pub fn name(self) -> &'static str {
        match self {
            AxisRelation::Skew => "skew",
            AxisRelation::Parallel => "parallel",
            AxisRelation::Intersecting => "intersecting",
            AxisRelation::Coincident => "coincident",
        }
    }
}

/// The parameters of one DH step and how the two axes lie.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DhStep {
    /// Rotation about the first axis from the old x to the common normal.
    pub theta: f64,
    /// Distance along the first axis from the old origin to the normal's foot.
    pub d: f64,
    /// Signed length of the common normal (along the new x).
    pub a: f64,
    /// Rotation about the new x from the first axis to the second.
    pub alpha: f64,
    /// How the two axes lie.
    pub relation: AxisRelation,
}

impl DhStep {
    /// `Rz(θ) · Tz(d) · Tx(a) · Rx(α)`.
    pub fn transform(&self) -> Pose {
        Pose::rot_z(self.theta)
            * Pose::trans(0.0, 0.0, self.d)
            * Pose::trans(self.a, 0.0, 0.0)
            * Pose::rot_x(self.alpha)
    }
}

/// One DH step from frame `k` (z on the current axis; origin and x fixed) to
/// the line `next`.
///
/// Choices, the same for both conventions:
/// - axes closer than `tol` to parallel (`|z × u| ≤ tol`) are parallel, and
///   lines closer than `tol` meet; `α` is then exactly 0 or π, `a` exactly 0;
/// - parallel axes: the normal through `k`'s origin (`d = 0`, Spong's choice);
///   coincident axes: `θ = d = a = 0`;
/// - the sign of the new x (the normal's direction, free for every relation)
///   makes it point within 90° of `k`'s x, so that the θ offset lies in
///   `[−π/2, π/2]` and `a` takes a sign; on a tie (the normal ⊥ old x) x points
///   from the first axis to the second (`a > 0`), or along `z × u` for
///   intersecting axes (`α ∈ (0, π)`).
///
/// With `anchor` (a point on `next`), a normal free to slide along parallel
/// or coincident axes passes through it instead (the last frame at the end
/// frame's origin).
pub fn dh_step(k: &Pose, next: &Line, tol: f64, anchor: Option<Vec3>) -> DhStep {
    let o = k.translation;
    let (x0, y0, z) = (column(k, 0), column(k, 1), column(k, 2));
    let u = next.direction;
    let w = sub(next.point, o);
    let c = cross(z, u);
    let s = norm(c);
    let cz = dot(z, u);
    let step = if s > tol {
        let n = scale(c, 1.0 / s);
        let dist = dot(w, n);
        let intersecting = dist.abs() <= tol;
        let t_a = (dot(w, z) - cz * dot(w, u)) / (s * s);
        let sigma = sign_choice(dot(n, x0), tol, if intersecting { 1.0 } else { dist });
        let x = scale(n, sigma);
        DhStep {
            theta: dot(x, y0).atan2(dot(x, x0)),
            d: t_a,
            a: if intersecting { 0.0 } else { sigma * dist },
            alpha: (sigma * s).atan2(cz),
            relation: if intersecting {
                AxisRelation::Intersecting
            } else {
                AxisRelation::Skew
            },
        }
    } else {
        let alpha = if cz > 0.0 { 0.0 } else { PI };
        let wp = sub(w, scale(z, dot(w, z)));
        let dist = norm(wp);
        // Where along the axes the normal goes: through k's origin, or the anchor.
        let d = anchor.map_or(0.0, |p| dot(sub(p, o), z));
        if dist <= tol {
            DhStep {
                theta: 0.0,
                d,
                a: 0.0,
                alpha,
                relation: AxisRelation::Coincident,
            }
        } else {
            let n = scale(wp, 1.0 / dist);
            let sigma = sign_choice(dot(n, x0), tol, 1.0);
            let x = scale(n, sigma);
            DhStep {
                theta: dot(x, y0).atan2(dot(x, x0)),
                d,
                a: sigma * dist,
                alpha,
                relation: AxisRelation::Parallel,
            }
        }
    };
    // Angles within the tolerance of a right angle (a URDF's 1.57079632679)
    // and lengths within it of 0 are taken as such: the next step measures
    // from the frame so built, so the difference does not accumulate.
    let snap = tol.max(1e-12);
    DhStep {
        theta: snap_angle_within(step.theta, snap),
        d: snap_length_within(step.d, snap),
        a: snap_length_within(step.a, snap),
        alpha: snap_angle_within(step.alpha, snap),
        relation: step.relation,
    }
}

/// +1 or −1: the sign of `projection` unless it is within `tol` of 0, then
/// the sign of `tie`.
fn sign_choice(projection: f64, tol: f64, tie: f64) -> f64 {
    if projection.abs() > tol.max(1e-12) {
        projection.signum()
    } else if tie < 0.0 {
        -1.0
    } else {
        1.0
    }
}

/// Angles within 1e-12 of a multiple of π/2 become that multiple (in (−π, π]).
pub fn snap_angle(a: f64) -> f64 {
    snap_angle_within(a, 1e-12)
}

/// Angles within `tol` of a multiple of π/2 become that multiple (in (−π, π]).
pub fn snap_angle_within(a: f64, tol: f64) -> f64 {
    let k = (a / FRAC_PI_2).round();
    if (a - k * FRAC_PI_2).abs() <= tol {
        match (k as i64).rem_euclid(4) {
            0 => 0.0,
            1 => FRAC_PI_2,
            2 => PI,
            _ => -FRAC_PI_2,
        }
    } else {
        a
    }
}

/// Lengths below 1e-12 (rounding left-overs) become 0.
pub fn snap_length(x: f64) -> f64 {
    snap_length_within(x, 1e-12)
}

/// Lengths within `tol` of 0 become 0.
pub fn snap_length_within(x: f64, tol: f64) -> f64 {
    if x.abs() <= tol {
        0.0
    } else {
        x
    }
}

/// Column `i` of a pose's rotation: frame axis `i` in the outer frame.
pub fn column(p: &Pose, i: usize) -> Vec3 {
    [p.rotation[0][i], p.rotation[1][i], p.rotation[2][i]]
}

pub(crate) fn sub(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub(crate) fn add(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

pub(crate) fn scale(a: Vec3, s: f64) -> Vec3 {
    [a[0] * s, a[1] * s, a[2] * s]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_step_lands_on(k: &Pose, next: &Line, step: &DhStep) {
        let k2 = *k * step.transform();
        let z = Line::z_axis_of(&k2);
        assert!(next.distance_to(z.point) < 1e-12, "origin on the next axis");
        let c = cross(z.direction, next.direction);
        assert!(norm(c) < 1e-12 && dot(z.direction, next.direction) > 0.0);
        // New x ⊥ old z.
        assert!(dot(column(&k2, 0), column(k, 2)).abs() < 1e-12);
    }

    #[test]
    fn skew_axes_give_their_unique_normal() {
        // z axis, then a line along x at height 0.3 and 0.2 off in y.
        let next = Line::new([0.5, 0.2, 0.3], [1.0, 0.0, 0.0]);
        let s = dh_step(&Pose::IDENTITY, &next, 1e-9, None);
        assert_eq!(s.relation, AxisRelation::Skew);
        assert!((s.d - 0.3).abs() < 1e-15);
        assert!((s.a.abs() - 0.2).abs() < 1e-15);
        // Normal along ±y, old x = x: tie → from the first axis to the second.
        assert!((s.theta - FRAC_PI_2).abs() < 1e-15 && s.a > 0.0);
        assert!((s.alpha - FRAC_PI_2).abs() < 1e-15, "{s:?}");
        check_step_lands_on(&Pose::IDENTITY, &next, &s);
    }

    #[test]
    fn parallel_axes_take_the_normal_through_the_origin() {
        let next = Line::new([-0.4, 0.0, 7.0], [0.0, 0.0, -1.0]);
        let s = dh_step(&Pose::IDENTITY, &next, 1e-9, None);
        assert_eq!(s.relation, AxisRelation::Parallel);
        assert_eq!((s.theta, s.d, s.a, s.alpha), (0.0, 0.0, -0.4, PI));
        check_step_lands_on(&Pose::IDENTITY, &next, &s);
    }

    #[test]
    fn intersecting_and_coincident_axes() {
        let next = Line::new([0.0, 0.0, 0.25], [0.0, 1.0, 0.0]);
        let s = dh_step(&Pose::IDENTITY, &next, 1e-9, None);
        assert_eq!(s.relation, AxisRelation::Intersecting);
        assert_eq!((s.theta, s.d, s.a, s.alpha), (0.0, 0.25, 0.0, -FRAC_PI_2));
        check_step_lands_on(&Pose::IDENTITY, &next, &s);
        let next = Line::new([0.0, 0.0, 2.0], [0.0, 0.0, 1.0]);
        let s = dh_step(&Pose::IDENTITY, &next, 1e-9, None);
        assert_eq!(s.relation, AxisRelation::Coincident);
        assert_eq!((s.theta, s.d, s.a, s.alpha), (0.0, 0.0, 0.0, 0.0));
    }

    #[test]
    fn nearly_parallel_within_tolerance_is_parallel() {
        let next = Line::new([0.3, 0.1, 0.0], [1e-11, 0.0, 1.0]);
        let s = dh_step(&Pose::IDENTITY, &next, 1e-9, None);
        assert_eq!(s.relation, AxisRelation::Parallel);
        assert_eq!(s.alpha, 0.0);
        let s = dh_step(&Pose::IDENTITY, &next, 1e-12, None);
        assert_eq!(s.relation, AxisRelation::Skew);
    }
}
