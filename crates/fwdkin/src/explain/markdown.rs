//! The derivation as Markdown with `$…$` and `$$…$$` math (LaTeX inside, as
//! GitHub, Pandoc and most notebooks render it); names are escaped.

use super::escape::markdown_text;
use super::latex;
use super::steps::{Inline, Item};
use super::Explanation;

fn prose(parts: &[Inline], ex: &Explanation) -> String {
    parts
        .iter()
        .map(|p| match p {
            Inline::Text(t) => markdown_text(t),
            Inline::Name(n) => format!("**{}**", markdown_text(n)),
            Inline::Math(m) => format!("${}$", latex::math(m, &ex.fk.symbols)),
        })
        .collect()
}

/// The whole derivation as Markdown.
pub fn document(ex: &Explanation) -> String {
    let mut out = format!(
        "# Forward kinematics of {}, frame {}\n",
        markdown_text(&ex.model),
        markdown_text(&ex.frame)
    );
    for s in &ex.sections {
        out.push_str(&format!("\n## {}\n\n", markdown_text(&s.title)));
        for item in &s.items {
            match item {
                Item::Para(p) => {
                    out.push_str(&prose(p, ex));
                    out.push_str("\n\n");
                }
                Item::Table { header, rows } => {
                    let row = |r: &[super::math::Math]| {
                        let cells: Vec<String> = r
                            .iter()
                            .map(|m| format!("${}$", latex::math(m, &ex.fk.symbols)))
                            .collect();
                        format!("| {} |\n", cells.join(" | "))
                    };
                    out.push_str(&row(header));
                    out.push_str(&format!("|{}\n", "---|".repeat(header.len())));
                    for r in rows {
                        out.push_str(&row(r));
                    }
                    out.push('\n');
                }
                Item::Eq(e) => {
                    out.push_str("$$\n\\begin{aligned}\n");
                    out.push_str(&latex::equation(e, &ex.fk.symbols));
                    out.push_str("\n\\end{aligned}\n$$\n\n");
                }
            }
        }
    }
    out
}
