//! `fwdkin plot` (not implemented yet).

use crate::common::CmdResult;

/// Arguments of `fwdkin plot`.
#[derive(clap::Args)]
pub struct Args {
    /// The model: a .toml or .urdf file, or builtin:NAME.
    pub model: Option<String>,
}

/// Runs `fwdkin plot`.
pub fn run(_args: Args) -> CmdResult {
    Err("'plot' is not implemented yet".into())
}
