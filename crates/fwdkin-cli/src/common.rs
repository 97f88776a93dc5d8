//! Shared by the subcommands: loading models, reading joint values, printing.

/// A command's result: `Err` holds the one-line message printed on stderr.
pub type CmdResult = Result<(), String>;

/// Loads `MODEL` (a `.toml` or `.urdf` path, or `builtin:NAME`).
#[allow(dead_code)] // used as the subcommands land
pub fn load_model(spec: &str) -> Result<fwdkin::Model, String> {
    fwdkin::load(spec).map_err(|e| e.to_string())
}
