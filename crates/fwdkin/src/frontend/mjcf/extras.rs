//! What an MJCF model says beyond its tree: `<keyframe>` configurations and
//! `<equality>` constraints (kept and listed, never applied, as MuJoCo's own
//! `mj_kinematics` does not apply them).

use super::numbers::numbers;
use super::source::{El, Files};
use crate::error::Result;

/// One `<key>`: a named configuration in MuJoCo's qpos layout.
#[derive(Clone, Debug, PartialEq)]
pub struct Keyframe {
    /// The key's name (`key_N` for the N-th unnamed key, 0-based).
    pub name: String,
    /// qpos (MuJoCo's `qpos0`, the joints' `ref`, where the key gives none).
    pub qpos: Vec<f64>,
}

/// One constraint of `<equality>`.
#[derive(Clone, Debug, PartialEq)]
pub struct Equality {
    /// `connect`, `weld`, `joint`, `tendon` or `flex`.
    pub kind: String,
    /// Its name, if any.
    pub name: Option<String>,
    /// Its attributes as written (`joint1`, `joint2`, `polycoef`, `body1`, ...).
    pub attributes: Vec<(String, String)>,
}

impl Equality {
    /// For a `<joint>` equality that is linear (`polycoef` zero beyond the
    /// first two): `(joint1, joint2, offset, multiplier)` with
    /// `q1 = offset + multiplier · q2`; MuJoCo's default polycoef is `0 1 0 0 0`.
    /// Without `joint2`, joint1 is held at `offset` (returned with an empty joint2).
    pub fn linear_joint_coupling(&self) -> Option<(String, String, f64, f64)> {
        if self.kind != "joint" {
            return None;
        }
        let get = |n: &str| {
            self.attributes
                .iter()
                .find(|(k, _)| k == n)
                .map(|(_, v)| v.clone())
        };
        let j1 = get("joint1")?;
        let j2 = get("joint2").unwrap_or_default();
        let coef: Vec<f64> = match get("polycoef") {
            Some(p) => p
                .split_ascii_whitespace()
                .map(|t| t.parse().ok())
                .collect::<Option<_>>()?,
            None => vec![0.0, 1.0, 0.0, 0.0, 0.0],
        };
        if coef.iter().skip(2).any(|c| *c != 0.0) {
            return None;
        }
        Some((
            j1,
            j2,
            coef.first().copied().unwrap_or(0.0),
            coef.get(1).copied().unwrap_or(0.0),
        ))
    }

    /// One line for listings: `joint 'a' = 0 + 1·'b'`, `weld body1=... body2=...`.
    pub fn describe(&self) -> String {
        let name = self
            .name
            .as_ref()
            .map(|n| format!(" '{n}'"))
            .unwrap_or_default();
        let attrs: Vec<String> = self
            .attributes
            .iter()
            .filter(|(k, _)| {
                !matches!(
                    k.as_str(),
                    "name" | "class" | "solref" | "solimp" | "active"
                )
            })
            .map(|(k, v)| format!("{k}=\"{v}\""))
            .collect();
        format!("<equality> {}{name}: {}", self.kind, attrs.join(" "))
    }
}

/// Every `<equality>` child of the root.
pub(super) fn equalities(root: &El) -> Vec<Equality> {
    root.children_named("equality")
        .flat_map(|e| e.children.iter())
        .map(|c| Equality {
            kind: c.name.clone(),
            name: c.attr("name").map(|a| a.value.clone()),
            attributes: c
                .attrs
                .iter()
                .map(|a| (a.name.clone(), a.value.clone()))
                .collect(),
        })
        .collect()
}

/// Every `<key>` of the root; a `qpos` of the wrong length is an error.
pub(super) fn keyframes(files: &Files, root: &El, qpos0: &[f64]) -> Result<Vec<Keyframe>> {
    let mut out = Vec::new();
    for (i, k) in root
        .children_named("keyframe")
        .flat_map(|e| e.children_named("key"))
        .enumerate()
    {
        let name = k
            .attr("name")
            .map(|a| a.value.clone())
            .unwrap_or_else(|| format!("key_{i}"));
        let qpos = match k.attr("qpos") {
            Some(a) => {
                let v = numbers(files, a, &format!("<key '{name}'>"), 0, usize::MAX)?;
                if v.len() != qpos0.len() {
                    return Err(files.error(
                        a.at,
                        format!(
                            "<key '{name}'>: qpos has {} numbers, the model's qpos has {}",
                            v.len(),
                            qpos0.len()
                        ),
                    ));
                }
                v
            }
            None => qpos0.to_vec(),
        };
        out.push(Keyframe { name, qpos });
    }
    Ok(out)
}
