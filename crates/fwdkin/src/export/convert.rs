//! One entry point for `fwdkin convert --to dh|mdh|poe|ets`: a model's
//! serial chain written in another description, as a TOML model file that
//! fwdkin loads back or as text for people.

use super::{dh, ets, numbers, poe, Written};
use crate::derive::{DeriveOptions, SerialChain};
use crate::description::Convention;
use crate::error::Result;
use crate::model::Model;

/// The description to write.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// Standard DH table (`[dh]`).
    Dh,
    /// Modified DH table (`[mdh]`).
    Mdh,
    /// Product of exponentials (`[poe]`).
    Poe,
    /// Elementary transform string (`ets = "..."`).
    Ets,
}

/// How to write it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Output {
    /// A TOML model file.
    Toml,
    /// Aligned text (the DH table as users know it).
    Text,
}

/// Converts the chain from the root to `end` (see [`SerialChain::extract`]),
/// with the warnings of the conversion: an ill-conditioned DH table
/// ([`crate::derive::conditioning`]), naming the joints.
///
/// ```
/// use fwdkin::export::convert::{convert, Output, Target};
/// let m = fwdkin::builtin::load("planar2r").unwrap();
/// let text = convert(&m, Target::Dh, None, Output::Text, &Default::default()).unwrap().text;
/// assert!(text.contains("standard DH table"));
/// ```
pub fn convert(
    model: &Model,
    target: Target,
    end: Option<&str>,
    output: Output,
    options: &DeriveOptions,
) -> Result<Written> {
    let mut warnings = Vec::new();
    let chain = SerialChain::extract(model, end)?;
    let joints = chain.joints.len();
    // Names come from the user's file: quoted and escaped as TOML basic
    // strings, so no newline or other control character ends the comment.
    let origin = format!(
        "# {} of {}, the chain of {joints} joint{} from the root to {}, written by fwdkin\n",
        match target {
            Target::Dh => "Standard DH table",
            Target::Mdh => "Modified DH table",
            Target::Poe => "Product of exponentials",
            Target::Ets => "ETS string",
        },
        numbers::toml_string(model.name()),
        if joints == 1 { "" } else { "s" },
        numbers::toml_string(&chain.end)
    );
    let root = &model.links()[0].name;
    let chain_line = format!(
        "chain: {joints} joint{} from '{root}' to '{}'\n",
        if joints == 1 { "" } else { "s" },
        chain.end
    );
    let text = match (target, output) {
        (Target::Dh | Target::Mdh, _) => {
            let conv = if target == Target::Dh {
                Convention::Standard
            } else {
                Convention::Modified
            };
            let derived = chain.dh(conv, options)?;
            warnings.extend(derived.warnings.iter().cloned());
            match output {
                Output::Toml => origin + &dh::to_toml(&derived.table),
                Output::Text => {
                    let mut text = dh::to_text(&derived.table);
                    let rel: Vec<String> = derived
                        .relations
                        .iter()
                        .enumerate()
                        .map(|(i, r)| {
                            let next = if i + 1 == joints {
                                "end".to_string()
                            } else {
                                (i + 2).to_string()
                            };
                            format!("{}-{next} {}", i + 1, r.name())
                        })
                        .collect();
                    text.push_str(&format!("axes: {}\n", rel.join(", ")));
                    chain_line + &text
                }
            }
        }
        (Target::Poe, Output::Toml) => origin + &poe::to_toml(&poe::from_chain(&chain)),
        (Target::Poe, Output::Text) => chain_line + &poe_text(&chain),
        (Target::Ets, Output::Toml) => origin + &ets::to_toml(&chain),
        (Target::Ets, Output::Text) => ets::to_ets(&chain) + "\n",
    };
    Ok(Written {
        text,
        diagnostics: warnings,
    })
}

/// The POE form as an aligned table: joint, type, h, p_{i-1,i}.
fn poe_text(chain: &SerialChain) -> String {
    let p = poe::from_chain(chain);
    let v = |a: &[f64; 3]| {
        format!(
            "[{}]",
            a.iter()
                .map(|x| numbers::text_number(*x))
                .collect::<Vec<_>>()
                .join(", ")
        )
    };
    let names = p.names.clone().unwrap_or_default();
    let mut rows: Vec<[String; 5]> =
        vec![["i", "joint", "type", "h_i", "p_{i-1,i}"].map(String::from)];
    for (k, h) in p.axes.iter().enumerate() {
        let off = p.offsets[k]
            .clone()
            .map(|e| e.as_number().unwrap_or(f64::NAN));
        rows.push([
            (k + 1).to_string(),
            names[k].clone(),
            p.types[k].name().to_string(),
            v(h),
            v(&off),
        ]);
    }
    let n = p.axes.len();
    let tool = p.offsets[n]
        .clone()
        .map(|e| e.as_number().unwrap_or(f64::NAN));
    rows.push([
        "e".into(),
        chain.end.clone(),
        String::new(),
        String::new(),
        v(&tool),
    ]);
    let mut widths = [0usize; 5];
    for r in &rows {
        for (w, c) in widths.iter_mut().zip(r) {
            *w = (*w).max(c.chars().count());
        }
    }
    let mut out = format!(
        "{}: product of exponentials (h_i and p_{{i-1,i}} in base orientation at q = 0)\n",
        p.name
    );
    for r in &rows {
        let cells: Vec<String> = r
            .iter()
            .zip(widths)
            .map(|(s, w)| format!("{s}{}", " ".repeat(w - s.chars().count())))
            .collect();
        out.push_str(cells.join("  ").trim_end());
        out.push('\n');
    }
    out.push_str("tool rotation R_e:\n");
    out.push_str(&dh::pose_text(&p.tool.value));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn model_name_with_a_newline_cannot_end_the_toml_comment() {
        let urdf =
            "<robot name=\"evil&#10;[injected]&#10;x = 1\"><link name=\"a\"/><link name=\"b\"/>\
            <joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/>\
            <origin xyz=\"0 0 1\"/><axis xyz=\"0 0 1\"/></joint></robot>";
        let model = crate::frontend::urdf::load_str(urdf, None).unwrap();
        for target in [Target::Dh, Target::Mdh, Target::Poe, Target::Ets] {
            let text = convert(
                &model,
                target,
                None,
                Output::Toml,
                &DeriveOptions::default(),
            )
            .unwrap()
            .text;
            let first = text.lines().next().unwrap();
            assert!(
                first.starts_with('#') && first.contains(r#""evil\n[injected]\nx = 1""#),
                "{first}"
            );
            // The rest parses as TOML without the injected table.
            let value: toml::Value = toml::from_str(&text).unwrap();
            assert!(value.get("injected").is_none());
        }
    }
}
