//! `fwdkin list`: the built-in models.

use crate::common::{self, table, CmdResult, Format};
use fwdkin::builtin::BUILTINS;
use serde_json::json;

/// Arguments of `fwdkin list`.
#[derive(clap::Args)]
pub struct Args {
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
}

/// Runs `fwdkin list`.
pub fn run(args: Args) -> CmdResult {
    // Each built-in is loaded to show its degrees of mobility; one that does
    // not load is an error of fwdkin itself, said so rather than hidden.
    let mut entries = Vec::new();
    for (name, description) in BUILTINS {
        let model = fwdkin::builtin::load(name)
            .map_err(|e| format!("built-in model '{name}' does not load: {e}"))?;
        entries.push((*name, *description, model.dof()));
    }
    let text = match args.format {
        Format::Json => {
            let list: Vec<_> = entries
                .iter()
                .map(|(name, description, dof)| {
                    json!({
                        "name": name,
                        "model": format!("builtin:{name}"),
                        "dof": dof,
                        "description": description,
                    })
                })
                .collect();
            format!("{}\n", json!({ "builtins": list }))
        }
        Format::Text => {
            let mut rows = vec![vec![
                "MODEL".to_string(),
                "DOF".into(),
                "DESCRIPTION".into(),
            ]];
            for (name, description, dof) in &entries {
                rows.push(vec![
                    format!("builtin:{name}"),
                    dof.to_string(),
                    description.to_string(),
                ]);
            }
            let mut out = table(&rows, "");
            out += &format!(
                "\ne.g. fwdkin info builtin:{0}, fwdkin fk builtin:{0} --q ...\n",
                entries.first().map(|e| e.0).unwrap_or("NAME")
            );
            out
        }
    };
    common::out_str(&text)
}
