//! Escaping of names (which come from downloaded files) for each format
//! explain writes: LaTeX text, HTML/MathML, Markdown.

/// Escapes text for LaTeX text mode (`\text{…}`): every special character
/// becomes a command, a line break a space.
pub fn latex_text(s: &str) -> String {
    let mut out = String::new();
    for c in s.chars() {
        match c {
            '_' | '#' | '%' | '&' | '$' | '{' | '}' => {
                out.push('\\');
                out.push(c);
            }
            '~' => out.push_str("\\textasciitilde{}"),
            '^' => out.push_str("\\textasciicircum{}"),
            '\\' => out.push_str("\\textbackslash{}"),
            '<' => out.push_str("\\textless{}"),
            '>' => out.push_str("\\textgreater{}"),
            '\n' | '\r' | '\t' => out.push(' '),
            c if c.is_control() => {}
            // pdflatex has no glyphs for most of Unicode: keep ASCII only.
            c if !c.is_ascii() => out.push('?'),
            c => out.push(c),
        }
    }
    out
}

/// Escapes text for HTML and MathML element content and attribute values.
pub fn html_escape(s: &str) -> String {
    let mut out = String::new();
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            '\n' | '\r' | '\t' => out.push(' '),
            c if c.is_control() => {}
            c => out.push(c),
        }
    }
    out
}

/// Escapes text for Markdown prose (never at the start of a line): the
/// punctuation that Markdown or its math gives meaning anywhere in a line
/// (emphasis, code, links, tables, `$`) is backslash-escaped, `<`, `>` and
/// `&` become entities, a line break a space.
pub fn markdown_text(s: &str) -> String {
    let mut out = String::new();
    for c in s.chars() {
        match c {
            '\\' | '`' | '*' | '_' | '[' | ']' | '|' | '$' | '~' => {
                out.push('\\');
                out.push(c);
            }
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '&' => out.push_str("&amp;"),
            '\n' | '\r' | '\t' => out.push(' '),
            c if c.is_control() => {}
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const HOSTILE: &str = "</math><script>alert(1)</script>}\\input{/etc/passwd}\n$x$ *b*";

    #[test]
    fn html_keeps_hostile_names_text() {
        let h = html_escape(HOSTILE);
        assert_eq!(
            h,
            "&lt;/math&gt;&lt;script&gt;alert(1)&lt;/script&gt;}\\input{/etc/passwd} $x$ *b*"
        );
    }

    #[test]
    fn latex_keeps_hostile_names_text() {
        let l = latex_text(HOSTILE);
        assert_eq!(
            l,
            "\\textless{}/math\\textgreater{}\\textless{}script\\textgreater{}alert(1)\\textless{}/script\\textgreater{}\\}\\textbackslash{}input\\{/etc/passwd\\} \\$x\\$ *b*"
        );
        assert_eq!(latex_text("θ"), "?");
    }

    #[test]
    fn markdown_keeps_hostile_names_text() {
        let m = markdown_text(HOSTILE);
        assert!(!m.contains('<') && !m.contains('\n'), "{m}");
        assert!(m.contains("\\$x\\$ \\*b\\*"), "{m}");
    }
}
