//! Whether a derived DH table can be trusted in floating point.
//!
//! Two nearly parallel axes (tilted by 1e-8 rad, say) have a common normal
//! that is exact in theory but lies 1e8 times the axes' distance away: the
//! table then holds `d_1 = 1e8, d_2 = -1e8`, and every FK through it loses
//! eight digits. The derivation cannot avoid that (it is the geometry), but
//! it can say so: a length in the table far beyond the chain's own size, or
//! an FK round trip (the table's model against the chain's screw motions)
//! worse than 1e-12 plus the derivation's tolerance (which snaps nearly
//! right angles on purpose), relative to that size, is reported naming the
//! joints.

use super::chain::SerialChain;
use super::dh::DhDerivation;
use crate::diagnostic::Diagnostic;
use crate::pose::{cross, norm, Pose};

/// A table length beyond this many times the chain's size is ill-conditioned.
pub const LENGTH_RATIO: f64 = 1e3;
/// The largest FK round-trip error accepted beyond the tolerance, relative to the chain's size.
pub const ROUND_TRIP: f64 = 1e-12;

/// The chain's size: the length of the polyline through the world origin,
/// the joint frames and the end frame (at least 1 mm).
fn size(chain: &SerialChain) -> f64 {
    let mut points = vec![[0.0; 3]];
    points.extend(chain.joints.iter().map(|j| j.o_m_joint.translation));
    points.push(chain.o_m_end.translation);
    points
        .windows(2)
        .map(|w| norm([w[1][0] - w[0][0], w[1][1] - w[0][1], w[1][2] - w[0][2]]))
        .sum::<f64>()
        .max(1e-3)
}

/// The chain's end pose at `q` from its joint axes: each joint's screw
/// motion at q = 0, composed root first, times the end pose at q = 0.
fn chain_fk(chain: &SerialChain, q: &[f64]) -> Pose {
    let mut t = Pose::IDENTITY;
    for (j, &v) in chain.joints.iter().zip(q) {
        let u = j.signed_direction();
        let motion = if j.is_prismatic() {
            Pose::trans(u[0] * v, u[1] * v, u[2] * v)
        } else {
            let p = j.axis.point;
            Pose::trans(p[0], p[1], p[2]) * Pose::rot_axis(u, v) * Pose::trans(-p[0], -p[1], -p[2])
        };
        t = t * motion;
    }
    t * chain.o_m_end
}

/// The warnings for `derived`, a table of `chain` (none when it is well conditioned).
pub fn warnings(chain: &SerialChain, derived: &DhDerivation, tolerance: f64) -> Vec<Diagnostic> {
    let size = size(chain);
    let mut out = Vec::new();
    let n = chain.joints.len();
    let name = |i: usize| {
        if i < n {
            format!("'{}'", chain.joints[i].name)
        } else {
            format!("the end frame '{}'", chain.end)
        }
    };
    for (i, row) in derived.table.rows.iter().enumerate() {
        let lengths = [("d", row.d.as_number()), ("a", row.a.as_number())];
        let value = if row.joint_type == crate::JointType::Prismatic {
            row.theta.as_number().map(|_| row.offset)
        } else {
            None
        };
        for (what, v) in lengths
            .into_iter()
            .chain(value.map(|v| ("d offset", Some(v))))
        {
            let Some(v) = v else { continue };
            if v.abs() > LENGTH_RATIO * size {
                let r = chain.o_m_end.rotation;
                let end_z = [r[0][2], r[1][2], r[2][2]];
                let next = derived.axes.get(i + 1).map_or(end_z, |l| l.direction);
                // The angle from (anti)parallel, from its sine: acos loses it near 0.
                let angle = norm(cross(derived.axes[i].direction, next)).min(1.0).asin();
                let message = format!(
                    "ill-conditioned DH table: row {} ({}) has {what} = {v:e} m, {:.0e} times the chain's size ({size:.3} m): \
                     the axes of {} and {} are nearly parallel ({angle:.1e} rad from parallel) or nearly meet; \
                     the table is exact in theory but loses digits in floating point \
                     (a larger DeriveOptions::tolerance treats them as parallel or meeting)",
                    i + 1,
                    name(i),
                    v.abs() / size,
                    name(i),
                    name(i + 1),
                );
                let subject = format!("DH row {} ({})", i + 1, name(i));
                out.push(Diagnostic::warning(None, subject, message));
            }
        }
    }
    // FK round trip: the table's model against the chain's own motions.
    if let Ok(model) = derived.table.to_model() {
        let mut worst: f64 = 0.0;
        for case in 0..4 {
            let q: Vec<f64> = (0..n)
                .map(|i| {
                    if case == 0 {
                        0.0
                    } else {
                        ((i * 7 + case * 3) % 11) as f64 / 5.5 - 1.0
                    }
                })
                .collect();
            if let Ok(p) = model.frame_pose(&q, "tool") {
                let d = p.max_abs_diff(&chain_fk(chain, &q));
                worst = worst.max(d);
            }
        }
        let limit = (ROUND_TRIP + tolerance) * size.max(1.0);
        if worst > limit {
            let message = format!(
                "DH table FK round trip is off by {worst:.1e} (above {limit:.1e}, 1e-12 plus the tolerance \
                 times the chain's size): the table does not reproduce the chain to full precision"
            );
            out.push(Diagnostic::warning(None, "DH table", message));
        }
    }
    out
}
