//! `fwdkin fk` (not implemented yet).

use crate::common::CmdResult;

/// Arguments of `fwdkin fk`.
#[derive(clap::Args)]
pub struct Args {
    /// The model: a .toml or .urdf file, or builtin:NAME.
    pub model: Option<String>,
}

/// Runs `fwdkin fk`.
pub fn run(_args: Args) -> CmdResult {
    Err("'fk' is not implemented yet".into())
}
