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

impl Expr {
    /// A named parameter.
    pub fn param(name: impl Into<String>) -> Expr {
        Expr::Param(name.into())
    }

    /// The value, with parameters looked up in `params`.
    ///
    /// Errors with the name of the first parameter that has no value.
    pub fn eval(&self, params: &Params) -> Result<f64, String> {
        Ok(match self {
            Expr::Num(v) => *v,
            Expr::Pi => std::f64::consts::PI,
            Expr::Param(name) => *params.get(name).ok_or_else(|| name.clone())?,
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
        let mut out = Vec::new();
        self.collect_params(&mut out);
        out
    }

    fn collect_params<'a>(&'a self, out: &mut Vec<&'a str>) {
        match self {
            Expr::Param(n) => {
                if !out.contains(&n.as_str()) {
                    out.push(n)
                }
            }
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
        assert_eq!(e.eval(&p), Err("l1".to_string()));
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
}
