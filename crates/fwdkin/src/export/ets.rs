//! A serial chain as an elementary-transform string with numeric constants,
//! `Tz(0.333) Rz(q1) Rx(-pi/2) Rz(q2) ...`.
//!
//! Between joints, the constant transform (joint frame to joint frame at
//! q = 0, fixed joints and offsets included) is written as `Tx Ty Tz` then
//! `Rz Ry Rx` (URDF's roll-pitch-yaw order; zero terms left out, right angles
//! written `pi/2`). A joint whose axis is a coordinate axis of its frame is
//! `Rx/Ry/Rz(±qN)` (`Tx/Ty/Tz` for a prismatic joint); a general axis
//! `a = (sinψ cosφ, sinψ sinφ, cosψ)` is turned onto z by the constants
//! `Rz(φ) Ry(ψ)` before the joint and their inverse after it (merged into the
//! next constant). A flipped joint is `-qN`. Joints are numbered `q1 … qn`
//! in chain order.

use super::numbers::{ets_angle, plain_number, rpy, toml_number, toml_string};
use crate::derive::SerialChain;
use crate::description::EtsChain;
use crate::model::Limits;
use crate::pose::Pose;

/// The chain's ETS string.
///
/// ```
/// let m = fwdkin::builtin::load("planar2r").unwrap();
/// let chain = fwdkin::derive::SerialChain::extract(&m, None).unwrap();
/// // The tool frame (approach along link 2) turns by Ry(π/2) Rz(π), written in rpy order.
/// assert_eq!(fwdkin::export::ets::to_ets(&chain), "Rz(q1) Tx(1) Rz(q2) Tx(1) Ry(-pi/2) Rx(pi)");
/// ```
pub fn to_ets(chain: &SerialChain) -> String {
    let mut terms: Vec<String> = Vec::new();
    // world_T_(current frame): the frame the next constant starts from.
    let mut o_m_cur = Pose::IDENTITY;
    for (i, j) in chain.joints.iter().enumerate() {
        let a = j.local_axis;
        let coordinate = (0..3).find(|&k| a[k].abs() == 1.0);
        let (align, axis_char, sign) = match coordinate {
            Some(k) => (Pose::IDENTITY, ['x', 'y', 'z'][k], a[k]),
            None => {
                let phi = a[1].atan2(a[0]);
                let psi = a[0].hypot(a[1]).atan2(a[2]);
                (Pose::rot_z(phi) * Pose::rot_y(psi), 'z', 1.0)
            }
        };
        let target = j.o_m_joint * align;
        constant_terms(&(o_m_cur.inverse() * target), &mut terms);
        let neg = (sign < 0.0) != j.flip;
        terms.push(format!(
            "{}{axis_char}({}q{})",
            if j.is_prismatic() { 'T' } else { 'R' },
            if neg { "-" } else { "" },
            i + 1
        ));
        o_m_cur = target;
    }
    constant_terms(&(o_m_cur.inverse() * chain.o_m_end), &mut terms);
    terms.join(" ")
}

/// `Tx Ty Tz Rz Ry Rx` of a constant pose, zero terms left out.
fn constant_terms(p: &Pose, out: &mut Vec<String>) {
    for (k, c) in ['x', 'y', 'z'].iter().enumerate() {
        let t = p.translation[k];
        if t.abs() >= 1e-15 {
            out.push(format!("T{c}({})", plain_number(t)));
        }
    }
    let [r, pi, y] = rpy(p);
    for (c, v) in [('z', y), ('y', pi), ('x', r)] {
        if v.abs() >= 1e-15 {
            out.push(format!("R{c}({})", ets_angle(v)));
        }
    }
}

/// The chain as an [`EtsChain`] (joints `q1 … qn`, limits when every joint has them).
pub fn ets_chain(chain: &SerialChain) -> crate::Result<EtsChain> {
    let mut c = EtsChain::parse(chain.name.clone(), &to_ets(chain))?;
    c.limits = chain.joints.iter().map(|j| j.limits).collect();
    Ok(c)
}

/// The chain as a TOML model file: `name`, `ets`, and `limits` when every
/// joint has them (the ETS front end takes all or none); a comment maps
/// `q1 … qn` to the joints' names, which an ETS string does not carry.
pub fn to_toml(chain: &SerialChain) -> String {
    let mut out = format!(
        "name = {}\n# joints: {}\nets = {}\n",
        toml_string(&chain.name),
        chain
            .joints
            .iter()
            .enumerate()
            .map(|(i, j)| format!("q{} = {}", i + 1, crate::escape::comment_text(&j.name)))
            .collect::<Vec<_>>()
            .join(", "),
        toml_string(&to_ets(chain))
    );
    let limits: Option<Vec<Limits>> = chain.joints.iter().map(|j| j.limits).collect();
    if let Some(limits) = limits {
        let l: Vec<String> = limits
            .iter()
            .map(|l| format!("[{}, {}]", toml_number(l.lower), toml_number(l.upper)))
            .collect();
        out.push_str(&format!("limits = [{}]\n", l.join(", ")));
    }
    out
}
