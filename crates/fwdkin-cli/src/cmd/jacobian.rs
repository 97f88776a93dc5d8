//! `fwdkin jacobian` (not implemented yet).

use crate::common::CmdResult;

/// Arguments of `fwdkin jacobian`.
#[derive(clap::Args)]
pub struct Args {
    /// The model: a .toml or .urdf file, or builtin:NAME.
    pub model: Option<String>,
}

/// Runs `fwdkin jacobian`.
pub fn run(_args: Args) -> CmdResult {
    Err("'jacobian' is not implemented yet".into())
}
