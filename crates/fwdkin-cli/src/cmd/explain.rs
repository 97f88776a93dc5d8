//! `fwdkin explain`: not implemented yet.

use crate::common::CmdResult;

/// Arguments of `fwdkin explain`.
#[derive(clap::Args)]
pub struct Args {
    /// The file or model.
    pub model: String,
}

/// Runs `fwdkin explain`.
pub fn run(_args: Args) -> CmdResult {
    Err("`fwdkin explain` is not implemented yet".to_string())
}
