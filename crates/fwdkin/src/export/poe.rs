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

use super::numbers::{toml_number, toml_pose_table, toml_string};
use crate::derive::SerialChain;
use crate::model::Limits;
use crate::pose::{Pose, Vec3};

/// A chain in the POE parameterisation.
#[derive(Clone, Debug, PartialEq)]
pub struct PoeForm {
    /// Model name.
    pub name: String,
    /// `h_i`, unit, world orientation.
    pub axes: Vec<Vec3>,
    /// `p_{0,1} … p_{n-1,n}`, then `p_{n,e}` (n + 1 entries).
    pub offsets: Vec<Vec3>,
    /// Whether each joint is prismatic.
    pub prismatic: Vec<bool>,
    /// Joint names.
    pub names: Vec<String>,
    /// Joint limits.
    pub limits: Vec<Option<Limits>>,
    /// The end frame's orientation at q = 0 (a pure rotation).
    pub tool: Pose,
}

impl PoeForm {
    /// The POE form of a serial chain.
    pub fn from_chain(chain: &SerialChain) -> PoeForm {
        let mut offsets = Vec::with_capacity(chain.joints.len() + 1);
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
        PoeForm {
            name: chain.name.clone(),
            axes: chain
                .joints
                .iter()
                .map(|j| j.signed_direction().map(clean))
                .collect(),
            offsets,
            prismatic: chain.joints.iter().map(|j| j.is_prismatic()).collect(),
            names: chain.joints.iter().map(|j| j.name.clone()).collect(),
            limits: chain.joints.iter().map(|j| j.limits).collect(),
            tool: Pose::from_rotation(chain.o_m_end.rotation),
        }
    }

    /// The TOML model file (`[poe]`, and `[tool]` when the end frame is turned).
    ///
    /// Limits are written when every joint has them (the `[poe]` table takes
    /// all or none); a chain with a continuous joint has none.
    pub fn to_toml(&self) -> String {
        let vecs = |v: &[Vec3]| {
            v.iter()
                .map(|a| format!("[{}]", a.map(toml_number).join(", ")))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let mut out = format!("name = {}\n\n[poe]\n", toml_string(&self.name));
        out.push_str(&format!("axes    = [{}]\n", vecs(&self.axes)));
        out.push_str(&format!("offsets = [{}]\n", vecs(&self.offsets)));
        let types: Vec<&str> = self
            .prismatic
            .iter()
            .map(|&p| if p { "\"prismatic\"" } else { "\"revolute\"" })
            .collect();
        out.push_str(&format!("types   = [{}]\n", types.join(", ")));
        let names: Vec<String> = self.names.iter().map(|n| toml_string(n)).collect();
        out.push_str(&format!("names   = [{}]\n", names.join(", ")));
        if let Some(limits) = self.limits.iter().copied().collect::<Option<Vec<Limits>>>() {
            let l: Vec<String> = limits
                .iter()
                .map(|l| format!("[{}, {}]", toml_number(l.lower), toml_number(l.upper)))
                .collect();
            out.push_str(&format!("limits  = [{}]\n", l.join(", ")));
        }
        if self.tool.max_abs_diff(&Pose::IDENTITY) > 0.0 {
            out.push('\n');
            out.push_str(&toml_pose_table("tool", &self.tool));
        }
        out
    }
}

/// Rounding left-overs below 1e-15 become 0 (so `h = [0, 0, 1]`, not `[6e-17, 0, 1]`).
fn clean(x: f64) -> f64 {
    if x.abs() < 1e-15 {
        0.0
    } else {
        x
    }
}
