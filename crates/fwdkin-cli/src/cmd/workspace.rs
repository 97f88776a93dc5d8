//! `fwdkin workspace` (not implemented yet).

use crate::common::CmdResult;

/// Arguments of `fwdkin workspace`.
#[derive(clap::Args)]
pub struct Args {
    /// The model: a .toml or .urdf file, or builtin:NAME.
    pub model: Option<String>,
}

/// Runs `fwdkin workspace`.
pub fn run(_args: Args) -> CmdResult {
    Err("'workspace' is not implemented yet".into())
}
