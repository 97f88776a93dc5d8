//! What an MJCF model says beyond its tree: `<keyframe>` configurations and
//! `<equality>` constraints (kept and listed, never applied, as MuJoCo's own
//! `mj_kinematics` does not apply them).

use super::numbers::numbers;
use super::source::{El, Files};
use crate::error::Result;
pub use crate::model::Equality;

/// One `<key>`: a named configuration in MuJoCo's qpos layout.
#[derive(Clone, Debug, PartialEq)]
pub struct Keyframe {
    /// The key's name (`key_N` for the N-th unnamed key, 0-based).
    pub name: String,
    /// qpos (MuJoCo's `qpos0`, the joints' `ref`, where the key gives none).
    pub qpos: Vec<f64>,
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

/// Every `<key>` of the root; a `qpos` of the wrong length is an error
/// (in check mode reported, with qpos0 in its place).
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
        // In check mode a bad qpos is reported and qpos0 stands in.
        let qpos = match k.attr("qpos") {
            Some(a) => match numbers(files, a, &format!("<key '{name}'>"), 0, usize::MAX) {
                Ok(v) if v.len() == qpos0.len() => v,
                Ok(v) => {
                    files.report(files.error(
                        a.at,
                        format!(
                            "<key '{name}'>: qpos has {} numbers, the model's qpos has {}",
                            v.len(),
                            qpos0.len()
                        ),
                    ))?;
                    qpos0.to_vec()
                }
                Err(e) => {
                    files.report(e)?;
                    qpos0.to_vec()
                }
            },
            None => qpos0.to_vec(),
        };
        out.push(Keyframe { name, qpos });
    }
    Ok(out)
}
