//! URDF, the Unified Robot Description Format.

use crate::error::{Error, Result};
use crate::Model;

/// Loads a URDF file.
pub fn load_file(path: &str) -> Result<Model> {
    let _text = crate::read_text(path)?;
    Err(Error::Unsupported(format!(
        "{path}: URDF is not implemented yet"
    )))
}
