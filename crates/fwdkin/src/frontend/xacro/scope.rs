//! Property tables: a scope per macro call and per include namespace, each
//! with its parent, and properties evaluated lazily on first use (as Python
//! xacro does, so a property may refer to one defined after it).

use super::value::Value;
use super::xml::Elem;
use crate::error::Location;
use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;

/// A property slot.
#[derive(Clone, Debug)]
pub(crate) enum Slot {
    /// Text to evaluate on first use, and where it was defined.
    Lazy(String, Rc<Location>),
    /// Being evaluated now: a second use is a circular definition.
    Evaluating,
    /// The value.
    Value(Value),
}

/// One table of properties.
#[derive(Debug, Default)]
pub(crate) struct Scope {
    pub parent: Option<Rc<Scope>>,
    /// An include namespace (`ns="..."`), skipped by `scope="parent"` from a macro.
    pub is_namespace: bool,
    pub vars: RefCell<HashMap<String, Slot>>,
}

impl Scope {
    pub fn child(parent: &Rc<Scope>, is_namespace: bool) -> Rc<Scope> {
        Rc::new(Scope {
            parent: Some(parent.clone()),
            is_namespace,
            vars: RefCell::default(),
        })
    }

    /// The innermost table that holds `name`.
    pub fn holder(self: &Rc<Self>, name: &str) -> Option<Rc<Scope>> {
        let mut s = Some(self.clone());
        while let Some(scope) = s {
            if scope.vars.borrow().contains_key(name) {
                return Some(scope);
            }
            s = scope.parent.clone();
        }
        None
    }

    /// The outermost table (the file's global properties).
    pub fn top(self: &Rc<Self>) -> Rc<Scope> {
        let mut s = self.clone();
        while let Some(p) = s.parent.clone() {
            s = p;
        }
        s
    }

    pub fn set(&self, name: &str, slot: Slot) {
        self.vars.borrow_mut().insert(name.to_string(), slot);
    }

    /// Every name visible from here (for did-you-mean hints).
    pub fn names(self: &Rc<Self>) -> Vec<String> {
        let mut out = Vec::new();
        let mut s = Some(self.clone());
        while let Some(scope) = s {
            out.extend(
                scope
                    .vars
                    .borrow()
                    .keys()
                    .filter(|k| !k.starts_with('*'))
                    .cloned(),
            );
            s = scope.parent.clone();
        }
        out
    }
}

/// A macro definition.
#[derive(Debug)]
pub(crate) struct Macro {
    pub name: String,
    pub params: Vec<Param>,
    pub body: Rc<Elem>,
}

/// A macro parameter: `name`, `name:=default`, `name:=^`, `name:=^|default`, `*block`, `**block`.
#[derive(Clone, Debug)]
pub(crate) struct Param {
    pub name: String,
    /// `^`: take the caller's property of the same name.
    pub forward: bool,
    pub default: Option<String>,
}

/// An include namespace: its macros and its properties.
pub(crate) type Namespace = (Rc<Macros>, Rc<Scope>);

/// A table of macros, with the include namespaces defined in it.
#[derive(Debug, Default)]
pub(crate) struct Macros {
    pub parent: Option<Rc<Macros>>,
    pub defs: RefCell<HashMap<String, Rc<Macro>>>,
    pub namespaces: RefCell<HashMap<String, Namespace>>,
}

impl Macros {
    pub fn child(parent: &Rc<Macros>) -> Rc<Macros> {
        Rc::new(Macros {
            parent: Some(parent.clone()),
            ..Default::default()
        })
    }

    pub fn get(self: &Rc<Self>, name: &str) -> Option<Rc<Macro>> {
        let mut s = Some(self.clone());
        while let Some(m) = s {
            if let Some(found) = m.defs.borrow().get(name) {
                return Some(found.clone());
            }
            s = m.parent.clone();
        }
        None
    }

    pub fn namespace(self: &Rc<Self>, name: &str) -> Option<Namespace> {
        let mut s = Some(self.clone());
        while let Some(m) = s {
            if let Some(found) = m.namespaces.borrow().get(name) {
                return Some(found.clone());
            }
            s = m.parent.clone();
        }
        None
    }

    /// Every macro name visible from here (for did-you-mean hints).
    pub fn names(self: &Rc<Self>) -> Vec<String> {
        let mut out = Vec::new();
        let mut s = Some(self.clone());
        while let Some(m) = s {
            out.extend(m.defs.borrow().keys().cloned());
            for (ns, (inner, _)) in m.namespaces.borrow().iter() {
                out.extend(inner.defs.borrow().keys().map(|k| format!("{ns}.{k}")));
            }
            s = m.parent.clone();
        }
        out
    }
}

/// Parses a macro's `params` text: `prefix parent *origin x:=1 y:=^ z:=^|2 s:='a b' t:=${...}`.
pub(crate) fn parse_params(text: &str) -> Result<Vec<Param>, String> {
    let mut out = Vec::new();
    let mut rest = text.trim_start();
    while !rest.is_empty() {
        let end = rest
            .find(|c: char| c.is_whitespace() || c == ':' || c == '=')
            .unwrap_or(rest.len());
        let name = &rest[..end];
        rest = &rest[end..];
        let after_ws = rest.trim_start();
        let assign = if let Some(r) = after_ws.strip_prefix(":=") {
            Some(r)
        } else {
            after_ws.strip_prefix('=')
        };
        if name.is_empty() {
            return Err(format!("malformed macro parameters '{text}'"));
        }
        let Some(value_start) = assign else {
            out.push(Param {
                name: name.to_string(),
                forward: false,
                default: None,
            });
            rest = after_ws;
            continue;
        };
        let mut v = value_start.trim_start();
        let mut forward = false;
        if let Some(r) = v.strip_prefix('^') {
            forward = true;
            v = r.strip_prefix('|').unwrap_or(r);
        }
        // The default runs to the next whitespace outside quotes, ${} and $().
        let bytes = v.as_bytes();
        let mut i = 0;
        while i < bytes.len() && !bytes[i].is_ascii_whitespace() {
            match bytes[i] {
                q @ (b'\'' | b'"') => {
                    i += 1;
                    while i < bytes.len() && bytes[i] != q {
                        i += 1;
                    }
                    i += 1;
                }
                b'$' if matches!(bytes.get(i + 1), Some(b'{') | Some(b'(')) => {
                    let close = if bytes[i + 1] == b'{' { b'}' } else { b')' };
                    while i < bytes.len() && bytes[i] != close {
                        i += 1;
                    }
                    i += 1;
                }
                _ => i += 1,
            }
        }
        let i = i.min(v.len());
        let default = &v[..i];
        out.push(Param {
            name: name.to_string(),
            forward,
            default: (!default.is_empty()).then(|| default.to_string()),
        });
        rest = v[i..].trim_start();
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn macro_params_with_defaults_blocks_and_forwarding() {
        let p =
            parse_params("prefix *origin **body x:=1 y:=^ z:=^|2.5 s:='a b' t:=${a + 1}").unwrap();
        let names: Vec<&str> = p.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(
            names,
            ["prefix", "*origin", "**body", "x", "y", "z", "s", "t"]
        );
        assert_eq!(p[3].default.as_deref(), Some("1"));
        assert!(p[4].forward && p[4].default.is_none());
        assert!(p[5].forward && p[5].default.as_deref() == Some("2.5"));
        assert_eq!(p[6].default.as_deref(), Some("'a b'"));
        assert_eq!(p[7].default.as_deref(), Some("${a + 1}"));
    }
}
