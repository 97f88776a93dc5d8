//! The MJCF files of one model (the main file and its includes) read into
//! one owned element tree; every element and attribute keeps its file and
//! byte offset, so any later check can say `file:line:column` and through
//! which `<include>`s the file was reached.

use crate::diagnostic::Diagnostic;
use crate::error::{Error, Location, Result};
use std::path::{Path, PathBuf};

/// Elements nested deeper than this are refused before roxmltree (which
/// recurses) parses them.
const MAX_DEPTH: usize = 128;

/// A place: file index into [`Files`] and byte offset in that file.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct At {
    pub file: usize,
    pub offset: usize,
}

/// One attribute: name, value, where its value starts.
#[derive(Clone, Debug)]
pub(super) struct Attr {
    pub name: String,
    pub value: String,
    pub at: At,
}

/// One element with `<include>`s already replaced by the included file's
/// top-level children.
#[derive(Clone, Debug)]
pub(super) struct El {
    pub name: String,
    pub attrs: Vec<Attr>,
    pub children: Vec<El>,
    pub at: At,
}

impl El {
    /// The attribute `name`, if present.
    pub fn attr(&self, name: &str) -> Option<&Attr> {
        self.attrs.iter().find(|a| a.name == name)
    }
    /// The child elements called `name`.
    pub fn children_named<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a El> + 'a {
        self.children.iter().filter(move |c| c.name == name)
    }
}

/// One loaded file: its name as given, its text, and the `<include>` it came from.
struct File {
    name: String,
    text: String,
    included_from: Option<At>,
}

/// All files of the model, and the warnings collected while reading it.
pub(super) struct Files {
    files: Vec<File>,
    /// The warnings, each at its element.
    pub warnings: Vec<Diagnostic>,
    /// In check mode, every error found so far (reading goes on past an
    /// element with an error, leaving it out).
    pub checking: Option<std::cell::RefCell<Vec<Error>>>,
}

impl Files {
    /// The location of `at`, without the include chain.
    pub fn location(&self, at: At) -> Location {
        let f = &self.files[at.file];
        let file = if f.name.is_empty() {
            None
        } else {
            Some(f.name.as_str())
        };
        Location::from_offset(file, &f.text, at.offset)
    }

    /// ` (included from a.xml:3:5, ...)` for a file reached by `<include>`.
    fn chain(&self, file: usize) -> String {
        let mut parts = Vec::new();
        let mut f = file;
        while let Some(from) = self.files[f].included_from {
            parts.push(self.location(from).to_string());
            f = from.file;
        }
        if parts.is_empty() {
            String::new()
        } else {
            format!(" (included from {})", parts.join(", then "))
        }
    }

    /// A located error at `at`.
    pub fn error(&self, at: At, message: impl Into<String>) -> Error {
        Error::Parse {
            location: self.location(at),
            message: one_line(&format!("{}{}", message.into(), self.chain(at.file))),
        }
    }

    /// Reports `e`: in check mode it is collected and `Ok` lets the caller
    /// go on without the element at fault; when loading, it is the error.
    pub fn report(&self, e: Error) -> Result<()> {
        match &self.checking {
            Some(c) => {
                c.borrow_mut().push(e);
                Ok(())
            }
            None => Err(e),
        }
    }

    /// Records a located warning.
    pub fn warn(&mut self, at: At, message: impl std::fmt::Display) {
        let message = one_line(&format!("{message}{}", self.chain(at.file)));
        let subject = crate::frontend::xml::element_at(&self.files[at.file].text, at.offset);
        self.warnings.push(Diagnostic::warning(
            Some(self.location(at)),
            subject,
            message,
        ));
    }

    /// The directory of the main file (meshdir and includes are relative to it).
    pub fn main_dir(&self) -> PathBuf {
        dir_of(&self.files[0].name)
    }
}

fn dir_of(name: &str) -> PathBuf {
    Path::new(name)
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_default()
}

fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Reads the main file's text (named `name`, empty for a string) and every
/// file it includes into one tree; returns the `<mujoco>` root.
pub(super) fn read(text: &str, name: &str) -> Result<(Files, El)> {
    let mut files = Files {
        files: vec![File {
            name: name.to_string(),
            text: text.to_string(),
            included_from: None,
        }],
        warnings: Vec::new(),
        checking: None,
    };
    let root = parse_file(&mut files, 0)?;
    if root.name != "mujoco" {
        return Err(files.error(
            root.at,
            format!(
                "the root element is <{}>, an MJCF file has <mujoco>",
                root.name
            ),
        ));
    }
    Ok((files, root))
}

/// Parses file `index` into an owned tree, expanding its includes.
fn parse_file(files: &mut Files, index: usize) -> Result<El> {
    let text = files.files[index].text.clone();
    if let Some(offset) = crate::frontend::xml::too_deep(&text, MAX_DEPTH) {
        return Err(files.error(
            At {
                file: index,
                offset,
            },
            format!("elements nested more than {MAX_DEPTH} deep"),
        ));
    }
    let options = roxmltree::ParsingOptions {
        allow_dtd: false,
        ..Default::default()
    };
    let doc = match roxmltree::Document::parse_with_options(&text, options) {
        Ok(d) => d,
        Err(e) => {
            let pos = e.pos();
            let message = e.to_string().replace(&format!(" at {pos}"), "");
            let offset = match e {
                // Reported at the root's start; the end of the text is where it is missing.
                roxmltree::Error::UnexpectedEndOfStream | roxmltree::Error::UnclosedRootNode => {
                    text.len()
                }
                _ => offset_of(&text, pos.row as usize, pos.col as usize),
            };
            return Err(files.error(
                At {
                    file: index,
                    offset,
                },
                format!("not well-formed XML: {message}"),
            ));
        }
    };
    convert(files, index, doc.root_element())
}

/// Byte offset of a 1-based row and column.
fn offset_of(text: &str, row: usize, col: usize) -> usize {
    let mut line_start = 0;
    for _ in 1..row {
        match text[line_start..].find('\n') {
            Some(i) => line_start += i + 1,
            None => return text.len(),
        }
    }
    text[line_start..]
        .char_indices()
        .nth(col.saturating_sub(1))
        .map(|(i, _)| line_start + i)
        .unwrap_or(text.len())
}

fn convert(files: &mut Files, file: usize, node: roxmltree::Node) -> Result<El> {
    let at = |offset| At { file, offset };
    let mut el = El {
        name: node.tag_name().name().to_string(),
        attrs: node
            .attributes()
            .map(|a| Attr {
                name: a.name().to_string(),
                value: a.value().to_string(),
                at: at(a.range_value().start),
            })
            .collect(),
        children: Vec::new(),
        at: at(node.range().start),
    };
    for c in node.children().filter(|c| c.is_element()) {
        if c.tag_name().name() == "include" {
            el.children.extend(include(files, file, c)?);
        } else {
            el.children.push(convert(files, file, c)?);
        }
    }
    Ok(el)
}

/// The top-level children of the file an `<include file>` names, resolved
/// as MuJoCo does: relative to the main file's directory, also for an include
/// inside an included file; a file that includes itself (directly or through
/// others) is an error.
fn include(files: &mut Files, file: usize, node: roxmltree::Node) -> Result<Vec<El>> {
    let here = At {
        file,
        offset: node.range().start,
    };
    let Some(name) = node.attribute("file") else {
        return Err(files.error(here, "<include> has no 'file' attribute"));
    };
    let path = files.main_dir().join(name);
    let path_name = path.to_string_lossy().into_owned();
    // The include chain of `here`, and the file about to be included on it?
    let canonical = std::fs::canonicalize(&path).ok();
    let mut f = Some(file);
    while let Some(i) = f {
        let same = match (&canonical, std::fs::canonicalize(&files.files[i].name).ok()) {
            (Some(a), Some(b)) => *a == b,
            _ => files.files[i].name == path_name,
        };
        if same {
            return Err(files.error(
                here,
                format!(
                    "include cycle: '{name}' is already being read higher up this include chain"
                ),
            ));
        }
        f = files.files[i].included_from.map(|a| a.file);
    }
    // Through the one bounded reader (regular files and FIFOs, size limit).
    let bytes = crate::input::read_bytes(&path.to_string_lossy())
        .map_err(|e| files.error(here, format!("<include file=\"{name}\">: {e}")))?;
    let text = String::from_utf8(bytes).map_err(|_| {
        files.error(
            here,
            format!("<include file=\"{name}\">: {path_name} is not UTF-8"),
        )
    })?;
    files.files.push(File {
        name: path_name,
        text,
        included_from: Some(here),
    });
    let index = files.files.len() - 1;
    let root = parse_file(files, index)?;
    if root.name != "mujoco" {
        return Err(files.error(
            root.at,
            format!(
                "an included file's root element must be <mujoco>, not <{}>",
                root.name
            ),
        ));
    }
    Ok(root.children)
}
