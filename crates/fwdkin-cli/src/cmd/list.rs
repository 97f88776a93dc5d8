//! `fwdkin list` (not implemented yet).

use crate::common::CmdResult;

/// Arguments of `fwdkin list`.
#[derive(clap::Args)]
pub struct Args {
    /// The model: a .toml or .urdf file, or builtin:NAME.
    pub model: Option<String>,
}

/// Runs `fwdkin list`.
pub fn run(_args: Args) -> CmdResult {
    Err("'list' is not implemented yet".into())
}
