//! The `fwdkin` command: forward kinematics of robot manipulators from the shell.
//!
//! Every subcommand lives in its own module under `cmd/`; they share model
//! loading, joint-value parsing and output helpers from `common`.

mod cmd;
mod common;
mod limits;
mod render;
mod values;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// fwdkin: forward kinematics of robot manipulators.
#[derive(Parser)]
#[command(name = "fwdkin", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// A folder to search for ROS packages (`package://PKG/...`, xacro's
    /// `$(find PKG)`), before ROS_PACKAGE_PATH and AMENT_PREFIX_PATH; repeatable.
    #[arg(long = "package-path", global = true, value_name = "DIR")]
    package_path: Vec<std::path::PathBuf>,
    /// A xacro argument, `NAME:=VALUE`, for `*.xacro` models; repeatable.
    #[arg(long = "xacro-arg", global = true, value_name = "NAME:=VALUE", value_parser = parse_xacro_arg)]
    xacro_arg: Vec<(String, String)>,
}

/// `NAME:=VALUE` as xacro writes its arguments.
fn parse_xacro_arg(s: &str) -> Result<(String, String), String> {
    match s.split_once(":=") {
        Some((name, value)) if !name.is_empty() => Ok((name.to_string(), value.to_string())),
        _ => Err(format!("'{s}' is not NAME:=VALUE")),
    }
}

#[derive(Subcommand)]
enum Command {
    /// Pose of the end effector or of chosen frames for joint values q.
    Fk(cmd::fk::Args),
    /// Joints, frames and tree of a model.
    Info(cmd::info::Args),
    /// The built-in models.
    List(cmd::list::Args),
    /// Geometric (or analytical) Jacobian of a frame.
    Jacobian(cmd::jacobian::Args),
    /// Degrees of mobility, task DOF, redundancy and Jacobian rank.
    Analyze(cmd::analyze::Args),
    /// Sample, measure and draw the reachable workspace.
    Workspace(cmd::workspace::Args),
    /// Draw the robot at a configuration.
    Plot(cmd::plot::Args),
    /// What FK costs for a model on this machine.
    Bench(cmd::bench::Args),
    /// Closed-form symbolic FK as text, LaTeX or generated code.
    Symbolic(cmd::symbolic::Args),
    /// Convert a model to DH, modified DH, POE, ETS or URDF.
    Convert(cmd::convert::Args),
    /// The FK derivation step by step; check a student's expressions.
    Explain(cmd::explain::Args),
    /// Validate URDF, xacro, MJCF and model files, listing every problem.
    Check(cmd::check::Args),
    /// Expand a xacro file and print the URDF.
    Xacro(cmd::xacro::Args),
    /// View the robot in the browser, with joint sliders and live poses.
    View(cmd::view::Args),
}

/// The command line, with `--version` naming the instruction-set path this
/// CPU runs the batch loops on (`fwdkin 0.1.0 (x86-64-v3)`), so a benchmark
/// figure can be told apart from one of another path.
fn parse_command_line() -> Result<Cli, clap::Error> {
    use clap::{CommandFactory, FromArgMatches};
    // clap takes a `&'static str` here: one short string, leaked once per run.
    let version: &'static str =
        Box::leak(format!("{} ({})", env!("CARGO_PKG_VERSION"), fwdkin::isa()).into_boxed_str());
    let matches = Cli::command().version(version).try_get_matches()?;
    Cli::from_arg_matches(&matches)
}

fn main() -> ExitCode {
    let cli = match parse_command_line() {
        Ok(cli) => cli,
        Err(e) => return usage_error(e),
    };
    common::set_load_options(fwdkin::LoadOptions {
        xacro_args: cli.xacro_arg,
        package_paths: cli.package_path,
    });
    let result = match cli.command {
        Command::Fk(a) => cmd::fk::run(a),
        Command::Info(a) => cmd::info::run(a),
        Command::List(a) => cmd::list::run(a),
        Command::Jacobian(a) => cmd::jacobian::run(a),
        Command::Analyze(a) => cmd::analyze::run(a),
        Command::Workspace(a) => cmd::workspace::run(a),
        Command::Plot(a) => cmd::plot::run(a),
        Command::Bench(a) => cmd::bench::run(a),
        Command::Symbolic(a) => cmd::symbolic::run(a),
        Command::Convert(a) => cmd::convert::run(a),
        Command::Explain(a) => cmd::explain::run(a),
        Command::Check(a) => cmd::check::run(a),
        Command::Xacro(a) => cmd::xacro::run(a),
        Command::View(a) => cmd::view::run(a),
    };
    // Whatever is still buffered is written now, checked: `> /dev/full` fails here.
    let result = result.and_then(|()| common::finish_stdout());
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            let interrupted = limits::interrupted();
            // One line, whatever the error says, with no control character
            // from a hostile name reaching the terminal.
            let line = common::in_cli_words(&e).replace('\n', " ");
            eprintln!("fwdkin: error: {}", fwdkin::escape::terminal_text(&line));
            // 128 + SIGINT, as a shell reports a command Ctrl-C stopped.
            if interrupted {
                ExitCode::from(130)
            } else {
                ExitCode::FAILURE
            }
        }
    }
}

/// A command-line error from clap as the one-line `fwdkin: error: ...` every
/// error gets (help, version and the help shown for a bare `fwdkin` print as clap does).
fn usage_error(e: clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    if !e.use_stderr() || e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
        e.exit();
    }
    let text = e.to_string();
    let line: Vec<&str> = text
        .lines()
        .map(str::trim)
        .filter(|l| {
            !l.is_empty() && !l.starts_with("Usage:") && !l.starts_with("For more information")
        })
        .collect();
    let line = line.join(" ");
    eprintln!(
        "fwdkin: error: {}",
        line.strip_prefix("error: ").unwrap_or(&line)
    );
    ExitCode::from(2)
}
