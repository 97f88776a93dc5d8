//! The formulas of a derivation as a small tree that every renderer (text,
//! LaTeX, Markdown, MathML) writes in its own notation: names with
//! subscripts, numbers, operators, matrices, and the symbolic back end's
//! expressions (`l1c1 + l2c12`).

use crate::symbolic::{Factor, Monomial, SymExpr, SymbolKind, Symbols, Trig};

/// One piece of a formula.
#[derive(Clone, Debug, PartialEq)]
pub enum Math {
    /// A name with an optional subscript and superscript: `R` `01`, `θ` `1`,
    /// `p` `12` (Unicode base letters; `ĥ` is h with a hat).
    Name {
        /// The letter(s): `T`, `θ`, `ĥ`, or a model's parameter name.
        base: String,
        /// The subscript, empty for none.
        sub: String,
        /// The superscript, empty for none.
        sup: String,
    },
    /// A number, already formatted.
    Num(String),
    /// An operator or punctuation: `=`, `+`, `−`, `(`.
    Op(String),
    /// Pieces side by side.
    Row(Vec<Math>),
    /// `base^(power)` where the power is itself a formula (`e^{ĥ₁θ₁}`).
    Power(Box<Math>, Box<Math>),
    /// A function applied to its argument: `Rz(θ1)`, `cos(θ1 − θ2)`.
    Apply(String, Box<Math>),
    /// A matrix (a column vector has one column).
    Matrix(Vec<Vec<Math>>),
    /// A symbolic expression over the derivation's symbols.
    Expr(SymExpr),
    /// Words in a formula (`at q`).
    Text(String),
}

impl Math {
    /// A name with a subscript.
    pub fn name(base: &str, sub: impl Into<String>) -> Math {
        Math::Name {
            base: base.into(),
            sub: sub.into(),
            sup: String::new(),
        }
    }

    /// An operator.
    pub fn op(s: &str) -> Math {
        Math::Op(s.into())
    }

    /// A row of pieces.
    pub fn row(parts: Vec<Math>) -> Math {
        Math::Row(parts)
    }

    /// A plain ASCII label for finding a step: `R_01`, `(p_12)_1`, `T_0e`.
    pub fn plain(&self) -> String {
        match self {
            Math::Name { base, sub, sup } => {
                let mut s = base.clone();
                if !sub.is_empty() {
                    s = format!("{s}_{sub}");
                }
                if !sup.is_empty() {
                    s = format!("{s}^{sup}");
                }
                s
            }
            Math::Num(n) | Math::Op(n) | Math::Text(n) => n.clone(),
            Math::Row(parts) => parts.iter().map(Math::plain).collect(),
            Math::Power(b, p) => format!("{}^({})", b.plain(), p.plain()),
            Math::Apply(f, a) => format!("{f}({})", a.plain()),
            Math::Matrix(_) => "[…]".into(),
            Math::Expr(_) => "…".into(),
        }
    }

    /// The entries of a matrix of expressions (`None` for anything else).
    pub fn expressions(&self) -> Option<Vec<Vec<SymExpr>>> {
        match self {
            Math::Matrix(rows) => rows
                .iter()
                .map(|r| {
                    r.iter()
                        .map(|c| match c {
                            Math::Expr(e) => Some(e.clone()),
                            _ => None,
                        })
                        .collect()
                })
                .collect(),
            Math::Expr(e) => Some(vec![vec![e.clone()]]),
            _ => None,
        }
    }
}

/// A number as the symbolic back end prints it: integers without a point,
/// up to 15 significant digits.
pub fn number(v: f64) -> String {
    let v: f64 = format!("{v:.14e}").parse().unwrap_or(v);
    let v = if v == 0.0 { 0.0 } else { v }; // no −0
    let a = v.abs();
    if a == a.trunc() && a < 1e15 || (1e-4..1e15).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// A numeric value rounded for display beside a step (6 decimals, as `fwdkin fk`).
pub fn value(v: f64) -> String {
    let r = (v * 1e6).round() / 1e6;
    let r = if r == 0.0 { 0.0 } else { r };
    format!("{r:.6}")
}

/// One factor of a term, structured for the renderers.
#[derive(Clone, Debug, PartialEq)]
pub enum Atom {
    /// Joint variable `θ_n`.
    Joint(usize),
    /// A parameter by name.
    Param(String),
    /// `c_{12}`/`s_{12}`: the cosine or sine of a plain sum of joint angles.
    Short(Trig, Vec<usize>),
    /// `cos(angle)`/`sin(angle)` of any other angle, as signed terms.
    Long(Trig, Vec<(bool, String, Option<Atom>)>),
}

/// A term: sign, numeric magnitude (None for 1), atoms with powers.
#[derive(Clone, Debug, PartialEq)]
pub struct Term {
    /// Negative.
    pub negative: bool,
    /// The magnitude when it is not 1 (or the term is a constant).
    pub coefficient: Option<String>,
    /// Factors and powers.
    pub atoms: Vec<(Atom, u32)>,
}

fn atom(f: &Factor, symbols: &Symbols) -> Atom {
    match f {
        Factor::Symbol(s) => symbol_atom(*s, symbols),
        Factor::Trig(a, kind) => {
            let short: Option<Vec<usize>> = if a.offset() == 0.0 {
                a.terms()
                    .map(|(s, k)| match symbols.list()[s].kind {
                        SymbolKind::Joint { variable, .. } if k == 1.0 => Some(variable + 1),
                        _ => None,
                    })
                    .collect()
            } else {
                None
            };
            match short {
                Some(j) => Atom::Short(*kind, j),
                None => {
                    let mut parts: Vec<(bool, String, Option<Atom>)> = a
                        .terms()
                        .map(|(s, k)| {
                            let n = if k.abs() == 1.0 {
                                String::new()
                            } else {
                                number(k.abs())
                            };
                            (k < 0.0, n, Some(symbol_atom(s, symbols)))
                        })
                        .collect();
                    if a.offset() != 0.0 || parts.is_empty() {
                        parts.push((a.offset() < 0.0, number(a.offset().abs()), None));
                    }
                    Atom::Long(*kind, parts)
                }
            }
        }
    }
}

fn symbol_atom(s: usize, symbols: &Symbols) -> Atom {
    let sym = &symbols.list()[s];
    match sym.kind {
        SymbolKind::Joint { variable, .. } => Atom::Joint(variable + 1),
        SymbolKind::Param => Atom::Param(sym.name.clone()),
    }
}

/// The terms of `e` in the symbolic back end's print order: constants first,
/// then along the chain (by the last symbol a term uses).
pub fn terms(e: &SymExpr, symbols: &Symbols) -> Vec<Term> {
    let mut t: Vec<(&Monomial, f64)> = e.terms().collect();
    t.sort_by(|a, b| {
        let ka = a.0.last_symbol().map_or(-1, |s| s as i64);
        let kb = b.0.last_symbol().map_or(-1, |s| s as i64);
        ka.cmp(&kb).then_with(|| a.0.cmp(b.0))
    });
    t.into_iter()
        .map(|(m, k)| Term {
            negative: k < 0.0,
            coefficient: (m.is_one() || k.abs() != 1.0).then(|| number(k.abs())),
            atoms: m
                .factors()
                .iter()
                .map(|(f, p)| (atom(f, symbols), *p))
                .collect(),
        })
        .collect()
}

/// Whether a matrix of expressions is too long to show as a grid: an entry
/// with more than `max_terms` terms.
pub fn too_long(entries: &[&SymExpr], max_terms: usize) -> bool {
    entries.iter().any(|e| e.len() > max_terms)
}
