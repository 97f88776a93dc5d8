//! `fwdkin check FILE...`: every problem of URDF, xacro, MJCF and model
//! files in one run, errors and warnings apart, each with file:line:column;
//! exit status 1 when any file has an error.

use crate::common::{self, CmdResult, Format};
use fwdkin::frontend::urdf::check::{Problem, Severity};
use fwdkin::FileFormat;
use serde_json::json;

/// Arguments of `fwdkin check`.
#[derive(clap::Args)]
pub struct Args {
    /// The files (URDF, xacro, MJCF, .toml) or builtin:NAME.
    #[arg(required = true, value_name = "FILE")]
    pub files: Vec<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
}

/// The problems of one file (or model spec).
fn problems(spec: &str) -> Vec<Problem> {
    let options = common::load_options();
    if spec.starts_with("builtin:") {
        return match fwdkin::load_with_options(spec, options) {
            Ok(model) => model
                .diagnostics()
                .iter()
                .map(Problem::from_diagnostic)
                .collect(),
            Err(e) => vec![Problem::from_error(e)],
        };
    }
    match fwdkin::detect_format(spec) {
        FileFormat::Urdf => match std::fs::read(spec) {
            Ok(bytes) => match String::from_utf8(bytes) {
                Ok(text) => fwdkin::frontend::urdf::check::check_str(&text, Some(spec)),
                // The loader names the offending byte.
                Err(_) => load_problems(spec),
            },
            Err(_) => load_problems(spec),
        },
        FileFormat::Xacro => fwdkin::frontend::xacro::check_file(spec, options),
        FileFormat::Toml => fwdkin::frontend::model_file::check_file(spec),
        FileFormat::Mjcf => fwdkin::frontend::mjcf::check_file(spec),
    }
}

fn load_problems(spec: &str) -> Vec<Problem> {
    match fwdkin::load_with_options(spec, common::load_options()) {
        Ok(model) => model
            .diagnostics()
            .iter()
            .map(Problem::from_diagnostic)
            .collect(),
        Err(e) => vec![Problem::from_error(e)],
    }
}

fn count(p: &[Problem], s: Severity) -> usize {
    p.iter().filter(|p| p.severity == s).count()
}

/// Runs `fwdkin check`.
pub fn run(args: Args) -> CmdResult {
    let mut out = String::new();
    let mut total_errors = 0;
    let mut reports = Vec::new();
    for spec in &args.files {
        let problems = problems(spec);
        let (errors, warnings) = (
            count(&problems, Severity::Error),
            count(&problems, Severity::Warning),
        );
        total_errors += errors;
        match args.format {
            Format::Text => {
                // Errors first, then warnings.
                for p in problems.iter().filter(|p| p.severity == Severity::Error) {
                    out.push_str(&format!("{p}\n"));
                }
                for p in problems.iter().filter(|p| p.severity == Severity::Warning) {
                    out.push_str(&format!("{p}\n"));
                }
                out.push_str(&format!(
                    "{spec}: {}, {}\n",
                    plural(errors, "error"),
                    plural(warnings, "warning")
                ));
            }
            Format::Json => {
                let list = |s: Severity| -> Vec<serde_json::Value> {
                    problems
                        .iter()
                        .filter(|p| p.severity == s)
                        .map(|p| {
                            json!({
                                "file": p.location.as_ref().and_then(|l| l.file.clone()),
                                "line": p.location.as_ref().map(|l| l.line),
                                "column": p.location.as_ref().map(|l| l.column),
                                "message": p.message,
                            })
                        })
                        .collect()
                };
                reports.push(json!({
                    "file": spec,
                    "ok": errors == 0,
                    "errors": list(Severity::Error),
                    "warnings": list(Severity::Warning),
                }));
            }
        }
    }
    if args.format == Format::Json {
        let doc = json!({ "ok": total_errors == 0, "files": reports });
        out = format!(
            "{}\n",
            serde_json::to_string_pretty(&doc).map_err(|e| e.to_string())?
        );
    }
    common::out_str(&out)?;
    if total_errors > 0 {
        return Err(format!(
            "{} in {}",
            plural(total_errors, "error"),
            plural(args.files.len(), "file")
        ));
    }
    Ok(())
}

fn plural(n: usize, what: &str) -> String {
    format!("{n} {what}{}", if n == 1 { "" } else { "s" })
}
