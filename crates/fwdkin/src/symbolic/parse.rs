//! The textbook notation, read back: `−l1s1 − l2s12`, `c1(c2c4s5 + s2c5)`,
//! `d0 + d1 − θ3 − d3`, and a student's `cos(q1)*l1 + l2*cos(q1+q2)`.
//! For writing a textbook's result down in a test and comparing it with the
//! computed one term by term, and for checking an answer (`fwdkin explain
//! --check`). One parser, two meanings: exact ([`SymExpr`], when the text is
//! a polynomial in the symbols and in sines and cosines of linear angles) and
//! numeric (any expression, `sqrt` and powers of sums included).
//!
//! The exact reading runs in two passes: the first checks the syntax and the
//! names without building anything (linear in the text), so a typo at the end
//! of a long product is reported at once; the second expands, adding each
//! term in place, within a budget of term multiplications that grows with the
//! length of the text (`work_budget`), so that no input makes it
//! super-linear: `(q1 + q2)` repeated 500 times is refused, not expanded.

use super::poly::{Angle, SymExpr, Trig};
use super::simplify::fold;
use super::{SymbolKind, Symbols};
use crate::error::{Error, Location, Result};

/// What the parser builds its result with.
trait Algebra {
    type V: Clone;
    fn num(&self, v: f64) -> Self::V;
    fn symbol(&self, id: usize) -> Self::V;
    /// `a += sign · b`, in place (a sum of n terms costs n, not n²).
    fn add_to(&self, a: &mut Self::V, b: &Self::V, sign: f64) -> std::result::Result<(), String>;
    fn mul(&self, a: &Self::V, b: &Self::V) -> std::result::Result<Self::V, String>;
    fn neg(&self, a: &Self::V) -> Self::V;
    fn div(&self, a: &Self::V, b: &Self::V) -> std::result::Result<Self::V, String>;
    fn trig(&self, kind: Trig, a: &Self::V) -> std::result::Result<Self::V, String>;
    fn sqrt(&self, a: &Self::V) -> std::result::Result<Self::V, String>;
}

/// Syntax only: names and structure checked, nothing built.
struct Syntax;

impl Algebra for Syntax {
    type V = ();
    fn num(&self, _: f64) {}
    fn symbol(&self, _: usize) {}
    fn add_to(&self, _: &mut (), _: &(), _: f64) -> std::result::Result<(), String> {
        Ok(())
    }
    fn mul(&self, _: &(), _: &()) -> std::result::Result<(), String> {
        Ok(())
    }
    fn neg(&self, _: &()) {}
    fn div(&self, _: &(), _: &()) -> std::result::Result<(), String> {
        Ok(())
    }
    fn trig(&self, _: Trig, _: &()) -> std::result::Result<(), String> {
        Ok(())
    }
    fn sqrt(&self, _: &()) -> std::result::Result<(), String> {
        Ok(())
    }
}

/// How many term multiplications (and term additions) the exact reading of
/// a text of `len` bytes may do: a base for short texts, plus a constant per
/// byte. A sum of products as a textbook (or `fwdkin symbolic`) writes it
/// costs about one per factor, far below this; only products of long sums
/// reach it.
pub(crate) fn work_budget(len: usize) -> usize {
    100_000usize.saturating_add(len.saturating_mul(16))
}

/// Exact: sums of products of symbols and sines and cosines, within a budget
/// of term operations.
struct Exact {
    budget: usize,
    work: std::cell::Cell<usize>,
}

impl Exact {
    /// Charges `n` term operations against the budget.
    fn charge(&self, n: usize) -> std::result::Result<(), String> {
        let w = self.work.get().saturating_add(n);
        self.work.set(w);
        if w > self.budget {
            Err(format!(
                "the expression expands to too many terms (more than {} term operations \
                 for a text of this length; write it with fewer products of sums)",
                self.budget
            ))
        } else {
            Ok(())
        }
    }
}

impl Algebra for Exact {
    type V = SymExpr;
    fn num(&self, v: f64) -> SymExpr {
        SymExpr::constant(v)
    }
    fn symbol(&self, id: usize) -> SymExpr {
        SymExpr::symbol(id)
    }
    fn add_to(&self, a: &mut SymExpr, b: &SymExpr, sign: f64) -> std::result::Result<(), String> {
        self.charge(b.len())?;
        a.add_scaled(sign, b);
        Ok(())
    }
    fn mul(&self, a: &SymExpr, b: &SymExpr) -> std::result::Result<SymExpr, String> {
        self.charge(a.len().saturating_mul(b.len()))?;
        Ok(a * b)
    }
    fn neg(&self, a: &SymExpr) -> SymExpr {
        a.scale(-1.0)
    }
    fn div(&self, a: &SymExpr, b: &SymExpr) -> std::result::Result<SymExpr, String> {
        match b.as_constant() {
            Some(v) if v != 0.0 => Ok(a.scale(1.0 / v)),
            _ => Err("the divisor is not a non-zero number".into()),
        }
    }
    fn trig(&self, kind: Trig, a: &SymExpr) -> std::result::Result<SymExpr, String> {
        let mut terms = Vec::new();
        let mut offset = 0.0;
        for (m, k) in a.terms() {
            match m.factors() {
                [] => offset += k,
                [(super::poly::Factor::Symbol(s), 1)] => terms.push((*s, k)),
                _ => return Err("the angle is not linear in the variables".into()),
            }
        }
        Ok(SymExpr::trig(kind, &Angle::new(terms, offset)))
    }
    fn sqrt(&self, a: &SymExpr) -> std::result::Result<SymExpr, String> {
        match a.as_constant() {
            Some(v) if v >= 0.0 => Ok(SymExpr::constant(v.sqrt())),
            _ => Err("sqrt of a non-constant".into()),
        }
    }
}

/// Numeric: the value at given symbol values.
struct Numeric<'a>(&'a [f64]);

impl Algebra for Numeric<'_> {
    type V = f64;
    fn num(&self, v: f64) -> f64 {
        v
    }
    fn symbol(&self, id: usize) -> f64 {
        self.0.get(id).copied().unwrap_or(f64::NAN)
    }
    fn add_to(&self, a: &mut f64, b: &f64, sign: f64) -> std::result::Result<(), String> {
        *a += sign * b;
        Ok(())
    }
    fn mul(&self, a: &f64, b: &f64) -> std::result::Result<f64, String> {
        Ok(a * b)
    }
    fn neg(&self, a: &f64) -> f64 {
        -a
    }
    fn div(&self, a: &f64, b: &f64) -> std::result::Result<f64, String> {
        Ok(a / b)
    }
    fn trig(&self, kind: Trig, a: &f64) -> std::result::Result<f64, String> {
        Ok(match kind {
            Trig::Cos => a.cos(),
            Trig::Sin => a.sin(),
        })
    }
    fn sqrt(&self, a: &f64) -> std::result::Result<f64, String> {
        Ok(a.sqrt())
    }
}

struct Parser<'a, A: Algebra> {
    text: &'a str,
    chars: Vec<(usize, char)>,
    pos: usize,
    symbols: &'a Symbols,
    alg: &'a A,
    /// How many atoms (groups, function arguments, signs) are open.
    depth: usize,
}

/// How deep groups, function calls and signs may nest: the parser recurses
/// on them, so a bound keeps `((((…))))` of any length from overflowing the
/// stack; hand-written closed forms stay far below it.
pub(crate) const MAX_DEPTH: usize = 64;

/// Parses `text` over `symbols` (see [`super::SymbolicFk::parse`]).
pub fn parse(text: &str, symbols: &Symbols) -> Result<SymExpr> {
    run(text, symbols, &Syntax)?;
    let exact = Exact {
        budget: work_budget(text.len()),
        work: std::cell::Cell::new(0),
    };
    let mut e = run(text, symbols, &exact)?;
    // Folding tries every pair of sines and cosines of a term against its
    // partner (t² pairs of t factors each): charged too, so that a product of
    // a thousand distinct sines and cosines is refused, not simplified for minutes.
    let pairs: usize = e
        .terms()
        .map(|(m, _)| {
            let t = m
                .factors()
                .iter()
                .filter(|(f, p)| *p == 1 && matches!(f, super::poly::Factor::Trig(..)))
                .count();
            t.saturating_mul(t).saturating_mul(m.factors().len())
        })
        .fold(0usize, usize::saturating_add);
    if exact.charge(pairs).is_err() {
        return Err(Error::Parse {
            location: Location::from_offset(None, text, 0),
            message: format!(
                "the expression has too many sines and cosines in one product to simplify \
                 (more than {} term operations for a text of this length)",
                exact.budget
            ),
        });
    }
    fold(&mut e);
    Ok(e)
}

/// The value of `text` when the symbols take `values` (indexed by symbol id).
pub fn eval(text: &str, symbols: &Symbols, values: &[f64]) -> Result<f64> {
    run(text, symbols, &Numeric(values))
}

fn run<A: Algebra>(text: &str, symbols: &Symbols, alg: &A) -> Result<A::V> {
    let mut p = Parser {
        text,
        chars: text.char_indices().collect(),
        pos: 0,
        symbols,
        alg,
        depth: 0,
    };
    let e = p.sum()?;
    p.skip_space();
    if p.pos < p.chars.len() {
        return Err(p.error("expected an operator or the end"));
    }
    Ok(e)
}

impl super::SymbolicFk {
    /// The value of an expression in the notation [`super::SymbolicFk::parse`]
    /// reads, plus `cos(…)`, `sin(…)` and `sqrt(…)` of anything, where the
    /// symbols take `values` (as [`super::SymbolicFk::symbol_values`] gives
    /// them). For expressions that have no exact form (`sqrt(l1^2)`).
    pub fn eval_text(&self, text: &str, values: &[f64]) -> Result<f64> {
        eval(text, &self.symbols, values)
    }
}

fn is_minus(c: char) -> bool {
    c == '-' || c == '−'
}

impl<A: Algebra> Parser<'_, A> {
    fn error(&self, what: &str) -> Error {
        let offset = self.chars.get(self.pos).map_or(self.text.len(), |c| c.0);
        let found = self
            .chars
            .get(self.pos)
            .map_or("the end".to_string(), |c| format!("'{}'", c.1));
        Error::Parse {
            location: Location::from_offset(None, self.text, offset),
            message: format!("{what}, found {found}"),
        }
    }

    fn error_at(&mut self, start: usize, what: &str) -> Error {
        self.pos = start;
        self.error(what)
    }

    fn peek(&self) -> Option<char> {
        self.chars.get(self.pos).map(|c| c.1)
    }

    fn skip_space(&mut self) {
        while self.peek().is_some_and(char::is_whitespace) {
            self.pos += 1;
        }
    }

    fn sum(&mut self) -> Result<A::V> {
        self.skip_space();
        let mut e = self.product()?;
        loop {
            self.skip_space();
            match self.peek() {
                Some(c) if c == '+' || is_minus(c) => {
                    let op = self.pos;
                    self.pos += 1;
                    let b = self.product()?;
                    let sign = if c == '+' { 1.0 } else { -1.0 };
                    if let Err(m) = self.alg.add_to(&mut e, &b, sign) {
                        return Err(self.error_at(op, &m));
                    }
                }
                _ => return Ok(e),
            }
        }
    }

    fn product(&mut self) -> Result<A::V> {
        self.skip_space();
        let mut e = self.power()?;
        loop {
            self.skip_space();
            match self.peek() {
                Some('*' | '·' | '⋅') => {
                    let op = self.pos;
                    self.pos += 1;
                    let b = self.power()?;
                    e = self.alg.mul(&e, &b).map_err(|m| self.error_at(op, &m))?;
                }
                Some('/') => {
                    self.pos += 1;
                    self.skip_space();
                    let start = self.pos;
                    let b = self.power()?;
                    e = match self.alg.div(&e, &b) {
                        Ok(v) => v,
                        Err(m) => return Err(self.error_at(start, &m)),
                    };
                }
                Some(c) if c.is_alphanumeric() || c == '(' || c == '.' => {
                    let start = self.pos;
                    let b = self.power()?;
                    e = self.alg.mul(&e, &b).map_err(|m| self.error_at(start, &m))?;
                }
                _ => return Ok(e),
            }
        }
    }

    fn power(&mut self) -> Result<A::V> {
        let start = self.pos;
        let base = self.atom()?;
        let n = match self.peek() {
            Some('²') => {
                self.pos += 1;
                2
            }
            Some('³') => {
                self.pos += 1;
                3
            }
            Some('^') => {
                self.pos += 1;
                let start = self.pos;
                while self.peek().is_some_and(|c| c.is_ascii_digit()) {
                    self.pos += 1;
                }
                let digits: String = self.chars[start..self.pos].iter().map(|c| c.1).collect();
                match digits.parse::<u32>() {
                    Ok(n) if n <= 64 => n,
                    _ => return Err(self.error("expected a power from 0 to 64")),
                }
            }
            _ => 1,
        };
        let mut e = self.alg.num(1.0);
        for _ in 0..n {
            e = self
                .alg
                .mul(&e, &base)
                .map_err(|m| self.error_at(start, &m))?;
        }
        Ok(e)
    }

    /// `( sum )`, after a function name or as a group.
    fn group(&mut self) -> Result<A::V> {
        self.skip_space();
        if self.peek() != Some('(') {
            return Err(self.error("expected '('"));
        }
        self.pos += 1;
        let e = self.sum()?;
        self.skip_space();
        if self.peek() != Some(')') {
            return Err(self.error("expected ')'"));
        }
        self.pos += 1;
        Ok(e)
    }

    fn atom(&mut self) -> Result<A::V> {
        self.skip_space();
        if self.depth >= MAX_DEPTH {
            return Err(self.error(&format!(
                "expression nested too deeply (more than {MAX_DEPTH} levels of parentheses, \
                 functions or signs)"
            )));
        }
        self.depth += 1;
        let e = self.atom_within_depth();
        self.depth -= 1;
        e
    }

    /// `(1,2,10)`: the joints of an abbreviation with ten joints or more.
    fn joint_list(&mut self) -> Result<Vec<usize>> {
        self.pos += 1; // '('
        let mut out = Vec::new();
        loop {
            self.skip_space();
            let start = self.pos;
            while self.peek().is_some_and(|c| c.is_ascii_digit()) {
                self.pos += 1;
            }
            let digits: String = self.chars[start..self.pos].iter().map(|c| c.1).collect();
            match digits.parse::<usize>() {
                Ok(n) => out.push(n),
                Err(_) => return Err(self.error("expected a joint number")),
            }
            self.skip_space();
            match self.peek() {
                Some(',') => self.pos += 1,
                Some(')') => {
                    self.pos += 1;
                    return Ok(out);
                }
                _ => return Err(self.error("expected ',' or ')'")),
            }
        }
    }

    fn atom_within_depth(&mut self) -> Result<A::V> {
        let Some(c) = self.peek() else {
            return Err(self.error("expected a term"));
        };
        if is_minus(c) || c == '+' {
            self.pos += 1;
            let e = self.power()?;
            return Ok(if c == '+' { e } else { self.alg.neg(&e) });
        }
        if c == '(' {
            return self.group();
        }
        if c.is_ascii_digit() || c == '.' {
            let start = self.pos;
            while self
                .peek()
                .is_some_and(|c| c.is_ascii_digit() || c == '.' || c == 'e')
            {
                self.pos += 1;
            }
            let s: String = self.chars[start..self.pos].iter().map(|c| c.1).collect();
            let v: f64 = s.parse().map_err(|_| {
                self.pos = start;
                self.error("expected a number")
            })?;
            return Ok(self.alg.num(v));
        }
        if c == 'π' {
            self.pos += 1;
            return Ok(self.alg.num(std::f64::consts::PI));
        }
        if !(c.is_alphabetic() || c == '_') {
            return Err(self.error("expected a term"));
        }
        // A name: letters, then digits (the digits end it, so `l1s12` is l1·s12).
        let start = self.pos;
        while self
            .peek()
            .is_some_and(|c| (c.is_alphabetic() && c != 'π') || c == '_')
        {
            self.pos += 1;
        }
        let letters_end = self.pos;
        while self.peek().is_some_and(|c| c.is_ascii_digit()) {
            self.pos += 1;
        }
        let letters: String = self.chars[start..letters_end].iter().map(|c| c.1).collect();
        let digits: String = self.chars[letters_end..self.pos]
            .iter()
            .map(|c| c.1)
            .collect();
        let name = format!("{letters}{digits}");
        if let Some(id) = self.symbols.param(&name) {
            return Ok(self.alg.symbol(id));
        }
        if digits.is_empty() {
            let kind = match letters.as_str() {
                "cos" => Some(Trig::Cos),
                "sin" => Some(Trig::Sin),
                _ => None,
            };
            if let Some(kind) = kind {
                let arg_start = self.pos;
                let a = self.group()?;
                return self
                    .alg
                    .trig(kind, &a)
                    .map_err(|m| self.error_at(arg_start, &m));
            }
            if letters == "sqrt" {
                let arg_start = self.pos;
                let a = self.group()?;
                return self.alg.sqrt(&a).map_err(|m| self.error_at(arg_start, &m));
            }
            if letters == "pi" {
                return Ok(self.alg.num(std::f64::consts::PI));
            }
        }
        // With ten joints or more the result prints `c10` for joint 10 and
        // `c(1,2,10)` for a sum (see `abbreviation_label`); below, `c12` is
        // joints 1 and 2.
        let many = super::print::dof_of(self.symbols) >= 10;
        let cs = matches!(letters.trim_end_matches('_'), "c" | "s");
        let numbers: Vec<usize> = if many && cs && digits.is_empty() && self.peek() == Some('(') {
            self.joint_list()?
        } else if many {
            digits.parse().ok().into_iter().collect()
        } else {
            digits
                .chars()
                .map(|d| d.to_digit(10).unwrap_or(0) as usize)
                .collect()
        };
        let joint = |n: usize| {
            self.symbols.list().iter().position(
                |s| matches!(s.kind, SymbolKind::Joint { variable, .. } if variable + 1 == n),
            )
        };
        // `θ_1`, `q_1`, `theta1` name joint variable 1 too.
        match letters.trim_end_matches('_') {
            "θ" | "q" | "theta" if !digits.is_empty() => {
                let n: usize = digits.parse().unwrap_or(usize::MAX);
                match joint(n) {
                    Some(id) => Ok(self.alg.symbol(id)),
                    None => {
                        Err(self.error_at(start, &format!("joint variable {n} is not used here")))
                    }
                }
            }
            "c" | "s" if !numbers.is_empty() => {
                let mut angle = self.alg.num(0.0);
                for n in numbers {
                    match joint(n) {
                        Some(id) => {
                            let x = self.alg.symbol(id);
                            self.alg
                                .add_to(&mut angle, &x, 1.0)
                                .map_err(|m| self.error_at(start, &m))?;
                        }
                        None => {
                            return Err(self
                                .error_at(start, &format!("joint variable {n} is not used here")))
                        }
                    }
                }
                let kind = if letters.starts_with('c') {
                    Trig::Cos
                } else {
                    Trig::Sin
                };
                self.alg
                    .trig(kind, &angle)
                    .map_err(|m| self.error_at(start, &m))
            }
            _ => Err(self.error_at(start, &format!("unknown name '{name}'"))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::{Symbol, SymbolKind};
    use super::*;

    fn symbols() -> Symbols {
        let mut s = Symbols::default();
        for v in 0..2 {
            s.push(Symbol {
                name: format!("q{}", v + 1),
                kind: SymbolKind::Joint {
                    variable: v,
                    angular: v == 0,
                },
                value: None,
            });
        }
        s.push(Symbol {
            name: "l1".into(),
            kind: SymbolKind::Param,
            value: None,
        });
        s
    }

    #[test]
    fn parse_of_100k_nested_parentheses_is_a_located_error_not_a_stack_overflow() {
        let text = format!("{}l1{}", "(".repeat(100_000), ")".repeat(100_000));
        let e = std::thread::Builder::new()
            .stack_size(1024 * 1024)
            .spawn(move || parse(&text, &symbols()).unwrap_err().to_string())
            .unwrap()
            .join()
            .expect("no stack overflow");
        // The error sits at the first '(' past the bound.
        assert_eq!(
            e,
            format!(
                "1:{}: expression nested too deeply (more than {MAX_DEPTH} levels of \
                 parentheses, functions or signs), found '('",
                MAX_DEPTH + 1
            )
        );
        // Signs nest the same way; the bound itself parses.
        let e = parse(&"-".repeat(100_000), &symbols())
            .unwrap_err()
            .to_string();
        assert!(e.contains("nested too deeply"), "{e}");
        let ok = format!(
            "{}l1{}",
            "(".repeat(MAX_DEPTH - 1),
            ")".repeat(MAX_DEPTH - 1)
        );
        assert_eq!(
            parse(&ok, &symbols()).unwrap(),
            parse("l1", &symbols()).unwrap()
        );
    }

    #[test]
    fn reads_juxtaposition_parentheses_and_powers() {
        let s = symbols();
        let e = parse("−l1s1 + 2(θ2 − c12)²", &s).unwrap();
        let v = [0.3, -0.4, 1.5];
        let want = -1.5 * 0.3f64.sin() + 2.0 * (-0.4 - (-0.1f64).cos()).powi(2);
        assert!((e.eval(&v) - want).abs() < 1e-15);
        // Angle sums fold on reading: c1c2 − s1s2 is c12.
        assert_eq!(
            parse("c1c2 - s1*s2", &s).unwrap(),
            parse("c12", &s).unwrap()
        );
    }

    #[test]
    fn reads_a_students_functions_pi_and_division() {
        let s = symbols();
        let e = parse("cos(q1)*l1 + sin(θ_1 + q2) - cos(pi/2)", &s).unwrap();
        assert_eq!(e, parse("l1c1 + s12", &s).unwrap());
        let v = [0.3, -0.4, 1.5];
        let x = eval("sqrt(l1^2) * cos(θ1) / 2", &s, &v).unwrap();
        assert!((x - 0.75 * 0.3f64.cos()).abs() < 1e-15);
        let e = parse("sqrt(l1)", &s).unwrap_err().to_string();
        assert_eq!(e, "1:5: sqrt of a non-constant, found '('");
        let e = parse("l1/θ2", &s).unwrap_err().to_string();
        assert_eq!(e, "1:4: the divisor is not a non-zero number, found 'θ'");
    }

    #[test]
    fn errors_point_at_the_offending_character() {
        let s = symbols();
        let e = parse("l1 + s13", &s).unwrap_err().to_string();
        assert_eq!(e, "1:6: joint variable 3 is not used here, found 's'");
        let e = parse("l1 + zz", &s).unwrap_err().to_string();
        assert_eq!(e, "1:6: unknown name 'zz', found 'z'");
        let e = parse("θ99999999999999999999999", &s)
            .unwrap_err()
            .to_string();
        assert!(e.contains("is not used here"), "{e}");
        let e = parse("(l1", &s).unwrap_err().to_string();
        assert_eq!(e, "1:4: expected ')', found the end");
    }
}
