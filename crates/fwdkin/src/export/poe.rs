//! The product-of-exponentials form of a serial chain (`[poe]`), exact for
//! any serial chain: joint axes `h_i` and inter-joint vectors `p_{i-1,i}`, all
//! in the base (world) orientation at q = 0, as the classic
//! `fwdkin(theta, type, H, P, n)` routine takes them.
//!
//! `T(q) = A_1(q_1) ⋯ A_n(q_n) · [I, p_{n,e}] · [R_e, 0]`, where `p_{0,1}` is a
//! point of joint 1's axis in world coordinates, `p_{i-1,i}` runs from a point
//! of axis `i-1` to one of axis `i` (the joint frames' origins), `p_{n,e}` to
//! the end frame's origin, and the end frame's orientation `R_e` at q = 0 is
//! the `[tool]` rotation. A flipped joint's `h` is negated (the `[poe]` table
//! has no flip); joint offsets are in the q = 0 geometry.

use super::numbers::{toml_number, toml_pose_table, toml_string, toml_tidy};
use crate::derive::SerialChain;
use crate::description::PoeChain;
use crate::elementary::ConstTransform;
use crate::expr::Expr;
use crate::model::{JointType, Limits};
use crate::pose::{Pose, Vec3};

/// The POE form of a serial chain, as the POE front end takes it.
///
/// Limits are all or none in `[poe]`: when some joints have limits, a
/// revolute joint without becomes `continuous` (what a revolute joint
/// without limits is) and a continuous joint gets `[-π, π]`, which the model
/// ignores for that type; if a prismatic joint has none, or no joint has
/// any, the chain gets none.
///
/// ```
/// let m = fwdkin::builtin::load("planar2r").unwrap();
/// let chain = fwdkin::derive::SerialChain::extract(&m, None).unwrap();
/// let poe = fwdkin::export::poe::from_chain(&chain);
/// assert_eq!(poe.axes, [[0.0, 0.0, 1.0], [0.0, 0.0, 1.0]]);
/// ```
pub fn from_chain(chain: &SerialChain) -> PoeChain {
    let mut offsets: Vec<Vec3> = Vec::with_capacity(chain.joints.len() + 1);
    let mut last = [0.0; 3];
    let points = chain
        .joints
        .iter()
        .map(|j| j.o_m_joint.translation)
        .chain(std::iter::once(chain.o_m_end.translation));
    for p in points {
        offsets.push([p[0] - last[0], p[1] - last[1], p[2] - last[2]].map(clean));
        last = p;
    }
    // Limits are all or none: with some, a revolute joint without becomes
    // continuous (what it is), whose placeholder limits the model ignores.
    let any_limits = chain.joints.iter().any(|j| j.limits.is_some());
    let types: Vec<JointType> = chain
        .joints
        .iter()
        .map(|j| match j.joint_type {
            JointType::Revolute if any_limits && j.limits.is_none() => JointType::Continuous,
            t => t,
        })
        .collect();
    let limits: Option<Vec<Limits>> = chain
        .joints
        .iter()
        .zip(&types)
        .map(|(j, t)| match t {
            JointType::Continuous => Some(Limits {
                lower: -std::f64::consts::PI,
                upper: std::f64::consts::PI,
            }),
            _ => j.limits,
        })
        .collect::<Option<Vec<Limits>>>()
        .filter(|_| any_limits);
    let mut poe = PoeChain::new(
        chain.name.clone(),
        chain
            .joints
            .iter()
            .map(|j| j.signed_direction().map(clean))
            .collect(),
        offsets,
        types,
    );
    poe.names = Some(chain.joints.iter().map(|j| j.name.clone()).collect());
    poe.limits = limits;
    poe.tool = ConstTransform::from_pose(Pose::from_rotation(chain.o_m_end.rotation));
    poe
}

/// A POE chain as a TOML model file (`[poe]`, with `[base]` and `[tool]`
/// when they are not the identity).
pub fn to_toml(poe: &PoeChain) -> String {
    let vecs = |v: &[Vec3]| {
        v.iter()
            .map(|a| format!("[{}]", a.map(toml_tidy).join(", ")))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let offsets: Vec<Vec3> = poe
        .offsets
        .iter()
        .map(|p| {
            p.clone()
                .map(|e: Expr| e.eval(&poe.params).unwrap_or(f64::NAN))
        })
        .collect();
    let mut out = format!("name = {}\n\n[poe]\n", toml_string(&poe.name));
    out.push_str(&format!("axes    = [{}]\n", vecs(&poe.axes)));
    out.push_str(&format!("offsets = [{}]\n", vecs(&offsets)));
    let types: Vec<String> = poe.types.iter().map(|t| toml_string(t.name())).collect();
    out.push_str(&format!("types   = [{}]\n", types.join(", ")));
    if let Some(names) = &poe.names {
        let names: Vec<String> = names.iter().map(|n| toml_string(n)).collect();
        out.push_str(&format!("names   = [{}]\n", names.join(", ")));
    }
    if let Some(limits) = &poe.limits {
        let l: Vec<String> = limits
            .iter()
            .map(|l| format!("[{}, {}]", toml_number(l.lower), toml_number(l.upper)))
            .collect();
        out.push_str(&format!("limits  = [{}]\n", l.join(", ")));
    }
    for (header, t) in [("base", &poe.base), ("tool", &poe.tool)] {
        if t.value.max_abs_diff(&Pose::IDENTITY) > 0.0 {
            out.push('\n');
            out.push_str(&toml_pose_table(header, &t.value));
        }
    }
    out
}

/// Rounding left-overs below 1e-15 become 0 (so `h = [0, 0, 1]`, not `[6e-17, 0, 1]`).
fn clean(x: f64) -> f64 {
    if x.abs() < 1e-15 {
        0.0
    } else {
        x
    }
}
