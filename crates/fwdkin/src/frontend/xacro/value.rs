//! The values of xacro's expression language, with Python's conversions to
//! text (`str()`), truth and equality, so that an expanded file reads as
//! Python xacro's does (`0.5`, `1e-05`, `True`, `[1, 2]`).

use super::xml::Elem;
use std::rc::Rc;

/// A value of a xacro expression or property.
#[derive(Clone, Debug)]
pub(crate) enum Value {
    None,
    Bool(bool),
    Int(i64),
    Float(f64),
    Str(Rc<str>),
    List(Rc<Vec<Value>>),
    /// A dict in insertion order (YAML mappings, `dict(...)`).
    Dict(Rc<Vec<(Value, Value)>>),
    /// A built-in function, by its full name (`math.sin`, `len`, `xacro.load_yaml`).
    Func(&'static str),
    /// A built-in namespace (`math`, `xacro`, `python`).
    Module(&'static str),
    /// A property namespace made by `<xacro:include ns="...">`.
    Namespace(Rc<super::scope::Scope>),
    /// An XML block: a `*param` of a macro (already expanded) or a block
    /// property (`<xacro:property name="b"> ... </xacro:property>`, expanded
    /// where it is inserted).
    Block {
        elem: Rc<Elem>,
        expanded: bool,
    },
}

impl Value {
    pub(crate) fn str(s: &str) -> Value {
        Value::Str(Rc::from(s))
    }

    /// Python's type name, for error messages.
    pub(crate) fn type_name(&self) -> &'static str {
        match self {
            Value::None => "NoneType",
            Value::Bool(_) => "bool",
            Value::Int(_) => "int",
            Value::Float(_) => "float",
            Value::Str(_) => "str",
            Value::List(_) => "list",
            Value::Dict(_) => "dict",
            Value::Func(_) => "function",
            Value::Module(_) | Value::Namespace(_) => "namespace",
            Value::Block { .. } => "block",
        }
    }

    /// Python's `bool(value)`.
    pub(crate) fn truthy(&self) -> bool {
        match self {
            Value::None => false,
            Value::Bool(b) => *b,
            Value::Int(i) => *i != 0,
            Value::Float(f) => *f != 0.0,
            Value::Str(s) => !s.is_empty(),
            Value::List(l) => !l.is_empty(),
            Value::Dict(d) => !d.is_empty(),
            _ => true,
        }
    }

    /// The value as a number (bools are 0 and 1, as in Python).
    pub(crate) fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Bool(b) => Some(f64::from(u8::from(*b))),
            Value::Int(i) => Some(*i as f64),
            Value::Float(f) => Some(*f),
            _ => None,
        }
    }

    /// Python's `str(value)`.
    pub(crate) fn to_text(&self) -> String {
        match self {
            Value::Str(s) => s.to_string(),
            other => other.repr(),
        }
    }

    /// Python's `repr(value)`.
    pub(crate) fn repr(&self) -> String {
        match self {
            Value::None => "None".into(),
            Value::Bool(true) => "True".into(),
            Value::Bool(false) => "False".into(),
            Value::Int(i) => i.to_string(),
            Value::Float(f) => float_repr(*f),
            Value::Str(s) => format!("'{}'", s.replace('\\', "\\\\").replace('\'', "\\'")),
            Value::List(l) => {
                let items: Vec<String> = l.iter().map(Value::repr).collect();
                format!("[{}]", items.join(", "))
            }
            Value::Dict(d) => {
                let items: Vec<String> = d
                    .iter()
                    .map(|(k, v)| format!("{}: {}", k.repr(), v.repr()))
                    .collect();
                format!("{{{}}}", items.join(", "))
            }
            Value::Func(name) => format!("<built-in function {name}>"),
            Value::Module(name) => format!("<namespace {name}>"),
            Value::Namespace(_) => "<namespace>".into(),
            Value::Block { elem, .. } => format!("<block <{}>>", elem.name),
        }
    }

    /// Python's `==`.
    pub(crate) fn equals(&self, other: &Value) -> bool {
        match (self, other) {
            (Value::None, Value::None) => true,
            (Value::Str(a), Value::Str(b)) => a == b,
            (Value::List(a), Value::List(b)) => {
                a.len() == b.len() && a.iter().zip(b.iter()).all(|(x, y)| x.equals(y))
            }
            (Value::Dict(a), Value::Dict(b)) => {
                a.len() == b.len()
                    && a.iter().all(|(k, v)| {
                        b.iter()
                            .find(|(k2, _)| k2.equals(k))
                            .is_some_and(|(_, v2)| v2.equals(v))
                    })
            }
            (Value::Int(a), Value::Int(b)) => a == b,
            (a, b) => match (a.as_f64(), b.as_f64()) {
                (Some(x), Some(y)) => x == y,
                _ => false,
            },
        }
    }
}

/// Python's `repr(float)`: the shortest text that reads back as the same
/// number, in exponent form below 1e-4 and from 1e16 on (`1e-05`, `1e+16`),
/// and always with a `.` or an exponent (`1.0`).
pub(crate) fn float_repr(f: f64) -> String {
    if f.is_nan() {
        return "nan".into();
    }
    if f.is_infinite() {
        return if f > 0.0 { "inf".into() } else { "-inf".into() };
    }
    if f == 0.0 {
        return if f.is_sign_negative() { "-0.0" } else { "0.0" }.into();
    }
    // `{:e}` is the shortest round-trip form: `d.ddde±x`.
    let sci = format!("{:e}", f);
    let (mantissa, exp) = sci.split_once('e').unwrap_or((&sci, "0"));
    let exp: i32 = exp.parse().unwrap_or(0);
    let negative = mantissa.starts_with('-');
    let digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
    let sign = if negative { "-" } else { "" };
    if (-4..16).contains(&exp) {
        let point = exp + 1; // digits before the decimal point
        let text = if point <= 0 {
            format!("0.{}{}", "0".repeat((-point) as usize), digits)
        } else if point as usize >= digits.len() {
            format!("{}{}.0", digits, "0".repeat(point as usize - digits.len()))
        } else {
            format!(
                "{}.{}",
                &digits[..point as usize],
                &digits[point as usize..]
            )
        };
        format!("{sign}{text}")
    } else {
        let m = if digits.len() > 1 {
            format!("{}.{}", &digits[..1], &digits[1..])
        } else {
            digits
        };
        let esign = if exp < 0 { '-' } else { '+' };
        format!("{sign}{m}e{esign}{:02}", exp.abs())
    }
}

/// Python xacro's reading of a property's text: `'quoted'` is the string
/// inside, a whole `int()` or `float()` literal is that number, `true` /
/// `True` / `false` / `False` a bool, and anything else (also any text with
/// `_`, which Python would read as a digit separator) stays text.
pub(crate) fn literal(text: &str) -> Value {
    if text.len() >= 2 && text.starts_with('\'') && text.ends_with('\'') {
        return Value::str(&text[1..text.len() - 1]);
    }
    if text.contains('_') {
        return Value::str(text);
    }
    if let Some(i) = parse_py_int(text) {
        return Value::Int(i);
    }
    if let Some(f) = parse_py_float(text) {
        return Value::Float(f);
    }
    match text {
        "true" | "True" => Value::Bool(true),
        "false" | "False" => Value::Bool(false),
        _ => Value::str(text),
    }
}

/// Python's `int(text)` for base-10 text (surrounding whitespace allowed).
pub(crate) fn parse_py_int(text: &str) -> Option<i64> {
    let t = text.trim();
    let digits = t.strip_prefix(['+', '-']).unwrap_or(t);
    if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    t.parse().ok()
}

/// Python's `float(text)`: a decimal number, `inf`, `infinity` or `nan`
/// (any case, optional sign, surrounding whitespace allowed).
pub(crate) fn parse_py_float(text: &str) -> Option<f64> {
    let t = text.trim();
    let body = t.strip_prefix(['+', '-']).unwrap_or(t);
    let lower = body.to_ascii_lowercase();
    if matches!(lower.as_str(), "inf" | "infinity" | "nan") {
        return t.to_ascii_lowercase().parse().ok();
    }
    let ok = !body.is_empty()
        && body
            .bytes()
            .all(|b| b.is_ascii_digit() || matches!(b, b'.' | b'e' | b'E' | b'+' | b'-'))
        && body
            .bytes()
            .next()
            .is_some_and(|b| b.is_ascii_digit() || b == b'.');
    if !ok {
        return None;
    }
    t.parse().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floats_print_as_python_does() {
        assert_eq!(float_repr(0.5), "0.5");
        assert_eq!(float_repr(1.0), "1.0");
        assert_eq!(float_repr(1e-5), "1e-05");
        assert_eq!(float_repr(0.0001), "0.0001");
        assert_eq!(float_repr(1e16), "1e+16");
        assert_eq!(float_repr(123456.0), "123456.0");
        assert_eq!(float_repr(std::f64::consts::PI), "3.141592653589793");
        assert_eq!(float_repr(-0.1625), "-0.1625");
        assert_eq!(float_repr(2.5e-10), "2.5e-10");
    }

    #[test]
    fn literals_are_typed_as_python_xacro_does() {
        assert!(matches!(literal("3"), Value::Int(3)));
        assert!(matches!(literal("0.5"), Value::Float(f) if f == 0.5));
        assert!(matches!(literal("true"), Value::Bool(true)));
        assert!(matches!(literal("1_0"), Value::Str(_)));
        assert!(matches!(literal("'7'"), Value::Str(s) if &*s == "7"));
        assert!(matches!(literal("base_link"), Value::Str(_)));
    }
}
