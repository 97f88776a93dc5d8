//! `<default>` classes, as MuJoCo resolves them: the top-level `<default>` is
//! class `main`; a nested `<default class="C">` starts from a copy of its
//! parent's values and overrides what it sets (attribute by attribute, per
//! element kind). An element takes the class named by its own `class`, else
//! the `childclass` of the innermost enclosing body or frame that has one,
//! else `main`; then its own attributes override the class's.

use super::source::{At, Attr, El, Files};
use crate::error::Result;
use std::collections::HashMap;

/// Element kinds whose defaults matter here.
const KINDS: [&str; 4] = ["joint", "geom", "site", "camera"];

/// Every class's resolved attributes per element kind.
#[derive(Debug, Default)]
pub(super) struct Classes {
    classes: HashMap<String, HashMap<String, Vec<Attr>>>,
}

impl Classes {
    /// The attributes class `class` gives elements of `kind`; an unknown class is an error at `at`.
    pub fn get(&self, files: &Files, class: &str, kind: &str, at: At) -> Result<&[Attr]> {
        match self.classes.get(class) {
            Some(k) => Ok(k.get(kind).map(Vec::as_slice).unwrap_or(&[])),
            None => Err(files.error(at, format!("unknown default class '{class}'"))),
        }
    }

    /// Whether `class` exists.
    pub fn has(&self, class: &str) -> bool {
        self.classes.contains_key(class)
    }
}

/// Reads every top-level `<default>` of the root.
pub(super) fn read(files: &Files, root: &El) -> Result<Classes> {
    let mut out = Classes::default();
    out.classes.insert("main".into(), HashMap::new());
    let mut first_at: HashMap<String, At> = HashMap::new();
    for d in root.children_named("default") {
        let name = d
            .attr("class")
            .map(|a| a.value.clone())
            .unwrap_or_else(|| "main".into());
        read_class(
            files,
            d,
            &name,
            &HashMap::new(),
            &mut out,
            &mut first_at,
            true,
        )?;
    }
    Ok(out)
}

fn read_class(
    files: &Files,
    d: &El,
    name: &str,
    parent: &HashMap<String, Vec<Attr>>,
    out: &mut Classes,
    first_at: &mut HashMap<String, At>,
    top: bool,
) -> Result<()> {
    if let Some(at) = first_at.get(name) {
        // In check mode the duplicate is reported and skipped.
        return files.report(files.error(
            d.at,
            format!(
                "duplicate default class '{name}' (first defined at {})",
                files.location(*at)
            ),
        ));
    }
    first_at.insert(name.to_string(), d.at);
    let mut values = if top && name == "main" {
        out.classes.get("main").cloned().unwrap_or_default()
    } else {
        parent.clone()
    };
    for c in &d.children {
        if KINDS.contains(&c.name.as_str()) {
            let list = values.entry(c.name.clone()).or_default();
            for a in &c.attrs {
                if let Some(old) = list.iter_mut().find(|o| o.name == a.name) {
                    *old = a.clone();
                } else {
                    list.push(a.clone());
                }
            }
        }
    }
    out.classes.insert(name.to_string(), values.clone());
    for c in d.children_named("default") {
        let Some(cn) = c.attr("class") else {
            // In check mode the class-less default is reported and skipped.
            files.report(files.error(c.at, "a nested <default> needs a 'class' attribute"))?;
            continue;
        };
        read_class(files, c, &cn.value, &values, out, first_at, false)?;
    }
    Ok(())
}

/// The attributes an element has after its class: the class's, overridden by its own.
pub(super) fn merged(class: &[Attr], own: &[Attr]) -> Vec<Attr> {
    let mut out: Vec<Attr> = class
        .iter()
        .filter(|a| !own.iter().any(|o| o.name == a.name))
        .cloned()
        .collect();
    out.extend(own.iter().cloned());
    out
}
