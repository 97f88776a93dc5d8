//! The textbook notation, read back: `−l1s1 − l2s12`, `c1(c2c4s5 + s2c5)`,
//! `d0 + d1 − θ3 − d3`. For writing a textbook's result down in a test and
//! comparing it with the computed one term by term.

use super::poly::{Angle, SymExpr};
use super::simplify::fold;
use super::{SymbolKind, Symbols};
use crate::error::{Error, Location, Result};

struct Parser<'a> {
    text: &'a str,
    chars: Vec<(usize, char)>,
    pos: usize,
    symbols: &'a Symbols,
}

/// Parses `text` over `symbols` (see [`super::SymbolicFk::parse`]).
pub fn parse(text: &str, symbols: &Symbols) -> Result<SymExpr> {
    let mut p = Parser {
        text,
        chars: text.char_indices().collect(),
        pos: 0,
        symbols,
    };
    let mut e = p.sum()?;
    p.skip_space();
    if p.pos < p.chars.len() {
        return Err(p.error("expected an operator or the end"));
    }
    fold(&mut e);
    Ok(e)
}

fn is_minus(c: char) -> bool {
    c == '-' || c == '−'
}

impl Parser<'_> {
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

    fn peek(&self) -> Option<char> {
        self.chars.get(self.pos).map(|c| c.1)
    }

    fn skip_space(&mut self) {
        while self.peek().is_some_and(char::is_whitespace) {
            self.pos += 1;
        }
    }

    fn sum(&mut self) -> Result<SymExpr> {
        self.skip_space();
        let mut e = self.product()?;
        loop {
            self.skip_space();
            match self.peek() {
                Some('+') => {
                    self.pos += 1;
                    e = &e + &self.product()?;
                }
                Some(c) if is_minus(c) => {
                    self.pos += 1;
                    e = &e - &self.product()?;
                }
                _ => return Ok(e),
            }
        }
    }

    fn product(&mut self) -> Result<SymExpr> {
        self.skip_space();
        let mut e = self.power()?;
        loop {
            self.skip_space();
            match self.peek() {
                Some('*' | '·') => {
                    self.pos += 1;
                    e = &e * &self.power()?;
                }
                Some(c) if c.is_alphanumeric() || c == '(' || c == '.' => {
                    e = &e * &self.power()?;
                }
                _ => return Ok(e),
            }
        }
    }

    fn power(&mut self) -> Result<SymExpr> {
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
        let mut e = SymExpr::constant(1.0);
        for _ in 0..n {
            e = &e * &base;
        }
        Ok(e)
    }

    fn atom(&mut self) -> Result<SymExpr> {
        self.skip_space();
        let Some(c) = self.peek() else {
            return Err(self.error("expected a term"));
        };
        if is_minus(c) {
            self.pos += 1;
            return Ok(self.power()?.scale(-1.0));
        }
        if c == '(' {
            self.pos += 1;
            let e = self.sum()?;
            self.skip_space();
            if self.peek() != Some(')') {
                return Err(self.error("expected ')'"));
            }
            self.pos += 1;
            return Ok(e);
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
            return Ok(SymExpr::constant(v));
        }
        if !(c.is_alphabetic() || c == '_') {
            return Err(self.error("expected a term"));
        }
        // A name: letters, then digits (the digits end it, so `l1s12` is l1·s12).
        let start = self.pos;
        while self.peek().is_some_and(|c| c.is_alphabetic() || c == '_') {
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
            return Ok(SymExpr::symbol(id));
        }
        let joint = |n: usize| {
            self.symbols.list().iter().position(
                |s| matches!(s.kind, SymbolKind::Joint { variable, .. } if variable + 1 == n),
            )
        };
        let numbers: Vec<usize> = digits
            .chars()
            .map(|d| d.to_digit(10).expect("digit") as usize)
            .collect();
        match letters.as_str() {
            "θ" | "q" if !digits.is_empty() => {
                let n: usize = digits.parse().unwrap_or(usize::MAX);
                match joint(n) {
                    Some(id) => Ok(SymExpr::symbol(id)),
                    None => {
                        self.pos = start;
                        Err(self.error(&format!("joint variable {n} is not used here")))
                    }
                }
            }
            "c" | "s" if !digits.is_empty() => {
                let mut terms = Vec::new();
                for n in numbers {
                    match joint(n) {
                        Some(id) => terms.push((id, 1.0)),
                        None => {
                            self.pos = start;
                            return Err(self.error(&format!("joint variable {n} is not used here")));
                        }
                    }
                }
                let a = Angle::new(terms, 0.0);
                Ok(if letters == "c" {
                    SymExpr::cos(&a)
                } else {
                    SymExpr::sin(&a)
                })
            }
            _ => {
                self.pos = start;
                Err(self.error(&format!("unknown name '{name}'")))
            }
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
