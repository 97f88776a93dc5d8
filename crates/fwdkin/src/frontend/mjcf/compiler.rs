//! `<compiler>`: the settings that change how numbers are read.

use super::numbers::boolean;
use super::source::{El, Files};
use crate::error::Result;

/// The compiler settings that decide kinematics (MuJoCo's defaults).
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Compiler {
    /// `angle="degree"` (MuJoCo's default) or `"radian"`: the factor that
    /// turns angles as written (euler, axisangle, hinge range and ref) into radians.
    pub angle_to_rad: f64,
    /// `eulerseq`, three of `xyzXYZ`; lower case rotates about the moving
    /// axes (intrinsic), upper case about the fixed ones (extrinsic).
    pub eulerseq: [u8; 3],
    /// `autolimits` (default true): a joint with `range` and `limited="auto"` is limited.
    pub autolimits: bool,
    /// `meshdir` (else `assetdir`), relative to the main file.
    pub meshdir: Option<String>,
}

impl Default for Compiler {
    fn default() -> Self {
        Compiler {
            angle_to_rad: std::f64::consts::PI / 180.0,
            eulerseq: *b"xyz",
            autolimits: true,
            meshdir: None,
        }
    }
}

/// Reads every `<compiler>` child of the root (later ones override earlier attributes, as in MuJoCo).
pub(super) fn read(files: &Files, root: &El) -> Result<Compiler> {
    let mut c = Compiler::default();
    let mut assetdir = None;
    for el in root.children_named("compiler") {
        for a in &el.attrs {
            match a.name.as_str() {
                "angle" => {
                    c.angle_to_rad = match a.value.trim() {
                        "degree" => std::f64::consts::PI / 180.0,
                        "radian" => 1.0,
                        v => {
                            return Err(files.error(
                                a.at,
                                format!("<compiler> angle: '{v}' is neither 'degree' nor 'radian'"),
                            ))
                        }
                    }
                }
                "eulerseq" => {
                    let v = a.value.trim().as_bytes();
                    if v.len() != 3 || !v.iter().all(|b| b"xyzXYZ".contains(b)) {
                        return Err(files.error(
                            a.at,
                            format!(
                                "<compiler> eulerseq: '{}' is not three of x, y, z, X, Y, Z",
                                a.value
                            ),
                        ));
                    }
                    c.eulerseq = [v[0], v[1], v[2]];
                }
                "autolimits" => c.autolimits = boolean(files, a, "<compiler>")?,
                "meshdir" => c.meshdir = Some(a.value.clone()),
                "assetdir" => assetdir = Some(a.value.clone()),
                _ => {}
            }
        }
    }
    if c.meshdir.is_none() {
        c.meshdir = assetdir;
    }
    Ok(c)
}
