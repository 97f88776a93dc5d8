//! `fwdkin analyze` (not implemented yet).

use crate::common::CmdResult;

/// Arguments of `fwdkin analyze`.
#[derive(clap::Args)]
pub struct Args {
    /// The model: a .toml or .urdf file, or builtin:NAME.
    pub model: Option<String>,
}

/// Runs `fwdkin analyze`.
pub fn run(_args: Args) -> CmdResult {
    Err("'analyze' is not implemented yet".into())
}
