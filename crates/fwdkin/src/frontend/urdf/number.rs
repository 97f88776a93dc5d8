//! Numbers in URDF attributes, each with its byte offset for error messages.
//!
//! Real files write `1e-08`, `.649`, `+0.5`, and separate numbers by several
//! spaces, tabs or newlines. A token that is not a complete decimal number
//! (`abc`, `1,0`, `0x10`) or that is not finite (`nan`, `inf`) is an error;
//! nothing is silently read as 0.

/// The whitespace-separated tokens of `s`, with their byte offsets in `s`.
pub(super) fn tokens(s: &str) -> impl Iterator<Item = (usize, &str)> {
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
pub(super) fn parse_number(token: &str) -> Result<f64, String> {
    // Rust's grammar accepts `inf`, `nan` and `infinity`; URDF values must be finite.
    match token.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(format!("'{token}' is not a finite number")),
        Err(_) => Err(format!("'{token}' is not a number")),
    }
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
}
