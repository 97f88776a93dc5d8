//! `fwdkin bench` (not implemented yet).

use crate::common::CmdResult;

/// Arguments of `fwdkin bench`.
#[derive(clap::Args)]
pub struct Args {
    /// The model: a .toml or .urdf file, or builtin:NAME.
    pub model: Option<String>,
}

/// Runs `fwdkin bench`.
pub fn run(_args: Args) -> CmdResult {
    Err("'bench' is not implemented yet".into())
}
