//! Code generation: one dependency-free Rust or C function, or a Python
//! module, computing the 4×4 matrix of a symbolic result.
//!
//! Each entry is factored greedily (the factor common to most terms first,
//! a multivariate Horner scheme), the pieces are hash-consed into one DAG for
//! all entries, and every piece used more than once becomes a local; every
//! sine and cosine is computed once.
//!
//! The nested form ([`super::NestedFk`]) is generated the same way, over
//! the entries of all its per-joint matrices at once (one DAG, so a sine,
//! cosine or subexpression that two joints share is computed once), then
//! multiplied out as a sequence of 3×4 products `Tk = Tk−1 · Ak` over named
//! intermediates (`a3_01` an entry of A3, `T3_01` one of T3), with the
//! entries that are 0 or 1 propagated instead of multiplied.

use super::poly::{Angle, Factor, Real, SymExpr, SymbolId, Trig};
use super::print::abbreviation;
use super::{NestedFk, SymbolKind, SymbolicFk, Symbols};
use crate::error::{Error, Result};
use crate::escape::{
    c_comment_text, comment_text, python_docstring_text, python_string, Identifiers,
};
use std::collections::{BTreeMap, HashMap};
use std::fmt::Write;

/// A target language.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Language {
    /// One `pub fn NAME(q: &[f64; N], params…) -> [[f64; 4]; 4]`.
    Rust,
    /// One `void NAME(const double *q, params…, double T[4][4])` (needs `<math.h>`).
    C,
    /// A module with `def NAME(q, **params)` returning nested lists, using only `math`.
    Python,
}

/// Rust's keywords, strict and reserved (the Reference, 2024 edition).
const RUST_KEYWORDS: &[&str] = &[
    "as", "break", "const", "continue", "crate", "else", "enum", "extern", "false", "fn", "for",
    "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut", "pub", "ref", "return",
    "self", "Self", "static", "struct", "super", "trait", "true", "type", "unsafe", "use", "where",
    "while", "async", "await", "dyn", "abstract", "become", "box", "do", "final", "macro",
    "override", "priv", "typeof", "unsized", "virtual", "yield", "try", "gen",
];

/// C's keywords (C23, with C99/C11's spellings) and the `<math.h>` functions
/// the generated code calls, which a function of that name would redeclare.
const C_KEYWORDS: &[&str] = &[
    "auto",
    "break",
    "case",
    "char",
    "const",
    "continue",
    "default",
    "do",
    "double",
    "else",
    "enum",
    "extern",
    "float",
    "for",
    "goto",
    "if",
    "inline",
    "int",
    "long",
    "register",
    "restrict",
    "return",
    "short",
    "signed",
    "sizeof",
    "static",
    "struct",
    "switch",
    "typedef",
    "union",
    "unsigned",
    "void",
    "volatile",
    "while",
    "alignas",
    "alignof",
    "bool",
    "constexpr",
    "false",
    "nullptr",
    "static_assert",
    "thread_local",
    "true",
    "typeof",
    "typeof_unqual",
    "_Alignas",
    "_Alignof",
    "_Atomic",
    "_BitInt",
    "_Bool",
    "_Complex",
    "_Decimal128",
    "_Decimal32",
    "_Decimal64",
    "_Generic",
    "_Imaginary",
    "_Noreturn",
    "_Static_assert",
    "_Thread_local",
    "sin",
    "cos",
    "sqrt",
    "main",
];

/// Python's keywords (3.12, soft keywords included) and the module-level
/// names the generated module defines or imports.
const PYTHON_KEYWORDS: &[&str] = &[
    "False", "None", "True", "and", "as", "assert", "async", "await", "break", "class", "continue",
    "def", "del", "elif", "else", "except", "finally", "for", "from", "global", "if", "import",
    "in", "is", "lambda", "nonlocal", "not", "or", "pass", "raise", "return", "try", "while",
    "with", "yield", "match", "case", "type", "_", "math", "PARAMS",
];

impl Language {
    /// `Rust`, `C` or `Python`.
    pub fn name(self) -> &'static str {
        match self {
            Language::Rust => "Rust",
            Language::C => "C",
            Language::Python => "Python",
        }
    }

    /// Checks that `name` can name the generated function in this language:
    /// ASCII letters, digits and `_`, not starting with a digit, and no
    /// keyword of the language (nor a name the generated code itself uses,
    /// such as C's `sin` or Python's `math`). C's reserved identifiers
    /// (`__x`, `_X`) and `_` alone are refused too.
    ///
    /// ```
    /// use fwdkin::symbolic::Language;
    /// assert!(Language::Rust.check_function_name("fk").is_ok());
    /// let e = Language::Rust.check_function_name("fn").unwrap_err().to_string();
    /// assert!(e.contains("'fn' is a Rust keyword"), "{e}");
    /// assert!(Language::C.check_function_name("fn").is_ok()); // no keyword of C
    /// assert!(Language::Python.check_function_name("lambda").is_err());
    /// ```
    pub fn check_function_name(self, name: &str) -> Result<()> {
        let shaped = name
            .chars()
            .next()
            .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
            && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
        let lang = self.name();
        if !shaped {
            return Err(Error::unsupported(
                format!(
                    "'{}' is not a {lang} identifier (ASCII letters, digits and '_', not starting \
                     with a digit)",
                    crate::escape::terminal_text(name)
                ),
                "it cannot name the generated function",
            ));
        }
        let keywords = match self {
            Language::Rust => RUST_KEYWORDS,
            Language::C => C_KEYWORDS,
            Language::Python => PYTHON_KEYWORDS,
        };
        if keywords.contains(&name) || name == "_" {
            return Err(Error::unsupported(
                format!("'{name}' is a {lang} keyword or a name the generated code uses"),
                "it cannot name the generated function",
            ));
        }
        let c_reserved = name.starts_with("__")
            || (name.starts_with('_') && name[1..].starts_with(|c: char| c.is_ascii_uppercase()));
        if self == Language::C && c_reserved {
            return Err(Error::unsupported(
                format!("'{name}' is reserved in C (identifiers starting with '__' or '_' and a capital)"),
                "it cannot name the generated function",
            ));
        }
        Ok(())
    }
}

#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
enum Leaf {
    Trig(Angle, Trig),
    Symbol(SymbolId),
}

#[derive(Clone, Debug, PartialEq, Eq, Hash)]
enum Node {
    Num(Real),
    Leaf(usize),
    /// `k · Π children` (k ≠ 0).
    Mul(Real, Vec<usize>),
    /// `Σ children`.
    Add(Vec<usize>),
}

#[derive(Default)]
struct Dag {
    leaves: Vec<Leaf>,
    leaf_index: HashMap<Leaf, usize>,
    nodes: Vec<Node>,
    index: HashMap<Node, usize>,
}

type Terms = Vec<(f64, Vec<usize>)>;

impl Dag {
    fn intern(&mut self, n: Node) -> usize {
        if let Some(&i) = self.index.get(&n) {
            return i;
        }
        self.nodes.push(n.clone());
        self.index.insert(n, self.nodes.len() - 1);
        self.nodes.len() - 1
    }

    fn leaf(&mut self, l: Leaf) -> usize {
        if let Some(&i) = self.leaf_index.get(&l) {
            return i;
        }
        self.leaves.push(l.clone());
        self.leaf_index.insert(l, self.leaves.len() - 1);
        self.leaves.len() - 1
    }

    fn terms_of(&mut self, e: &SymExpr) -> Terms {
        e.terms()
            .map(|(m, k)| {
                let mut ls = Vec::new();
                for (f, p) in m.factors() {
                    let l = match f {
                        Factor::Symbol(s) => Leaf::Symbol(*s),
                        Factor::Trig(a, t) => Leaf::Trig(a.clone(), *t),
                    };
                    let id = self.leaf(l);
                    ls.extend(std::iter::repeat_n(id, *p as usize));
                }
                (k, ls)
            })
            .collect()
    }

    /// `k · Π nodes`, flattening products.
    fn mul(&mut self, k: f64, factors: Vec<usize>) -> usize {
        let mut k = k;
        let mut flat = Vec::new();
        for f in factors {
            match &self.nodes[f] {
                Node::Mul(c, xs) => {
                    k *= c.get();
                    flat.extend(xs.iter().copied());
                }
                Node::Num(c) => k *= c.get(),
                _ => flat.push(f),
            }
        }
        if flat.is_empty() || k == 0.0 {
            return self.intern(Node::Num(Real::new(k)));
        }
        flat.sort_unstable();
        if k == 1.0 && flat.len() == 1 {
            return flat[0];
        }
        self.intern(Node::Mul(Real::new(k), flat))
    }

    fn product(&mut self, k: f64, leaves: &[usize]) -> usize {
        let nodes = leaves.iter().map(|&l| self.intern(Node::Leaf(l))).collect();
        self.mul(k, nodes)
    }

    fn add(&mut self, parts: Vec<usize>) -> usize {
        let mut flat = Vec::new();
        for p in parts {
            match &self.nodes[p] {
                Node::Add(xs) => flat.extend(xs.iter().copied()),
                _ => flat.push(p),
            }
        }
        if flat.len() == 1 {
            return flat[0];
        }
        self.intern(Node::Add(flat))
    }

    /// Greedy factoring: pull out the leaf common to most terms, recursively.
    fn build(&mut self, terms: Terms) -> usize {
        match terms.len() {
            0 => return self.intern(Node::Num(Real::new(0.0))),
            1 => return self.product(terms[0].0, &terms[0].1),
            _ => {}
        }
        if terms.iter().all(|(k, _)| *k < 0.0) {
            let neg = terms.into_iter().map(|(k, l)| (-k, l)).collect();
            let inner = self.build(neg);
            return self.mul(-1.0, vec![inner]);
        }
        let mut count: BTreeMap<usize, usize> = BTreeMap::new();
        for (_, ls) in &terms {
            let mut seen = ls.clone();
            seen.dedup();
            for l in seen {
                *count.entry(l).or_insert(0) += 1;
            }
        }
        let best = count
            .iter()
            .max_by(|a, b| a.1.cmp(b.1).then(b.0.cmp(a.0)))
            .map(|(&l, &c)| (l, c));
        let Some((leaf, n)) = best.filter(|&(_, c)| c >= 2) else {
            let parts = terms.iter().map(|(k, ls)| self.product(*k, ls)).collect();
            return self.add(parts);
        };
        let _ = n;
        let (mut with, mut without) = (Vec::new(), Vec::new());
        for (k, mut ls) in terms {
            match ls.iter().position(|&l| l == leaf) {
                Some(i) => {
                    ls.remove(i);
                    with.push((k, ls));
                }
                None => without.push((k, ls)),
            }
        }
        let inner = self.build(with);
        let leaf_node = self.intern(Node::Leaf(leaf));
        let factored = self.mul(1.0, vec![leaf_node, inner]);
        if without.is_empty() {
            return factored;
        }
        let rest = self.build(without);
        self.add(vec![factored, rest])
    }
}

/// Whether `s` has the shape of a generated local (`s12`, `c1_10`, `sa3`,
/// `t7`, and the nested form's `a3_01`, `T3_01`).
fn local_shaped(s: &str) -> bool {
    if let Some(rest) = s.strip_prefix(['a', 'T']) {
        if let Some((k, ij)) = rest.split_once('_') {
            let digits = |x: &str| !x.is_empty() && x.chars().all(|c| c.is_ascii_digit());
            if digits(k) && digits(ij) {
                return true;
            }
        }
    }
    let mut c = s.chars();
    match c.next() {
        Some('s' | 'c' | 't') => {}
        _ => return false,
    }
    let rest: String = c.collect();
    let rest = rest.strip_prefix('a').unwrap_or(&rest);
    rest.chars().all(|c| c.is_ascii_digit() || c == '_')
}

/// Identifiers for the parameters: the name where it is a safe identifier,
/// else a sanitised `p_` form, unique (see [`Identifiers`]).
fn param_idents(symbols: &Symbols, fn_name: &str) -> HashMap<SymbolId, String> {
    let mut ids = Identifiers::new([fn_name]);
    symbols
        .params()
        .map(|(id, s)| (id, ids.make(&s.name, local_shaped)))
        .collect()
}

/// What the generated function computes: the product of `factors` (one
/// matrix for the expanded form), over one symbol table.
struct Source<'a> {
    model: &'a str,
    frame: &'a str,
    variables: &'a [String],
    symbols: &'a Symbols,
    factors: Vec<&'a [[SymExpr; 4]; 4]>,
}

impl Source<'_> {
    fn dof(&self) -> usize {
        self.variables.len()
    }
}

struct Emitter<'a> {
    fk: &'a Source<'a>,
    dag: Dag,
    params: HashMap<SymbolId, String>,
    leaf_names: Vec<String>,
    temp_names: HashMap<usize, String>,
}

fn literal(v: f64) -> String {
    let s = format!("{v:?}");
    if s.contains(['.', 'e']) {
        s
    } else {
        format!("{s}.0")
    }
}

impl Emitter<'_> {
    fn symbol_code(&self, s: SymbolId) -> String {
        match self.fk.symbols.list()[s].kind {
            SymbolKind::Joint { variable, .. } => format!("q[{variable}]"),
            SymbolKind::Param => self.params[&s].clone(),
        }
    }

    fn angle_code(&self, a: &Angle) -> String {
        let mut out = String::new();
        for (i, (s, k)) in a.terms().enumerate() {
            let x = self.symbol_code(s);
            let body = if k.abs() == 1.0 {
                x
            } else {
                format!("{} * {x}", literal(k.abs()))
            };
            match (i, k < 0.0) {
                (0, true) => write!(out, "-{body}").unwrap(),
                (0, false) => out.push_str(&body),
                (_, true) => write!(out, " - {body}").unwrap(),
                (_, false) => write!(out, " + {body}").unwrap(),
            }
        }
        if a.offset() != 0.0 {
            let sign = if a.offset() < 0.0 { '-' } else { '+' };
            write!(out, " {sign} {}", literal(a.offset().abs())).unwrap();
        }
        out
    }

    /// Names of the trig leaves: `s12`, `c1`, or numbered `sa3` for other angles.
    fn name_leaves(&mut self) {
        let dof = self.fk.dof();
        let mut other: BTreeMap<Angle, usize> = BTreeMap::new();
        self.leaf_names = self
            .dag
            .leaves
            .iter()
            .map(|l| match l {
                Leaf::Symbol(s) => self.symbol_code(*s),
                Leaf::Trig(a, t) => {
                    let p = if *t == Trig::Sin { "s" } else { "c" };
                    match abbreviation(a, self.fk.symbols) {
                        Some(j) => {
                            let sep = if dof < 10 { "" } else { "_" };
                            let label: Vec<String> = j.iter().map(|x| x.to_string()).collect();
                            format!("{p}{}", label.join(sep))
                        }
                        None => {
                            let n = other.len();
                            let n = *other.entry(a.clone()).or_insert(n);
                            format!("{p}a{n}")
                        }
                    }
                }
            })
            .collect();
    }

    /// `(text, precedence)`: 0 sum, 1 product or negation, 2 atom.
    fn render(&self, n: usize, top: bool) -> (String, u8) {
        if !top {
            if let Some(t) = self.temp_names.get(&n) {
                return (t.clone(), 2);
            }
        }
        match &self.dag.nodes[n] {
            Node::Num(v) => {
                let v = v.get();
                if v < 0.0 {
                    (format!("-{}", literal(-v)), 1)
                } else {
                    (literal(v), 2)
                }
            }
            Node::Leaf(l) => (self.leaf_names[*l].clone(), 2),
            Node::Mul(k, xs) => {
                let (s, neg) = self.render_product(k.get(), xs);
                if neg {
                    (format!("-{s}"), 1)
                } else {
                    (s, 1)
                }
            }
            Node::Add(xs) => {
                let mut out = String::new();
                for (i, &x) in xs.iter().enumerate() {
                    let (body, neg) = match &self.dag.nodes[x] {
                        Node::Mul(k, ys) if !self.temp_names.contains_key(&x) => {
                            self.render_product(k.get(), ys)
                        }
                        Node::Num(v) if v.get() < 0.0 => (literal(-v.get()), true),
                        _ => (self.render(x, false).0, false),
                    };
                    match (i, neg) {
                        (0, true) => write!(out, "-{body}").unwrap(),
                        (0, false) => out.push_str(&body),
                        (_, true) => write!(out, " - {body}").unwrap(),
                        (_, false) => write!(out, " + {body}").unwrap(),
                    }
                }
                (out, 0)
            }
        }
    }

    /// `|k| · Π xs` and whether `k < 0`.
    fn render_product(&self, k: f64, xs: &[usize]) -> (String, bool) {
        let mut parts = Vec::new();
        if k.abs() != 1.0 {
            parts.push(literal(k.abs()));
        }
        for &x in xs {
            let (s, p) = self.render(x, false);
            parts.push(if p < 2 { format!("({s})") } else { s });
        }
        (parts.join(" * "), k < 0.0)
    }
}

/// Generates the code of `fk` in `lang`, the function called `name`; a
/// `name` that cannot name a function in `lang` is refused
/// ([`Language::check_function_name`]), never silently renamed.
///
/// Every name from the model reaches the code escaped (see
/// [`crate::escape`]): as an identifier sanitised and made unique, as comment
/// or docstring text that cannot close it, as a string literal that
/// evaluates to the name.
pub fn generate(fk: &SymbolicFk, lang: Language, name: &str) -> Result<String> {
    let source = Source {
        model: &fk.model,
        frame: &fk.frame,
        variables: &fk.variables,
        symbols: &fk.symbols,
        factors: vec![&fk.matrix],
    };
    emit(&source, lang, name)
}

/// Generates the code of the nested form `n`: one function that computes
/// each per-joint matrix and multiplies them in order (see the module docs).
pub fn generate_nested(n: &NestedFk, lang: Language, name: &str) -> Result<String> {
    let empty = Symbols::default();
    let source = Source {
        model: &n.model,
        frame: &n.frame,
        variables: &n.variables,
        symbols: n.factors.first().map_or(&empty, |f| &f.symbols),
        factors: n.factors.iter().map(|f| &f.matrix).collect(),
    };
    emit(&source, lang, name)
}

/// A value in the nested product: a number, or a number times a local (or
/// leaf) by name.
#[derive(Clone, Debug, PartialEq)]
enum Val {
    Num(f64),
    Term(f64, String),
}

/// Writes `let NAME = EXPR;` in `lang`.
fn local(body: &mut String, lang: Language, name: &str, e: &str) {
    let ind = "    ";
    match lang {
        Language::Rust => writeln!(body, "{ind}let {name} = {e};").unwrap(),
        Language::C => writeln!(body, "{ind}const double {name} = {e};").unwrap(),
        Language::Python => writeln!(body, "{ind}{name} = {e}").unwrap(),
    }
}

/// `Σ_m t[m] · a[m] + extra`, folded: products with 0 vanish, products with
/// numbers scale, and a result that is a number or one name needs no local.
/// `Ok(val)` when no local is needed, else `Err(expression)`.
fn dot<'a>(pairs: &[(&'a Val, &'a Val)], extra: &'a Val) -> std::result::Result<Val, String> {
    let mut constant = 0.0;
    let mut terms: Vec<(f64, Vec<&'a str>)> = Vec::new();
    let mut push = |k: f64, names: Vec<&'a str>| {
        if k == 0.0 {
            return;
        }
        if names.is_empty() {
            constant += k;
        } else {
            terms.push((k, names));
        }
    };
    for (x, y) in pairs {
        match (x, y) {
            (Val::Num(a), Val::Num(b)) => push(a * b, vec![]),
            (Val::Num(a), Val::Term(k, n)) | (Val::Term(k, n), Val::Num(a)) => push(a * k, vec![n]),
            (Val::Term(j, m), Val::Term(k, n)) => push(j * k, vec![m, n]),
        }
    }
    match extra {
        Val::Num(a) => push(*a, vec![]),
        Val::Term(k, n) => push(*k, vec![n]),
    }
    if terms.is_empty() {
        return Ok(Val::Num(constant));
    }
    if constant == 0.0 && terms.len() == 1 && terms[0].1.len() == 1 {
        return Ok(Val::Term(terms[0].0, terms[0].1[0].to_string()));
    }
    let mut out = String::new();
    for (i, (k, names)) in terms.iter().enumerate() {
        let mut parts: Vec<String> = Vec::new();
        if k.abs() != 1.0 {
            parts.push(literal(k.abs()));
        }
        parts.extend(names.iter().map(|n| n.to_string()));
        let body = parts.join(" * ");
        match (i, *k < 0.0) {
            (0, true) => write!(out, "-{body}").unwrap(),
            (0, false) => out.push_str(&body),
            (_, true) => write!(out, " - {body}").unwrap(),
            (_, false) => write!(out, " + {body}").unwrap(),
        }
    }
    if constant != 0.0 {
        let sign = if constant < 0.0 { '-' } else { '+' };
        write!(out, " {sign} {}", literal(constant.abs())).unwrap();
    }
    Err(out)
}

fn emit(fk: &Source, lang: Language, name: &str) -> Result<String> {
    lang.check_function_name(name)?;
    // Comment text per language: nothing a name holds can end the comment.
    let doc_text = |s: &str| match lang {
        Language::Rust => comment_text(s),
        Language::C => c_comment_text(s),
        Language::Python => python_docstring_text(s),
    };
    let mut dag = Dag::default();
    // Per factor, the roots of its entries (the last row of a pose is constant).
    let rows = if fk.factors.len() == 1 { 4 } else { 3 };
    let mut factor_roots = Vec::with_capacity(fk.factors.len());
    for m in &fk.factors {
        let mut roots = [[0usize; 4]; 4];
        for (i, row) in m.iter().enumerate().take(rows) {
            for (j, e) in row.iter().enumerate() {
                let terms = dag.terms_of(e);
                roots[i][j] = dag.build(terms);
            }
        }
        factor_roots.push(roots);
    }
    let params = param_idents(fk.symbols, name);
    let mut em = Emitter {
        fk,
        dag,
        params,
        leaf_names: Vec::new(),
        temp_names: HashMap::new(),
    };
    em.name_leaves();
    // Uses of each node, from the roots down; a node used twice becomes a local.
    let mut uses = vec![0usize; em.dag.nodes.len()];
    let mut seen = vec![false; em.dag.nodes.len()];
    let mut stack: Vec<usize> = factor_roots
        .iter()
        .flat_map(|r| r.iter().take(rows).flatten().copied())
        .collect();
    for &r in &stack {
        uses[r] += 1;
    }
    while let Some(n) = stack.pop() {
        if std::mem::replace(&mut seen[n], true) {
            continue;
        }
        if let Node::Mul(_, xs) | Node::Add(xs) = &em.dag.nodes[n] {
            for &x in xs {
                uses[x] += 1;
                stack.push(x);
            }
        }
    }
    let mut temps = Vec::new();
    for (n, node) in em.dag.nodes.iter().enumerate() {
        // The nested form keeps `k · x` as a term of its products, no local.
        let scaled_leaf = rows == 3 && matches!(node, Node::Mul(_, xs) if xs.len() == 1);
        if seen[n] && uses[n] >= 2 && matches!(node, Node::Mul(..) | Node::Add(..)) && !scaled_leaf
        {
            temps.push(n);
        }
    }
    for (i, &n) in temps.iter().enumerate() {
        em.temp_names.insert(n, format!("t{i}"));
    }
    // Trig leaves in use, grouped by angle (sin_cos once in Rust).
    let mut angles: BTreeMap<Angle, [Option<String>; 2]> = BTreeMap::new();
    for (l, leaf) in em.dag.leaves.iter().enumerate() {
        if let Leaf::Trig(a, t) = leaf {
            angles.entry(a.clone()).or_default()[(*t == Trig::Sin) as usize] =
                Some(em.leaf_names[l].clone());
        }
    }
    let mut body = String::new();
    let ind = "    ";
    for (a, [c, s]) in &angles {
        let x = em.angle_code(a);
        match lang {
            Language::Rust => {
                let plain = a.terms().count() == 1 && a.terms().all(|(_, k)| k == 1.0);
                let recv = if plain && a.offset() == 0.0 {
                    x.clone()
                } else {
                    format!("({x})")
                };
                match (s, c) {
                    (Some(s), Some(c)) => {
                        writeln!(body, "{ind}let ({s}, {c}) = {recv}.sin_cos();").unwrap()
                    }
                    (Some(s), None) => writeln!(body, "{ind}let {s} = {recv}.sin();").unwrap(),
                    (None, Some(c)) => writeln!(body, "{ind}let {c} = {recv}.cos();").unwrap(),
                    (None, None) => {}
                }
            }
            Language::C | Language::Python => {
                let (decl, end, pre) = match lang {
                    Language::C => ("const double ", ";", ""),
                    _ => ("", "", "math."),
                };
                if let Some(s) = s {
                    writeln!(body, "{ind}{decl}{s} = {pre}sin({x}){end}").unwrap();
                }
                if let Some(c) = c {
                    writeln!(body, "{ind}{decl}{c} = {pre}cos({x}){end}").unwrap();
                }
            }
        }
    }
    for &n in &temps {
        let t = &em.temp_names[&n];
        let (e, _) = em.render(n, true);
        local(&mut body, lang, t, &e);
    }
    // The expanded form returns its entries; the nested form multiplies its
    // factors out over named intermediates first.
    let entry: Box<dyn Fn(usize, usize) -> String> = if fk.factors.len() == 1 {
        let roots = factor_roots[0];
        let em = &em;
        Box::new(move |i, j| em.render(roots[i][j], false).0)
    } else {
        let one = |i: usize, j: usize| Val::Num(if i == j { 1.0 } else { 0.0 });
        let mut t: [[Val; 4]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| one(i, j)));
        for (k, roots) in factor_roots.iter().enumerate() {
            let mut a: [[Val; 4]; 3] =
                std::array::from_fn(|_| std::array::from_fn(|_| Val::Num(0.0)));
            for i in 0..3 {
                for j in 0..4 {
                    let root = roots[i][j];
                    // `k · x` with x an atom is kept as a term, not a local.
                    let scaled = match &em.dag.nodes[root] {
                        Node::Mul(c, xs) if xs.len() == 1 && !em.temp_names.contains_key(&root) => {
                            let (x, prec) = em.render(xs[0], false);
                            (prec == 2).then(|| Val::Term(c.get(), x))
                        }
                        _ => None,
                    };
                    let (e, prec) = em.render(root, false);
                    a[i][j] = match (fk.factors[k][i][j].as_constant(), scaled) {
                        (Some(v), _) => Val::Num(v),
                        (None, Some(v)) => v,
                        (None, None) if prec == 2 => Val::Term(1.0, e),
                        (None, None) => {
                            let n = format!("a{k}_{i}{j}");
                            local(&mut body, lang, &n, &e);
                            Val::Term(1.0, n)
                        }
                    };
                }
            }
            let zero = Val::Num(0.0);
            let mut next: [[Val; 4]; 3] =
                std::array::from_fn(|_| std::array::from_fn(|_| zero.clone()));
            for i in 0..3 {
                for j in 0..4 {
                    let pairs: Vec<(&Val, &Val)> = (0..3).map(|m| (&t[i][m], &a[m][j])).collect();
                    let extra = if j == 3 { &t[i][3] } else { &zero };
                    next[i][j] = match dot(&pairs, extra) {
                        Ok(v) => v,
                        Err(e) => {
                            let n = format!("T{k}_{i}{j}");
                            local(&mut body, lang, &n, &e);
                            Val::Term(1.0, n)
                        }
                    };
                }
            }
            t = next;
        }
        Box::new(move |i, j| {
            let v = if i < 3 { t[i][j].clone() } else { one(i, j) };
            match v {
                Val::Num(x) if x < 0.0 => format!("-{}", literal(-x)),
                Val::Num(x) => literal(x),
                Val::Term(1.0, n) => n,
                Val::Term(-1.0, n) => format!("-{n}"),
                Val::Term(k, n) if k < 0.0 => format!("-{} * {n}", literal(-k)),
                Val::Term(k, n) => format!("{} * {n}", literal(k)),
            }
        })
    };
    let dof = fk.dof();
    let raw_vars = fk.variables.join(", ");
    let vars = doc_text(&raw_vars);
    let param_list: Vec<(String, Option<f64>, String)> = fk
        .symbols
        .params()
        .map(|(id, s)| (em.params[&id].clone(), s.value, s.name.clone()))
        .collect();
    let values: Vec<String> = param_list
        .iter()
        .map(|(ident, v, _)| match v {
            Some(v) => format!("{ident} = {v:?}"),
            None => format!("{ident} (no value)"),
        })
        .collect();
    let nested = if fk.factors.len() == 1 {
        String::new()
    } else {
        format!(
            " (nested form: the product of {} per-joint matrices)",
            fk.factors.len()
        )
    };
    let doc = format!(
        "Forward kinematics of '{}': world_T_{} as a row-major 4x4 matrix{nested}, generated by `fwdkin symbolic`.",
        doc_text(fk.model),
        doc_text(fk.frame)
    );
    let qdoc = format!("q: the {dof} joint values in model order ({vars}), rad or m.");
    let pdoc = if values.is_empty() {
        String::new()
    } else {
        format!("Parameters (model values): {}.", values.join(", "))
    };
    let mut out = String::new();
    match lang {
        Language::Rust => {
            writeln!(out, "/// {doc}\n///\n/// {qdoc}").unwrap();
            if !pdoc.is_empty() {
                writeln!(out, "/// {pdoc}").unwrap();
            }
            let q = if dof == 0 { "_q" } else { "q" };
            let mut args = vec![format!("{q}: &[f64; {dof}]")];
            args.extend(param_list.iter().map(|(i, _, _)| format!("{i}: f64")));
            writeln!(
                out,
                "#[rustfmt::skip]\n#[allow(clippy::all, unused_variables, non_snake_case)]"
            )
            .unwrap();
            writeln!(
                out,
                "pub fn {name}({}) -> [[f64; 4]; 4] {{",
                args.join(", ")
            )
            .unwrap();
            out.push_str(&body);
            writeln!(out, "{ind}[").unwrap();
            for i in 0..4 {
                let row: Vec<String> = (0..4).map(|j| entry(i, j)).collect();
                writeln!(out, "{ind}{ind}[{}],", row.join(", ")).unwrap();
            }
            writeln!(out, "{ind}]\n}}").unwrap();
        }
        Language::C => {
            writeln!(out, "#include <math.h>\n").unwrap();
            writeln!(out, "/* {doc}\n * {qdoc}").unwrap();
            if !pdoc.is_empty() {
                writeln!(out, " * {pdoc}").unwrap();
            }
            writeln!(out, " * The result is written to T. */").unwrap();
            let mut args = vec!["const double *q".to_string()];
            args.extend(param_list.iter().map(|(i, _, _)| format!("double {i}")));
            args.push("double T[4][4]".into());
            writeln!(out, "void {name}({})\n{{", args.join(", ")).unwrap();
            let uses_q = fk
                .symbols
                .list()
                .iter()
                .any(|s| matches!(s.kind, SymbolKind::Joint { .. }));
            if !uses_q {
                writeln!(out, "{ind}(void)q;").unwrap();
            }
            out.push_str(&body);
            for i in 0..4 {
                for j in 0..4 {
                    writeln!(out, "{ind}T[{i}][{j}] = {};", entry(i, j)).unwrap();
                }
            }
            out.push_str("}\n");
        }
        Language::Python => {
            writeln!(out, "\"\"\"{doc}\"\"\"\n\nimport math\n").unwrap();
            let defaults: Vec<String> = param_list
                .iter()
                .map(|(_, v, n)| match v {
                    Some(v) => format!("{}: {}", python_string(n), literal(*v)),
                    None => format!("{}: None", python_string(n)),
                })
                .collect();
            writeln!(out, "PARAMS = {{{}}}\n\n", defaults.join(", ")).unwrap();
            writeln!(out, "def {name}(q, **params):").unwrap();
            writeln!(
                out,
                "{ind}\"\"\"world_T_{} as nested lists (row-major 4x4).\n\n{ind}{qdoc}\n{ind}params: the symbolic parameters by name; defaults in PARAMS.\n{ind}\"\"\"",
                doc_text(fk.frame)
            )
            .unwrap();
            writeln!(out, "{ind}if len(q) != {dof}:").unwrap();
            writeln!(
                out,
                "{ind}{ind}raise ValueError({} + str(len(q)))",
                python_string(&format!("expected {dof} joint values ({raw_vars}), got "))
            )
            .unwrap();
            writeln!(out, "{ind}unknown = sorted(set(params) - set(PARAMS))").unwrap();
            writeln!(out, "{ind}if unknown:").unwrap();
            writeln!(
                out,
                "{ind}{ind}raise TypeError(\"unknown parameters: \" + \", \".join(unknown))"
            )
            .unwrap();
            for (ident, _, n) in &param_list {
                let key = python_string(n);
                writeln!(out, "{ind}{ident} = params.get({key}, PARAMS[{key}])").unwrap();
                writeln!(out, "{ind}if {ident} is None:").unwrap();
                writeln!(
                    out,
                    "{ind}{ind}raise TypeError({})",
                    python_string(&format!("parameter {n} has no value: pass {n}=..."))
                )
                .unwrap();
            }
            out.push_str(&body);
            writeln!(out, "{ind}return [").unwrap();
            for i in 0..4 {
                let row: Vec<String> = (0..4).map(|j| entry(i, j)).collect();
                writeln!(out, "{ind}{ind}[{}],", row.join(", ")).unwrap();
            }
            writeln!(out, "{ind}]").unwrap();
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn literals_are_valid_in_every_language() {
        assert_eq!(literal(2.0), "2.0");
        assert_eq!(literal(0.4318), "0.4318");
        assert_eq!(literal(1e-7), "1e-7");
        assert_eq!(literal(1e20), "1e20");
    }

    #[test]
    fn names_that_would_clash_with_locals_get_a_prefix() {
        assert!(local_shaped("s12") && local_shaped("c1_10") && local_shaped("sa3"));
        assert!(local_shaped("t0") && local_shaped("a3_01") && local_shaped("T12_23"));
        assert!(!local_shaped("l1") && !local_shaped("d3") && !local_shaped("shoulder"));
        assert!(!local_shaped("a1") && !local_shaped("T") && !local_shaped("a_1"));
    }

    #[test]
    fn greedy_factoring_shares_the_common_factor() {
        // a·x + a·y + b → a·(x + y) + b: one Mul over a leaf and a sum.
        let mut dag = Dag::default();
        let (a, x, y, b) = (0, 1, 2, 3);
        let root = dag.build(vec![(1.0, vec![a, x]), (1.0, vec![a, y]), (1.0, vec![b])]);
        let Node::Add(parts) = &dag.nodes[root] else {
            panic!("{:?}", dag.nodes[root])
        };
        assert_eq!(parts.len(), 2);
        let Node::Mul(k, xs) = &dag.nodes[parts[0]] else {
            panic!()
        };
        assert_eq!(k.get(), 1.0);
        assert_eq!(xs.len(), 2);
        assert!(
            matches!(dag.nodes[xs[1]], Node::Add(_)) || matches!(dag.nodes[xs[0]], Node::Add(_))
        );
    }
}
