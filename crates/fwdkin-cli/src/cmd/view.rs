//! `fwdkin view`: not implemented yet.

use crate::common::CmdResult;

/// Arguments of `fwdkin view`.
#[derive(clap::Args)]
pub struct Args {
    /// The file or model.
    pub model: String,
}

/// Runs `fwdkin view`.
pub fn run(_args: Args) -> CmdResult {
    Err("`fwdkin view` is not implemented yet".to_string())
}
