//! `fwdkin xacro FILE [NAME:=VALUE ...]`: the URDF a xacro file expands to,
//! on stdout (no ROS or Python needed).

use crate::common::{self, CmdResult};

/// Arguments of `fwdkin xacro`.
#[derive(clap::Args)]
pub struct Args {
    /// The xacro file (e.g. robot.urdf.xacro).
    pub file: String,
    /// xacro arguments `NAME:=VALUE` (as `xacro` takes them; same as --xacro-arg).
    #[arg(value_name = "NAME:=VALUE")]
    pub args: Vec<String>,
}

/// Runs `fwdkin xacro`.
pub fn run(args: Args) -> CmdResult {
    let mut options = common::load_options().clone();
    for a in &args.args {
        let Some((name, value)) = a.split_once(":=") else {
            return Err(format!("xacro argument '{a}': expected NAME:=VALUE"));
        };
        options
            .xacro_args
            .push((name.to_string(), value.to_string()));
    }
    let expansion =
        fwdkin::frontend::xacro::expand_file(&args.file, &options).map_err(|e| e.to_string())?;
    expansion.warnings.iter().for_each(common::print_diagnostic);
    common::out_str(&expansion.urdf)
}
