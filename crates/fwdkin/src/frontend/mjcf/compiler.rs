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
/// In check mode a bad attribute is reported and the setting keeps its previous value.
pub(super) fn read(files: &Files, root: &El) -> Result<Compiler> {
    let mut c = Compiler::default();
    let mut assetdir = None;
    for el in root.children_named("compiler") {
        for a in &el.attrs {
            match a.name.as_str() {
                "angle" => {
                    // In check mode a bad value is reported and the
                    // setting keeps its value so far.
                    match a.value.trim() {
                        "degree" => c.angle_to_rad = std::f64::consts::PI / 180.0,
                        "radian" => c.angle_to_rad = 1.0,
                        v => files.report(files.error(
                            a.at,
                            format!("<compiler> angle: '{v}' is neither 'degree' nor 'radian'"),
                        ))?,
                    }
                }
                "eulerseq" => {
                    let v = a.value.trim().as_bytes();
                    match v {
                        [x, y, z] if v.iter().all(|b| b"xyzXYZ".contains(b)) => {
                            c.eulerseq = [*x, *y, *z]
                        }
                        _ => files.report(files.error(
                            a.at,
                            format!(
                                "<compiler> eulerseq: '{}' is not three of x, y, z, X, Y, Z",
                                a.value
                            ),
                        ))?,
                    }
                }
                "autolimits" => match boolean(files, a, "<compiler>") {
                    Ok(b) => c.autolimits = b,
                    Err(e) => files.report(e)?,
                },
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
