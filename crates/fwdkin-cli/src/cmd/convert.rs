//! `fwdkin convert` (not implemented yet).

use crate::common::CmdResult;

/// Arguments of `fwdkin convert`.
#[derive(clap::Args)]
pub struct Args {
    /// The model: a .toml or .urdf file, or builtin:NAME.
    pub model: Option<String>,
}

/// Runs `fwdkin convert`.
pub fn run(_args: Args) -> CmdResult {
    Err("'convert' is not implemented yet".into())
}
