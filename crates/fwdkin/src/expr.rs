//! Constant expressions: the parameters of constant transforms.
//!
//! A DH length, an ETS argument or a POE offset may be a number, a named
//! parameter (`l1`), `pi`, or a small arithmetic expression of those
//! (`-0.5*l1`, `pi/2`, `l1 + 0.1`). Keeping the expression, not only its
//! value, lets the symbolic back end print `l1` where the numeric back end
//! uses 0.4.

use std::collections::BTreeMap;
use std::fmt;

/// Values of named parameters.
pub type Params = BTreeMap<String, f64>;

/// A constant expression.
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    /// A literal number.
    Num(f64),
    /// The constant π.
    Pi,
    /// A named parameter, valued from the model's [`Params`] (or left symbolic).
    Param(String),
    /// `-e`.
    Neg(Box<Expr>),
    /// `a + b`.
    Add(Box<Expr>, Box<Expr>),
    /// `a - b`.
    Sub(Box<Expr>, Box<Expr>),
    /// `a * b`.
    Mul(Box<Expr>, Box<Expr>),
    /// `a / b`.
    Div(Box<Expr>, Box<Expr>),
}

impl From<f64> for Expr {
    fn from(v: f64) -> Self {
        Expr::Num(v)
    }
}

/// A parameter that an expression uses and that has no value.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnboundParam {
    /// The parameter.
    pub name: String,
}

impl fmt::Display for UnboundParam {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "parameter '{}' has no value", self.name)
    }
}

impl std::error::Error for UnboundParam {}

impl Expr {
    /// A named parameter.
    pub fn param(name: impl Into<String>) -> Expr {
        Expr::Param(name.into())
    }

    /// The value, with parameters looked up in `params`.
    ///
    /// Errors with the name of the first parameter that has no value.
    pub fn eval(&self, params: &Params) -> Result<f64, UnboundParam> {
        Ok(match self {
            Expr::Num(v) => *v,
            Expr::Pi => std::f64::consts::PI,
            Expr::Param(name) => *params
                .get(name)
                .ok_or_else(|| UnboundParam { name: name.clone() })?,
            Expr::Neg(a) => -a.eval(params)?,
            Expr::Add(a, b) => a.eval(params)? + b.eval(params)?,
            Expr::Sub(a, b) => a.eval(params)? - b.eval(params)?,
            Expr::Mul(a, b) => a.eval(params)? * b.eval(params)?,
            Expr::Div(a, b) => a.eval(params)? / b.eval(params)?,
        })
    }

    /// The literal value, if this is a plain number (possibly negated).
    pub fn as_number(&self) -> Option<f64> {
        match self {
            Expr::Num(v) => Some(*v),
            Expr::Neg(a) => a.as_number().map(|v| -v),
            _ => None,
        }
    }

    /// Names of the parameters this expression uses, in order of appearance.
    pub fn param_names(&self) -> Vec<&str> {
        let mut all = Vec::new();
        self.collect_params(&mut all);
        // Each name once, first appearance kept: a set, so a 10⁵-term sum
        // of distinct parameters is not quadratic.
        let mut seen = std::collections::HashSet::new();
        all.retain(|n| seen.insert(*n));
        all
    }

    fn collect_params<'a>(&'a self, out: &mut Vec<&'a str>) {
        match self {
            Expr::Param(n) => out.push(n),
            Expr::Neg(a) => a.collect_params(out),
            Expr::Add(a, b) | Expr::Sub(a, b) | Expr::Mul(a, b) | Expr::Div(a, b) => {
                a.collect_params(out);
                b.collect_params(out);
            }
            Expr::Num(_) | Expr::Pi => {}
        }
    }

    fn precedence(&self) -> u8 {
        match self {
            Expr::Add(..) | Expr::Sub(..) => 1,
            Expr::Mul(..) | Expr::Div(..) => 2,
            Expr::Neg(..) => 3,
            _ => 4,
        }
    }
}

impl fmt::Display for Expr {
    /// Prints in the ETS grammar, so that the text parses back to the same expression.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let wrap = |f: &mut fmt::Formatter<'_>, e: &Expr, min: u8| {
            if e.precedence() < min {
                write!(f, "({e})")
            } else {
                write!(f, "{e}")
            }
        };
        match self {
            Expr::Num(v) => write!(f, "{v:?}"),
            Expr::Pi => write!(f, "pi"),
            Expr::Param(n) => write!(f, "{n}"),
            Expr::Neg(a) => {
                write!(f, "-")?;
                wrap(f, a, 3)
            }
            Expr::Add(a, b) => {
                wrap(f, a, 1)?;
                write!(f, " + ")?;
                wrap(f, b, 2)
            }
            Expr::Sub(a, b) => {
                wrap(f, a, 1)?;
                write!(f, " - ")?;
                wrap(f, b, 2)
            }
            Expr::Mul(a, b) => {
                wrap(f, a, 2)?;
                write!(f, "*")?;
                wrap(f, b, 3)
            }
            Expr::Div(a, b) => {
                wrap(f, a, 2)?;
                write!(f, "/")?;
                wrap(f, b, 3)
            }
        }
    }
}

/// A parse error: the byte offset of the offending character and what was expected.
pub type ParseError = (usize, String);

impl Expr {
    /// Parses a constant expression: numbers (`2`, `-0.5`, `1e-3`, `.5`), `pi`,
    /// named parameters (`l1`, `d_3`), unary minus, `+ - * /` with the usual
    /// precedence, and parentheses.
    ///
    /// Errors give the byte offset of the offending character in `text`.
    ///
    /// ```
    /// use fwdkin::expr::{Expr, Params};
    /// let e = Expr::parse("-0.5*l1 + pi/2").unwrap();
    /// let mut p = Params::new();
    /// p.insert("l1".into(), 2.0);
    /// assert_eq!(e.eval(&p).unwrap(), -1.0 + std::f64::consts::FRAC_PI_2);
    /// assert_eq!(Expr::parse("l1 + * 2").unwrap_err().0, 5);
    /// ```
    pub fn parse(text: &str) -> Result<Expr, ParseError> {
        // Expressions are evaluated, printed and dropped recursively: bound
        // their size so that no input can overflow the stack.
        if text.len() > MAX_EXPR_LEN {
            return Err((
                MAX_EXPR_LEN,
                format!(
                    "expression too long ({} bytes; at most {MAX_EXPR_LEN})",
                    text.len()
                ),
            ));
        }
        let mut p = ExprParser {
            text,
            pos: 0,
            depth: 0,
        };
        let e = p.sum()?;
        p.skip_space();
        if p.pos < text.len() {
            let c = p.peek_char().unwrap_or(' ');
            return Err((
                p.pos,
                format!(
                    "unexpected '{c}': expected an operator (+ - * /) or the end of the expression"
                ),
            ));
        }
        Ok(e)
    }
}

/// An operation `e` on constants only (no parameter) must have a finite
/// value (`1e308*10`, `0/0` are refused at the operator, offset `at`).
fn finite_constant(e: &Expr, at: usize) -> Result<(), ParseError> {
    match e.eval(&Params::new()) {
        Ok(v) if !v.is_finite() => Err((
            at,
            format!(
                "this operation on constants gives {}, not a finite number",
                crate::error::number(v)
            ),
        )),
        _ => Ok(()),
    }
}

/// Whether `c` may start a parameter name.
pub(crate) fn is_ident_start(c: char) -> bool {
    c.is_ascii_alphabetic() || c == '_'
}

/// Whether `c` may continue a parameter name.
pub(crate) fn is_ident_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// Recursive-descent parser: `sum := product (('+'|'-') product)*`,
/// `product := unary (('*'|'/') unary)*`, `unary := ('-'|'+') unary | atom`,
/// `atom := number | name | '(' sum ')'`.
struct ExprParser<'a> {
    text: &'a str,
    pos: usize,
    /// Current nesting of unary operators and parentheses.
    depth: usize,
}

/// Longest expression text accepted, in bytes.
const MAX_EXPR_LEN: usize = 4096;
/// Deepest nesting of parentheses and unary signs accepted.
const MAX_EXPR_DEPTH: usize = 64;

impl ExprParser<'_> {
    fn peek_char(&self) -> Option<char> {
        self.text[self.pos..].chars().next()
    }

    fn skip_space(&mut self) {
        while let Some(c) = self.peek_char() {
            if c.is_whitespace() {
                self.pos += c.len_utf8();
            } else {
                break;
            }
        }
    }

    fn sum(&mut self) -> Result<Expr, ParseError> {
        let mut e = self.product()?;
        loop {
            self.skip_space();
            match self.peek_char() {
                Some('+') => {
                    let at = self.pos;
                    self.pos += 1;
                    e = Expr::Add(Box::new(e), Box::new(self.product()?));
                    finite_constant(&e, at)?;
                }
                Some('-') => {
                    let at = self.pos;
                    self.pos += 1;
                    e = Expr::Sub(Box::new(e), Box::new(self.product()?));
                    finite_constant(&e, at)?;
                }
                _ => return Ok(e),
            }
        }
    }

    fn product(&mut self) -> Result<Expr, ParseError> {
        let mut e = self.unary()?;
        loop {
            self.skip_space();
            match self.peek_char() {
                Some('*') => {
                    let at = self.pos;
                    self.pos += 1;
                    e = Expr::Mul(Box::new(e), Box::new(self.unary()?));
                    finite_constant(&e, at)?;
                }
                Some('/') => {
                    let at = self.pos;
                    self.pos += 1;
                    e = Expr::Div(Box::new(e), Box::new(self.unary()?));
                    finite_constant(&e, at)?;
                }
                _ => return Ok(e),
            }
        }
    }

    fn unary(&mut self) -> Result<Expr, ParseError> {
        self.skip_space();
        self.depth += 1;
        if self.depth > MAX_EXPR_DEPTH {
            return Err((
                self.pos,
                format!("expression nested too deeply (more than {MAX_EXPR_DEPTH} levels)"),
            ));
        }
        let e = self.unary_inner();
        self.depth -= 1;
        e
    }

    fn unary_inner(&mut self) -> Result<Expr, ParseError> {
        match self.peek_char() {
            Some('-') => {
                self.pos += 1;
                let a = self.unary()?;
                // Fold a negated literal, so that "-0.5" is the number -0.5.
                Ok(match a {
                    Expr::Num(v) => Expr::Num(-v),
                    a => Expr::Neg(Box::new(a)),
                })
            }
            Some('+') => {
                self.pos += 1;
                self.unary()
            }
            _ => self.atom(),
        }
    }

    fn atom(&mut self) -> Result<Expr, ParseError> {
        self.skip_space();
        let start = self.pos;
        match self.peek_char() {
            None => Err((
                start,
                "unexpected end: expected a number, a parameter name, pi or '('".into(),
            )),
            Some('(') => {
                self.pos += 1;
                let e = self.sum()?;
                self.skip_space();
                if self.peek_char() == Some(')') {
                    self.pos += 1;
                    Ok(e)
                } else {
                    Err((
                        self.pos,
                        format!("expected ')' to close the '(' at offset {start}"),
                    ))
                }
            }
            Some(c) if c.is_ascii_digit() || c == '.' => self.number(),
            Some(c) if is_ident_start(c) => {
                while self.peek_char().is_some_and(is_ident_char) {
                    self.pos += 1;
                }
                let name = &self.text[start..self.pos];
                if ["nan", "inf", "infinity"].contains(&name.to_ascii_lowercase().as_str()) {
                    return Err((start, format!("'{name}' is not a finite number")));
                }
                let end = self.pos;
                self.skip_space();
                if self.peek_char() == Some('(') {
                    return Err((
                        start,
                        format!(
                            "'{name}(' is a function call; an expression has numbers, \
                             parameters, pi, + - * / and parentheses, no functions"
                        ),
                    ));
                }
                self.pos = end;
                Ok(if name == "pi" {
                    Expr::Pi
                } else {
                    Expr::param(name)
                })
            }
            Some(c) => Err((
                start,
                format!("unexpected '{c}': expected a number, a parameter name, pi or '('"),
            )),
        }
    }

    fn number(&mut self) -> Result<Expr, ParseError> {
        let start = self.pos;
        let bytes = self.text.as_bytes();
        let digits = |p: &mut usize| {
            let s = *p;
            while *p < bytes.len() && bytes[*p].is_ascii_digit() {
                *p += 1;
            }
            *p > s
        };
        let mut p = self.pos;
        let mut any = digits(&mut p);
        if p < bytes.len() && bytes[p] == b'.' {
            p += 1;
            any |= digits(&mut p);
        }
        if !any {
            return Err((start, "'.' must be followed by digits, as in .5".into()));
        }
        if p < bytes.len() && (bytes[p] == b'e' || bytes[p] == b'E') {
            let mut e = p + 1;
            if e < bytes.len() && (bytes[e] == b'+' || bytes[e] == b'-') {
                e += 1;
            }
            if !digits(&mut e) {
                return Err((e, "expected the digits of an exponent, as in 1e-3".into()));
            }
            p = e;
        }
        if p < bytes.len() && (is_ident_char(bytes[p] as char) || bytes[p] == b'.') {
            return Err((p, format!("unexpected '{}' in a number", bytes[p] as char)));
        }
        let v: f64 = self.text[start..p]
            .parse()
            .map_err(|_| (start, "malformed number".to_string()))?;
        if !v.is_finite() {
            return Err((
                start,
                format!("number '{}' is out of range", &self.text[start..p]),
            ));
        }
        self.pos = p;
        Ok(Expr::Num(v))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn evaluates_with_params_and_reports_unbound() {
        let e = Expr::Add(
            Box::new(Expr::Mul(
                Box::new(Expr::Num(-0.5)),
                Box::new(Expr::param("l1")),
            )),
            Box::new(Expr::Div(Box::new(Expr::Pi), Box::new(Expr::Num(2.0)))),
        );
        let mut p = Params::new();
        assert_eq!(e.eval(&p), Err(UnboundParam { name: "l1".into() }));
        p.insert("l1".into(), 2.0);
        assert_eq!(e.eval(&p).unwrap(), -1.0 + std::f64::consts::FRAC_PI_2);
        assert_eq!(e.to_string(), "-0.5*l1 + pi/2.0");
        assert_eq!(e.param_names(), vec!["l1"]);
    }

    #[test]
    fn display_parenthesises_by_precedence() {
        let e = Expr::Mul(
            Box::new(Expr::Add(
                Box::new(Expr::param("a")),
                Box::new(Expr::Num(1.0)),
            )),
            Box::new(Expr::Neg(Box::new(Expr::param("b")))),
        );
        assert_eq!(e.to_string(), "(a + 1.0)*-b");
    }

    #[test]
    fn parses_numbers_names_and_precedence() {
        let mut p = Params::new();
        p.insert("l1".into(), 2.0);
        p.insert("d_3".into(), 0.25);
        let cases: [(&str, f64); 10] = [
            ("1e-3", 1e-3),
            (".5", 0.5),
            ("2.", 2.0),
            ("-pi/2", -std::f64::consts::FRAC_PI_2),
            ("1 + 2*3", 7.0),
            ("(1 + 2)*3", 9.0),
            ("8/2/2", 2.0),
            ("-l1 - -d_3", -1.75),
            ("l1 + 0.1", 2.1),
            ("-(l1*2) + 1E+1", 6.0),
        ];
        for (text, want) in cases {
            let e = Expr::parse(text).unwrap_or_else(|e| panic!("{text}: {e:?}"));
            assert_eq!(e.eval(&p).unwrap(), want, "{text}");
            // Display prints something that parses back to the same value.
            let again = Expr::parse(&e.to_string()).unwrap();
            assert_eq!(again.eval(&p).unwrap(), want, "{text} -> {e}");
        }
        assert_eq!(Expr::parse("-0.5").unwrap(), Expr::Num(-0.5));
    }

    #[test]
    fn deeply_nested_or_huge_input_is_an_error_not_a_stack_overflow() {
        let deep = format!("{}1{}", "(".repeat(50_000), ")".repeat(50_000));
        assert!(Expr::parse(&deep).unwrap_err().1.contains("too long"));
        let nested = format!("{}1{}", "(".repeat(100), ")".repeat(100));
        assert!(Expr::parse(&nested)
            .unwrap_err()
            .1
            .contains("nested too deeply"));
        assert!(Expr::parse(&"-".repeat(1000)).is_err());
        let fine = format!("{}1{}", "(".repeat(30), ")".repeat(30));
        assert_eq!(Expr::parse(&fine).unwrap(), Expr::Num(1.0));
    }

    #[test]
    fn parse_errors_point_at_the_offending_character() {
        let cases: [(&str, usize, &str); 16] = [
            ("1e308*10", 5, "gives inf, not a finite number"),
            ("0/0", 1, "gives NaN"),
            ("1 / 0", 2, "gives inf"),
            ("-1e308 - 1e308", 7, "gives -inf"),
            ("nan", 0, "'nan' is not a finite number"),
            ("2 * INF", 4, "'INF' is not a finite number"),
            ("sqrt(-1)", 0, "'sqrt(' is a function call"),
            ("", 0, "unexpected end"),
            ("1 +", 3, "unexpected end"),
            ("l1 $ 2", 3, "unexpected '$'"),
            ("(1 + 2", 6, "expected ')'"),
            ("1e", 2, "exponent"),
            ("2x", 1, "in a number"),
            ("1e999", 0, "out of range"),
            ("*2", 0, "unexpected '*'"),
            ("1 2", 2, "expected an operator"),
        ];
        for (text, at, msg) in cases {
            let (pos, m) = Expr::parse(text).unwrap_err();
            assert_eq!(pos, at, "{text}: {m}");
            assert!(m.contains(msg), "{text}: {m}");
        }
    }

    #[test]
    fn finite_constants_and_parameters_still_parse() {
        // 1e308 / 10 is finite; l * 1e308 depends on l, valued later.
        assert_eq!(
            Expr::parse("1e308 / 10").unwrap().eval(&Params::new()),
            Ok(1e307)
        );
        let mut p = Params::new();
        p.insert("l".into(), 0.5);
        assert_eq!(Expr::parse("l * 1e308").unwrap().eval(&p), Ok(0.5e308));
        assert_eq!(Expr::parse("info + 1").unwrap().param_names(), ["info"]);
    }
}
