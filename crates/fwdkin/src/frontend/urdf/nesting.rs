//! A guard against deeply nested XML.
//!
//! roxmltree 0.20 parses nested elements recursively and has no depth
//! limit, so a file of a million nested tags would overflow the stack. This
//! linear pre-scan finds the nesting depth first. It may over-count on text
//! that is not well-formed XML (the parser then rejects that text anyway),
//! but never under-counts an element the parser would descend into: it skips
//! exactly what the parser skips (comments, CDATA, processing instructions,
//! declarations, quoted attribute values).

/// The deepest element nesting accepted. URDF needs about 6; this leaves
/// room for tools' extensions. roxmltree takes about 1 KiB of stack per level
/// in an optimised build and up to 8 KiB in a debug build, so 64 levels fit
/// a 2 MiB thread stack with room to spare.
pub(super) const MAX_DEPTH: usize = 64;

/// The byte offset of the first element nested deeper than `max`, if any.
pub(super) fn too_deep(text: &str, max: usize) -> Option<usize> {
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
    use super::too_deep;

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
