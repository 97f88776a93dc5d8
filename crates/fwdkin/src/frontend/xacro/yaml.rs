//! The YAML that `xacro.load_yaml` reads: the block and flow mappings and
//! sequences, comments, quoted and plain scalars that robot configuration
//! files use, with PyYAML's typing of plain scalars (YAML 1.1: `yes`/`no`
//! are bools, a float needs a `.`) and xacro's unit tags (`!degrees 90`,
//! `!radians`, `!meters`, `!millimeters`, `!foot`, `!inches`). Anchors,
//! aliases, block scalars (`|`, `>`) and multi-document files are refused
//! with their line.

use super::value::Value;
use std::rc::Rc;

struct Line {
    indent: usize,
    text: String,
    no: usize,
}

/// Parses YAML `text`; errors are `line N: message`.
pub(crate) fn parse(
    text: &str,
    eval_unit: &mut dyn FnMut(&str) -> Result<f64, String>,
) -> Result<Value, String> {
    let mut lines = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let no = i + 1;
        let stripped = strip_comment(raw);
        let trimmed = stripped.trim_end();
        if trimmed.trim().is_empty() || trimmed == "---" || trimmed == "..." {
            continue;
        }
        if trimmed.starts_with("---") || trimmed.starts_with('%') {
            return Err(format!(
                "line {no}: YAML directives and documents after the first are not supported"
            ));
        }
        if raw.starts_with('\t') {
            return Err(format!(
                "line {no}: tabs are not allowed for YAML indentation"
            ));
        }
        let indent = trimmed.len() - trimmed.trim_start().len();
        lines.push(Line {
            indent,
            text: trimmed.trim_start().to_string(),
            no,
        });
    }
    if lines.is_empty() {
        return Ok(Value::None);
    }
    let mut p = Parser {
        lines,
        pos: 0,
        eval_unit,
    };
    let v = p.node(0)?;
    if let Some(l) = p.lines.get(p.pos) {
        return Err(format!(
            "line {}: unexpected '{}' (wrong indentation?)",
            l.no, l.text
        ));
    }
    Ok(v)
}

fn strip_comment(line: &str) -> &str {
    let mut quote = None;
    let mut prev_space = true;
    for (i, c) in line.char_indices() {
        match quote {
            Some(q) if c == q => quote = None,
            Some(_) => {}
            None if c == '\'' || c == '"' => quote = Some(c),
            None if c == '#' && prev_space => return &line[..i],
            None => {}
        }
        prev_space = c.is_whitespace();
    }
    line
}

struct Parser<'a> {
    lines: Vec<Line>,
    pos: usize,
    eval_unit: &'a mut dyn FnMut(&str) -> Result<f64, String>,
}

fn is_seq_item(text: &str) -> bool {
    text == "-" || text.starts_with("- ")
}

/// The byte position of a mapping's `:` (followed by a space or the end), outside quotes and brackets.
fn key_colon(text: &str) -> Option<usize> {
    let b = text.as_bytes();
    let mut quote = None;
    let mut depth = 0i32;
    for (i, &c) in b.iter().enumerate() {
        match quote {
            Some(q) if c == q => quote = None,
            Some(_) => {}
            None => match c {
                b'\'' | b'"' if i == 0 => quote = Some(c),
                b'[' | b'{' => depth += 1,
                b']' | b'}' => depth -= 1,
                b':' if depth == 0 && (i + 1 == b.len() || b[i + 1] == b' ') => return Some(i),
                _ => {}
            },
        }
    }
    None
}

impl Parser<'_> {
    fn node(&mut self, min_indent: usize) -> Result<Value, String> {
        let Some(line) = self.lines.get(self.pos) else {
            return Ok(Value::None);
        };
        if line.indent < min_indent {
            return Ok(Value::None);
        }
        let indent = line.indent;
        if is_seq_item(&line.text) {
            self.seq(indent)
        } else if key_colon(&line.text).is_some() {
            self.map(indent)
        } else {
            let (text, no) = (line.text.clone(), line.no);
            self.pos += 1;
            let text = self.flow_continuation(text, indent)?;
            self.inline(&text, no)
        }
    }

    fn seq(&mut self, indent: usize) -> Result<Value, String> {
        let mut items = Vec::new();
        while let Some(line) = self.lines.get(self.pos) {
            if line.indent != indent || !is_seq_item(&line.text) {
                if line.indent > indent {
                    return Err(format!("line {}: wrong indentation", line.no));
                }
                break;
            }
            let rest = line.text[1..].trim_start().to_string();
            if rest.is_empty() {
                self.pos += 1;
                items.push(self.node(indent + 1)?);
            } else {
                let offset = line.text.len() - rest.len();
                self.lines[self.pos].indent = indent + offset;
                self.lines[self.pos].text = rest;
                items.push(self.node(indent + offset)?);
            }
        }
        Ok(Value::List(Rc::new(items)))
    }

    fn map(&mut self, indent: usize) -> Result<Value, String> {
        let mut entries: Vec<(Value, Value)> = Vec::new();
        while let Some(line) = self.lines.get(self.pos) {
            if line.indent < indent || is_seq_item(&line.text) && line.indent == indent {
                break;
            }
            if line.indent > indent {
                return Err(format!("line {}: wrong indentation", line.no));
            }
            let no = line.no;
            let Some(colon) = key_colon(&line.text) else {
                return Err(format!(
                    "line {no}: expected 'key: value', found '{}'",
                    line.text
                ));
            };
            let key_text = line.text[..colon].trim().to_string();
            let value_text = line.text[colon + 1..].trim().to_string();
            if key_text == "<<"
                || key_text.starts_with(['&', '*'])
                || value_text.starts_with(['&', '*'])
            {
                return Err(format!(
                    "line {no}: YAML anchors, aliases and merge keys are not supported"
                ));
            }
            let key = self.scalar(&key_text, no)?;
            self.pos += 1;
            let value = if value_text.is_empty() {
                match self.lines.get(self.pos) {
                    Some(next) if next.indent > indent => self.node(indent + 1)?,
                    Some(next) if next.indent == indent && is_seq_item(&next.text) => {
                        self.seq(indent)?
                    }
                    _ => Value::None,
                }
            } else {
                let text = self.flow_continuation(value_text, indent)?;
                self.inline(&text, no)?
            };
            if let Some(slot) = entries.iter_mut().find(|(k, _)| k.equals(&key)) {
                slot.1 = value;
            } else {
                entries.push((key, value));
            }
        }
        Ok(Value::Dict(Rc::new(entries)))
    }

    /// A flow collection that continues on the next lines: joined until its brackets close.
    fn flow_continuation(&mut self, mut text: String, indent: usize) -> Result<String, String> {
        if !text.starts_with(['[', '{']) {
            return Ok(text);
        }
        while bracket_depth(&text) > 0 {
            match self.lines.get(self.pos) {
                Some(l) if l.indent > indent || bracket_depth(&text) > 0 => {
                    text.push(' ');
                    text.push_str(&l.text);
                    self.pos += 1;
                }
                _ => break,
            }
        }
        Ok(text)
    }

    fn inline(&mut self, text: &str, no: usize) -> Result<Value, String> {
        if text.starts_with('|') || text.starts_with('>') {
            return Err(format!(
                "line {no}: YAML block scalars ('|', '>') are not supported"
            ));
        }
        if text.starts_with(['[', '{']) {
            let mut f = Flow {
                s: text.as_bytes(),
                i: 0,
                text,
            };
            let v = f.value(self, no)?;
            f.ws();
            if f.i < f.s.len() {
                return Err(format!(
                    "line {no}: unexpected '{}' after a flow collection",
                    &text[f.i..]
                ));
            }
            return Ok(v);
        }
        self.scalar(text, no)
    }

    fn scalar(&mut self, text: &str, no: usize) -> Result<Value, String> {
        let text = text.trim();
        if let Some(rest) = text.strip_prefix('!') {
            let (tag, value) = rest.split_once(' ').unwrap_or((rest, ""));
            let factor = match tag {
                "radians" | "meters" => 1.0,
                "degrees" => std::f64::consts::PI / 180.0,
                "millimeters" => 0.001,
                "foot" => 0.3048,
                "inches" => 0.0254,
                _ => return Err(format!("line {no}: unknown YAML tag '!{tag}'")),
            };
            let v = (self.eval_unit)(value.trim()).map_err(|e| format!("line {no}: {e}"))?;
            return Ok(Value::Float(v * factor));
        }
        if text.starts_with(['&', '*']) {
            return Err(format!(
                "line {no}: YAML anchors and aliases are not supported"
            ));
        }
        if let Some(inner) = text.strip_prefix('\'') {
            let Some(inner) = inner.strip_suffix('\'') else {
                return Err(format!("line {no}: unterminated string {text}"));
            };
            return Ok(Value::str(&inner.replace("''", "'")));
        }
        if let Some(inner) = text.strip_prefix('"') {
            let Some(inner) = inner.strip_suffix('"') else {
                return Err(format!("line {no}: unterminated string {text}"));
            };
            let mut out = String::new();
            let mut chars = inner.chars();
            while let Some(c) = chars.next() {
                if c == '\\' {
                    match chars.next() {
                        Some('n') => out.push('\n'),
                        Some('t') => out.push('\t'),
                        Some(o) => out.push(o),
                        None => {}
                    }
                } else {
                    out.push(c);
                }
            }
            return Ok(Value::str(&out));
        }
        Ok(plain(text))
    }
}

fn bracket_depth(text: &str) -> i32 {
    let mut depth = 0;
    let mut quote = None;
    for c in text.chars() {
        match quote {
            Some(q) if c == q => quote = None,
            Some(_) => {}
            None => match c {
                '\'' | '"' => quote = Some(c),
                '[' | '{' => depth += 1,
                ']' | '}' => depth -= 1,
                _ => {}
            },
        }
    }
    depth
}

/// PyYAML's (YAML 1.1) typing of a plain scalar.
fn plain(text: &str) -> Value {
    match text {
        "" | "~" | "null" | "Null" | "NULL" => return Value::None,
        "yes" | "Yes" | "YES" | "true" | "True" | "TRUE" | "on" | "On" | "ON" => {
            return Value::Bool(true)
        }
        "no" | "No" | "NO" | "false" | "False" | "FALSE" | "off" | "Off" | "OFF" => {
            return Value::Bool(false)
        }
        _ => {}
    }
    let unsigned = text.strip_prefix(['-', '+']).unwrap_or(text);
    let negative = text.starts_with('-');
    if matches!(unsigned, ".inf" | ".Inf" | ".INF") {
        return Value::Float(if negative {
            f64::NEG_INFINITY
        } else {
            f64::INFINITY
        });
    }
    if matches!(text, ".nan" | ".NaN" | ".NAN") {
        return Value::Float(f64::NAN);
    }
    let clean: String = unsigned.chars().filter(|&c| c != '_').collect();
    let digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    if digits(&clean) && (clean == "0" || !clean.starts_with('0')) {
        if let Ok(i) = clean.parse::<i64>() {
            return Value::Int(if negative { -i } else { i });
        }
    }
    // A float: digits '.' digits, an optional exponent with a sign.
    let (mant, exp) = match clean.find(['e', 'E']) {
        Some(i) => (&clean[..i], Some(&clean[i + 1..])),
        None => (clean.as_str(), None),
    };
    let mant_ok = mant.contains('.')
        && mant.bytes().filter(|&b| b == b'.').count() == 1
        && mant.bytes().all(|b| b.is_ascii_digit() || b == b'.')
        && mant.len() > 1;
    let exp_ok = exp.is_none_or(|e| e.len() > 1 && e.starts_with(['+', '-']) && digits(&e[1..]));
    if mant_ok && exp_ok {
        if let Ok(f) = clean.parse::<f64>() {
            return Value::Float(if negative { -f } else { f });
        }
    }
    Value::str(text)
}

struct Flow<'t> {
    s: &'t [u8],
    i: usize,
    text: &'t str,
}

impl Flow<'_> {
    fn ws(&mut self) {
        while self.i < self.s.len() && self.s[self.i].is_ascii_whitespace() {
            self.i += 1;
        }
    }
    fn value(&mut self, p: &mut Parser, no: usize) -> Result<Value, String> {
        self.ws();
        match self.s.get(self.i) {
            Some(b'[') => {
                self.i += 1;
                let mut items = Vec::new();
                loop {
                    self.ws();
                    if self.s.get(self.i) == Some(&b']') {
                        self.i += 1;
                        break;
                    }
                    items.push(self.value(p, no)?);
                    self.ws();
                    match self.s.get(self.i) {
                        Some(b',') => self.i += 1,
                        Some(b']') => {
                            self.i += 1;
                            break;
                        }
                        _ => {
                            return Err(format!(
                                "line {no}: expected ',' or ']' in a flow sequence"
                            ))
                        }
                    }
                }
                Ok(Value::List(Rc::new(items)))
            }
            Some(b'{') => {
                self.i += 1;
                let mut entries = Vec::new();
                loop {
                    self.ws();
                    if self.s.get(self.i) == Some(&b'}') {
                        self.i += 1;
                        break;
                    }
                    let key = self.value(p, no)?;
                    self.ws();
                    if self.s.get(self.i) != Some(&b':') {
                        return Err(format!("line {no}: expected ':' in a flow mapping"));
                    }
                    self.i += 1;
                    let value = self.value(p, no)?;
                    entries.push((key, value));
                    self.ws();
                    match self.s.get(self.i) {
                        Some(b',') => self.i += 1,
                        Some(b'}') => {
                            self.i += 1;
                            break;
                        }
                        _ => {
                            return Err(format!(
                                "line {no}: expected ',' or '}}' in a flow mapping"
                            ))
                        }
                    }
                }
                Ok(Value::Dict(Rc::new(entries)))
            }
            Some(q @ (b'\'' | b'"')) => {
                let q = *q;
                let start = self.i;
                self.i += 1;
                while self.i < self.s.len() && self.s[self.i] != q {
                    if q == b'"' && self.s[self.i] == b'\\' {
                        self.i += 1;
                    }
                    self.i += 1;
                }
                self.i = (self.i + 1).min(self.s.len());
                let text = &self.text[start..self.i];
                p.scalar(text, no)
            }
            _ => {
                let start = self.i;
                while self.i < self.s.len() {
                    let c = self.s[self.i];
                    if matches!(c, b',' | b']' | b'}')
                        || (c == b':'
                            && self
                                .s
                                .get(self.i + 1)
                                .is_none_or(|n| n.is_ascii_whitespace()))
                    {
                        break;
                    }
                    self.i += 1;
                }
                p.scalar(&self.text[start..self.i], no)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn y(text: &str) -> String {
        parse(text, &mut |s| s.parse::<f64>().map_err(|e| e.to_string()))
            .map(|v| v.repr())
            .unwrap_or_else(|e| format!("error: {e}"))
    }

    #[test]
    fn block_and_flow_collections() {
        let text = "# limits\njoint1:\n  max: 3.14 # rad\n  min: -3.14\n  name: 'a b'\nlist:\n- 1\n- x: 2\n  y: [1, 2.5, c]\nflag: yes\nint: 7\nsci: 1e-3\nsci2: 1.0e-3\n";
        assert_eq!(
            y(text),
            "{'joint1': {'max': 3.14, 'min': -3.14, 'name': 'a b'}, 'list': [1, {'x': 2, 'y': [1, 2.5, 'c']}], 'flag': True, 'int': 7, 'sci': '1e-3', 'sci2': 0.001}"
        );
    }

    #[test]
    fn unit_tags_and_refusals() {
        assert_eq!(
            y("a: !degrees 90"),
            format!(
                "{{'a': {}}}",
                super::super::value::float_repr(std::f64::consts::FRAC_PI_2)
            )
        );
        assert!(y("a: &x 1\nb: *x").contains("line 1: YAML anchors"));
        assert!(y("a: |\n  text").contains("block scalars"));
    }
}
