//! `fwdkin explain`: the forward kinematics derivation step by step (text,
//! LaTeX, Markdown, HTML), and `--check` for a student's own expressions.

use crate::common::{self, load_model, CmdResult};
use fwdkin::explain::{self, Check, Comparison, Verdict};
use serde_json::{json, Value};

/// Output formats of `fwdkin explain`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// For the terminal: Unicode subscripts, aligned matrices.
    Text,
    /// A LaTeX document (pdflatex).
    Latex,
    /// Markdown with $…$ math.
    Markdown,
    /// A self-contained HTML page (MathML, no scripts).
    Html,
    /// JSON (with --check, for graders).
    Json,
}

/// Arguments of `fwdkin explain`.
#[derive(clap::Args)]
pub struct Args {
    /// The model: a .toml, .urdf, xacro or MJCF file, or builtin:NAME.
    pub model: String,
    /// The frame whose pose to derive [default: `tool`, or the model's one
    /// end-effector frame].
    #[arg(long)]
    pub frame: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// Joint values at which every step also shows its numbers:
    /// comma-separated in the model's joint order, or a JSON object by name.
    #[arg(long, allow_hyphen_values = true, value_name = "VALUES")]
    pub q: Option<String>,
    /// Angles of --q (and of reported configurations) in degrees.
    #[arg(long)]
    pub deg: bool,
    /// Substitute the model's values for its named parameters.
    #[arg(long)]
    pub subs: bool,
    /// Check an answer: 'ENTRY = EXPRESSION' with ENTRY one of r11…r33, px,
    /// py, pz (or x, y, phi of a planar chain), in the output's notation
    /// (c1, s12, c123, cos(...), sin(...), θ1 or q1, parameter names, pi,
    /// sqrt, ^). Repeatable; exit status 0 when all are equal, 1 otherwise.
    #[arg(long, value_name = "ENTRY = EXPRESSION")]
    pub check: Vec<String>,
    /// Take constant angles within this of a multiple of π/2 as exact.
    #[arg(long, value_name = "TOL", default_value_t = 1e-12,
          value_parser = crate::values::snap_tolerance)]
    pub snap_angles: f64,
    /// An entry with more terms than this is not shown in a matrix grid: long
    /// products go through named intermediate transforms (T_03, T_36).
    #[arg(long, value_name = "N", default_value_t = 4, value_parser = crate::values::at_least_one)]
    pub max_terms: usize,
    /// The notation of the derivation: auto (the one the model was written
    /// in), dh, mdh, poe, screw (Lynch & Park's space form; the body form
    /// for a body-form model), screw-space, screw-body, general.
    #[arg(long, default_value = "auto")]
    pub notation: String,
}

/// Writes the command's output through the CLI's one checked path.
fn emit(text: &str) -> CmdResult {
    common::out_str(text)
}

/// Runs `fwdkin explain`.
pub fn run(args: Args) -> CmdResult {
    let model = load_model(&args.model)?;
    let frame = match &args.frame {
        Some(f) => f.clone(),
        None => fwdkin::derive::default_end(&model).map_err(|e| e.to_string())?,
    };
    let symbolic = fwdkin::symbolic::Options {
        substitute_params: args.subs,
        right_angle_tolerance: args.snap_angles,
    };
    if !args.check.is_empty() {
        return run_checks(&args, &model, &frame, &symbolic);
    }
    let q = match &args.q {
        Some(text) => {
            let user = common::parse_q(&model, text).map_err(|e| format!("--q: {e}"))?;
            let q = common::to_si(&model, &user, args.deg);
            model.check_q(&q).map_err(|e| format!("--q: {e}"))?;
            Some(q)
        }
        None => None,
    };
    let options = explain::Options {
        symbolic,
        q,
        max_terms: args.max_terms.max(1),
        notation: notation(&args, &model)?,
    };
    let ex = explain::explain(&model, &frame, &options).map_err(|e| e.to_string())?;
    let format = match args.format {
        Format::Text => explain::Format::Text,
        Format::Latex => explain::Format::Latex,
        Format::Markdown => explain::Format::Markdown,
        Format::Html => explain::Format::Html,
        Format::Json => {
            return Err(
                "--format json is for --check; the derivation is text, latex, markdown or html"
                    .into(),
            )
        }
    };
    emit(&ex.render(format))
}

/// The notation asked for; `auto` takes the screw form for a `[screw]` model
/// file, whose space form the compiled model cannot tell from POE.
fn notation(args: &Args, model: &fwdkin::Model) -> Result<Option<explain::Notation>, String> {
    let body = explain::Notation::ScrewBody;
    let choice =
        explain::Notation::parse(&args.notation).map_err(|e| format!("--notation: {e}"))?;
    Ok(match (args.notation.as_str(), choice) {
        ("screw", _) if explain::looks_like_body_form(model, &frame_of(args, model)) => Some(body),
        ("auto", None) if is_screw_file(&args.model) => {
            match explain::looks_like_body_form(model, &frame_of(args, model)) {
                true => Some(body),
                false => Some(explain::Notation::Screw),
            }
        }
        (_, c) => c,
    })
}

fn frame_of(args: &Args, model: &fwdkin::Model) -> String {
    args.frame
        .clone()
        .or_else(|| fwdkin::derive::default_end(model).ok())
        .unwrap_or_else(|| "tool".into())
}

/// Whether `path` is a TOML model file with a `[screw]` table.
fn is_screw_file(path: &str) -> bool {
    path.ends_with(".toml")
        && std::fs::read_to_string(path).is_ok_and(|text| {
            text.lines().any(|l| {
                let l = l.split('#').next().unwrap_or("").trim();
                l == "[screw]" || l.starts_with("screw =") || l.starts_with("screw=")
            })
        })
}

fn q_user(model: &fwdkin::Model, q: &[f64], deg: bool) -> Vec<f64> {
    model
        .variables()
        .iter()
        .zip(q)
        // Degrees to 6 decimals: -4.068°, not -4.068000000000001°.
        .map(|(v, x)| {
            if deg && v.angular {
                (x.to_degrees() * 1e6).round() / 1e6
            } else {
                *x
            }
        })
        .collect()
}

fn check_json(model: &fwdkin::Model, c: &Check, deg: bool) -> Value {
    let comparison = match c.comparison {
        Comparison::Exact => json!("exact"),
        Comparison::Numeric { samples } => {
            json!(format!("numeric ({samples} random configurations)"))
        }
    };
    let mut o = json!({
        "entry": c.entry,
        "answer": c.answer,
        "model": c.model,
        "comparison": comparison,
    });
    match &c.verdict {
        Verdict::Equal => o["equal"] = json!(true),
        Verdict::Differs {
            q,
            expected,
            got,
            difference,
        } => {
            o["equal"] = json!(false);
            o["q"] = common::q_json(model, &q_user(model, q, deg));
            o["expected"] = json!(expected);
            o["got"] = json!(got);
            o["hint"] = difference.as_ref().map_or(Value::Null, |d| json!(d.hint()));
        }
    }
    o
}

fn check_text(model: &fwdkin::Model, c: &Check, deg: bool) -> String {
    let how = match c.comparison {
        Comparison::Exact => "exact".to_string(),
        Comparison::Numeric { samples } => format!("numeric, {samples} random configurations"),
    };
    match &c.verdict {
        Verdict::Equal => format!("{} = {}: equal ({how})\n", c.entry, c.answer),
        Verdict::Differs {
            q,
            expected,
            got,
            difference,
        } => {
            let mut s = format!("{} = {}: differs ({how})\n", c.entry, c.answer);
            s.push_str(&format!("  model:  {} = {}\n", c.entry, c.model));
            s.push_str(&format!(
                "  at q = {}: model {}, answer {}\n",
                common::q_text(model, &q_user(model, q, deg), deg),
                common::fixed6(*expected),
                common::fixed6(*got)
            ));
            if let Some(d) = difference {
                s.push_str(&format!("  hint: {}\n", d.hint()));
            }
            s
        }
    }
}

fn run_checks(
    args: &Args,
    model: &fwdkin::Model,
    frame: &str,
    options: &fwdkin::symbolic::Options,
) -> CmdResult {
    let fk =
        fwdkin::symbolic::forward_kinematics(model, frame, options).map_err(|e| e.to_string())?;
    let checks: Vec<Check> = args
        .check
        .iter()
        .map(|spec| explain::check(model, &fk, spec).map_err(|e| e.to_string()))
        .collect::<Result<_, _>>()?;
    let all_equal = checks.iter().all(|c| c.verdict == Verdict::Equal);
    let out = match args.format {
        Format::Json => {
            let list: Vec<Value> = checks
                .iter()
                .map(|c| check_json(model, c, args.deg))
                .collect();
            format!(
                "{}\n",
                json!({"model": model.name(), "frame": frame, "all_equal": all_equal, "checks": list})
            )
        }
        Format::Text => checks
            .iter()
            .map(|c| check_text(model, c, args.deg))
            .collect(),
        _ => return Err("--check prints text or json (--format text|json)".into()),
    };
    emit(&out)?;
    if all_equal {
        Ok(())
    } else {
        // Exit status 1 with no error line: the answers were read, some differ.
        std::process::exit(1)
    }
}
