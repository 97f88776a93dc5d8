//! The derivation as one self-contained HTML page: MathML, which browsers
//! render without scripts, a small inline style sheet, nothing fetched.
//! Every name and word is escaped.

use super::escape::html_escape;
use super::math::{terms, Atom, Math, Term};
use super::steps::{Equation, Inline, Item};
use super::Explanation;
use crate::symbolic::{SymExpr, Symbols, Trig};

fn mi(s: &str) -> String {
    format!("<mi>{}</mi>", html_escape(s))
}

fn mn(s: &str) -> String {
    format!("<mn>{}</mn>", html_escape(&s.replace('-', "−")))
}

fn mo(s: &str) -> String {
    format!("<mo>{}</mo>", html_escape(s))
}

fn msub(base: String, sub: String) -> String {
    format!("<msub>{base}{sub}</msub>")
}

/// `l1` → l with subscript 1; any other name as one identifier.
fn param(name: &str) -> String {
    let letters: String = name.chars().take_while(|c| c.is_alphabetic()).collect();
    let rest = &name[letters.len()..];
    if !letters.is_empty() && !rest.is_empty() && rest.chars().all(|c| c.is_ascii_digit()) {
        msub(mi(&letters), mn(rest))
    } else {
        mi(name)
    }
}

fn atom(a: &Atom) -> String {
    match a {
        Atom::Joint(n) => msub(mi("θ"), mn(&n.to_string())),
        Atom::Param(p) => param(p),
        Atom::Short(k, j) => {
            let l: Vec<String> = j.iter().map(|n| n.to_string()).collect();
            let sep = if j.iter().any(|&n| n >= 10) { "," } else { "" };
            msub(
                mi(if *k == Trig::Cos { "c" } else { "s" }),
                mn(&l.join(sep)),
            )
        }
        Atom::Long(k, parts) => {
            let mut s = String::new();
            for (i, (neg, n, a)) in parts.iter().enumerate() {
                match (i, neg) {
                    (0, true) => s.push_str(&mo("−")),
                    (0, false) => {}
                    (_, true) => s.push_str(&mo("−")),
                    (_, false) => s.push_str(&mo("+")),
                }
                if !n.is_empty() {
                    s.push_str(&mn(n));
                }
                if let Some(a) = a {
                    s.push_str(&atom(a));
                }
            }
            format!(
                "<mrow>{}<mo>&#x2061;</mo><mrow><mo>(</mo>{s}<mo>)</mo></mrow></mrow>",
                mi(if *k == Trig::Cos { "cos" } else { "sin" })
            )
        }
    }
}

fn term(t: &Term) -> String {
    let mut s = String::new();
    if let Some(c) = &t.coefficient {
        s.push_str(&mn(c));
    }
    for (a, p) in &t.atoms {
        let x = atom(a);
        s.push_str(&if *p > 1 {
            format!("<msup><mrow>{x}</mrow>{}</msup>", mn(&p.to_string()))
        } else {
            x
        });
    }
    format!("<mrow>{s}</mrow>")
}

/// An expression as MathML.
pub fn expr(e: &SymExpr, symbols: &Symbols) -> String {
    let ts = terms(e, symbols);
    if ts.is_empty() {
        return mn("0");
    }
    let mut s = String::new();
    for (i, t) in ts.iter().enumerate() {
        match (i, t.negative) {
            (0, true) => s.push_str(&mo("−")),
            (0, false) => {}
            (_, true) => s.push_str(&mo("−")),
            (_, false) => s.push_str(&mo("+")),
        }
        s.push_str(&term(t));
    }
    format!("<mrow>{s}</mrow>")
}

fn name(base: &str, sub: &str, sup: &str) -> String {
    let b = match base {
        "ĥ" => "<mover><mi>h</mi><mo>^</mo></mover>".to_string(),
        "" => "<mrow></mrow>".to_string(),
        b if b.chars().count() == 1 => mi(b),
        b => param(b),
    };
    let b = if sub.is_empty() {
        b
    } else {
        let s = if sub.chars().all(|c| c.is_ascii_digit()) {
            mn(sub)
        } else {
            format!("<mrow>{}</mrow>", mi(sub))
        };
        msub(b, s)
    };
    if sup.is_empty() {
        b
    } else {
        format!("<msup>{b}{}</msup>", mi(sup))
    }
}

/// A formula as MathML (the inside of a `<math>` element).
pub fn math(m: &Math, symbols: &Symbols) -> String {
    match m {
        Math::Name { base, sub, sup } => name(base, sub, sup),
        Math::Num(n) => mn(n),
        Math::Op(o) => mo(o),
        Math::Row(parts) => format!(
            "<mrow>{}</mrow>",
            parts.iter().map(|p| math(p, symbols)).collect::<String>()
        ),
        Math::Power(b, p) => format!(
            "<msup>{}<mrow>{}</mrow></msup>",
            math(b, symbols),
            math(p, symbols)
        ),
        Math::Apply(f, a) => format!(
            "<mrow>{}<mo>(</mo>{}<mo>)</mo></mrow>",
            mi(f),
            math(a, symbols)
        ),
        Math::Matrix(rows) => {
            let body: String = rows
                .iter()
                .map(|r| {
                    format!(
                        "<mtr>{}</mtr>",
                        r.iter()
                            .map(|c| format!("<mtd>{}</mtd>", math(c, symbols)))
                            .collect::<String>()
                    )
                })
                .collect();
            format!("<mrow><mo>[</mo><mtable>{body}</mtable><mo>]</mo></mrow>")
        }
        Math::Expr(e) => expr(e, symbols),
        Math::Text(t) => format!("<mtext>{}</mtext>", html_escape(t)),
    }
}

fn prose(parts: &[Inline], symbols: &Symbols) -> String {
    parts
        .iter()
        .map(|p| match p {
            Inline::Text(t) => html_escape(t),
            Inline::Name(n) => format!("<code>{}</code>", html_escape(n)),
            Inline::Math(m) => format!("<math>{}</math>", math(m, symbols)),
        })
        .collect()
}

fn equation(e: &Equation, symbols: &Symbols) -> String {
    let mut s = math(&e.lhs, symbols);
    for r in &e.rhs {
        s.push_str(&mo("="));
        s.push_str(&math(r, symbols));
    }
    let mut out = format!("<math display=\"block\">{s}</math>\n");
    if let Some(v) = &e.value {
        out.push_str(&format!(
            "<div class=\"at\">at q: <math>{}</math></div>\n",
            math(v, symbols)
        ));
    }
    out
}

const STYLE: &str =
    "body{font-family:serif;max-width:60em;margin:2em auto;padding:0 1em;line-height:1.4}\
h1{font-size:1.5em}h2{font-size:1.2em;border-bottom:1px solid #ccc}\
math[display=block]{margin:0.6em 0;overflow-x:auto}.at{color:#555;margin-left:2em}\
code{background:#f3f3f3;padding:0 0.2em}\
table.dh{border-collapse:collapse;margin:0.6em 2em}table.dh th{border-bottom:1px solid #999}\
table.dh td,table.dh th{padding:0.1em 0.8em;text-align:center}";

/// The whole derivation as an HTML page.
pub fn document(ex: &Explanation) -> String {
    let symbols = &ex.fk.symbols;
    let title = format!(
        "Forward kinematics of {}, frame {}",
        html_escape(&ex.model),
        html_escape(&ex.frame)
    );
    let mut out = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{title}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n<h1>{title}</h1>\n"
    );
    for s in &ex.sections {
        // Linkable sections: `page.html#translational-kinematics`.
        let id: String = s
            .title
            .to_lowercase()
            .chars()
            .map(|c| if c.is_ascii_alphanumeric() { c } else { '-' })
            .collect();
        out.push_str(&format!("<h2 id=\"{id}\">{}</h2>\n", html_escape(&s.title)));
        for item in &s.items {
            match item {
                Item::Para(p) => out.push_str(&format!("<p>{}</p>\n", prose(p, symbols))),
                Item::Eq(e) => out.push_str(&equation(e, symbols)),
                Item::Table { header, rows } => {
                    let row = |r: &[super::math::Math], tag: &str| {
                        let cells: String = r
                            .iter()
                            .map(|m| format!("<{tag}><math>{}</math></{tag}>", math(m, symbols)))
                            .collect();
                        format!("<tr>{cells}</tr>\n")
                    };
                    out.push_str("<table class=\"dh\">\n");
                    out.push_str(&row(header, "th"));
                    for r in rows {
                        out.push_str(&row(r, "td"));
                    }
                    out.push_str("</table>\n");
                }
            }
        }
    }
    out.push_str("</body>\n</html>\n");
    out
}
