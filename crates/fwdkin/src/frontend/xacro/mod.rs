//! xacro, ROS's XML macro language, expanded into URDF here — no ROS or
//! Python needed.
//!
//! The expansion follows Python xacro 2 (`xacro` on PyPI) in its in-order
//! mode, and its output equals that program's after canonicalisation (same
//! elements, attributes and values; the tests compare real packages). What
//! is read:
//! - `<xacro:property name value|default [scope="parent|global"]
//!   [lazy_eval]>` — values are evaluated on first use, so a property may
//!   use one defined later; block properties (children, no `value`) are
//!   inserted with `<xacro:insert_block>`; `remove="true"`.
//! - `${...}` expressions: a safe subset of Python ([`expr`] module docs):
//!   arithmetic, comparisons, `and`/`or`/`not`, `x if c else y`, `pi`,
//!   `radians()`, `degrees()`, the `math` functions, strings, lists, dict
//!   and YAML indexing (`cfg['a']`, `cfg.a`), `xacro.load_yaml(file)` /
//!   `load_yaml(file)` (the YAML subset of [`yaml`]). Nothing is executed.
//!   A text that is one `${...}` alone keeps its type; otherwise the parts are
//!   joined as Python's `str()` writes them (`0.5`, `1e-05`, `True`).
//! - `$(arg NAME)` (from `--xacro-arg NAME:=VALUE`, else `<xacro:arg name
//!   default>`), `$(find PKG)` (through [`crate::package::PackageResolver`]),
//!   `$(env VAR)`, `$(optenv VAR default)`, `$(dirname)`, `$(eval expr)`,
//!   `$(cwd)`; `$${` and `$$(` write a literal `${` and `$(`.
//! - `<xacro:macro name params>` with `p:=default`, `p:=^` / `p:=^|default`
//!   (the caller's property), `*block` and `**block` parameters,
//!   `<xacro:insert_block name>`, calls `<xacro:NAME .../>` and
//!   `<xacro:call macro="..."/>`, nested and recursive macros (at most
//!   [`MAX_MACRO_DEPTH`] deep), scoping as in Python xacro (a call sees the
//!   caller's properties; properties set in a macro stay in it).
//! - `<xacro:if value>` / `<xacro:unless value>` (`true`, `1`, `false`, `0`
//!   or a typed value), `<xacro:include filename [ns] [optional]>` relative
//!   to the including file (namespaced macros and properties as
//!   `ns.name`), `<xacro:element xacro:name>`, `<xacro:attribute name
//!   value>`.
//!
//! Not supported (a located error says so): glob patterns in includes,
//! `$(anon)`, `%` string formatting, lambdas and comprehensions, YAML
//! anchors and block scalars. Every error names the xacro file, line and
//! column, then the macro-call and include stack (`...; in macro 'arm'
//! called at robot.urdf.xacro:12:3; included from robot.urdf.xacro:4:3`).
//! An error the URDF reader finds in the expanded text is reported at the
//! xacro element it came from.
//!
//! ```
//! let dir = std::env::temp_dir().join("fwdkin-doc-xacro");
//! std::fs::create_dir_all(&dir).unwrap();
//! let path = dir.join("arm.urdf.xacro");
//! std::fs::write(&path, r#"<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
//!   <xacro:property name="l" value="0.5"/>
//!   <xacro:macro name="seg" params="n parent">
//!     <link name="l${n}"/>
//!     <joint name="j${n}" type="continuous">
//!       <parent link="${parent}"/> <child link="l${n}"/>
//!       <origin xyz="0 0 ${l * n}"/> <axis xyz="0 0 1"/>
//!     </joint>
//!   </xacro:macro>
//!   <link name="base"/>
//!   <xacro:seg n="1" parent="base"/>
//! </robot>"#).unwrap();
//! let model = fwdkin::load(path.to_str().unwrap()).unwrap();
//! let p = model.frame_pose(&[0.0], "l1").unwrap();
//! assert_eq!(p.translation, [0.0, 0.0, 0.5]);
//! ```

mod expand;
pub mod expr;
mod scope;
mod suggest;
mod value;
mod xml;
pub mod yaml;

pub use expand::{MAX_ELEMENTS, MAX_ELEMENT_NESTING, MAX_INCLUDE_DEPTH, MAX_MACRO_DEPTH};
pub use expr::{MAX_EXPR_DEPTH, MAX_VALUE_LEN};
pub use suggest::suggest;

use crate::diagnostic::Diagnostic;
use crate::error::{Error, Location, Result};
use crate::{LoadOptions, Model};
use std::path::{Path, PathBuf};
use std::rc::Rc;

/// A xacro file expanded into URDF text.
#[derive(Clone, Debug)]
pub struct Expansion {
    /// The URDF text.
    pub urdf: String,
    /// Every file read: the entry point, its includes and YAML files.
    pub files: Vec<PathBuf>,
    /// Warnings of the expansion (`xacro.warning(...)`, a property without
    /// a parent scope), at their xacro elements.
    pub warnings: Vec<Diagnostic>,
    /// For each element of `urdf`: its byte offset there and its xacro source.
    origins: Vec<(usize, Rc<Location>)>,
}

impl Expansion {
    /// The xacro source of the element at (or before) `line:column` of the expanded text.
    pub fn source_of(&self, line: usize, column: usize) -> Option<Location> {
        let mut offset = 0;
        for (i, l) in self.urdf.split_inclusive('\n').enumerate() {
            if i + 1 == line {
                offset += l
                    .char_indices()
                    .nth(column.saturating_sub(1))
                    .map_or(l.len(), |(b, _)| b);
                break;
            }
            offset += l.len();
        }
        let i = self.origins.partition_point(|(o, _)| *o <= offset);
        i.checked_sub(1).map(|i| (*self.origins[i].1).clone())
    }

    /// A diagnostic of the expanded text (named `name`) at the xacro
    /// source's location, its message naming the expansion.
    pub fn map_diagnostic(&self, name: &str, d: &Diagnostic) -> Diagnostic {
        let Some(l) = d
            .location
            .as_ref()
            .filter(|l| l.file.as_deref() == Some(name))
        else {
            return d.clone();
        };
        match self.source_of(l.line, l.column) {
            Some(src) => Diagnostic {
                location: Some(src),
                message: format!("{} (in the URDF expanded from {name})", d.message),
                ..d.clone()
            },
            None => d.clone(),
        }
    }
}

/// Expands the xacro file `path` into URDF text.
pub fn expand_file(path: &str, options: &LoadOptions) -> Result<Expansion> {
    let text = crate::read_text(path)?;
    expand_str(&text, path, options)
}

/// Expands xacro `text`, read from `path` (relative includes, `$(dirname)`
/// and `$(find)` start from its folder).
pub fn expand_str(text: &str, path: &str, options: &LoadOptions) -> Result<Expansion> {
    let mut x = expand::Expander::new(options);
    let root = x.expand_document(Path::new(path), text)?;
    let mut origins = Vec::new();
    let banner = format!(
        "This file was generated by fwdkin from {} — edit that file, not this one.",
        path.replace("--", "- -")
    );
    let urdf = xml::write(&root, &banner, &mut origins);
    Ok(Expansion {
        urdf,
        files: x.read,
        warnings: x.warnings,
        origins,
    })
}

/// Loads a xacro file (expanded into URDF); the model's
/// [`Model::diagnostics`] are the warnings of the expansion and of the URDF
/// reader. A problem in the expanded URDF is reported at the xacro element
/// that made it.
pub fn load_file_with_options(path: &str, options: &LoadOptions) -> Result<Model> {
    let expansion = expand_file(path, options)?;
    load_expansion(&expansion, path)
}

/// Reads an expansion's URDF, with locations mapped back to the xacro source.
pub fn load_expansion(expansion: &Expansion, path: &str) -> Result<Model> {
    let name = format!("{path} (expanded)");
    match crate::frontend::urdf::load_expanded_str(&expansion.urdf, Some(&name)) {
        Ok(model) => {
            let mut warnings = expansion.warnings.clone();
            warnings.extend(
                model
                    .diagnostics()
                    .iter()
                    .map(|d| expansion.map_diagnostic(&name, d)),
            );
            Ok(model.with_diagnostics(warnings))
        }
        Err(Error::Parse { location, message }) => {
            let location = expansion
                .source_of(location.line, location.column)
                .unwrap_or(location);
            Err(Error::Parse {
                location,
                message: format!("{message} (in the URDF expanded from {path})"),
            })
        }
        Err(Error::Model {
            location: Some(location),
            error,
        }) => Err(Error::Model {
            location: expansion
                .source_of(location.line, location.column)
                .or(Some(location)),
            error: Box::new(error.noted(format!(" (in the URDF expanded from {path})"))),
        }),
        Err(other) => Err(other),
    }
}

/// Every problem of a xacro file for `fwdkin check`: an expansion error, or
/// every problem of the expanded URDF at the xacro element that made it.
pub fn check_file(path: &str, options: &LoadOptions) -> Vec<crate::frontend::urdf::check::Problem> {
    use crate::frontend::urdf::check::{check_expanded_str, Problem};
    let expansion = match expand_file(path, options) {
        Ok(x) => x,
        Err(e) => return vec![Problem::from_error(e)],
    };
    let name = format!("{path} (expanded)");
    let mut problems: Vec<Problem> = expansion
        .warnings
        .iter()
        .map(Problem::from_diagnostic)
        .collect();
    for mut p in check_expanded_str(&expansion.urdf, Some(&name)) {
        if let Some(l) = &p.location {
            if l.file.as_deref() == Some(name.as_str()) {
                if let Some(src) = expansion.source_of(l.line, l.column) {
                    p.location = Some(src);
                    p.message
                        .push_str(&format!(" (in the URDF expanded from {path})"));
                }
            }
        }
        problems.push(p);
    }
    problems
}
