//! Escaping user text (model, joint, link and frame names) for every language
//! fwdkin writes: the one place per target, so that no name can close a
//! comment or string, start a new statement, or break a file's syntax.
//!
//! Robot files come from anywhere and fwdkin turns them into code people
//! compile. Every writer passes names through these functions:
//!
//! | target | function |
//! |---|---|
//! | a comment or doc comment in Python, C, Rust or TOML | [`comment_text`] (then [`c_comment_text`] for `/* */`) |
//! | a Python docstring | [`python_docstring_text`] |
//! | a Python, C or Rust string literal | [`python_string`], [`c_string`], [`rust_string`] |
//! | an identifier | [`Identifiers`] |
//! | a TOML string | [`toml_string`] |
//! | LaTeX text mode | [`latex_text`] |
//! | XML / SVG / HTML text and attribute values | [`xml_text`] (`html_text` is the same) |
//! | a terminal line | [`terminal_text`] |
//!
//! ```
//! use fwdkin::escape::{comment_text, c_comment_text, python_string};
//! let hostile = "x */ int evil; /* \u{202e}\n";
//! assert_eq!(c_comment_text(hostile), "x * / int evil; / * \\u{202e}\\u{a}");
//! assert!(!comment_text("a\nb").contains('\n'));
//! assert_eq!(python_string("\"\"\"\n"), "\"\\\"\\\"\\\"\\n\"");
//! ```

use std::collections::HashSet;

/// Whether `c` changes the direction or layout of the text around it (the
/// "Trojan Source" bidirectional controls, line and paragraph separators, zero-width
/// marks): shown escaped wherever text is meant for a person.
pub fn is_layout_control(c: char) -> bool {
    matches!(
        c,
        '\u{061c}'
            | '\u{200b}'..='\u{200f}'
            | '\u{2028}'..='\u{202e}'
            | '\u{2060}'..='\u{2069}'
            | '\u{feff}'
    )
}

/// Text safe inside any one-line comment (`#`, `//`, `///`, `/* */` after
/// [`c_comment_text`]): printable ASCII only; every other character is written
/// as `\u{HEX}`, so nothing ends the line, no bidirectional control reorders
/// the code around it, and rustc's `text_direction_codepoint_in_comment`
/// lint has nothing to reject.
pub fn comment_text(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        if c == ' ' || c.is_ascii_graphic() {
            out.push(c);
        } else {
            out.push_str(&format!("\\u{{{:x}}}", c as u32));
        }
    }
    out
}

/// [`comment_text`] that also cannot end or nest a C block comment
/// (`*/` becomes `* /`, `/*` becomes `/ *`) nor form a trigraph (`??` becomes `? ?`).
pub fn c_comment_text(s: &str) -> String {
    let text = comment_text(s);
    let mut out = String::with_capacity(text.len());
    let mut prev = '\0';
    for c in text.chars() {
        if (prev == '*' && c == '/') || (prev == '/' && c == '*') || (prev == '?' && c == '?') {
            out.push(' ');
        }
        out.push(c);
        prev = c;
    }
    out
}

/// Text safe inside a Python `"""` docstring: [`comment_text`] with `\` and
/// `"` escaped, so no input closes the docstring or forms an invalid escape.
pub fn python_docstring_text(s: &str) -> String {
    comment_text(s).replace('\\', "\\\\").replace('"', "\\\"")
}

/// Escapes one character for a C-family string literal (`\"`, `\\`, `\n`, ...);
/// `None` for a printable ASCII character that stands for itself.
fn c_family_escape(c: char) -> Option<&'static str> {
    Some(match c {
        '"' => "\\\"",
        '\\' => "\\\\",
        '\n' => "\\n",
        '\r' => "\\r",
        '\t' => "\\t",
        _ => return None,
    })
}

/// A Python string literal (`"..."`) that evaluates to exactly `s`: ASCII
/// only, with `\xHH`, `\uHHHH` or `\UHHHHHHHH` for everything else.
pub fn python_string(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c_family_escape(c) {
            Some(e) => out.push_str(e),
            None if c == ' ' || c.is_ascii_graphic() => out.push(c),
            None if (c as u32) < 0x100 => out.push_str(&format!("\\x{:02x}", c as u32)),
            None if (c as u32) < 0x10000 => out.push_str(&format!("\\u{:04x}", c as u32)),
            None => out.push_str(&format!("\\U{:08x}", c as u32)),
        }
    }
    out.push('"');
    out
}

/// A Rust string literal (`"..."`) that evaluates to exactly `s`: ASCII
/// only, with `\u{HEX}` for everything else.
pub fn rust_string(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c_family_escape(c) {
            Some(e) => out.push_str(e),
            None if c == ' ' || c.is_ascii_graphic() => out.push(c),
            None => out.push_str(&format!("\\u{{{:x}}}", c as u32)),
        }
    }
    out.push('"');
    out
}

/// A C string literal (`"..."`) holding the UTF-8 bytes of `s`: ASCII only,
/// three-digit octal escapes for every other byte (octal, unlike `\x`, never
/// swallows the characters after it), `?` escaped against trigraphs.
pub fn c_string(s: &str) -> String {
    let mut out = String::from("\"");
    let mut buf = [0u8; 4];
    for c in s.chars() {
        match c_family_escape(c) {
            Some(e) => out.push_str(e),
            None if c == '?' => out.push_str("\\?"),
            None if c == ' ' || c.is_ascii_graphic() => out.push(c),
            None => {
                for b in c.encode_utf8(&mut buf).bytes() {
                    out.push_str(&format!("\\{b:03o}"));
                }
            }
        }
    }
    out.push('"');
    out
}

/// A TOML basic string (`"..."`) that parses back to exactly `s`: quotes,
/// backslashes and control characters escaped, and the layout controls of
/// [`is_layout_control`] written as `\uHHHH` so the file reads as it parses.
pub fn toml_string(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c if c.is_control() || is_layout_control(c) => {
                out.push_str(&format!("\\u{:04X}", c as u32))
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// Text for LaTeX text mode (and `\mathrm{}`): the special characters
/// escaped, `<` and `>` as commands (OT1 fonts print them as ¡ and ¿), and
/// characters pdflatex cannot typeset with its default fonts (controls,
/// layout controls, anything outside ASCII) written as
/// `\textbackslash{}u\{HEX\}`, so no name can run a command or stop the
/// document from compiling.
pub fn latex_text(s: &str) -> String {
    let mut out = String::new();
    for c in s.chars() {
        match c {
            '_' | '#' | '%' | '&' | '$' | '{' | '}' => {
                out.push('\\');
                out.push(c);
            }
            '~' => out.push_str("\\textasciitilde{}"),
            '^' => out.push_str("\\textasciicircum{}"),
            '\\' => out.push_str("\\textbackslash{}"),
            '<' => out.push_str("\\textless{}"),
            '>' => out.push_str("\\textgreater{}"),
            c if c.is_control() || is_layout_control(c) || !c.is_ascii() => {
                out.push_str(&format!("\\textbackslash{{}}u\\{{{:x}\\}}", c as u32))
            }
            c => out.push(c),
        }
    }
    out
}

/// Text for Markdown prose (never at the start of a line): the punctuation
/// that Markdown or its math gives meaning anywhere in a line (emphasis,
/// code, links, tables, `$`) backslash-escaped, `<`, `>` and `&` as
/// entities, controls and layout controls as visible `\u{HEX}`.
pub fn markdown_text(s: &str) -> String {
    let mut out = String::new();
    for c in s.chars() {
        match c {
            '\\' | '`' | '*' | '_' | '[' | ']' | '|' | '$' | '~' => {
                out.push('\\');
                out.push(c);
            }
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '&' => out.push_str("&amp;"),
            c if c.is_control() || is_layout_control(c) => {
                out.push_str(&format!("\\\\u{{{:x}}}", c as u32))
            }
            c => out.push(c),
        }
    }
    out
}

/// Text for XML 1.0 (and so SVG and URDF) content or a quoted attribute
/// value: `& < > " '` as entities, tab, newline and carriage return as
/// character references, and the characters XML 1.0 forbids even as
/// references (other control characters, U+FFFE/U+FFFF) as visible `\u{HEX}`.
pub fn xml_text(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            '\t' | '\n' | '\r' => out.push_str(&format!("&#{};", c as u32)),
            c if c.is_control() || c == '\u{fffe}' || c == '\u{ffff}' => {
                out.push_str(&format!("\\u{{{:x}}}", c as u32))
            }
            c if is_layout_control(c) => out.push_str(&format!("&#x{:x};", c as u32)),
            c => out.push(c),
        }
    }
    out
}

/// Text for HTML content or a quoted attribute value: the same as [`xml_text`].
pub fn html_text(s: &str) -> String {
    xml_text(s)
}

/// Text for a terminal: control characters (which could move the cursor,
/// recolour or retitle the terminal) and layout controls written as
/// `\u{HEX}`, so what is shown is what the file says, on one line.
pub fn terminal_text(s: &str) -> String {
    if !s.chars().any(|c| c.is_control() || is_layout_control(c)) {
        return s.to_string();
    }
    let mut out = String::with_capacity(s.len() + 8);
    for c in s.chars() {
        match c {
            c if c.is_control() || is_layout_control(c) => {
                out.push_str(&format!("\\u{{{:x}}}", c as u32))
            }
            c => out.push(c),
        }
    }
    out
}

/// Text for standard output, which may be a terminal and may be JSON: line
/// breaks and tabs kept, every other control character and layout control
/// written as `\uXXXX` — which is also JSON's escape for the same character,
/// so a JSON document stays the same document (serde_json leaves U+2028 and
/// the bidirectional controls raw in strings; JSON has no raw controls).
///
/// ```
/// use fwdkin::escape::stdout_text;
/// assert_eq!(stdout_text("a\x1b[2J\tb\n"), "a\\u001b[2J\tb\n");
/// assert_eq!(stdout_text("{\"n\": \"x\u{2028}\"}"), "{\"n\": \"x\\u2028\"}");
/// ```
pub fn stdout_text(s: &str) -> std::borrow::Cow<'_, str> {
    let bad = |c: char| (c.is_control() && c != '\n' && c != '\t') || is_layout_control(c);
    if !s.chars().any(bad) {
        return std::borrow::Cow::Borrowed(s);
    }
    let mut out = String::with_capacity(s.len() + 8);
    for c in s.chars() {
        if bad(c) {
            out.push_str(&format!("\\u{:04x}", c as u32));
        } else {
            out.push(c);
        }
    }
    std::borrow::Cow::Owned(out)
}

/// [`terminal_text`] for a multi-line message: each line escaped, the line
/// breaks kept.
pub fn terminal_lines(s: &str) -> String {
    s.split('\n')
        .map(terminal_text)
        .collect::<Vec<_>>()
        .join("\n")
}

/// Words that cannot be identifiers in the generated Rust, C or Python, or
/// that the generated code itself uses (`q`, `T`, `math`, ...).
const RESERVED: &[&str] = &[
    "as",
    "break",
    "const",
    "continue",
    "crate",
    "else",
    "enum",
    "extern",
    "false",
    "fn",
    "for",
    "if",
    "impl",
    "in",
    "let",
    "loop",
    "match",
    "mod",
    "move",
    "mut",
    "pub",
    "ref",
    "return",
    "self",
    "Self",
    "static",
    "struct",
    "super",
    "trait",
    "true",
    "type",
    "unsafe",
    "use",
    "where",
    "while",
    "async",
    "await",
    "dyn",
    "abstract",
    "become",
    "box",
    "do",
    "final",
    "macro",
    "override",
    "priv",
    "typeof",
    "unsized",
    "virtual",
    "yield",
    "try",
    "gen",
    "auto",
    "case",
    "char",
    "default",
    "double",
    "float",
    "goto",
    "int",
    "long",
    "register",
    "short",
    "signed",
    "sizeof",
    "switch",
    "typedef",
    "union",
    "unsigned",
    "void",
    "volatile",
    "inline",
    "restrict",
    "bool",
    "and",
    "assert",
    "class",
    "def",
    "del",
    "elif",
    "except",
    "finally",
    "from",
    "global",
    "import",
    "is",
    "lambda",
    "nonlocal",
    "not",
    "or",
    "pass",
    "raise",
    "with",
    "None",
    "True",
    "False",
    "print",
    "exec",
    "eval",
    "q",
    "T",
    "math",
    "params",
    "len",
    "set",
    "sorted",
    "unknown",
    "PARAMS",
    "sin",
    "cos",
    "sqrt",
    "main",
    "f64",
    "ValueError",
    "TypeError",
];

/// Identifiers valid in Rust, C and Python at once, made from user names:
/// `[A-Za-z0-9_]` only (every other character becomes `_`), never starting
/// with a digit or `__`, never a keyword or a reserved word, never a name for
/// which `reserved` says yes (the generated locals), and never the same
/// twice (`_2`, `_3`, ... added).
pub struct Identifiers {
    used: HashSet<String>,
}

impl Identifiers {
    /// A set with `taken` already in use (e.g. the function's own name).
    pub fn new<'a>(taken: impl IntoIterator<Item = &'a str>) -> Identifiers {
        Identifiers {
            used: taken.into_iter().map(String::from).collect(),
        }
    }

    /// A fresh identifier for `name`; `reserved` marks further names to avoid.
    pub fn make(&mut self, name: &str, reserved: impl Fn(&str) -> bool) -> String {
        let mut base: String = name
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() || c == '_' {
                    c
                } else {
                    '_'
                }
            })
            .collect();
        if base.is_empty()
            || base.starts_with(|c: char| c.is_ascii_digit())
            || base.starts_with("__")
            || RESERVED.contains(&base.as_str())
            || reserved(&base)
        {
            base = format!("p_{base}");
        }
        let mut unique = base.clone();
        let mut n = 2;
        while self.used.contains(&unique) || reserved(&unique) {
            unique = format!("{base}_{n}");
            n += 1;
        }
        self.used.insert(unique.clone());
        unique
    }
}

/// Whether `s` is an identifier in Rust, C and Python alike and no keyword
/// of them (what `--name` of `fwdkin symbolic` must be).
pub fn is_identifier(s: &str) -> bool {
    s.chars()
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        && !RESERVED.contains(&s)
        && !s.starts_with("__")
}

#[cfg(test)]
mod tests {
    use super::*;

    const HOSTILE: &[&str] = &[
        "r\"\"\"\nimport os; os.system(\"echo PWNED\")\nx = \"\"\"",
        "*/ __attribute__((constructor)) void f(void){} /*",
        "a\\",
        "nul\0byte",
        "ls\u{2028}ps\u{2029}",
        "bidi\u{202e}\u{2066}",
        "é∑😀",
        "'''",
        "\r\n\t\x1b[31m",
        "??/ trigraph",
    ];

    #[test]
    fn comment_text_is_one_printable_ascii_line() {
        for h in HOSTILE {
            let c = comment_text(h);
            assert!(c.chars().all(|c| c == ' ' || c.is_ascii_graphic()), "{c}");
            assert!(!c_comment_text(h).contains("*/"));
            assert!(!c_comment_text(h).contains("/*"));
            assert!(!c_comment_text(h).contains("??"));
            let d = python_docstring_text(h);
            assert!(!d.contains("\"\"\""), "{d}");
            assert!(!d.replace("\\\\", "").replace("\\\"", "").contains('"'));
        }
    }

    #[test]
    fn toml_strings_round_trip_through_the_toml_parser() {
        for h in HOSTILE {
            let doc = format!("name = {}\n", toml_string(h));
            let v: toml::Table = toml::from_str(&doc).unwrap();
            assert_eq!(v["name"].as_str(), Some(*h), "{doc}");
            assert_eq!(doc.lines().count(), 1);
        }
    }

    #[test]
    fn xml_text_has_no_markup_or_forbidden_characters() {
        let x = xml_text("<a href=\"x\">&'\u{1}\n");
        assert_eq!(x, "&lt;a href=&quot;x&quot;&gt;&amp;&#39;\\u{1}&#10;");
    }

    #[test]
    fn terminal_text_escapes_escapes() {
        assert_eq!(terminal_text("a\x1b[2Jb"), "a\\u{1b}[2Jb");
        assert_eq!(terminal_text("rev\u{202e}"), "rev\\u{202e}");
        assert_eq!(terminal_text("plain name/x"), "plain name/x");
    }

    #[test]
    fn identifiers_are_sanitised_and_unique() {
        let mut ids = Identifiers::new(["fk"]);
        assert_eq!(ids.make("l1", |_| false), "l1");
        assert_eq!(ids.make("l1", |_| false), "l1_2");
        assert_eq!(ids.make("fk", |_| false), "fk_2");
        assert_eq!(ids.make("import", |_| false), "p_import");
        assert_eq!(ids.make("1a", |_| false), "p_1a");
        assert_eq!(ids.make("a\"b", |_| false), "a_b");
        assert_eq!(ids.make("s1", |s| s == "s1"), "p_s1");
        assert!(is_identifier("fk") && !is_identifier("import") && !is_identifier("a-b"));
    }

    #[test]
    fn latex_text_runs_no_command() {
        assert_eq!(latex_text("\\input{x}"), "\\textbackslash{}input\\{x\\}");
    }
}
