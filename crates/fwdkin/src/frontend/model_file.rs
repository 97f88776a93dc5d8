//! The TOML model file (`[dh]`, `[mdh]`, `[poe]`, `[screw]`, `ets = "..."`, `urdf = "..."`).

use crate::error::{Error, Result};
use crate::Model;

/// Loads a TOML model file.
pub fn load_file(path: &str) -> Result<Model> {
    let _text = crate::read_text(path)?;
    Err(Error::Unsupported(format!(
        "{path}: TOML model files are not implemented yet"
    )))
}
