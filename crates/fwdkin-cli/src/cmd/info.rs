//! `fwdkin info` (not implemented yet).

use crate::common::CmdResult;

/// Arguments of `fwdkin info`.
#[derive(clap::Args)]
pub struct Args {
    /// The model: a .toml or .urdf file, or builtin:NAME.
    pub model: Option<String>,
}

/// Runs `fwdkin info`.
pub fn run(_args: Args) -> CmdResult {
    Err("'info' is not implemented yet".into())
}
