//! `fwdkin xacro`: not implemented yet.

use crate::common::CmdResult;

/// Arguments of `fwdkin xacro`.
#[derive(clap::Args)]
pub struct Args {
    /// The file or model.
    pub model: String,
}

/// Runs `fwdkin xacro`.
pub fn run(_args: Args) -> CmdResult {
    Err("`fwdkin xacro` is not implemented yet".to_string())
}
