//! The XML tree that xacro rewrites: read with roxmltree (keeping each
//! element's file, line and column) and written back as text.

use crate::error::{Error, Location, Result};
use std::fmt::Write as _;
use std::rc::Rc;

/// An element, its attributes in order (qualified names, `xacro:if`), its
/// children and where it was written.
#[derive(Clone, Debug)]
pub(crate) struct Elem {
    pub name: String,
    pub attrs: Vec<(String, String)>,
    pub children: Vec<Node>,
    pub at: Rc<Location>,
}

impl Elem {
    pub fn attr(&self, name: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_str())
    }
}

/// A node of the tree.
#[derive(Clone, Debug)]
pub(crate) enum Node {
    Elem(Elem),
    Text(String),
    Comment(String),
}

/// Byte offsets of line starts, for locations in linear time.
pub(crate) struct Lines {
    starts: Vec<usize>,
}

impl Lines {
    pub fn new(text: &str) -> Lines {
        Lines {
            starts: std::iter::once(0)
                .chain(text.match_indices('\n').map(|(i, _)| i + 1))
                .collect(),
        }
    }
    pub fn location(&self, file: &str, text: &str, offset: usize) -> Location {
        let line = self.starts.partition_point(|&s| s <= offset).max(1);
        let start = self.starts[line - 1];
        let column = text
            .get(start..offset)
            .map(|s| s.chars().count())
            .unwrap_or(0)
            + 1;
        Location {
            file: Some(file.to_string()),
            line,
            column,
        }
    }
}

/// Parses `text` (file `file`) into its root element.
pub(crate) fn parse(text: &str, file: &str) -> Result<Elem> {
    // roxmltree, `convert` and the expansion all recurse once per level: the
    // XML readers' linear pre-scan refuses a deeper document before any of them.
    let max = super::expand::MAX_ELEMENT_NESTING;
    if let Some(at) = crate::frontend::xml::too_deep(text, max) {
        return Err(Error::Parse {
            location: Location::from_offset(Some(file), text, at),
            message: format!("elements nested more than {max} deep"),
        });
    }
    let doc = roxmltree::Document::parse(text).map_err(|e| {
        let p = e.pos();
        Error::Parse {
            location: Location {
                file: Some(file.to_string()),
                line: p.row as usize,
                column: p.col as usize,
            },
            message: format!("not well-formed XML: {e}"),
        }
    })?;
    let lines = Lines::new(text);
    Ok(convert(doc.root_element(), None, file, text, &lines))
}

fn qualified(prefix: Option<&str>, local: &str) -> String {
    match prefix {
        Some(p) if !p.is_empty() => format!("{p}:{local}"),
        _ => local.to_string(),
    }
}

fn convert(
    node: roxmltree::Node,
    parent: Option<roxmltree::Node>,
    file: &str,
    text: &str,
    lines: &Lines,
) -> Elem {
    let tag = node.tag_name();
    let prefix = tag.namespace().and_then(|ns| node.lookup_prefix(ns));
    let mut attrs = Vec::new();
    // Namespace declarations made on this element (not inherited).
    for ns in node.namespaces() {
        let inherited = parent.is_some_and(|p| {
            p.namespaces()
                .any(|q| q.name() == ns.name() && q.uri() == ns.uri())
        });
        if !inherited {
            let name = match ns.name() {
                Some(n) => format!("xmlns:{n}"),
                None => "xmlns".to_string(),
            };
            attrs.push((name, ns.uri().to_string()));
        }
    }
    for a in node.attributes() {
        let p = a.namespace().and_then(|ns| node.lookup_prefix(ns));
        attrs.push((qualified(p, a.name()), a.value().to_string()));
    }
    let at = Rc::new(lines.location(file, text, node.range().start));
    let mut children = Vec::new();
    for c in node.children() {
        if c.is_element() {
            children.push(Node::Elem(convert(c, Some(node), file, text, lines)));
        } else if c.is_text() {
            children.push(Node::Text(c.text().unwrap_or("").to_string()));
        } else if c.is_comment() {
            children.push(Node::Comment(c.text().unwrap_or("").to_string()));
        }
    }
    Elem {
        name: qualified(prefix, tag.name()),
        attrs,
        children,
        at,
    }
}

fn escape(s: &str, attr: bool) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' if attr => out.push_str("&quot;"),
            '\n' if attr => out.push_str("&#10;"),
            '\t' if attr => out.push_str("&#9;"),
            '\r' => out.push_str("&#13;"),
            c => out.push(c),
        }
    }
    out
}

/// Writes `root` as an indented XML document; `origins` gets, for each
/// element, its byte offset in the output and where it came from.
pub(crate) fn write(root: &Elem, banner: &str, origins: &mut Vec<(usize, Rc<Location>)>) -> String {
    let mut out = String::from("<?xml version=\"1.0\" ?>\n");
    let _ = writeln!(out, "<!-- {} -->", banner.replace("--", "- -"));
    write_elem(root, 0, &mut out, origins);
    out
}

fn write_elem(e: &Elem, depth: usize, out: &mut String, origins: &mut Vec<(usize, Rc<Location>)>) {
    let indent = "  ".repeat(depth);
    out.push_str(&indent);
    origins.push((out.len(), e.at.clone()));
    let _ = write!(out, "<{}", e.name);
    for (n, v) in &e.attrs {
        let _ = write!(out, " {n}=\"{}\"", escape(v, true));
    }
    let has_text = e
        .children
        .iter()
        .any(|c| matches!(c, Node::Text(t) if !t.trim().is_empty()));
    let visible: Vec<&Node> = e
        .children
        .iter()
        .filter(|c| !matches!(c, Node::Text(t) if t.trim().is_empty()))
        .collect();
    if visible.is_empty() {
        out.push_str("/>\n");
        return;
    }
    if has_text {
        // Mixed content: write it as it is, on one line.
        out.push('>');
        for c in &e.children {
            match c {
                Node::Text(t) => out.push_str(&escape(t, false)),
                Node::Comment(t) => {
                    let _ = write!(out, "<!--{t}-->");
                }
                Node::Elem(child) => {
                    let mut inner = String::new();
                    let base = out.len();
                    let mut sub = Vec::new();
                    write_elem(child, 0, &mut inner, &mut sub);
                    origins.extend(sub.into_iter().map(|(o, l)| (o + base, l)));
                    out.push_str(inner.trim_end());
                }
            }
        }
        let _ = writeln!(out, "</{}>", e.name);
        return;
    }
    out.push_str(">\n");
    for c in visible {
        match c {
            Node::Elem(child) => write_elem(child, depth + 1, out, origins),
            Node::Comment(t) => {
                let _ = writeln!(out, "{indent}  <!--{t}-->");
            }
            Node::Text(_) => {}
        }
    }
    let _ = writeln!(out, "{indent}</{}>", e.name);
}
