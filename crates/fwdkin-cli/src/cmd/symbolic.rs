//! `fwdkin symbolic` (not implemented yet).

use crate::common::CmdResult;

/// Arguments of `fwdkin symbolic`.
#[derive(clap::Args)]
pub struct Args {
    /// The model: a .toml or .urdf file, or builtin:NAME.
    pub model: Option<String>,
}

/// Runs `fwdkin symbolic`.
pub fn run(_args: Args) -> CmdResult {
    Err("'symbolic' is not implemented yet".into())
}
