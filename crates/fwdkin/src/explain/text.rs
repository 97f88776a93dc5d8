//! The derivation for the terminal: Unicode subscripts (`R₀₁`), matrices as
//! aligned grids in bracket columns, expressions as `fwdkin symbolic` prints
//! them (`−l1s1 − l2s12`).

use super::math::Math;
use super::steps::{Equation, Inline, Item};
use super::Explanation;
use crate::symbolic::SymbolicFk;

/// A block of lines with a baseline (the line an `=` sits on).
#[derive(Clone, Debug)]
struct Block {
    lines: Vec<String>,
    base: usize,
}

fn width(s: &str) -> usize {
    s.chars().count()
}

impl Block {
    fn line(s: String) -> Block {
        Block {
            lines: vec![s],
            base: 0,
        }
    }

    fn width(&self) -> usize {
        self.lines.iter().map(|l| width(l)).max().unwrap_or(0)
    }

    /// `self` and `other` side by side, baselines aligned.
    fn beside(self, other: Block) -> Block {
        let above = self.base.max(other.base);
        let below = (self.lines.len() - self.base).max(other.lines.len() - other.base);
        let (wa, wb) = (self.width(), other.width());
        let lines = (0..above + below)
            .map(|r| {
                let get = |b: &Block, w: usize| {
                    let idx = r as isize - (above as isize - b.base as isize);
                    let s = if idx >= 0 {
                        b.lines.get(idx as usize).cloned().unwrap_or_default()
                    } else {
                        String::new()
                    };
                    let pad = w - width(&s);
                    s + &" ".repeat(pad)
                };
                format!("{}{}", get(&self, wa), get(&other, wb))
            })
            .collect();
        Block { lines, base: above }
    }
}

/// Unicode subscript of `s`, or `_s` when a character has none.
pub fn subscript(s: &str) -> String {
    const DIGITS: [char; 10] = ['₀', '₁', '₂', '₃', '₄', '₅', '₆', '₇', '₈', '₉'];
    let mapped: Option<String> = s
        .chars()
        .map(|c| match c {
            '0'..='9' => Some(DIGITS[c as usize - '0' as usize]),
            ',' => Some(','),
            '−' | '-' => Some('₋'),
            '+' => Some('₊'),
            'i' => Some('ᵢ'),
            'e' => Some('ₑ'),
            'x' => Some('ₓ'),
            _ => None,
        })
        .collect();
    mapped.unwrap_or_else(|| format!("_{s}"))
}

/// A formula on one line: matrices as `[a b; c d]`, columns as `[a; b; c]`.
fn inline(m: &Math, fk: &SymbolicFk) -> String {
    match m {
        Math::Matrix(rows) => {
            let rows: Vec<String> = rows
                .iter()
                .map(|r| {
                    r.iter()
                        .map(|c| inline(c, fk))
                        .collect::<Vec<_>>()
                        .join(" ")
                })
                .collect();
            format!("[{}]", rows.join("; "))
        }
        Math::Row(parts) => parts.iter().map(|p| inline(p, fk)).collect(),
        Math::Power(b, p) => format!("{}^({})", inline(b, fk), inline(p, fk)),
        m => block(m, fk).lines.join(" "),
    }
}

fn block(m: &Math, fk: &SymbolicFk) -> Block {
    match m {
        Math::Name { base, sub, sup } => {
            let mut s = clean(base);
            if !sub.is_empty() {
                // px, py, pz and r11 read better plain, as `fwdkin symbolic` prints them.
                if base == "p" && ["x", "y", "z"].contains(&sub.as_str()) || base == "r" {
                    s.push_str(sub);
                } else {
                    s.push_str(&subscript(sub));
                }
            }
            if !sup.is_empty() {
                s.push('^');
                s.push_str(&clean(sup));
            }
            Block::line(s)
        }
        Math::Num(n) => Block::line(n.replace('-', "−")),
        Math::Op(o) => Block::line(match o.as_str() {
            "(" | ")" | "[" | "]" => o.clone(),
            _ => format!(" {o} "),
        }),
        Math::Text(t) => Block::line(clean(t)),
        Math::Row(parts) => {
            let mut b = Block::line(String::new());
            for p in parts {
                b = b.beside(block(p, fk));
            }
            // A row of names (R₀₁ R₁₂) reads as a product: keep a space.
            b
        }
        Math::Power(base, p) => Block::line(format!("{}^({})", inline(base, fk), inline(p, fk))),
        Math::Apply(f, a) => Block::line(format!("{}({})", clean(f), inline(a, fk))),
        Math::Expr(e) => Block::line(fk.expr_text(e)),
        Math::Matrix(rows) => matrix(rows, fk),
    }
}

/// Model names go to a terminal: no control characters.
fn clean(s: &str) -> String {
    s.chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect()
}

fn matrix(rows: &[Vec<Math>], fk: &SymbolicFk) -> Block {
    let cells: Vec<Vec<String>> = rows
        .iter()
        .map(|r| r.iter().map(|m| cell(&inline(m, fk))).collect())
        .collect();
    let cols = cells.iter().map(Vec::len).max().unwrap_or(0);
    let widths: Vec<usize> = (0..cols)
        .map(|j| {
            cells
                .iter()
                .map(|r| r.get(j).map_or(0, |c| width(c)))
                .max()
                .unwrap_or(0)
        })
        .collect();
    let n = cells.len();
    let lines = cells
        .iter()
        .enumerate()
        .map(|(i, r)| {
            let (l, rt) = match (n, i) {
                (1, _) => ('[', ']'),
                (_, 0) => ('⎡', '⎤'),
                (_, i) if i == n - 1 => ('⎣', '⎦'),
                _ => ('⎢', '⎥'),
            };
            let body: Vec<String> = (0..cols)
                .map(|j| {
                    let c = r.get(j).cloned().unwrap_or_default();
                    format!("{c}{}", " ".repeat(widths[j] - width(&c)))
                })
                .collect();
            format!("{l} {} {rt}", body.join("   "))
        })
        .collect();
    Block {
        lines,
        base: (n.saturating_sub(1)) / 2,
    }
}

fn prose(parts: &[Inline], fk: &SymbolicFk) -> String {
    parts
        .iter()
        .map(|p| match p {
            Inline::Text(t) | Inline::Name(t) => clean(t),
            Inline::Math(m) => inline(m, fk).replace("  ", " ").trim().to_string(),
        })
        .collect()
}

/// One equation as lines.
fn equation(e: &Equation, fk: &SymbolicFk) -> Vec<String> {
    let mut b = block(&e.lhs, fk);
    for r in &e.rhs {
        b = b.beside(Block::line(" = ".into())).beside(block(r, fk));
    }
    let mut lines: Vec<String> = b.lines.iter().map(|l| format!("  {l}")).collect();
    if let Some(v) = &e.value {
        let v = Block::line("      at q: ".into()).beside(block(v, fk));
        lines.extend(v.lines);
    }
    lines
}

/// A table cell written tight: `−π/2`, not ` − π / 2`.
fn cell(s: &str) -> String {
    let s = s.trim().replace(" / ", "/");
    match s.strip_prefix("− ") {
        Some(rest) => format!("−{rest}"),
        None => s,
    }
}

/// A table with columns padded to their widest cell and a rule under the head.
fn table(header: &[Math], rows: &[Vec<Math>], fk: &SymbolicFk) -> Vec<String> {
    let cells: Vec<Vec<String>> = std::iter::once(header)
        .chain(rows.iter().map(Vec::as_slice))
        .map(|r| r.iter().map(|m| cell(&inline(m, fk))).collect())
        .collect();
    let widths: Vec<usize> = (0..header.len())
        .map(|c| {
            cells
                .iter()
                .map(|r| r.get(c).map_or(0, |s| width(s)))
                .max()
                .unwrap_or(0)
        })
        .collect();
    let line = |r: &[String]| {
        let padded: Vec<String> = r
            .iter()
            .zip(&widths)
            .map(|(s, w)| format!("{s}{}", " ".repeat(w - width(s))))
            .collect();
        format!("  {}", padded.join("  "))
    };
    let mut out = vec![line(&cells[0])];
    out.push(format!(
        "  {}",
        widths
            .iter()
            .map(|w| "─".repeat(*w))
            .collect::<Vec<_>>()
            .join("  ")
    ));
    out.extend(cells[1..].iter().map(|r| line(r)));
    out
}

/// The whole derivation as text.
pub fn document(ex: &Explanation) -> String {
    let mut out = format!(
        "Forward kinematics of '{}', frame '{}', step by step\n",
        clean(&ex.model),
        clean(&ex.frame)
    );
    for s in &ex.sections {
        out.push('\n');
        out.push_str(&s.title);
        out.push('\n');
        out.push_str(&"─".repeat(width(&s.title)));
        out.push('\n');
        for item in &s.items {
            match item {
                Item::Para(p) => {
                    out.push_str(&prose(p, &ex.fk));
                    out.push('\n');
                }
                Item::Table { header, rows } => {
                    out.push('\n');
                    for l in table(header, rows, &ex.fk) {
                        out.push_str(l.trim_end());
                        out.push('\n');
                    }
                }
                Item::Eq(e) => {
                    out.push('\n');
                    for l in equation(e, &ex.fk) {
                        out.push_str(l.trim_end());
                        out.push('\n');
                    }
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn subscripts_in_unicode_or_spelled_out() {
        assert_eq!(subscript("01"), "₀₁");
        assert_eq!(subscript("i−1,i"), "ᵢ₋₁,ᵢ");
        assert_eq!(subscript("9,10"), "₉,₁₀");
        assert_eq!(subscript("b0"), "_b0");
    }

    #[test]
    fn blocks_align_on_their_baselines() {
        let a = Block::line("x = ".into());
        let m = Block {
            lines: vec!["⎡ 1 ⎤".into(), "⎢ 2 ⎥".into(), "⎣ 3 ⎦".into()],
            base: 1,
        };
        let b = a.beside(m);
        assert_eq!(b.lines, ["    ⎡ 1 ⎤", "x = ⎢ 2 ⎥", "    ⎣ 3 ⎦"]);
    }
}
