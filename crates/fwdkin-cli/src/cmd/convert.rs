//! `fwdkin convert MODEL --to TARGET`: the model written in another
//! description, on stdout. `urdf` for now; the DH-derivation work adds `dh`,
//! `mdh`, `poe` and `ets`.

use crate::common::{self, CmdResult};
use std::io::Write;

/// The description to write (`--to`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum To {
    /// URDF: every named frame a link, joints with their names, types, axes, limits and mimics.
    Urdf,
    /// Standard DH table (not implemented yet).
    Dh,
    /// Modified DH table (not implemented yet).
    Mdh,
    /// Product of exponentials (not implemented yet).
    Poe,
    /// Elementary transform string (not implemented yet).
    Ets,
}

/// Arguments of `fwdkin convert`.
#[derive(clap::Args)]
pub struct Args {
    /// The model: a .toml or .urdf file, or builtin:NAME.
    pub model: String,
    /// The description to write.
    #[arg(long, value_enum)]
    pub to: To,
}

/// Runs `fwdkin convert`.
pub fn run(args: Args) -> CmdResult {
    let model = common::load_model(&args.model)?;
    let text = match args.to {
        To::Urdf => fwdkin::export::urdf::to_urdf(&model).map_err(|e| e.to_string())?,
        other => {
            let name = format!("{other:?}").to_lowercase();
            return Err(format!("convert --to {name}: not implemented yet"));
        }
    };
    std::io::stdout()
        .lock()
        .write_all(text.as_bytes())
        .map_err(common::write_error)
}
