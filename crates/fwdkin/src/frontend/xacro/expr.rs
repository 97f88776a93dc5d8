//! The expression language of `${...}`: a safe subset of Python's, parsed and
//! evaluated here (nothing is executed).
//!
//! Literals (`1`, `2.5`, `1e-3`, `'text'`, `"text"`, `True`, `False`,
//! `None`, lists `[a, b]`, tuples `(a, b)`, which are lists here and print
//! as `[a, b]`, where Python prints `(a, b)`); names (properties, macro
//! parameters, `pi`, `e`, `inf`, the `math`, `xacro` and `python`
//! namespaces); `a.b` (namespaces, YAML dicts); `a[i]`, `a[i:j]`; calls of
//! the built-in functions below; `+ - * / // % **`, unary `- + not`,
//! comparisons `== != < <= > >= in not in is is not` (chained),
//! `and`/`or` (short-circuit, returning an operand as Python does) and
//! `x if c else y`.
//!
//! Functions: `abs bool float int len list max min round str sum sorted range
//! any all dict`, every function of Python's `math` module that robot files
//! use (`sin cos tan asin acos atan atan2 sinh cosh tanh sqrt exp log log10
//! log2 pow fabs floor ceil fmod hypot copysign degrees radians isnan isinf
//! isclose trunc`), directly or as `math.NAME`; `xacro.load_yaml` /
//! `load_yaml`, `xacro.arg`, `xacro.abs_filename`, `xacro.dotify`,
//! `xacro.tokenize`, `xacro.fatal`, `xacro.message`, `xacro.warning`; the
//! string methods `upper lower strip lstrip rstrip split replace startswith
//! endswith join format`-less formatting is not supported, nor are lambdas,
//! comprehensions, assignments or any name starting with `__`.
//!
//! Bounds: sub-expressions nest at most [`MAX_EXPR_DEPTH`] deep (brackets,
//! unary operators, `**`, `x if c else y`, calls, indexing and attributes
//! each count one level; real robot files nest a few levels deep),
//! so parsing and evaluation use bounded stack. Chains of one operator
//! (`a + b + c ...`, `a and b and ...`) are flat and may be of any length;
//! a string or list made by `+` or `*` has at most [`MAX_VALUE_LEN`] bytes
//! or items.

use super::value::{float_repr, Value};
use std::rc::Rc;

/// How deep sub-expressions may nest in one `${...}` (see the module
/// documentation for what counts as a level).
pub const MAX_EXPR_DEPTH: usize = 100;

/// The most bytes of a string, or items of a list, that `+` and `*` may
/// make (a guard against `'x' * 1000000 * 1000000` and doubling chains).
pub const MAX_VALUE_LEN: usize = 1 << 24;

/// What an expression can see beyond the built-ins: properties, and the
/// functions that need the expander (files, arguments).
pub(crate) trait Env {
    /// The value of property `name`, `None` when there is none.
    fn lookup(&mut self, name: &str) -> Result<Option<Value>, String>;
    /// The value of `name` in an include namespace.
    fn lookup_in(
        &mut self,
        ns: &Rc<super::scope::Scope>,
        name: &str,
    ) -> Result<Option<Value>, String>;
    /// `xacro.load_yaml`, `xacro.arg`, `xacro.abs_filename`, messages.
    fn call_xacro(&mut self, func: &str, args: &[Value]) -> Result<Value, String>;
}

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Name(String),
    Int(i64),
    Float(f64),
    Str(String),
    Op(&'static str),
}

const OPS: [&str; 24] = [
    "**", "//", "==", "!=", "<=", ">=", "+", "-", "*", "/", "%", "<", ">", "(", ")", "[", "]", ",",
    ".", ":", "{", "}", "~", "=",
];

fn tokenize(src: &str) -> Result<Vec<Tok>, String> {
    let b = src.as_bytes();
    let mut i = 0;
    let mut out = Vec::new();
    while i < b.len() {
        let c = b[i];
        if c.is_ascii_whitespace() {
            i += 1;
        } else if c.is_ascii_digit() || (c == b'.' && b.get(i + 1).is_some_and(u8::is_ascii_digit))
        {
            let start = i;
            while i < b.len() && (b[i].is_ascii_digit() || b[i] == b'.' || b[i] == b'_') {
                i += 1;
            }
            if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
                let mut j = i + 1;
                if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
                    j += 1;
                }
                if j < b.len() && b[j].is_ascii_digit() {
                    i = j;
                    while i < b.len() && b[i].is_ascii_digit() {
                        i += 1;
                    }
                }
            }
            let text: String = src[start..i].chars().filter(|&c| c != '_').collect();
            if text.contains(['.', 'e', 'E']) {
                let v = text
                    .parse()
                    .map_err(|_| format!("malformed number '{}'", &src[start..i]))?;
                out.push(Tok::Float(v));
            } else {
                match text.parse() {
                    Ok(v) => out.push(Tok::Int(v)),
                    Err(_) => out
                        .push(Tok::Float(text.parse().map_err(|_| {
                            format!("malformed number '{}'", &src[start..i])
                        })?)),
                }
            }
        } else if c.is_ascii_alphabetic() || c == b'_' || c >= 0x80 {
            let start = i;
            while i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'_' || b[i] >= 0x80) {
                i += 1;
            }
            out.push(Tok::Name(src[start..i].to_string()));
        } else if c == b'\'' || c == b'"' {
            let quote = c as char;
            let mut s = String::new();
            let mut chars = src[i + 1..].char_indices();
            let mut closed = None;
            while let Some((k, ch)) = chars.next() {
                if ch == quote {
                    closed = Some(k);
                    break;
                }
                if ch == '\\' {
                    match chars.next() {
                        Some((_, 'n')) => s.push('\n'),
                        Some((_, 't')) => s.push('\t'),
                        Some((_, other)) => s.push(other),
                        None => break,
                    }
                } else {
                    s.push(ch);
                }
            }
            let Some(k) = closed else {
                return Err(format!("unterminated string starting at {}", &src[i..]));
            };
            i += 1 + k + 1;
            out.push(Tok::Str(s));
        } else {
            let rest = &src[i..];
            let Some(op) = OPS.iter().find(|op| rest.starts_with(**op)) else {
                let ch = rest.chars().next().unwrap_or('?');
                return Err(format!("unexpected character '{ch}'"));
            };
            out.push(Tok::Op(op));
            i += op.len();
        }
    }
    Ok(out)
}

/// A parsed expression.
#[derive(Clone, Debug)]
enum Ast {
    Const(Value),
    Name(String),
    List(Vec<Ast>),
    Attr(Box<Ast>, String),
    Index(Box<Ast>, Box<Ast>),
    Slice(Box<Ast>, Option<Box<Ast>>, Option<Box<Ast>>),
    /// A call: the function, its arguments and its keyword arguments.
    Call(Box<Ast>, Vec<Ast>, Vec<(String, Ast)>),
    Unary(&'static str, Box<Ast>),
    Binary(&'static str, Box<Ast>, Box<Ast>),
    /// A left-associative chain `a op b op c ...` of `+ -` or `* / // %`,
    /// flat so that its length costs no stack.
    Chain(Box<Ast>, Vec<(&'static str, Ast)>),
    Compare(Box<Ast>, Vec<(&'static str, Ast)>),
    /// `a and b and ...`, flat.
    And(Vec<Ast>),
    /// `a or b or ...`, flat.
    Or(Vec<Ast>),
    IfElse(Box<Ast>, Box<Ast>, Box<Ast>),
}

struct Parser {
    toks: Vec<Tok>,
    pos: usize,
    /// How deep the parse nests now (bounded by [`MAX_EXPR_DEPTH`]).
    depth: usize,
}

impl Parser {
    /// One level deeper; an error past [`MAX_EXPR_DEPTH`]. Every call is
    /// paired with a `self.depth -= 1` once the level's node is built.
    fn enter(&mut self) -> Result<(), String> {
        if self.depth >= MAX_EXPR_DEPTH {
            return Err(format!(
                "the expression nests more than {MAX_EXPR_DEPTH} deep (at {})",
                self.found()
            ));
        }
        self.depth += 1;
        Ok(())
    }
    fn peek(&self) -> Option<&Tok> {
        self.toks.get(self.pos)
    }
    fn is_op(&self, op: &str) -> bool {
        matches!(self.peek(), Some(Tok::Op(o)) if *o == op)
    }
    fn is_kw(&self, kw: &str) -> bool {
        matches!(self.peek(), Some(Tok::Name(n)) if n == kw)
    }
    fn eat_op(&mut self, op: &str) -> bool {
        let yes = self.is_op(op);
        if yes {
            self.pos += 1;
        }
        yes
    }
    fn eat_kw(&mut self, kw: &str) -> bool {
        let yes = self.is_kw(kw);
        if yes {
            self.pos += 1;
        }
        yes
    }
    fn expect_op(&mut self, op: &str) -> Result<(), String> {
        if self.eat_op(op) {
            Ok(())
        } else {
            Err(format!("expected '{op}', found {}", self.found()))
        }
    }
    fn found(&self) -> String {
        match self.peek() {
            None => "the end of the expression".into(),
            Some(Tok::Name(n)) => format!("'{n}'"),
            Some(Tok::Int(i)) => format!("'{i}'"),
            Some(Tok::Float(f)) => format!("'{}'", float_repr(*f)),
            Some(Tok::Str(s)) => format!("'{s}'"),
            Some(Tok::Op("=")) => {
                "'=' (assignment is not an expression; did you mean '=='?)".into()
            }
            Some(Tok::Op(o)) => format!("'{o}'"),
        }
    }

    fn expr(&mut self) -> Result<Ast, String> {
        self.enter()?;
        let e = self.expr_inner();
        self.depth -= 1;
        e
    }
    fn expr_inner(&mut self) -> Result<Ast, String> {
        if self.is_kw("lambda") {
            return Err("lambda is not supported in xacro expressions".into());
        }
        let body = self.or()?;
        if self.eat_kw("if") {
            let cond = self.or()?;
            if !self.eat_kw("else") {
                return Err(format!("expected 'else', found {}", self.found()));
            }
            let other = self.expr()?;
            return Ok(Ast::IfElse(Box::new(cond), Box::new(body), Box::new(other)));
        }
        Ok(body)
    }
    fn or(&mut self) -> Result<Ast, String> {
        let first = self.and()?;
        if !self.is_kw("or") {
            return Ok(first);
        }
        let mut items = vec![first];
        while self.eat_kw("or") {
            items.push(self.and()?);
        }
        Ok(Ast::Or(items))
    }
    fn and(&mut self) -> Result<Ast, String> {
        let first = self.not()?;
        if !self.is_kw("and") {
            return Ok(first);
        }
        let mut items = vec![first];
        while self.eat_kw("and") {
            items.push(self.not()?);
        }
        Ok(Ast::And(items))
    }
    fn not(&mut self) -> Result<Ast, String> {
        if self.eat_kw("not") {
            self.enter()?;
            let operand = self.not();
            self.depth -= 1;
            return Ok(Ast::Unary("not", Box::new(operand?)));
        }
        self.comparison()
    }
    fn comparison(&mut self) -> Result<Ast, String> {
        let first = self.arith()?;
        let mut rest = Vec::new();
        loop {
            let op = if let Some(Tok::Op(o)) = self.peek() {
                match *o {
                    "==" | "!=" | "<" | "<=" | ">" | ">=" => {
                        let o = *o;
                        self.pos += 1;
                        o
                    }
                    _ => break,
                }
            } else if self.eat_kw("in") {
                "in"
            } else if self.is_kw("not")
                && matches!(self.toks.get(self.pos + 1), Some(Tok::Name(n)) if n == "in")
            {
                self.pos += 2;
                "not in"
            } else if self.eat_kw("is") {
                if self.eat_kw("not") {
                    "is not"
                } else {
                    "is"
                }
            } else {
                break;
            };
            rest.push((op, self.arith()?));
        }
        Ok(if rest.is_empty() {
            first
        } else {
            Ast::Compare(Box::new(first), rest)
        })
    }
    fn arith(&mut self) -> Result<Ast, String> {
        let first = self.term()?;
        let mut rest = Vec::new();
        loop {
            let op = if self.eat_op("+") {
                "+"
            } else if self.eat_op("-") {
                "-"
            } else {
                break;
            };
            rest.push((op, self.term()?));
        }
        Ok(chain(first, rest))
    }
    fn term(&mut self) -> Result<Ast, String> {
        let first = self.factor()?;
        let mut rest = Vec::new();
        while let Some(op) = ["*", "/", "//", "%"].into_iter().find(|op| self.is_op(op)) {
            self.pos += 1;
            rest.push((op, self.factor()?));
        }
        Ok(chain(first, rest))
    }
    fn factor(&mut self) -> Result<Ast, String> {
        for op in ["-", "+", "~"] {
            if self.eat_op(op) {
                self.enter()?;
                let operand = self.factor();
                self.depth -= 1;
                return Ok(Ast::Unary(op, Box::new(operand?)));
            }
        }
        let base = self.primary()?;
        if self.eat_op("**") {
            self.enter()?;
            let exponent = self.factor();
            self.depth -= 1;
            return Ok(Ast::Binary("**", Box::new(base), Box::new(exponent?)));
        }
        Ok(base)
    }
    /// An atom and its postfix operations (calls, indexing, attributes),
    /// each of which nests the node one level deeper.
    fn primary(&mut self) -> Result<Ast, String> {
        let outer = self.depth;
        let e = self.postfix();
        self.depth = outer;
        e
    }
    fn postfix(&mut self) -> Result<Ast, String> {
        let mut e = self.atom()?;
        loop {
            if self.is_op("(") || self.is_op("[") || self.is_op(".") {
                self.enter()?;
            }
            if self.eat_op("(") {
                let (args, kwargs) = self.call_args()?;
                e = Ast::Call(Box::new(e), args, kwargs);
            } else if self.eat_op("[") {
                let lo = if self.is_op(":") {
                    None
                } else {
                    Some(self.expr()?)
                };
                if self.eat_op(":") {
                    let hi = if self.is_op("]") {
                        None
                    } else {
                        Some(Box::new(self.expr()?))
                    };
                    self.expect_op("]")?;
                    e = Ast::Slice(Box::new(e), lo.map(Box::new), hi);
                } else {
                    self.expect_op("]")?;
                    let index = lo.ok_or("empty index")?;
                    e = Ast::Index(Box::new(e), Box::new(index));
                }
            } else if self.eat_op(".") {
                match self.peek().cloned() {
                    Some(Tok::Name(n)) => {
                        self.pos += 1;
                        check_name(&n)?;
                        e = Ast::Attr(Box::new(e), n);
                    }
                    _ => return Err(format!("expected a name after '.', found {}", self.found())),
                }
            } else {
                return Ok(e);
            }
        }
    }
    /// A call's arguments up to `)`: positional, then `name=value` ones.
    #[allow(clippy::type_complexity)]
    fn call_args(&mut self) -> Result<(Vec<Ast>, Vec<(String, Ast)>), String> {
        let mut args = Vec::new();
        let mut kwargs = Vec::new();
        while !self.eat_op(")") {
            let keyword = match (self.peek(), self.toks.get(self.pos + 1)) {
                (Some(Tok::Name(n)), Some(Tok::Op("="))) => Some(n.clone()),
                _ => None,
            };
            if let Some(name) = keyword {
                self.pos += 2;
                kwargs.push((name, self.expr()?));
            } else if !kwargs.is_empty() {
                return Err("a positional argument after a keyword argument".into());
            } else {
                args.push(self.expr()?);
            }
            if self.is_kw("for") {
                return Err("comprehensions are not supported in xacro expressions".into());
            }
            if !self.eat_op(",") {
                self.expect_op(")")?;
                break;
            }
        }
        Ok((args, kwargs))
    }

    /// Comma-separated expressions up to `close` (a trailing comma allowed).
    fn items(&mut self, close: &str) -> Result<Vec<Ast>, String> {
        let mut items = Vec::new();
        while !self.eat_op(close) {
            items.push(self.expr()?);
            if self.is_kw("for") {
                return Err("comprehensions are not supported in xacro expressions".into());
            }
            if !self.eat_op(",") {
                self.expect_op(close)?;
                break;
            }
        }
        Ok(items)
    }
    fn atom(&mut self) -> Result<Ast, String> {
        let Some(tok) = self.peek().cloned() else {
            return Err("unexpected end of the expression".into());
        };
        self.pos += 1;
        Ok(match tok {
            Tok::Int(i) => Ast::Const(Value::Int(i)),
            Tok::Float(f) => Ast::Const(Value::Float(f)),
            Tok::Str(mut s) => {
                // Adjacent string literals concatenate.
                while let Some(Tok::Str(more)) = self.peek().cloned() {
                    self.pos += 1;
                    s.push_str(&more);
                }
                Ast::Const(Value::str(&s))
            }
            Tok::Name(n) => match n.as_str() {
                "True" => Ast::Const(Value::Bool(true)),
                "False" => Ast::Const(Value::Bool(false)),
                "None" => Ast::Const(Value::None),
                "and" | "or" | "not" | "if" | "else" | "in" | "is" | "for" | "import"
                | "lambda" => return Err(format!("unexpected '{n}'")),
                _ => {
                    check_name(&n)?;
                    Ast::Name(n)
                }
            },
            Tok::Op("(") => {
                let mut items = self.items(")")?;
                let trailing_comma = matches!(self.toks.get(self.pos - 2), Some(Tok::Op(",")));
                if items.len() == 1 && !trailing_comma {
                    items.remove(0)
                } else {
                    Ast::List(items)
                }
            }
            Tok::Op("[") => Ast::List(self.items("]")?),
            Tok::Op("=") => {
                self.pos -= 1;
                return Err("assignment ('=') is not an expression; did you mean '=='?".into());
            }
            Tok::Op(o) => {
                self.pos -= 1;
                return Err(format!("unexpected '{o}'"));
            }
        })
    }
}

/// `first` alone, or the flat chain `first op rest...`.
fn chain(first: Ast, rest: Vec<(&'static str, Ast)>) -> Ast {
    if rest.is_empty() {
        first
    } else {
        Ast::Chain(Box::new(first), rest)
    }
}

fn check_name(n: &str) -> Result<(), String> {
    if n.starts_with("__") {
        Err(format!("use of invalid name '{n}'"))
    } else {
        Ok(())
    }
}

/// Evaluates expression `src` (the text inside `${...}`).
pub(crate) fn eval(src: &str, env: &mut dyn Env) -> Result<Value, String> {
    let toks = tokenize(src)?;
    if toks.is_empty() {
        return Err("empty expression".into());
    }
    let mut p = Parser {
        toks,
        pos: 0,
        depth: 0,
    };
    let ast = p.expr()?;
    if p.pos < p.toks.len() {
        return Err(format!("unexpected {} in the expression", p.found()));
    }
    Evaluator { env }.eval(&ast)
}

struct Evaluator<'e> {
    env: &'e mut dyn Env,
}

const MATH_FUNCS: [&str; 31] = [
    "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "asinh", "acosh",
    "atanh", "sqrt", "exp", "log", "log10", "log2", "pow", "fabs", "floor", "ceil", "fmod",
    "hypot", "copysign", "degrees", "radians", "isnan", "isinf", "isclose", "trunc",
];
const BUILTIN_FUNCS: [&str; 16] = [
    "abs", "bool", "float", "int", "len", "list", "max", "min", "round", "str", "sum", "sorted",
    "range", "any", "all", "dict",
];
const XACRO_FUNCS: [&str; 9] = [
    "load_yaml",
    "arg",
    "abs_filename",
    "dotify",
    "tokenize",
    "fatal",
    "message",
    "warning",
    "error",
];

fn math_const(name: &str) -> Option<f64> {
    match name {
        "pi" => Some(std::f64::consts::PI),
        "e" => Some(std::f64::consts::E),
        "tau" => Some(std::f64::consts::TAU),
        "inf" => Some(f64::INFINITY),
        "nan" => Some(f64::NAN),
        _ => None,
    }
}

fn global(name: &str) -> Option<Value> {
    if let Some(v) = math_const(name) {
        return Some(Value::Float(v));
    }
    if let Some(f) = MATH_FUNCS.iter().find(|f| **f == name) {
        return Some(Value::Func(f));
    }
    // As Python xacro: only these built-ins are global, the rest is `python.NAME`.
    const GLOBAL: [&str; 12] = [
        "list", "dict", "len", "str", "float", "int", "bool", "min", "max", "round", "sorted",
        "range",
    ];
    if let Some(f) = GLOBAL.iter().find(|f| **f == name) {
        return Some(Value::Func(f));
    }
    match name {
        "math" => Some(Value::Module("math")),
        "xacro" => Some(Value::Module("xacro")),
        "python" => Some(Value::Module("python")),
        "load_yaml" => Some(Value::Func("xacro.load_yaml")),
        "abs_filename" => Some(Value::Func("xacro.abs_filename")),
        "dotify" => Some(Value::Func("xacro.dotify")),
        _ => None,
    }
}

fn module_attr(module: &str, name: &str) -> Option<Value> {
    match module {
        "math" => math_const(name).map(Value::Float).or_else(|| {
            MATH_FUNCS
                .iter()
                .find(|f| **f == name)
                .map(|f| Value::Func(f))
        }),
        "python" => BUILTIN_FUNCS
            .iter()
            .find(|f| **f == name)
            .map(|f| Value::Func(f)),
        "xacro" => XACRO_FUNCS.iter().find(|f| **f == name).map(|f| {
            Value::Func(match *f {
                "load_yaml" => "xacro.load_yaml",
                "arg" => "xacro.arg",
                "abs_filename" => "xacro.abs_filename",
                "dotify" => "xacro.dotify",
                "tokenize" => "xacro.tokenize",
                "fatal" => "xacro.fatal",
                "message" => "xacro.message",
                "warning" => "xacro.warning",
                _ => "xacro.error",
            })
        }),
        _ => None,
    }
}

fn num(v: &Value, what: &str) -> Result<f64, String> {
    v.as_f64().ok_or_else(|| {
        format!(
            "{what}: expected a number, got {} {}",
            v.type_name(),
            v.repr()
        )
    })
}

fn int_of(v: &Value, what: &str) -> Result<i64, String> {
    match v {
        Value::Int(i) => Ok(*i),
        Value::Bool(b) => Ok(i64::from(*b)),
        _ => Err(format!(
            "{what}: expected an integer, got {} {}",
            v.type_name(),
            v.repr()
        )),
    }
}

fn float_result(f: f64, what: &str) -> Result<Value, String> {
    if f.is_nan() {
        Err(format!("{what}: math domain error"))
    } else {
        Ok(Value::Float(f))
    }
}

fn compare(a: &Value, b: &Value) -> Result<std::cmp::Ordering, String> {
    match (a, b) {
        (Value::Str(x), Value::Str(y)) => Ok(x.cmp(y)),
        (Value::Int(x), Value::Int(y)) => Ok(x.cmp(y)),
        (Value::List(x), Value::List(y)) => {
            for (p, q) in x.iter().zip(y.iter()) {
                let o = compare(p, q)?;
                if o != std::cmp::Ordering::Equal {
                    return Ok(o);
                }
            }
            Ok(x.len().cmp(&y.len()))
        }
        _ => match (a.as_f64(), b.as_f64()) {
            (Some(x), Some(y)) => x
                .partial_cmp(&y)
                .ok_or_else(|| "comparison with nan".to_string()),
            _ => Err(format!(
                "cannot compare {} and {}",
                a.type_name(),
                b.type_name()
            )),
        },
    }
}

fn contains(haystack: &Value, needle: &Value) -> Result<bool, String> {
    match haystack {
        Value::Str(s) => match needle {
            Value::Str(n) => Ok(s.contains(&**n)),
            _ => Err(format!(
                "'in <string>' needs a string, got {}",
                needle.type_name()
            )),
        },
        Value::List(l) => Ok(l.iter().any(|x| x.equals(needle))),
        Value::Dict(d) => Ok(d.iter().any(|(k, _)| k.equals(needle))),
        Value::Namespace(_) => Err("'in' on a namespace is not supported".into()),
        other => Err(format!(
            "argument of type {} is not iterable",
            other.type_name()
        )),
    }
}

fn index_of(len: usize, i: i64) -> Option<usize> {
    let i = if i < 0 { i + len as i64 } else { i };
    (0..len as i64).contains(&i).then_some(i as usize)
}

fn items_of(v: &Value) -> Result<Vec<Value>, String> {
    match v {
        Value::List(l) => Ok(l.to_vec()),
        Value::Str(s) => Ok(s.chars().map(|c| Value::str(&c.to_string())).collect()),
        Value::Dict(d) => Ok(d.iter().map(|(k, _)| k.clone()).collect()),
        other => Err(format!("{} is not iterable", other.type_name())),
    }
}

fn checked(v: Option<i64>) -> Result<Value, String> {
    v.map(Value::Int)
        .ok_or_else(|| "integer overflow".to_string())
}

pub(crate) fn binary(op: &str, a: &Value, b: &Value) -> Result<Value, String> {
    use Value::{Bool, Float, Int, List, Str};
    let ints = match (a, b) {
        (Int(_) | Bool(_), Int(_) | Bool(_)) => Some((int_of(a, op)?, int_of(b, op)?)),
        _ => None,
    };
    match op {
        "+" => match (a, b) {
            (Str(x), Str(y)) => {
                check_len(x.len() + y.len())?;
                Ok(Value::str(&format!("{x}{y}")))
            }
            (List(x), List(y)) => {
                check_len(x.len() + y.len())?;
                Ok(List(Rc::new(x.iter().chain(y.iter()).cloned().collect())))
            }
            _ => match ints {
                Some((x, y)) => checked(x.checked_add(y)),
                None => arith(op, a, b, |x, y| x + y),
            },
        },
        "-" => match ints {
            Some((x, y)) => checked(x.checked_sub(y)),
            None => arith(op, a, b, |x, y| x - y),
        },
        "*" => match (a, b) {
            (Str(s), Int(n)) | (Int(n), Str(s)) => {
                let n = usize::try_from(*n).unwrap_or(0);
                check_len(s.len().saturating_mul(n))?;
                Ok(Value::str(&s.repeat(n)))
            }
            (List(l), Int(n)) | (Int(n), List(l)) => {
                let n = usize::try_from(*n).unwrap_or(0);
                check_len(l.len().saturating_mul(n))?;
                Ok(List(Rc::new(
                    std::iter::repeat_n(l.iter(), n)
                        .flatten()
                        .cloned()
                        .collect(),
                )))
            }
            _ => match ints {
                Some((x, y)) => checked(x.checked_mul(y)),
                None => arith(op, a, b, |x, y| x * y),
            },
        },
        "/" => {
            let (x, y) = (num(a, op)?, num(b, op)?);
            if y == 0.0 {
                return Err("division by zero".into());
            }
            Ok(Float(x / y))
        }
        "//" => match ints {
            Some((_, 0)) => Err("integer division by zero".into()),
            Some((x, y)) => checked(x.checked_div_euclid(y).map(|q| {
                // Python floors; div_euclid rounds toward -inf only for y > 0.
                if y < 0 && x.rem_euclid(y) != 0 {
                    q + 1
                } else {
                    q
                }
            })),
            None => {
                let (x, y) = (num(a, op)?, num(b, op)?);
                if y == 0.0 {
                    return Err("float floor division by zero".into());
                }
                Ok(Float((x / y).floor()))
            }
        },
        "%" => match (a, ints) {
            (Str(_), _) => Err("'%' string formatting is not supported; use str() and +".into()),
            (_, Some((_, 0))) => Err("integer modulo by zero".into()),
            (_, Some((x, y))) => Ok(Int(((x % y) + y) % y)),
            _ => {
                let (x, y) = (num(a, op)?, num(b, op)?);
                if y == 0.0 {
                    return Err("float modulo".into());
                }
                Ok(Float(x - y * (x / y).floor()))
            }
        },
        "**" => match ints {
            Some((x, y)) if y >= 0 => checked(u32::try_from(y).ok().and_then(|y| x.checked_pow(y))),
            _ => {
                let (x, y) = (num(a, op)?, num(b, op)?);
                float_result(x.powf(y), "**")
            }
        },
        _ => Err(format!("unsupported operator '{op}'")),
    }
}

/// The running value of a chain: `a + b + c ...` of strings or lists grows
/// one buffer (linear), not a new value per `+` (quadratic).
enum Concat {
    Value(Value),
    Str(String),
    List(Vec<Value>),
}

impl Concat {
    fn apply(self, op: &str, v: Value) -> Result<Concat, String> {
        if op == "+" {
            match (self, &v) {
                (Concat::Value(Value::Str(a)), Value::Str(_)) => {
                    let mut s = String::with_capacity(a.len());
                    s.push_str(&a);
                    return Concat::Str(s).apply(op, v);
                }
                (Concat::Value(Value::List(a)), Value::List(_)) => {
                    return Concat::List(a.to_vec()).apply(op, v);
                }
                (Concat::Str(mut s), Value::Str(b)) => {
                    check_len(s.len() + b.len())?;
                    s.push_str(b);
                    return Ok(Concat::Str(s));
                }
                (Concat::List(mut l), Value::List(b)) => {
                    check_len(l.len() + b.len())?;
                    l.extend(b.iter().cloned());
                    return Ok(Concat::List(l));
                }
                (other, _) => return Ok(Concat::Value(binary(op, &other.finish(), &v)?)),
            }
        }
        Ok(Concat::Value(binary(op, &self.finish(), &v)?))
    }
    fn finish(self) -> Value {
        match self {
            Concat::Value(v) => v,
            Concat::Str(s) => Value::str(&s),
            Concat::List(l) => Value::List(Rc::new(l)),
        }
    }
}

/// An error when a string or list would exceed [`MAX_VALUE_LEN`].
fn check_len(len: usize) -> Result<(), String> {
    if len > MAX_VALUE_LEN {
        Err(format!(
            "the value would be longer than {MAX_VALUE_LEN} characters or items"
        ))
    } else {
        Ok(())
    }
}

fn arith(op: &str, a: &Value, b: &Value, f: impl Fn(f64, f64) -> f64) -> Result<Value, String> {
    match (a.as_f64(), b.as_f64()) {
        (Some(x), Some(y)) => Ok(Value::Float(f(x, y))),
        _ => Err(format!(
            "unsupported operand types for {op}: {} and {}",
            a.type_name(),
            b.type_name()
        )),
    }
}

impl Evaluator<'_> {
    fn eval(&mut self, ast: &Ast) -> Result<Value, String> {
        match ast {
            Ast::Const(v) => Ok(v.clone()),
            Ast::Name(n) => {
                if let Some(v) = self.env.lookup(n)? {
                    return Ok(v);
                }
                global(n).ok_or_else(|| format!("name '{n}' is not defined"))
            }
            Ast::List(items) => Ok(Value::List(Rc::new(
                items
                    .iter()
                    .map(|i| self.eval(i))
                    .collect::<Result<_, _>>()?,
            ))),
            Ast::Attr(obj, name) => {
                let obj = self.eval(obj)?;
                self.attr(&obj, name)
            }
            Ast::Index(obj, index) => {
                let obj = self.eval(obj)?;
                let index = self.eval(index)?;
                match &obj {
                    Value::List(l) => {
                        let i = int_of(&index, "list index")?;
                        index_of(l.len(), i).map(|i| l[i].clone()).ok_or_else(|| {
                            format!("list index {i} out of range (length {})", l.len())
                        })
                    }
                    Value::Str(s) => {
                        let chars: Vec<char> = s.chars().collect();
                        let i = int_of(&index, "string index")?;
                        index_of(chars.len(), i)
                            .map(|i| Value::str(&chars[i].to_string()))
                            .ok_or_else(|| format!("string index {i} out of range"))
                    }
                    Value::Dict(d) => d
                        .iter()
                        .find(|(k, _)| k.equals(&index))
                        .map(|(_, v)| v.clone())
                        .ok_or_else(|| {
                            let keys: Vec<String> = d.iter().map(|(k, _)| k.to_text()).collect();
                            let hint = index
                                .as_text_opt()
                                .and_then(|i| crate::frontend::xacro::suggest(&i, keys.iter()))
                                .map(|s| format!(" (did you mean '{s}'?)"))
                                .unwrap_or_default();
                            format!("key {} not in the dict{hint}", index.repr())
                        }),
                    Value::Namespace(ns) => {
                        let name = index.to_text();
                        self.env
                            .lookup_in(ns, &name)?
                            .ok_or_else(|| format!("name '{name}' is not defined in the namespace"))
                    }
                    other => Err(format!("{} is not subscriptable", other.type_name())),
                }
            }
            Ast::Slice(obj, lo, hi) => {
                let obj = self.eval(obj)?;
                let bound = |me: &mut Self,
                             b: &Option<Box<Ast>>,
                             len: usize,
                             dflt: usize|
                 -> Result<usize, String> {
                    match b {
                        None => Ok(dflt),
                        Some(e) => {
                            let i = int_of(&me.eval(e)?, "slice index")?;
                            let i = if i < 0 { i + len as i64 } else { i };
                            Ok(i.clamp(0, len as i64) as usize)
                        }
                    }
                };
                match &obj {
                    Value::List(l) => {
                        let a = bound(self, lo, l.len(), 0)?;
                        let b = bound(self, hi, l.len(), l.len())?;
                        Ok(Value::List(Rc::new(l[a..b.max(a)].to_vec())))
                    }
                    Value::Str(s) => {
                        let chars: Vec<char> = s.chars().collect();
                        let a = bound(self, lo, chars.len(), 0)?;
                        let b = bound(self, hi, chars.len(), chars.len())?;
                        Ok(Value::str(&chars[a..b.max(a)].iter().collect::<String>()))
                    }
                    other => Err(format!("{} cannot be sliced", other.type_name())),
                }
            }
            Ast::Call(func, args, kwargs) => {
                let args: Vec<Value> = args
                    .iter()
                    .map(|a| self.eval(a))
                    .collect::<Result<_, _>>()?;
                if !kwargs.is_empty() {
                    // Only dict(a=1, b=2) takes keyword arguments (UR's macros use it).
                    let is_dict = matches!(&**func, Ast::Name(n) if n == "dict")
                        || matches!(&**func, Ast::Attr(m, n) if n == "dict" && matches!(&**m, Ast::Name(p) if p == "python"));
                    if !is_dict || !args.is_empty() {
                        return Err(
                            "keyword arguments are supported only in dict(name=value, ...)".into(),
                        );
                    }
                    let mut entries = Vec::new();
                    for (k, v) in kwargs {
                        entries.push((Value::str(k), self.eval(v)?));
                    }
                    return Ok(Value::Dict(Rc::new(entries)));
                }
                if let Ast::Attr(obj, method) = &**func {
                    let obj = self.eval(obj)?;
                    if let Value::Str(_) | Value::List(_) | Value::Dict(_) = &obj {
                        return method_call(&obj, method, &args);
                    }
                    let f = self.attr(&obj, method)?;
                    return self.call(&f, &args);
                }
                let f = self.eval(func)?;
                self.call(&f, &args)
            }
            Ast::Unary(op, e) => {
                let v = self.eval(e)?;
                match *op {
                    "not" => Ok(Value::Bool(!v.truthy())),
                    "-" => match v {
                        Value::Int(i) => checked(i.checked_neg()),
                        Value::Bool(b) => Ok(Value::Int(-i64::from(b))),
                        other => Ok(Value::Float(-num(&other, "unary -")?)),
                    },
                    "+" => match v {
                        Value::Int(_) | Value::Float(_) => Ok(v),
                        other => Ok(Value::Float(num(&other, "unary +")?)),
                    },
                    _ => Ok(Value::Int(!int_of(&v, "~")?)),
                }
            }
            Ast::Binary(op, a, b) => {
                let a = self.eval(a)?;
                let b = self.eval(b)?;
                binary(op, &a, &b)
            }
            Ast::Compare(first, rest) => {
                let mut left = self.eval(first)?;
                for (op, right) in rest {
                    let right = self.eval(right)?;
                    let ok = match *op {
                        "==" => left.equals(&right),
                        "!=" => !left.equals(&right),
                        "<" => compare(&left, &right)?.is_lt(),
                        "<=" => compare(&left, &right)?.is_le(),
                        ">" => compare(&left, &right)?.is_gt(),
                        ">=" => compare(&left, &right)?.is_ge(),
                        "in" => contains(&right, &left)?,
                        "not in" => !contains(&right, &left)?,
                        "is" => is_same(&left, &right),
                        _ => !is_same(&left, &right),
                    };
                    if !ok {
                        return Ok(Value::Bool(false));
                    }
                    left = right;
                }
                Ok(Value::Bool(true))
            }
            Ast::Chain(first, rest) => {
                let mut acc = Concat::Value(self.eval(first)?);
                for (op, operand) in rest {
                    let v = self.eval(operand)?;
                    acc = acc.apply(op, v)?;
                }
                Ok(acc.finish())
            }
            Ast::And(items) => {
                let mut last = Value::Bool(true);
                for item in items {
                    last = self.eval(item)?;
                    if !last.truthy() {
                        break;
                    }
                }
                Ok(last)
            }
            Ast::Or(items) => {
                let mut last = Value::Bool(false);
                for item in items {
                    last = self.eval(item)?;
                    if last.truthy() {
                        break;
                    }
                }
                Ok(last)
            }
            Ast::IfElse(cond, yes, no) => {
                if self.eval(cond)?.truthy() {
                    self.eval(yes)
                } else {
                    self.eval(no)
                }
            }
        }
    }

    fn attr(&mut self, obj: &Value, name: &str) -> Result<Value, String> {
        match obj {
            Value::Module(m) => {
                module_attr(m, name).ok_or_else(|| format!("'{m}' has no attribute '{name}'"))
            }
            Value::Namespace(ns) => self
                .env
                .lookup_in(ns, name)?
                .ok_or_else(|| format!("name '{name}' is not defined")),
            Value::Dict(d) => d
                .iter()
                .find(|(k, _)| matches!(k, Value::Str(s) if &**s == name))
                .map(|(_, v)| v.clone())
                .ok_or_else(|| {
                    let keys: Vec<String> = d.iter().map(|(k, _)| k.to_text()).collect();
                    let hint = crate::frontend::xacro::suggest(name, keys.iter())
                        .map(|s| format!(" (did you mean '{s}'?)"))
                        .unwrap_or_default();
                    format!("the yaml dictionary has no key '{name}'{hint}")
                }),
            other => Err(format!("{} has no attribute '{name}'", other.type_name())),
        }
    }

    fn call(&mut self, f: &Value, args: &[Value]) -> Result<Value, String> {
        let Value::Func(name) = f else {
            return Err(format!("{} is not callable", f.type_name()));
        };
        if let Some(x) = name.strip_prefix("xacro.") {
            return self.env.call_xacro(x, args);
        }
        builtin(name, args)
    }
}

fn is_same(a: &Value, b: &Value) -> bool {
    match (a, b) {
        (Value::None, Value::None) => true,
        (Value::Bool(x), Value::Bool(y)) => x == y,
        _ => false,
    }
}

impl Value {
    fn as_text_opt(&self) -> Option<String> {
        match self {
            Value::Str(s) => Some(s.to_string()),
            _ => None,
        }
    }
}

fn arity(name: &str, args: &[Value], lo: usize, hi: usize) -> Result<(), String> {
    if args.len() < lo || args.len() > hi {
        let want = if lo == hi {
            lo.to_string()
        } else {
            format!("{lo} to {hi}")
        };
        Err(format!(
            "{name}() takes {want} arguments, got {}",
            args.len()
        ))
    } else {
        Ok(())
    }
}

fn method_call(obj: &Value, method: &str, args: &[Value]) -> Result<Value, String> {
    let text_arg = |i: usize| -> Result<String, String> {
        match args.get(i) {
            Some(Value::Str(s)) => Ok(s.to_string()),
            Some(other) => Err(format!(
                "{method}(): expected a string, got {}",
                other.type_name()
            )),
            None => Err(format!("{method}(): missing argument")),
        }
    };
    match obj {
        Value::Str(s) => match method {
            "upper" => Ok(Value::str(&s.to_uppercase())),
            "lower" => Ok(Value::str(&s.to_lowercase())),
            "strip" => Ok(Value::str(s.trim())),
            "lstrip" => Ok(Value::str(s.trim_start())),
            "rstrip" => Ok(Value::str(s.trim_end())),
            "startswith" => Ok(Value::Bool(s.starts_with(&text_arg(0)?))),
            "endswith" => Ok(Value::Bool(s.ends_with(&text_arg(0)?))),
            "replace" => Ok(Value::str(&s.replace(&text_arg(0)?, &text_arg(1)?))),
            "split" => {
                let parts: Vec<Value> = if args.is_empty() {
                    s.split_whitespace().map(Value::str).collect()
                } else {
                    s.split(&text_arg(0)?).map(Value::str).collect()
                };
                Ok(Value::List(Rc::new(parts)))
            }
            "join" => {
                let items = items_of(args.first().ok_or("join(): missing argument")?)?;
                let texts: Vec<String> = items.iter().map(Value::to_text).collect();
                Ok(Value::str(&texts.join(s)))
            }
            _ => Err(format!("str has no method '{method}' in xacro expressions")),
        },
        Value::Dict(d) => match method {
            "keys" => Ok(Value::List(Rc::new(
                d.iter().map(|(k, _)| k.clone()).collect(),
            ))),
            "values" => Ok(Value::List(Rc::new(
                d.iter().map(|(_, v)| v.clone()).collect(),
            ))),
            "get" => {
                arity("get", args, 1, 2)?;
                Ok(d.iter()
                    .find(|(k, _)| k.equals(&args[0]))
                    .map(|(_, v)| v.clone())
                    .unwrap_or_else(|| args.get(1).cloned().unwrap_or(Value::None)))
            }
            // A YAML key named like a dict method is still reachable by `.`.
            _ => d
                .iter()
                .find(|(k, _)| matches!(k, Value::Str(s) if &**s == method))
                .map(|(_, v)| v.clone())
                .ok_or_else(|| format!("dict has no method '{method}'")),
        },
        Value::List(l) => match method {
            "index" => {
                arity("index", args, 1, 1)?;
                l.iter()
                    .position(|x| x.equals(&args[0]))
                    .map(|i| Value::Int(i as i64))
                    .ok_or_else(|| format!("{} is not in the list", args[0].repr()))
            }
            "count" => {
                arity("count", args, 1, 1)?;
                Ok(Value::Int(
                    l.iter().filter(|x| x.equals(&args[0])).count() as i64
                ))
            }
            _ => Err(format!(
                "list has no method '{method}' in xacro expressions"
            )),
        },
        other => Err(format!("{} has no method '{method}'", other.type_name())),
    }
}

fn builtin(name: &str, args: &[Value]) -> Result<Value, String> {
    let one = |args: &[Value]| -> Result<f64, String> {
        arity(name, args, 1, 1)?;
        num(&args[0], name)
    };
    let two = |args: &[Value]| -> Result<(f64, f64), String> {
        arity(name, args, 2, 2)?;
        Ok((num(&args[0], name)?, num(&args[1], name)?))
    };
    let f = |v: f64| float_result(v, name);
    match name {
        "sin" => f(one(args)?.sin()),
        "cos" => f(one(args)?.cos()),
        "tan" => f(one(args)?.tan()),
        "asin" => f(one(args)?.asin()),
        "acos" => f(one(args)?.acos()),
        "atan" => f(one(args)?.atan()),
        "sinh" => f(one(args)?.sinh()),
        "cosh" => f(one(args)?.cosh()),
        "tanh" => f(one(args)?.tanh()),
        "asinh" => f(one(args)?.asinh()),
        "acosh" => f(one(args)?.acosh()),
        "atanh" => f(one(args)?.atanh()),
        "sqrt" => {
            let x = one(args)?;
            if x < 0.0 {
                return Err("sqrt: math domain error".into());
            }
            f(x.sqrt())
        }
        "exp" => f(one(args)?.exp()),
        "log" => {
            arity(name, args, 1, 2)?;
            let x = num(&args[0], name)?;
            if x <= 0.0 {
                return Err("log: math domain error".into());
            }
            match args.get(1) {
                Some(b) => f(x.ln() / num(b, name)?.ln()),
                None => f(x.ln()),
            }
        }
        "log10" => f(one(args)?.log10()),
        "log2" => f(one(args)?.log2()),
        "fabs" => f(one(args)?.abs()),
        "floor" => Ok(Value::Int(one(args)?.floor() as i64)),
        "ceil" => Ok(Value::Int(one(args)?.ceil() as i64)),
        "trunc" => Ok(Value::Int(one(args)?.trunc() as i64)),
        "degrees" => f(one(args)?.to_degrees()),
        "radians" => f(one(args)?.to_radians()),
        "isnan" => Ok(Value::Bool(one(args)?.is_nan())),
        "isinf" => Ok(Value::Bool(one(args)?.is_infinite())),
        "atan2" => {
            let (y, x) = two(args)?;
            f(y.atan2(x))
        }
        "pow" => {
            let (x, y) = two(args)?;
            f(x.powf(y))
        }
        "fmod" => {
            let (x, y) = two(args)?;
            f(x % y)
        }
        "hypot" => {
            let (x, y) = two(args)?;
            f(x.hypot(y))
        }
        "copysign" => {
            let (x, y) = two(args)?;
            f(x.copysign(y))
        }
        "isclose" => {
            let (x, y) = two(args)?;
            Ok(Value::Bool(
                (x - y).abs() <= (1e-9 * x.abs().max(y.abs())).max(0.0),
            ))
        }
        "abs" => {
            arity(name, args, 1, 1)?;
            match &args[0] {
                Value::Int(i) => checked(i.checked_abs()),
                other => Ok(Value::Float(num(other, name)?.abs())),
            }
        }
        "bool" => {
            arity(name, args, 0, 1)?;
            Ok(Value::Bool(args.first().is_some_and(Value::truthy)))
        }
        "float" => {
            arity(name, args, 0, 1)?;
            match args.first() {
                None => Ok(Value::Float(0.0)),
                Some(Value::Str(s)) => super::value::parse_py_float(s)
                    .map(Value::Float)
                    .ok_or_else(|| format!("could not convert string to float: '{s}'")),
                Some(other) => Ok(Value::Float(num(other, name)?)),
            }
        }
        "int" => {
            arity(name, args, 0, 1)?;
            match args.first() {
                None => Ok(Value::Int(0)),
                Some(Value::Str(s)) => super::value::parse_py_int(s)
                    .map(Value::Int)
                    .ok_or_else(|| format!("invalid literal for int(): '{s}'")),
                Some(Value::Float(x)) if x.is_finite() => Ok(Value::Int(x.trunc() as i64)),
                Some(other) => Ok(Value::Int(int_of(other, name)?)),
            }
        }
        "str" => {
            arity(name, args, 0, 1)?;
            Ok(Value::str(
                &args.first().map(Value::to_text).unwrap_or_default(),
            ))
        }
        "len" => {
            arity(name, args, 1, 1)?;
            match &args[0] {
                Value::Str(s) => Ok(Value::Int(s.chars().count() as i64)),
                Value::List(l) => Ok(Value::Int(l.len() as i64)),
                Value::Dict(d) => Ok(Value::Int(d.len() as i64)),
                other => Err(format!("object of type {} has no len()", other.type_name())),
            }
        }
        "list" => {
            arity(name, args, 0, 1)?;
            match args.first() {
                None => Ok(Value::List(Rc::new(Vec::new()))),
                Some(v) => Ok(Value::List(Rc::new(items_of(v)?))),
            }
        }
        "dict" => {
            arity(name, args, 0, 1)?;
            match args.first() {
                None => Ok(Value::Dict(Rc::new(Vec::new()))),
                Some(Value::Dict(d)) => Ok(Value::Dict(d.clone())),
                Some(other) => Err(format!("dict() of {} is not supported", other.type_name())),
            }
        }
        "min" | "max" => {
            let items = if args.len() == 1 {
                items_of(&args[0])?
            } else {
                args.to_vec()
            };
            let mut best = items
                .first()
                .cloned()
                .ok_or_else(|| format!("{name}() of an empty sequence"))?;
            for x in &items[1..] {
                let o = compare(x, &best)?;
                if (name == "min" && o.is_lt()) || (name == "max" && o.is_gt()) {
                    best = x.clone();
                }
            }
            Ok(best)
        }
        "sum" => {
            arity(name, args, 1, 2)?;
            let mut total = args.get(1).cloned().unwrap_or(Value::Int(0));
            for x in items_of(&args[0])? {
                total = binary("+", &total, &x)?;
            }
            Ok(total)
        }
        "round" => {
            arity(name, args, 1, 2)?;
            let x = num(&args[0], name)?;
            match args.get(1) {
                None => {
                    if let Value::Int(i) = args[0] {
                        return Ok(Value::Int(i));
                    }
                    if !x.is_finite() {
                        return Err("cannot round a non-finite number".into());
                    }
                    Ok(Value::Int(x.round_ties_even() as i64))
                }
                Some(n) => {
                    let n = int_of(n, name)?.clamp(0, 17) as usize;
                    let text = format!("{x:.n$}");
                    Ok(Value::Float(text.parse().unwrap_or(x)))
                }
            }
        }
        "sorted" => {
            arity(name, args, 1, 1)?;
            let mut items = items_of(&args[0])?;
            let mut err = None;
            items.sort_by(|a, b| {
                compare(a, b).unwrap_or_else(|e| {
                    err = Some(e);
                    std::cmp::Ordering::Equal
                })
            });
            match err {
                Some(e) => Err(e),
                None => Ok(Value::List(Rc::new(items))),
            }
        }
        "range" => {
            arity(name, args, 1, 3)?;
            let ints: Vec<i64> = args
                .iter()
                .map(|a| int_of(a, name))
                .collect::<Result<_, _>>()?;
            let (start, stop, step) = match ints.as_slice() {
                [stop] => (0, *stop, 1),
                [start, stop] => (*start, *stop, 1),
                [start, stop, step] => (*start, *stop, *step),
                _ => unreachable!("arity checked"),
            };
            if step == 0 {
                return Err("range() step must not be zero".into());
            }
            let mut out = Vec::new();
            let mut i = start;
            while (step > 0 && i < stop) || (step < 0 && i > stop) {
                out.push(Value::Int(i));
                if out.len() > 1 << 20 {
                    return Err("range() too long".into());
                }
                i += step;
            }
            Ok(Value::List(Rc::new(out)))
        }
        "any" => Ok(Value::Bool(
            items_of(args.first().ok_or("any(): missing argument")?)?
                .iter()
                .any(Value::truthy),
        )),
        "all" => Ok(Value::Bool(
            items_of(args.first().ok_or("all(): missing argument")?)?
                .iter()
                .all(Value::truthy),
        )),
        _ => Err(format!("'{name}' is not callable")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct NoEnv;
    impl Env for NoEnv {
        fn lookup(&mut self, name: &str) -> Result<Option<Value>, String> {
            Ok(match name {
                "x" => Some(Value::Float(0.5)),
                "n" => Some(Value::Int(3)),
                "s" => Some(Value::str("arm_")),
                _ => None,
            })
        }
        fn lookup_in(
            &mut self,
            _: &Rc<super::super::scope::Scope>,
            _: &str,
        ) -> Result<Option<Value>, String> {
            Ok(None)
        }
        fn call_xacro(&mut self, f: &str, _: &[Value]) -> Result<Value, String> {
            Err(format!("no {f}"))
        }
    }

    fn ev(s: &str) -> String {
        match eval(s, &mut NoEnv) {
            Ok(v) => v.to_text(),
            Err(e) => format!("error: {e}"),
        }
    }

    #[test]
    fn arithmetic_follows_python() {
        assert_eq!(ev("1 + 2 * 3"), "7");
        assert_eq!(ev("7 / 2"), "3.5");
        assert_eq!(ev("7 // 2"), "3");
        assert_eq!(ev("-7 // 2"), "-4");
        assert_eq!(ev("-7 % 3"), "2");
        assert_eq!(ev("2 ** 10"), "1024");
        assert_eq!(ev("2 ** -1"), "0.5");
        assert_eq!(ev("-2 ** 2"), "-4");
        assert_eq!(ev("x * 2"), "1.0");
        assert_eq!(ev("pi / 2"), "1.5707963267948966");
        assert_eq!(ev("math.pi"), "3.141592653589793");
        assert_eq!(ev("radians(180)"), "3.141592653589793");
        assert_eq!(ev("degrees(pi)"), "180.0");
        assert_eq!(ev("round(2.5)"), "2");
        assert_eq!(ev("1/0"), "error: division by zero");
    }

    #[test]
    fn logic_strings_and_lists() {
        assert_eq!(ev("s + 'link' + str(n)"), "arm_link3");
        assert_eq!(ev("n > 2 and x < 1"), "True");
        assert_eq!(ev("not (n == 3) or ''"), "");
        assert_eq!(ev("'a' if n == 3 else 'b'"), "a");
        assert_eq!(ev("1 < n < 5"), "True");
        assert_eq!(ev("[1, 2, 3][-1]"), "3");
        assert_eq!(ev("'arm' in s"), "True");
        assert_eq!(ev("len([1, 2])"), "2");
        assert_eq!(ev("s.upper()"), "ARM_");
        assert_eq!(ev("max(1, 2.5)"), "2.5");
        assert_eq!(ev("python.abs(-2)"), "2");
        assert!(ev("abs(-2)").contains("not defined"));
        assert_eq!(ev("[1, 'a']"), "[1, 'a']");
    }

    #[test]
    fn unsafe_or_unsupported_python_is_refused() {
        assert!(ev("__import__('os')").starts_with("error: use of invalid name"));
        assert!(ev("[x for x in s]").starts_with("error: comprehensions"));
        assert!(ev("y").contains("name 'y' is not defined"));
        assert!(ev("x = 1").contains("did you mean '=='"));
        assert!(ev("(x = 1)").contains("did you mean '=='"));
        assert!(ev("len(x=1)").contains("only in dict"));
        assert_eq!(ev("dict(a=1, b=x)['b']"), "0.5");
    }
}
