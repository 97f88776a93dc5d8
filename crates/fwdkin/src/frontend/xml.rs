//! What the XML readers (URDF, MJCF) share: numbers in attributes, each
//! with its byte offset for located errors, and a guard against deeply
//! nested elements.
//!
//! Numbers: real files write `1e-08`, `.649`, `+0.5`, and separate numbers by
//! several spaces, tabs or newlines. A token that is not a complete decimal
//! number (`abc`, `1,0`, `0x10`) or that is not finite (`nan`, `inf`) is an
//! error; nothing is silently read as 0.
//!
//! Nesting: roxmltree 0.20 parses nested elements recursively and has no
//! depth limit, so a file of a million nested tags would overflow the stack.
//! [`too_deep`] is a linear pre-scan that finds the nesting depth first. It may
//! over-count on text that is not well-formed XML (the parser then rejects
//! that text anyway), but never under-counts an element the parser would
//! descend into: it skips exactly what the parser skips (comments, CDATA,
//! processing instructions, declarations, quoted attribute values).

/// The element whose start tag holds byte `offset` of `text` (a diagnostic's
/// subject): `<joint name="j1">`, or `<limit>` for an element without a
/// name. An attribute value cannot hold a `<`, so the tag starts at the last
/// `<` at or before `offset`. Empty when `offset` is in no tag.
pub(crate) fn element_at(text: &str, offset: usize) -> String {
    let mut end = offset.min(text.len());
    while !text.is_char_boundary(end) {
        end -= 1;
    }
    let Some(start) = text[..end + usize::from(end < text.len())].rfind('<') else {
        return String::new();
    };
    let tag = &text[start + 1..];
    let tag = &tag[..tag.find('>').unwrap_or(tag.len())];
    let name_end = tag
        .find(|c: char| c.is_whitespace() || c == '/')
        .unwrap_or(tag.len());
    let element = &tag[..name_end];
    if element.is_empty() || !element.chars().next().is_some_and(char::is_alphabetic) {
        return String::new();
    }
    let name = tag[name_end..]
        .split_once("name=")
        .and_then(|(before, rest)| {
            // `name=`, not the end of `joint_name=` or `mesh_name=`.
            if !before.is_empty() && !before.ends_with(char::is_whitespace) {
                return None;
            }
            let quote = rest.chars().next().filter(|q| *q == '"' || *q == '\'')?;
            rest[1..].split_once(quote).map(|(n, _)| n)
        });
    let subject = match name {
        Some(n) => format!("<{element} name=\"{n}\">"),
        None => format!("<{element}>"),
    };
    subject
        .chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect()
}

/// The whitespace-separated tokens of `s`, with their byte offsets in `s`.
pub(crate) fn tokens(s: &str) -> impl Iterator<Item = (usize, &str)> {
    let bytes = s.as_bytes();
    let mut i = 0;
    std::iter::from_fn(move || {
        while i < bytes.len() && bytes[i].is_ascii_whitespace() {
            i += 1;
        }
        if i >= bytes.len() {
            return None;
        }
        let start = i;
        while i < bytes.len() && !bytes[i].is_ascii_whitespace() {
            i += 1;
        }
        // Token boundaries are ASCII whitespace, so they are char boundaries.
        Some((start, &s[start..i]))
    })
}

/// One token as a finite `f64`, or why it is not one.
pub(crate) fn parse_number(token: &str) -> Result<f64, String> {
    // Rust's grammar accepts `inf`, `nan` and `infinity`; URDF values must be finite.
    match token.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(format!("'{token}' is not a finite number")),
        Err(_) => Err(format!("'{token}' is not a number")),
    }
}

/// The byte offset of the first element nested deeper than `max`, if any.
pub(crate) fn too_deep(text: &str, max: usize) -> Option<usize> {
    let b = text.as_bytes();
    let find = |from: usize, pat: &[u8]| -> usize {
        b[from.min(b.len())..]
            .windows(pat.len())
            .position(|w| w == pat)
            .map(|p| from + p + pat.len())
            .unwrap_or(b.len())
    };
    let mut depth = 0usize;
    let mut i = 0;
    while i < b.len() {
        if b[i] != b'<' {
            i += 1;
            continue;
        }
        let rest = &b[i..];
        if rest.starts_with(b"<!--") {
            i = find(i + 4, b"-->");
        } else if rest.starts_with(b"<![CDATA[") {
            i = find(i + 9, b"]]>");
        } else if rest.starts_with(b"<?") {
            i = find(i + 2, b"?>");
        } else if rest.starts_with(b"<!") {
            i = find(i + 2, b">");
        } else if rest.starts_with(b"</") {
            depth = depth.saturating_sub(1);
            i = find(i + 2, b">");
        } else {
            // A start tag: up to its '>', skipping quoted attribute values.
            let start = i;
            let mut j = i + 1;
            let mut empty = false;
            while j < b.len() {
                match b[j] {
                    q @ (b'"' | b'\'') => {
                        j += 1;
                        while j < b.len() && b[j] != q {
                            j += 1;
                        }
                        j += 1;
                    }
                    b'>' => {
                        empty = b[j - 1] == b'/';
                        break;
                    }
                    _ => j += 1,
                }
            }
            if !empty {
                depth += 1;
                if depth > max {
                    return Some(start);
                }
            }
            i = j + 1;
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_numbers_as_real_files_write_them() {
        let s = " 1e-08\t.649\n\n  +0.5 -3 5. ";
        let toks: Vec<(usize, &str)> = tokens(s).collect();
        assert_eq!(
            toks,
            [
                (1, "1e-08"),
                (7, ".649"),
                (15, "+0.5"),
                (20, "-3"),
                (23, "5.")
            ]
        );
        let v: Vec<f64> = toks.iter().map(|t| parse_number(t.1).unwrap()).collect();
        assert_eq!(v, [1e-8, 0.649, 0.5, -3.0, 5.0]);
    }

    #[test]
    fn rejects_what_is_not_a_finite_number() {
        assert_eq!(parse_number("abc").unwrap_err(), "'abc' is not a number");
        assert_eq!(parse_number("1,0").unwrap_err(), "'1,0' is not a number");
        assert_eq!(parse_number("0x10").unwrap_err(), "'0x10' is not a number");
        assert_eq!(
            parse_number("nan").unwrap_err(),
            "'nan' is not a finite number"
        );
        assert_eq!(
            parse_number("-inf").unwrap_err(),
            "'-inf' is not a finite number"
        );
        assert!(parse_number("1e999").is_err(), "overflows to infinity");
    }

    #[test]
    fn counts_open_elements_only() {
        let ok =
            "<a><b/><!-- <c><c><c> --><![CDATA[<d><d>]]><?pi <e>?><f x='<g>' y=\"/>\"></f></a>";
        assert_eq!(too_deep(ok, 2), None);
        assert_eq!(too_deep("<a><b><c/></b></a>", 1), Some(3));
        assert_eq!(too_deep("<a><b><c></c></b></a>", 2), Some(6));
        // Truncated and malformed inputs end the scan without panicking.
        for t in ["<", "<a", "<a x='", "<!--", "<![CDATA[", "</", "<?", "<a/"] {
            let _ = too_deep(t, 0);
        }
    }
}

#[cfg(test)]
mod element_at_tests {
    use super::element_at;

    #[test]
    fn names_the_element_whose_tag_holds_the_offset() {
        let text =
            "<robot name=\"r\">\n  <joint name='j1' type=\"revolute\">\n    <limit lower=\"0\"/>";
        let joint = text.find("<joint").unwrap();
        assert_eq!(element_at(text, joint), "<joint name=\"j1\">");
        assert_eq!(
            element_at(text, text.find("type").unwrap()),
            "<joint name=\"j1\">"
        );
        assert_eq!(element_at(text, text.find("lower").unwrap()), "<limit>");
        assert_eq!(element_at(text, 0), "<robot name=\"r\">");
        assert_eq!(element_at("no tag", 3), "");
    }
}

/// The top level of an XML document as a linear scan finds it: where the
/// root element's start tag is, and its content cut into pieces of whole
/// child elements (with the text and comments before them), so that a
/// reader can parse one piece at a time instead of building a tree of the
/// whole file (a tree takes about 1.5 KB per URDF link).
#[derive(Debug, PartialEq)]
pub(crate) struct Outline {
    /// The root's start tag, `<robot name="r" xmlns:...>`.
    pub root_tag: std::ops::Range<usize>,
    /// Its name as written (`robot`, `xacro:robot`).
    pub root_name: std::ops::Range<usize>,
    /// The content, in pieces that each end after a child element.
    pub pieces: Vec<std::ops::Range<usize>>,
    /// From the end of the last piece to the end of the text (the root's
    /// end tag and what follows it).
    pub tail: std::ops::Range<usize>,
    /// How many child elements of the root have each of the names asked for.
    pub counts: Vec<usize>,
}

/// Where markup starting at `b[i] == b'<'` ends (just past its `>`), and
/// whether it opens an element (a start tag that is not `<.../>`), closes
/// one, or neither. `None` for a DTD declaration or unterminated markup.
fn markup_end(b: &[u8], i: usize) -> Option<(usize, Tag)> {
    let rest = &b[i..];
    let find = |from: usize, pat: &[u8]| -> Option<usize> {
        b.get(from..)?
            .windows(pat.len())
            .position(|w| w == pat)
            .map(|p| from + p + pat.len())
    };
    if rest.starts_with(b"<!--") {
        return Some((find(i + 4, b"-->")?, Tag::Other));
    }
    if rest.starts_with(b"<![CDATA[") {
        return Some((find(i + 9, b"]]>")?, Tag::Other));
    }
    if rest.starts_with(b"<?") {
        return Some((find(i + 2, b"?>")?, Tag::Other));
    }
    if rest.starts_with(b"<!") {
        return None;
    }
    if rest.starts_with(b"</") {
        return Some((find(i + 2, b">")?, Tag::Close));
    }
    let mut j = i + 1;
    while j < b.len() {
        match b[j] {
            q @ (b'"' | b'\'') => {
                j += 1 + b.get(j + 1..)?.iter().position(|&c| c == q)?;
            }
            b'>' => {
                let tag = if b[j - 1] == b'/' {
                    Tag::Empty
                } else {
                    Tag::Open
                };
                return Some((j + 1, tag));
            }
            _ => {}
        }
        j += 1;
    }
    None
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Tag {
    Open,
    Empty,
    Close,
    Other,
}

/// The element name at the start tag `b[i] == b'<'`.
fn tag_name(b: &[u8], i: usize) -> std::ops::Range<usize> {
    let end = b[i + 1..]
        .iter()
        .position(|c| c.is_ascii_whitespace() || *c == b'/' || *c == b'>')
        .map_or(b.len(), |p| i + 1 + p);
    i + 1..end
}

/// The [`Outline`] of `text`, its pieces about `piece_bytes` long, and how
/// many children of the root are called each of `count`. `None` when the
/// scan cannot tell (a DTD, a root without content, markup that does not
/// end): the caller then parses the whole text, whose parser reports what is
/// wrong. The scan never decides what is well-formed: each piece is parsed
/// by the XML parser, inside a copy of the root's start tag.
pub(crate) fn outline(text: &str, piece_bytes: usize, count: &[&str]) -> Option<Outline> {
    let b = text.as_bytes();
    let mut i = if text.starts_with('\u{feff}') { 3 } else { 0 };
    // The prolog: an XML declaration, comments, processing instructions.
    let root_start = loop {
        while i < b.len() && b[i].is_ascii_whitespace() {
            i += 1;
        }
        if b.get(i) != Some(&b'<') {
            return None;
        }
        match markup_end(b, i)? {
            (end, Tag::Other) => i = end,
            (_, Tag::Open) => break i,
            _ => return None,
        }
    };
    let (head_end, _) = markup_end(b, root_start)?;
    let root_name = tag_name(b, root_start);
    let mut out = Outline {
        root_tag: root_start..head_end,
        root_name,
        pieces: Vec::new(),
        tail: head_end..b.len(),
        counts: vec![0; count.len()],
    };
    let mut depth = 0usize;
    let mut piece_start = head_end;
    i = head_end;
    while i < b.len() {
        if b[i] != b'<' {
            i += 1;
            continue;
        }
        let (end, tag) = markup_end(b, i)?;
        match tag {
            Tag::Close if depth == 0 => {
                out.tail = piece_start..b.len();
                return Some(out);
            }
            Tag::Close => depth -= 1,
            Tag::Open | Tag::Empty if depth == 0 => {
                let name = &text[tag_name(b, i)];
                if let Some(k) = count.iter().position(|c| *c == name) {
                    out.counts[k] += 1;
                }
                depth += usize::from(tag == Tag::Open);
            }
            Tag::Open => depth += 1,
            Tag::Empty | Tag::Other => {}
        }
        i = end;
        if depth == 0 && tag != Tag::Other && i - piece_start >= piece_bytes {
            out.pieces.push(piece_start..i);
            piece_start = i;
        }
    }
    // No end tag for the root: the parser says so.
    None
}

#[cfg(test)]
mod outline_tests {
    use super::outline;

    #[test]
    fn cuts_the_root_content_after_whole_children() {
        let text = "<?xml version='1.0'?><!-- c --><robot name='r'>\n<link name='a'/>\
                    <joint name='j' x='>'><parent link='a'/></joint><!-- <link> -->\
                    <link name='b'></link></robot>\n";
        let o = outline(text, 1, &["link", "joint"]).unwrap();
        assert_eq!(&text[o.root_tag.clone()], "<robot name='r'>");
        assert_eq!(&text[o.root_name.clone()], "robot");
        let pieces: Vec<&str> = o.pieces.iter().map(|r| &text[r.clone()]).collect();
        assert_eq!(
            pieces,
            [
                "\n<link name='a'/>",
                "<joint name='j' x='>'><parent link='a'/></joint>",
                "<!-- <link> --><link name='b'></link>"
            ]
        );
        assert_eq!(&text[o.tail.clone()], "</robot>\n");
        assert_eq!(o.counts, [2, 1]);
        // Large pieces: everything in one.
        let o = outline(text, 1 << 20, &[]).unwrap();
        assert!(o.pieces.is_empty());
        assert_eq!(&text[o.tail.clone()], text[o.root_tag.end..].to_string());
    }

    #[test]
    fn leaves_what_it_cannot_tell_to_the_parser() {
        for t in [
            "",
            "text",
            "<!DOCTYPE r><robot/>",
            "<robot/>",
            "<robot name='r'><link",
            "<robot name='r'><link name='a'/>",
            "<robot name='r'><!-- ",
            "<robot name='",
        ] {
            assert_eq!(outline(t, 1, &[]), None, "{t}");
        }
    }
}
