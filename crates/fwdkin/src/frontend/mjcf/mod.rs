//! MJCF: MuJoCo's XML model format.
//!
//! Not implemented yet: a file whose root element is `<mujoco>` is refused
//! with a message saying so.

use crate::error::{Error, Result};
use crate::Model;

/// Loads an MJCF file; returns the model and the warnings.
pub fn load_file_with_warnings(path: &str) -> Result<(Model, Vec<String>)> {
    Err(Error::Unsupported(format!(
        "{path}: MuJoCo MJCF models (<mujoco>) are not supported yet"
    )))
}
