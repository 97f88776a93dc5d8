//! `fwdkin symbolic`: the closed-form pose of a frame as text, LaTeX or code.

use crate::common::{load_model, CmdResult};
use fwdkin::symbolic::{forward_kinematics_bounded, nested_forward_kinematics, Language, Options};

/// Output formats of `fwdkin symbolic`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// The 4×4 matrix entry by entry (and x = [p; φ] for a planar chain), with a legend.
    Text,
    /// A LaTeX document with the matrix as a bmatrix.
    Latex,
    /// One dependency-free Rust function.
    Rust,
    /// One C function (needs <math.h>).
    C,
    /// A Python module with `def fk(q, **params)`, using only `math`.
    Python,
    /// One JSON object: the entries as text and LaTeX, the symbols they use
    /// (the nested form: its factors and their product order).
    Json,
}

/// Arguments of `fwdkin symbolic`.
#[derive(clap::Args)]
pub struct Args {
    /// The model: a .toml or .urdf file, or builtin:NAME.
    pub model: String,
    /// The frame whose pose to derive [default: `tool`, or the model's one
    /// end-effector frame].
    #[arg(long)]
    pub frame: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// Substitute the model's values for its named parameters (by default they stay symbols).
    #[arg(long)]
    pub subs: bool,
    /// Take constant angles within this of a multiple of π/2 as exact (the
    /// default 1e-12 removes rounding only; 1e-6 turns a URDF's 1.570796325
    /// into π/2, changing the result by up to about that much).
    #[arg(long, value_name = "TOL", default_value_t = 1e-12,
          value_parser = crate::values::snap_tolerance)]
    pub snap_angles: f64,
    /// Give the nested form: the chain as a product of per-joint matrices
    /// (linear in the joints), in any format. Chosen by itself, with a
    /// warning, when the expanded form would exceed FWDKIN_MAX_SYMBOLIC_TERMS terms.
    #[arg(long)]
    pub nested: bool,
    /// Name of the generated function (rust, c, python).
    #[arg(long, default_value = "fk")]
    pub name: String,
}

/// Runs `fwdkin symbolic`.
pub fn run(args: Args) -> CmdResult {
    let model = load_model(&args.model)?;
    let options = Options {
        substitute_params: args.subs,
        right_angle_tolerance: args.snap_angles,
    };
    let frame = match &args.frame {
        Some(f) => f.clone(),
        None => default_frame(&model)?,
    };
    // Checked before the expansion: the library says why a name is refused.
    let language = match args.format {
        Format::Rust => Some(Language::Rust),
        Format::C => Some(Language::C),
        Format::Python => Some(Language::Python),
        _ => None,
    };
    if let Some(lang) = language {
        lang.check_function_name(&args.name)
            .map_err(|e| format!("--name: {e}"))?;
    }
    let nested_out = |why: Option<String>| -> CmdResult {
        let nested =
            nested_forward_kinematics(&model, &frame, &options).map_err(|e| match &why {
                Some(why) => format!("{why}; {e}"),
                None => e.to_string(),
            })?;
        let out = match (args.format, language) {
            (_, Some(lang)) => nested
                .to_code(lang, &args.name)
                .map_err(|e| e.to_string())?,
            (Format::Latex, _) => nested.to_latex(),
            (Format::Json, _) => json(&nested)?,
            _ => fwdkin::escape::terminal_lines(&nested.to_text()),
        };
        if let Some(why) = why {
            crate::common::warn(&format!("{why}; printing the nested form instead"));
        }
        crate::out!("{out}");
        Ok(())
    };
    if args.nested {
        return nested_out(None);
    }
    let max_terms = crate::limits::SYMBOLIC_TERMS.max()? as usize;
    let fk = match forward_kinematics_bounded(&model, &frame, &options, max_terms) {
        Ok(fk) => fk,
        // Too large to expand: the nested form, said so on stderr.
        Err(e @ fwdkin::Error::ClosedFormTooLarge { .. }) => {
            let why = e.to_string();
            let why = why.split("; use the nested form").next().unwrap_or(&why);
            return nested_out(Some(format!(
                "{why} (set {} to raise the bound)",
                crate::limits::SYMBOLIC_TERMS.env
            )));
        }
        // The library names its option; the CLI's error path names its flag.
        Err(e) => return Err(e.to_string()),
    };
    let out = match args.format {
        // Text is for a terminal: no control character of a name reaches it.
        Format::Text => fwdkin::escape::terminal_lines(&fk.to_text()),
        Format::Latex => fk.to_latex(),
        Format::Rust => fk
            .to_code(Language::Rust, &args.name)
            .map_err(|e| e.to_string())?,
        Format::C => fk
            .to_code(Language::C, &args.name)
            .map_err(|e| e.to_string())?,
        Format::Python => fk
            .to_code(Language::Python, &args.name)
            .map_err(|e| e.to_string())?,
        Format::Json => json(&fk)?,
    };
    crate::out!("{out}");
    Ok(())
}

/// `tool`, else the model's only end-effector frame.
fn default_frame(model: &fwdkin::Model) -> Result<String, String> {
    let ee: Vec<String> = model
        .end_effector_frames()
        .into_iter()
        .map(|f| model.frames()[f.index()].name.clone())
        .collect();
    match ee.as_slice() {
        [one] => Ok(one.clone()),
        [] => Err("the model has no end-effector frame; choose one with --frame".into()),
        several => Err(format!(
            "the model has several end-effector frames ({}); choose one with --frame",
            several.join(", ")
        )),
    }
}

/// `--format json`: the library's serde shape (`fwdkin::symbolic`'s
/// `Serialize` impls), one object and a newline.
fn json(value: &impl serde::Serialize) -> Result<String, String> {
    serde_json::to_string(value)
        .map(|s| s + "\n")
        .map_err(|e| format!("cannot write the JSON: {e}"))
}
