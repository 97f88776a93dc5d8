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
