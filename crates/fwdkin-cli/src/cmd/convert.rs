//! `fwdkin convert MODEL --to TARGET`: the model written in another
//! description, on stdout: the whole model as URDF, or one serial chain of it
//! as a standard or modified DH table, a POE model or an ETS string (a TOML
//! model file that fwdkin loads back, or text for people).

use crate::common::{self, CmdResult};
use fwdkin::derive::DeriveOptions;
use fwdkin::export::convert::{convert, Output, Target};

/// The description to write (`--to`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum To {
    /// URDF: every named frame a link, joints with their names, types, axes, limits and mimics.
    Urdf,
    /// Standard DH table (Spong, Siciliano), derived from the joint axes.
    Dh,
    /// Modified DH table (Craig), derived from the joint axes.
    Mdh,
    /// Product of exponentials: h_i and p_{i-1,i} in base orientation.
    Poe,
    /// Elementary transform string with numeric constants.
    Ets,
    /// MuJoCo MJCF: bodies per link, joints with anchors, axes and limits, sites, mimics as equalities.
    Mjcf,
}

/// Output format (`--format`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ConvertFormat {
    /// A TOML model file that fwdkin loads back.
    Toml,
    /// Aligned text (the DH table with its base and tool transforms).
    Text,
    /// One JSON object for scripts: the file (`"file"`, what `--format toml`,
    /// or `--to urdf|mjcf`, writes), the warnings, and for a DH table its rows.
    Json,
}

/// Arguments of `fwdkin convert`.
#[derive(clap::Args)]
pub struct Args {
    /// The model: a .toml or .urdf file, or builtin:NAME.
    pub model: String,
    /// The description to write.
    #[arg(long, value_enum)]
    pub to: To,
    /// The chain's end frame for dh, mdh, poe and ets (a link of a URDF tree;
    /// default: `tool`, or the one leaf link reached through a moving joint).
    #[arg(long)]
    pub frame: Option<String>,
    /// Output format (default: toml for dh, mdh, poe and ets; --to urdf and
    /// mjcf take only json).
    #[arg(long, value_enum)]
    pub format: Option<ConvertFormat>,
    /// Axes closer than this to parallel or to meeting count as such.
    #[arg(long, default_value_t = 1e-9, allow_hyphen_values = true,
          value_parser = crate::values::non_negative)]
    pub tolerance: f64,
}

/// Runs `fwdkin convert`.
pub fn run(args: Args) -> CmdResult {
    let target = match args.to {
        To::Urdf | To::Mjcf => return whole_model(&args),
        To::Dh => Target::Dh,
        To::Mdh => Target::Mdh,
        To::Poe => Target::Poe,
        To::Ets => Target::Ets,
    };
    let model = common::load_model(&args.model)?;
    let options = DeriveOptions {
        tolerance: args.tolerance,
    };
    let output = match args.format.unwrap_or(ConvertFormat::Toml) {
        ConvertFormat::Toml => Output::Toml,
        ConvertFormat::Text => Output::Text,
        ConvertFormat::Json => return chain_json(&args, &model, target, &options),
    };
    let written = convert(&model, target, args.frame.as_deref(), output, &options)
        .map_err(|e| e.to_string())?;
    written
        .diagnostics
        .iter()
        .for_each(common::print_diagnostic);
    common::out_str(&written.text)
}

/// `--to urdf` and `--to mjcf`: the whole model (both hold trees, so no chain is picked).
fn whole_model(args: &Args) -> CmdResult {
    let format = if args.to == To::Mjcf { "MJCF" } else { "URDF" };
    let json = args.format == Some(ConvertFormat::Json);
    if args.frame.is_some() || (args.format.is_some() && !json) {
        return Err(format!(
            // (--format json is taken too; the message is pinned by tests/convert_urdf.rs)
            "--frame and --format apply to --to dh, mdh, poe and ets; \
             --to {} writes the whole model as {format}",
            format.to_ascii_lowercase()
        ));
    }
    let model = common::load_model(&args.model)?;
    let written = if args.to == To::Mjcf {
        fwdkin::export::mjcf::to_mjcf(&model).map(|text| fwdkin::export::Written {
            text,
            diagnostics: Vec::new(),
        })
    } else {
        fwdkin::export::urdf::to_urdf(&model)
    };
    let fwdkin::export::Written { text, diagnostics } = written.map_err(|e| e.to_string())?;
    // JSON lists the messages (an export's diagnostics have no location).
    let warnings: Vec<&str> = diagnostics.iter().map(|d| d.message.as_str()).collect();
    if json {
        let to = format.to_ascii_lowercase();
        let out = serde_json::json!({"model": model.name(), "to": to, "file": text, "warnings": warnings});
        return common::out_str(&format!("{out}\n"));
    }
    diagnostics.iter().for_each(common::print_diagnostic);
    common::out_str(&text)
}

/// `--format json` for a serial chain: `{"model", "to", "frame", "file" (the
/// TOML model file), "text" (the aligned text form), "warnings"}`, plus
/// `"joints"` (the rows) for a DH table.
fn chain_json(
    args: &Args,
    model: &fwdkin::Model,
    target: Target,
    options: &DeriveOptions,
) -> CmdResult {
    use serde_json::{json, Value};
    let frame = args.frame.as_deref();
    let written =
        convert(model, target, frame, Output::Toml, options).map_err(|e| e.to_string())?;
    let (file, diagnostics) = (written.text, written.diagnostics);
    let warnings: Vec<&str> = diagnostics.iter().map(|d| d.message.as_str()).collect();
    let text = convert(model, target, frame, Output::Text, options)
        .map_err(|e| e.to_string())?
        .text;
    diagnostics.iter().for_each(common::print_diagnostic);
    let chain = fwdkin::derive::SerialChain::extract(model, frame).map_err(|e| e.to_string())?;
    let to = match target {
        Target::Dh => "dh",
        Target::Mdh => "mdh",
        Target::Poe => "poe",
        Target::Ets => "ets",
    };
    let mut out = json!({
        "model": model.name(),
        "to": to,
        "frame": chain.end,
        "file": file,
        "text": text,
        "warnings": warnings,
    });
    if let Target::Dh | Target::Mdh = target {
        let convention = if target == Target::Dh {
            fwdkin::frontend::dh::Convention::Standard
        } else {
            fwdkin::frontend::dh::Convention::Modified
        };
        let derived = chain.dh(convention, options).map_err(|e| e.to_string())?;
        let number = |e: &fwdkin::expr::Expr| e.as_number().map_or(Value::Null, |x| json!(x));
        let rows: Vec<Value> = derived
            .table
            .rows
            .iter()
            .map(|r| {
                json!({
                    "name": r.name,
                    "type": r.joint_type.name(),
                    "theta": number(&r.theta),
                    "d": number(&r.d),
                    "a": number(&r.a),
                    "alpha": number(&r.alpha),
                    "offset": r.offset,
                    "flip": r.flip,
                    "limits": r.limits.map(|l| [l.lower, l.upper]),
                })
            })
            .collect();
        out["joints"] = json!(rows);
    }
    common::out_str(&format!("{out}\n"))
}
