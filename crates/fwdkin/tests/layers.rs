//! The layers of the README's "How it is built", checked on the sources:
//!
//! - the model (`src/model/`) uses no description, front end or back end;
//! - the core (poses, expressions, errors, numerics) and the description
//!   layer use no front end and no back end;
//! - front ends use no back end, and back ends use no front end — in code, and
//!   in their doc comments (`frontend::` in a back end's doc example teaches
//!   the leak);
//! - the library does not depend on the CLI;
//! - the CLI does no kinematics of its own: no trigonometry, pose algebra or
//!   matrix products in `crates/fwdkin-cli/src`, outside an allow-list of
//!   drawing code, each entry with its reason.
//!
//! A use is a path in code (`crate::plan::Plan`, `super::batch`,
//! `use crate::{fk, jacobian::Reference}`, or a name the crate root
//! re-exports, `crate::Data` being `fk`'s), not a mention in prose; test
//! modules (`#[cfg(test)]`) are left out. Each failure names file:line.

use std::collections::HashMap;
use std::fs;
use std::path::{Path, PathBuf};

/// Where a module stands: each layer may use the ones before it (and the
/// core may name the model's types).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Layer {
    /// Poses, expressions, elementary transforms, errors, numerics: no robot
    /// of their own (an error may name a model's type, a joint type).
    Core,
    /// The kinematic model: links, joints, frames, variables.
    Model,
    /// DH/MDH tables, POE chains, ETS sequences as plain data.
    Description,
    /// Everything that reads a description into a model (and the loader).
    FrontEnd,
    /// Everything that reads a model (and the compiled plan).
    BackEnd,
}

use Layer::*;

/// Every top-level module of the library, with its layer. A new module goes
/// here; `every_module_has_a_layer` says when one is missing.
const MODULES: &[(&str, Layer)] = &[
    ("pose", Core),
    ("orientation", Core),
    ("expr", Core),
    ("elementary", Core),
    ("error", Core),
    // Warnings and notes with their locations (imports only error's Location).
    ("diagnostic", Core),
    ("escape", Core),
    ("interop", Core),
    ("input", Core),
    // Pure numerics: the fast sine/cosine and the instruction-set dispatch.
    ("sincos", Core),
    ("dispatch", Core),
    ("model", Model),
    // Typed handles of a model's frames, links, joints and variables.
    ("ids", Model),
    ("description", Description),
    ("frontend", FrontEnd),
    ("builtin", FrontEnd),
    ("package", FrontEnd),
    ("plan", BackEnd),
    ("fk", BackEnd),
    ("batch", BackEnd),
    ("jacobian", BackEnd),
    ("joint_placement", BackEnd),
    ("opspace", BackEnd),
    ("analysis", BackEnd),
    ("workspace", BackEnd),
    ("symbolic", BackEnd),
    ("explain", BackEnd),
    ("derive", BackEnd),
    ("export", BackEnd),
    // Random configurations within the model's limits.
    ("random", BackEnd),
    // Serialisation of poses and results.
    ("serialize", BackEnd),
];

/// What the code of a module in layer `from` may not use.
fn forbidden(from: Layer, to: Layer) -> bool {
    match from {
        Core => matches!(to, Description | FrontEnd | BackEnd),
        Model => matches!(to, Description | FrontEnd | BackEnd),
        Description => matches!(to, FrontEnd | BackEnd),
        FrontEnd => to == BackEnd,
        BackEnd => to == FrontEnd,
    }
}

fn layer_of_module(name: &str) -> Option<Layer> {
    MODULES.iter().find(|(m, _)| *m == name).map(|&(_, l)| l)
}

// ---- reading Rust without a parser ------------------------------------------

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Ident(String),
    Punct(char),
    /// A literal (number, string, character) or a lifetime.
    Literal,
}

#[derive(Clone, Debug)]
struct Token {
    tok: Tok,
    line: usize,
}

/// A doc comment line (`///`, `//!`): its number and text.
struct DocLine {
    line: usize,
    text: String,
}

/// A source file as tokens (comments and literals' contents dropped) and
/// doc lines, with `#[cfg(test)]` items removed from both.
struct Source {
    /// Relative to the repository, for messages: `crates/fwdkin/src/fk.rs`.
    path: String,
    /// The module path: `["model", "builder"]` for `src/model/builder.rs`.
    module: Vec<String>,
    tokens: Vec<Token>,
    docs: Vec<DocLine>,
    lines: Vec<String>,
}

fn lex(text: &str) -> (Vec<Token>, Vec<DocLine>) {
    let c: Vec<char> = text.chars().collect();
    let (mut i, mut line) = (0, 1);
    let mut tokens = Vec::new();
    let mut docs = Vec::new();
    let ident_start = |ch: char| ch.is_alphabetic() || ch == '_';
    let ident_char = |ch: char| ch.is_alphanumeric() || ch == '_';
    // Skips a quoted literal whose opening quote is at `c[i]`; counts lines.
    let skip_quoted = |i: &mut usize, line: &mut usize, quote: char| {
        *i += 1;
        while *i < c.len() && c[*i] != quote {
            if c[*i] == '\\' {
                *i += 1;
            }
            if *i < c.len() && c[*i] == '\n' {
                *line += 1;
            }
            *i += 1;
        }
        *i += 1;
    };
    while i < c.len() {
        let ch = c[i];
        let next = c.get(i + 1).copied().unwrap_or('\0');
        if ch == '\n' {
            line += 1;
            i += 1;
        } else if ch.is_whitespace() {
            i += 1;
        } else if ch == '/' && next == '/' {
            let end = c[i..]
                .iter()
                .position(|&x| x == '\n')
                .map_or(c.len(), |p| i + p);
            let comment: String = c[i..end].iter().collect();
            let is_doc = (comment.starts_with("///") && !comment.starts_with("////"))
                || comment.starts_with("//!");
            if is_doc {
                docs.push(DocLine {
                    line,
                    text: comment[3..].to_string(),
                });
            }
            i = end;
        } else if ch == '/' && next == '*' {
            let mut depth = 0;
            while i < c.len() {
                if c[i] == '/' && c.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if c[i] == '*' && c.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    if c[i] == '\n' {
                        line += 1;
                    }
                    i += 1;
                }
            }
        } else if ch == '"' {
            let at = line;
            skip_quoted(&mut i, &mut line, '"');
            tokens.push(Token {
                tok: Tok::Literal,
                line: at,
            });
        } else if ch == '\'' {
            // A character literal ('a', '\n', '\u{1F}') or a lifetime ('a).
            let at = line;
            if next == '\\' || c.get(i + 2) == Some(&'\'') {
                skip_quoted(&mut i, &mut line, '\'');
            } else {
                i += 1;
                while i < c.len() && ident_char(c[i]) {
                    i += 1;
                }
            }
            tokens.push(Token {
                tok: Tok::Literal,
                line: at,
            });
        } else if ch.is_ascii_digit() {
            // 1, 0x1f, 2.5e-3 (the sign lexes apart, harmlessly), 3.0_f64, 1u8;
            // not the `.sin` of `0.5.sin()` nor the `..` of `0..n`.
            while i < c.len() && ident_char(c[i]) {
                i += 1;
            }
            if i + 1 < c.len() && c[i] == '.' && c[i + 1].is_ascii_digit() {
                i += 1;
                while i < c.len() && ident_char(c[i]) {
                    i += 1;
                }
            }
            tokens.push(Token {
                tok: Tok::Literal,
                line,
            });
        } else if ident_start(ch) {
            let start = i;
            while i < c.len() && ident_char(c[i]) {
                i += 1;
            }
            let word: String = c[start..i].iter().collect();
            let quote = c.get(i).copied().unwrap_or('\0');
            if matches!(word.as_str(), "r" | "br" | "cr") && (quote == '"' || quote == '#') {
                // A raw string: r"..." or r#"..."#.
                let hashes = c[i..].iter().take_while(|&&x| x == '#').count();
                if c.get(i + hashes) == Some(&'"') {
                    let at = line;
                    i += hashes + 1;
                    let close: Vec<char> = std::iter::once('"')
                        .chain(std::iter::repeat_n('#', hashes))
                        .collect();
                    while i < c.len() && !c[i..].starts_with(&close) {
                        if c[i] == '\n' {
                            line += 1;
                        }
                        i += 1;
                    }
                    i += close.len();
                    tokens.push(Token {
                        tok: Tok::Literal,
                        line: at,
                    });
                    continue;
                }
            }
            if matches!(word.as_str(), "b" | "c") && (quote == '"' || quote == '\'') {
                let at = line;
                skip_quoted(&mut i, &mut line, quote);
                tokens.push(Token {
                    tok: Tok::Literal,
                    line: at,
                });
                continue;
            }
            tokens.push(Token {
                tok: Tok::Ident(word),
                line,
            });
        } else {
            tokens.push(Token {
                tok: Tok::Punct(ch),
                line,
            });
            i += 1;
        }
    }
    (tokens, docs)
}

fn is_punct(t: Option<&Token>, p: char) -> bool {
    matches!(t, Some(Token { tok: Tok::Punct(x), .. }) if *x == p)
}

fn ident(t: Option<&Token>) -> Option<&str> {
    match t {
        Some(Token {
            tok: Tok::Ident(s), ..
        }) => Some(s),
        _ => None,
    }
}

/// The line ranges of `#[cfg(test)]` items: the attribute up to the item's
/// `;` or closing brace.
fn test_ranges(tokens: &[Token]) -> Vec<(usize, usize)> {
    let mut ranges = Vec::new();
    let mut i = 0;
    while i + 6 < tokens.len() {
        let attr = is_punct(tokens.get(i), '#')
            && is_punct(tokens.get(i + 1), '[')
            && ident(tokens.get(i + 2)) == Some("cfg")
            && is_punct(tokens.get(i + 3), '(')
            && ident(tokens.get(i + 4)) == Some("test")
            && is_punct(tokens.get(i + 5), ')')
            && is_punct(tokens.get(i + 6), ']');
        if !attr {
            i += 1;
            continue;
        }
        let start = tokens[i].line;
        let mut j = i + 7;
        let mut depth = 0usize;
        while j < tokens.len() {
            match tokens[j].tok {
                Tok::Punct('{') => depth += 1,
                Tok::Punct('}') => {
                    depth = depth.saturating_sub(1);
                    if depth == 0 {
                        break;
                    }
                }
                Tok::Punct(';') if depth == 0 => break,
                _ => {}
            }
            j += 1;
        }
        let end = tokens.get(j).map_or(usize::MAX, |t| t.line);
        ranges.push((start, end));
        i = j + 1;
    }
    ranges
}

fn read_source(root: &Path, file: &Path, src: &Path) -> Source {
    let text = fs::read_to_string(file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
    let (tokens, docs) = lex(&text);
    let tests = test_ranges(&tokens);
    let in_tests = |line: usize| tests.iter().any(|&(a, b)| a <= line && line <= b);
    let rel = file.strip_prefix(src).unwrap_or(file);
    let mut module: Vec<String> = rel
        .with_extension("")
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    if matches!(
        module.last().map(String::as_str),
        Some("mod" | "lib" | "main")
    ) {
        module.pop();
    }
    Source {
        path: file
            .strip_prefix(root)
            .unwrap_or(file)
            .display()
            .to_string(),
        module,
        tokens: tokens.into_iter().filter(|t| !in_tests(t.line)).collect(),
        docs: docs.into_iter().filter(|d| !in_tests(d.line)).collect(),
        lines: text.lines().map(str::to_string).collect(),
    }
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("a directory entry").path())
        .collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|x| x == "rs") {
            out.push(path);
        }
    }
}

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn sources(crate_dir: &str) -> Vec<Source> {
    let root = repo_root();
    let src = root.join(crate_dir).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files.iter().map(|f| read_source(&root, f, &src)).collect()
}

/// The library's sources.
fn library() -> Vec<Source> {
    sources("crates/fwdkin")
}

// ---- what a file uses --------------------------------------------------------

/// One use of a top-level module: where, which module, and the path's start.
struct Use {
    line: usize,
    module: String,
}

/// What the crate root (`lib.rs`) declares: its modules, the names it
/// re-exports (`pub use fk::Data` makes `crate::Data` a use of `fk`), and
/// the items it defines itself (the loader: `load`, `LoadOptions`, ...).
struct Root {
    modules: Vec<(String, usize)>,
    reexports: HashMap<String, String>,
    items: Vec<String>,
    /// `#[macro_export]` macros, by the module that defines them.
    macros: HashMap<String, String>,
}

fn read_root(lib: &[Source]) -> Root {
    let root = lib
        .iter()
        .find(|s| s.module.is_empty())
        .expect("src/lib.rs");
    let t = &root.tokens;
    let mut modules = Vec::new();
    let mut reexports = HashMap::new();
    let mut items = Vec::new();
    let mut depth = 0usize;
    let mut i = 0;
    while i < t.len() {
        match &t[i].tok {
            Tok::Punct('{') => depth += 1,
            Tok::Punct('}') => depth = depth.saturating_sub(1),
            Tok::Ident(k) if depth == 0 && k == "mod" => {
                if let Some(name) = ident(t.get(i + 1)) {
                    if is_punct(t.get(i + 2), ';') {
                        modules.push((name.to_string(), t[i].line));
                    }
                }
            }
            Tok::Ident(k) if depth == 0 && k == "use" => {
                // `use MODULE::...::{A, B as C};`: each last name maps to MODULE.
                if let Some(module) = ident(t.get(i + 1)) {
                    let mut j = i + 1;
                    let mut last = None;
                    while j < t.len() && !is_punct(t.get(j), ';') {
                        if let Some(name) = ident(t.get(j)) {
                            last = Some(name.to_string());
                        }
                        if is_punct(t.get(j), ',') || is_punct(t.get(j), '}') {
                            if let Some(name) = last.take() {
                                reexports.insert(name, module.to_string());
                            }
                        }
                        j += 1;
                    }
                    if let Some(name) = last {
                        reexports.insert(name, module.to_string());
                    }
                    i = j;
                }
            }
            Tok::Ident(k)
                if depth == 0
                    && matches!(
                        k.as_str(),
                        "fn" | "struct" | "enum" | "type" | "const" | "static"
                    ) =>
            {
                if let Some(name) = ident(t.get(i + 1)) {
                    items.push(name.to_string());
                }
            }
            _ => {}
        }
        i += 1;
    }
    let mut macros = HashMap::new();
    for s in lib {
        for (n, w) in s.tokens.windows(3).enumerate() {
            if ident(w.first()) == Some("macro_rules") && is_punct(w.get(1), '!') {
                let exported = s.tokens[..n]
                    .iter()
                    .rev()
                    .take(8)
                    .any(|t| matches!(&t.tok, Tok::Ident(x) if x == "macro_export"));
                if let (true, Some(name), Some(top)) = (exported, ident(w.get(2)), s.module.first())
                {
                    macros.insert(name.to_string(), top.clone());
                }
            }
        }
    }
    Root {
        modules,
        reexports,
        items,
        macros,
    }
}

/// The top-level module a root-relative name stands for: a module, a name
/// the root re-exports, or `lib` for the root's own items (the loader).
fn top_module(root: &Root, name: &str) -> Option<String> {
    if root.modules.iter().any(|(m, _)| m == name) {
        Some(name.to_string())
    } else if let Some(m) = root.reexports.get(name) {
        Some(m.clone())
    } else if let Some(m) = root.macros.get(name) {
        Some(m.clone())
    } else if root.items.iter().any(|i| i == name) {
        Some("lib".to_string())
    } else {
        None
    }
}

/// Every path in `s`'s code that starts at the crate (`crate::`, `super::`,
/// `self::`), resolved to the top-level module it reaches.
fn uses(s: &Source, root: &Root) -> Vec<Use> {
    let t = &s.tokens;
    let mut out = Vec::new();
    let sep = |i: usize| is_punct(t.get(i), ':') && is_punct(t.get(i + 1), ':');
    for i in 0..t.len() {
        let Some(start) = ident(t.get(i)) else {
            continue;
        };
        let mut base: Vec<String> = match start {
            "crate" => Vec::new(),
            "self" => s.module.clone(),
            "super" => s.module[..s.module.len().saturating_sub(1)].to_vec(),
            _ => continue,
        };
        // The start of a path, not a segment of one (`a::self`), and a path.
        if (i >= 2 && sep(i - 2)) || !sep(i + 1) {
            continue;
        }
        let mut j = i + 3;
        while ident(t.get(j)) == Some("super") && sep(j + 1) {
            base.pop();
            j += 3;
        }
        let line = t[i].line;
        let mut names = Vec::new();
        if let Some(top) = base.first() {
            names.push(top.clone());
        } else if let Some(name) = ident(t.get(j)) {
            names.push(name.to_string());
        } else if is_punct(t.get(j), '{') {
            // `crate::{a, b::c, D}`: the first name of each element.
            let mut depth = 0;
            let mut expect_name = true;
            for token in &t[j..] {
                match &token.tok {
                    Tok::Punct('{') => {
                        depth += 1;
                        if depth == 1 {
                            expect_name = true;
                        }
                    }
                    Tok::Punct('}') => {
                        depth -= 1;
                        if depth == 0 {
                            break;
                        }
                    }
                    Tok::Punct(',') if depth == 1 => expect_name = true,
                    Tok::Ident(name) if depth == 1 && expect_name => {
                        names.push(name.clone());
                        expect_name = false;
                    }
                    _ => {}
                }
            }
        }
        for name in names {
            if let Some(module) = top_module(root, &name) {
                out.push(Use { line, module });
            }
        }
    }
    out
}

fn layer_of(module: &str) -> Option<Layer> {
    if module == "lib" {
        // The crate root's own items: `load` and its options, which dispatch
        // to the front ends.
        Some(FrontEnd)
    } else {
        layer_of_module(module)
    }
}

/// `file:line: text` for a failure message.
fn at(s: &Source, line: usize) -> String {
    let text = s.lines.get(line - 1).map_or("", |l| l.trim());
    format!("{}:{line}: {text}", s.path)
}

/// Every use in the library that breaks the layering, for files whose layer
/// `select` picks.
fn layering_violations(select: impl Fn(Layer) -> bool) -> Vec<String> {
    let lib = library();
    let root = read_root(&lib);
    let mut bad = Vec::new();
    for s in &lib {
        let Some(own) = s.module.first() else {
            continue;
        };
        let Some(from) = layer_of_module(own) else {
            continue;
        };
        if !select(from) {
            continue;
        }
        for u in uses(s, &root) {
            if &u.module == own {
                continue;
            }
            match layer_of(&u.module) {
                Some(to) if forbidden(from, to) => bad.push(format!(
                    "{}\n    ({from:?} `{own}` uses {to:?} `{}`)",
                    at(s, u.line),
                    u.module
                )),
                _ => {}
            }
        }
        // A back end's docs that name a front end show users the leak.
        if from == BackEnd {
            for d in &s.docs {
                if d.text.contains("frontend::") {
                    bad.push(format!(
                        "{}\n    (a doc comment of the back end `{own}` names a front end: \
                         use `fwdkin::load` or the description layer)",
                        at(s, d.line)
                    ));
                }
            }
        }
    }
    bad
}

fn assert_none(what: &str, bad: &[String]) {
    assert!(bad.is_empty(), "{what}:\n{}", bad.join("\n"));
}

// ---- the rules ----------------------------------------------------------------

#[test]
fn every_module_has_a_layer() {
    let lib = library();
    let root = read_root(&lib);
    assert!(
        root.modules.len() >= 20,
        "lib.rs declares {} modules",
        root.modules.len()
    );
    let missing: Vec<String> = root
        .modules
        .iter()
        .filter(|(m, _)| layer_of_module(m).is_none())
        .map(|(m, line)| {
            format!(
                "crates/fwdkin/src/lib.rs:{line}: mod {m} (add it to MODULES in tests/layers.rs)"
            )
        })
        .collect();
    assert_none("modules without a layer", &missing);
    // The root's re-exports resolve, so `crate::Data` counts as a use of `fk`.
    assert_eq!(root.reexports.get("Data").map(String::as_str), Some("fk"));
    assert_eq!(top_module(&root, "load").as_deref(), Some("lib"));
}

#[test]
fn the_model_uses_no_description_front_end_or_back_end() {
    assert_none(
        "the model imports what is built on it",
        &layering_violations(|l| l == Model),
    );
}

#[test]
fn the_core_and_the_description_layer_use_no_front_end_or_back_end() {
    assert_none(
        "the core or the description layer imports a front or back end",
        &layering_violations(|l| l == Core || l == Description),
    );
}

#[test]
fn back_ends_use_no_front_end() {
    assert_none(
        "a back end imports (or its docs name) a front end",
        &layering_violations(|l| l == BackEnd),
    );
}

#[test]
fn front_ends_use_no_back_end() {
    assert_none(
        "a front end imports a back end",
        &layering_violations(|l| l == FrontEnd),
    );
}

#[test]
fn the_library_does_not_depend_on_the_cli() {
    let root = repo_root();
    let manifest = fs::read_to_string(root.join("crates/fwdkin/Cargo.toml")).expect("Cargo.toml");
    let mut bad: Vec<String> = manifest
        .lines()
        .enumerate()
        .filter(|(_, l)| {
            let code = l.split('#').next().unwrap_or("");
            code.contains("fwdkin-cli") || code.contains("fwdkin_cli")
        })
        .map(|(n, l)| format!("crates/fwdkin/Cargo.toml:{}: {}", n + 1, l.trim()))
        .collect();
    for s in library() {
        for t in &s.tokens {
            if matches!(&t.tok, Tok::Ident(x) if x == "fwdkin_cli") {
                bad.push(at(&s, t.line));
            }
        }
    }
    assert_none("the library depends on the CLI", &bad);
}

// ---- the README draws the layers as they are ------------------------------------

/// The rows of the README's module table (in the architecture section):
/// the modules each row names, and its layer column.
fn readme_module_table() -> (usize, Vec<(usize, Vec<String>, String)>) {
    let readme = fs::read_to_string(repo_root().join("README.md")).expect("README.md");
    let marker = "<!-- section: architecture -->";
    let start = readme
        .find(marker)
        .expect("README.md has an architecture section");
    let section = &readme[start..];
    let section = section[marker.len()..]
        .split("<!-- section:")
        .next()
        .unwrap_or("");
    // README line of the section's line 0 (the marker's).
    let first_line = readme[..start].lines().count() + usize::from(readme[..start].ends_with('\n'));
    let mut separators = 0;
    let mut rows = Vec::new();
    for (n, line) in section.lines().enumerate() {
        let Some(cells) = line.strip_prefix('|') else {
            continue;
        };
        let cells: Vec<&str> = cells.split('|').map(str::trim).collect();
        if cells
            .iter()
            .all(|c| c.is_empty() || c.chars().all(|ch| ch == '-' || ch == ':'))
        {
            separators += 1;
            continue;
        }
        if cells.first() == Some(&"module") {
            continue;
        }
        // `frontend::{dh, poe}`, `fk`, `plan`: the top-level module of each.
        let modules = cells[0]
            .split('`')
            .skip(1)
            .step_by(2)
            .map(|m| m.split("::").next().unwrap_or(m).to_string())
            .collect();
        rows.push((
            first_line + n,
            modules,
            cells.get(1).copied().unwrap_or("").to_string(),
        ));
    }
    (separators, rows)
}

#[test]
fn the_readme_module_table_lists_every_module_in_its_layer() {
    let (separators, rows) = readme_module_table();
    assert_eq!(separators, 1, "README.md's module table has one header row");
    let root = read_root(&library());
    let mut bad = Vec::new();
    for (line, modules, layer) in &rows {
        for m in modules {
            let Some(want) =
                layer_of_module(m).filter(|_| root.modules.iter().any(|(x, _)| x == m))
            else {
                bad.push(format!(
                    "README.md:{line}: `{m}` is not a module of the library"
                ));
                continue;
            };
            let said = match layer.as_str() {
                "core" => Some(Core),
                "model" => Some(Model),
                "description" => Some(Description),
                "front end" => Some(FrontEnd),
                "back end" => Some(BackEnd),
                _ => None,
            };
            if said != Some(want) {
                bad.push(format!(
                    "README.md:{line}: `{m}` is in layer {want:?}, the table says `{layer}`"
                ));
            }
        }
    }
    let lib_rs = library()
        .into_iter()
        .find(|s| s.module.is_empty())
        .expect("lib.rs");
    for (m, line) in &root.modules {
        // Public modules only: `mod input;` is nobody's business.
        let public = lib_rs.lines[line - 1].trim_start().starts_with("pub mod");
        if public && !rows.iter().any(|(_, ms, _)| ms.contains(m)) {
            bad.push(format!(
                "crates/fwdkin/src/lib.rs:{line}: `{m}` is not in README.md's module table"
            ));
        }
    }
    assert_none("README.md's module table and the code disagree", &bad);
}

// ---- the CLI does no kinematics -------------------------------------------------

/// Code in the CLI that may do the arithmetic the rule looks for, because it
/// draws rather than computes kinematics: (file under crates/fwdkin-cli/src,
/// text on the line, reason).
const CLI_ALLOWED: &[(&str, &str, &str)] = &[
    (
        "render/projection.rs",
        "fn dot",
        "the pictures' camera: image coordinates of world points that the library computed",
    ),
    (
        "render/workspace.rs",
        "fn dot",
        "the workspace picture's plane: image coordinates of sampled points",
    ),
];

/// Trigonometric functions: angles turned into rotations.
const TRIG: &[&str] = &[
    "sin", "cos", "tan", "sin_cos", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh",
];

/// The library's pose algebra and rotation helpers, called by name.
const POSE_ALGEBRA: &[&str] = &[
    "inverse",
    "rot_x",
    "rot_y",
    "rot_z",
    "rot_axis",
    "from_rpy",
    "compose",
    "mat_mul",
    "mat_vec",
    "rodrigues",
    "cross",
    "exact_sin_cos",
];

/// Hand-written vector and matrix helpers.
const MATRIX_FNS: &[&str] = &[
    "dot",
    "cross",
    "mat_mul",
    "matmul",
    "mul_mat",
    "transpose",
    "skew",
];

/// `world_T_tool`-style names (lowercased by Rust style: `o_m_frame`, `ref_m_o`).
fn names_a_pose(name: &str) -> bool {
    let parts: Vec<&str> = name.split('_').collect();
    parts.len() >= 3
        && parts
            .windows(3)
            .any(|w| !w[0].is_empty() && matches!(w[1], "t" | "m") && !w[2].is_empty())
}

/// What in the token at `i` looks like kinematics, if anything.
fn kinematics_at(t: &[Token], i: usize) -> Option<String> {
    let name = ident(t.get(i))?;
    let called = is_punct(t.get(i + 1), '(');
    let method = i > 0 && is_punct(t.get(i - 1), '.');
    let path_call = i >= 2 && is_punct(t.get(i - 1), ':') && is_punct(t.get(i - 2), ':');
    if called && (method || path_call) && TRIG.contains(&name) {
        return Some(format!("calls `{name}`: trigonometry"));
    }
    if called && (method || path_call) && POSE_ALGEBRA.contains(&name) {
        return Some(format!("calls `{name}`: pose algebra"));
    }
    if i > 0 && ident(t.get(i - 1)) == Some("fn") && MATRIX_FNS.contains(&name) {
        return Some(format!("defines `{name}`: vector or matrix algebra"));
    }
    // `a_m_b * x` or `x * b_t_c`: a product of poses.
    if names_a_pose(name) {
        let times_after = is_punct(t.get(i + 1), '*');
        let times_before = i >= 2
            && is_punct(t.get(i - 1), '*')
            && matches!(
                t[i - 2].tok,
                Tok::Ident(_) | Tok::Literal | Tok::Punct(')' | ']')
            );
        if times_after || times_before {
            return Some(format!("multiplies the pose `{name}`"));
        }
    }
    None
}

/// `m[i][k] * v[k]`: an element of a 2-D array in a product.
fn matrix_product_at(t: &[Token], i: usize) -> bool {
    // ... `]` `[` x `]` `*` ...
    is_punct(t.get(i), ']')
        && is_punct(t.get(i + 1), '[')
        && !is_punct(t.get(i + 2), ']')
        && is_punct(t.get(i + 3), ']')
        && is_punct(t.get(i + 4), '*')
        && !is_punct(t.get(i + 5), '=')
}

fn cli_kinematics() -> Vec<String> {
    let mut bad = Vec::new();
    let mut bad_lines: Vec<(String, usize)> = Vec::new();
    for s in sources("crates/fwdkin-cli") {
        let rel = s
            .path
            .trim_start_matches("crates/fwdkin-cli/src/")
            .to_string();
        let allowed = |line: usize| {
            let text = s.lines.get(line - 1).map_or("", String::as_str);
            CLI_ALLOWED
                .iter()
                .any(|(f, needle, _)| rel == *f && text.contains(needle))
        };
        for i in 0..s.tokens.len() {
            let line = s.tokens[i].line;
            let what = kinematics_at(&s.tokens, i).or_else(|| {
                matrix_product_at(&s.tokens, i).then(|| "a matrix product".to_string())
            });
            if let Some(what) = what {
                // One report per line.
                if !allowed(line) && bad_lines.last() != Some(&(s.path.clone(), line)) {
                    bad_lines.push((s.path.clone(), line));
                    bad.push(format!("{}\n    ({what})", at(&s, line)));
                }
            }
        }
    }
    bad
}

#[test]
fn the_cli_does_no_kinematics() {
    assert_none(
        "the CLI computes kinematics instead of calling the library",
        &cli_kinematics(),
    );
}

#[test]
fn every_allowed_cli_line_exists() {
    // An allow-list entry whose line is gone would let the next one through.
    let cli = sources("crates/fwdkin-cli");
    for (file, needle, reason) in CLI_ALLOWED {
        assert!(!reason.is_empty());
        let s = cli
            .iter()
            .find(|s| s.path.ends_with(&format!("src/{file}")))
            .unwrap_or_else(|| panic!("CLI_ALLOWED names {file}, which is not in the CLI"));
        assert!(
            s.lines.iter().any(|l| l.contains(needle)),
            "CLI_ALLOWED: {file} has no line with `{needle}`"
        );
    }
}

// ---- the checks check ------------------------------------------------------------

fn source_of(path: &str, module: &[&str], text: &str) -> Source {
    let (tokens, docs) = lex(text);
    let tests = test_ranges(&tokens);
    let in_tests = |line: usize| tests.iter().any(|&(a, b)| a <= line && line <= b);
    Source {
        path: path.to_string(),
        module: module.iter().map(|m| m.to_string()).collect(),
        tokens: tokens.into_iter().filter(|t| !in_tests(t.line)).collect(),
        docs: docs.into_iter().filter(|d| !in_tests(d.line)).collect(),
        lines: text.lines().map(str::to_string).collect(),
    }
}

#[test]
fn uses_are_found_in_every_form_and_only_in_code() {
    let lib = library();
    let root = read_root(&lib);
    let text = r#"//! Prose may say crate::plan; so may a string:
use super::builder::Thing;
use crate::{fk, error::Error, pose::{Pose, Vec3}};
use super::super::batch::BatchFk;
fn f() -> crate::Data { let s = "crate::jacobian"; /* crate::export */ todo!() }
pub(crate) fn g() { crate::load("x"); }
#[cfg(test)]
mod tests {
    use crate::frontend::dh;
}
"#;
    let s = source_of("src/model/builder.rs", &["model", "builder"], text);
    let found: Vec<(usize, String)> = uses(&s, &root)
        .into_iter()
        .map(|u| (u.line, u.module))
        .collect();
    let want = [
        (2, "model"),
        (3, "fk"),
        (3, "error"),
        (3, "pose"),
        (4, "batch"),
        (5, "fk"),
        (6, "lib"),
    ];
    let want: Vec<(usize, String)> = want.iter().map(|&(l, m)| (l, m.to_string())).collect();
    assert_eq!(found, want);
}

#[test]
fn cli_kinematics_heuristics_catch_what_they_name() {
    let text = r#"fn f(o_m_frame: &[Pose], r: usize, m: [[f64; 3]; 3], v: [f64; 3]) {
    let ref_m_o = o_m_frame[r].inverse();
    let a = ref_m_o * o_m_frame[0];
    let x = m[0][1] * v[1];
    let y = 0.5f64.sin() + f64::cos(0.5);
    let world_t_tool = fwdkin::pose::compose(&a, &a);
    let z = *ref_m_o; let n = 2 * 3; let w = v[0] * 2.0;
}
fn dot(a: [f64; 3]) {}
"#;
    let s = source_of("x.rs", &[], text);
    let lines: Vec<usize> = (0..s.tokens.len())
        .filter(|&i| kinematics_at(&s.tokens, i).is_some() || matrix_product_at(&s.tokens, i))
        .map(|i| s.tokens[i].line)
        .collect();
    // Line 5 twice (sin and cos), line 3 twice (both factors are poses).
    assert_eq!(lines, [2, 3, 3, 4, 5, 5, 6, 9]);
}
