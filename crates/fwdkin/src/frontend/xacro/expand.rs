//! The expander: walks a xacro document in order, as Python xacro 2 does
//! (in-order processing), and builds the expanded tree.

use super::expr::{self, Env};
use super::scope::{parse_params, Macro, Macros, Scope, Slot};
use super::value::{literal, Value};
use super::xml::{self, Elem, Node};
use crate::diagnostic::Diagnostic;
use crate::error::{Error, Location, Result};
use crate::package::PackageResolver;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::rc::Rc;

/// How deep macro calls may nest (recursive macros end here).
pub const MAX_MACRO_DEPTH: usize = 100;
/// How deep includes may nest.
pub const MAX_INCLUDE_DEPTH: usize = 50;
/// The most elements an expansion may make (a guard against macro bombs).
pub const MAX_ELEMENTS: usize = 500_000;
/// How deep elements may nest (real robot files nest about ten deep; the
/// expansion recurses once per level, so this bounds its stack).
pub const MAX_ELEMENT_NESTING: usize = 256;

pub(crate) struct Expander {
    resolver: PackageResolver,
    pub args: HashMap<String, String>,
    /// The files being read, innermost last (for `$(dirname)`, relative paths).
    files: Vec<PathBuf>,
    /// The include and macro-call stack, for error messages.
    frames: Vec<String>,
    depth: usize,
    /// How many elements enclose the one being expanded.
    nesting: usize,
    elements: usize,
    /// Every file read (the entry point, includes, YAML files).
    pub read: Vec<PathBuf>,
    pub warnings: Vec<Diagnostic>,
    /// Where the current evaluation is, for errors raised inside expressions.
    here: Rc<Location>,
}

type Res<T> = Result<T>;

impl Expander {
    pub fn new(options: &crate::LoadOptions) -> Self {
        Expander {
            resolver: PackageResolver::new(&options.package_paths),
            args: options.xacro_args.iter().cloned().collect(),
            files: Vec::new(),
            frames: Vec::new(),
            depth: 0,
            nesting: 0,
            elements: 0,
            read: Vec::new(),
            warnings: Vec::new(),
            here: Rc::new(Location::default()),
        }
    }

    /// An error at `at` with the include and macro-call stack.
    fn error(&self, at: &Location, message: impl Into<String>) -> Error {
        let mut message = message.into();
        for frame in self.frames.iter().rev() {
            message.push_str("; ");
            message.push_str(frame);
        }
        Error::Parse {
            location: at.clone(),
            message: message.replace(['\n', '\r'], " "),
        }
    }

    fn read_file(&mut self, path: &Path, at: Option<&Location>) -> Res<String> {
        let shown = path.display().to_string();
        // Through the one bounded reader: regular files (or FIFOs) up to the
        // model-file size limit, so an include of /dev/zero cannot exhaust memory.
        let text = crate::input::read_bytes(&shown).and_then(|b| {
            String::from_utf8(b).map_err(|_| Error::Io {
                path: shown.clone(),
                source: crate::error::IoSource::new(std::io::ErrorKind::InvalidData, "not UTF-8"),
            })
        });
        match (text, at) {
            (Ok(t), _) => {
                self.read.push(path.to_path_buf());
                Ok(t)
            }
            // The system's error stays the source of the unlocated one.
            (Err(e), None) => Err(e),
            (Err(e), Some(at)) => {
                let reason = match &e {
                    Error::Io { source, .. } => crate::error::io_reason(&source.0),
                    other => other.to_string(),
                };
                Err(self.error(at, format!("cannot read {shown}: {reason}")))
            }
        }
    }

    /// Expands the document in `path` (already read as `text`).
    pub fn expand_document(&mut self, path: &Path, text: &str) -> Res<Elem> {
        self.files.push(path.to_path_buf());
        self.read.push(path.to_path_buf());
        let root = xml::parse(text, &path.display().to_string())?;
        let scope = Rc::new(Scope::default());
        let macros = Rc::new(Macros::default());
        let mut out = self.plain_element(&root, &scope, &macros)?;
        out.attrs.retain(|(n, _)| n != "xmlns:xacro");
        self.files.pop();
        Ok(out)
    }

    /// A non-xacro element: attributes evaluated, children expanded.
    fn plain_element(&mut self, e: &Elem, scope: &Rc<Scope>, macros: &Rc<Macros>) -> Res<Elem> {
        self.elements += 1;
        if self.elements > MAX_ELEMENTS {
            return Err(self.error(
                &e.at,
                format!("the expansion makes more than {MAX_ELEMENTS} elements"),
            ));
        }
        let mut attrs = Vec::with_capacity(e.attrs.len());
        for (n, v) in &e.attrs {
            if n.starts_with("xacro:") || n == "xmlns:xacro" {
                continue;
            }
            let v = self.text(v, scope, &e.at)?.to_text();
            attrs.push((n.clone(), v));
        }
        // Macros can nest what they make deeper than the file is.
        if self.nesting >= MAX_ELEMENT_NESTING {
            return Err(self.error(
                &e.at,
                format!("elements nested more than {MAX_ELEMENT_NESTING} deep"),
            ));
        }
        let mut children = Vec::new();
        self.nesting += 1;
        let expanded = self.children(&e.children, scope, macros, &mut children, &mut attrs, &e.at);
        self.nesting -= 1;
        expanded?;
        Ok(Elem {
            name: e.name.clone(),
            attrs,
            children,
            at: e.at.clone(),
        })
    }

    /// Expands `nodes` into `out`; `parent_attrs` takes `<xacro:attribute>`s.
    fn children(
        &mut self,
        nodes: &[Node],
        scope: &Rc<Scope>,
        macros: &Rc<Macros>,
        out: &mut Vec<Node>,
        parent_attrs: &mut Vec<(String, String)>,
        parent_at: &Rc<Location>,
    ) -> Res<()> {
        for node in nodes {
            match node {
                Node::Text(t) => {
                    let v = self.text(t, scope, parent_at)?.to_text();
                    out.push(Node::Text(v));
                }
                Node::Comment(c) => out.push(Node::Comment(c.clone())),
                Node::Elem(e) => self.element(e, scope, macros, out, parent_attrs)?,
            }
        }
        Ok(())
    }

    fn required<'e>(&self, e: &'e Elem, name: &str) -> Res<&'e str> {
        e.attr(name)
            .ok_or_else(|| self.error(&e.at, format!("<{}> needs the attribute '{name}'", e.name)))
    }

    fn element(
        &mut self,
        e: &Elem,
        scope: &Rc<Scope>,
        macros: &Rc<Macros>,
        out: &mut Vec<Node>,
        parent_attrs: &mut Vec<(String, String)>,
    ) -> Res<()> {
        let Some(tag) = e.name.strip_prefix("xacro:") else {
            let expanded = self.plain_element(e, scope, macros)?;
            out.push(Node::Elem(expanded));
            return Ok(());
        };
        match tag {
            "property" => self.property(e, scope),
            "macro" => self.define_macro(e, macros),
            "arg" => {
                let name = self.required(e, "name")?.to_string();
                if !self.args.contains_key(&name) {
                    let default = e.attr("default").ok_or_else(|| {
                        self.error(
                            &e.at,
                            format!("<xacro:arg name=\"{name}\"> needs a default"),
                        )
                    })?;
                    let v = self.text(default, scope, &e.at)?.to_text();
                    self.args.insert(name, v);
                }
                Ok(())
            }
            "include" => self.include(e, scope, macros, out),
            "if" | "unless" => {
                let cond = self.required(e, "value")?;
                let v = self.text(cond, scope, &e.at)?;
                let keep = condition(&v).ok_or_else(|| {
                    self.error(
                        &e.at,
                        format!("xacro:{tag} value \"{cond}\" evaluated to \"{}\", which is not a boolean", v.to_text()),
                    )
                })?;
                if keep == (tag == "if") {
                    self.children(&e.children, scope, macros, out, parent_attrs, &e.at)?;
                }
                Ok(())
            }
            "insert_block" => {
                let name = self
                    .text(self.required(e, "name")?, scope, &e.at)?
                    .to_text();
                let block = [format!("**{name}"), format!("*{name}")]
                    .into_iter()
                    .find_map(|key| scope.holder(&key).map(|h| (key, h)));
                let Some((key, holder)) = block else {
                    let known: Vec<String> = scope.names();
                    let hint = super::suggest(&name, known.iter())
                        .map(|s| format!(" (did you mean '{s}'?)"))
                        .unwrap_or_default();
                    return Err(self.error(&e.at, format!("undefined block \"{name}\"{hint}")));
                };
                let slot = holder.vars.borrow().get(&key).cloned();
                let Some(Slot::Value(Value::Block { elem, expanded })) = slot else {
                    return Err(self.error(&e.at, format!("\"{name}\" is not a block")));
                };
                let content_only = key.starts_with("**");
                if expanded {
                    if content_only {
                        out.extend(elem.children.iter().cloned());
                    } else {
                        out.push(Node::Elem((*elem).clone()));
                    }
                } else {
                    self.children(&elem.children, scope, macros, out, parent_attrs, &e.at)?;
                }
                Ok(())
            }
            "element" => {
                let name = self
                    .text(self.required(e, "xacro:name")?, scope, &e.at)?
                    .to_text();
                if name.is_empty() {
                    return Err(self.error(&e.at, "xacro:element: empty name"));
                }
                let mut renamed = e.clone();
                renamed.name = name;
                self.element(&renamed, scope, macros, out, parent_attrs)
            }
            "attribute" => {
                let name = self
                    .text(self.required(e, "name")?, scope, &e.at)?
                    .to_text();
                let value = self
                    .text(self.required(e, "value")?, scope, &e.at)?
                    .to_text();
                if name.is_empty() {
                    return Err(self.error(&e.at, "xacro:attribute: empty name"));
                }
                match parent_attrs.iter_mut().find(|(n, _)| *n == name) {
                    Some(slot) => slot.1 = value,
                    None => parent_attrs.push((name, value)),
                }
                Ok(())
            }
            "call" => {
                let name = self
                    .text(self.required(e, "macro")?, scope, &e.at)?
                    .to_text();
                let mut call = e.clone();
                call.attrs.retain(|(n, _)| n != "macro");
                self.call(&name, &call, scope, macros, out)
            }
            _ => self.call(tag, e, scope, macros, out),
        }
    }

    fn property(&mut self, e: &Elem, scope: &Rc<Scope>) -> Res<()> {
        let name = self
            .text(self.required(e, "name")?, scope, &e.at)?
            .to_text();
        if !is_identifier(&name) || name.starts_with("__") {
            return Err(self.error(
                &e.at,
                format!("property names must be valid Python identifiers: '{name}'"),
            ));
        }
        let value = e.attr("value");
        let default = e.attr("default");
        let remove = e.attr("remove").is_some_and(|r| r == "true" || r == "1");
        if remove {
            let mut s = Some(scope.clone());
            while let Some(t) = s {
                t.vars.borrow_mut().remove(&name);
                s = t.parent.clone();
            }
            return Ok(());
        }
        let value = match (value, default) {
            (Some(_), Some(_)) => {
                return Err(self.error(
                    &e.at,
                    format!("property '{name}': 'value' and 'default' are mutually exclusive"),
                ))
            }
            (None, Some(d)) => {
                if scope.holder(&name).is_some() {
                    return Ok(());
                }
                Some(d)
            }
            (v, None) => v,
        };
        let lazy_text = e.attr("lazy_eval").unwrap_or("true");
        let mut lazy = condition(&self.text(lazy_text, scope, &e.at)?).unwrap_or(true);
        let target = match e.attr("scope") {
            Some("global") => {
                lazy = false;
                scope.top()
            }
            Some("parent") => {
                lazy = false;
                match scope.parent.clone() {
                    Some(mut p) => {
                        if !scope.is_namespace {
                            while p.is_namespace {
                                match p.parent.clone() {
                                    Some(q) => p = q,
                                    None => break,
                                }
                            }
                        }
                        p
                    }
                    None => {
                        self.warnings.push(Diagnostic::warning(
                            Some((*e.at).clone()),
                            format!("property '{name}'"),
                            format!("property '{name}': no parent scope at global scope"),
                        ));
                        return Ok(());
                    }
                }
            }
            _ => scope.clone(),
        };
        match value {
            None => {
                let block = Value::Block {
                    elem: Rc::new(e.clone()),
                    expanded: false,
                };
                target.set(&format!("**{name}"), Slot::Value(block));
            }
            Some(text) if lazy => match literal(text) {
                Value::Str(_) if text.contains('$') => {
                    target.set(&name, Slot::Lazy(text.to_string(), e.at.clone()))
                }
                v => target.set(&name, Slot::Value(v)),
            },
            Some(text) => {
                let v = self.text(text, scope, &e.at)?;
                target.set(&name, Slot::Value(typed(v)));
            }
        }
        Ok(())
    }

    fn define_macro(&mut self, e: &Elem, macros: &Rc<Macros>) -> Res<()> {
        let name = self.required(e, "name")?;
        let name = name.strip_prefix("xacro:").unwrap_or(name).to_string();
        if name == "call" || name.contains('.') {
            return Err(self.error(
                &e.at,
                format!(
                    "invalid macro name '{name}' ('call' is reserved, '.' separates namespaces)"
                ),
            ));
        }
        let params =
            parse_params(e.attr("params").unwrap_or("")).map_err(|m| self.error(&e.at, m))?;
        let m = Macro {
            name: name.clone(),
            params,
            body: Rc::new(e.clone()),
        };
        macros.defs.borrow_mut().insert(name, Rc::new(m));
        Ok(())
    }

    fn include(
        &mut self,
        e: &Elem,
        scope: &Rc<Scope>,
        macros: &Rc<Macros>,
        out: &mut Vec<Node>,
    ) -> Res<()> {
        let spec = self
            .text(self.required(e, "filename")?, scope, &e.at)?
            .to_text();
        let optional = e.attr("optional").is_some_and(|o| o == "true" || o == "1");
        if spec.contains(['*', '?', '[']) {
            return Err(self.error(
                &e.at,
                format!("include '{spec}': glob patterns are not supported; name the file"),
            ));
        }
        let path = self.relative(&spec);
        if !path.is_file() && optional {
            return Ok(());
        }
        if self.files.len() >= MAX_INCLUDE_DEPTH || self.files.contains(&path) {
            return Err(self.error(
                &e.at,
                format!(
                    "include of {} makes a cycle (or nests more than {MAX_INCLUDE_DEPTH} deep)",
                    path.display()
                ),
            ));
        }
        let text = self.read_file(&path, Some(&e.at))?;
        let root = xml::parse(&text, &path.display().to_string())?;
        let (ns_scope, ns_macros) = match e.attr("ns") {
            Some(ns) => {
                let ns = self.text(ns, scope, &e.at)?.to_text();
                let s = Scope::child(scope, true);
                let m = Rc::new(Macros::default());
                scope.set(&ns, Slot::Value(Value::Namespace(s.clone())));
                macros
                    .namespaces
                    .borrow_mut()
                    .insert(ns, (m.clone(), s.clone()));
                (s, m)
            }
            None => (scope.clone(), macros.clone()),
        };
        self.frames.push(format!("included from {}", e.at));
        self.files.push(path);
        let mut ignored = Vec::new();
        let result = self.children(
            &root.children,
            &ns_scope,
            &ns_macros,
            out,
            &mut ignored,
            &root.at,
        );
        self.files.pop();
        self.frames.pop();
        result
    }

    fn call(
        &mut self,
        name: &str,
        e: &Elem,
        scope: &Rc<Scope>,
        macros: &Rc<Macros>,
        out: &mut Vec<Node>,
    ) -> Res<()> {
        let (m, def_scope, def_macros) = match macros.get(name) {
            Some(m) => (m, scope.clone(), macros.clone()),
            None => {
                let found = name.rsplit_once('.').and_then(|(ns_path, local)| {
                    let mut ms = macros.clone();
                    let mut ss = scope.clone();
                    for ns in ns_path.split('.') {
                        let (m2, s2) = ms.namespace(ns)?;
                        ms = m2;
                        ss = s2;
                    }
                    ms.get(local).map(|m| (m, ss, ms))
                });
                match found {
                    Some(f) => f,
                    None => {
                        let known = macros.names();
                        let hint = super::suggest(name, known.iter())
                            .map(|s| format!(" (did you mean 'xacro:{s}'?)"))
                            .unwrap_or_default();
                        return Err(
                            self.error(&e.at, format!("unknown macro name: xacro:{name}{hint}"))
                        );
                    }
                }
            }
        };
        if self.depth >= MAX_MACRO_DEPTH {
            return Err(self.error(&e.at, format!("macro calls nest more than {MAX_MACRO_DEPTH} deep (a recursive macro that does not stop?)")));
        }
        let local = Scope::child(&def_scope, false);
        let local_macros = Macros::child(&def_macros);
        let mut params: Vec<&super::scope::Param> = m.params.iter().collect();
        for (attr, value) in &e.attrs {
            if attr.starts_with("xmlns") {
                continue;
            }
            let Some(i) = params.iter().position(|p| p.name == *attr) else {
                let names: Vec<&String> = m.params.iter().map(|p| &p.name).collect();
                let hint = super::suggest(attr, names.into_iter())
                    .map(|s| format!(" (did you mean '{s}'?)"))
                    .unwrap_or_default();
                return Err(self.error(
                    &e.at,
                    format!("macro '{}': invalid parameter \"{attr}\"{hint}", m.name),
                ));
            };
            params.remove(i);
            let v = self.text(value, scope, &e.at)?;
            local.set(attr, Slot::Value(typed(v)));
        }
        // Block parameters: the call's child elements, expanded in the caller's scope, in order.
        let mut expanded = Vec::new();
        let mut no_attrs = Vec::new();
        self.children(
            &e.children,
            scope,
            macros,
            &mut expanded,
            &mut no_attrs,
            &e.at,
        )?;
        let mut blocks = expanded.into_iter().filter_map(|n| match n {
            Node::Elem(b) => Some(b),
            _ => None,
        });
        let mut rest = Vec::new();
        for p in params {
            if p.name.starts_with('*') {
                let Some(b) = blocks.next() else {
                    return Err(self.error(
                        &e.at,
                        format!("macro '{}': not enough blocks (missing {})", m.name, p.name),
                    ));
                };
                local.set(
                    &p.name,
                    Slot::Value(Value::Block {
                        elem: Rc::new(b),
                        expanded: true,
                    }),
                );
            } else {
                rest.push(p);
            }
        }
        if let Some(extra) = blocks.next() {
            return Err(self.error(
                &extra.at,
                format!("macro '{}': unused block <{}>", m.name, extra.name),
            ));
        }
        let mut missing = Vec::new();
        for p in rest {
            let forwarded = if p.forward {
                match scope.holder(&p.name) {
                    Some(_) => Some(self.lookup_value(scope, &p.name)?),
                    None => None,
                }
            } else {
                None
            };
            let v = match (forwarded, &p.default) {
                (Some(v), _) => v,
                (None, Some(d)) => typed(self.text(d, scope, &e.at)?),
                (None, None) if p.forward => {
                    return Err(self.error(
                        &e.at,
                        format!(
                            "macro '{}': undefined property to forward: {}",
                            m.name, p.name
                        ),
                    ))
                }
                (None, None) => {
                    missing.push(p.name.clone());
                    continue;
                }
            };
            local.set(&p.name, Slot::Value(v));
        }
        if !missing.is_empty() {
            return Err(self.error(
                &e.at,
                format!(
                    "macro '{}': undefined parameters [{}]",
                    m.name,
                    missing.join(",")
                ),
            ));
        }
        self.depth += 1;
        self.frames
            .push(format!("in macro '{}' called at {}", m.name, e.at));
        let body: Vec<Node> = m
            .body
            .children
            .iter()
            .filter(|n| !matches!(n, Node::Comment(_)))
            .cloned()
            .collect();
        let mut ignored = Vec::new();
        let result = self.children(&body, &local, &local_macros, out, &mut ignored, &m.body.at);
        self.frames.pop();
        self.depth -= 1;
        result
    }

    /// A path in a xacro file: absolute, or relative to the current file's folder.
    fn relative(&self, spec: &str) -> PathBuf {
        let p = Path::new(spec);
        if p.is_absolute() {
            return p.to_path_buf();
        }
        match self.files.last().and_then(|f| f.parent()) {
            Some(dir) => dir.join(p),
            None => p.to_path_buf(),
        }
    }

    /// The value of property `name` visible from `scope`, evaluated if lazy.
    fn lookup_value(&mut self, scope: &Rc<Scope>, name: &str) -> Res<Value> {
        let at = self.here.clone();
        match self.lookup_slot(scope, name) {
            Ok(Some(v)) => Ok(v),
            Ok(None) => Err(self.error(&at, format!("name '{name}' is not defined"))),
            Err(m) => Err(self.error(&at, m)),
        }
    }

    fn lookup_slot(
        &mut self,
        scope: &Rc<Scope>,
        name: &str,
    ) -> std::result::Result<Option<Value>, String> {
        let Some(holder) = scope.holder(name) else {
            return Ok(None);
        };
        let slot = holder.vars.borrow().get(name).cloned();
        match slot {
            Some(Slot::Value(v)) => Ok(Some(v)),
            Some(Slot::Evaluating) => Err(format!("circular property definition: {name}")),
            Some(Slot::Lazy(text, at)) => {
                holder.set(name, Slot::Evaluating);
                let saved = std::mem::replace(&mut self.here, at.clone());
                let v = self.text(&text, &holder, &at);
                self.here = saved;
                match v {
                    Ok(v) => {
                        let v = typed(v);
                        holder.set(name, Slot::Value(v.clone()));
                        Ok(Some(v))
                    }
                    Err(e) => {
                        holder.set(name, Slot::Lazy(text, at));
                        Err(match e {
                            Error::Parse { location, message } => {
                                format!("{message} (in property '{name}' defined at {location})")
                            }
                            other => other.to_string(),
                        })
                    }
                }
            }
            None => Ok(None),
        }
    }

    /// Evaluates text with `${...}` and `$(...)`: one substitution alone keeps its type.
    pub fn text(&mut self, text: &str, scope: &Rc<Scope>, at: &Rc<Location>) -> Res<Value> {
        if !text.contains('$') {
            return Ok(Value::str(text));
        }
        let mut parts: Vec<Value> = Vec::new();
        let mut rest = text;
        let mut literal_text = String::new();
        while !rest.is_empty() {
            let Some(i) = rest.find('$') else {
                literal_text.push_str(rest);
                break;
            };
            literal_text.push_str(&rest[..i]);
            rest = &rest[i..];
            let dollars = rest.bytes().take_while(|&b| b == b'$').count();
            let after = rest.as_bytes().get(dollars).copied();
            if dollars > 1 && matches!(after, Some(b'{') | Some(b'(')) {
                // `$${` is a literal `${`.
                literal_text.push_str(&rest[1..dollars + 1]);
                rest = &rest[dollars + 1..];
                continue;
            }
            let (open, close) = match after {
                Some(b'{') if dollars == 1 => ('{', '}'),
                Some(b'(') if dollars == 1 => ('(', ')'),
                _ => {
                    literal_text.push_str(&rest[..dollars]);
                    rest = &rest[dollars..];
                    continue;
                }
            };
            let Some(end) = rest.find(close) else {
                return Err(self.error(
                    at,
                    format!(
                        "unterminated '${open}' in \"{}\"",
                        crate::error::quote(text, 0)
                    ),
                ));
            };
            let inner = &rest[2..end];
            rest = &rest[end + 1..];
            if !literal_text.is_empty() {
                parts.push(Value::str(&std::mem::take(&mut literal_text)));
            }
            // `$(arg x)` inside `${...}` (and inside `$(...)`) is substituted first.
            let inner = self.text(inner, scope, at)?.to_text();
            let value = if open == '{' {
                let saved = std::mem::replace(&mut self.here, at.clone());
                let mut env = ScopeEnv {
                    x: self,
                    scope: scope.clone(),
                };
                let v = expr::eval(&inner, &mut env);
                self.here = saved;
                v.map_err(|m| {
                    let quoted = crate::error::quote(&format!("${{{inner}}}"), 0);
                    self.error(at, format!("{m} (in '{quoted}')"))
                })?
            } else {
                Value::str(&self.substitution(&inner, scope, at)?)
            };
            parts.push(value);
        }
        if !literal_text.is_empty() {
            parts.push(Value::str(&literal_text));
        }
        Ok(match parts.len() {
            0 => Value::str(""),
            1 => parts.pop().unwrap_or(Value::None),
            _ => Value::str(&parts.iter().map(Value::to_text).collect::<String>()),
        })
    }

    /// `$(arg x)`, `$(find pkg)`, `$(env VAR)`, `$(optenv VAR default)`, `$(dirname)`, `$(eval expr)`, `$(cwd)`.
    fn substitution(&mut self, inner: &str, scope: &Rc<Scope>, at: &Rc<Location>) -> Res<String> {
        let inner = inner.trim();
        let (cmd, rest) = inner.split_once(char::is_whitespace).unwrap_or((inner, ""));
        let rest = rest.trim();
        match cmd {
            "arg" => self.args.get(rest).cloned().ok_or_else(|| {
                let known: Vec<&String> = self.args.keys().collect();
                let hint = super::suggest(rest, known.into_iter()).map(|s| format!(" (did you mean '{s}'?)")).unwrap_or_default();
                self.error(at, format!("undefined substitution argument '{rest}': give it as the xacro argument {rest}:=VALUE (LoadOptions::xacro_args) or declare <xacro:arg name=\"{rest}\" default=\"...\"/>{hint}"))
            }),
            "find" => {
                let near = self.files.last().cloned();
                self.resolver
                    .find(rest, near.as_deref())
                    .map(|p| std::fs::canonicalize(&p).unwrap_or(p).display().to_string())
                    .map_err(|e| self.error(at, format!("$(find {rest}): {e}")))
            }
            "env" => std::env::var(rest).map_err(|_| self.error(at, format!("$(env {rest}): environment variable '{rest}' is not set"))),
            "optenv" => {
                let (var, default) = rest.split_once(char::is_whitespace).unwrap_or((rest, ""));
                Ok(std::env::var(var).unwrap_or_else(|_| default.trim().to_string()))
            }
            "dirname" => {
                let dir = self.files.last().and_then(|f| f.parent()).map(Path::to_path_buf).unwrap_or_default();
                let dir = if dir.as_os_str().is_empty() { PathBuf::from(".") } else { dir };
                Ok(std::fs::canonicalize(&dir).unwrap_or(dir).display().to_string())
            }
            "cwd" => Ok(std::env::current_dir().map(|d| d.display().to_string()).unwrap_or_default()),
            "eval" => {
                let saved = std::mem::replace(&mut self.here, at.clone());
                let mut env = ArgEnv { x: self, scope: scope.clone() };
                let v = expr::eval(rest, &mut env);
                self.here = saved;
                v.map(|v| v.to_text()).map_err(|m| self.error(at, format!("$(eval {rest}): {m}")))
            }
            "anon" => Err(self.error(at, "$(anon ...) is not supported (it names ROS nodes, not robot parts)")),
            other => Err(self.error(at, format!("unknown substitution '$({other} ...)' (known: arg, find, env, optenv, dirname, eval, cwd)"))),
        }
    }

    fn xacro_function(&mut self, func: &str, args: &[Value]) -> std::result::Result<Value, String> {
        let text_arg = || match args.first() {
            Some(Value::Str(s)) => Ok(s.to_string()),
            Some(other) => Err(format!(
                "xacro.{func}(): expected a string, got {}",
                other.type_name()
            )),
            None => Err(format!("xacro.{func}(): missing argument")),
        };
        match func {
            "load_yaml" => {
                let path = self.relative(&text_arg()?);
                let at = self.here.clone();
                let text = self.read_file(&path, Some(&at)).map_err(|e| match e {
                    Error::Parse { message, .. } => message,
                    other => other.to_string(),
                })?;
                let mut unit = |s: &str| -> std::result::Result<f64, String> {
                    let mut env = NoProps;
                    let v = expr::eval(s, &mut env)?;
                    v.as_f64().ok_or_else(|| format!("'{s}' is not a number"))
                };
                super::yaml::parse(&text, &mut unit).map_err(|e| format!("{}: {e}", path.display()))
            }
            "arg" => {
                let name = text_arg()?;
                self.args
                    .get(&name)
                    .map(|v| Value::str(v))
                    .ok_or_else(|| format!("undefined argument '{name}'"))
            }
            "abs_filename" => Ok(Value::str(
                &self.relative(&text_arg()?).display().to_string(),
            )),
            "dotify" => Ok(args.first().cloned().unwrap_or(Value::None)),
            "tokenize" => {
                let s = text_arg()?;
                let seps: Vec<char> = match args.get(1) {
                    Some(Value::Str(sep)) => sep.chars().collect(),
                    _ => vec![',', ';', ' '],
                };
                Ok(Value::List(Rc::new(
                    s.split(&seps[..])
                        .filter(|t| !t.is_empty())
                        .map(Value::str)
                        .collect(),
                )))
            }
            "fatal" | "error" => Err(args
                .iter()
                .map(Value::to_text)
                .collect::<Vec<_>>()
                .join(" ")),
            "message" | "warning" => {
                let text = args
                    .iter()
                    .map(Value::to_text)
                    .collect::<Vec<_>>()
                    .join(" ");
                if func == "warning" {
                    self.warnings.push(Diagnostic::warning(
                        Some((*self.here).clone()),
                        "xacro.warning",
                        text,
                    ));
                }
                Ok(Value::str(""))
            }
            _ => Err(format!("xacro.{func} is not supported")),
        }
    }
}

/// A property's value after evaluation: text that reads as a number or bool becomes one.
fn typed(v: Value) -> Value {
    match v {
        Value::Str(s) => literal(&s),
        other => other,
    }
}

/// Python xacro's truth of a condition: `true`/`True`/`1`/`1.0`, `false`/`False`/`0`, or a typed value.
fn condition(v: &Value) -> Option<bool> {
    match v {
        Value::Str(s) => match &**s {
            "true" | "True" => Some(true),
            "false" | "False" => Some(false),
            other => super::value::parse_py_int(other).map(|i| i != 0),
        },
        Value::Bool(b) => Some(*b),
        Value::Int(i) => Some(*i != 0),
        Value::Float(f) => Some(*f != 0.0),
        other => Some(other.truthy()),
    }
}

fn is_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    chars.next().is_some_and(|c| c.is_alphabetic() || c == '_')
        && chars.all(|c| c.is_alphanumeric() || c == '_')
        && !matches!(
            name,
            "and"
                | "or"
                | "not"
                | "if"
                | "else"
                | "in"
                | "is"
                | "for"
                | "lambda"
                | "None"
                | "True"
                | "False"
        )
}

struct ScopeEnv<'a> {
    x: &'a mut Expander,
    scope: Rc<Scope>,
}

impl Env for ScopeEnv<'_> {
    fn lookup(&mut self, name: &str) -> std::result::Result<Option<Value>, String> {
        let scope = self.scope.clone();
        self.x.lookup_slot(&scope, name)
    }
    fn lookup_in(
        &mut self,
        ns: &Rc<Scope>,
        name: &str,
    ) -> std::result::Result<Option<Value>, String> {
        self.x.lookup_slot(ns, name)
    }
    fn call_xacro(&mut self, func: &str, args: &[Value]) -> std::result::Result<Value, String> {
        self.x.xacro_function(func, args)
    }
}

/// `$(eval ...)`: names are xacro arguments (as text), then properties.
struct ArgEnv<'a> {
    x: &'a mut Expander,
    scope: Rc<Scope>,
}

impl Env for ArgEnv<'_> {
    fn lookup(&mut self, name: &str) -> std::result::Result<Option<Value>, String> {
        if let Some(v) = self.x.args.get(name) {
            return Ok(Some(Value::str(v)));
        }
        if name == "arg" {
            return Ok(Some(Value::Func("xacro.arg")));
        }
        let scope = self.scope.clone();
        self.x.lookup_slot(&scope, name)
    }
    fn lookup_in(
        &mut self,
        ns: &Rc<Scope>,
        name: &str,
    ) -> std::result::Result<Option<Value>, String> {
        self.x.lookup_slot(ns, name)
    }
    fn call_xacro(&mut self, func: &str, args: &[Value]) -> std::result::Result<Value, String> {
        self.x.xacro_function(func, args)
    }
}

/// The unit tags of YAML files see only the built-ins.
struct NoProps;

impl Env for NoProps {
    fn lookup(&mut self, _: &str) -> std::result::Result<Option<Value>, String> {
        Ok(None)
    }
    fn lookup_in(&mut self, _: &Rc<Scope>, _: &str) -> std::result::Result<Option<Value>, String> {
        Ok(None)
    }
    fn call_xacro(&mut self, func: &str, _: &[Value]) -> std::result::Result<Value, String> {
        Err(format!("xacro.{func} is not available here"))
    }
}
