//! The derivation as a LaTeX document that compiles with pdflatex
//! (`amsmath`: `align*`, `bmatrix`); every model name is escaped.

use super::escape::latex_text;
use super::math::{terms, Atom, Math, Term};
use super::steps::{Equation, Inline, Item};
use super::Explanation;
use crate::symbolic::{SymExpr, Symbols, Trig};

const GREEK: &[&str] = &[
    "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa",
    "lambda", "mu", "nu", "xi", "pi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi",
    "omega",
];

/// A model's parameter name in math mode: `l1` → `l_{1}`, `alpha2` →
/// `\alpha_{2}`, anything else as escaped `\mathrm{…}`.
pub fn param_name(name: &str) -> String {
    let letters: String = name
        .chars()
        .take_while(|c| c.is_ascii_alphabetic())
        .collect();
    let rest = &name[letters.len()..];
    let digits_only = rest.chars().all(|c| c.is_ascii_digit());
    if letters.is_empty() || !digits_only {
        return format!("\\mathrm{{{}}}", latex_text(name));
    }
    let base = if GREEK.contains(&letters.as_str()) {
        format!("\\{letters}")
    } else if letters.len() == 1 {
        letters
    } else {
        format!("\\mathrm{{{letters}}}")
    };
    if rest.is_empty() {
        base
    } else {
        format!("{base}_{{{rest}}}")
    }
}

fn letter(base: &str) -> String {
    match base {
        "θ" => "\\theta".into(),
        "φ" => "\\varphi".into(),
        "α" => "\\alpha".into(),
        "ω" => "\\omega".into(),
        "π" => "\\pi".into(),
        "ĥ" => "\\hat{h}".into(),
        "" => "{}".into(),
        b if b.chars().all(|c| c.is_ascii_alphabetic()) => b.into(),
        b => param_name(b),
    }
}

fn sub_text(s: &str) -> String {
    latex_text(&s.replace('−', "-"))
}

fn atom(a: &Atom) -> String {
    match a {
        Atom::Joint(n) => format!("\\theta_{{{n}}}"),
        Atom::Param(p) => param_name(p),
        Atom::Short(k, j) => {
            let l: Vec<String> = j.iter().map(|n| n.to_string()).collect();
            let sep = if j.iter().any(|&n| n >= 10) { "," } else { "" };
            format!(
                "{}_{{{}}}",
                if *k == Trig::Cos { "c" } else { "s" },
                l.join(sep)
            )
        }
        Atom::Long(k, parts) => {
            let mut s = String::new();
            for (i, (neg, n, a)) in parts.iter().enumerate() {
                match (i, neg) {
                    (0, true) => s.push('-'),
                    (0, false) => {}
                    (_, true) => s.push_str(" - "),
                    (_, false) => s.push_str(" + "),
                }
                s.push_str(n);
                if let Some(a) = a {
                    s.push_str(&atom(a));
                }
            }
            format!("\\{}({s})", if *k == Trig::Cos { "cos" } else { "sin" })
        }
    }
}

fn term(t: &Term) -> String {
    let mut parts = Vec::new();
    if let Some(c) = &t.coefficient {
        parts.push(number(c));
    }
    for (a, p) in &t.atoms {
        let s = atom(a);
        parts.push(if *p > 1 {
            format!("{{{s}}}^{{{p}}}")
        } else {
            s
        });
    }
    parts.join(" ")
}

fn number(n: &str) -> String {
    match n.split_once('e') {
        Some((m, e)) => format!("{m} \\cdot 10^{{{e}}}"),
        None => n.to_string(),
    }
}

/// An expression in math mode.
pub fn expr(e: &SymExpr, symbols: &Symbols) -> String {
    let ts = terms(e, symbols);
    if ts.is_empty() {
        return "0".into();
    }
    let mut s = String::new();
    for (i, t) in ts.iter().enumerate() {
        match (i, t.negative) {
            (0, true) => s.push('-'),
            (0, false) => {}
            (_, true) => s.push_str(" - "),
            (_, false) => s.push_str(" + "),
        }
        s.push_str(&term(t));
    }
    s
}

/// A formula in math mode.
pub fn math(m: &Math, symbols: &Symbols) -> String {
    match m {
        Math::Name { base, sub, sup } => {
            let mut s = letter(base);
            if !sub.is_empty() {
                s = format!("{s}_{{{}}}", sub_text(sub));
            }
            if !sup.is_empty() {
                s = format!("{s}^{{{}}}", sub_text(sup));
            }
            s
        }
        Math::Num(n) => number(n),
        Math::Op(o) => match o.as_str() {
            "⋯" => "\\cdots".into(),
            "−" => "-".into(),
            "(" | ")" => o.clone(),
            "[" => "\\lbrack ".into(),
            "]" => "\\rbrack ".into(),
            o => format!(" {} ", latex_text(o)),
        },
        Math::Row(parts) => parts
            .iter()
            .map(|p| math(p, symbols))
            .collect::<Vec<_>>()
            .join(" "),
        Math::Power(b, p) => format!("{}^{{{}}}", math(b, symbols), math(p, symbols)),
        Math::Apply(f, a) => format!("\\mathrm{{{}}}({})", latex_text(f), math(a, symbols)),
        Math::Matrix(rows) => {
            let body: Vec<String> = rows
                .iter()
                .map(|r| {
                    r.iter()
                        .map(|c| math(c, symbols))
                        .collect::<Vec<_>>()
                        .join(" & ")
                })
                .collect();
            format!(
                "\\begin{{bmatrix}} {} \\end{{bmatrix}}",
                body.join(" \\\\ ")
            )
        }
        Math::Expr(e) => expr(e, symbols),
        Math::Text(t) => format!("\\text{{{}}}", latex_text(t)),
    }
}

/// Prose in LaTeX text mode (inline formulas in `$…$`).
pub fn prose(parts: &[Inline], symbols: &Symbols) -> String {
    parts
        .iter()
        .map(|p| match p {
            Inline::Text(t) => text_mode(t),
            Inline::Name(n) => format!("\\texttt{{{}}}", latex_text(n)),
            Inline::Math(m) => format!("${}$", math(m, symbols)),
        })
        .collect()
}

/// fwdkin's own words, with the few Unicode symbols they use written for pdflatex.
fn text_mode(t: &str) -> String {
    let mut out = String::new();
    for c in t.chars() {
        match c {
            'θ' => out.push_str("$\\theta$"),
            'α' => out.push_str("$\\alpha$"),
            'π' => out.push_str("$\\pi$"),
            '·' => out.push_str("$\\cdot$"),
            '…' => out.push_str("\\ldots{}"),
            '−' => out.push('-'),
            c => out.push_str(&latex_text(&c.to_string())),
        }
    }
    out
}

/// About how many characters of formula fit on a line of the page (18 cm
/// at 10 pt): a wider matrix has its longest entries named and listed under it.
const LINE_CHARS: usize = 95;

/// How wide `latex` prints, in characters: a command (`\theta`) counts as
/// one, braces and sub/superscript marks as none, a binary operator as three.
fn visible_width(latex: &str) -> usize {
    let mut n = 0;
    let mut chars = latex.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '\\' => {
                while chars.peek().is_some_and(|c| c.is_ascii_alphabetic()) {
                    chars.next();
                }
                n += 1;
            }
            '{' | '}' | '_' | '^' | ' ' => {}
            '+' | '-' | '=' => n += 3,
            _ => n += 1,
        }
    }
    n
}

/// A matrix that fits the line: its longest entries replaced by their names
/// (`r_{11}`, `p_{x}` in a pose, else `m_{ij}`), pushed to `listed` as
/// `name = entry`, until the rest is narrow enough.
fn fitted_matrix(
    rows: &[Vec<Math>],
    symbols: &Symbols,
    indent: usize,
    listed: &mut Vec<(usize, String)>,
) -> String {
    let mut cells: Vec<Vec<String>> = rows
        .iter()
        .map(|r| r.iter().map(|c| math(c, symbols)).collect())
        .collect();
    let cols = cells.first().map_or(0, Vec::len);
    let pose = (rows.len() == 3 || rows.len() == 4) && cols == 4;
    let width = |cells: &[Vec<String>]| -> usize {
        (0..cols)
            .map(|j| {
                cells
                    .iter()
                    .map(|r| visible_width(&r[j]))
                    .max()
                    .unwrap_or(0)
                    + 3
            })
            .sum::<usize>()
            + indent
    };
    let mut named = vec![vec![false; cols]; cells.len()];
    while width(&cells) > LINE_CHARS {
        let widest = (0..cells.len())
            .flat_map(|i| (0..cols).map(move |j| (i, j)))
            .filter(|&(i, j)| !named[i][j])
            .max_by_key(|&(i, j)| visible_width(&cells[i][j]));
        let Some((i, j)) = widest else { break };
        let name = match (pose, j) {
            (true, 3) => format!("p_{{{}}}", ["x", "y", "z", "w"][i]),
            (true, _) => format!("r_{{{}{}}}", i + 1, j + 1),
            _ => format!("m_{{{}{}}}", i + 1, j + 1),
        };
        if visible_width(&cells[i][j]) <= visible_width(&name) {
            break;
        }
        named[i][j] = true;
        let entry = std::mem::replace(&mut cells[i][j], name.clone());
        // Listed as Spong does: r_11 … r_33, then p_x … p_z.
        let key = if pose && j == 3 { 100 + i } else { 10 * i + j };
        listed.push((key, format!("{name} &= {entry}")));
    }
    let body: Vec<String> = cells.iter().map(|r| r.join(" & ")).collect();
    format!(
        "\\begin{{bmatrix}} {} \\end{{bmatrix}}",
        body.join(" \\\\ ")
    )
}

/// `m` in math mode, a matrix fitted to the line ([`fitted_matrix`]).
fn fitted(m: &Math, symbols: &Symbols, indent: usize, listed: &mut Vec<(usize, String)>) -> String {
    match m {
        Math::Matrix(rows) => fitted_matrix(rows, symbols, indent, listed),
        Math::Row(parts) if parts.iter().any(|p| matches!(p, Math::Matrix(_))) => {
            let mut used = indent;
            let mut out = Vec::new();
            for p in parts {
                let s = fitted(p, symbols, used, listed);
                used += visible_width(&s);
                out.push(s);
            }
            out.join(" ")
        }
        m => math(m, symbols),
    }
}

/// One equation as align* lines: `lhs &= rhs_1 \\ &= rhs_2`; the entries
/// of a matrix too wide for the page follow it, one per line.
pub fn equation(e: &Equation, symbols: &Symbols) -> String {
    let mut s = math(&e.lhs, symbols);
    let indent = visible_width(&s) + 3;
    let mut listed = Vec::new();
    for (i, r) in e.rhs.iter().enumerate() {
        if i > 0 {
            s.push_str(" \\\\\n  ");
        }
        s.push_str(" &= ");
        s.push_str(&fitted(r, symbols, indent, &mut listed));
    }
    if !listed.is_empty() {
        listed.sort();
        s.push_str(" \\\\\n  &\\phantom{=}\\ \\text{where}");
        for (_, l) in listed {
            s.push_str(" \\\\\n  ");
            s.push_str(&l);
        }
    }
    if let Some(v) = &e.value {
        s.push_str(" \\\\\n  &\\phantom{=}\\ \\text{at } q\\text{: } ");
        s.push_str(&math(v, symbols));
    }
    s
}

/// A table as a centred `tabular`, one `$…$` formula per cell.
pub fn table(header: &[Math], rows: &[Vec<Math>], symbols: &Symbols) -> String {
    let row = |r: &[Math]| {
        r.iter()
            .map(|m| format!("${}$", math(m, symbols)))
            .collect::<Vec<_>>()
            .join(" & ")
    };
    let mut out = format!(
        "\\begin{{center}}\n\\begin{{tabular}}{{{}}}\n{} \\\\ \\hline\n",
        "c".repeat(header.len()),
        row(header)
    );
    for r in rows {
        out.push_str(&row(r));
        out.push_str(" \\\\\n");
    }
    out.push_str("\\end{tabular}\n\\end{center}\n");
    out
}

/// The whole derivation as a LaTeX document.
pub fn document(ex: &Explanation) -> String {
    let symbols = &ex.fk.symbols;
    let mut out = String::from(
        "\\documentclass[10pt,a4paper]{article}\n\\usepackage{amsmath}\n% Wide matrices: narrow margins, without packages beyond amsmath.\n\\setlength{\\textwidth}{18cm}\\setlength{\\oddsidemargin}{-1cm}\n\\setlength{\\textheight}{25cm}\\setlength{\\topmargin}{-2cm}\n\\setcounter{MaxMatrixCols}{20}\n\\allowdisplaybreaks\n\\begin{document}\n",
    );
    out.push_str(&format!(
        "\\section*{{Forward kinematics of \\texttt{{{}}}, frame \\texttt{{{}}}}}\n",
        latex_text(&ex.model),
        latex_text(&ex.frame)
    ));
    for s in &ex.sections {
        out.push_str(&format!("\n\\subsection*{{{}}}\n", latex_text(&s.title)));
        for item in &s.items {
            match item {
                Item::Para(p) => {
                    out.push_str(&prose(p, symbols));
                    out.push_str("\n\n");
                }
                Item::Table { header, rows } => out.push_str(&table(header, rows, symbols)),
                Item::Eq(e) => {
                    out.push_str("\\begin{align*}\n  ");
                    out.push_str(&equation(e, symbols));
                    out.push_str("\n\\end{align*}\n");
                }
            }
        }
    }
    out.push_str("\\end{document}\n");
    out
}
