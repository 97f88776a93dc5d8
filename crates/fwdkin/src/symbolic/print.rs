//! Printers: text (`−l1s1 − l2s12`, with a legend) and LaTeX (a document with
//! a `bmatrix`), and the planar form `x = [p; φ]`.

use super::poly::{Angle, Factor, Monomial, SymExpr, Trig};
use super::{Planar, SymbolKind, SymbolicFk, Symbols};
use std::collections::BTreeSet;
use std::fmt::Write;

/// Plain text (Unicode: `θ1`, `−`, `²`) or LaTeX math.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// Text.
    Text,
    /// LaTeX math mode.
    Latex,
}

const GREEK: &[&str] = &[
    "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa",
    "lambda", "mu", "nu", "xi", "pi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi",
    "omega",
];

/// Escapes text for LaTeX text mode (and `\mathrm`).
pub fn tex_escape(s: &str) -> String {
    crate::escape::latex_text(s)
}

/// A parameter name in LaTeX: `l1` → `l_{1}`, `alpha2` → `\alpha_{2}`.
fn latex_name(name: &str) -> String {
    let letters: String = name
        .chars()
        .take_while(|c| c.is_ascii_alphabetic())
        .collect();
    let rest = &name[letters.len()..];
    let digits_only = !rest.is_empty() && rest.chars().all(|c| c.is_ascii_digit());
    if letters.is_empty() || !(rest.is_empty() || digits_only) {
        return format!("\\mathrm{{{}}}", tex_escape(name));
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

/// A number: integers without a decimal point, shortest round-trip digits
/// otherwise, an exponent for very small or large magnitudes.
pub fn number(v: f64, style: Style) -> String {
    // 15 significant digits: a sum such as 0.672 − 0.00017 shows as 0.67183,
    // not 0.6718299999999999 (the generated code keeps every digit).
    if !v.is_finite() {
        // Never reached from a loaded model (non-finite input is refused at
        // load), but a printer must not panic on it.
        return format!("{v}");
    }
    let v: f64 = format!("{v:.14e}").parse().unwrap_or(v);
    let a = v.abs();
    if a == a.trunc() && a < 1e15 || (1e-4..1e15).contains(&a) {
        format!("{v}")
    } else {
        let s = format!("{v:e}");
        match style {
            Style::Text => s,
            Style::Latex => match s.split_once('e') {
                Some((m, e)) => format!("{m} \\cdot 10^{{{e}}}"),
                None => s,
            },
        }
    }
}

fn minus(style: Style) -> &'static str {
    match style {
        Style::Text => "−",
        Style::Latex => "-",
    }
}

/// The name of symbol `s`.
pub fn symbol_name(symbols: &Symbols, s: usize, style: Style) -> String {
    let sym = &symbols.list()[s];
    match (sym.kind.clone(), style) {
        (SymbolKind::Joint { variable, .. }, Style::Text) => format!("θ{}", variable + 1),
        (SymbolKind::Joint { variable, .. }, Style::Latex) => {
            format!("\\theta_{{{}}}", variable + 1)
        }
        (SymbolKind::Param, Style::Text) => sym.name.clone(),
        (SymbolKind::Param, Style::Latex) => latex_name(&sym.name),
    }
}

/// The joint numbers of an angle that is a plain sum of joint angles
/// (`θ1 + θ2 + θ4` → `[1, 2, 4]`), which print abbreviated (`c124`).
pub fn abbreviation(angle: &Angle, symbols: &Symbols) -> Option<Vec<usize>> {
    if angle.offset() != 0.0 {
        return None;
    }
    angle
        .terms()
        .map(|(s, k)| match symbols.list()[s].kind {
            SymbolKind::Joint { variable, .. } if k == 1.0 => Some(variable + 1),
            _ => None,
        })
        .collect()
}

fn abbreviation_label(joints: &[usize], dof: usize) -> String {
    if dof < 10 {
        joints.iter().map(|j| j.to_string()).collect()
    } else {
        let list: Vec<String> = joints.iter().map(|j| j.to_string()).collect();
        if joints.len() == 1 {
            list[0].clone()
        } else {
            format!("({})", list.join(","))
        }
    }
}

/// An angle as a sum: `θ1 − θ2 + 0.3`.
pub fn angle(a: &Angle, symbols: &Symbols, style: Style) -> String {
    let mut parts: Vec<(bool, String)> = a
        .terms()
        .map(|(s, k)| {
            let name = symbol_name(symbols, s, style);
            let body = if k.abs() == 1.0 {
                name
            } else {
                format!("{}{name}", number(k.abs(), style))
            };
            (k < 0.0, body)
        })
        .collect();
    if a.offset() != 0.0 || parts.is_empty() {
        parts.push((a.offset() < 0.0, number(a.offset().abs(), style)));
    }
    join_signed(&parts, style)
}

fn join_signed(parts: &[(bool, String)], style: Style) -> String {
    let mut out = String::new();
    for (i, (neg, body)) in parts.iter().enumerate() {
        match (i, neg) {
            (0, true) => out.push_str(minus(style)),
            (0, false) => {}
            (_, true) => write!(out, " {} ", minus(style)).unwrap(),
            (_, false) => out.push_str(" + "),
        }
        out.push_str(body);
    }
    out
}

fn power(p: u32, style: Style) -> String {
    match (p, style) {
        (1, _) => String::new(),
        (2, Style::Text) => "²".into(),
        (3, Style::Text) => "³".into(),
        (p, Style::Text) => format!("^{p}"),
        (p, Style::Latex) => format!("^{{{p}}}"),
    }
}

fn factor(f: &Factor, p: u32, symbols: &Symbols, dof: usize, style: Style) -> String {
    match f {
        Factor::Symbol(s) => {
            let name = symbol_name(symbols, *s, style);
            if p > 1 && style == Style::Latex && name.contains('_') {
                format!("{{{name}}}{}", power(p, style))
            } else {
                format!("{name}{}", power(p, style))
            }
        }
        Factor::Trig(a, kind) => {
            let (short, long) = match kind {
                Trig::Cos => ("c", "cos"),
                Trig::Sin => ("s", "sin"),
            };
            match (abbreviation(a, symbols), style) {
                (Some(j), Style::Text) => {
                    format!("{short}{}{}", abbreviation_label(&j, dof), power(p, style))
                }
                (Some(j), Style::Latex) => {
                    let label = abbreviation_label(&j, dof).replace(['(', ')'], "");
                    format!("{short}_{{{label}}}{}", power(p, style))
                }
                (None, Style::Text) => {
                    format!("{long}({}){}", angle(a, symbols, style), power(p, style))
                }
                (None, Style::Latex) => {
                    format!("\\{long}{}({})", power(p, style), angle(a, symbols, style))
                }
            }
        }
    }
}

/// Whether a factor's text ends with a digit or superscript after a letter,
/// so that factors can be written side by side (`l1s12`).
fn juxtaposable(s: &str) -> bool {
    let mut chars = s.chars();
    let Some(first) = chars.next() else {
        return false;
    };
    let rest: String = chars.collect();
    (first.is_ascii_alphabetic() || first == 'θ')
        && !rest.is_empty()
        && rest
            .trim_end_matches(['²', '³'])
            .chars()
            .all(|c| c.is_ascii_digit())
        && rest.chars().next().is_some_and(|c| c.is_ascii_digit())
}

fn monomial(m: &Monomial, symbols: &Symbols, dof: usize, style: Style) -> String {
    let parts: Vec<String> = m
        .factors()
        .iter()
        .map(|(f, p)| factor(f, *p, symbols, dof, style))
        .collect();
    match style {
        Style::Latex => parts.join(" "),
        Style::Text if parts.iter().all(|p| juxtaposable(p)) => parts.concat(),
        Style::Text => parts.join("·"),
    }
}

/// The terms in print order: constants first, then along the chain (by the
/// last symbol a term uses), as `(negative, magnitude text)`.
pub fn terms(e: &SymExpr, symbols: &Symbols, dof: usize, style: Style) -> Vec<(bool, String)> {
    let mut t: Vec<(&Monomial, f64)> = e.terms().collect();
    t.sort_by(|a, b| {
        let ka = a.0.last_symbol().map_or(-1, |s| s as i64);
        let kb = b.0.last_symbol().map_or(-1, |s| s as i64);
        ka.cmp(&kb).then_with(|| a.0.cmp(b.0))
    });
    t.into_iter()
        .map(|(m, k)| {
            let body = if m.is_one() {
                number(k.abs(), style)
            } else if k.abs() == 1.0 {
                monomial(m, symbols, dof, style)
            } else {
                let n = number(k.abs(), style);
                let sep = match style {
                    Style::Latex => " ",
                    Style::Text if n.contains('e') => "·",
                    Style::Text => "",
                };
                format!("{n}{sep}{}", monomial(m, symbols, dof, style))
            };
            (k < 0.0, body)
        })
        .collect()
}

/// The joint variables a table's symbols reach (the highest used, plus one).
pub(crate) fn dof_of(symbols: &Symbols) -> usize {
    symbols
        .list()
        .iter()
        .filter_map(|s| match s.kind {
            SymbolKind::Joint { variable, .. } => Some(variable + 1),
            SymbolKind::Param => None,
        })
        .max()
        .unwrap_or(0)
}

/// An expression as text or LaTeX; 0 prints as `0`.
pub fn expr(e: &SymExpr, symbols: &Symbols, style: Style) -> String {
    expr_dof(e, symbols, dof_of(symbols), style)
}

fn expr_dof(e: &SymExpr, symbols: &Symbols, dof: usize, style: Style) -> String {
    if e.is_zero() {
        return "0".into();
    }
    join_signed(&terms(e, symbols, dof, style), style)
}

/// The planar form of a result, if it has one (see [`SymbolicFk::planar`]).
pub fn planar(fk: &SymbolicFk) -> Option<Planar> {
    let m = &fk.matrix;
    let is_const = |i: usize, j: usize| m[i][j].as_constant().is_some();
    for n in 0..3 {
        if !(0..3).all(|j| is_const(n, j)) || !is_const(n, 3) {
            continue;
        }
        // A column of the rotation along the normal.
        let Some(k) = (0..3).find(|&k| (0..3).all(|i| is_const(i, k))) else {
            continue;
        };
        if m[n][k].as_constant().map(f64::abs) != Some(1.0) {
            continue;
        }
        let (a, b) = ((n + 1) % 3, (n + 2) % 3);
        let cols: Vec<usize> = (0..3).filter(|&c| c != k).collect();
        // Each in-plane entry must be ±cos φ or ±sin φ of one angle φ.
        let mut phi: Option<Angle> = None;
        for &i in &[a, b] {
            for &j in &cols {
                let e = &m[i][j];
                let mut t = e.terms();
                let (Some((mono, coef)), None) = (t.next(), t.next()) else {
                    return None;
                };
                if coef.abs() != 1.0 {
                    return None;
                }
                let [(Factor::Trig(ang, _), 1)] = mono.factors() else {
                    return None;
                };
                match &phi {
                    None => phi = Some(ang.clone()),
                    Some(p) if p == ang => {}
                    Some(_) => return None,
                }
            }
        }
        return Some(Planar {
            normal: n,
            position: [m[a][3].clone(), m[b][3].clone()],
            angle: phi?,
        });
    }
    None
}

const AXES: [&str; 3] = ["x", "y", "z"];

fn entry_name(i: usize, j: usize, style: Style) -> String {
    match (j, style) {
        (3, Style::Text) => format!("p{}", AXES[i]),
        (3, Style::Latex) => format!("p_{}", AXES[i]),
        (_, Style::Text) => format!("r{}{}", i + 1, j + 1),
        (_, Style::Latex) => format!("r_{{{}{}}}", i + 1, j + 1),
    }
}

/// Every trig angle the result uses, sorted.
fn angles_used(fk: &SymbolicFk) -> BTreeSet<Angle> {
    let mut out = BTreeSet::new();
    for row in &fk.matrix {
        for e in row {
            for (m, _) in e.terms() {
                for (f, _) in m.factors() {
                    if let Factor::Trig(a, _) = f {
                        out.insert(a.clone());
                    }
                }
            }
        }
    }
    out
}

/// The legend lines: joint variables, abbreviations, parameters.
fn legend(fk: &SymbolicFk, style: Style) -> Vec<String> {
    let mut lines = Vec::new();
    let dof = fk.dof();
    let syms = &fk.symbols;
    let mut joints = Vec::new();
    for (v, name) in fk.variables.iter().enumerate() {
        let Some(s) = syms.joint(v) else { continue };
        let unit = match syms.list()[s].kind {
            SymbolKind::Joint { angular: true, .. } => "rad",
            _ => "m",
        };
        joints.push(match style {
            Style::Text => format!("θ{} = {name} (q[{v}], {unit})", v + 1),
            Style::Latex => format!(
                "$\\theta_{{{}}}$ = \\texttt{{{}}} ({unit})",
                v + 1,
                tex_escape(name)
            ),
        });
    }
    if !joints.is_empty() {
        lines.push(joints.join(", "));
    }
    let mut abbrevs = Vec::new();
    for a in angles_used(fk) {
        let Some(j) = abbreviation(&a, syms) else {
            continue;
        };
        let label = abbreviation_label(&j, dof);
        let sum = angle(&a, syms, style);
        abbrevs.push(match style {
            Style::Text if j.len() == 1 => format!("c{label} = cos {sum}, s{label} = sin {sum}"),
            Style::Text => format!("c{label} = cos({sum}), s{label} = sin({sum})"),
            Style::Latex => {
                let l = label.replace(['(', ')'], "");
                format!("$c_{{{l}}} = \\cos({sum})$, $s_{{{l}}} = \\sin({sum})$")
            }
        });
    }
    if !abbrevs.is_empty() {
        lines.push(abbrevs.join("; "));
    }
    let params: Vec<String> = syms
        .params()
        .map(|(s, p)| {
            let name = symbol_name(syms, s, style);
            let name = match style {
                Style::Text => name,
                Style::Latex => format!("${name}$"),
            };
            match p.value {
                Some(v) => format!("{name} = {}", number(v, Style::Text)),
                None => format!("{name} (no value)"),
            }
        })
        .collect();
    if !params.is_empty() {
        let note = match style {
            Style::Text => "parameters, kept as symbols (model values)",
            Style::Latex => "parameters, kept as symbols (model values)",
        };
        lines.push(format!("{note}: {}", params.join(", ")));
    }
    lines
}

/// The text form of a result.
pub fn text(fk: &SymbolicFk) -> String {
    let mut out = String::new();
    let style = Style::Text;
    writeln!(
        out,
        "world_T_{} of '{}' ({} joint variables), T = [r p; 0 0 0 1]:",
        fk.frame,
        fk.model,
        fk.dof()
    )
    .unwrap();
    if let Some(p) = fk.planar() {
        let (a, b) = ((p.normal + 1) % 3, (p.normal + 2) % 3);
        writeln!(
            out,
            "\nplanar: the frame moves in the world {}{} plane, x = [p{}; p{}; φ]:",
            AXES[a], AXES[b], AXES[a], AXES[b]
        )
        .unwrap();
        writeln!(out, "  p{} = {}", AXES[a], fk.expr_text(&p.position[0])).unwrap();
        writeln!(out, "  p{} = {}", AXES[b], fk.expr_text(&p.position[1])).unwrap();
        writeln!(out, "  φ  = {}", angle(&p.angle, &fk.symbols, style)).unwrap();
    }
    out.push('\n');
    for i in 0..3 {
        for j in 0..4 {
            writeln!(
                out,
                "  {:<3} = {}",
                entry_name(i, j, style),
                fk.entry_text(i, j)
            )
            .unwrap();
        }
    }
    let last: Vec<String> = (0..4).map(|j| fk.entry_text(3, j)).collect();
    writeln!(out, "  last row = [{}]", last.join(", ")).unwrap();
    let legend = legend(fk, style);
    if !legend.is_empty() {
        out.push_str("\nwhere\n");
        for l in legend {
            writeln!(out, "  {l}").unwrap();
        }
    }
    out
}

/// The text of a nested result: the product of the factors with the
/// intermediate symbols `Tk`, then each factor that is not the identity.
pub fn nested_text(n: &super::NestedFk) -> String {
    let mut out = String::new();
    let dof = n.variables.len();
    writeln!(
        out,
        "world_T_{} of '{}' ({dof} joint variables), nested form: a product of per-joint matrices A = [r p; 0 0 0 1]",
        n.frame, n.model
    )
    .unwrap();
    out.push('\n');
    let last = n.factors.len().saturating_sub(1);
    let label = |k: usize| n.factor_name(k);
    for k in 0..n.factors.len() {
        let lhs = if k == last {
            format!("world_T_{}", n.frame)
        } else {
            format!("T{k}")
        };
        let rhs = if k == 0 {
            label(0)
        } else {
            format!("T{} · {}", k - 1, label(k))
        };
        let what = match &n.joints[k] {
            Some(j) => format!("   (joint {j})"),
            None if k == 0 => "   (base)".into(),
            None => format!("   (placement of {})", n.frame),
        };
        writeln!(out, "  {lhs} = {rhs}{what}").unwrap();
    }
    for (k, f) in n.factors.iter().enumerate() {
        if (0..3)
            .all(|i| (0..4).all(|j| f.matrix[i][j].as_constant() == Some((i == j) as u8 as f64)))
        {
            writeln!(out, "\n{} = identity", label(k)).unwrap();
            continue;
        }
        writeln!(out, "\n{} =", label(k)).unwrap();
        for i in 0..3 {
            for j in 0..4 {
                let e = f.entry_text(i, j);
                if e != "0" {
                    writeln!(out, "  {:<3} = {e}", entry_name(i, j, Style::Text)).unwrap();
                }
            }
        }
    }
    let mut legend_lines: Vec<String> = Vec::new();
    let mut seen = std::collections::HashSet::new();
    for f in &n.factors {
        for l in legend(f, Style::Text) {
            if seen.insert(l.clone()) {
                legend_lines.push(l);
            }
        }
    }
    if !legend_lines.is_empty() {
        out.push_str("\nwhere (entries not shown are 0)\n");
        for l in legend_lines {
            writeln!(out, "  {l}").unwrap();
        }
    } else {
        out.push_str("\n(entries not shown are 0)\n");
    }
    out
}

/// Entries longer than this (in text characters) make the LaTeX matrix
/// show names, with the entries listed below it.
const LATEX_INLINE_MAX: usize = 48;

/// The LaTeX document of a result.
pub fn latex(fk: &SymbolicFk) -> String {
    let mut out = String::new();
    out.push_str("\\documentclass{article}\n\\usepackage{amsmath}\n\\begin{document}\n");
    writeln!(
        out,
        "\\noindent Symbolic forward kinematics of \\texttt{{{}}}: the pose of frame \\texttt{{{}}} in the world frame,",
        tex_escape(&fk.model),
        tex_escape(&fk.frame)
    )
    .unwrap();
    out.push_str(&latex_matrix(fk, "T"));
    let legend = legend(fk, Style::Latex);
    if !legend.is_empty() {
        out.push_str("where ");
        out.push_str(&legend.join(";\n"));
        out.push_str(".\n");
    }
    out.push_str("\\end{document}\n");
    out
}

/// The nested form as a LaTeX document: the product, each factor as a
/// `bmatrix` (long entries listed under it), one legend for all.
pub fn nested_latex(n: &super::NestedFk) -> String {
    let mut out = String::new();
    out.push_str("\\documentclass{article}\n\\usepackage{amsmath}\n\\begin{document}\n");
    writeln!(
        out,
        "\\noindent Symbolic forward kinematics of \\texttt{{{}}}: the pose of frame \\texttt{{{}}} in the world frame, in nested form (a product of per-joint matrices),",
        tex_escape(&n.model),
        tex_escape(&n.frame)
    )
    .unwrap();
    let last = n.factors.len().saturating_sub(1);
    let label = |k: usize| match &n.joints[k] {
        Some(_) => format!("A_{{{k}}}"),
        None if k == 0 => "B".to_string(),
        None => "F".to_string(),
    };
    out.push_str("\\begin{align*}\n");
    let steps: Vec<String> = (0..n.factors.len())
        .map(|k| {
            let lhs = if k == last {
                "T".to_string()
            } else {
                format!("T_{{{k}}}")
            };
            let rhs = if k == 0 {
                label(0)
            } else {
                format!("T_{{{}}} {}", k - 1, label(k))
            };
            format!("  {lhs} &= {rhs}")
        })
        .collect();
    out.push_str(&steps.join(" \\\\\n"));
    out.push_str("\n\\end{align*}\n");
    let mut legend_lines: Vec<String> = Vec::new();
    let mut seen = std::collections::HashSet::new();
    for (k, f) in n.factors.iter().enumerate() {
        let what = match &n.joints[k] {
            Some(j) => format!("joint \\texttt{{{}}}", tex_escape(j)),
            None if k == 0 => "the base".to_string(),
            None => format!("the placement of \\texttt{{{}}}", tex_escape(&n.frame)),
        };
        writeln!(out, "\\noindent for {what}:").unwrap();
        out.push_str(&latex_matrix(f, &label(k)));
        for l in legend(f, Style::Latex) {
            if seen.insert(l.clone()) {
                legend_lines.push(l);
            }
        }
    }
    if !legend_lines.is_empty() {
        out.push_str("where ");
        out.push_str(&legend_lines.join(";\n"));
        out.push_str(".\n");
    }
    out.push_str("\\end{document}\n");
    out
}

/// `\[ NAME = \begin{bmatrix} … \end{bmatrix} \]`, and an `align*` of the
/// entries too long to sit in the matrix.
fn latex_matrix(fk: &SymbolicFk, name: &str) -> String {
    let style = Style::Latex;
    let dof = fk.dof();
    let long =
        (0..4).any(|i| (0..4).any(|j| fk.entry_text(i, j).chars().count() > LATEX_INLINE_MAX));
    let mut out = String::new();
    writeln!(out, "\\[\n  {name} = \\begin{{bmatrix}}").unwrap();
    for i in 0..4 {
        let row: Vec<String> = (0..4)
            .map(|j| {
                let e = &fk.matrix[i][j];
                if long && e.as_constant().is_none() {
                    entry_name(i, j, style)
                } else {
                    expr_dof(e, &fk.symbols, dof, style)
                }
            })
            .collect();
        writeln!(out, "    {} \\\\", row.join(" & ")).unwrap();
    }
    out.push_str("  \\end{bmatrix}\n\\]\n");
    if long {
        out.push_str("with\n\\begin{align*}\n");
        let mut lines = Vec::new();
        for i in 0..3 {
            for j in 0..4 {
                let e = &fk.matrix[i][j];
                if e.as_constant().is_some() {
                    continue;
                }
                let t = terms(e, &fk.symbols, dof, style);
                let chunks: Vec<String> = t
                    .chunks(4)
                    .enumerate()
                    .map(|(n, c)| {
                        if n == 0 {
                            return join_signed(c, style);
                        }
                        // A later chunk continues the sum: its first sign is binary.
                        let mut first = c.to_vec();
                        let sign = if first[0].0 { "-" } else { "+" };
                        first[0].0 = false;
                        format!("{sign} {}", join_signed(&first, style))
                    })
                    .collect();
                lines.push(format!(
                    "  {} &= {}",
                    entry_name(i, j, style),
                    chunks.join(" \\\\\n  &\\quad ")
                ));
            }
        }
        out.push_str(&lines.join(" \\\\\n"));
        out.push_str("\n\\end{align*}\n");
    }
    out
}

#[cfg(test)]
mod tests {
    use super::super::{Symbol, SymbolKind, Symbols};
    use super::*;

    #[test]
    fn non_finite_numbers_print_without_panicking() {
        for style in [Style::Text, Style::Latex] {
            assert_eq!(number(f64::NAN, style), "NaN");
            assert_eq!(number(f64::INFINITY, style), "inf");
            assert_eq!(number(-f64::INFINITY, style), "-inf");
        }
        assert_eq!(number(1e-7, Style::Latex), "1 \\cdot 10^{-7}");
        assert_eq!(number(0.5, Style::Text), "0.5");
    }

    fn symbols() -> Symbols {
        let mut s = Symbols::default();
        for v in 0..3 {
            s.push(Symbol {
                name: format!("q{}", v + 1),
                kind: SymbolKind::Joint {
                    variable: v,
                    angular: true,
                },
                value: None,
            });
        }
        for p in ["l1", "alpha2", "upper_arm"] {
            s.push(Symbol {
                name: p.into(),
                kind: SymbolKind::Param,
                value: Some(0.5),
            });
        }
        s
    }

    #[test]
    fn numbers_print_short_and_round_noise() {
        assert_eq!(number(2.0, Style::Text), "2");
        assert_eq!(number(0.4318, Style::Text), "0.4318");
        assert_eq!(number(0.6718299999999999, Style::Text), "0.67183");
        assert_eq!(number(1.5e-7, Style::Text), "1.5e-7");
        assert_eq!(number(1.5e-7, Style::Latex), "1.5 \\cdot 10^{-7}");
    }

    #[test]
    fn names_in_latex() {
        assert_eq!(latex_name("l1"), "l_{1}");
        assert_eq!(latex_name("alpha2"), "\\alpha_{2}");
        assert_eq!(latex_name("upper_arm"), "\\mathrm{upper\\_arm}");
        assert_eq!(latex_name("d"), "d");
    }

    #[test]
    fn terms_print_as_a_textbook_writes_them() {
        let s = symbols();
        let th = |i| Angle::new([(i, 1.0)], 0.0);
        let sum = Angle::new([(0, 1.0), (1, 1.0)], 0.0);
        // −l1·s1 − 2·alpha2·c12 + cos(θ1 − θ3 + 0.3), ordered by the last
        // symbol each term uses (θ3 comes before l1 in this table).
        let mut e = (&SymExpr::symbol(3) * &SymExpr::sin(&th(0))).scale(-1.0);
        e.add_scaled(-2.0, &(&SymExpr::symbol(4) * &SymExpr::cos(&sum)));
        e.add_scaled(1.0, &SymExpr::cos(&Angle::new([(0, 1.0), (2, -1.0)], 0.3)));
        assert_eq!(
            expr(&e, &s, Style::Text),
            "cos(θ1 − θ3 + 0.3) − l1s1 − 2alpha2·c12"
        );
        assert_eq!(
            expr(&e, &s, Style::Latex),
            "\\cos(\\theta_{1} - \\theta_{3} + 0.3) - l_{1} s_{1} - 2 \\alpha_{2} c_{12}"
        );
        // A long name is not run together with its neighbours.
        let e = &SymExpr::symbol(5) * &(&SymExpr::cos(&th(1)) * &SymExpr::cos(&th(1)));
        assert_eq!(expr(&e, &s, Style::Text), "upper_arm·c2²");
        assert_eq!(expr(&SymExpr::zero(), &s, Style::Text), "0");
    }
}
