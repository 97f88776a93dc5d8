//! xacro: ROS's XML macro language, expanded into URDF.
//!
//! Not implemented yet: a `*.xacro` file is refused with a message saying so.

use crate::error::{Error, Result};
use crate::{LoadOptions, Model};

/// Loads a xacro file (expanded into URDF); returns the model and the warnings.
pub fn load_file_with_options(path: &str, _options: &LoadOptions) -> Result<(Model, Vec<String>)> {
    Err(Error::Unsupported(format!(
        "{path}: xacro files are not supported yet; expand it first \
         (`xacro robot.urdf.xacro > robot.urdf`) and load the result"
    )))
}
