//! Escaping of names (which come from downloaded files) for each format
//! explain writes: the crate's one escaping function per language
//! ([`crate::escape`]), named as explain's renderers use them.

pub use crate::escape::{latex_text, markdown_text};

/// Text for HTML and MathML element content and attribute values
/// ([`crate::escape::html_text`]).
pub fn html_escape(s: &str) -> String {
    crate::escape::html_text(s)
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
            "&lt;/math&gt;&lt;script&gt;alert(1)&lt;/script&gt;}\\input{/etc/passwd}&#10;$x$ *b*"
        );
    }

    #[test]
    fn latex_keeps_hostile_names_text() {
        let l = latex_text(HOSTILE);
        assert_eq!(
            l,
            "\\textless{}/math\\textgreater{}\\textless{}script\\textgreater{}alert(1)\\textless{}/script\\textgreater{}\\}\\textbackslash{}input\\{/etc/passwd\\}\\textbackslash{}u\\{a\\}\\$x\\$ *b*"
        );
        assert_eq!(latex_text("θ"), "\\textbackslash{}u\\{3b8\\}");
    }

    #[test]
    fn markdown_keeps_hostile_names_text() {
        let m = markdown_text(HOSTILE);
        assert!(!m.contains('<') && !m.contains('\n'), "{m}");
        assert!(m.contains("\\$x\\$ \\*b\\*"), "{m}");
    }
}
