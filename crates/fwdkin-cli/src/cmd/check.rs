//! `fwdkin check`: not implemented yet.

use crate::common::CmdResult;

/// Arguments of `fwdkin check`.
#[derive(clap::Args)]
pub struct Args {
    /// The file or model.
    pub model: String,
}

/// Runs `fwdkin check`.
pub fn run(_args: Args) -> CmdResult {
    Err("`fwdkin check` is not implemented yet".to_string())
}
